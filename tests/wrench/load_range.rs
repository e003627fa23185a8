//! Loads across the whole float range: rays, contact forces and task
//! scales are unit-consistent for `‖w‖` from 1e-300 to 1e300,
//!
//! * `ray(k·w).t == ray(w).t / k`,
//! * `contact_forces(k·w).value == k · contact_forces(w).value`,
//! * `task_scale(k·S).scale == task_scale(S).scale / k`,
//!
//! bit for bit when `k` is a power of two and to the solver's accuracy otherwise, each checked
//! against the answer for the same load at `‖w‖ = 1` (an independent solve: a different input to
//! the conic solver unless `k` is a power of two). And the measures accept what `distance`
//! accepts: contacts `1e101` from the default torque origin are not refused for "friction".
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{DMatrix, Vector2, Vector3};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const KINDS: [ContactKind; 4] = ContactKind::ALL;

/// `m` contacts on the faces of a box of half-sizes (1, 0.7, 0.5) centred at `c`, inward
/// normals, random friction.
fn box_contacts(rng: &mut impl Rng, m: usize, kind: ContactKind) -> Vec<SpatialContact> {
    let half = [1.0, 0.7, 0.5];
    (0..m)
        .map(|i| {
            let (axis, sign) = ((i % 6) / 2, if i % 2 == 0 { 1.0 } else { -1.0 });
            let mut p = Vector3::zeros();
            for k in 0..3 {
                p[k] = if k == axis {
                    sign * half[k]
                } else {
                    (rng.random::<f64>() * 1.8 - 0.9) * half[k]
                };
            }
            let mut n = Vector3::zeros();
            n[axis] = -sign;
            let mu = 0.2 + 0.5 * rng.random::<f64>();
            let mu_s = 0.05 + 0.2 * rng.random::<f64>();
            SpatialContact::new(p, n, kind.spatial_model(mu, mu_s), None).unwrap()
        })
        .collect()
}

/// A force-closure grasp of `kind` (seeded) in the default (invariant) frame.
fn closure_grasp(seed: u64, kind: ContactKind) -> SpatialGrasp {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let m = if kind == ContactKind::Fpc { 9 } else { 4 };
    for _ in 0..500 {
        let g = SpatialGrasp::new(box_contacts(&mut rng, m, kind), TorqueFrame::Invariant).unwrap();
        if g.distance(Criterion::W1).force_closure {
            return g;
        }
    }
    panic!("no force-closure grasp of {kind}");
}

/// The issue's grasp: four PCwF contacts, μ 0.5, normals through the origin.
fn issue_grasp(scale: f64) -> SpatialGrasp {
    let p = [
        [4.0, 0.0, 0.0],
        [-4.0, 2.0, 0.0],
        [0.0, 6.0, 2.0],
        [2.0, -6.0, -4.0],
    ];
    let contacts = p
        .iter()
        .map(|q| {
            let q = Vector3::from(*q);
            SpatialContact::pcwf(q * scale, -q.normalize(), 0.5).unwrap()
        })
        .collect();
    SpatialGrasp::new(contacts, TorqueFrame::Invariant).unwrap()
}

fn times(k: f64, w: &[f64; 6]) -> [f64; 6] {
    w.map(|x| x * k)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

/// `a ≈ b` to the conic solver's accuracy: 1e-7 relative, or within the two gaps.
fn agree(a: f64, gap_a: f64, b: f64, gap_b: f64) -> bool {
    rel(a, b) < 1e-7 || (a - b).abs() <= gap_a + gap_b
}

const LOAD: [f64; 6] = [0.3, -0.5, 0.8, 0.2, -0.1, 0.4];

#[test]
fn rays_forces_and_task_scales_of_the_issue_sizes_match_the_unit_load() {
    let g = issue_grasp(1.0);
    for crit in [Criterion::W1, Criterion::WM] {
        let obj = match crit {
            Criterion::W1 => ForceObjective::Sum,
            Criterion::WM => ForceObjective::Max,
        };
        let minus = times(-1.0, &LOAD);
        let r1 = g.ray(&minus, None, crit).unwrap();
        let f1 = g.contact_forces(&LOAD, None, obj).unwrap();
        let s1 = g
            .task_scale_wrenches(&[minus], None, crit, &DistanceOptions::default())
            .unwrap();
        assert!(r1.t > 0.1 && f1.feasible && f1.value > 0.1, "{r1:?} {f1:?}");
        // Σ f_n = 1/t(−w): the two solves agree at the unit load
        assert!(rel(f1.value * r1.t, 1.0) < 1e-7);
        for k in [1e155, 1e200, 1e300, 1e-155, 1e-250, 1e-300] {
            let r = g.ray(&times(k, &minus), None, crit).unwrap();
            assert!(
                agree(r.t * k, r.gap * k, r1.t, r1.gap),
                "{crit} k = {k:e}: t·k = {} vs {}",
                r.t * k,
                r1.t
            );
            let f = g.contact_forces(&times(k, &LOAD), None, obj).unwrap();
            assert!(f.feasible && f.solved, "{crit} k = {k:e}: {f:?}");
            assert!(
                agree(f.value / k, f.gap / k, f1.value, f1.gap),
                "{crit} k = {k:e}: value/k = {} vs {}",
                f.value / k,
                f1.value
            );
            assert!(f.gap < 1e-6 * f.value, "{crit} k = {k:e}: gap {}", f.gap);
            let s = g
                .task_scale_wrenches(&[times(k, &minus)], None, crit, &DistanceOptions::default())
                .unwrap();
            assert!(
                agree(s.scale * k, 0.0, s1.scale, s1.bound - s1.scale),
                "{crit} k = {k:e}: {} vs {}",
                s.scale * k,
                s1.scale
            );
        }
    }
}

#[test]
fn a_power_of_two_load_gives_the_same_bits() {
    let g = closure_grasp(7, ContactKind::Sfce);
    let r1 = g.ray(&LOAD, None, Criterion::WM).unwrap();
    let f1 = g.contact_forces(&LOAD, None, ForceObjective::Sum).unwrap();
    for j in [-1000, -997, -600, -1, 1, 512, 1000] {
        let k = 2f64.powi(j);
        let r = g.ray(&times(k, &LOAD), None, Criterion::WM).unwrap();
        assert_eq!(r.t, r1.t / k, "2^{j}");
        assert_eq!(
            r.forces, r1.forces,
            "2^{j}: the forces of a ray are bounded, not scaled"
        );
        let f = g
            .contact_forces(&times(k, &LOAD), None, ForceObjective::Sum)
            .unwrap();
        assert_eq!(f.value, f1.value * k, "2^{j}");
        assert_eq!(f.spins, f1.spins.iter().map(|s| s * k).collect::<Vec<_>>());
    }
}

#[test]
fn ellipsoids_of_every_size_give_the_same_scale() {
    let g = closure_grasp(11, ContactKind::Pcwf);
    let t = DMatrix::from_fn(
        6,
        6,
        |r, c| if r == c { 1.0 + 0.1 * r as f64 } else { 0.05 },
    );
    let t3 = t.columns(0, 3).into_owned();
    let opts = DistanceOptions::default();
    for crit in [Criterion::W1, Criterion::WM] {
        let s1 = g.task_scale_ellipsoid(&t, None, crit, &opts).unwrap();
        let p1 = g.task_scale_ellipsoid(&t3, None, crit, &opts).unwrap();
        assert!(s1.scale > 0.0 && p1.scale > 0.0);
        for k in [1e155, 1e300, 1e-250, 1e-300, 2f64.powi(-900)] {
            // both intervals hold the true λ (scaled by k), so they overlap
            let s = g
                .task_scale_ellipsoid(&(&t * k), None, crit, &opts)
                .unwrap();
            assert!(overlap(&s, k, &s1), "{crit} k = {k:e}: {s:?} vs {s1:?}");
            let p = g
                .task_scale_ellipsoid(&(&t3 * k), None, crit, &opts)
                .unwrap();
            assert!(
                overlap(&p, k, &p1),
                "{crit} k = {k:e}: section {p:?} vs {p1:?}"
            );
        }
    }
}

/// Whether `[bound, scale]·k` of `s` and `[bound, scale]` of `s1` overlap (to 1e-9).
fn overlap(s: &TaskScale<6>, k: f64, s1: &TaskScale<6>) -> bool {
    let (lo, hi) = (s.bound.min(s.scale) * k, s.bound.max(s.scale) * k);
    let (lo1, hi1) = (s1.bound.min(s1.scale), s1.bound.max(s1.scale));
    s.scale > 0.0 && lo <= hi1 * (1.0 + 1e-9) && lo1 <= hi * (1.0 + 1e-9)
}

#[test]
fn contacts_far_from_the_default_origin_are_accepted_as_distance_accepts_them() {
    // normals through the origin: the normal columns have no torque about it, the tangential
    // ones a torque of the contacts' distance, 1e101 (once refused for "friction")
    let g = issue_grasp(1.0);
    assert!(g.distance(Criterion::W1).force_closure);
    for (lambda, exact) in [(2f64.powi(336), true), (1e101, false), (1e200, false)] {
        let big = issue_grasp(lambda);
        assert!(big.distance(Criterion::W1).force_closure);
        // a length unit λ times smaller: torques times λ, forces and t unchanged
        let w = [
            LOAD[0],
            LOAD[1],
            LOAD[2],
            LOAD[3] * lambda,
            LOAD[4] * lambda,
            LOAD[5] * lambda,
        ];
        for crit in [Criterion::W1, Criterion::WM] {
            let r1 = g.ray(&LOAD, None, crit).unwrap();
            let r = big.ray(&w, None, crit).unwrap();
            if exact {
                assert_eq!(r.t, r1.t, "{crit} λ = {lambda:e}");
            } else {
                assert!(
                    agree(r.t, r.gap, r1.t, r1.gap),
                    "{crit} λ = {lambda:e}: {} vs {}",
                    r.t,
                    r1.t
                );
            }
        }
        let f1 = g.contact_forces(&LOAD, None, ForceObjective::Max).unwrap();
        let f = big.contact_forces(&w, None, ForceObjective::Max).unwrap();
        assert!(
            f.feasible && agree(f.value, f.gap, f1.value, f1.gap),
            "λ = {lambda:e}"
        );
        let s = big
            .task_scale_wrenches(&[w], None, Criterion::W1, &DistanceOptions::default())
            .unwrap();
        assert!(s.scale > 0.0);
    }
}

#[test]
fn a_ray_that_overflows_names_the_load() {
    // t(w) = t(w/|w|)/|w|: at |w| = 1e-320 no f64 holds it
    let g = issue_grasp(1.0);
    let w = times(1e-320, &LOAD);
    let e = g.ray(&w, None, Criterion::W1).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(
        e.to_string().starts_with("w[2] must be large enough"),
        "{e}"
    );
    let e = g
        .task_scale_wrenches(&[LOAD, w], None, Criterion::W1, &DistanceOptions::default())
        .unwrap_err();
    assert!(e.to_string().starts_with("wrenches[1][2] must be"), "{e}");
    // the largest load there is needs more force than f64 holds
    let m = f64::MAX;
    let e = g
        .contact_forces(
            &[0.5 * m, -0.5 * m, m, 0.0, 0.0, 0.0],
            None,
            ForceObjective::Sum,
        )
        .unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(
        e.to_string().starts_with("w_ext[2] must be small enough"),
        "{e}"
    );
}

#[test]
fn planar_loads_scale_too() {
    let contacts = [
        ([1.0, 0.0], [-1.0, 0.0]),
        ([-1.0, 0.3], [1.0, 0.0]),
        ([0.2, 0.6], [0.0, -1.0]),
    ]
    .iter()
    .map(|(p, n)| PlanarContact::pcwf(Vector2::from(*p), Vector2::from(*n), 0.5).unwrap())
    .collect();
    let g = PlanarGrasp::new(contacts, TorqueFrame::Invariant).unwrap();
    let w = [0.2, -0.4, 0.1];
    let r1 = g.ray(&w, None, Criterion::W1).unwrap();
    let f1 = g.contact_forces(&w, None, ForceObjective::Sum).unwrap();
    assert!(r1.t > 0.0 && f1.feasible);
    for k in [1e-300, 1e-200, 1e200, 1e300] {
        let r = g.ray(&w.map(|x| x * k), None, Criterion::W1).unwrap();
        assert!(agree(r.t * k, r.gap * k, r1.t, r1.gap), "k = {k:e}");
        let f = g
            .contact_forces(&w.map(|x| x * k), None, ForceObjective::Sum)
            .unwrap();
        assert!(agree(f.value / k, f.gap / k, f1.value, f1.gap), "k = {k:e}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// Log-uniform loads from 1e-300 to 1e300 on random grasps of every contact kind, against
    /// the same load direction at `|w| = 1`.
    #[test]
    fn every_load_size_is_unit_consistent(
        seed in 0u64..1000,
        kind in 0usize..4,
        dir in prop::array::uniform6(-1.0..1.0f64),
        log_k in -300.0..300.0f64,
        pow in -990i32..900,
        crit in 0usize..2,
    ) {
        prop_assume!(dir.iter().any(|x| x.abs() > 0.1));
        let kind = KINDS[kind];
        let (crit, obj) = [(Criterion::W1, ForceObjective::Sum), (Criterion::WM, ForceObjective::Max)][crit];
        let g = closure_grasp(seed, kind);
        let r1 = g.ray(&dir, None, crit).unwrap();
        let f1 = g.contact_forces(&dir, None, obj).unwrap();
        prop_assert!(r1.t > 0.0 && f1.feasible);
        let k = 10f64.powf(log_k);
        let r = g.ray(&times(k, &dir), None, crit).unwrap();
        prop_assert!(agree(r.t * k, r.gap * k, r1.t, r1.gap), "k = {:e}: {} vs {}", k, r.t * k, r1.t);
        let f = g.contact_forces(&times(k, &dir), None, obj).unwrap();
        prop_assert!(f.feasible);
        prop_assert!(agree(f.value / k, f.gap / k, f1.value, f1.gap), "k = {:e}: {} vs {}", k, f.value / k, f1.value);
        // a power of two: the same bits
        let k = 2f64.powi(pow);
        let r = g.ray(&times(k, &dir), None, crit).unwrap();
        prop_assert_eq!(r.t, r1.t / k);
        let f = g.contact_forces(&times(k, &dir), None, obj).unwrap();
        prop_assert_eq!(f.value, f1.value * k);
    }
}

#[test]
fn an_ellipsoid_so_small_that_its_scale_overflows_names_its_entry() {
    let g = issue_grasp(1.0);
    let opts = DistanceOptions::default();
    let t = DMatrix::<f64>::identity(6, 6) * 1e-320;
    let e = g
        .task_scale_ellipsoid(&t, None, Criterion::W1, &opts)
        .unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(
        e.to_string()
            .starts_with("ellipsoid[0] must be large enough"),
        "{e}"
    );
}

#[test]
fn a_torque_no_float_holds_names_the_contact() {
    // a grasp near f64::MAX is accepted (its invariant frame is about its own centroid), but
    // about the far side of the origin its torques are not representable
    let p = [
        [1.0, 0.0, 0.0],
        [1.2, 0.3, 0.0],
        [1.1, -0.2, 0.3],
        [1.3, 0.1, -0.3],
    ];
    let contacts = p
        .iter()
        .map(|q| {
            SpatialContact::pcwf(Vector3::from(*q) * 1e308, Vector3::new(-1.0, 0.0, 0.0), 0.5)
                .unwrap()
        })
        .collect();
    let g = SpatialGrasp::new(contacts, TorqueFrame::Invariant).unwrap();
    let e = g
        .ray(&LOAD, Some(Vector3::new(-1e308, 0.0, 0.0)), Criterion::W1)
        .unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(
        e.to_string()
            .starts_with("contacts[0] must be a distance from `about`"),
        "{e}"
    );
}
