//! ZQ Example 1 (section 5, Figs. 3–4): cuboid 80 × 30 × 30 mm, two antipodal PCwF couples
//! (`μ = 0.2`) on the midlines of the four long facets, couple 1 moved by `s1` along +x, couple 2
//! by `s2` along −x; the 21 × 21 grid `s1, s2 ∈ {0, 2, …, 40}` mm.
//!
//! With the invariant `G_i` the grasp depends on `s1 + s2` only (Theorem 1: `s1 − s2` translates
//! the contacts together); that is checked directly, then the grid is filled from the 41
//! distinct sums.
#![allow(clippy::needless_range_loop)] // grid and fixed-size index loops read like the maths
use graspq::wrench::*;

/// The paper's grasp at `(s1, s2)`, first tangents along the long axis (see the README for why).
fn grasp(s1: f64, s2: f64) -> SpatialGrasp {
    zq_cuboid_grasp(s1, s2, CuboidTangents::Axis).unwrap()
}

#[test]
fn grid_minima_ordering_and_linearisation_differences() {
    let lin = DistanceOptions {
        cone: Cone::Linearised { edges: 4 },
        ..Default::default()
    };
    let ex = DistanceOptions::audit();
    // depends on s1 + s2 only
    for (a, b) in [((10.0, 30.0), (40.0, 0.0)), ((26.0, 4.0), (0.0, 30.0))] {
        let (ga, gb) = (grasp(a.0, a.1), grasp(b.0, b.1));
        for crit in [Criterion::W1, Criterion::WM] {
            let (da, db) = (
                ga.distance_with(crit, &lin).d,
                gb.distance_with(crit, &lin).d,
            );
            assert!((da - db).abs() < 1e-9 * da.abs(), "{crit:?} {da} {db}");
        }
    }
    let by_sum: Vec<[f64; 4]> = (0..41)
        .map(|k| {
            let g = grasp(2.0 * k as f64, 0.0);
            let r: [Distance<6>; 4] = [
                g.distance_with(Criterion::W1, &ex),
                g.distance_with(Criterion::WM, &ex),
                g.distance_with(Criterion::W1, &lin),
                g.distance_with(Criterion::WM, &lin),
            ];
            for x in &r {
                assert!(x.force_closure, "s1 + s2 = {}", 2 * k);
                assert!(
                    x.gap() <= 1e-2 * x.d.abs(),
                    "gap {} at s1 + s2 = {}",
                    x.gap(),
                    2 * k
                );
            }
            // linearised cones are inner approximations: never more negative than exact
            assert!(r[2].d >= r[0].d - 1e-9 && r[3].d >= r[1].d - 1e-9);
            [r[0].d, r[1].d, r[2].d, r[3].d]
        })
        .collect();
    let grid = |v: usize| -> Vec<Vec<f64>> {
        (0..21)
            .map(|i| (0..21).map(|j| by_sum[i + j][v]).collect())
            .collect()
    };
    let (w1, wm, l1, lm) = (grid(0), grid(1), grid(2), grid(3));
    // minima at s1 = s2 = 40 mm, for both criteria, exact and linearised
    for g in [&w1, &wm, &l1, &lm] {
        let mut best = (0, 0, f64::INFINITY);
        for i in 0..21 {
            for j in 0..21 {
                if g[i][j] < best.2 {
                    best = (i, j, g[i][j]);
                }
            }
        }
        assert_eq!((2 * best.0, 2 * best.1), (40, 40));
    }
    // |d(0, W_c^1)| < |d(0, W_c^M)| everywhere
    for i in 0..21 {
        for j in 0..21 {
            assert!(w1[i][j].abs() < wm[i][j].abs());
        }
    }
    // the paper's average differences, 0.25 and 1.01 N·mm, to the printed precision
    let mean = |a: &Vec<Vec<f64>>, b: &Vec<Vec<f64>>| {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .map(|(x, y)| (x - y).abs())
            .sum::<f64>()
            / 441.0
    };
    let (d1, dm) = (mean(&w1, &l1), mean(&wm, &lm));
    assert!((d1 - 0.25).abs() < 0.005, "W_c^1 mean difference {d1}");
    assert!((dm - 1.01).abs() < 0.005, "W_c^M mean difference {dm}");
}
