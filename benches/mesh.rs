//! Criterion benches of the mesh capability: loading a 100k-triangle mesh, sampling 10k contacts,
//! scoring 10k sampled 4-contact grasps on one object, and one ZQ Example 2 hammer search trial
//! (the targets and the measurements are in docs/benchmarks.md).
//!
//! The 100k-triangle mesh (a UV sphere, 99 224 triangles) is generated here and written to a
//! temporary binary STL and OBJ; nothing big is committed.
use criterion::{Criterion, criterion_group, criterion_main};
use graspq::grasp_search::{
    ObjectGeometry, ScoreOptions, SearchCriterion, SearchOptions, optimize_parametric, score_batch,
    search_distance_options,
};
use graspq::mesh::{Cuboid, Mesh, Sphere, Surface};
use graspq::wrench::{ContactModel, SpatialContact};
use nalgebra::{Point3, Vector3};
use std::hint::black_box;
use std::io::Write;

/// A 100k-face sphere written as binary STL and as OBJ into a fresh temporary folder, which is
/// removed with both files when the returned `TempDir` is dropped.
fn big_mesh_files() -> (tempfile::TempDir, std::path::PathBuf, std::path::PathBuf) {
    let m = Sphere::new(Point3::origin(), 50.0)
        .unwrap()
        .to_mesh(158)
        .unwrap();
    assert!(m.faces().len() > 99_000, "{}", m.faces().len());
    let dir = tempfile::Builder::new()
        .prefix("graspq-bench-mesh-")
        .tempdir()
        .unwrap();
    let stl = dir.path().join("sphere100k.stl");
    let mut b = vec![0u8; 80];
    b.extend((m.faces().len() as u32).to_le_bytes());
    for (f, n) in m.faces().iter().zip(m.face_normals()) {
        b.extend(
            [n.x as f32, n.y as f32, n.z as f32]
                .iter()
                .flat_map(|x| x.to_le_bytes()),
        );
        for &i in f {
            let v = m.vertices()[i as usize];
            b.extend(
                [v.x as f32, v.y as f32, v.z as f32]
                    .iter()
                    .flat_map(|x| x.to_le_bytes()),
            );
        }
        b.extend([0u8, 0]);
    }
    std::fs::write(&stl, b).unwrap();
    let obj = dir.path().join("sphere100k.obj");
    let mut w = std::io::BufWriter::new(std::fs::File::create(&obj).unwrap());
    for v in m.vertices() {
        writeln!(w, "v {} {} {}", v.x as f32, v.y as f32, v.z as f32).unwrap();
    }
    for f in m.faces() {
        writeln!(w, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1).unwrap();
    }
    (dir, stl, obj)
}

use graspq::grasp_search::zq_hammer as hammer;

fn benches(c: &mut Criterion) {
    let (_dir, stl, obj) = big_mesh_files();
    let mut g = c.benchmark_group("mesh_load_100k");
    g.sample_size(10);
    g.bench_function("binary_stl", |b| {
        b.iter(|| black_box(Mesh::load(&stl).unwrap()))
    });
    g.bench_function("obj", |b| b.iter(|| black_box(Mesh::load(&obj).unwrap())));
    g.finish();

    let big = Mesh::load(&stl).unwrap();
    c.bench_function("mesh_sample_10k_contacts_100k_mesh", |b| {
        b.iter(|| black_box(big.sample_contacts(10_000, 7).unwrap()))
    });

    let cuboid = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))
        .unwrap()
        .to_mesh(4)
        .unwrap();
    let geo = ObjectGeometry::of_mesh(&cuboid);
    let model = ContactModel::Pcwf { mu: 0.5 };
    let grasps: Vec<Vec<SpatialContact>> = cuboid
        .sample_contacts(400, 3)
        .unwrap()
        .chunks_exact(4)
        .map(|g| {
            g.iter()
                .map(|p| SpatialContact::new(p.point.coords, p.normal, model, None).unwrap())
                .collect()
        })
        .collect();
    // 100 grasps per iteration (the wrench distances dominate; see the README for the 10k figure).
    let mut g = c.benchmark_group("mesh_score_100_grasps");
    g.sample_size(10);
    g.bench_function("distances_only_invariant_w1_wm", |b| {
        let opts = ScoreOptions {
            graspit: false,
            springs: None,
            ..Default::default()
        };
        b.iter(|| black_box(score_batch(&geo, &grasps, &opts)))
    });
    g.bench_function("all_measures", |b| {
        let opts = ScoreOptions::default();
        b.iter(|| black_box(score_batch(&geo, &grasps, &opts)))
    });
    g.bench_function("all_measures_search_tolerance", |b| {
        let opts = ScoreOptions {
            distance: search_distance_options(),
            ..Default::default()
        };
        b.iter(|| black_box(score_batch(&geo, &grasps, &opts)))
    });
    g.finish();

    let h = hammer();
    // The start: the centre of every contact's parameter box (C1–C3 fixed, C4 and C5 at α = 80,
    // β = π/2 and 3π/2).
    let x0: Vec<f64> = h
        .iter()
        .flat_map(|c| c.bounds.iter().map(|&(lo, hi)| 0.5 * (lo + hi)))
        .collect();
    let mut g = c.benchmark_group("mesh_hammer_search_trial");
    g.sample_size(10);
    // The default search (the local look screens line-search points and gives gradient
    // samples) against one that certifies every point, as a baseline measured in the same run.
    for (name, crit) in [("w1", SearchCriterion::w1()), ("wm", SearchCriterion::wm())] {
        for (suffix, look) in [("", true), ("_no_look", false)] {
            let opts = SearchOptions {
                criterion: crit.clone(),
                starts: 1,
                screen: 0,
                local_look: look,
                ..Default::default()
            };
            g.bench_function(format!("{name}{suffix}"), |b| {
                b.iter(|| black_box(optimize_parametric(&h, Some(&x0), &opts).unwrap()))
            });
        }
    }
    g.finish();

    // The centre is a kink where the search barely moves (its value is within 3e-4 of where
    // it ends), so it is not a typical trial: also the centre and 8 seeded uniform starts on
    // one thread, the time per trial being the time of all nine over 9.
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let mut g = c.benchmark_group("mesh_hammer_9_trials_1_thread");
    g.sample_size(10);
    for (name, crit) in [("w1", SearchCriterion::w1()), ("wm", SearchCriterion::wm())] {
        for (suffix, look) in [("", true), ("_no_look", false)] {
            let opts = SearchOptions {
                criterion: crit.clone(),
                starts: 9,
                screen: 0,
                seed: 2009,
                local_look: look,
                ..Default::default()
            };
            g.bench_function(format!("{name}{suffix}"), |b| {
                b.iter(|| {
                    one.install(|| black_box(optimize_parametric(&h, Some(&x0), &opts).unwrap()))
                })
            });
        }
    }
    g.finish();
}

criterion_group!(mesh, benches);
criterion_main!(mesh);
