//! Threshold queries (`DistanceOptions::threshold`): "is `d < τ`?" answered exactly by `d < τ`
//! of the early-stopped search, against the audit value, on seeded random grasps, for both
//! criteria and every contact model, spatial and planar.
use graspq::wrench::*;
use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};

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

fn spatial(case: usize, rng: &mut impl Rng) -> SpatialGrasp {
    let m = 3 + case % 6;
    let cs = (0..m)
        .map(|i| {
            let p = unit3(rng);
            let n = (-p + 0.3 * unit3(rng)).normalize();
            let mu = 0.2 + 0.6 * rng.random::<f64>();
            let model = match (case + i) % 4 {
                0 => ContactModel::Fpc,
                1 => ContactModel::Pcwf { mu },
                2 => ContactModel::Sfcl { mu, mu_s: 0.2 },
                _ => ContactModel::Sfce { mu, mu_s: 0.2 },
            };
            SpatialContact::new(p, n, model, None).unwrap()
        })
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

/// The thresholds tried around a value: on both sides, near and far, and zero.
fn thresholds(d: f64) -> [f64; 6] {
    let s = d.abs().max(1e-3);
    [
        d - 0.05 * s,
        d + 0.05 * s,
        d - 0.002 * s,
        d + 0.002 * s,
        0.0,
        -0.1,
    ]
}

#[test]
fn a_threshold_query_decides_d_below_tau_as_the_audit_value_does() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1414);
    let mut decided_early = 0;
    let mut total = 0;
    for case in 0..36 {
        let g = spatial(case, &mut rng);
        for crit in [Criterion::W1, Criterion::WM] {
            let exact = g.distance_with(crit, &DistanceOptions::audit());
            for tau in thresholds(exact.d) {
                // a value within the default width of τ is no test of the decision
                if (exact.d - tau).abs() <= 2e-4 * exact.d.abs().max(tau.abs()) {
                    continue;
                }
                let o = DistanceOptions {
                    threshold: Some(tau),
                    ..Default::default()
                };
                let r = g.distance_with(crit, &o);
                total += 1;
                assert_eq!(
                    r.d < tau,
                    exact.d < tau,
                    "case {case} {crit:?} τ {tau}: {r:?} vs {}",
                    exact.d
                );
                assert!(
                    r.d <= exact.d + 1e-9 * exact.d.abs()
                        && r.bound >= exact.d - 1e-9 * exact.d.abs()
                );
                assert!(r.bound < tau || r.d > tau || r.certified, "{r:?} τ {tau}");
                decided_early += usize::from(!r.certified);
            }
        }
    }
    assert!(total > 300 && decided_early > 20, "{total} {decided_early}");
}

#[test]
fn planar_threshold_queries() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1415);
    for _ in 0..20 {
        let cs: Vec<PlanarContact> = (0..3)
            .map(|_| {
                let a = rng.random::<f64>() * std::f64::consts::TAU;
                let p = Vector2::new(a.cos(), a.sin());
                PlanarContact::pcwf(p, -p, 0.3 + 0.4 * rng.random::<f64>()).unwrap()
            })
            .collect();
        let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        let exact = g.distance_with(Criterion::W1, &DistanceOptions::audit());
        for tau in thresholds(exact.d) {
            if (exact.d - tau).abs() <= 2e-4 * exact.d.abs().max(tau.abs()) {
                continue;
            }
            let r = g.distance_with(
                Criterion::W1,
                &DistanceOptions {
                    threshold: Some(tau),
                    ..Default::default()
                },
            );
            assert_eq!(r.d < tau, exact.d < tau);
        }
    }
}
