//! `graspq bench`: grasps per second for the ZQ distances on seeded random grasps (4, 8, 16
//! PCwF contacts, `μ = 0.5`, points uniform on the unit sphere, inward normals), for `w1` and
//! `wm`, exact and linearised cones, single- and multi-threaded (the batch API on a rayon
//! pool of that size), plus the single-threaded median time per grasp (all grasps, and
//! force-closure grasps only). A progress bar goes to stderr.
//!
//! Each variant runs `--repeats` rounds, each timing the 1-thread batch call and then the
//! N-thread one, so drift on a shared machine hits both alike; the table reports the medians of
//! the rounds' throughputs and the speedup as their ratio.
//!
//! `--symmetric` times the grasps of a symmetric set one by one instead ([`crate::bench_symmetric`]).
//!
//! `--tol` is the certificate width of every distance (default: the core's 1e-4; 1e-10 is the audit
//! mode); the header line states it, since a loose tol (the value is polished regardless) changes
//! the timings.
use crate::error::{Context, Result};
use graspq_core::wrench as w;
use indicatif::{ProgressBar, ProgressStyle};
use rand::{Rng, SeedableRng};
use std::time::Instant;

/// Arguments of `graspq bench`.
#[derive(clap::Args)]
pub struct Args {
    /// Grasps per contact count.
    #[arg(long, default_value_t = 200)]
    pub count: usize,
    /// Seed of the random grasps.
    #[arg(long, default_value_t = 7)]
    pub seed: u64,
    /// Threads of the multi-threaded runs (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Edges of the linearised cones.
    #[arg(long, default_value_t = 8)]
    pub edges: usize,
    /// Contact counts to run (comma separated).
    #[arg(long, value_delimiter = ',', default_values_t = vec![4usize, 8, 16])]
    pub contacts: Vec<usize>,
    /// Timing rounds per variant (each: 1 thread, then N threads); the table reports medians.
    #[arg(long, default_value_t = 3)]
    pub repeats: usize,
    /// Relative width of the certified interval at which each distance's search stops
    /// (`bound − d ≤ tol·|d|`), in (0, 1).
    #[arg(long, default_value_t = w::DistanceOptions::default().tol)]
    pub tol: f64,
    /// Time each grasp of the symmetric set instead (ZQ Example 1's cuboid, regular contacts
    /// on a sphere and a cylinder, antipodal pairs on a box); `--repeats` runs per grasp.
    #[arg(long)]
    pub symmetric: bool,
}

/// Median of `v` (mean of the two middle values for an even length); `None` if empty.
pub(crate) fn median(v: &mut [f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let k = v.len() / 2;
    Some(if v.len() % 2 == 1 {
        v[k]
    } else {
        0.5 * (v[k - 1] + v[k])
    })
}

/// Grasp `g` of a [`random_batch`] with `m` contacts, built as the batch builds it (PCwF,
/// `μ = 0.5`, invariant frame).
fn spatial_grasp(p: &[f64], n: &[f64], g: usize, m: usize) -> Result<w::SpatialGrasp> {
    let contacts = (g * m..(g + 1) * m)
        .map(|j| {
            let at = |a: &[f64]| nalgebra::Vector3::from_column_slice(&a[j * 3..j * 3 + 3]);
            w::SpatialContact::pcwf(at(p), at(n), 0.5)
        })
        .collect::<graspq_core::Result<Vec<_>>>()?;
    Ok(w::SpatialGrasp::new(contacts, w::TorqueFrame::Invariant)?)
}

/// Seeded random grasp batch: `(points, normals)` flat `(count, m, 3)`.
pub fn random_batch(seed: u64, count: usize, m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(
        seed ^ (m as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15),
    );
    let (mut p, mut n) = (
        Vec::with_capacity(count * m * 3),
        Vec::with_capacity(count * m * 3),
    );
    for _ in 0..count * m {
        let v = loop {
            let v = [
                rng.random::<f64>() * 2.0 - 1.0,
                rng.random::<f64>() * 2.0 - 1.0,
                rng.random::<f64>() * 2.0 - 1.0,
            ];
            let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if r > 0.1 && r <= 1.0 {
                break [v[0] / r, v[1] / r, v[2] / r];
            }
        };
        p.extend_from_slice(&v);
        n.extend_from_slice(&[-v[0], -v[1], -v[2]]);
    }
    (p, n)
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    if args.count == 0 {
        return Err("--count must be >= 1".into());
    }
    if args.repeats == 0 {
        return Err("--repeats must be >= 1".into());
    }
    w::Cone::linearised(args.edges).flag("--edges")?;
    for &m in &args.contacts {
        if m == 0 {
            return Err("--contacts: every contact count must be >= 1".into());
        }
        // The random grasps of one round are generated and held like samples.
        let max = graspq_core::limits::MAX_SAMPLES / m;
        graspq_core::limits::check("count", args.count as u128, max as u128, || {
            format!(
                "{} grasps of {m} contacts would generate {} random contacts per round (at most {})",
                args.count,
                args.count as u128 * m as u128,
                graspq_core::limits::MAX_SAMPLES
            )
        })
        .flags()?;
    }
    let base = w::DistanceOptions {
        tol: args.tol,
        ..Default::default()
    };
    base.validate().flag("--tol")?;
    if args.symmetric {
        return crate::bench_symmetric::run(&base, args.repeats);
    }
    let threads = match args.threads {
        Some(t) => {
            w::check_threads(t).flags()?;
            t
        }
        None => rayon::current_num_threads(),
    };
    let variants = [
        ("w1", w::Criterion::W1, w::Cone::Exact),
        ("wm", w::Criterion::WM, w::Cone::Exact),
        (
            "w1",
            w::Criterion::W1,
            w::Cone::Linearised { edges: args.edges },
        ),
        (
            "wm",
            w::Criterion::WM,
            w::Cone::Linearised { edges: args.edges },
        ),
    ];
    // per variant: `repeats` rounds of two batch calls, then one per-grasp pass
    let total = (args.contacts.len() * variants.len() * (2 * args.repeats + 1)) as u64;
    let bar = ProgressBar::new(total);
    if crate::out::quiet() {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}").expect("a valid template"),
    );
    outln!(
        "graspq bench: {} random PCwF grasps (mu = 0.5) per contact count, seed {}, tol {:e}",
        args.count,
        args.seed,
        base.tol
    );
    outln!(
        "{:>8} {:>9} {:>13} {:>13} {:>14} {:>7} {:>9} {:>12} {:>8}",
        "contacts",
        "criterion",
        "cone",
        "1 thread g/s",
        format!("{threads} threads g/s"),
        "speedup",
        "median us",
        "FC median us",
        "closure"
    );
    for &m in &args.contacts {
        let (p, n) = random_batch(args.seed, args.count, m);
        let grasps = (0..args.count)
            .map(|g| spatial_grasp(&p, &n, g, m))
            .collect::<Result<Vec<_>>>()?;
        for (name, crit, cone) in variants {
            let options = w::DistanceOptions { cone, ..base };
            let spec = w::BatchSpec {
                dim: 3,
                grasps: args.count,
                contacts: m,
                points: &p,
                normals: &n,
                tangents: None,
                mu: &[0.5],
                mu_s: &[0.0],
                contact: w::ContactKind::Pcwf,
                torque_origin: None,
                length_scale: None,
                criterion: crit,
                options,
            };
            let cone_name = cone.to_string();
            bar.set_message(format!("m = {m}, {name} {cone_name}"));
            let (mut gs1, mut gsn) = (Vec::new(), Vec::new());
            let mut r1 = None;
            for _ in 0..args.repeats {
                let t = Instant::now();
                let a = w::distance_batch(&spec, Some(1))?;
                gs1.push(args.count as f64 / t.elapsed().as_secs_f64());
                bar.inc(1);
                let t = Instant::now();
                let b = w::distance_batch(&spec, Some(threads))?;
                gsn.push(args.count as f64 / t.elapsed().as_secs_f64());
                bar.inc(1);
                if a.d != b.d {
                    return Err("single- and multi-threaded results differ".into());
                }
                r1 = Some(a);
            }
            let r1 = r1.expect("repeats >= 1");
            // single-threaded per-grasp latency; construction is not timed
            let (mut us_all, mut us_fc) = (Vec::new(), Vec::new());
            for (g, grasp) in grasps.iter().enumerate() {
                let t = Instant::now();
                let r = grasp.distance_with(crit, &options);
                let us = t.elapsed().as_secs_f64() * 1e6;
                if r.d.to_bits() != r1.d[g].to_bits() || r.force_closure != r1.force_closure[g] {
                    return Err(format!(
                        "per-grasp and batch results differ (m = {m}, {name} {cone_name}, \
                         grasp {g}: {} vs {})",
                        r.d, r1.d[g]
                    )
                    .into());
                }
                us_all.push(us);
                if r.force_closure {
                    us_fc.push(us);
                }
            }
            bar.inc(1);
            let fc = us_fc.len();
            let (s1, sn) = (
                median(&mut gs1).expect("repeats >= 1"),
                median(&mut gsn).expect("repeats >= 1"),
            );
            let med_all = median(&mut us_all).expect("count >= 1");
            let med_fc = median(&mut us_fc).map_or_else(|| "-".to_string(), |v| format!("{v:.1}"));
            bar.suspend(|| -> Result<()> {
                outln!(
                    "{:>8} {:>9} {:>13} {:>13.1} {:>14.1} {:>7.2} {:>9.1} {:>12} {:>8}",
                    m,
                    name,
                    cone_name,
                    s1,
                    sn,
                    sn / s1,
                    med_all,
                    med_fc,
                    format!("{fc}/{}", args.count)
                );
                Ok(())
            })?;
        }
    }
    bar.finish_and_clear();
    outln!(
        "medians of {} rounds; per-grasp medians single-threaded; tol {:e}",
        args.repeats,
        base.tol
    );
    Ok(())
}
