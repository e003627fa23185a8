//! Criterion benches of the ZQ distances: random PCwF grasps (μ = 0.5, points on the unit
//! sphere, inward normals) with 4 and 16 contacts, `w1` and `wm`, exact cones (certified
//! maximiser), the linearised 8-edge cones, the `2^m − 1` enumeration against the `O(m)`
//! identity, and the batch call on 1 and 2 threads.
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use graspq::wrench::Criterion as Crit;
use graspq::wrench::*;
use nalgebra::{Vector3, Vector6};
use rand::{Rng, SeedableRng};
use std::hint::black_box;

fn batch(seed: u64, count: usize, m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut p, mut n) = (Vec::new(), Vec::new());
    for _ in 0..count * m {
        let v = loop {
            let v = Vector3::new(
                rng.random::<f64>() * 2.0 - 1.0,
                rng.random::<f64>() * 2.0 - 1.0,
                rng.random::<f64>() * 2.0 - 1.0,
            );
            if v.norm() > 0.1 && v.norm() <= 1.0 {
                break v.normalize();
            }
        };
        p.extend_from_slice(v.as_slice());
        n.extend_from_slice((-v).as_slice());
    }
    (p, n)
}

fn grasps(seed: u64, count: usize, m: usize) -> Vec<SpatialGrasp> {
    let (p, n) = batch(seed, count, m);
    (0..count)
        .map(|g| {
            let cs = (0..m)
                .map(|i| {
                    let k = (g * m + i) * 3;
                    SpatialContact::pcwf(
                        Vector3::from_column_slice(&p[k..k + 3]),
                        Vector3::from_column_slice(&n[k..k + 3]),
                        0.5,
                    )
                    .unwrap()
                })
                .collect();
            SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
        })
        .collect()
}

fn distances(c: &mut Criterion) {
    let mut group = c.benchmark_group("distance");
    group.sample_size(10);
    for m in [4usize, 16] {
        let gs = grasps(1, 32, m);
        for (name, crit, cone) in [
            ("w1_exact", Crit::W1, Cone::Exact),
            ("wm_exact", Crit::WM, Cone::Exact),
            ("w1_lin8", Crit::W1, Cone::Linearised { edges: 8 }),
            ("wm_lin8", Crit::WM, Cone::Linearised { edges: 8 }),
        ] {
            let opts = DistanceOptions {
                cone,
                ..Default::default()
            };
            // time per grasp = reported time / 32
            group.bench_with_input(BenchmarkId::new(format!("{name}_x32"), m), &gs, |b, gs| {
                b.iter(|| {
                    gs.iter()
                        .map(|g| black_box(g.distance_with(crit, &opts)).d)
                        .sum::<f64>()
                })
            });
        }
    }
    group.finish();
}

fn objectives(c: &mut Criterion) {
    let mut group = c.benchmark_group("objective_wm");
    let g = &grasps(2, 1, 16)[0];
    let u = Vector6::new(0.1, -0.3, 0.2, 0.5, 0.4, -0.2);
    group.bench_function("om_identity_m16", |b| {
        b.iter(|| black_box(g.objective(black_box(&u), Crit::WM, Cone::Exact)).0)
    });
    group.bench_function("enumeration_m16", |b| {
        b.iter(|| black_box(g.q_wm_enumerated(black_box(&u), Cone::Exact)).unwrap())
    });
    group.finish();
}

fn batches(c: &mut Criterion) {
    let mut group = c.benchmark_group("batch_w1_m8");
    group.sample_size(10);
    let (p, n) = batch(3, 64, 8);
    let spec = BatchSpec {
        dim: 3,
        grasps: 64,
        contacts: 8,
        points: &p,
        normals: &n,
        tangents: None,
        mu: &[0.5],
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: Crit::W1,
        options: DistanceOptions::default(),
    };
    for t in [1usize, 2] {
        group.bench_with_input(BenchmarkId::new("threads", t), &t, |b, &t| {
            b.iter(|| distance_batch(&spec, Some(t)).unwrap().d.len())
        });
    }
    group.finish();
}

criterion_group!(benches, distances, objectives, batches);
criterion_main!(benches);
