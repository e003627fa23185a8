//! `graspq bench --symmetric`: the time of each grasp of a symmetric set, the grasps people try
//! first and the slow case of an exact method (their worst directions are ties, or whole
//! curves): ZQ Example 1's cuboid at several `s1 + s2`, regular tetrahedral and octahedral
//! contacts on a sphere, three contacts at 120° round a cylinder, and two antipodal pairs on a
//! box, crossed at several offsets and on one pair of faces as a parallel jaw; and the grasp
//! users score most, a two-fingered parallel jaw of soft fingers (SFCl and SFCe, `μ_s = 0.05`).
//!
//! The PCwF grasps (`μ = 0.5`) are `benches/compare_qhull.py`'s symmetric set, here in the
//! invariant form (ZQ eqs. 28–32); the Python script times them in the classic form beside
//! qhull (which has no soft fingers). Each grasp is timed alone on one thread, `--repeats` times, and the table reports the
//! median, then the set's median and its slowest grasp over that median.
use crate::bench_cmd::median;
use crate::error::Result;
use graspq_core::wrench as w;
use nalgebra::Vector3;
use std::time::Instant;

/// The friction coefficient of every contact of the set.
const MU: f64 = 0.5;

/// One grasp of the set: its name, contact points and inward normals, and its contact model.
type Entry = (String, Vec<[f64; 3]>, Vec<[f64; 3]>, w::ContactModel);

/// The torsion coefficient of the soft fingers of the set.
const MU_S: f64 = 0.05;

/// The symmetric set.
pub fn symmetric_set() -> Vec<Entry> {
    let pcwf = w::ContactModel::Pcwf { mu: MU };
    let mut out = Vec::new();
    let (ny, nz) = ([0.0, -1.0, 0.0], [0.0, 0.0, -1.0]);
    let neg = |v: [f64; 3]| [-v[0], -v[1], -v[2]];
    // ZQ Example 1's cuboid, 80 x 30 x 30 mm; couple 1 at x = s1 + s2, couple 2 at x = 0
    for s in [0.0, 20.0, 40.0, 60.0, 80.0] {
        out.push((
            format!("zq cuboid s1+s2={s}"),
            vec![
                [s, 15.0, 0.0],
                [s, -15.0, 0.0],
                [0.0, 0.0, 15.0],
                [0.0, 0.0, -15.0],
            ],
            vec![ny, neg(ny), nz, neg(nz)],
            pcwf,
        ));
    }
    // contacts on a unit sphere or circle, normals towards its centre
    let radial = |name: &str, points: Vec<[f64; 3]>| -> Entry {
        let normals = points.iter().map(|&p| neg(p)).collect();
        (name.into(), points, normals, pcwf)
    };
    let k = 1.0 / 3f64.sqrt();
    let tetra = vec![[k, k, k], [k, -k, -k], [-k, k, -k], [-k, -k, k]];
    out.push(radial("sphere tetrahedral", tetra));
    let octa: Vec<[f64; 3]> = (0..6)
        .map(|i| {
            let mut v = [0.0; 3];
            v[i % 3] = if i < 3 { 1.0 } else { -1.0 };
            v
        })
        .collect();
    out.push(radial("sphere octahedral", octa));
    let cyl: Vec<[f64; 3]> = (0..3)
        .map(|i| {
            let t = 2.0 * std::f64::consts::PI * i as f64 / 3.0;
            [t.cos(), t.sin(), 0.0]
        })
        .collect();
    out.push(radial("cylinder 3 at 120deg", cyl));
    // a 2 x 1 x 1 box
    for (a, b) in [(0.0, 0.0), (0.3, 0.0), (0.5, 0.5), (0.8, -0.2)] {
        out.push((
            format!("box crossed pairs {a},{b}"),
            vec![
                [a, 0.5, 0.0],
                [a, -0.5, 0.0],
                [-b, 0.0, 0.5],
                [-b, 0.0, -0.5],
            ],
            vec![ny, neg(ny), nz, neg(nz)],
            pcwf,
        ));
    }
    for a in [0.2, 0.6] {
        out.push((
            format!("box parallel jaw +-{a}"),
            vec![
                [a, 0.5, 0.0],
                [a, -0.5, 0.0],
                [-a, 0.5, 0.0],
                [-a, -0.5, 0.0],
            ],
            vec![ny, neg(ny), ny, neg(ny)],
            pcwf,
        ));
    }
    let x = [1.0, 0.0, 0.0];
    for (name, model) in [
        (
            "parallel jaw 2 SFCl",
            w::ContactModel::Sfcl { mu: MU, mu_s: MU_S },
        ),
        (
            "parallel jaw 2 SFCe",
            w::ContactModel::Sfce { mu: MU, mu_s: MU_S },
        ),
    ] {
        out.push((name.into(), vec![x, neg(x)], vec![neg(x), x], model));
    }
    out
}

/// The grasp of one entry of [`symmetric_set`], in the invariant form.
fn grasp(
    points: &[[f64; 3]],
    normals: &[[f64; 3]],
    model: w::ContactModel,
) -> Result<w::SpatialGrasp> {
    let contacts = points
        .iter()
        .zip(normals)
        .map(|(p, n)| w::SpatialContact::new(Vector3::from(*p), Vector3::from(*n), model, None))
        .collect::<graspq_core::Result<Vec<_>>>()?;
    Ok(w::SpatialGrasp::new(contacts, w::TorqueFrame::Invariant)?)
}

/// Runs `graspq bench --symmetric` with the certificate width of `options`.
pub fn run(options: &w::DistanceOptions, repeats: usize) -> Result<()> {
    outln!(
        "graspq bench --symmetric: {} symmetric grasps (mu = {MU}, soft fingers mu_s = {MU_S}), \
         invariant form, one thread, tol {:e}",
        symmetric_set().len(),
        options.tol
    );
    outln!(
        "{:<26} {:>9} {:>3} {:>12} {:>9} {:>6} {:>10}",
        "grasp",
        "criterion",
        "FC",
        "d",
        "certified",
        "iters",
        "median ms"
    );
    let mut w1_ms = Vec::new();
    for (name, p, n, model) in symmetric_set() {
        let g = grasp(&p, &n, model)?;
        for (label, crit) in [("w1", w::Criterion::W1), ("wm", w::Criterion::WM)] {
            let mut ms = Vec::with_capacity(repeats);
            let mut last = None;
            for _ in 0..repeats {
                let t = Instant::now();
                let r = g.distance_with(crit, options);
                ms.push(t.elapsed().as_secs_f64() * 1e3);
                last = Some(r);
            }
            let r = last.expect("repeats >= 1");
            let med = median(&mut ms).expect("repeats >= 1");
            // the summary is over the PCwF set that the speed target names
            if crit == w::Criterion::W1 && matches!(model, w::ContactModel::Pcwf { .. }) {
                w1_ms.push(med);
            }
            outln!(
                "{:<26} {:>9} {:>3} {:>12.6} {:>9} {:>6} {:>10.3}",
                name,
                label,
                if r.force_closure { "yes" } else { "no" },
                r.d,
                r.certified,
                r.iterations,
                med
            );
        }
    }
    let slowest = w1_ms.iter().copied().fold(0.0, f64::max);
    let med = median(&mut w1_ms).expect("the set has PCwF grasps");
    outln!(
        "w1 over the PCwF grasps: set median {med:.3} ms, slowest {slowest:.3} ms = {:.1}x the \
         median; medians of {repeats} runs",
        slowest / med
    );
    Ok(())
}
