//! Criterion benches of the stiffness quality measure (LBR Definition 2): a planar 3×3 `K` and a
//! spatial 6×6 `K`, each with 8 object vertices (target and measurements: docs/benchmarks.md).
//!
//! `stiffness_quality/*` times `planar_quality` / `spatial_quality` on an already validated
//! matrix (the hot path of a planner scoring many placements of one object);
//! `stiffness_quality_validated/*` adds the validation `PlanarStiffness::new` /
//! `SpatialStiffness::new` (what the Python binding does per call).
use criterion::{Criterion, criterion_group, criterion_main};
use graspq::stiffness::{
    PlanarStiffness, SpatialStiffness, planar_quality, planar_spring_stiffness, spatial_quality,
    spatial_spring_stiffness,
};
use nalgebra::{Point2, Point3, Vector3};
use std::hint::black_box;

fn planar_case() -> (PlanarStiffness, Vec<Point2<f64>>) {
    let pts: Vec<Point2<f64>> = (0..8)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 8.0;
            Point2::new(1.3 * t.cos(), 0.8 * t.sin())
        })
        .collect();
    let fingers = [pts[0], pts[3], pts[5]];
    let normals = fingers.map(|p| -p.coords.normalize());
    let k = planar_spring_stiffness(&fingers, &normals, &[1.0, 2.0, 1.5], &[0.5]).unwrap();
    (PlanarStiffness::new(k).unwrap(), pts)
}

fn spatial_case() -> (SpatialStiffness, Vec<Point3<f64>>) {
    let mut verts = Vec::new();
    for sx in [-1.0, 1.0] {
        for sy in [-0.6, 0.6] {
            for sz in [-0.4, 0.4] {
                verts.push(Point3::new(sx, sy, sz));
            }
        }
    }
    let pts = [
        Point3::new(1.0, 0.1, 0.0),
        Point3::new(-1.0, -0.2, 0.1),
        Point3::new(0.2, 0.6, -0.1),
        Point3::new(-0.3, -0.6, 0.2),
    ];
    let normals = [-Vector3::x(), Vector3::x(), -Vector3::y(), Vector3::y()];
    let k = spatial_spring_stiffness(&pts, &normals, &[1.0, 1.2, 0.8, 1.1], &[0.4]).unwrap();
    (SpatialStiffness::new(k).unwrap(), verts)
}

fn bench(c: &mut Criterion) {
    let (kp, vp) = planar_case();
    let (ks, vs) = spatial_case();
    let mut g = c.benchmark_group("stiffness_quality");
    g.bench_function("planar_3x3_8_vertices", |b| {
        b.iter(|| planar_quality(black_box(&kp), black_box(&vp)).unwrap())
    });
    g.bench_function("spatial_6x6_8_vertices", |b| {
        b.iter(|| spatial_quality(black_box(&ks), black_box(&vs)).unwrap())
    });
    g.finish();
    let mut g = c.benchmark_group("stiffness_quality_validated");
    let (mp, ms) = (*kp.matrix(), *ks.matrix());
    g.bench_function("planar_3x3_8_vertices", |b| {
        b.iter(|| {
            planar_quality(
                &PlanarStiffness::new(black_box(mp)).unwrap(),
                black_box(&vp),
            )
            .unwrap()
        })
    });
    g.bench_function("spatial_6x6_8_vertices", |b| {
        b.iter(|| {
            spatial_quality(
                &SpatialStiffness::new(black_box(ms)).unwrap(),
                black_box(&vs),
            )
            .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
