//! With the classic `G` (eqs. 5–7) and `N = 8` edges built as GraspIt!/Dex-Net build them,
//! `−d(0, W_c^1)` of the linearised grasp equals the qhull epsilon: the inscribed radius of the
//! convex hull of the primitive wrenches. Checked here against an exact, independent
//! computation: every 6-subset of generators is tried as a facet (the hull's facets are exactly
//! the supporting hyperplanes through 6 affinely independent generators).
#![allow(clippy::needless_range_loop)] // grid and fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Matrix6, Vector3, Vector6};
use rand::{Rng, SeedableRng};

fn sphere_grasp(seed: u64, m: usize, mu: f64) -> SpatialGrasp {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let cs = (0..m)
        .map(|_| {
            let p = loop {
                let v = Vector3::new(
                    rng.random::<f64>() * 2.0 - 1.0,
                    rng.random::<f64>() * 2.0 - 1.0,
                    rng.random::<f64>() * 2.0 - 1.0,
                );
                if v.norm() > 0.1 && v.norm() <= 1.0 {
                    break v.normalize();
                }
            };
            SpatialContact::pcwf(p, -p, mu).unwrap()
        })
        .collect();
    SpatialGrasp::new(
        cs,
        TorqueFrame::Classic {
            origin: Vector3::zeros(),
            length: 1.0,
        },
    )
    .unwrap()
}

/// Inscribed radius of conv(points) about the origin by brute-force facet enumeration
/// (`None` if the origin is not interior).
fn hull_inradius(pts: &[Vector6<f64>]) -> Option<f64> {
    let n = pts.len();
    let mut best = f64::INFINITY;
    let mut idx = [0usize, 1, 2, 3, 4, 5];
    loop {
        let mut a = Matrix6::zeros();
        for (r, &i) in idx.iter().enumerate() {
            a.set_row(r, &pts[i].transpose());
        }
        if let Some(nu) = a.lu().solve(&Vector6::repeat(1.0)) {
            if nu.iter().all(|x| x.is_finite()) && pts.iter().all(|p| nu.dot(p) <= 1.0 + 1e-9) {
                best = best.min(1.0 / nu.norm());
            }
        }
        // next combination
        let mut k = 5;
        loop {
            if idx[k] < n - 6 + k {
                idx[k] += 1;
                for j in k + 1..6 {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
            if k == 0 {
                return best.is_finite().then_some(best);
            }
            k -= 1;
        }
    }
}

#[test]
fn minus_d_w1_is_the_qhull_epsilon_of_the_linearised_grasp() {
    let mut checked = 0;
    for (seed, m, edges) in [
        (1u64, 4usize, 8usize),
        (2, 4, 8),
        (3, 5, 4),
        (4, 6, 4),
        (5, 5, 4),
        (6, 4, 8),
    ] {
        let g = sphere_grasp(seed, m, 0.5);
        let opts = DistanceOptions {
            cone: Cone::Linearised { edges },
            ..Default::default()
        };
        let r = g.distance_with(Criterion::W1, &opts);
        let gens = g.linearised_generators(edges);
        match hull_inradius(&gens) {
            Some(eps) => {
                assert!(r.force_closure, "seed {seed}");
                assert!(
                    (-r.d - eps).abs() <= 1e-9 * eps,
                    "seed {seed}: -d = {} vs hull inradius {eps}",
                    -r.d
                );
                assert!((-r.bound - eps).abs() <= 1e-9 * eps);
                checked += 1;
            }
            None => assert!(!r.force_closure || r.d > -1e-12, "seed {seed}"),
        }
    }
    assert!(checked >= 4, "only {checked} force-closure cases");
}

#[test]
fn linearised_values_converge_to_exact_from_above() {
    for seed in [11u64, 12, 13] {
        let g = sphere_grasp(seed, 5, 0.4);
        for crit in [Criterion::W1, Criterion::WM] {
            let exact = g.distance(crit);
            let mut prev = f64::INFINITY;
            for edges in [4usize, 8, 16, 32, 64] {
                let d = g
                    .distance_with(
                        crit,
                        &DistanceOptions {
                            cone: Cone::Linearised { edges },
                            ..Default::default()
                        },
                    )
                    .d;
                // nested inner pyramids: each doubling can only move d down, never below exact
                assert!(
                    d <= prev + 1e-9 * d.abs().max(1e-12),
                    "{crit:?} N = {edges}: {d} > {prev}"
                );
                assert!(
                    d >= exact.d - 1e-6 * exact.d.abs().max(1e-9),
                    "{crit:?} N = {edges}: {d} < exact {}",
                    exact.d
                );
                prev = d;
            }
            assert!(
                (prev - exact.d).abs() <= 2e-3 * exact.d.abs().max(1e-3),
                "{crit:?}: N = 64 gives {prev}, exact {}",
                exact.d
            );
        }
    }
}
