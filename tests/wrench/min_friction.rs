//! The minimal friction coefficient `μ*` for force closure: the bracket
//! `FC at μ*(1 + 1e−6)`, `not FC at μ*(1 − 1e−6)` with the distance (ZQ eq. 36) for every
//! frictional model, spatial and planar; closed forms; `+∞` and `0`; frame and unit invariance;
//! the batch.
use graspq::wrench::*;
use nalgebra::{Rotation3, Vector2, Vector3};
use proptest::prelude::*;

fn spatial_model(kind: u8, mu: f64, mu_s: f64) -> ContactModel {
    match kind % 4 {
        0 => ContactModel::Fpc,
        1 => ContactModel::Pcwf { mu },
        2 => ContactModel::Sfcl { mu, mu_s },
        _ => ContactModel::Sfce { mu, mu_s },
    }
}

fn with_mu(cs: &[SpatialContact], mu: f64) -> Vec<SpatialContact> {
    cs.iter()
        .map(|c| SpatialContact {
            model: c.model.with_mu(mu),
            ..*c
        })
        .collect()
}

/// Force closure certified by the distance (ZQ eq. 36): its upper bound is negative. (Its
/// `force_closure` flag is `d < 0`, the lower end of the interval.) Within 1e-6 of `μ*` the
/// inner polytope needs more than the default 1000 support points, so the oracle gets 20 000,
/// and it asks only the sign (a threshold query at 0: it stops once `bound < 0` or `d ≥ 0`), at
/// the width 1e-6. (Grasps with large friction, `μ ≈ 13–26` with soft fingers, once stopped
/// with `d < 0 < bound` at every width: GJK stalled on a degenerate corral and its interval was
/// returned as the answer; see `a_stalled_gjk_near_the_boundary_is_settled`.)
fn oracle() -> DistanceOptions {
    DistanceOptions {
        tol: 1e-6,
        max_iter: 20_000,
        threshold: Some(0.0),
        ..DistanceOptions::default()
    }
}

/// The oracle's verdict on force closure at `mu`: `Some(true)` certified (`bound < 0`),
/// `Some(false)` certified not (`d ≥ 0`, attained; `d = 0` is the boundary, not force
/// closure), `None` undecided (`d < 0 ≤ bound`, a distance that did not certify).
fn verdict_spatial(cs: &[SpatialContact], mu: f64) -> Option<bool> {
    let g = SpatialGrasp::new(with_mu(cs, mu), TorqueFrame::Invariant).unwrap();
    let d = g.distance_with(Criterion::W1, &oracle());
    if d.bound < 0.0 {
        Some(true)
    } else if d.d >= 0.0 {
        Some(false)
    } else {
        None
    }
}

fn fc_spatial(cs: &[SpatialContact], mu: f64) -> bool {
    let g = SpatialGrasp::new(with_mu(cs, mu), TorqueFrame::Invariant).unwrap();
    g.distance_with(Criterion::W1, &oracle()).bound < 0.0
}

fn fc_planar(cs: &[PlanarContact], mu: f64) -> bool {
    let cs: Vec<PlanarContact> = cs
        .iter()
        .map(|c| PlanarContact {
            model: match c.model {
                PlanarModel::Fpc => PlanarModel::Fpc,
                PlanarModel::Pcwf { .. } => PlanarModel::Pcwf { mu },
            },
            ..*c
        })
        .collect();
    let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
    g.distance_with(Criterion::W1, &oracle()).bound < 0.0
}

/// The exact interval of the closed forms: `upper/lower − 1 ≤ 1e−9`.
fn check_interval(r: &MinFriction) {
    assert!(r.certified, "{r:?}");
    assert!(r.lower <= r.mu && r.mu <= r.upper, "{r:?}");
    assert!(r.upper <= r.lower * (1.0 + MIN_FRICTION_TOL), "{r:?}");
}

/// The interval reached on general grasps (see docs/friction.md, "Accuracy"): valid and
/// finite; `certified` says whether it met `1e−9`.
fn check_loose(r: &MinFriction) {
    assert!(
        r.lower <= r.mu && r.mu <= r.upper && r.upper.is_finite(),
        "{r:?}"
    );
    assert_eq!(
        r.certified,
        r.upper <= r.lower * (1.0 + MIN_FRICTION_TOL),
        "{r:?}"
    );
}

/// A contact as the property tests draw it: a point, a tilt of its normal, a model kind and
/// `μ_s`.
type RawContact = ([f64; 3], [f64; 3], u8, f64);

/// Contacts on the unit sphere with inward normals tilted at random.
fn sphere_contacts(raw: &[RawContact]) -> Vec<SpatialContact> {
    raw.iter()
        .map(|(p, t, k, ms)| {
            let p = Vector3::from(*p);
            let p = if p.norm() < 1e-3 {
                Vector3::new(p[0] + 1.0, p[1], p[2] - 0.5).normalize()
            } else {
                p.normalize()
            };
            let n = (-p + 0.5 * Vector3::from(*t)).normalize();
            SpatialContact::new(p, n, spatial_model(*k, 0.5, *ms), None).unwrap()
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn spatial_bracket_holds_for_every_model(
        raw in prop::collection::vec(
            (prop::array::uniform3(-1.0..1.0f64), prop::array::uniform3(-1.0..1.0f64), 0u8..4, 0.01..0.3f64),
            3..6,
        ),
        kind in 1u8..4,
    ) {
        // all contacts of one frictional model but the FPC ones drawn as 0
        let raw: Vec<_> = raw.iter().map(|&(p, t, k, ms)| (p, t, if k == 0 { 0 } else { kind }, ms)).collect();
        let cs = sphere_contacts(&raw);
        let g = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant).unwrap();
        let r = g.min_friction();
        if r.mu.is_finite() && r.mu > 0.0 {
            check_loose(&r);
            // the oracle decides both sides, and agrees with the interval
            prop_assert_eq!(verdict_spatial(&cs, r.upper * (1.0 + 1e-6)), Some(true), "{:?}", r);
            prop_assert_eq!(verdict_spatial(&cs, r.lower * (1.0 - 1e-6)), Some(false), "{:?}", r);
        } else if r.mu == 0.0 {
            prop_assert!(r.certified && fc_spatial(&cs, 0.0));
        } else {
            prop_assert!(!fc_spatial(&cs, 100.0), "{:?}", r);
        }
    }

    #[test]
    fn planar_bracket_holds(
        raw in prop::collection::vec((-3.0..3.0f64, -0.8..0.8f64, 0u8..5), 2..5),
    ) {
        let cs: Vec<PlanarContact> = raw
            .iter()
            .map(|&(a, tilt, k)| {
                let p = Vector2::new(a.cos(), a.sin());
                let n = Rotation3::from_axis_angle(&Vector3::z_axis(), tilt)
                    * Vector3::new(-p.x, -p.y, 0.0);
                let model = if k == 0 { PlanarModel::Fpc } else { PlanarModel::Pcwf { mu: 0.3 } };
                PlanarContact::new_indexed(0, p, Vector2::new(n.x, n.y), model).unwrap()
            })
            .collect();
        let Ok(g) = PlanarGrasp::new(cs.clone(), TorqueFrame::Invariant) else { return Ok(()) };
        let r = g.min_friction();
        if r.mu.is_finite() && r.mu > 0.0 {
            check_loose(&r);
            prop_assert!(fc_planar(&cs, r.upper * (1.0 + 1e-6)), "{:?}", r);
            prop_assert!(!fc_planar(&cs, r.lower * (1.0 - 1e-6)), "{:?}", r);
        } else if r.mu == 0.0 {
            prop_assert!(r.certified && fc_planar(&cs, 0.0));
        } else {
            prop_assert!(!fc_planar(&cs, 100.0), "{:?}", r);
        }
    }
}

#[test]
fn planar_tilted_antipodal_pair_needs_tan_theta() {
    for theta in [0.05f64, 0.3, 0.7, 1.2] {
        let n = Vector2::new(theta.cos(), theta.sin());
        let cs = vec![
            PlanarContact::pcwf(Vector2::new(-1.0, 0.0), n, 0.1).unwrap(),
            PlanarContact::pcwf(Vector2::new(1.0, 0.0), -n, 0.1).unwrap(),
        ];
        let r = PlanarGrasp::new(cs, TorqueFrame::Invariant)
            .unwrap()
            .min_friction();
        check_interval(&r);
        assert!(
            (r.mu - theta.tan()).abs() <= 2e-9 * theta.tan(),
            "θ = {theta}: {r:?} vs {}",
            theta.tan()
        );
    }
}

#[test]
fn spatial_soft_finger_pair_needs_tan_theta() {
    for soft in [
        |mu| ContactModel::Sfcl { mu, mu_s: 0.2 },
        |mu| ContactModel::Sfce { mu, mu_s: 0.2 },
    ] {
        for theta in [0.1f64, 0.5, 1.0] {
            let n1 = Vector3::new(theta.cos(), theta.sin(), 0.0);
            let n2 = Vector3::new(-theta.cos(), theta.sin(), 0.0);
            let cs = vec![
                SpatialContact::new(Vector3::new(-1.0, 0.0, 0.0), n1, soft(0.1), None).unwrap(),
                SpatialContact::new(Vector3::new(1.0, 0.0, 0.0), n2, soft(0.1), None).unwrap(),
            ];
            let r = SpatialGrasp::new(cs, TorqueFrame::Invariant)
                .unwrap()
                .min_friction();
            check_interval(&r);
            assert!(
                (r.mu - theta.tan()).abs() <= 2e-9 * theta.tan(),
                "θ = {theta}: {r:?} vs {}",
                theta.tan()
            );
        }
    }
}

#[test]
fn two_point_contacts_in_space_need_infinite_friction() {
    let cs = vec![
        SpatialContact::pcwf(Vector3::new(-1.0, 0.0, 0.0), Vector3::x(), 0.5).unwrap(),
        SpatialContact::pcwf(Vector3::new(1.0, 0.0, 0.0), -Vector3::x(), 0.5).unwrap(),
    ];
    let r = SpatialGrasp::new(cs, TorqueFrame::Invariant)
        .unwrap()
        .min_friction();
    assert_eq!(
        (r.mu, r.lower, r.upper, r.certified),
        (f64::INFINITY, f64::INFINITY, f64::INFINITY, true)
    );
}

/// Frictionless contacts on the cube `[−1, 1]³`, three on each face at off-centre points, that
/// are force closure without friction (checked by the distance).
fn cube_fpc() -> Vec<SpatialContact> {
    let mut cs = vec![];
    for k in 0..3 {
        for s in [1.0, -1.0] {
            for (a, b) in [(0.5, 0.0), (-0.5, 0.3), (0.0, -0.5)] {
                let mut p = [0.0; 3];
                p[k] = s;
                p[(k + 1) % 3] = a;
                p[(k + 2) % 3] = b;
                let mut n = [0.0; 3];
                n[k] = -s;
                let m = ContactModel::Pcwf { mu: 0.3 };
                cs.push(SpatialContact::new(Vector3::from(p), Vector3::from(n), m, None).unwrap());
            }
        }
    }
    cs
}

#[test]
fn frictionless_force_closure_needs_no_friction() {
    let cs = cube_fpc();
    assert!(
        fc_spatial(&cs, 0.0),
        "the chosen contacts are force closure without friction"
    );
    let r = SpatialGrasp::new(cs, TorqueFrame::Invariant)
        .unwrap()
        .min_friction();
    assert_eq!((r.mu, r.lower, r.upper, r.certified), (0.0, 0.0, 0.0, true));
}

fn three_finger() -> Vec<SpatialContact> {
    let m = ContactModel::Sfce { mu: 0.5, mu_s: 0.1 };
    [0.0f64, 2.2, 4.1]
        .iter()
        .map(|&a| {
            let p = Vector3::new(a.cos(), a.sin(), 0.2 * a.sin());
            let n = (-p + Vector3::new(0.1, 0.3, 0.2)).normalize();
            SpatialContact::new(p, n, m, None).unwrap()
        })
        .collect()
}

#[test]
fn frame_and_units_do_not_change_mu_star() {
    let cs = three_finger();
    let r0 = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant)
        .unwrap()
        .min_friction();
    check_interval(&r0);
    let rot = Rotation3::from_euler_angles(0.3, -1.1, 2.0);
    let shift = Vector3::new(5.0, -2.0, 7.0);
    for lambda in [1.0, 1e-3, 250.0] {
        let moved: Vec<SpatialContact> = cs
            .iter()
            .map(|c| {
                SpatialContact::new(
                    lambda * (rot * c.point + shift),
                    rot * c.normal,
                    c.model.with_length_scaled(lambda),
                    None,
                )
                .unwrap()
            })
            .collect();
        for frame in [
            TorqueFrame::Invariant,
            TorqueFrame::Classic {
                origin: Vector3::new(1.0, 2.0, 3.0),
                length: 0.7,
            },
        ] {
            let r = SpatialGrasp::new(moved.clone(), frame)
                .unwrap()
                .min_friction();
            // both intervals hold μ* and are exact: they overlap
            check_interval(&r);
            assert!(
                r.lower <= r0.upper && r0.lower <= r.upper,
                "λ = {lambda}: {r:?} vs {r0:?}"
            );
        }
    }
}

#[test]
fn batch_equals_singles_whatever_the_threads() {
    let grasps = [three_finger(), cube_fpc(), {
        let mut g = three_finger();
        g[1].normal = (g[1].normal + Vector3::new(0.0, 0.4, 0.0)).normalize();
        g
    }];
    let m = 3;
    let (mut points, mut normals) = (vec![], vec![]);
    for g in &grasps {
        for c in g.iter().take(m) {
            points.extend(c.point.iter());
            normals.extend(c.normal.iter());
        }
    }
    let spec = FrictionBatchSpec {
        dim: 3,
        grasps: grasps.len(),
        contacts: m,
        points: &points,
        normals: &normals,
        tangents: None,
        contact: ContactKind::Sfce,
        mu_s: &[0.1],
    };
    let singles: Vec<MinFriction> = grasps
        .iter()
        .map(|g| {
            let cs: Vec<SpatialContact> = g
                .iter()
                .take(m)
                .map(|c| {
                    SpatialContact::new(
                        c.point,
                        c.normal,
                        ContactModel::Sfce { mu: 1.0, mu_s: 0.1 },
                        None,
                    )
                    .unwrap()
                })
                .collect();
            SpatialGrasp::new(cs, TorqueFrame::Invariant)
                .unwrap()
                .min_friction()
        })
        .collect();
    for threads in [None, Some(1), Some(2)] {
        let b = min_friction_batch(&spec, threads).unwrap();
        assert_eq!(b, singles, "threads {threads:?}");
    }
}

/// Random spatial grasps of 3–6 contacts on the unit sphere, every frictional model, seeded:
/// the set on which the share certified to `1e−9` is measured.
fn general_set(count: usize) -> Vec<Vec<SpatialContact>> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1509);
    let u3 = |rng: &mut rand_chacha::ChaCha8Rng| {
        std::array::from_fn::<f64, 3, _>(|_| rng.random::<f64>() * 2.0 - 1.0)
    };
    (0..count)
        .map(|g| {
            let m = 3 + g % 4;
            let kind = 1 + (g / 4) as u8 % 3;
            let raw: Vec<_> = (0..m)
                .map(|_| {
                    (
                        u3(&mut rng),
                        u3(&mut rng),
                        kind,
                        0.01 + 0.29 * rng.random::<f64>(),
                    )
                })
                .collect();
            sphere_contacts(&raw)
        })
        .collect()
}

/// On general grasps (module docs of `min_friction`, "Accuracy" in docs/friction.md) the
/// interval is valid, and nearly every finite `μ*` is certified to `1e−9` relative: the KKT
/// Newton polish of the witness reaches the maximiser where the linear steps crawl.
#[test]
fn general_grasps_are_certified_to_1e_9() {
    let (mut finite, mut certified) = (0, 0);
    let mut worst: Vec<MinFriction> = vec![];
    for cs in general_set(std::env::var("MU_SET").map_or(80, |v| v.parse().unwrap())) {
        let r = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant)
            .unwrap()
            .min_friction();
        if !(r.mu.is_finite() && r.mu > 0.0) {
            continue;
        }
        check_loose(&r);
        finite += 1;
        if r.certified {
            certified += 1;
        } else {
            worst.push(r);
        }
    }
    eprintln!("certified {certified} of {finite} finite μ*; not: {worst:?}");
    assert!(finite >= 40, "{finite}");
    assert!(
        certified * 100 >= 95 * finite,
        "{certified} of {finite}: {worst:?}"
    );
}

/// Two three-finger soft-finger grasps with large friction (`μ* ≈ 25.8` and `12.7`, kept in
/// the regressions file): near `μ*` GJK stalled on a degenerate corral with its interval
/// straddling zero and returned it as the answer, `d < 0 < bound`, "force closure", at every
/// width and budget, on both sides of `μ*`. The inner polytope now settles the sign: force
/// closure certified just above `μ*`, not force closure just below.
#[test]
fn a_stalled_gjk_near_the_boundary_is_settled() {
    let raws: Vec<Vec<RawContact>> = vec![
        vec![
            (
                [0.0, -0.8483212346505246, 0.8253972913460672],
                [0.3486640995988463, -0.07971518008747445, 0.0],
                0,
                0.01,
            ),
            (
                [
                    -0.1950092642254551,
                    0.16650545341172474,
                    0.20776234077966685,
                ],
                [0.7422218512814153, -0.4947452739770701, 0.9617850474361179],
                2,
                0.01,
            ),
            (
                [
                    -0.2500377500981038,
                    -0.06803955083114212,
                    0.7646981816656954,
                ],
                [
                    0.06741467486527432,
                    -0.5577327368702326,
                    0.41620599763589006,
                ],
                2,
                0.2110585488158895,
            ),
        ],
        vec![
            (
                [0.0, -0.6633111685696439, -0.37014864909087214],
                [
                    -0.27218124956646245,
                    -0.4651434886289271,
                    -0.1906991936829083,
                ],
                0,
                0.01,
            ),
            (
                [0.686977004234206, 0.032586843594313346, 0.6762829869515912],
                [0.35719899281772, -0.44422470844273765, -0.9052697132745281],
                2,
                0.1333789862116601,
            ),
            (
                [0.8084108298894018, 0.0, -0.0475760370134441],
                [-0.8807476594055325, 0.2243202607225613, -0.9587552504595447],
                2,
                0.2834908141416039,
            ),
        ],
    ];
    for raw in raws {
        let cs = sphere_contacts(&raw);
        let r = SpatialGrasp::new(cs.clone(), TorqueFrame::Invariant)
            .unwrap()
            .min_friction();
        check_interval(&r);
        for tol in [1e-4, 1e-10] {
            let opts = DistanceOptions {
                tol,
                ..DistanceOptions::default()
            };
            let at = |mu: f64| {
                SpatialGrasp::new(with_mu(&cs, mu), TorqueFrame::Invariant)
                    .unwrap()
                    .distance_with(Criterion::W1, &opts)
            };
            let (hi, lo) = (at(r.upper * (1.0 + 1e-6)), at(r.lower * (1.0 - 1e-6)));
            assert!(hi.force_closure && hi.bound < 0.0, "{r:?} {hi:?}");
            assert!(!lo.force_closure && lo.d >= 0.0, "{r:?} {lo:?}");
        }
    }
}
