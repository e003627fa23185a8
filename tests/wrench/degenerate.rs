//! The promise of `d(0, W)` (ZQ eqs. 8, 36–37) on the grasps where it is hardest to keep:
//! flat wrench sets (two contacts, frictionless and `μ = 0` contacts, contacts on one line),
//! grasps whose origin lies on the boundary of `W`, coaxial soft fingers, extreme friction
//! coefficients and scales. In every random frame and at lengths from 1e-6 to 1e6:
//!
//! * `force_closure ⇔ d < 0`, and a boundary grasp has `d = 0` exactly, not force closure;
//! * `d = q(u*)` is attained and `q(u) ≤ bound` for every direction `u` (the interval holds);
//! * `certified ⇒ bound − d ≤ tol·|d|`;
//! * the same answer in every frame (to 1e-9 where certified; overlapping intervals always);
//! * `d` scales with the length unit (μ_s converted, Theorem 1), to 1e-9.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Rotation3, Unit, Vector3, Vector6};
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

fn contact(p: Vector3<f64>, n: Vector3<f64>, m: ContactModel) -> SpatialContact {
    SpatialContact::new(p, n, m, None).unwrap()
}

/// A rigid motion and a change of length unit, applied to contacts (μ_s is a length).
#[derive(Debug, Clone, Copy)]
struct Change {
    rot: Rotation3<f64>,
    shift: Vector3<f64>,
    scale: f64,
}

impl Change {
    fn apply(&self, cs: &[SpatialContact]) -> Vec<SpatialContact> {
        cs.iter()
            .map(|c| {
                SpatialContact::new(
                    self.scale * (self.rot * c.point + self.shift),
                    self.rot * c.normal,
                    c.model.with_length_scaled(self.scale),
                    Some(self.rot * c.tangent),
                )
                .unwrap()
            })
            .collect()
    }
}

fn change() -> impl Strategy<Value = Change> {
    (
        prop::array::uniform3(-1.0..1.0f64),
        -3.1..3.1f64,
        prop::array::uniform3(-10.0..10.0f64),
        -6.0..6.0f64,
    )
        .prop_map(|(axis, angle, shift, log_scale)| Change {
            rot: Rotation3::from_axis_angle(&Unit::new_normalize(unit3(axis)), angle),
            shift: Vector3::from(shift),
            scale: 10f64.powf(log_scale),
        })
}

fn audit() -> DistanceOptions {
    DistanceOptions::audit()
}

/// Every promise of the module docs for one grasp and its copy under `ch`, both criteria;
/// `boundary`: the grasp's origin lies on the boundary of `W` (so `d = 0`).
fn check(cs: &[SpatialContact], ch: &Change, boundary: bool) -> Result<(), TestCaseError> {
    let g = SpatialGrasp::new(cs.to_vec(), TorqueFrame::Invariant).unwrap();
    let h = SpatialGrasp::new(ch.apply(cs), TorqueFrame::Invariant).unwrap();
    let opts = audit();
    for crit in [Criterion::W1, Criterion::WM] {
        let a = g.distance_with(crit, &opts);
        let b = h.distance_with(crit, &opts);
        for (x, grasp) in [(&a, &g), (&b, &h)] {
            prop_assert_eq!(x.force_closure, x.d < 0.0, "{:?} {:?}", crit, x);
            prop_assert!(x.d <= x.bound, "{:?} {:?}", crit, x);
            if x.certified {
                prop_assert!(x.bound - x.d <= opts.tol * x.d.abs(), "{:?} {:?}", crit, x);
            }
            // d is attained at u* (to the rounding of a value of the set's size)
            let q_at = |u: &Vector6<f64>| grasp.objective(u, crit, Cone::Exact).0;
            let zero = 1e-11 * set_size(grasp);
            let q = q_at(&x.u);
            prop_assert!(
                (q - x.d).abs() <= zero.max(1e-12 * x.d.abs()),
                "{:?} q(u*) {} vs d {}",
                crit,
                q,
                x.d
            );
            // no direction beats the certified bound
            for k in 0..24 {
                let u = probe_direction(k, &x.u);
                prop_assert!(
                    q_at(&u) <= x.bound + zero,
                    "{:?} q(u) above bound {:?}",
                    crit,
                    x
                );
            }
            if boundary {
                prop_assert!(
                    x.d == 0.0 && x.bound == 0.0 && x.certified && !x.force_closure,
                    "{:?} {:?}",
                    crit,
                    x
                );
            }
        }
        // the same grasp in another frame and unit: b = λ a
        let la = ch.scale * a.d;
        let slack = 1e-11 * set_size(&h);
        prop_assert!(
            b.d <= ch.scale * a.bound + slack && la <= b.bound + slack,
            "{:?} intervals {:?} {:?}",
            crit,
            a,
            b
        );
        if a.certified && b.certified {
            prop_assert!(
                (b.d - la).abs() <= 1e-9 * la.abs() + slack,
                "{:?} {} vs λ·{}",
                crit,
                b.d,
                a.d
            );
        }
        prop_assert_eq!(
            a.force_closure,
            b.force_closure,
            "{:?} {:?} {:?}",
            crit,
            a,
            b
        );
    }
    Ok(())
}

/// The extent of the grasp's wrench columns (the size of its `W_c^1`).
fn set_size(g: &SpatialGrasp) -> f64 {
    g.radius(Criterion::W1, Cone::Exact)
}

/// Directions to test `q ≤ bound` at: the coordinate axes, both signs, and perturbations of `u*`.
fn probe_direction(k: usize, u: &Vector6<f64>) -> Vector6<f64> {
    if k < 12 {
        let mut e = Vector6::zeros();
        e[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
        return e;
    }
    let mut v = *u;
    let j = k - 12;
    v[j % 6] += if j < 6 { 1e-3 } else { -1e-2 };
    v.normalize()
}

/// A contact drawn by proptest: point, normal, model kind, μ, μ_s.
type Raw = ([f64; 3], [f64; 3], u8, f64, f64);

fn raw(points: prop::strategy::BoxedStrategy<[f64; 3]>) -> impl Strategy<Value = Raw> {
    (
        points,
        prop::array::uniform3(-1.0..1.0f64),
        0u8..4,
        prop_oneof![Just(0.0), 0.05..1.0f64],
        0.01..0.5f64,
    )
}

fn free_point() -> prop::strategy::BoxedStrategy<[f64; 3]> {
    prop::array::uniform3(-1.0..1.0f64).boxed()
}

fn built(raw: &[Raw]) -> Vec<SpatialContact> {
    raw.iter()
        .map(|(p, n, k, mu, ms)| contact(Vector3::from(*p), unit3(*n), model(*k, *mu, *ms)))
        .collect()
}

fn distinct(cs: &[SpatialContact]) -> bool {
    cs.iter().any(|c| (c.point - cs[0].point).norm() > 1e-3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn two_contacts(raw in prop::collection::vec(raw(free_point()), 2..3), ch in change()) {
        let cs = built(&raw);
        prop_assume!(distinct(&cs));
        check(&cs, &ch, false)?;
    }

    #[test]
    fn frictionless_and_rigid_contacts_with_soft_fingers(
        soft in prop::collection::vec((prop::array::uniform3(-1.0..1.0f64), prop::array::uniform3(-1.0..1.0f64), 2u8..4, 0.1..1.0f64, 0.01..0.5f64), 1..3),
        hard in prop::collection::vec((prop::array::uniform3(-1.0..1.0f64), prop::array::uniform3(-1.0..1.0f64), prop::bool::ANY), 1..4),
        ch in change(),
    ) {
        let mut cs = built(&soft);
        for (p, n, rigid) in hard {
            let m = if rigid { ContactModel::Pcwf { mu: 0.0 } } else { ContactModel::Fpc };
            cs.push(contact(Vector3::from(p), unit3(n), m));
        }
        prop_assume!(distinct(&cs));
        check(&cs, &ch, false)?;
    }

    #[test]
    fn coplanar_contacts(raw in prop::collection::vec(raw(prop::array::uniform2(-1.0..1.0f64).prop_map(|p| [p[0], p[1], 0.0]).boxed()), 3..6), ch in change()) {
        let cs = built(&raw);
        prop_assume!(distinct(&cs));
        check(&cs, &ch, false)?;
    }

    #[test]
    fn contacts_on_one_line(raw in prop::collection::vec(raw((-1.0..1.0f64).prop_map(|t| [t, 0.5 * t, -t]).boxed()), 2..5), ch in change()) {
        let cs = built(&raw);
        prop_assume!(distinct(&cs));
        check(&cs, &ch, false)?;
    }

    #[test]
    fn coaxial_contacts(
        ends in prop::collection::vec((-1.0..1.0f64, prop::bool::ANY, 0u8..4, 0.1..1.0f64, 0.01..0.5f64), 2..4),
        ch in change(),
    ) {
        // on the x axis with normals along it (parallel-jaw grasps squeezing along the axis,
        // soft fingers at the ends of a rod): a wrench set symmetric about the axis
        let cs: Vec<SpatialContact> = ends
            .iter()
            .map(|&(t, left, k, mu, ms)| {
                let n = if left { Vector3::x() } else { -Vector3::x() };
                contact(Vector3::new(t, 0.0, 0.0), n, model(k, mu, ms))
            })
            .collect();
        prop_assume!(distinct(&cs));
        check(&cs, &ch, false)?;
    }

    #[test]
    fn boundary_grasps(
        pushes in prop::collection::vec((prop::array::uniform2(-1.0..1.0f64), 0.0..1.5f64, 0u8..2), 4..7),
        ch in change(),
    ) {
        // An antipodal frictionless pair (the origin is the midpoint of its two wrenches) and
        // contacts all pushing along +z: W lies in {f_z ≥ 0} and holds the origin on its
        // boundary, so d = 0 exactly.
        let x = Vector3::x();
        let mut cs = vec![
            contact(x, -x, ContactModel::Fpc),
            contact(-x, x, ContactModel::Fpc),
        ];
        for (p, mu, k) in pushes {
            let m = if k == 0 { ContactModel::Fpc } else { ContactModel::Pcwf { mu } };
            cs.push(contact(Vector3::new(p[0], p[1], -1.0), Vector3::z(), m));
        }
        check(&cs, &ch, true)?;
    }
}

#[test]
fn an_antipodal_coulomb_pair_is_a_boundary_grasp_in_every_frame() {
    // ZQ eq. 8: two PCwF contacts cannot resist a torque about their axis, the origin lies in
    // the flat set, d = 0; earlier versions returned d = −0.7071 "certified" in this frame
    // and −1e−16 in a rotated one.
    let x = Vector3::x();
    let cs = vec![
        contact(x, -x, ContactModel::Pcwf { mu: 0.5 }),
        contact(-x, x, ContactModel::Pcwf { mu: 0.5 }),
    ];
    for ch in [
        Change {
            rot: Rotation3::identity(),
            shift: Vector3::zeros(),
            scale: 1.0,
        },
        Change {
            rot: Rotation3::from_euler_angles(0.3, -0.7, 1.1),
            shift: Vector3::new(0.2, 5.0, -3.0),
            scale: 7.3,
        },
    ] {
        let g = SpatialGrasp::new(ch.apply(&cs), TorqueFrame::Invariant).unwrap();
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance(crit);
            assert!(
                d.d == 0.0 && d.bound == 0.0 && d.certified && !d.force_closure,
                "{d:?}"
            );
        }
    }
}

#[test]
fn two_soft_fingers_at_the_ends_of_a_rod_have_the_closed_form_value() {
    // SFCl at (±1, 0, 0), normals ∓x, μ = 0.5, μ_s = 0.1 (R = 1). The weakest wrench mixes the
    // torque about the axis (spin: μ_s per unit of normal force) with a tangential force
    // (μ): h(θ) = max(μ_s cos θ, μ sin θ), least at tan θ = μ_s/μ, so
    // d(0, W_c^1) = −μ μ_s/√(μ² + μ_s²) = −1/√104. Force closure for both criteria (an earlier
    // version said W_c^1 was not).
    let x = Vector3::x();
    let m = ContactModel::Sfcl { mu: 0.5, mu_s: 0.1 };
    let cs = vec![contact(x, -x, m), contact(-x, x, m)];
    let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
    // W_c^1 splits each bicone into its disc and its two spin tips; the tips' moments lie along
    // the axis, so the pieces are still coaxial, and the two ends make the 4-D slice exact
    // (the 6-D and the 5-D polytopes stopped uncertified at 1e-10 after ~600 support points)
    for opts in [DistanceOptions::default(), audit()] {
        let w1 = g.distance_with(Criterion::W1, &opts);
        assert!(w1.force_closure && w1.bound < 0.0 && w1.certified, "{w1:?}");
        assert!((w1.d + 1.0 / 104f64.sqrt()).abs() < 1e-12, "{w1:?}");
        assert!(w1.iterations < 50, "{w1:?}");
    }
    let w1 = g.distance(Criterion::W1);
    for opts in [DistanceOptions::default(), audit()] {
        // it stopped at the 1000-point budget, uncertified, before the 4-D slice
        let wm = g.distance_with(Criterion::WM, &opts);
        assert!(wm.force_closure && wm.bound < 0.0 && wm.d <= w1.d, "{wm:?}");
        assert!(wm.certified && wm.iterations < 100, "{wm:?}");
    }
    // the elliptic law: the pure spin is the weakest wrench, d = −μ_s
    let m = ContactModel::Sfce { mu: 0.5, mu_s: 0.1 };
    let g = SpatialGrasp::new(
        vec![contact(x, -x, m), contact(-x, x, m)],
        TorqueFrame::Invariant,
    )
    .unwrap();
    let e = g.distance(Criterion::W1);
    assert!(e.certified && (e.d + 0.1).abs() < 1e-12, "{e:?}");
    assert!(g.distance(Criterion::WM).certified);
}

/// The regular tetrahedral grasp of the unit cube's alternate corners, normals inward.
fn tetrahedral(m: impl Fn(usize) -> ContactModel, s: f64) -> Vec<SpatialContact> {
    [
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ]
    .iter()
    .enumerate()
    .map(|(i, p)| {
        let p = Vector3::from(*p);
        contact(s * p, -p.normalize(), m(i))
    })
    .collect()
}

#[test]
fn extreme_friction_coefficients_keep_force_closure_and_honest_certificates() {
    // μ = 1e13: W is a hull of enormous discs, force closure with d ≈ −1.414 μ (it was reported
    // not force closure, "certified"); μ_s = 1e6: certified only when the gap is as narrow as
    // asked (it was "certified" with a gap 1000× tol·|d|).
    for mu in [1e6, 1e13] {
        let g = SpatialGrasp::new(
            tetrahedral(|_| ContactModel::Pcwf { mu }, 1.0),
            TorqueFrame::Invariant,
        )
        .unwrap();
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance(crit);
            assert!(d.force_closure && d.bound < 0.0, "{mu} {crit:?} {d:?}");
            assert!(!d.certified || d.gap() <= 1e-10 * d.d.abs(), "{d:?}");
        }
        let d = g.distance(Criterion::W1).d / mu;
        assert!((d + 2f64.sqrt()).abs() < 1e-6, "{mu}: d/μ = {d}");
    }
    let g = SpatialGrasp::new(
        tetrahedral(|_| ContactModel::Sfcl { mu: 0.5, mu_s: 1e6 }, 1.0),
        TorqueFrame::Invariant,
    )
    .unwrap();
    for tol in [1e-10, 1e-4] {
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance_with(crit, &DistanceOptions { tol, ..audit() });
            assert!(d.force_closure, "{d:?}");
            assert!(
                !d.certified || d.gap() <= tol * d.d.abs(),
                "{tol} {crit:?} {d:?}"
            );
            if tol == 1e-4 {
                assert!(d.certified, "{crit:?} {d:?}");
            }
        }
    }
}

#[test]
fn lengths_from_1e_minus_100_to_1e100_give_the_same_digits() {
    let m = |i: usize| match i {
        0 => ContactModel::Pcwf { mu: 0.5 },
        1 => ContactModel::Sfce { mu: 0.4, mu_s: 0.2 },
        2 => ContactModel::Fpc,
        _ => ContactModel::Sfcl { mu: 0.6, mu_s: 0.1 },
    };
    let unit = SpatialGrasp::new(tetrahedral(m, 1.0), TorqueFrame::Invariant).unwrap();
    for crit in [Criterion::W1, Criterion::WM] {
        let d1 = unit.distance(crit);
        for s in [1e-100, 1e-6, 1e6, 1e100, 2f64.powi(300), 2f64.powi(-300)] {
            let scaled = |i: usize| m(i).with_length_scaled(s);
            let g = SpatialGrasp::new(tetrahedral(scaled, s), TorqueFrame::Invariant).unwrap();
            let d = g.distance(crit);
            assert!(
                d.d.is_finite() && d.force_closure == d1.force_closure,
                "{s:e} {d:?}"
            );
            assert!(
                (d.d / s - d1.d).abs() <= 1e-9 * d1.d.abs(),
                "{s:e}: {} vs {}",
                d.d / s,
                d1.d
            );
            if s.log2().fract() == 0.0 {
                // a power of two changes no digit at all
                assert_eq!(d.d / s, d1.d, "{s:e}");
            }
        }
    }
}

#[test]
fn a_grasp_far_from_the_origin_keeps_its_geometry() {
    // A tetrahedral grasp of size 10 moved by 1e16 (its coordinates are even integers there, so
    // exact): the centroid is taken from differences, so it is the same grasp and the same
    // distance. (It was reported as coincident contacts, R ≤ 1e-14·|r|.) A unit one moved by
    // 1e16 does collapse: every coordinate rounds to 1e16, and that is the error it gets.
    let m = |_| ContactModel::Pcwf { mu: 0.5 };
    let at = |s: f64, shift: f64| {
        let cs: Vec<SpatialContact> = tetrahedral(m, s)
            .iter()
            .map(|c| contact(c.point.add_scalar(shift), c.normal, c.model))
            .collect();
        SpatialGrasp::new(cs, TorqueFrame::Invariant).map(|g| g.distance(Criterion::W1))
    };
    let near = at(10.0, 0.0).unwrap();
    for shift in [2f64.powi(52), 1e16] {
        let far = at(10.0, shift).unwrap();
        assert!(
            far.certified && (far.d - near.d).abs() < 1e-12 * near.d.abs(),
            "{far:?} vs {near:?}"
        );
    }
    assert_eq!(at(1.0, 1e16).unwrap_err().kind(), "Degenerate");
}

#[test]
fn wrenches_too_large_for_floating_point_are_an_error_naming_the_contact() {
    let x = Vector3::x();
    let cs = vec![
        contact(x, -x, ContactModel::Pcwf { mu: 0.5 }),
        contact(-x * 1e300, x, ContactModel::Pcwf { mu: 1e300 }),
    ];
    let e = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(e.to_string().starts_with("contacts[1]"), "{e}");
    // friction 1e120 times the normal wrench: beyond MAX_EXTENT_RATIO, whatever the unit
    for s in [1e-30, 1.0, 1e30] {
        let cs = vec![
            contact(x * s, -x, ContactModel::Pcwf { mu: 0.5 }),
            contact(
                -x * s,
                x,
                ContactModel::Sfcl {
                    mu: 0.5,
                    mu_s: 1e120 * s,
                },
            ),
        ];
        let e = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap_err();
        assert!(
            e.to_string().starts_with("contacts[1]") && e.kind() == "OutOfRange",
            "{e}"
        );
    }
}

/// The planar counterpart of [`check`] (3-D wrench space `(f_x, f_y, τ)`), under a rotation by
/// `angle`, a shift and a change of length unit.
fn check_planar(
    cs: &[PlanarContact],
    angle: f64,
    shift: [f64; 2],
    scale: f64,
    boundary: bool,
) -> Result<(), TestCaseError> {
    let rot = nalgebra::Rotation2::new(angle);
    let moved: Vec<PlanarContact> = cs
        .iter()
        .map(|c| {
            PlanarContact::new_indexed(
                0,
                scale * (rot * c.point + nalgebra::Vector2::from(shift)),
                rot * c.normal,
                c.model,
            )
            .unwrap()
        })
        .collect();
    let g = PlanarGrasp::new(cs.to_vec(), TorqueFrame::Invariant).unwrap();
    let h = PlanarGrasp::new(moved, TorqueFrame::Invariant).unwrap();
    let opts = audit();
    for crit in [Criterion::W1, Criterion::WM] {
        let (a, b) = (g.distance_with(crit, &opts), h.distance_with(crit, &opts));
        for (x, grasp) in [(&a, &g), (&b, &h)] {
            prop_assert_eq!(x.force_closure, x.d < 0.0, "{:?} {:?}", crit, x);
            prop_assert!(x.d <= x.bound, "{:?} {:?}", crit, x);
            if x.certified {
                prop_assert!(x.bound - x.d <= opts.tol * x.d.abs(), "{:?} {:?}", crit, x);
            }
            let q_at = |u: [f64; 3]| grasp.objective(&u.into(), crit, Cone::Exact).0;
            let zero = 1e-11 * grasp.radius(Criterion::W1, Cone::Exact);
            prop_assert!(
                (q_at(x.u.into()) - x.d).abs() <= zero.max(1e-12 * x.d.abs()),
                "{:?} {:?}",
                crit,
                x
            );
            for k in 0..6 {
                let mut e = [0.0; 3];
                e[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
                prop_assert!(q_at(e) <= x.bound + zero, "{:?} {:?}", crit, x);
            }
            if boundary {
                prop_assert!(
                    x.d == 0.0 && x.bound == 0.0 && x.certified,
                    "{:?} {:?}",
                    crit,
                    x
                );
            }
        }
        let slack = 1e-11 * h.radius(Criterion::W1, Cone::Exact);
        let la = scale * a.d;
        prop_assert!(
            b.d <= scale * a.bound + slack && la <= b.bound + slack,
            "{:?} {:?} {:?}",
            crit,
            a,
            b
        );
        if a.certified && b.certified {
            prop_assert!(
                (b.d - la).abs() <= 1e-9 * la.abs() + slack,
                "{:?} {} vs λ·{}",
                crit,
                b.d,
                a.d
            );
        }
        prop_assert_eq!(
            a.force_closure,
            b.force_closure,
            "{:?} {:?} {:?}",
            crit,
            a,
            b
        );
    }
    Ok(())
}

fn planar_contacts(raw: &[([f64; 2], f64, bool, f64)]) -> Vec<PlanarContact> {
    raw.iter()
        .map(|&(p, t, fpc, mu)| {
            let m = if fpc {
                PlanarModel::Fpc
            } else {
                PlanarModel::Pcwf { mu }
            };
            let n = nalgebra::Vector2::new(t.cos(), t.sin());
            PlanarContact::new_indexed(0, nalgebra::Vector2::from(p), n, m).unwrap()
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn planar_degenerate_families(
        raw in prop::collection::vec((prop::array::uniform2(-1.0..1.0f64), -3.2..3.2f64, prop::bool::ANY, prop_oneof![Just(0.0), 0.05..1.0f64]), 2..5),
        on_line in prop::bool::ANY,
        angle in -3.1..3.1f64,
        shift in prop::array::uniform2(-10.0..10.0f64),
        log_scale in -6.0..6.0f64,
    ) {
        // free contacts, or contacts on one line (the x axis)
        let raw: Vec<_> = raw.into_iter().map(|(p, t, f, mu)| (if on_line { [p[0], 0.0] } else { p }, t, f, mu)).collect();
        let cs = planar_contacts(&raw);
        prop_assume!(cs.iter().any(|c| (c.point - cs[0].point).norm() > 1e-3));
        check_planar(&cs, angle, shift, 10f64.powf(log_scale), false)?;
    }

    #[test]
    fn planar_boundary_grasps(
        pushes in prop::collection::vec((-1.0..1.0f64, 0.0..1.5f64, prop::bool::ANY), 2..5),
        angle in -3.1..3.1f64,
        shift in prop::array::uniform2(-10.0..10.0f64),
        log_scale in -6.0..6.0f64,
    ) {
        // an antipodal frictionless pair along x and contacts pushing along +y from y = −1:
        // W lies in {f_y ≥ 0} with the origin on its boundary
        let mut raw = vec![([1.0, 0.0], std::f64::consts::PI, true, 0.0), ([-1.0, 0.0], 0.0, true, 0.0)];
        raw.extend(pushes.into_iter().map(|(x, mu, f)| ([x, -1.0], std::f64::consts::FRAC_PI_2, f, mu)));
        check_planar(&planar_contacts(&raw), angle, shift, 10f64.powf(log_scale), true)?;
    }
}

/// A two-fingered parallel jaw squeezing along its axis is solved on a 4-D slice (its frictional
/// contacts sit at two axial offsets; `coaxial.rs`), in the invariant frame and in classic
/// frames whose origin lies on the axis at any offset and with any length scale. Checked
/// against the 6-D objective itself: `q(u*) = d`, and no direction reached by gradient ascent
/// from 200 random starts beats the certified bound.
#[test]
fn a_parallel_jaw_is_solved_on_its_4d_slice_in_every_frame_on_its_axis() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
    let rot = Rotation3::from_euler_angles(0.4, -1.1, 0.7);
    let axis = rot * Vector3::x();
    let soft = [
        ContactModel::Sfcl {
            mu: 0.5,
            mu_s: 0.05,
        },
        ContactModel::Sfce { mu: 0.4, mu_s: 0.1 },
    ];
    let mut frames = vec![TorqueFrame::Invariant];
    for o in [0.0, 0.3, -0.7] {
        for length in [0.5, 1.0, 2.0, 3.0] {
            frames.push(TorqueFrame::Classic {
                origin: Vector3::new(0.2, -0.1, 0.3) + o * axis,
                length,
            });
        }
    }
    let centre = Vector3::new(0.2, -0.1, 0.3);
    for (a, b) in [(soft[0], soft[0]), (soft[1], soft[1]), (soft[0], soft[1])] {
        let cs = vec![
            contact(centre + axis, -axis, a),
            contact(centre - 0.6 * axis, axis, b),
        ];
        for frame in &frames {
            let g = SpatialGrasp::new(cs.clone(), *frame).unwrap();
            for crit in [Criterion::W1, Criterion::WM] {
                let r = g.distance_with(crit, &audit());
                let name = format!("{a:?} {b:?} {frame:?} {crit:?}");
                assert!(
                    r.force_closure && r.certified && r.iterations < 400,
                    "{name}: {r:?}"
                );
                let (q, _) = g.objective(&r.u, crit, Cone::Exact);
                assert!(
                    (q - r.d).abs() <= 1e-12 * r.d.abs(),
                    "{name}: q(u*) = {q}, {r:?}"
                );
                let eps = 1e-9 * r.d.abs();
                for _ in 0..200 {
                    let mut u = Vector6::from_fn(|_, _| rng.random::<f64>() - 0.5).normalize();
                    for step in 0..60 {
                        let (q, grad) = g.objective(&u, crit, Cone::Exact);
                        assert!(q <= r.bound + eps, "{name}: q = {q} > bound at {u:?}");
                        let t = grad - grad.dot(&u) * u;
                        u = (u + (0.3 / (1.0 + step as f64)) * t).normalize();
                    }
                }
            }
        }
    }
}
