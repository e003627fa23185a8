//! Units must not change answers (stiffness side): the reported examples of extreme scales, as
//! regressions. Under a force scale `s` (`K → sK`) every stiffness (σ, μ, μ_eq, Q) scales by
//! `s` and every length (centre, pitch, ρ_max) stays; `max_deflection` scales by `1/s`. Each
//! example is checked against the unscaled answer to `1e−9` relative, at scales where the answer
//! is representable, and answers that are not representable are clear errors.
use graspq::stiffness::{HertzBody, three_finger_polygon_stiffness};
use graspq::stiffness::{
    PlanarStiffness, SpatialStiffness, hertz_contact, planar_max_deflection, planar_principal,
    planar_quality, planar_spring_stiffness, spatial_max_deflection, spatial_principal,
    spatial_quality, spatial_spring_stiffness,
};
use nalgebra::{Matrix3, Matrix6, Point2, Point3, Vector2, Vector3};
use std::f64::consts::PI;

fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

fn assert_rel(a: f64, b: f64, what: &str) {
    assert!(a.is_finite() && b.is_finite(), "{what}: {a:e} vs {b:e}");
    assert!(rel_close(a, b, 1e-9), "{what}: {a:e} vs {b:e}");
}

/// LBR Example 1 at λ = 1 (regular pentagon of edge 1, k_n = k_t = 1) and its vertices.
fn example1() -> (Matrix3<f64>, Vec<Point2<f64>>) {
    let r = 0.5 / (PI / 5.0).sin();
    let v: Vec<Point2<f64>> = (0..5)
        .map(|i| {
            let t = PI / 2.0 - 2.0 * PI / 5.0 * i as f64;
            Point2::new(r * t.cos(), r * t.sin())
        })
        .collect();
    let inward = |p: &Point2<f64>, q: &Point2<f64>| Vector2::new(q.y - p.y, p.x - q.x).normalize();
    let mid = Point2::from((v[2].coords + v[3].coords) / 2.0);
    let normals = [
        inward(&v[2], &v[3]),
        inward(&v[0], &v[1]),
        inward(&v[4], &v[0]),
    ];
    let k = planar_spring_stiffness(&[mid, v[1], v[4]], &normals, &[1.0], &[1.0]).unwrap();
    (k, v)
}

/// A frictional spatial grasp of a box (four contacts) and the box's vertices.
fn box_grasp() -> (Matrix6<f64>, Vec<Point3<f64>>) {
    let pts = [
        Point3::new(1.0, 0.2, 0.1),
        Point3::new(-1.0, -0.1, 0.2),
        Point3::new(0.3, 0.5, -0.1),
        Point3::new(-0.2, -0.5, 0.3),
    ];
    let ns = [
        Vector3::new(-1.0, 0.0, 0.0),
        Vector3::new(1.0, 0.0, 0.0),
        Vector3::new(0.0, -1.0, 0.0),
        Vector3::new(0.0, 0.6, 0.8),
    ];
    let k = spatial_spring_stiffness(&pts, &ns, &[2.0, 1.0, 1.5, 1.0], &[0.7]).unwrap();
    let mut v = Vec::new();
    for x in [-1.0, 1.0] {
        for y in [-0.5, 0.5] {
            for z in [-0.4, 0.4] {
                v.push(Point3::new(x, y, z));
            }
        }
    }
    (k, v)
}

#[test]
fn planar_quality_at_extreme_force_scales() {
    let (k, v) = example1();
    let a = planar_quality(&PlanarStiffness::new(k).unwrap(), &v).unwrap();
    for s in [1e-200, 1e-14, 1e13, 1e155, 1e300] {
        let b = planar_quality(&PlanarStiffness::new(k * s).unwrap(), &v).unwrap();
        assert_rel(b.q, a.q * s, &format!("Q at s = {s:e}"));
        for i in 0..2 {
            assert_rel(b.sigma[i], a.sigma[i] * s, &format!("σ{i} at s = {s:e}"));
        }
        assert_rel(b.mu, a.mu * s, "μ");
        assert_rel(b.mu_eq, a.mu_eq * s, "μ_eq");
        assert_rel(b.rho_max, a.rho_max, "ρ_max");
        assert!((b.center - a.center).norm() <= 1e-9 * a.rho_max);
        assert_eq!(
            (b.limiting, b.farthest_vertex),
            (a.limiting, a.farthest_vertex)
        );
    }
}

#[test]
fn planar_quality_at_extreme_length_scales() {
    // Lengths × λ: K11 → K11/λ, K12 → K12, K22 → λ K22; σ, μ_eq, Q → /λ, μ → λμ, ρ → λρ.
    let (k, v) = example1();
    let a = planar_quality(&PlanarStiffness::new(k).unwrap(), &v).unwrap();
    for l in [1e-150f64, 1e-7, 1e7, 1e150] {
        let mut m = k;
        for r in 0..3 {
            for c in 0..3 {
                let t = (r < 2) as i32 + (c < 2) as i32; // translational indices
                m[(r, c)] *= l.powi(1 - t);
            }
        }
        let vs: Vec<Point2<f64>> = v.iter().map(|p| p * l).collect();
        let b = planar_quality(&PlanarStiffness::new(m).unwrap(), &vs).unwrap();
        assert_rel(b.q, a.q / l, &format!("Q at λ = {l:e}"));
        assert_rel(b.sigma[0], a.sigma[0] / l, "σ");
        assert_rel(b.mu, a.mu * l, "μ");
        assert_rel(b.mu_eq, a.mu_eq / l, "μ_eq");
        assert_rel(b.rho_max, a.rho_max * l, "ρ_max");
        assert!((b.center - a.center * l).norm() <= 1e-9 * a.rho_max * l);
    }
}

#[test]
fn planar_principal_at_extreme_scales() {
    let (k, _) = example1();
    let a = planar_principal(&PlanarStiffness::new(k).unwrap()).unwrap();
    for s in [1e-300, 1e-200, 1e155, 1e300] {
        let b = planar_principal(&PlanarStiffness::new(k * s).unwrap()).unwrap();
        assert_rel(b.sigma[0], a.sigma[0] * s, "σ1");
        assert_rel(b.sigma[1], a.sigma[1] * s, "σ2");
        assert_rel(b.mu, a.mu * s, "μ");
        assert!((b.center - a.center).norm() <= 1e-9 * (1.0 + a.center.coords.norm()));
    }
}

#[test]
fn spatial_quality_at_extreme_force_scales() {
    // The reported case: a 6×6 SPD K × 1e155 moved Q/s by 28 % (a squared entry overflowed in
    // the eigen solver's threshold).
    let (k, v) = box_grasp();
    let a = spatial_quality(&SpatialStiffness::new(k).unwrap(), &v).unwrap();
    let pa = spatial_principal(&SpatialStiffness::new(k).unwrap()).unwrap();
    for s in [1e-200, 1e-14, 1e13, 1e155, 1e300] {
        let ks = SpatialStiffness::new(k * s).unwrap();
        let b = spatial_quality(&ks, &v).unwrap();
        assert_rel(b.q, a.q * s, &format!("Q at s = {s:e}"));
        for i in 0..3 {
            assert_rel(b.sigma[i], a.sigma[i] * s, "σ");
            assert_rel(b.mu[i], a.mu[i] * s, "μ");
            assert_rel(b.mu_eq[i], a.mu_eq[i] * s, "μ_eq");
            assert_rel(b.rho_max[i], a.rho_max[i], "ρ_max");
            assert!((b.pitch[i] - a.pitch[i]).abs() <= 1e-9 * a.rho_max[i]);
        }
        let pb = spatial_principal(&ks).unwrap();
        for i in 0..3 {
            assert_rel(pb.sigma[i], pa.sigma[i] * s, "principal σ");
            assert_rel(pb.mu[i], pa.mu[i] * s, "principal μ");
            assert!((pb.axis_point[i] - pa.axis_point[i]).norm() <= 1e-9);
            assert!((pb.pitch[i] - pa.pitch[i]).abs() <= 1e-9);
        }
    }
}

#[test]
fn max_deflection_at_extreme_force_scales() {
    // K × s: C → C/s, so the value → value/s and the worst unit wrench is the same. The
    // reported cases: K6 × 1e−200 gave a NaN wrench, K6 × 1e300 an infinite one with value 0.
    let (k6, v6) = box_grasp();
    let a = spatial_max_deflection(&SpatialStiffness::new(k6).unwrap(), &v6).unwrap();
    let (k3, v3) = example1();
    let a3 = planar_max_deflection(&PlanarStiffness::new(k3).unwrap(), &v3).unwrap();
    for s in [1e-200, 1e-14, 1e13, 1e155, 1e300] {
        let b = spatial_max_deflection(&SpatialStiffness::new(k6 * s).unwrap(), &v6).unwrap();
        assert_rel(b.value, a.value / s, &format!("deflection at s = {s:e}"));
        assert_eq!(b.vertex, a.vertex);
        assert!(
            (b.wrench - a.wrench).norm() <= 1e-9,
            "{} vs {}",
            b.wrench,
            a.wrench
        );
        // (Compared scaled back: the norm of a vector of 1e200s overflows.)
        let back = b.displacement * s;
        assert!(
            (back - a.displacement).norm() <= 1e-9 * a.displacement.norm(),
            "{back}"
        );
        let b3 = planar_max_deflection(&PlanarStiffness::new(k3 * s).unwrap(), &v3).unwrap();
        assert_rel(b3.value, a3.value / s, "planar deflection");
        assert!((b3.wrench - a3.wrench).norm() <= 1e-9);
    }
}

#[test]
fn unrepresentable_answers_are_errors() {
    // K = 1e−300·I: the deflection under a unit wrench at vertices 1e10 away is ≈ 1e310.
    let k = SpatialStiffness::new(Matrix6::identity() * 1e-300).unwrap();
    let far = [Point3::new(1e10, 0.0, 0.0), Point3::new(-1e10, 0.0, 0.0)];
    let e = spatial_max_deflection(&k, &far).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange", "{e}");
    assert!(e.to_string().contains("max_deflection"), "{e}");
    // σ of K11 = [[m, m], [m, m]] + … with m near f64::MAX is 2m: not representable.
    let m = 0.9 * f64::MAX;
    let k = PlanarStiffness::new(Matrix3::new(m, 0.5 * m, 0.0, 0.5 * m, m, 0.0, 0.0, 0.0, m));
    let v = [Point2::new(1.0, 0.0), Point2::new(0.0, 1.0)];
    let e = planar_quality(&k.unwrap(), &v).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange", "{e}");
}

#[test]
fn validation_is_unit_free() {
    // diag(1, 1, 1) in lengths ×1e−8: K11 = 1e8 I, K22 = 1e−8. The eigenvalues of the mixed-unit
    // matrix spread by 1e16, but the grasp is as definite as it was (and the same for symmetry).
    let m = Matrix3::from_diagonal(&Vector3::new(1e8, 1e8, 1e-8));
    let k = PlanarStiffness::new(m).unwrap();
    let q = planar_quality(&k, &[Point2::new(1e-8, 0.0), Point2::new(0.0, 1e-8)]).unwrap();
    assert_rel(q.q, 1e8, "Q");
    let mut m6 = Matrix6::identity();
    for i in 0..3 {
        m6[(i, i)] = 1e-9;
        m6[(i + 3, i + 3)] = 1e9;
    }
    m6[(0, 4)] = 0.5;
    m6[(4, 0)] = 0.5 * (1.0 + 1e-12);
    assert!(SpatialStiffness::new(m6).is_ok());
    m6[(4, 0)] = 0.6;
    assert_eq!(
        SpatialStiffness::new(m6).unwrap_err().kind(),
        "NotSymmetric"
    );
}

#[test]
fn hertz_is_homogeneous_at_extreme_units() {
    // k = (6E*²RF)^{1/3}: moduli × s and forces × s (a force unit) scale k, E*, F by s; radii
    // unchanged. A squared modulus of 1e200 overflowed.
    let body = |e: f64, r: f64| HertzBody {
        young_modulus: e,
        poisson_ratio: 0.3,
        radius: r,
    };
    let a = hertz_contact(100.0, &body(210e9, 5e-3), &body(70e9, f64::INFINITY)).unwrap();
    for s in [1e-200, 1e-100, 1e100, 1e180] {
        let b = hertz_contact(
            100.0 * s,
            &body(210e9 * s, 5e-3),
            &body(70e9 * s, f64::INFINITY),
        );
        let b = b.unwrap();
        assert_rel(b.stiffness, a.stiffness * s, &format!("k at s = {s:e}"));
        assert_rel(b.effective_modulus, a.effective_modulus * s, "E*");
        assert_rel(b.approach, a.approach, "δ");
        assert_rel(b.contact_radius, a.contact_radius, "contact radius");
    }
    // Lengths × λ (moduli are force/length²): k → k/λ, δ, a, R → λ.
    for l in [1e-100, 1e-7, 1e7, 1e100] {
        let b = hertz_contact(
            100.0,
            &body(210e9 / (l * l), 5e-3 * l),
            &body(70e9 / (l * l), f64::INFINITY),
        )
        .unwrap();
        assert_rel(b.stiffness, a.stiffness / l, &format!("k at λ = {l:e}"));
        assert_rel(b.approach, a.approach * l, "δ");
        assert_rel(b.contact_radius, a.contact_radius * l, "contact radius");
    }
}

#[test]
fn three_finger_stiffness_is_homogeneous() {
    // μ = f_T (2aζ + r): lengths × λ and preload × s give μ × λs; K11 = Σ k n nᵀ scales with k.
    let pts = [
        Point2::new(0.0, -1.0),
        Point2::new(0.8, 0.6),
        Point2::new(-0.8, 0.6),
    ];
    let ns = [
        Vector2::new(0.0, 1.0),
        Vector2::new(-0.8, -0.6),
        Vector2::new(0.8, -0.6),
    ];
    let a = three_finger_polygon_stiffness(&pts, &ns, &[1.0, 2.0, 3.0], 1.0, 0.1).unwrap();
    for (l, s, k) in [
        (1e-13, 1.0, 1.0),
        (1e-100, 1e50, 1e-200),
        (1e100, 1e-80, 1e200),
    ] {
        let ps = pts.map(|p| p * l);
        let b =
            three_finger_polygon_stiffness(&ps, &ns, &[k, 2.0 * k, 3.0 * k], s, 0.1 * l).unwrap();
        assert_rel(b.mu, a.mu * l * s, &format!("μ at λ = {l:e}"));
        assert_rel(b.zeta, a.zeta, "ζ");
        assert_rel(b.circumradius, a.circumradius * l, "a");
        assert_rel(b.matrix[(0, 0)], a.matrix[(0, 0)] * k, "K11");
    }
}
