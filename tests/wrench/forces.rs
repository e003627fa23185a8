//! Ray shooting and the least contact forces: the identities
//! `Σ f_n = 1/t_w1(−w_ext)`, `max f_n = 1/t_wm(−w_ext)` and `min_{‖w‖=1} t(w) = −d` (classic
//! frame about the same point), the balance residual, the exact cones of ZQ eqs. 1–4, frame
//! invariance and unit scaling, and the input errors.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Rotation3, Vector2, Vector3};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const KINDS: [ContactKind; 4] = ContactKind::ALL;
const CRITERIA: [Criterion; 2] = [Criterion::W1, Criterion::WM];

fn random_unit<const D: usize>(rng: &mut impl Rng) -> [f64; D] {
    loop {
        let v: [f64; D] = std::array::from_fn(|_| rng.random::<f64>() * 2.0 - 1.0);
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

/// `m` contacts on the faces of a box of half-sizes (1, 0.7, 0.5) centred at `c`, inward normals.
fn box_contacts(
    rng: &mut impl Rng,
    m: usize,
    kind: ContactKind,
    c: Vector3<f64>,
) -> Vec<SpatialContact> {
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
            SpatialContact::new(c + p, n, kind.spatial_model(mu, mu_s), None).unwrap()
        })
        .collect()
}

fn classic3(about: Vector3<f64>) -> TorqueFrame<Vector3<f64>> {
    TorqueFrame::Classic {
        origin: about,
        length: 1.0,
    }
}

/// A force-closure spatial grasp of `kind` (seeded), its torque point `about` and the grasp in
/// the classic frame about it.
fn closure_grasp(seed: u64, kind: ContactKind) -> (SpatialGrasp, Vector3<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let m = if kind == ContactKind::Fpc { 9 } else { 4 };
    for _ in 0..500 {
        let c = Vector3::from(random_unit::<3>(&mut rng)) * 2.0;
        let about = c + Vector3::from(random_unit::<3>(&mut rng)) * 0.3;
        let g = SpatialGrasp::new(box_contacts(&mut rng, m, kind, c), classic3(about)).unwrap();
        if g.distance(Criterion::W1).force_closure {
            return (g, about);
        }
    }
    panic!("no force-closure grasp of {kind}");
}

/// A force-closure planar grasp (rectangle of half-sizes (1, 0.6)) and its torque point.
fn closure_planar(seed: u64, kind: ContactKind) -> (PlanarGrasp, Vector2<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let m = if kind == ContactKind::Fpc { 6 } else { 3 };
    let half = [1.0, 0.6];
    for _ in 0..500 {
        let c = Vector2::from(random_unit::<2>(&mut rng)) * 2.0;
        let about = c + Vector2::from(random_unit::<2>(&mut rng)) * 0.3;
        let contacts = (0..m)
            .map(|i| {
                let (axis, sign) = ((i % 4) / 2, if i % 2 == 0 { 1.0 } else { -1.0 });
                let mut p = Vector2::zeros();
                for k in 0..2 {
                    p[k] = if k == axis {
                        sign * half[k]
                    } else {
                        (rng.random::<f64>() * 1.8 - 0.9) * half[k]
                    };
                }
                let mut n = Vector2::zeros();
                n[axis] = -sign;
                let model = kind.planar_model(0.2 + 0.5 * rng.random::<f64>()).unwrap();
                PlanarContact::new_indexed(i, c + p, n, model).unwrap()
            })
            .collect();
        let g = PlanarGrasp::new(
            contacts,
            TorqueFrame::Classic {
                origin: about,
                length: 1.0,
            },
        )
        .unwrap();
        if g.distance(Criterion::W1).force_closure {
            return (g, about);
        }
    }
    panic!("no planar force-closure grasp of {kind}");
}

/// `Σ_i (f_i, (r_i − about) × f_i + s_i n_i)`.
fn wrench_of(g: &SpatialGrasp, about: Vector3<f64>, f: &[Vector3<f64>], s: &[f64]) -> [f64; 6] {
    let mut w = [0.0; 6];
    for (i, c) in g.contacts().iter().enumerate() {
        let t = (c.point - about).cross(&f[i]) + c.normal * s[i];
        for k in 0..3 {
            w[k] += f[i][k];
            w[3 + k] += t[k];
        }
    }
    w
}

fn planar_wrench_of(g: &PlanarGrasp, about: Vector2<f64>, f: &[Vector2<f64>]) -> [f64; 3] {
    let mut w = [0.0; 3];
    for (c, f) in g.contacts().iter().zip(f) {
        let r = c.point - about;
        w[0] += f.x;
        w[1] += f.y;
        w[2] += r.x * f.y - r.y * f.x;
    }
    w
}

/// Every force in its cone (ZQ eqs. 1–4) to 1e-9 of its normal force; returns the `f_n`.
fn check_cones(g: &SpatialGrasp, f: &[Vector3<f64>], s: &[f64]) -> Vec<f64> {
    g.contacts()
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let fn_ = f[i].dot(&c.normal);
            let ft = (f[i] - c.normal * fn_).norm();
            let tol = 1e-9 * fn_.abs().max(1e-12);
            assert!(fn_ >= -1e-12, "contact {i}: f_n = {fn_}");
            let (mu, mu_s) = (c.model.mu(), c.model.mu_s());
            let used = match c.model {
                ContactModel::Fpc => ft,
                ContactModel::Pcwf { .. } => ft / mu,
                ContactModel::Sfcl { .. } => ft / mu + s[i].abs() / mu_s,
                ContactModel::Sfce { .. } => ((ft / mu).powi(2) + (s[i] / mu_s).powi(2)).sqrt(),
            };
            if !c.model.is_soft() {
                assert_eq!(s[i], 0.0, "contact {i}: spin of a hard contact");
            }
            if c.model == ContactModel::Fpc {
                assert!(ft <= tol, "contact {i}: FPC tangential force {ft}");
            } else {
                assert!(used <= fn_ + tol, "contact {i}: cone {used} > f_n {fn_}");
            }
            fn_
        })
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

fn neg<const D: usize>(w: &[f64; D]) -> [f64; D] {
    w.map(|x| -x)
}

#[test]
fn least_forces_are_the_inverse_of_the_ray_and_balance_the_load() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for (k, kind) in KINDS.into_iter().enumerate() {
        let (g, about) = closure_grasp(10 + k as u64, kind);
        for _ in 0..3 {
            let w_ext = random_unit::<6>(&mut rng).map(|x| x * 3.0);
            for (obj, crit) in [
                (ForceObjective::Sum, Criterion::W1),
                (ForceObjective::Max, Criterion::WM),
            ] {
                let cf = g.contact_forces(&w_ext, Some(about), obj).unwrap();
                let r = g.ray(&neg(&w_ext), Some(about), crit).unwrap();
                assert!(
                    cf.feasible && cf.solved && r.solved,
                    "{kind} {obj}: {cf:?} {r:?}"
                );
                assert!(
                    rel(cf.value, 1.0 / r.t) < 1e-7,
                    "{kind} {obj}: {} vs 1/{}",
                    cf.value,
                    r.t
                );
                assert!(cf.gap >= 0.0 && cf.gap < 1e-7 * cf.value && r.gap < 1e-7 * r.t);
                let fns = check_cones(&g, &cf.forces, &cf.spins);
                let v = match obj {
                    ForceObjective::Sum => fns.iter().sum::<f64>(),
                    ForceObjective::Max => fns.iter().copied().fold(0.0, f64::max),
                };
                assert!(rel(v, cf.value) < 1e-9);
                let res = wrench_of(&g, about, &cf.forces, &cf.spins);
                for i in 0..6 {
                    assert!(
                        (res[i] + w_ext[i]).abs() < 1e-7 * 3.0,
                        "{kind}: residual {res:?}"
                    );
                }
                // the ray's forces produce t·w and respect the bound
                let fr = check_cones(&g, &r.forces, &r.spins);
                let rw = wrench_of(&g, about, &r.forces, &r.spins);
                for i in 0..6 {
                    assert!((rw[i] + r.t * w_ext[i]).abs() < 1e-7 * r.t * 3.0);
                }
                match crit {
                    Criterion::W1 => assert!(fr.iter().sum::<f64>() <= 1.0 + 1e-12),
                    Criterion::WM => assert!(fr.iter().all(|&f| f <= 1.0 + 1e-12)),
                }
            }
        }
    }
}

#[test]
fn the_smallest_ray_is_the_inscribed_radius() {
    let exact = DistanceOptions {
        tol: AUDIT_TOL,
        ..Default::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for (k, kind) in KINDS.into_iter().enumerate() {
        let (g, about) = closure_grasp(20 + k as u64, kind);
        for crit in CRITERIA {
            let d = g.distance_with(crit, &exact);
            assert!(d.force_closure && d.certified, "{kind} {crit}: {d:?}");
            let u: [f64; 6] = (-d.u).into();
            let r = g.ray(&u, Some(about), crit).unwrap();
            assert!(
                rel(r.t, -d.d) < 1e-7,
                "{kind} {crit}: t(-u*) = {} vs -d = {}",
                r.t,
                -d.d
            );
            for _ in 0..12 {
                let w = random_unit::<6>(&mut rng);
                let t = g.ray(&w, Some(about), crit).unwrap().t;
                assert!(
                    t >= -d.d * (1.0 - 1e-7),
                    "{kind} {crit}: t = {t} < -d = {}",
                    -d.d
                );
            }
        }
    }
}

#[test]
fn planar_identities_hold_for_both_models() {
    let exact = DistanceOptions {
        tol: AUDIT_TOL,
        ..Default::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for (k, kind) in [ContactKind::Fpc, ContactKind::Pcwf]
        .into_iter()
        .enumerate()
    {
        let (g, about) = closure_planar(30 + k as u64, kind);
        for (obj, crit) in [
            (ForceObjective::Sum, Criterion::W1),
            (ForceObjective::Max, Criterion::WM),
        ] {
            let d = g.distance_with(crit, &exact);
            let r = g.ray(&(-d.u).into(), Some(about), crit).unwrap();
            assert!(rel(r.t, -d.d) < 1e-7, "{kind} {crit}: {} vs {}", r.t, -d.d);
            let w_ext = random_unit::<3>(&mut rng);
            let cf = g.contact_forces(&w_ext, Some(about), obj).unwrap();
            let r = g.ray(&neg(&w_ext), Some(about), crit).unwrap();
            assert!(cf.feasible && rel(cf.value, 1.0 / r.t) < 1e-7);
            let res = planar_wrench_of(&g, about, &cf.forces);
            for i in 0..3 {
                assert!((res[i] + w_ext[i]).abs() < 1e-7);
            }
            for (c, f) in g.contacts().iter().zip(&cf.forces) {
                let fn_ = f.dot(&c.normal);
                let ft = f.dot(&c.tangent()).abs();
                assert!(fn_ >= -1e-12 && ft <= c.model.mu() * fn_ + 1e-9 * fn_ + 1e-15);
            }
            assert!(cf.spins.iter().all(|&s| s == 0.0));
        }
    }
}

#[test]
fn a_load_the_grasp_cannot_hold_is_infeasible_and_no_push_is_zero() {
    // two frictionless fingers pinching along x
    let c = vec![
        SpatialContact::fpc(Vector3::new(-1.0, 0.0, 0.0), Vector3::x()).unwrap(),
        SpatialContact::fpc(Vector3::new(1.0, 0.0, 0.0), -Vector3::x()).unwrap(),
    ];
    let g = SpatialGrasp::new(c, TorqueFrame::Invariant).unwrap();
    let cf = g
        .contact_forces(&[0.0, 1.0, 0.0, 0.0, 0.0, 0.0], None, ForceObjective::Sum)
        .unwrap();
    assert!(!cf.feasible && cf.value == f64::INFINITY && cf.gap == 0.0);
    assert!(cf.forces.iter().all(|f| *f == Vector3::zeros()));
    let r = g
        .ray(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0], None, Criterion::W1)
        .unwrap();
    assert_eq!(r.t, 0.0);
    assert!(r.forces.iter().all(|f| *f == Vector3::zeros()));
    let zero = g
        .contact_forces(&[0.0; 6], None, ForceObjective::Max)
        .unwrap();
    assert!(zero.feasible && zero.value == 0.0 && zero.gap == 0.0);
    // squeezing: along +x the left finger pushes with f_n = 1 under w1
    let r = g
        .ray(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], None, Criterion::W1)
        .unwrap();
    assert!(rel(r.t, 1.0) < 1e-9 && (r.forces[0] - Vector3::x()).norm() < 1e-9);
}

#[test]
fn a_nan_in_w_is_an_error_naming_w_and_the_index() {
    let (g, _) = closure_grasp(1, ContactKind::Pcwf);
    let e = g
        .ray(&[0.0, 1.0, f64::NAN, 0.0, 0.0, 0.0], None, Criterion::W1)
        .unwrap_err();
    assert!(
        matches!(e, graspq::GraspqError::NonFinite { ref item, index: 2, value } if item == "w" && value.is_nan()),
        "{e}"
    );
    let e = g
        .contact_forces(
            &[0.0, 0.0, 0.0, f64::INFINITY, 0.0, 0.0],
            None,
            ForceObjective::Sum,
        )
        .unwrap_err();
    assert!(
        matches!(e, graspq::GraspqError::NonFinite { ref item, index: 3, .. } if item == "w_ext"),
        "{e}"
    );
}

#[test]
fn a_zero_w_is_an_error_naming_w() {
    let (g, _) = closure_planar(2, ContactKind::Pcwf);
    let e = g.ray(&[0.0; 3], None, Criterion::WM).unwrap_err();
    assert!(
        matches!(e, graspq::GraspqError::OutOfRange { ref item, .. } if item == "w"),
        "{e}"
    );
}

#[test]
fn a_bad_about_is_an_error_naming_about() {
    let (g, _) = closure_grasp(3, ContactKind::Sfce);
    let about = Some(Vector3::new(0.0, f64::NAN, 0.0));
    let e = g
        .ray(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], about, Criterion::W1)
        .unwrap_err();
    assert!(
        matches!(e, graspq::GraspqError::NonFinite { ref item, index: 1, .. } if item == "about"),
        "{e}"
    );
    let e = g
        .contact_forces(&[1.0; 6], about, ForceObjective::Max)
        .unwrap_err();
    assert_eq!(e.kind(), "NonFinite");
}

/// The grasp moved by the rotation `rot` and translation `p`, lengths scaled by `lambda`
/// (`μ_s`, a length, converted).
fn moved(g: &SpatialGrasp, rot: &Rotation3<f64>, p: Vector3<f64>, lambda: f64) -> SpatialGrasp {
    let c = g
        .contacts()
        .iter()
        .map(|c| {
            SpatialContact::new(
                rot * c.point * lambda + p,
                rot * c.normal,
                c.model.with_length_scaled(lambda),
                Some(rot * c.tangent),
            )
            .unwrap()
        })
        .collect();
    SpatialGrasp::new(c, TorqueFrame::Invariant).unwrap()
}

/// Two answers of the same problem posed in two frames or units agree: to 1e-7 relative, or
/// within their solvers' reported gaps. The second matters for a ray that barely leaves the
/// origin (`t = 7e-6` for a frictionless grasp and a load it can hardly push along, seed 733):
/// clarabel's tolerance is relative to the problem's scale (order one), so such a `t` is
/// accurate to `gap ≈ 1e-11` absolute, 2e-6 of itself, and a change of unit that is not a power
/// of two (the scaling of the torque rows rounds to one) moves it within that gap.
fn agree(a: f64, gap_a: f64, b: f64, gap_b: f64) -> bool {
    rel(a, b) < 1e-7 || (a - b).abs() <= gap_a + gap_b
}

fn moved_wrench(w: &[f64; 6], rot: &Rotation3<f64>, lambda: f64) -> [f64; 6] {
    let f = rot * Vector3::new(w[0], w[1], w[2]);
    let t = rot * Vector3::new(w[3], w[4], w[5]) * lambda;
    [f.x, f.y, f.z, t.x, t.y, t.z]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn ray_and_forces_are_frame_invariant_and_scale_with_units(
        seed in 0u64..1000,
        kind in 0usize..4,
        axis in prop::array::uniform3(-1.0..1.0f64),
        angle in -3.0..3.0f64,
        shift in prop::array::uniform3(-5.0..5.0f64),
        log_lambda in -3.0..3.0f64,
        w in prop::array::uniform6(-1.0..1.0f64),
        crit in 0usize..2,
    ) {
        prop_assume!(w.iter().any(|x| x.abs() > 0.1));
        let kind = KINDS[kind];
        let (crit, obj) = [(Criterion::W1, ForceObjective::Sum), (Criterion::WM, ForceObjective::Max)][crit];
        let (g, about) = closure_grasp(seed, kind);
        let rot = Rotation3::new(Vector3::from(axis) * angle);
        let p = Vector3::from(shift);
        let t0 = g.ray(&w, Some(about), crit).unwrap();
        let f0 = g.contact_forces(&w, Some(about), obj).unwrap();
        prop_assert!(t0.t > 0.0 && f0.feasible);
        // rigid motion: contacts, about and wrench moved together
        let gm = moved(&g, &rot, p, 1.0);
        let am = rot * about + p;
        let wm = moved_wrench(&w, &rot, 1.0);
        let t1 = gm.ray(&wm, Some(am), crit).unwrap();
        let f1 = gm.contact_forces(&wm, Some(am), obj).unwrap();
        prop_assert!(agree(t1.t, t1.gap, t0.t, t0.gap), "{} vs {}", t1.t, t0.t);
        prop_assert!(agree(f1.value, f1.gap, f0.value, f0.gap), "{} vs {}", f1.value, f0.value);
        // change of length unit by λ: torques (and μ_s) times λ, t and forces unchanged
        let lambda = 10f64.powf(log_lambda);
        let gs = moved(&g, &Rotation3::identity(), Vector3::zeros(), lambda);
        let ws = moved_wrench(&w, &Rotation3::identity(), lambda);
        let t2 = gs.ray(&ws, Some(about * lambda), crit).unwrap();
        let f2 = gs.contact_forces(&ws, Some(about * lambda), obj).unwrap();
        prop_assert!(agree(t2.t, t2.gap, t0.t, t0.gap), "{} vs {}", t2.t, t0.t);
        prop_assert!(agree(f2.value, f2.gap, f0.value, f0.gap), "{} vs {}", f2.value, f0.value);
    }
}
