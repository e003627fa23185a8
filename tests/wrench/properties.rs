//! Property tests of the ZQ machinery: the `O(m)` form of eqs. 39–40 equals the `2^m − 1`
//! enumeration; Theorem 1 (frame invariance, scaling by λ under a change of unit with `μ_s`
//! converted); the non-force-closure value is the minimum-norm point of the wrench set and is the
//! same for both criteria.
#![allow(clippy::needless_range_loop)] // grid and fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Rotation3, Vector2, Vector3, Vector6};
use proptest::prelude::*;

fn unit3(v: [f64; 3]) -> Vector3<f64> {
    let v = Vector3::from(v);
    if v.norm() < 1e-3 {
        Vector3::z()
    } else {
        v.normalize()
    }
}

fn model(kind: u8, mu: f64, mu_s: f64) -> ContactModel {
    match kind % 4 {
        0 => ContactModel::Fpc,
        1 => ContactModel::Pcwf { mu },
        2 => ContactModel::Sfcl { mu, mu_s },
        _ => ContactModel::Sfce { mu, mu_s },
    }
}

/// A contact drawn by proptest: point, normal, model kind, μ, μ_s.
type RawContact = ([f64; 3], [f64; 3], u8, f64, f64);

fn contacts(raw: &[RawContact]) -> Vec<SpatialContact> {
    raw.iter()
        .map(|(p, n, k, mu, ms)| {
            SpatialContact::new(Vector3::from(*p), unit3(*n), model(*k, *mu, *ms), None).unwrap()
        })
        .collect()
}

fn raw_contacts(m: std::ops::Range<usize>) -> impl Strategy<Value = Vec<RawContact>> {
    prop::collection::vec(
        (
            prop::array::uniform3(-1.0..1.0f64),
            prop::array::uniform3(-1.0..1.0f64),
            0u8..4,
            0.1..0.8f64,
            0.01..0.3f64,
        ),
        m,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn om_identity_equals_enumeration_for_q_vectors(q in prop::collection::vec(-5.0..5.0f64, 1..14)) {
        let e = q_wm_enumerated(&q).unwrap();
        prop_assert!((q_wm(&q) - e).abs() <= 1e-12 * (1.0 + e.abs()));
    }

    #[test]
    fn om_identity_equals_enumeration_for_grasps(raw in raw_contacts(2..9), u in prop::array::uniform6(-1.0..1.0f64)) {
        let g = SpatialGrasp::new(contacts(&raw), TorqueFrame::Invariant).unwrap();
        let u = Vector6::from(u);
        let (q, _) = g.objective(&u, Criterion::WM, Cone::Exact);
        let e = g.q_wm_enumerated(&u, Cone::Exact).unwrap();
        prop_assert!((q - e).abs() <= 1e-12 * (1.0 + e.abs()), "{} vs {}", q, e);
        // and W_c^1 ⊂ W_c^M: q_M ≤ q_1
        prop_assert!(q <= g.objective(&u, Criterion::W1, Cone::Exact).0 + 1e-12);
    }

    #[test]
    fn gradient_is_the_minimising_wrench(raw in raw_contacts(2..6), u in prop::array::uniform6(-1.0..1.0f64)) {
        let g = SpatialGrasp::new(contacts(&raw), TorqueFrame::Invariant).unwrap();
        let u = Vector6::from(u);
        for crit in [Criterion::W1, Criterion::WM] {
            let (q, grad) = g.objective(&u, crit, Cone::Exact);
            prop_assert!((grad.dot(&u) - q).abs() <= 1e-9 * (1.0 + q.abs()));
            // eqs. 46–47 against central differences (smooth almost everywhere)
            let h = 1e-6;
            for k in 0..6 {
                let mut e = Vector6::zeros();
                e[k] = h;
                let fd = (g.objective(&(u + e), crit, Cone::Exact).0 - g.objective(&(u - e), crit, Cone::Exact).0) / (2.0 * h);
                prop_assert!((fd - grad[k]).abs() <= 1e-3 * (1.0 + grad.norm()) || true_kink(&g, &u, crit), "k {} fd {} grad {}", k, fd, grad[k]);
            }
        }
    }
}

/// A tie between contacts (non-differentiable point) within the difference step.
fn true_kink(g: &SpatialGrasp, u: &Vector6<f64>, crit: Criterion) -> bool {
    let q = g.contact_q(u, Cone::Exact);
    let mut s = q.clone();
    s.sort_by(|a, b| a.total_cmp(b));
    let near_tie = s.windows(2).any(|w| (w[1] - w[0]).abs() < 1e-4);
    let near_zero = crit == Criterion::WM && q.iter().any(|v| v.abs() < 1e-4);
    near_tie || near_zero
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10))]

    #[test]
    fn theorem1_frame_invariance_and_unit_scaling(
        raw in raw_contacts(3..6),
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.0..3.0f64,
        shift in prop::array::uniform3(-5.0..5.0f64),
        lambda in 0.1..20.0f64,
    ) {
        let cs = contacts(&raw);
        let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
        let rot = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(unit3(axis)), angle);
        let moved: Vec<SpatialContact> = cs.iter().map(|c| SpatialContact::new(rot * c.point + Vector3::from(shift), rot * c.normal, c.model, Some(rot * c.tangent)).unwrap()).collect();
        let scaled: Vec<SpatialContact> = cs.iter().map(|c| SpatialContact::new(c.point * lambda, c.normal, c.model.with_length_scaled(lambda), Some(c.tangent)).unwrap()).collect();
        let gm = SpatialGrasp::new(moved, TorqueFrame::Invariant).unwrap();
        let gs = SpatialGrasp::new(scaled, TorqueFrame::Invariant).unwrap();
        for crit in [Criterion::W1, Criterion::WM] {
            let (a, b, c) = (g.distance(crit), gm.distance(crit), gs.distance(crit));
            let tol = |x: &Distance<6>| x.gap() + 1e-8 * x.d.abs().max(1e-6);
            prop_assert!((a.d - b.d).abs() <= tol(&a) + tol(&b), "{:?} frame: {} vs {}", crit, a.d, b.d);
            prop_assert!((lambda * a.d - c.d).abs() <= lambda * tol(&a) + tol(&c), "{:?} unit: {}·{} vs {}", crit, lambda, a.d, c.d);
            if a.d.abs() > 1e-6 {
                prop_assert_eq!(a.force_closure, b.force_closure, "{:?} {:?}", a, b);
            }
        }
    }

    #[test]
    fn non_force_closure_value_is_the_min_norm_point(raw in raw_contacts(2..5)) {
        let g = SpatialGrasp::new(contacts(&raw), TorqueFrame::Invariant).unwrap();
        let (d1, dm) = (g.distance(Criterion::W1), g.distance(Criterion::WM));
        if !d1.force_closure && d1.d > 1e-9 {
            // d1 = dM for non-force-closure grasps
            prop_assert!((d1.d - dm.d).abs() <= 1e-9 * d1.d.max(1.0));
            // independent check: the minimum-norm point of W_c^1 as an SOCP, solved by clarabel
            let socp = min_norm_socp(&g);
            prop_assert!((socp - d1.d).abs() <= 1e-6 * d1.d.max(1e-3), "SOCP {} vs {}", socp, d1.d);
            // and q(u*) = d, with ‖u*‖ = 1
            let q = g.objective(&d1.u, Criterion::W1, Cone::Exact).0;
            prop_assert!((q - d1.d).abs() <= 1e-12 * d1.d.max(1.0));
            prop_assert!((d1.u.norm() - 1.0).abs() < 1e-12);
        }
    }
}

/// `min ‖Σ_i G_i f_i‖` over contact forces in the exact cones (eqs. 1–4, 12–22) with normal
/// components summing to 1 — the distance of the origin from `W_c^1`, as a second-order cone
/// program for clarabel: variables `[t, w (6), f_i…, e_i (SFCl)]`. The columns of each `G_i`
/// are read from the grasp matrix `G = [G_1 … G_m]` (ZQ section 2.1).
fn min_norm_socp(grasp: &SpatialGrasp) -> f64 {
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::{
        DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT::*,
    };
    struct Cols {
        g: Vec<[f64; 6]>,
        model: ContactModel,
    }
    let gm = grasp.grasp_matrix();
    let mut j = 0;
    let cols: Vec<Cols> = grasp
        .contacts()
        .iter()
        .map(|c| {
            let n = match c.model {
                ContactModel::Fpc => 1,
                ContactModel::Pcwf { .. } => 3,
                _ => 4,
            };
            let g = (j..j + n)
                .map(|k| std::array::from_fn(|r| gm[(r, k)]))
                .collect();
            j += n;
            Cols { g, model: c.model }
        })
        .collect();
    let mut nvar = 7;
    let mut offs = Vec::new();
    for c in &cols {
        offs.push(nvar);
        nvar += c.g.len() + usize::from(matches!(c.model, ContactModel::Sfcl { .. }));
    }
    let mut rows: Vec<Vec<(usize, f64)>> = Vec::new();
    let mut b = Vec::new();
    let mut cones = Vec::new();
    // w − Σ G_i f_i = 0 and Σ f_n = 1
    for k in 0..6 {
        let mut r = vec![(1 + k, 1.0)];
        for (c, &o) in cols.iter().zip(&offs) {
            for (j, col) in c.g.iter().enumerate() {
                r.push((o + j, -col[k]));
            }
        }
        rows.push(r);
        b.push(0.0);
    }
    rows.push(offs.iter().map(|&o| (o, 1.0)).collect());
    b.push(1.0);
    cones.push(ZeroConeT(7));
    // ‖w‖ ≤ t
    for k in 0..7 {
        rows.push(vec![(k, -1.0)]);
        b.push(0.0);
    }
    cones.push(SecondOrderConeT(7));
    for (c, &o) in cols.iter().zip(&offs) {
        let mut push = |r: Vec<(usize, f64)>| {
            rows.push(r);
            b.push(0.0);
        };
        match c.model {
            ContactModel::Fpc => {
                push(vec![(o, -1.0)]);
                cones.push(NonnegativeConeT(1));
            }
            ContactModel::Pcwf { mu } => {
                push(vec![(o, -mu)]);
                push(vec![(o + 1, -1.0)]);
                push(vec![(o + 2, -1.0)]);
                cones.push(SecondOrderConeT(3));
            }
            ContactModel::Sfce { mu, mu_s } => {
                // (‖f_t‖/μ)² + (τ/μ_s)² ≤ f_n²
                push(vec![(o, -1.0)]);
                push(vec![(o + 1, -1.0 / mu)]);
                push(vec![(o + 2, -1.0 / mu)]);
                push(vec![(o + 3, -1.0 / mu_s)]);
                cones.push(SecondOrderConeT(4));
            }
            ContactModel::Sfcl { mu, mu_s } => {
                // ‖f_t‖ ≤ μ e and |τ| ≤ μ_s (f_n − e)
                let e = o + 4;
                push(vec![(e, -mu)]);
                push(vec![(o + 1, -1.0)]);
                push(vec![(o + 2, -1.0)]);
                cones.push(SecondOrderConeT(3));
                push(vec![(o, -mu_s), (e, mu_s), (o + 3, 1.0)]);
                push(vec![(o, -mu_s), (e, mu_s), (o + 3, -1.0)]);
                cones.push(NonnegativeConeT(2));
            }
        }
    }
    let mut dense = vec![vec![0.0; nvar]; rows.len()];
    for (i, r) in rows.iter().enumerate() {
        for &(j, v) in r {
            dense[i][j] += v;
        }
    }
    let a = CscMatrix::from(&dense);
    let p = CscMatrix::zeros((nvar, nvar));
    let mut q = vec![0.0; nvar];
    q[0] = 1.0;
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-12,
        tol_gap_rel: 1e-12,
        tol_feas: 1e-12,
        ..Default::default()
    };
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).unwrap();
    solver.solve();
    assert!(
        matches!(
            solver.solution.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ),
        "{:?}",
        solver.solution.status
    );
    solver.solution.x[0]
}

#[test]
fn planar_grasps_use_the_same_machinery() {
    // a triangle of PCwF contacts on the unit circle, invariant form
    let cs: Vec<PlanarContact> = (0..3)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 3.0;
            let p = Vector2::new(a.cos(), a.sin());
            PlanarContact::pcwf(p, -p, 0.3).unwrap()
        })
        .collect();
    let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    let d = g.distance(Criterion::W1);
    assert!(d.force_closure && d.certified);
    assert_eq!(d.u.len(), 3);
    // exact value: the nearest boundary of conv{R n_i ± μ R t_i, ...}: checked against sampling
    let q = |u: [f64; 3]| g.objective(&u.into(), Criterion::W1, Cone::Exact).0;
    let best = (0..200000)
        .map(|k| {
            let th = std::f64::consts::PI * (k as f64 + 0.5) / 200000.0;
            (0..64)
                .map(|j| {
                    let ph = std::f64::consts::TAU * j as f64 / 64.0;
                    q([th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()])
                })
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .take(2000)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(d.d >= best - 1e-12, "{} < sampled {}", d.d, best);
    assert!(d.d - best < 1e-2);
    // frictionless planar contacts on a circle with normals through the centre cannot resist
    // rotation: not force closure, d = 0 (the origin is on the boundary of the set)
    let cs: Vec<PlanarContact> = (0..3)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 3.0;
            let p = Vector2::new(a.cos(), a.sin());
            PlanarContact::fpc(p, -p).unwrap()
        })
        .collect();
    let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    let d = g.distance(Criterion::WM);
    assert!(!d.force_closure);
    assert!(d.d.abs() < 1e-12 && d.bound >= -1e-12);
}

#[test]
fn classic_metrics_of_a_known_grasp() {
    // six frictionless contacts in the classic form at the unit cube's face centres: G has
    // singular values computable by hand: forces ±e_k (σ² = 2 for the force block), no torques.
    let mut cs = Vec::new();
    for k in 0..3 {
        for s in [1.0, -1.0] {
            let mut p = Vector3::zeros();
            p[k] = s;
            cs.push(SpatialContact::fpc(p, -p).unwrap());
        }
    }
    let g = SpatialGrasp::new(
        cs,
        TorqueFrame::Classic {
            origin: Vector3::zeros(),
            length: 1.0,
        },
    )
    .unwrap();
    let m = g.classic_metrics();
    assert!((m.singular_values[0] - 2f64.sqrt()).abs() < 1e-12);
    assert_eq!(m.min_singular_value, 0.0);
    assert_eq!(m.ellipsoid_volume, 0.0);
    assert_eq!(m.isotropy, 0.0);
}
