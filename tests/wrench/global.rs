//! Global optimality: on seeded random grasps the certified maximiser's `d` is never below the
//! best of dense sphere sampling followed by local refinement (by more than 1e-9 relative),
//! and `q(u*) = d`.
#![allow(clippy::needless_range_loop)] // grid and fixed-size index loops read like the maths
use graspq::wrench::*;
use nalgebra::{Vector2, Vector3};
use rand::{Rng, SeedableRng};

fn random_unit<const D: usize>(rng: &mut impl Rng) -> [f64; D] {
    loop {
        let mut v = [0.0; D];
        for x in v.iter_mut() {
            *x = rng.random::<f64>() * 2.0 - 1.0;
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 0.1 && n <= 1.0 {
            return v.map(|x| x / n);
        }
    }
}

/// `q(u)` and its minimising wrench (a supergradient, ZQ eqs. 46–47) of one grasp's set.
type Oracle<'a, const D: usize> = dyn Fn(&[f64; D]) -> (f64, [f64; D]) + 'a;

/// The grasp's objective (eqs. 38–40) as an [`Oracle`].
fn spatial_oracle(g: &SpatialGrasp, crit: Criterion) -> impl Fn(&[f64; 6]) -> (f64, [f64; 6]) + '_ {
    move |u| {
        let (q, x) = g.objective(&(*u).into(), crit, Cone::Exact);
        (q, x.into())
    }
}

/// The planar grasp's objective as an [`Oracle`].
fn planar_oracle(g: &PlanarGrasp, crit: Criterion) -> impl Fn(&[f64; 3]) -> (f64, [f64; 3]) + '_ {
    move |u| {
        let (q, x) = g.objective(&(*u).into(), crit, Cone::Exact);
        (q, x.into())
    }
}

/// Best of `samples` random directions, each of the best 8 refined by projected supergradient
/// ascent with backtracking (an independent local method).
fn sampled_best<const D: usize>(set: &Oracle<'_, D>, samples: usize, rng: &mut impl Rng) -> f64 {
    let mut cands: Vec<(f64, [f64; D])> = (0..samples)
        .map(|_| {
            let u = random_unit::<D>(rng);
            (set(&u).0, u)
        })
        .collect();
    cands.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut best = cands[0].0;
    for &(mut q, mut u) in cands.iter().take(8) {
        let mut step = 0.1;
        for _ in 0..400 {
            let (qu, x) = set(&u);
            assert!((qu - q).abs() < 1e-9 * (1.0 + q.abs()));
            let gu: f64 = (0..D).map(|k| x[k] * u[k]).sum();
            let mut g = x;
            for k in 0..D {
                g[k] -= gu * u[k];
            }
            let mut moved = false;
            while step > 1e-12 {
                let mut c = u;
                for k in 0..D {
                    c[k] += step * g[k];
                }
                let n = c.iter().map(|v| v * v).sum::<f64>().sqrt();
                let c = c.map(|v| v / n);
                let qc = set(&c).0;
                if qc > q {
                    (u, q, moved) = (c, qc, true);
                    step *= 1.5;
                    break;
                }
                step *= 0.5;
            }
            if !moved {
                break;
            }
        }
        best = best.max(q);
    }
    best
}

fn check<const D: usize>(name: &str, set: &Oracle<'_, D>, d: &Distance<D>, rng: &mut impl Rng) {
    let u: [f64; D] = d.u.into();
    assert!(
        (set(&u).0 - d.d).abs() <= 1e-12 * (1.0 + d.d.abs()),
        "{name}: q(u*) != d"
    );
    assert!(d.bound >= d.d);
    let s = sampled_best(set, 3000, rng);
    assert!(
        d.d >= s - 1e-9 * s.abs().max(1e-12),
        "{name}: d = {} below sampled {s}",
        d.d
    );
    assert!(
        d.bound >= s - 1e-9 * s.abs().max(1e-12),
        "{name}: bound {} below sampled {s}",
        d.bound
    );
}

/// Seeded random spatial grasp number `case`: 3–6 contacts near a unit sphere, mixed models
/// (FPC, PCwF, SFCe), normals tilted from the radial direction.
fn random_spatial(case: usize, rng: &mut impl Rng) -> SpatialGrasp {
    let m = 3 + case % 4;
    let cs: Vec<SpatialContact> = (0..m)
        .map(|i| {
            let p = Vector3::from(random_unit::<3>(rng));
            let n = (-p + 0.3 * Vector3::from(random_unit::<3>(rng))).normalize();
            let mu = 0.2 + 0.6 * rng.random::<f64>();
            let model = match (case + i) % 4 {
                0 => ContactModel::Fpc,
                1 | 2 => ContactModel::Pcwf { mu },
                _ => ContactModel::Sfce { mu, mu_s: 0.2 },
            };
            SpatialContact::new(p, n, model, None).unwrap()
        })
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

#[test]
fn spatial_random_grasps_beat_dense_sampling() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2024);
    let mut fc = 0;
    for case in 0..14 {
        let g = random_spatial(case, &mut rng);
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance_with(crit, &DistanceOptions::audit());
            fc += d.force_closure as usize;
            check(
                &format!("case {case} {crit:?}"),
                &spatial_oracle(&g, crit),
                &d,
                &mut rng,
            );
        }
    }
    assert!(
        fc >= 4,
        "too few force-closure cases ({fc}) to exercise the nonconvex branch"
    );
}

/// A loose certificate (the default `tol = 1e-4`, and `1e-3`) stops the global search early;
/// the Newton polish of the KKT system then returns the same value as the audit mode
/// (`tol = 1e-10`) in (nearly) every grasp, and the two certified intervals always overlap.
#[test]
fn loose_tolerance_keeps_the_value() {
    for tol in [DistanceOptions::default().tol, 1e-3] {
        loose_tolerance_keeps_the_value_at(tol);
    }
}

fn loose_tolerance_keeps_the_value_at(tol: f64) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(99);
    let loose = DistanceOptions {
        tol,
        ..Default::default()
    };
    let (mut fc, mut same) = (0, 0);
    for case in 0..120 {
        let g = random_spatial(case, &mut rng);
        for crit in [Criterion::W1, Criterion::WM] {
            let tight = g.distance_with(crit, &DistanceOptions::audit());
            let fast = g.distance_with(crit, &loose);
            let name = format!("tol {tol:e} case {case} {crit:?}");
            let eps = 1e-12 * (1.0 + tight.d.abs());
            assert_eq!(tight.force_closure, fast.force_closure, "{name}");
            assert!(
                fast.d <= tight.bound + eps,
                "{name}: {} > {}",
                fast.d,
                tight.bound
            );
            assert!(
                tight.d <= fast.bound + eps,
                "{name}: {} > {}",
                tight.d,
                fast.bound
            );
            if !tight.force_closure {
                continue;
            }
            fc += 1;
            assert!(fast.certified, "{name}");
            assert!(fast.gap() <= tol * fast.d.abs() + eps, "{name}");
            if (fast.d - tight.d).abs() <= 1e-9 * tight.d.abs() {
                same += 1;
            }
        }
    }
    assert!(fc >= 40, "only {fc} force-closure cases");
    assert!(
        same * 100 >= fc * 95,
        "tol {tol:e} changed the value in {} of {fc} force-closure cases",
        fc - same
    );
}

#[test]
fn planar_random_grasps_beat_dense_sampling() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for case in 0..40 {
        let m = 2 + case % 4;
        let cs: Vec<PlanarContact> = (0..m)
            .map(|_| {
                let p = Vector2::from(random_unit::<2>(&mut rng));
                let n = (-p + 0.4 * Vector2::from(random_unit::<2>(&mut rng))).normalize();
                PlanarContact::pcwf(p, n, 0.1 + 0.5 * rng.random::<f64>()).unwrap()
            })
            .collect();
        let g = PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        for crit in [Criterion::W1, Criterion::WM] {
            let d = g.distance_with(crit, &DistanceOptions::audit());
            assert!(d.certified, "planar case {case}");
            check(
                &format!("planar {case} {crit:?}"),
                &planar_oracle(&g, crit),
                &d,
                &mut rng,
            );
        }
    }
}

#[test]
fn results_do_not_depend_on_what_the_thread_computed_before() {
    // The inner polytope's buffers are kept per thread between calls (and shared by sizes of
    // one dimension): a distance must come out bit for bit the same whether its thread is
    // fresh, has just solved a spatial grasp, or a planar one.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
    let spatial: Vec<SpatialGrasp> = (0..12).map(|c| random_spatial(c, &mut rng)).collect();
    let planar: Vec<PlanarGrasp> = (0..6)
        .map(|_| {
            let cs = (0..4)
                .map(|_| {
                    let p = Vector2::from(random_unit::<2>(&mut rng));
                    PlanarContact::pcwf(p, -p, 0.4).unwrap()
                })
                .collect();
            PlanarGrasp::new(cs, TorqueFrame::Invariant).unwrap()
        })
        .collect();
    let key6 = |d: &Distance<6>| (d.d.to_bits(), d.bound.to_bits(), d.iterations);
    let key3 = |d: &Distance<3>| (d.d.to_bits(), d.bound.to_bits(), d.iterations);
    // each in a fresh thread first
    let fresh6: Vec<_> = spatial
        .iter()
        .map(|g| {
            let g = g.clone();
            std::thread::spawn(move || (g.distance(Criterion::W1), g.distance(Criterion::WM)))
                .join()
                .unwrap()
        })
        .collect();
    let fresh3: Vec<_> = planar
        .iter()
        .map(|g| {
            let g = g.clone();
            std::thread::spawn(move || g.distance(Criterion::W1))
                .join()
                .unwrap()
        })
        .collect();
    // then interleaved, twice, in this one thread
    for _ in 0..2 {
        for (k, g) in spatial.iter().enumerate() {
            let (w1, wm) = (g.distance(Criterion::W1), g.distance(Criterion::WM));
            assert_eq!(key6(&w1), key6(&fresh6[k].0), "spatial {k} W1");
            assert_eq!(key6(&wm), key6(&fresh6[k].1), "spatial {k} WM");
            let p = &planar[k % planar.len()];
            assert_eq!(
                key3(&p.distance(Criterion::W1)),
                key3(&fresh3[k % planar.len()])
            );
        }
    }
    // the set has force-closure grasps (the polytope path) in both dimensions
    assert!(fresh6.iter().filter(|d| d.0.force_closure).count() >= 3);
    assert!(fresh3.iter().any(|d| d.force_closure));
}

/// A contact as `(point, inward normal, model)`.
type Raw = ([f64; 3], [f64; 3], ContactModel);

/// Two soft-finger grasps of a seeded random sweep (6000 distances, 3–12 contacts) whose audit
/// `W_c^M` search queried a sliver facet of its inner polytope in the direction of the facet's
/// nearest point, got a support point that did not lie beyond the facet's hyperplane, and
/// inserted it anyway, into a facet that could not see it: the same point came back at every
/// step and the search spent its whole budget (1 006 support points, and 1 007 uncertified for
/// the first grasp; 127 and 243 once the facet's own normal is queried instead).
#[test]
fn a_sliver_facet_does_not_spend_the_whole_budget() {
    let sfcl = ContactModel::Sfcl { mu: 0.5, mu_s: 0.1 };
    let sfce = ContactModel::Sfce { mu: 0.5, mu_s: 0.1 };
    let pcwf = ContactModel::Pcwf { mu: 0.5 };
    let grasps: [Vec<Raw>; 2] = [
        vec![
            (
                [0.41820778088622557, -0.5024463252288168, 0.7567363756753581],
                [-0.4612399717119809, 0.3036576503590691, -0.8336964194918558],
                sfcl,
            ),
            (
                [
                    0.35396000476164996,
                    -0.4827323201859338,
                    -0.8010504491460184,
                ],
                [-0.2378349356596566, 0.5530905787739555, 0.7984518489246913],
                pcwf,
            ),
            (
                [
                    0.14118878988058425,
                    -0.3030597247268018,
                    -0.9424545234973256,
                ],
                [-0.01952078168330988, 0.2196047281911215, 0.9753936141059036],
                sfce,
            ),
        ],
        vec![
            (
                [
                    -0.46557502486602625,
                    -0.8092155847868399,
                    -0.35834345753633035,
                ],
                [0.5758712141163372, 0.8026665861416359, 0.15523754779017773],
                sfcl,
            ),
            (
                [
                    0.00040973088532413184,
                    0.42684132907465516,
                    0.904326441012527,
                ],
                [
                    0.08652802230332252,
                    -0.5075973754041717,
                    -0.8572384766440854,
                ],
                sfcl,
            ),
            (
                [
                    -0.7846547549268886,
                    -0.4486241761925484,
                    0.42784724389223483,
                ],
                [
                    0.8396168838941935,
                    0.31924352177176396,
                    -0.43946224193503325,
                ],
                pcwf,
            ),
            (
                [
                    -0.08682521491934832,
                    -0.6036093999286798,
                    -0.7925383740690088,
                ],
                [0.05386209093803062, 0.4990753739484241, 0.8648830246212629],
                sfcl,
            ),
        ],
    ];
    for (k, cs) in grasps.iter().enumerate() {
        let cs: Vec<SpatialContact> = cs
            .iter()
            .map(|(p, n, m)| {
                SpatialContact::new(Vector3::from(*p), Vector3::from(*n), *m, None).unwrap()
            })
            .collect();
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        let audit = g.distance_with(Criterion::WM, &DistanceOptions::audit());
        assert!(
            audit.certified && audit.force_closure,
            "grasp {k}: {audit:?}"
        );
        assert!(
            audit.iterations < 500,
            "grasp {k}: {} support points",
            audit.iterations
        );
        // the default width's interval holds the audit value
        let r = g.distance_with(Criterion::WM, &DistanceOptions::default());
        assert!(
            r.d <= audit.bound + 1e-12 && audit.d <= r.bound + 1e-12,
            "grasp {k}: {r:?}"
        );
    }
}
