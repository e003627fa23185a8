//! Criterion benches of the minimal friction `μ*` and robust quality against one
//! distance of the same grasps: 4-contact PCwF grasps (μ = 0.5, points on the unit sphere,
//! inward normals tilted at random), force closure with a finite `μ*`.
//!
//! * `friction_m4`: 8 grasps per iteration, the single `W_c^1` distance (default options) and
//!   `μ*` (target `μ* ≤ 20` distances);
//! * `robust_m4`: 32 grasps per iteration, the single distance again, the robust quality with
//!   100 samples on one thread, and the distances of the same 100 perturbed grasps solved one
//!   by one (what the robust quality adds to them). Target: 100 samples `≤ 100` distances.
//!   Per grasp the ratio is skewed (a grasp that is cheap to certify has dearer neighbours, and
//!   the reverse: from 0.6 to 2.5 for the middle 80 % of grasps), so a handful of grasps does
//!   not measure it (`ROBUST_GRASPS=N` for more grasps). `distance_w1_100_times_each` repeats
//!   each nominal distance as the robust loop repeats its samples, with the caches as warm.
//!   The figures are in `docs/robust.md` ("Cost and limits") and `docs/benchmarks.md`.
use criterion::{Criterion, criterion_group, criterion_main};
use graspq::control::Control;
use graspq::wrench::Criterion as Crit;
use graspq::wrench::*;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

fn grasps(count: usize, m: usize) -> Vec<SpatialGrasp> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
    let mut unit = |s: f64| {
        let v = Vector3::new(
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
            rng.random::<f64>() - 0.5,
        );
        s * v / v.norm().max(1e-3)
    };
    let mut out = vec![];
    while out.len() < count {
        let cs: Vec<SpatialContact> = (0..m)
            .map(|_| {
                let p = unit(1.0);
                let n = (-p + unit(0.4)).normalize();
                SpatialContact::pcwf(p, n, 0.5).unwrap()
            })
            .collect();
        let g = SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap();
        // force-closure grasps with a finite μ*, as a planner would label them
        if g.distance(Crit::W1).force_closure && g.min_friction().mu.is_finite() {
            out.push(g);
        }
    }
    out
}

/// One `W_c^1` distance (default options) of every grasp: the baseline of each group.
fn distances(gs: &[SpatialGrasp]) {
    for g in gs {
        black_box(g.distance(Crit::W1));
    }
}

fn friction(c: &mut Criterion) {
    let gs = grasps(8, 4);
    let mut group = c.benchmark_group("friction_m4");
    group.bench_function("distance_w1", |b| b.iter(|| distances(&gs)));
    group.bench_function("min_friction", |b| {
        b.iter(|| {
            for g in &gs {
                black_box(g.min_friction());
            }
        })
    });
    group.finish();

    // the robust quality over more grasps: its cost per grasp is a ratio of skewed costs
    // ROBUST_GRASPS=200 for a wider set (about a minute per bench)
    let count = std::env::var("ROBUST_GRASPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(32);
    let gs = grasps(count, 4);
    let mut group = c.benchmark_group("robust_m4");
    group.sample_size(10);
    group.bench_function("distance_w1", |b| b.iter(|| distances(&gs)));
    // the same pattern as the robust loop (100 distances of one grasp in a row, then the
    // next grasp): the nominal distance with the caches as warm as the samples find them
    group.bench_function("distance_w1_100_times_each", |b| {
        b.iter(|| {
            for g in &gs {
                for _ in 0..100 {
                    black_box(g.distance(Crit::W1));
                }
            }
        })
    });
    let noise = Noise {
        position_sigma: 0.01,
        normal_sigma: 0.05,
        mu_sigma: 0.05,
        samples: 100,
        seed: 1,
    };
    group.bench_function("robust_quality_100_samples_1_thread", |b| {
        b.iter(|| {
            for g in &gs {
                black_box(
                    g.robust_quality(
                        Crit::W1,
                        &DistanceOptions::default(),
                        &noise,
                        None,
                        Some(1),
                        &Control::default(),
                    )
                    .unwrap(),
                );
            }
        })
    });
    // the same 100 perturbed grasps, solved one by one: what robust quality adds to them
    group.bench_function("distances_of_the_100_samples_directly", |b| {
        b.iter(|| {
            for g in &gs {
                for k in 0..noise.samples {
                    let s = g.robust_sample(&noise, None, k).unwrap();
                    black_box(s.distance_with(Crit::W1, &DistanceOptions::default()));
                }
            }
        })
    });
    group.finish();
}

criterion_group!(benches, friction);
criterion_main!(benches);
