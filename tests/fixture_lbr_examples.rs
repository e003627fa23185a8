//! LBR section V, Examples 2–6, reproduced by the optimal-fixture search (to the paper's printed
//! precision), and Example 3's graphical rule checked against the convex solve — including a
//! triangle where the rule is not optimal (docs/design.md, "Where the papers are loose").
use graspq::fixture::three::min_rho2_exact;
use graspq::fixture::{
    CombinationStatus, FingerCount, FixtureOptions, lbr_example2_polygon,
    lbr_example4_quadrilateral, optimal_fixture,
};
use graspq::geometry::Polygon;
use graspq::stiffness::Limiting;
use nalgebra::{Point2, Vector2};

fn poly(v: &[[f64; 2]]) -> Polygon {
    Polygon::from_rows(v).unwrap()
}

fn opts(n: FingerCount, k: f64, f_total: f64) -> FixtureOptions {
    FixtureOptions {
        stiffness: vec![k],
        f_total,
        ..FixtureOptions::new(n)
    }
}

fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn example2_polygon(b: f64) -> Polygon {
    lbr_example2_polygon(b).unwrap()
}

#[test]
fn example2_hexagon_hull_two_congruent_triplets() {
    let s3 = 3f64.sqrt();
    for (b, f_t) in [(1.0, 1.0), (2.0, 3.0)] {
        let f =
            optimal_fixture(&example2_polygon(b), &opts(FingerCount::Three, 10.0, f_t)).unwrap();
        let row = |e: [usize; 3]| {
            f.combinations
                .iter()
                .find(|c| c.edges == e)
                .and_then(|c| c.grasp.clone())
                .unwrap()
        };
        // Alternate-edge triplet: concurrency point at the centre, ρ_max = b, Q = (√3/2) f_T/b.
        let g = row([0, 4, 6]);
        assert!(near(g.circumradius * g.zeta, s3 / 4.0 * b, 1e-12));
        assert!(g.center.coords.norm() < 1e-6 * b);
        assert!(near(g.rho_max, b, 1e-7 * b));
        assert!(near(g.q, s3 / 2.0 * f_t / b, 1e-7));
        assert_eq!(g.limiting, Limiting::Rotational);
        // The other triplet: congruent triangle, p on the symmetry line √3b/6 from the centre,
        // ρ_max² = 19/12 b², Q = (6√3/19) f_T/b.
        let h = row([1, 5, 9]);
        assert!(near(h.circumradius * h.zeta, s3 / 4.0 * b, 1e-12));
        assert!((h.center - Point2::new(0.0, s3 / 6.0 * b)).norm() < 1e-6 * b);
        assert!(near(h.rho_max.powi(2), 19.0 / 12.0 * b * b, 1e-7 * b * b));
        assert!(near(h.q, 6.0 * s3 / 19.0 * f_t / b, 1e-7));
        // The alternate-edge grasp is the global optimum.
        assert_eq!(f.best_combination().unwrap().edges, vec![0, 4, 6]);
        assert_eq!(
            format!("{:.4}", f.q()),
            format!("{:.4}", s3 / 2.0 * f_t / b)
        );
    }
}

#[test]
fn definition2_not_eq11_when_sigma_is_small() {
    // With soft contacts (k = 0.5) σ = 0.75 < μ_eq = 0.866: Q is σ, not eq. 11's μ_eq.
    let f = optimal_fixture(&example2_polygon(1.0), &opts(FingerCount::Three, 0.5, 1.0)).unwrap();
    let g = f.grasp().unwrap();
    assert!(near(g.sigma[0], 0.75, 1e-12));
    assert!(near(g.q, 0.75, 1e-12));
    assert_eq!(g.limiting, Limiting::Translational);
    assert!(g.mu_eq > g.q);
}

/// The paper's graphical rule for a triangle: `p0` (centre of the smallest enclosing disc) if it
/// lies in `S`, else the first point of `S` on the half-line from `p0` perpendicular to the longest
/// edge.
fn graphical_rule(s: &[Point2<f64>], p0: Point2<f64>, u: Vector2<f64>) -> Option<Point2<f64>> {
    let hit = |u: Vector2<f64>| {
        let n = s.len();
        let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
        for i in 0..n {
            let (a, b) = (s[i], s[(i + 1) % n]);
            let e = b - a;
            let out = Vector2::new(e.y, -e.x); // outward normal of a CCW polygon
            let (c, d) = (out.dot(&(p0 - a)), out.dot(&u));
            if d.abs() < 1e-15 {
                if c > 1e-12 {
                    return None;
                }
                continue;
            }
            if d > 0.0 {
                hi = hi.min(-c / d);
            } else {
                lo = lo.max(-c / d);
            }
        }
        (lo <= hi + 1e-12).then(|| (lo, p0 + u * lo))
    };
    match (hit(u), hit(-u)) {
        (Some(a), Some(b)) => Some(if a.0 <= b.0 { a.1 } else { b.1 }),
        (a, b) => a.or(b).map(|x| x.1),
    }
}

fn rho(v: &[Point2<f64>], p: Point2<f64>) -> f64 {
    v.iter().map(|q| (q - p).norm()).fold(0.0, f64::max)
}

#[test]
fn example3_triangles_and_the_graphical_rule() {
    let opt = opts(FingerCount::Three, 1.0, 1.0);
    // (a) Acute triangle: p0 = circumcentre lies in S and is the optimum.
    let acute = poly(&[[0.0, 0.0], [4.0, 0.0], [1.5, 3.0]]);
    let f = optimal_fixture(&acute, &opt).unwrap();
    let g = f.grasp().unwrap();
    let (p0, r0) = acute.geometric_center();
    assert!((g.center - p0).norm() < 1e-6);
    assert!(near(g.rho_max, r0, 1e-8));

    // (b) Obtuse triangles with AB = (0,0)-(1,0) the longest edge, p0 = (0.5, 0).
    let cases = [
        // C, whether p0 ∈ S, whether the rule is optimal
        ([0.3, 0.3], true, true),
        ([0.1, 0.1], false, true),
        ([0.1, 0.05], false, false),
    ];
    for (c, p0_in_s, rule_ok) in cases {
        let tri = poly(&[[0.0, 0.0], [1.0, 0.0], c]);
        let v = tri.vertices().to_vec();
        let f = optimal_fixture(&tri, &opt).unwrap();
        let g = f.grasp().unwrap();
        let (p0, _) = tri.geometric_center();
        assert!((p0 - Point2::new(0.5, 0.0)).norm() < 1e-12);
        let rule = graphical_rule(&g.region, p0, Vector2::new(0.0, 1.0)).unwrap();
        assert_eq!((rule - p0).norm() < 1e-9, p0_in_s, "C = {c:?}");
        // The convex solve agrees with the exact piecewise solution …
        let setup = graspq::fixture::setup::Setup::new(&tri, vec![1.0; 3], 1.0, 0.0);
        let local: Vec<Point2<f64>> = g.region.iter().map(|p| setup.local(p)).collect();
        let (d2, _) = min_rho2_exact(&setup, &local).unwrap();
        assert!(near(g.rho_max, setup.units.frame.length(d2.sqrt()), 1e-7));
        // … and is never worse than the rule; the rule is optimal exactly when claimed.
        let (r_rule, r_opt) = (rho(&v, rule), g.rho_max);
        assert!(r_opt <= r_rule + 1e-7);
        assert_eq!(
            near(r_rule, r_opt, 1e-6),
            rule_ok,
            "C = {c:?}: rule {r_rule}, opt {r_opt}"
        );
        if !rule_ok {
            // C = (0.1, 0.05): the rule gives (0.5, −0.75), ρ = 0.9014; the optimum is
            // (0.3, −0.35), ρ = 0.7826, off the half-line — so the rule is not a theorem.
            assert!((rule - Point2::new(0.5, -0.75)).norm() < 1e-9);
            assert!((g.center - Point2::new(0.3, -0.35)).norm() < 1e-5);
            assert_eq!(format!("{r_opt:.4}"), "0.7826");
        }
    }
}

#[test]
fn example4_quadrilateral() {
    // The paper's numbers are in units of k; the four-finger model (Lemma 5) has no f_T and μ_eq
    // is scale-free, so they hold for every b and f_T: check b = 1 and 2.5, f_T = 1 and 7, and
    // that Q scales with k.
    for (b, f_t, k) in [(1.0, 1.0, 1.0), (2.5, 7.0, 1.0), (1.0, 1.0, 3.0)] {
        let p = lbr_example4_quadrilateral(b).unwrap();
        let f = optimal_fixture(&p, &opts(FingerCount::Four, k, f_t)).unwrap();
        let g = f.grasp().unwrap();
        assert_eq!(format!("{:.3}", g.sigma[0] / k), "1.684");
        assert_eq!(format!("{:.3}", g.mu_eq / k), "1.882");
        assert_eq!(format!("{:.3}", g.q / k), "1.684");
        assert_eq!(g.limiting, Limiting::Translational);
        // Centre of compliance at the geometric centre (0.5b, 0.125b).
        assert!((g.center - Point2::new(0.5 * b, 0.125 * b)).norm() < 1e-6 * b);
        let (gc, _) = p.geometric_center();
        assert!((gc - Point2::new(0.5 * b, 0.125 * b)).norm() < 1e-12 * b);
        // Two fingers on the base edge, spread to its ends; one each on edges 1 and 3.
        let c = f.best_combination().unwrap();
        assert_eq!(c.edges, vec![0, 0, 1, 3]);
        assert_eq!(c.status, CombinationStatus::Optimal);
        let base: Vec<f64> = g.fingers[..2].iter().map(|f| f.arc_length).collect();
        assert!(base[0].abs() < 1e-7 * b && (base[1] - b).abs() < 1e-7 * b);
        assert!(f.gap <= 1e-9);
    }
}

#[test]
fn example5_rectangle() {
    for (a, b) in [(2.0, 1.0), (1.0, 1.0), (0.5, 3.0)] {
        let p = poly(&[[-a, -b], [a, -b], [a, b], [-a, b]]);
        let f = optimal_fixture(&p, &opts(FingerCount::Four, 1.0, 1.0)).unwrap();
        let g = f.grasp().unwrap();
        assert!(near(g.q, 2.0, 1e-9) && near(g.sigma[0], 2.0, 1e-12));
        assert!(near(g.mu_eq, 2.0, 1e-9));
        assert!(near(g.mu, 2.0 * (a * a + b * b), 1e-8));
        // Every finger at an end of its edge.
        for fi in &g.fingers {
            let len = p.edge(fi.edge).length;
            assert!(fi.arc_length.min(len - fi.arc_length) < 1e-7, "{fi:?}");
        }
        assert_eq!(f.combinations.len(), 1);
    }
}

#[test]
fn example6_equilateral_triangle() {
    let s3 = 3f64.sqrt();
    let p = poly(&[[0.0, 0.0], [1.0, 0.0], [0.5, s3 / 2.0]]);
    let f = optimal_fixture(&p, &opts(FingerCount::Four, 1.0, 1.0)).unwrap();
    let c = f.best_combination().unwrap();
    let g = f.grasp().unwrap();
    // Two fingers on the base (edge 0), one on each side edge.
    assert_eq!(c.edges, vec![0, 0, 1, 2]);
    // Base fingers at opposite ends of the base.
    assert!(g.fingers[0].arc_length.abs() < 1e-6);
    assert!((g.fingers[1].arc_length - 1.0).abs() < 1e-6);
    // The side fingers' force lines meet at the centre of symmetry.
    let centre = Point2::new(0.5, s3 / 6.0);
    for fi in &g.fingers[2..] {
        let d = centre - fi.point;
        let off = (d.x * fi.normal.y - d.y * fi.normal.x).abs();
        assert!(off < 1e-6, "{fi:?}");
    }
    assert!((g.center - centre).norm() < 1e-6);
    // σ_min = 1.5k for this combination; the optimum reaches it.
    assert!(near(g.sigma[0], 1.5, 1e-12) && near(g.q, 1.5, 1e-9));
}
