//! Criterion benches of the optimal-fixture search (LBR V), single thread (`parallel = false`):
//! three fingers on random convex n-gons (n = 10, 20, 40) and four fingers (n = 6, 9, 12).
//! The targets and the measurements are in docs/benchmarks.md.
use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use graspq::fixture::{FingerCount, FixtureOptions, optimal_fixture};
use graspq::geometry::Polygon;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

fn random_convex(n: usize, seed: u64) -> Polygon {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut ang: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    ang.sort_by(f64::total_cmp);
    let v: Vec<[f64; 2]> = ang.iter().map(|t| [1.4 * t.cos(), t.sin()]).collect();
    Polygon::from_rows(&v).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("fixture");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for (fingers, sizes) in [
        (FingerCount::Three, [10, 20, 40]),
        (FingerCount::Four, [6, 9, 12]),
    ] {
        for n in sizes {
            let p = random_convex(n, 7);
            let o = FixtureOptions {
                parallel: false,
                ..FixtureOptions::new(fingers)
            };
            let f = optimal_fixture(&p, &o).unwrap();
            eprintln!(
                "{} fingers, {n}-gon: {} combinations, Q = {:.6}, certified gap {:.1e}",
                fingers.get(),
                f.combinations.len(),
                f.q(),
                f.gap
            );
            g.bench_with_input(
                BenchmarkId::new(format!("{}_fingers", fingers.get()), n),
                &p,
                |b, p| b.iter(|| optimal_fixture(black_box(p), &o).unwrap()),
            );
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
