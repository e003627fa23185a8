//! The local look of grasp searches (`distance_exceeds`, `local_worst_direction`, built on
//! `ray_exit_normal`): it only ever reports values the objective attains, so it never claims
//! more than the certified distance; and from the worst direction of a nearby grasp it finds
//! the worst direction of the grasp itself — exactly on a flat facet of the wrench set.
use graspq::wrench::*;
use nalgebra::{Vector3, Vector6};
use rand::{Rng, SeedableRng};

fn random_unit3(rng: &mut impl Rng) -> Vector3<f64> {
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

/// Contacts at `points` (near a unit sphere) with inward normals tilted by `tilts`, all of
/// `model`.
fn grasp(points: &[Vector3<f64>], tilts: &[Vector3<f64>], model: ContactModel) -> SpatialGrasp {
    let cs = points
        .iter()
        .zip(tilts)
        .map(|(p, t)| SpatialContact::new(*p, (-p + t).normalize(), model, None).unwrap())
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

/// A seeded random grasp and a copy with every contact moved by about `step`.
fn grasp_pair(
    rng: &mut impl Rng,
    m: usize,
    model: ContactModel,
    step: f64,
) -> (SpatialGrasp, SpatialGrasp) {
    let points: Vec<Vector3<f64>> = (0..m).map(|_| random_unit3(rng)).collect();
    let tilts: Vec<Vector3<f64>> = (0..m).map(|_| 0.3 * random_unit3(rng)).collect();
    let moved: Vec<Vector3<f64>> = points
        .iter()
        .map(|p| p + step * random_unit3(rng))
        .collect();
    (grasp(&points, &tilts, model), grasp(&moved, &tilts, model))
}

#[test]
fn the_look_never_claims_more_than_the_certified_distance() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(41);
    let models = [
        ContactModel::Fpc,
        ContactModel::Pcwf { mu: 0.5 },
        ContactModel::Sfcl { mu: 0.5, mu_s: 0.2 },
        ContactModel::Sfce { mu: 0.5, mu_s: 0.2 },
    ];
    let (mut claims, mut fc) = (0, 0);
    for case in 0..120 {
        let model = models[case % 4];
        let m = if model == ContactModel::Fpc { 8 } else { 4 };
        let (a, b) = grasp_pair(&mut rng, m, model, 0.02);
        for criterion in [Criterion::W1, Criterion::WM] {
            let da = a.distance(criterion);
            let db = b.distance(criterion);
            fc += usize::from(db.force_closure);
            // from the nearby grasp's worst direction, and from a random one
            let u_rand = {
                let v: [f64; 6] = std::array::from_fn(|_| rng.random::<f64>() - 0.5);
                Vector6::from(v).normalize()
            };
            for u in [da.u, u_rand] {
                let (v, q) = b.local_worst_direction(&u, criterion, Cone::Exact);
                let vn = v.norm();
                assert!((vn - 1.0).abs() < 1e-12, "case {case}: |v| = {vn}");
                let (qv, _) = b.objective(&v, criterion, Cone::Exact);
                assert!((qv - q).abs() <= 1e-12 * (1.0 + q.abs()), "case {case}");
                assert!(
                    q <= db.bound + 1e-12 * db.d.abs(),
                    "case {case}: {q} > {}",
                    db.bound
                );
                for thr in [
                    q - 1e-9,
                    db.d - 1e-3 * db.d.abs(),
                    db.bound,
                    db.bound + 1e-3,
                ] {
                    if b.exceeds_near(&u, thr, criterion, Cone::Exact) {
                        claims += 1;
                        assert!(thr < db.bound, "case {case}: exceeds {thr} ≥ {}", db.bound);
                    }
                }
            }
        }
    }
    // (the test is not vacuous: most grasps are force closure and most looks claim something)
    assert!(
        fc > 100 && claims > 400,
        "{fc} force closure, {claims} claims"
    );
}

#[test]
fn the_look_finds_the_worst_direction_of_a_nearby_grasp() {
    // Frictionless contacts: `W_c^1` is a polytope, the ray along the nearby grasp's worst
    // direction meets the facet of the minimum, and the look returns the certified value.
    // With friction the boundary is curved and the look is close (1e-6 relative here: the
    // contacts move by 1e-3), not exact.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let (mut exact, mut fpc_cases, mut close, mut pcwf_cases) = (0, 0, 0, 0);
    for case in 0..100 {
        let fpc = case % 2 == 0;
        let (model, m) = if fpc {
            (ContactModel::Fpc, 12)
        } else {
            (ContactModel::Pcwf { mu: 0.5 }, 4)
        };
        let (a, b) = grasp_pair(&mut rng, m, model, 1e-3);
        let (da, db) = (a.distance(Criterion::W1), b.distance(Criterion::W1));
        if !(da.force_closure && db.force_closure) {
            continue;
        }
        let (_, q) = b.local_worst_direction(&da.u, Criterion::W1, Cone::Exact);
        let rel = (db.d - q) / db.d.abs();
        assert!(
            rel >= -1e-9,
            "case {case}: the look beat the certificate by {rel:e}"
        );
        if fpc {
            fpc_cases += 1;
            exact += usize::from(rel < 1e-9);
        } else {
            pcwf_cases += 1;
            close += usize::from(rel < 1e-6);
        }
    }
    assert!(
        fpc_cases >= 10 && pcwf_cases >= 10,
        "{fpc_cases} {pcwf_cases}"
    );
    assert!(
        exact * 10 >= fpc_cases * 9,
        "exact on {exact} of {fpc_cases} frictionless grasps"
    );
    assert!(
        close * 10 >= pcwf_cases * 9,
        "close on {close} of {pcwf_cases} PCwF grasps"
    );
}

#[test]
fn a_hint_that_is_not_a_unit_direction_is_normalised_or_ignored() {
    // `q(0) = 0` is not a value on the sphere: a zero hint must never claim `d > −1e9`.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (g, _) = grasp_pair(&mut rng, 4, ContactModel::Pcwf { mu: 0.5 }, 0.0);
    let d = g.distance(Criterion::W1);
    assert!(d.force_closure, "{d:?}");
    for bad in [[0.0; 6], [f64::NAN; 6], [1e-300; 6]] {
        let bad = Vector6::from(bad);
        assert!(!g.exceeds_near(&bad, -1e9, Criterion::W1, Cone::Exact));
        let (_, q) = g.local_worst_direction(&bad, Criterion::W1, Cone::Exact);
        assert_eq!(q, f64::NEG_INFINITY);
    }
    // a scaled hint looks exactly as its unit direction does
    let twice = 2.0 * d.u;
    assert_eq!(
        g.local_worst_direction(&twice, Criterion::W1, Cone::Exact),
        g.local_worst_direction(&d.u, Criterion::W1, Cone::Exact)
    );
}
