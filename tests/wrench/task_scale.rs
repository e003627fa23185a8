//! Task wrench sets (`task_scale_*`): the largest `λ` with `λ·S ⊂ W`. Identities against the
//! distance of ZQ eqs. 36–37, a closed form for a section, frame and unit invariance, errors.
#![allow(clippy::needless_range_loop)]
use graspq::GraspqError;
use graspq::wrench::*;
use nalgebra::{DMatrix, Matrix3, Rotation3, Vector3};
use rand::{Rng, SeedableRng};

fn audit() -> DistanceOptions {
    DistanceOptions::audit()
}

fn unit3(rng: &mut impl Rng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random::<f64>() * 2.0 - 1.0,
            rng.random::<f64>() * 2.0 - 1.0,
            rng.random::<f64>() * 2.0 - 1.0,
        );
        let n = v.norm();
        if n > 0.1 && n <= 1.0 {
            return v / n;
        }
    }
}

/// Contacts on a unit sphere at random, normals inward (force closure for most draws).
fn contacts(rng: &mut impl Rng, m: usize, model: usize) -> Vec<SpatialContact> {
    (0..m)
        .map(|_| {
            let p = unit3(rng);
            let n = -p;
            match model {
                0 => SpatialContact::fpc(p, n),
                1 => SpatialContact::pcwf(p, n, 0.6),
                2 => SpatialContact::sfcl(p, n, 0.6, 0.2),
                _ => SpatialContact::sfce(p, n, 0.6, 0.2),
            }
            .unwrap()
        })
        .collect()
}

fn moved(cs: &[SpatialContact], r: &Matrix3<f64>, t: &Vector3<f64>, s: f64) -> Vec<SpatialContact> {
    cs.iter()
        .map(|c| {
            let model = c.model.with_length_scaled(s);
            SpatialContact::new(
                s * (r * c.point + t),
                r * c.normal,
                model,
                Some(r * c.tangent),
            )
            .unwrap()
        })
        .collect()
}

#[test]
fn the_identity_ellipsoid_is_minus_d_in_the_classic_frame_about_its_point() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
    let about = Vector3::new(0.1, -0.2, 0.05);
    let mut checked = 0;
    for case in 0..16 {
        let cs = contacts(&mut rng, 4 + case % 3, case % 4);
        let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
        let classic = SpatialGrasp::new(
            cs,
            TorqueFrame::Classic {
                origin: about,
                length: 1.0,
            },
        )
        .unwrap();
        for crit in [Criterion::W1, Criterion::WM] {
            let d = classic.distance_with(crit, &audit());
            let s = g
                .task_scale_ellipsoid(&DMatrix::identity(6, 6), Some(about), crit, &audit())
                .unwrap();
            assert!(s.certified && s.bound <= s.scale, "{s:?}");
            let want = (-d.d).max(0.0);
            assert!(
                (s.scale - want).abs() <= 1e-8 * want.max(1e-300),
                "{case} {crit:?}: {} vs {want}",
                s.scale
            );
            checked += usize::from(d.force_closure);
        }
    }
    assert!(checked >= 10, "too few force-closure draws: {checked}");
}

#[test]
fn scaling_the_ellipsoid_divides_the_scale_and_a_rigid_motion_changes_nothing() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(16);
    for case in 0..8 {
        let cs = contacts(&mut rng, 5, 1 + case % 3);
        let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
        let t = DMatrix::from_fn(6, 6, |i, j| {
            if i == j {
                1.0 + 0.3 * i as f64
            } else {
                0.1 * ((i * 7 + j * 3) % 5) as f64
            }
        });
        let about = Vector3::new(0.2, 0.0, -0.1);
        let s0 = g
            .task_scale_ellipsoid(&t, Some(about), Criterion::W1, &audit())
            .unwrap();
        let s2 = g
            .task_scale_ellipsoid(&(&t * 4.0), Some(about), Criterion::W1, &audit())
            .unwrap();
        assert!((s2.scale * 4.0 - s0.scale).abs() <= 1e-9 * s0.scale);
        // rigid motion x → R x + p, lengths × k: wrench rows map by blockdiag(R, k R)
        let r = *Rotation3::from_euler_angles(0.3 + case as f64, -0.7, 1.1).matrix();
        let p = Vector3::new(3.0, -1.0, 2.0);
        let k = 8.0;
        let g2 = SpatialGrasp::new(moved(&cs, &r, &p, k), TorqueFrame::Invariant).unwrap();
        let mut map = DMatrix::zeros(6, 6);
        map.view_mut((0, 0), (3, 3)).copy_from(&r);
        map.view_mut((3, 3), (3, 3)).copy_from(&(r * k));
        let s1 = g2
            .task_scale_ellipsoid(
                &(&map * &t),
                Some(k * (r * about + p)),
                Criterion::W1,
                &audit(),
            )
            .unwrap();
        assert!(
            (s1.scale - s0.scale).abs() <= 1e-8 * s0.scale,
            "{case}: {} vs {}",
            s1.scale,
            s0.scale
        );
    }
}

/// Two antipodal PCwF contacts at (±1, 0, 0): not force closure (no torque about their line),
/// yet they hold every force across their line. With Σ f_n ≤ 1 the largest is μ (both normal
/// forces 1/2, equal frictions for zero torque); with every f_n ≤ 1 it is 2μ.
#[test]
fn a_section_of_a_grasp_that_is_not_force_closure_has_its_closed_form() {
    let mu = 0.5;
    let cs = vec![
        SpatialContact::pcwf(
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-1.0, 0.0, 0.0),
            mu,
        )
        .unwrap(),
        SpatialContact::pcwf(
            Vector3::new(-1.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            mu,
        )
        .unwrap(),
    ];
    let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    let mut t = DMatrix::zeros(6, 2);
    t[(1, 0)] = 1.0;
    t[(2, 1)] = 1.0;
    // a round section: the inner polytope needs ~π/√(2 tol) vertices, so the default width
    let opts = DistanceOptions::default();
    for (crit, want) in [(Criterion::W1, mu), (Criterion::WM, 2.0 * mu)] {
        let s = g.task_scale_ellipsoid(&t, None, crit, &opts).unwrap();
        assert!(s.certified, "{s:?}");
        assert!(
            (s.scale - want).abs() <= 1e-6 * want && s.bound <= s.scale,
            "{crit:?} {s:?}"
        );
    }
    // the full ellipsoid needs force closure: zero
    let full = g
        .task_scale_ellipsoid(&DMatrix::identity(6, 6), None, Criterion::W1, &opts)
        .unwrap();
    assert_eq!(full.scale, 0.0);
}

/// A rank-deficient ellipsoid is the limit of the full-rank ones `[T, εN]` from below:
/// `λ([T, εN]) ≤ λ(T)`, with a difference of order `ε²` (here 1e-4; both are certified to the
/// default width 1e-4), and the whole ball `T = [T, N]` gives less.
#[test]
fn a_section_is_the_limit_of_thin_full_ellipsoids() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    let opts = DistanceOptions::default();
    let mut checked = 0;
    for case in 0..8 {
        let cs = contacts(&mut rng, 5, case % 4);
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        let k = 2 + case % 3;
        let crit = [Criterion::W1, Criterion::WM][case % 2];
        let basis = DMatrix::from_fn(6, 6, |_, _| rng.random::<f64>() - 0.5)
            .qr()
            .q();
        let t = basis.columns(0, k).into_owned();
        let sec = g.task_scale_ellipsoid(&t, None, crit, &opts).unwrap();
        let mut thin = basis.clone();
        for j in k..6 {
            thin.column_mut(j).scale_mut(1e-2);
        }
        let full = g.task_scale_ellipsoid(&thin, None, crit, &opts).unwrap();
        let ball = g.task_scale_ellipsoid(&basis, None, crit, &opts).unwrap();
        assert!(
            sec.certified && full.certified && ball.certified,
            "{case}: {sec:?}"
        );
        if full.scale == 0.0 {
            // not force closure: a section may still hold a disc (the rod below), no law here
            continue;
        }
        checked += 1;
        assert!(ball.scale < full.scale, "{case}");
        assert!(
            full.bound <= sec.scale,
            "{case}: {} > {}",
            full.bound,
            sec.scale
        );
        assert!(
            sec.scale - full.scale <= 3e-4 * sec.scale,
            "{case}: {} vs {}",
            sec.scale,
            full.scale
        );
    }
    assert!(checked >= 3, "{checked}");
}

#[test]
fn planar_identity_ellipsoid_is_minus_d() {
    let pts = [(1.0, 0.0), (-0.5, 0.8), (-0.5, -0.8)];
    let cs: Vec<PlanarContact> = pts
        .iter()
        .map(|&(x, y)| {
            let p = nalgebra::Vector2::new(x, y);
            PlanarContact::pcwf(p, -p.normalize(), 0.4).unwrap()
        })
        .collect();
    let g = PlanarGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
    let classic = PlanarGrasp::new(
        cs,
        TorqueFrame::Classic {
            origin: nalgebra::Vector2::zeros(),
            length: 1.0,
        },
    )
    .unwrap();
    let d = classic.distance_with(Criterion::W1, &audit());
    let s = g
        .task_scale_ellipsoid(&DMatrix::identity(3, 3), None, Criterion::W1, &audit())
        .unwrap();
    assert!(d.force_closure && (s.scale + d.d).abs() <= 1e-9 * d.d.abs());
    // a section: forces only (3 × 2)
    let t = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    let sec = g
        .task_scale_ellipsoid(
            &t,
            None,
            Criterion::W1,
            &DistanceOptions {
                tol: 1e-7,
                ..Default::default()
            },
        )
        .unwrap();
    assert!(sec.certified && sec.scale >= s.scale, "{sec:?}");
}

#[test]
fn bad_ellipsoids_are_refused_by_name() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(18);
    let g = SpatialGrasp::new(contacts(&mut rng, 4, 1), TorqueFrame::Invariant).unwrap();
    let o = DistanceOptions::default();
    let e = g
        .task_scale_ellipsoid(&DMatrix::identity(5, 5), None, Criterion::W1, &o)
        .unwrap_err();
    assert!(
        matches!(e, GraspqError::Shape { ref item, .. } if item == "ellipsoid"),
        "{e}"
    );
    let mut t = DMatrix::identity(6, 6);
    t[(2, 3)] = f64::NAN;
    let e = g
        .task_scale_ellipsoid(&t, None, Criterion::W1, &o)
        .unwrap_err();
    assert!(matches!(e, GraspqError::NonFinite { index: 15, .. }), "{e}");
    let mut t = DMatrix::identity(6, 6);
    t[(4, 4)] = 0.0;
    let e = g
        .task_scale_ellipsoid(&t, None, Criterion::W1, &o)
        .unwrap_err();
    assert!(matches!(e, GraspqError::Degenerate { .. }), "{e}");
    let e = g
        .task_scale_ellipsoid(
            &DMatrix::identity(6, 6),
            Some(Vector3::new(0.0, f64::INFINITY, 0.0)),
            Criterion::W1,
            &o,
        )
        .unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, index: 1, .. } if item == "about"),
        "{e}"
    );
}

/// The cross-polytope `conv{±e_i}` lies inside the unit ball and holds the ball of radius
/// `1/√6`: its scale is between the two ellipsoids' (the polytope scale is at most that of
/// any ellipsoid inside it, and at least that of any ellipsoid holding it).
#[test]
fn a_polytope_scale_lies_between_its_inscribed_and_circumscribed_balls() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(19);
    let mut checked = 0;
    for case in 0..8 {
        let g =
            SpatialGrasp::new(contacts(&mut rng, 5, 1 + case % 3), TorqueFrame::Invariant).unwrap();
        let crit = [Criterion::W1, Criterion::WM][case % 2];
        let mut ws = Vec::new();
        for i in 0..6 {
            for s in [1.0, -1.0] {
                let mut w = [0.0; 6];
                w[i] = s;
                ws.push(w);
            }
        }
        let o = DistanceOptions::default();
        let poly = g.task_scale_wrenches(&ws, None, crit, &o).unwrap();
        let ball = g
            .task_scale_ellipsoid(&DMatrix::identity(6, 6), None, crit, &o)
            .unwrap();
        if ball.scale == 0.0 {
            continue;
        }
        checked += 1;
        assert!(poly.certified && poly.bound >= poly.scale, "{poly:?}");
        assert!(
            poly.scale >= ball.bound * (1.0 - 1e-7),
            "{case}: {poly:?} {ball:?}"
        );
        assert!(
            poly.scale <= 6f64.sqrt() * ball.scale * (1.0 + 1e-7),
            "{case}"
        );
        let TaskWorst::Wrench(k) = poly.worst else {
            panic!("{poly:?}")
        };
        let t = g.ray(&ws[k], None, crit).unwrap().t;
        assert!((t - poly.scale).abs() <= 1e-9 * t, "{case}: {t} {poly:?}");
    }
    assert!(checked >= 4, "{checked}");
}

#[test]
fn the_rod_holds_the_square_of_forces_across_it_up_to_mu() {
    let mu = 0.4;
    let cs = vec![
        SpatialContact::pcwf(
            Vector3::new(1.0, 0.0, 0.0),
            Vector3::new(-1.0, 0.0, 0.0),
            mu,
        )
        .unwrap(),
        SpatialContact::pcwf(
            Vector3::new(-1.0, 0.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
            mu,
        )
        .unwrap(),
    ];
    let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    let f = |y: f64, z: f64| [0.0, y, z, 0.0, 0.0, 0.0];
    let ws = [
        f(1.0, 0.0),
        f(-1.0, 0.0),
        f(0.0, 1.0),
        f(0.0, -1.0),
        [0.0; 6],
    ];
    let o = DistanceOptions::default();
    let s = g.task_scale_wrenches(&ws, None, Criterion::W1, &o).unwrap();
    assert!((s.scale - mu).abs() <= 1e-7 * mu && s.certified, "{s:?}");
    // a twist about the rod is beyond it: λ = 0
    let mut twist = ws.to_vec();
    twist.push([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    let s = g
        .task_scale_wrenches(&twist, None, Criterion::W1, &o)
        .unwrap();
    assert!(
        s.scale.abs() <= 1e-9 && s.worst == TaskWorst::Wrench(5),
        "{s:?}"
    );
    // errors: empty, NaN, all zero
    assert!(matches!(
        g.task_scale_wrenches(&[], None, Criterion::W1, &o),
        Err(GraspqError::Empty { .. })
    ));
    let e = g
        .task_scale_wrenches(&[f(1.0, f64::NAN)], None, Criterion::W1, &o)
        .unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, index: 2, .. } if item == "wrenches[0]"),
        "{e}"
    );
    assert!(matches!(
        g.task_scale_wrenches(&[[0.0; 6]], None, Criterion::W1, &o),
        Err(GraspqError::Degenerate { .. })
    ));
}
