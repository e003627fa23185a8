//! Units must not change answers (fixture side, LBR V). Four fingers: `Q ∝ k`, independent of
//! the polygon's size. Three fingers (Lemma 3, `μ = f_T(2aζ + r)`): `σ ∝ k`, `μ_eq ∝ f_T/L`
//! with the finger radius a length. Finger points and centres move with the polygon. The
//! reported examples as regressions — LBR Example 4 (`Q = 1.6838k`) at `k = 1e13`, `k = 1e−14`
//! and the polygon scaled ×1e±7 reported "no admissible combination" — and property tests over
//! random convex polygons, sizes and stiffnesses 1e−6..1e6, rotations and shifts.
use graspq::fixture::{FingerCount, Fixture, FixtureOptions, optimal_fixture};
use graspq::geometry::Polygon;
use nalgebra::{Point2, Rotation2, Vector2};
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const QUAD: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [0.7, 0.6], [0.15, 0.45]];

fn solve(v: &[[f64; 2]], fingers: FingerCount, k: f64, f_total: f64, r: f64) -> Fixture {
    let o = FixtureOptions {
        stiffness: vec![k],
        f_total,
        finger_radius: r,
        ..FixtureOptions::new(fingers)
    };
    optimal_fixture(&Polygon::from_rows(v).unwrap(), &o).unwrap()
}

fn map(v: &[[f64; 2]], f: impl Fn(Point2<f64>) -> Point2<f64>) -> Vec<[f64; 2]> {
    v.iter()
        .map(|p| f(Point2::new(p[0], p[1])))
        .map(|p| [p.x, p.y])
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs())
    }
}

#[test]
fn example4_at_extreme_stiffness() {
    let q0 = solve(&QUAD, FingerCount::Four, 1.0, 1.0, 0.0).q();
    assert_eq!(format!("{q0:.4}"), "1.6838");
    for k in [1e13, 1e-14, 1e-200, 1e200] {
        let f = solve(&QUAD, FingerCount::Four, k, 1.0, 0.0);
        assert_eq!(f.status(), "optimal", "k = {k:e}");
        assert_eq!(format!("{:.4}", f.q() / k), "1.6838", "k = {k:e}");
        assert!(
            rel(f.q(), q0 * k) <= 1e-9,
            "k = {k:e}: {} vs {}",
            f.q(),
            q0 * k
        );
        let g = f.grasp().unwrap();
        assert!(rel(g.mu_eq, 1.882 * k) <= 1e-3 && rel(g.sigma[0], g.q) == 0.0);
        assert!(f.gap <= 1e-9);
    }
}

#[test]
fn example4_at_extreme_sizes_and_shifts() {
    let base = solve(&QUAD, FingerCount::Four, 1.0, 1.0, 0.0);
    let q0 = base.q();
    let g0 = base.grasp().unwrap();
    for s in [1e7, 1e-7, 1e-150, 1e150] {
        let f = solve(&map(&QUAD, |p| p * s), FingerCount::Four, 1.0, 1.0, 0.0);
        assert_eq!(f.status(), "optimal", "size × {s:e}");
        assert!(rel(f.q(), q0) <= 1e-9, "size × {s:e}: {} vs {q0}", f.q());
        let g = f.grasp().unwrap();
        assert!((g.center - Point2::new(0.5, 0.125) * s).norm() <= 1e-6 * s);
        assert!(rel(g.mu, g0.mu * s * s) <= 1e-9 && rel(g.rho_max, g0.rho_max * s) <= 1e-9);
    }
    // A power-of-two size: bit-identical, up to the exact rescaling.
    let s = 2f64.powi(-40);
    let f = solve(&map(&QUAD, |p| p * s), FingerCount::Four, 1.0, 1.0, 0.0);
    let g = f.grasp().unwrap();
    assert_eq!(
        (f.q(), g.center, g.rho_max),
        (q0, g0.center * s, g0.rho_max * s)
    );
    // Shifted by 1e6: the shift rounds the input by ~1e−10 (the Q printed before, 1.683772233884992,
    // is that polygon's), so compare with the same rounded polygon shifted back (exactly).
    let t = Vector2::new(1e6, -1e6);
    let shifted = map(&QUAD, |p| p + t);
    let back = map(&shifted, |p| p - t);
    let f = solve(&shifted, FingerCount::Four, 1.0, 1.0, 0.0);
    let b = solve(&back, FingerCount::Four, 1.0, 1.0, 0.0);
    assert_eq!(f.q(), b.q());
    assert!((f.grasp().unwrap().center - t - b.grasp().unwrap().center).norm() <= 1e-9);
    assert!(rel(f.q(), q0) <= 1e-9);
}

#[test]
fn three_fingers_at_extreme_units() {
    // LBR Example 2's hexagon (alternate edges): Q = μ_eq = (√3/2) f_T/b when σ ≫ μ_eq.
    let s3 = 3f64.sqrt();
    let hex: Vec<[f64; 2]> = (0..6)
        .map(|i| {
            let t = std::f64::consts::PI / 3.0 * i as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    let mut notched = hex.clone(); // an extra vertex mid-edge keeps the alternate-edge triplet
    notched.insert(1, [0.75, s3 / 4.0]);
    for (b, f_t, k) in [
        (1e-150, 1e-140, 1e20),
        (1e7, 1e13, 1e14),
        (1e-7, 1e-20, 1e-6),
    ] {
        let f = solve(&map(&hex, |p| p * b), FingerCount::Three, k, f_t, 0.0);
        assert_eq!(f.status(), "optimal", "b = {b:e}");
        let g = f.grasp().unwrap();
        assert!(
            rel(g.mu_eq, s3 / 2.0 * f_t / b) <= 1e-9,
            "b = {b:e}: {}",
            g.mu_eq
        );
        assert!(rel(g.sigma[0], 1.5 * k) <= 1e-9);
        assert!(rel(f.q(), g.mu_eq.min(g.sigma[0])) == 0.0);
        assert!(g.center.coords.norm() <= 1e-9 * b);
        assert!(
            rel(
                f.grasp().unwrap().fingers.iter().map(|f| f.preload).sum(),
                f_t
            ) <= 1e-12
        );
        let _ = solve(&map(&notched, |p| p * b), FingerCount::Three, k, f_t, 0.0);
    }
}

#[test]
fn polygon_validation_does_not_depend_on_size_or_position() {
    // The shoelace area of raw coordinates cancelled away for a polygon far from the origin, and
    // overflowed for a huge one: both were "collinear".
    let area0 = Polygon::from_rows(&QUAD).unwrap().area();
    // (Shifts chosen so that the collinear loop stays exactly collinear after rounding.)
    let tiny = (2f64.powi(-664), 2f64.powi(-630));
    for (s, t) in [(1.0, 1e8), (1.0, -1e12), (1e-300, 0.0), tiny, (1e200, 0.0)] {
        let v = map(&QUAD, |p| p * s + Vector2::new(t, 2.0 * t));
        let p = Polygon::from_rows(&v).unwrap_or_else(|e| panic!("×{s:e} + {t:e}: {e}"));
        assert!(p.is_convex() && p.input_is_ccw());
        assert_eq!(p.hull().len(), 4);
        if t == 0.0 {
            assert!(
                rel(p.area(), area0 * s * s) <= 1e-12,
                "×{s:e}: {}",
                p.area()
            );
            let (c, r) = p.geometric_center();
            // (Compared divided by s: a norm of 1e200s overflows.)
            assert!((c / s - Point2::new(0.5, 0.125)).norm() <= 1e-12 && r > 0.5 * s);
        }
        // A collinear loop at the same scale and position is still rejected.
        let line = map(&[[0.0, 0.0], [1.0, 1.0], [3.0, 3.0], [2.0, 2.0]], |p| {
            p * s + Vector2::new(t, 2.0 * t)
        });
        let e = Polygon::from_rows(&line).unwrap_err().to_string();
        assert!(
            e.contains("collinear") || e.contains("not simple"),
            "×{s:e}: {e}"
        );
    }
}

#[test]
fn answers_too_large_for_f64_are_errors() {
    // μ ∝ k L² of Example 4 at size 1e200 is ~1e400; Q itself (1.68k) would fit, but no
    // reported number may be a silent ∞.
    let big = map(&QUAD, |p| p * 1e200);
    let o = FixtureOptions::new(FingerCount::Four);
    let e = optimal_fixture(&Polygon::from_rows(&big).unwrap(), &o).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange", "{e}");
    assert!(e.to_string().contains("mu"), "{e}");
    // At 1e150 everything fits.
    let f = solve(&map(&QUAD, |p| p * 1e150), FingerCount::Four, 1.0, 1.0, 0.0);
    assert!(f.grasp().unwrap().mu.is_finite());
}

/// A random convex polygon: `n` points at random angles on an ellipse (convex position).
fn random_convex(n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut ang: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    ang.sort_by(f64::total_cmp);
    let (ax, ay) = (rng.random_range(0.8..1.6), rng.random_range(0.6..1.2));
    ang.iter().map(|t| [ax * t.cos(), ay * t.sin()]).collect()
}

/// A power of ten in [1e−6, 1e6].
fn decade() -> impl Strategy<Value = f64> {
    (-6.0..6.0f64).prop_map(|e| 10f64.powf(e))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn fixture_q_is_homogeneous_and_frame_invariant(
        seed in 0u64..1000,
        n in 5usize..7,
        size in decade(),
        stiff in decade(),
        preload in decade(),
        radius in 0.0..0.2f64,
        angle in -3.2f64..3.2,
        shift in (-100.0f64..100.0, -100.0f64..100.0),
    ) {
        // Lengths × size, rotated by `angle` and shifted by `shift` sizes; stiffness × stiff.
        // Four fingers: Q × stiff. Three fingers with f_T × stiff·size (so that μ_eq ∝ f_T/L
        // scales like σ ∝ k): Q × stiff and the same optimum; with f_T × preload instead, every
        // table row's σ_min scales by stiff and its μ_eq by preload/size.
        let v = random_convex(n, seed);
        let r = Rotation2::new(angle);
        let t = Vector2::new(shift.0, shift.1) * size;
        let motion = |p: Point2<f64>| r * (p * size) + t;
        let w = map(&v, motion);
        for (fingers, f_t) in [
            (FingerCount::Four, 1.0),
            (FingerCount::Three, stiff * size),
            (FingerCount::Three, preload),
        ] {
            let a = solve(&v, fingers, 1.0, 1.0, radius);
            let b = solve(&w, fingers, stiff, f_t, radius * size);
            prop_assert_eq!(a.combinations.len(), b.combinations.len());
            let mu_eq_scale = if fingers == FingerCount::Four { stiff } else { f_t / size };
            for (ra, rb) in a.combinations.iter().zip(&b.combinations) {
                let rb = b.combinations.iter().find(|c| c.edges == ra.edges).unwrap_or(rb);
                prop_assert!(rel(rb.sigma_min, ra.sigma_min * stiff) <= 1e-9);
                if let (Some(ga), Some(gb)) = (&ra.grasp, &rb.grasp) {
                    if fingers == FingerCount::Three {
                        // Exact (convex, polished): μ_eq to 1e−9.
                        prop_assert!(rel(gb.mu_eq, ga.mu_eq * mu_eq_scale) <= 1e-9,
                            "{:?}: μ_eq {} vs {}", ra.edges, gb.mu_eq, ga.mu_eq * mu_eq_scale);
                    } else {
                        // Four fingers: each row's value is certified to its own gap
                        // (q_upper − q; up to ~1e−8 on poor rows, ~1e−15 on good ones).
                        let slack = 1e-9 * gb.q + (ga.q_upper - ga.q) * stiff + (gb.q_upper - gb.q);
                        prop_assert!((gb.q - ga.q * stiff).abs() <= slack,
                            "{:?}: q {} vs {}", ra.edges, gb.q, ga.q * stiff);
                    }
                    // (μ_eq is the objective; its maximiser, hence ρ_max and μ alone, need
                    // not be unique on a combination.)
                }
            }
            if f_t == preload && fingers == FingerCount::Three {
                continue; // σ and μ_eq scale differently: the optimum may move.
            }
            // Q to 1e−9 (plus the certified gaps of four-finger searches, ~1e−15 in practice).
            prop_assert!(rel(b.q(), a.q() * stiff) <= 1e-9 + a.gap + b.gap, "{:?}: Q {} vs {}", fingers, b.q(), a.q() * stiff);
            prop_assert!(b.gap <= 1e-6 && a.gap <= 1e-6);
            // Where it is unique (three fingers: ρ_max² is strictly convex on S), the optimal
            // placement moves with the polygon. Four-finger maximisers of μ_eq may form a flat
            // set (e.g. suprema on the boundary), so only their value is compared.
            if fingers == FingerCount::Four {
                continue;
            }
            if let (Some(ga), Some(gb)) = (a.grasp(), b.grasp()) {
                prop_assert!((gb.center - motion(ga.center)).norm() <= 1e-9 * size, "centre {} vs {}", gb.center, motion(ga.center));
                // The farthest vertex is a tie at the optimum in general: check that a's
                // farthest vertex, moved, is one of b's farthest.
                let d = (motion(ga.farthest_vertex) - gb.center).norm();
                prop_assert!(rel(d, gb.rho_max) <= 1e-6, "{} vs {}", d, gb.rho_max);
                for (fa, fb) in ga.fingers.iter().zip(&gb.fingers) {
                    prop_assert_eq!(fa.edge, fb.edge);
                    prop_assert!((fb.point - motion(fa.point)).norm() <= 1e-9 * size, "finger {} vs {}", fb.point, motion(fa.point));
                    prop_assert!((fb.normal - r * fa.normal).norm() <= 1e-9);
                }
            }
        }
    }

    #[test]
    fn power_of_two_units_give_bit_identical_fixtures(
        seed in 0u64..1000,
        i in -200i32..200,
        j in -200i32..200,
    ) {
        let (sl, sk) = (2f64.powi(i), 2f64.powi(j));
        let v = random_convex(6, seed);
        let w = map(&v, |p| p * sl);
        for fingers in [FingerCount::Three, FingerCount::Four] {
            let f_t = if fingers == FingerCount::Three { sk * sl } else { 1.0 };
            let a = solve(&v, fingers, 1.0, 1.0, 0.05);
            let b = solve(&w, fingers, sk, f_t, 0.05 * sl);
            prop_assert_eq!(b.q(), a.q() * sk);
            if let (Some(ga), Some(gb)) = (a.grasp(), b.grasp()) {
                prop_assert_eq!(gb.center, ga.center * sl);
                prop_assert_eq!(gb.mu_eq, ga.mu_eq * sk);
                let pa: Vec<Point2<f64>> = ga.fingers.iter().map(|f| f.point * sl).collect();
                let pb: Vec<Point2<f64>> = gb.fingers.iter().map(|f| f.point).collect();
                prop_assert_eq!(pa, pb);
            }
        }
    }
}
