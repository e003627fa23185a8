//! Criterion benches of ray shooting and the least contact forces (exact-cone SOCPs by
//! clarabel): random 4-contact grasps (points on the unit sphere, inward normals, μ = 0.5,
//! μ_s = 0.1) of every contact model, one ray (`w1`) and one balance (`sum`) each.
use criterion::{Criterion, criterion_group, criterion_main};
use graspq::wrench::Criterion as Crit;
use graspq::wrench::*;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

fn grasp(seed: u64, kind: ContactKind) -> SpatialGrasp {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let cs = (0..4)
        .map(|_| {
            let v = loop {
                let v = Vector3::from_fn(|_, _| rng.random::<f64>() * 2.0 - 1.0);
                if v.norm() > 0.1 && v.norm() <= 1.0 {
                    break v.normalize();
                }
            };
            SpatialContact::new(v, -v, kind.spatial_model(0.5, 0.1), None).unwrap()
        })
        .collect();
    SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
}

fn bench(c: &mut Criterion) {
    let w = [0.3, -0.2, 0.9, 0.1, 0.05, -0.1];
    for kind in ContactKind::ALL {
        let g = grasp(11, kind);
        c.bench_function(&format!("ray/{kind}/4"), |b| {
            b.iter(|| black_box(g.ray(black_box(&w), None, Crit::W1).unwrap()))
        });
        c.bench_function(&format!("contact_forces/{kind}/4"), |b| {
            b.iter(|| {
                black_box(
                    g.contact_forces(black_box(&w), None, ForceObjective::Sum)
                        .unwrap(),
                )
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
