//! The certificate of `d(0, W)` (ZQ eqs. 8, 36–37) on the families where it was once false:
//! coaxial and nearly coaxial soft-finger pairs, huge torsion coefficients, grasps far from the
//! origin, and grasps on the force-closure boundary. Each value is checked against a bound that
//! does not come from the search:
//!
//! * an analytic value (coaxial pairs at small `μ`: `d(0, W_c^M) = −√2 μR`,
//!   `d(0, W_c^1) = −μR/√2`, the lateral force that one finger's friction alone resists);
//! * the set's growth with `μ_s` (`W(μ_s) ⊂ W(μ_s')` for `μ_s < μ_s'`, eqs. 3–4, so the value at
//!   the larger coefficient lies below the bound at the smaller one) and `q` at pure force
//!   directions, where no torsion enters;
//! * sampled directions (every `q(u)` is a lower bound of the maximum, so none may exceed
//!   `bound`, and `d`, the maximum found, may not lie far below the best of them);
//! * the same grasp re-centred, rotated and rescaled (Theorem 1);
//! * `W_c^1 ⊂ W_c^M ⊂ m·W_c^1`: both criteria agree on force closure.
//!
//! The default run draws `CERT_CASES` (default 24) grasps per family; the long sweep is
//! `CERT_CASES=2000 cargo test --release --test wrench certificate::` (about ten minutes).
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Rotation3, Unit, Vector3, Vector6};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("CERT_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(24)
}

fn soft(p: Vector3<f64>, n: Vector3<f64>, mu: f64, mu_s: f64, ellipse: bool) -> SpatialContact {
    if ellipse {
        SpatialContact::sfce(p, n, mu, mu_s).unwrap()
    } else {
        SpatialContact::sfcl(p, n, mu, mu_s).unwrap()
    }
}

fn grasp(cs: Vec<SpatialContact>) -> SpatialGrasp {
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

/// The grasp's answer and the checks every answer must pass: `d` attained at `u`, the
/// interval ordered, `certified` meaning what it says, force closure the sign of `d`.
fn solve(g: &SpatialGrasp, c: Criterion, tol: f64) -> Distance<6> {
    let r = g.distance_with(
        c,
        &DistanceOptions {
            tol,
            ..Default::default()
        },
    );
    assert!(r.d.is_finite() && r.bound.is_finite(), "{c:?}: {r:?}");
    assert!(r.d <= r.bound, "{c:?}: {r:?}");
    if r.certified {
        assert!(r.bound - r.d <= tol * r.d.abs(), "{c:?}: {r:?}");
    }
    assert_eq!(r.force_closure, r.d < 0.0, "{c:?}: {r:?}");
    if r.d != 0.0 {
        let (q, _) = g.objective(&r.u, c, Cone::Exact);
        // to rounding: of the value, and of the set's size (W_c^1 splits SFCl bicones into
        // their pieces, whose support values round differently)
        let size = 4.0 * g.length_scale() * g.contacts().len() as f64;
        assert!(
            (q - r.d).abs() <= 1e-9 * r.d.abs() + 1e-13 * size,
            "{c:?}: d = {} is not attained: q(u*) = {q}",
            r.d
        );
    }
    r
}

/// Directions around the worst one and at random: none may exceed `bound`, and `d` may not lie
/// below the best of them by more than the certificate's width.
fn check_samples(g: &SpatialGrasp, c: Criterion, r: &Distance<6>, seed: u64) {
    let mut s = seed | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let scale = r.d.abs().max(r.bound.abs());
    let mut best = f64::NEG_INFINITY;
    for k in 0..400 {
        let spread = [1.0, 1e-2, 1e-4, 1e-6][k % 4];
        let mut u = if k < 40 { Vector6::zeros() } else { r.u };
        for i in 0..6 {
            u[i] += spread * next();
        }
        if u.norm() == 0.0 {
            continue;
        }
        let u = u.normalize();
        let (q, _) = g.objective(&u, c, Cone::Exact);
        best = best.max(q);
        assert!(
            q <= r.bound + 1e-9 * scale,
            "{c:?}: q(u) = {q} above bound {} (d = {})",
            r.bound,
            r.d
        );
    }
    let width = if r.certified {
        r.bound - r.d
    } else {
        (r.bound - r.d).max(0.0)
    };
    assert!(
        r.d >= best - width - 1e-9 * scale,
        "{c:?}: d = {} below a sampled value {best}",
        r.d
    );
}

fn rotation(axis: [f64; 3], angle: f64) -> Rotation3<f64> {
    let a = Vector3::from(axis);
    if a.norm() < 1e-3 {
        Rotation3::identity()
    } else {
        Rotation3::from_axis_angle(&Unit::new_normalize(a), angle)
    }
}

/// The normal `n` turned by `angle` about an axis across it.
fn tilted(n: Vector3<f64>, angle: f64, phase: f64) -> Vector3<f64> {
    let a = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let p = n.cross(&a).normalize();
    let q = n.cross(&p);
    let axis = p * phase.cos() + q * phase.sin();
    Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle) * n
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    /// Coaxial soft pairs (a parallel jaw squeezing along its axis) in any frame and unit, over
    /// μ from 1e-8 to 1: certified, above every sampled value, and at μ ≤ 1e-4 the analytic
    /// value (to μ², the tilt of the friction rim it neglects).
    #[test]
    fn coaxial_soft_pairs_reach_the_analytic_value(
        log_mu in -8.0f64..0.0,
        half in 0.01f64..100.0,
        spin in 0.2f64..1.0,
        ellipse in any::<bool>(),
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in 0.0f64..6.3,
        shift in prop::array::uniform3(-10.0f64..10.0),
    ) {
        let mu = 10f64.powf(log_mu);
        let rot = rotation(axis, angle);
        let e = rot * Vector3::z();
        let o = Vector3::from(shift);
        let pair = |o: Vector3<f64>, e: Vector3<f64>| grasp(vec![
            soft(o + e * half, -e, mu, spin * half, ellipse),
            soft(o - e * half, e, mu, spin * half, ellipse),
        ]);
        // exactly coaxial on the z axis; the moved copy is so only to the rounding of its
        // coordinates, which moves a value of order μ by about ε(1 + |o|/R)/μ of itself
        let (g0, g) = (pair(Vector3::zeros(), Vector3::z()), pair(o, e));
        let moved = 1e-14 * (1.0 + o.norm() / half) / mu;
        for (c, want) in [
            (Criterion::WM, -(2f64.sqrt()) * mu * half),
            (Criterion::W1, -mu * half / 2f64.sqrt()),
        ] {
            let (r0, r) = (solve(&g0, c, 1e-4), solve(&g, c, 1e-4));
            prop_assert!(r0.certified && r0.force_closure, "{c:?}: {r0:?}");
            prop_assert!(r.force_closure, "{c:?}: {r:?}");
            if moved < 1e-6 {
                prop_assert!(r.certified, "{c:?}: {r:?}");
            }
            check_samples(&g0, c, &r0, log_mu.to_bits());
            check_samples(&g, c, &r, log_mu.to_bits());
            // the two intervals overlap (each holds its grasp's value)
            let slack = (moved + 1e-9) * r0.d.abs();
            prop_assert!(r.d <= r0.bound + slack && r0.d <= r.bound + slack, "{c:?}: {r:?} vs {r0:?}");
            if mu <= 1e-4 {
                let slack = 2e-8 * want.abs();
                prop_assert!(r0.d <= want + slack && want <= r0.bound + slack, "{c:?}: {want} not in {r0:?}");
            }
        }
    }

    /// Soft pairs whose normals miss antiparallel by 1e-9…1e-5 rad: the answer within the
    /// tilt of the exactly coaxial one, certified at the default width, attained, above every
    /// sampled value, and an overlapping interval in a rotated, shifted and rescaled frame.
    #[test]
    fn nearly_coaxial_soft_pairs_are_solved(
        log_tilt in -9.0f64..-5.0,
        phases in prop::array::uniform2(0.0f64..6.3),
        mu in 0.05f64..1.0,
        spin in 0.05f64..0.5,
        ellipse in any::<bool>(),
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in 0.0f64..6.3,
        unit in 0.01f64..100.0,
    ) {
        let tilt = 10f64.powf(log_tilt);
        let (p, n) = (Vector3::new(1.3, 0.0, 0.0), Vector3::new(-1.0, 0.0, 0.0));
        let exact = grasp(vec![soft(p, n, mu, spin, ellipse), soft(-p, -n, mu, spin, ellipse)]);
        let near = vec![
            soft(p, tilted(n, tilt, phases[0]), mu, spin, ellipse),
            soft(-p, tilted(-n, 2.0 * tilt, phases[1]), mu, spin, ellipse),
        ];
        let rot = rotation(axis, angle);
        let moved: Vec<SpatialContact> = near
            .iter()
            .map(|c| soft(unit * (rot * c.point + Vector3::new(3.0, -1.0, 2.0)), rot * c.normal,
                           mu, spin * unit, ellipse))
            .collect();
        let (g, g2) = (grasp(near), grasp(moved));
        for c in [Criterion::W1, Criterion::WM] {
            let want = exact.distance_with(c, &DistanceOptions::audit()).d;
            let r = solve(&g, c, 1e-4);
            prop_assert!(r.force_closure, "{c:?}: {r:?}");
            // the neighbour's interval is about the tilt wide: certified at 1e-4 below 1e-7
            if tilt <= 1e-7 {
                prop_assert!(r.certified, "{c:?} tilt {tilt:e}: {r:?}");
            }
            prop_assert!((r.d - want).abs() <= 1e3 * tilt * want.abs(), "{c:?}: {} vs coaxial {want}", r.d);
            check_samples(&g, c, &r, 7 + log_tilt.to_bits());
            // d is a length in the invariant frame (Theorem 1): it scales with the unit
            let r2 = solve(&g2, c, 1e-4);
            let (d2, b2) = (r2.d / unit, r2.bound / unit);
            let slack = 1e-9 * r.d.abs();
            prop_assert!(d2 <= r.bound + slack && r.d <= b2 + slack,
                "{c:?}: disjoint intervals {r:?} {r2:?}");
        }
    }

    /// Four soft contacts on a sphere with μ_s from 1e-6 to 1e90: the set grows with μ_s, so
    /// the value at the larger coefficient lies below the bound at the smaller one and force
    /// closure persists; no value lies below the pure-force bound `−m R √(1+μ²)`; sampled
    /// directions stay below `bound`.
    #[test]
    fn huge_torsion_keeps_the_interval(
        dirs in prop::array::uniform4(prop::array::uniform3(-1.0f64..1.0)),
        mu in 0.1f64..1.0,
        log_spin in -6.0f64..90.0,
        ellipse in any::<bool>(),
    ) {
        let us: Vec<Vector3<f64>> = dirs.iter().map(|d| {
            let v = Vector3::from(*d);
            if v.norm() < 1e-2 { Vector3::z() } else { v.normalize() }
        }).collect();
        let make = |mu_s: f64| grasp(us.iter().map(|u| soft(1.3 * u, -u, mu, mu_s, ellipse)).collect());
        let (small, large) = (10f64.powf(log_spin - 3.0), 10f64.powf(log_spin));
        let (g0, g1) = (make(small), make(large));
        for c in [Criterion::W1, Criterion::WM] {
            let r0 = solve(&g0, c, 1e-4);
            let r1 = solve(&g1, c, 1e-4);
            prop_assert!(r1.d <= r0.bound + 1e-9 * r0.bound.abs(), "{c:?}: {r1:?} above {r0:?}");
            if r0.bound < 0.0 {
                prop_assert!(r1.force_closure, "{c:?}: lost force closure: {r0:?} {r1:?}");
            }
            let r_len = g1.length_scale();
            let floor = -(us.len() as f64) * r_len * (1.0 + mu * mu).sqrt();
            prop_assert!(r1.d >= floor * (1.0 + 1e-9), "{c:?}: d = {} below {floor}", r1.d);
            check_samples(&g1, c, &r1, log_spin.to_bits());
        }
    }

    /// Integer grasps far from the origin (offsets up to 2^60, every coordinate exact): the
    /// value of the same grasp at the origin, to the digits of the certificate.
    #[test]
    fn far_grasps_equal_their_recentred_copy(
        pts in prop::array::uniform4(prop::array::uniform3(-6i32..=6)),
        k in 20u32..=60,
        mu in 0.2f64..0.8,
    ) {
        let base: Vec<Vector3<f64>> = pts.iter().map(|p| Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64)).collect();
        prop_assume!(base.iter().all(|p| p.norm() > 0.5));
        // every coordinate a multiple of the offset's ulp, so that p + offset is exact
        let s = 2f64.powi(k.saturating_sub(48) as i32);
        let off = Vector3::new(2f64.powi(k as i32), 0.0, 0.0);
        let make = |shift: Vector3<f64>| grasp(base.iter().map(|p| {
            SpatialContact::pcwf(s * p + shift, -p.normalize(), mu).unwrap()
        }).collect());
        let (g0, g1) = (make(Vector3::zeros()), make(off));
        for c in [Criterion::W1, Criterion::WM] {
            let (r0, r1) = (solve(&g0, c, 1e-4), solve(&g1, c, 1e-4));
            prop_assert_eq!(r0.force_closure, r1.force_closure);
            prop_assert!((r0.d - r1.d).abs() <= 1e-9 * r0.d.abs().max(1e-12), "{c:?}: {r0:?} vs {r1:?}");
        }
    }

    /// Force closure is one answer for both criteria, on grasps on or near the boundary: pairs
    /// at μ = tan θ of their offset angle θ (the edge of force closure), in any frame and at
    /// lengths from 1e-6 to 1e7.
    #[test]
    fn force_closure_does_not_depend_on_the_criterion(
        theta in 0.05f64..1.2,
        nudge in -1e-6f64..1e-6,
        kind in 0u8..4,
        axis in prop::array::uniform3(-1.0f64..1.0),
        angle in 0.0f64..6.3,
        log_len in -6.0f64..7.0,
        spin in 1e-3f64..1.0,
    ) {
        let len = 10f64.powf(log_len);
        let rot = rotation(axis, angle);
        // contacts at (±1, ∓tan θ·…): the line between them makes angle θ with the normals
        let (p0, p1) = (Vector3::new(1.0, theta.tan(), 0.0), Vector3::new(-1.0, -theta.tan(), 0.0));
        let n = Vector3::new(-1.0, 0.0, 0.0);
        let mu = theta.tan() * (1.0 + nudge);
        let model = match kind {
            0 => ContactModel::Pcwf { mu },
            1 => ContactModel::Sfcl { mu, mu_s: spin * len },
            _ => ContactModel::Sfce { mu, mu_s: spin * len },
        };
        let cs = vec![
            SpatialContact::new(len * (rot * p0), rot * n, model, None).unwrap(),
            SpatialContact::new(len * (rot * p1), -(rot * n), model, None).unwrap(),
        ];
        let g = grasp(cs);
        let (r1, rm) = (solve(&g, Criterion::W1, 1e-4), solve(&g, Criterion::WM, 1e-4));
        prop_assert_eq!(r1.force_closure, rm.force_closure, "{:?} {:?}", r1, rm);
    }
}

/// The grasps, each once: the values an independent check found.
#[test]
fn the_reported_grasps() {
    // a coaxial SFCl pair at μ = 2e-7: −R√2μ
    let e = Vector3::z();
    let g = grasp(vec![
        soft(0.6 * e, -e, 2e-7, 0.08, false),
        soft(-0.6 * e, e, 2e-7, 0.08, false),
    ]);
    let r = solve(&g, Criterion::WM, 1e-4);
    assert!((r.d + 0.6 * 2f64.sqrt() * 2e-7).abs() < 1e-15, "{r:?}");
    // SFCe at μ_s = 1e12 is force closure (it is at μ_s = 0.3 already)
    let us = [
        [
            0.14043306774407774,
            -0.03205735100026989,
            -0.9895710584545371,
        ],
        [
            -0.6176972844814203,
            -0.7613108834516373,
            0.19711875477073923,
        ],
        [0.341211676465927, 0.8511144095373768, 0.39897224680565707],
        [0.512708530386143, -0.8505589894608412, -0.11695883171712282],
    ];
    for mu_s in [0.3, 1e8, 1e11, 1e12] {
        let g = grasp(
            us.iter()
                .map(|u| {
                    let u = Vector3::from(*u);
                    SpatialContact::sfce(1.3 * u, -u, 0.4, mu_s).unwrap()
                })
                .collect(),
        );
        let r = solve(&g, Criterion::W1, 1e-4);
        assert!(
            r.force_closure && r.certified && r.bound <= -0.36,
            "{mu_s}: {r:?}"
        );
        let r = solve(&g, Criterion::WM, 1e-4);
        assert!(
            r.force_closure && r.d >= -4.0 * 1.3 * (1.0f64 + 0.16).sqrt(),
            "{mu_s}: {r:?}"
        );
    }
    // 4 PCwF offset by 2^53: the value of the grasp at the origin
    let pts = [[4., 0., 0.], [-4., 2., 0.], [0., 6., 2.], [2., -6., -4.]];
    let make = |off: f64| {
        grasp(
            pts.iter()
                .map(|p| {
                    let p = Vector3::from(*p);
                    SpatialContact::pcwf(p + Vector3::new(off, 0.0, 0.0), -p.normalize(), 0.5)
                        .unwrap()
                })
                .collect(),
        )
    };
    let (r0, r1) = (
        solve(&make(0.0), Criterion::W1, 1e-4),
        solve(&make(2f64.powi(53)), Criterion::W1, 1e-4),
    );
    assert_eq!(r0.d, r1.d);
    assert!((r0.d + 0.977617).abs() < 1e-6, "{r0:?}");
    // a near-coaxial SFCl pair: the optimum, certified
    let p = Vector3::new(1.3, 0.0, 0.0);
    let n = [
        Vector3::new(
            -0.999999999999955,
            2.9485986898153144e-07,
            5.5296090858137486e-08,
        ),
        Vector3::new(
            0.99999999999982,
            -5.897197379630364e-07,
            -1.1059218171627e-07,
        ),
    ];
    let g = grasp(vec![
        soft(p, n[0], 0.74, 0.25, false),
        soft(-p, n[1], 0.74, 0.25, false),
    ]);
    let r = solve(&g, Criterion::WM, 1e-4);
    assert!(r.certified && (r.d + 0.475755).abs() < 1e-6, "{r:?}");
    // the rotated, scaled SFCe pair 4e-17 outside force closure: one answer for both criteria
    let p = [
        Vector3::new(-468046.5600228445, -15112765.115938015, -2460042.2933983747),
        Vector3::new(-1382987.5913901795, -15673582.022092873, -4071396.787881625),
    ];
    let n = Vector3::new(-0.07936081782197245, -0.354725037711246, -0.931596483578262);
    let g = grasp(vec![
        soft(p[0], n, 0.4390372560846518, 52800.0, true),
        soft(p[1], -n, 0.4390372560846518, 52800.0, true),
    ]);
    let (r1, rm) = (
        solve(&g, Criterion::W1, 1e-4),
        solve(&g, Criterion::WM, 1e-4),
    );
    assert_eq!(r1.force_closure, rm.force_closure, "{r1:?} {rm:?}");
}
