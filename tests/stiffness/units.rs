//! Units must not change answers (stiffness side): the reported examples of extreme scales, as
//! regressions. Under a force scale `s` (`K → sK`) every stiffness (σ, μ, μ_eq, Q) scales by
//! `s` and every length (centre, pitch, ρ_max) stays; `max_deflection` scales by `1/s`. Each
//! example is checked against the unscaled answer to `1e−9` relative, at scales where the answer
//! is representable, and answers that are not representable are clear errors.
use graspq::geometry::PlanarFrameChange;
use graspq::stiffness::{
    HertzBody, lbr_example1_stiffness, lbr_pentagon, three_finger_polygon_stiffness,
};
use graspq::stiffness::{
    PlanarStiffness, SpatialStiffness, hertz_contact, planar_max_deflection, planar_principal,
    planar_quality, spatial_max_deflection, spatial_principal, spatial_quality,
    spatial_spring_stiffness,
};
use nalgebra::{Matrix3, Matrix6, Point2, Point3, Vector2, Vector3};

fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs())
}

fn assert_rel(a: f64, b: f64, what: &str) {
    assert!(a.is_finite() && b.is_finite(), "{what}: {a:e} vs {b:e}");
    assert!(rel_close(a, b, 1e-9), "{what}: {a:e} vs {b:e}");
}

/// LBR Example 1 at λ = 1 (regular pentagon of edge 1, k_n = k_t = 1) and its vertices.
fn example1() -> (Matrix3<f64>, Vec<Point2<f64>>) {
    let k = lbr_example1_stiffness(1.0, 1.0, 1.0).unwrap();
    (k, lbr_pentagon(1.0).to_vec())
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
    // Moving the origin 1e10 away from K = 1e300·I: K̄22 ≈ 1e320.
    let k = PlanarStiffness::new(Matrix3::identity() * 1e300).unwrap();
    let t = PlanarFrameChange::translation(Vector2::new(1e10, 0.0)).unwrap();
    let e = k.try_transform(&t).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange", "{e}");
    let t = PlanarFrameChange::translation(Vector2::new(1e3, 0.0)).unwrap();
    assert_eq!(k.try_transform(&t).unwrap(), k.transform(&t));
    // Lemma 3 with nearly parallel edge lines far out: the triangle does not fit in f64.
    let pts = [
        Point2::new(0.0, -1e300),
        Point2::new(0.0, 1e300),
        Point2::new(1e300, 0.0),
    ];
    let ns = [
        Vector2::new(1e-9, 1.0).normalize(),
        Vector2::new(1e-9, -1.0).normalize(),
        -Vector2::x(),
    ];
    let e = three_finger_polygon_stiffness(&pts, &ns, &[1.0; 3], 1e-300, 0.0).unwrap_err();
    assert_eq!(e.kind(), "OutOfRange", "{e}");
}

#[test]
fn energy_semi_axes_at_extreme_scales() {
    // √(2/σ) and √(2σ): finite and homogeneous (× s^∓½) for every representable σ.
    let (k, _) = example1();
    let a = planar_principal(&PlanarStiffness::new(k).unwrap())
        .unwrap()
        .energy_semi_axes();
    for s in [1e-310, 1e-200, 1e300] {
        let b = planar_principal(&PlanarStiffness::new(k * s).unwrap())
            .unwrap()
            .energy_semi_axes();
        for i in 0..2 {
            assert_rel(
                b.twist_translation[i],
                a.twist_translation[i] / s.sqrt(),
                "√(2/σ)",
            );
            assert_rel(b.wrench_force[i], a.wrench_force[i] * s.sqrt(), "√(2σ)");
        }
        assert_rel(
            b.twist_rotation[0],
            a.twist_rotation[0] / s.sqrt(),
            "√(2/μ)",
        );
    }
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
fn tiny_objects_are_not_degenerate() {
    // Two vertices 1e−200 apart: their squared distance underflowed, so they "coincided".
    let k = PlanarStiffness::new(Matrix3::from_diagonal(&Vector3::new(1e200, 1e200, 1e-200)));
    let v = [Point2::new(1e-200, 0.0), Point2::new(0.0, 1e-200)];
    let q = planar_quality(&k.unwrap(), &v).unwrap();
    assert_rel(q.mu_eq, 1.0e200, "μ_eq");
    assert_rel(q.rho_max, 1e-200, "ρ_max");
    let same = [Point2::new(1e-200, 0.0); 2];
    assert!(graspq::geometry::PlanarVertices::new(&same).is_err());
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

// ---- property tests: random grasps, random rigid frames, random units ---------------------

use graspq::geometry::SpatialFrameChange;
use proptest::prelude::*;

/// `K` in a force unit `sf` times smaller and a length unit `sl` times smaller (numbers × sf,
/// × sl): entry `(r, c)` of force·length^{−(t_r+t_c)/2} becomes `× sf · sl^{1 − t_r − t_c}`,
/// with `t = 1` for the `nt` translational coordinates.
fn in_units<const N: usize>(
    k: &nalgebra::SMatrix<f64, N, N>,
    nt: usize,
    sf: f64,
    sl: f64,
) -> nalgebra::SMatrix<f64, N, N> {
    nalgebra::SMatrix::from_fn(|r, c| {
        let t = (r < nt) as i32 + (c < nt) as i32;
        k[(r, c)] * sf * sl.powi(1 - t)
    })
}

fn spd<const N: usize>(l: &[f64]) -> nalgebra::SMatrix<f64, N, N> {
    let l = nalgebra::SMatrix::<f64, N, N>::from_row_slice(&l[..N * N]);
    l * l.transpose() + nalgebra::SMatrix::<f64, N, N>::identity() * 0.5
}

fn rot3(a: &[f64]) -> Matrix3<f64> {
    nalgebra::Rotation3::new(Vector3::new(a[0], a[1], a[2])).into_inner()
}

/// `|a − b| ≤ tol · scale` (a relative test whose scale is given, for quantities that may be 0).
fn within(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * scale
}

/// A power of ten in [1e−6, 1e6].
fn decade() -> impl Strategy<Value = f64> {
    (-6.0..6.0f64).prop_map(|e| 10f64.powf(e))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn planar_answers_are_homogeneous_and_frame_invariant(
        l in prop::collection::vec(-2.0..2.0f64, 9),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64), 3..9),
        d in (-3.0..3.0f64, -3.0..3.0f64),
        th_w in -3.2..3.2f64,
        th_0 in -3.2..3.2f64,
        sf in decade(),
        sl in decade(),
    ) {
        let k = PlanarStiffness::new(spd::<3>(&l)).unwrap();
        let v: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.0, p.1)).collect();
        let t = PlanarFrameChange::from_angles(Vector2::new(d.0, d.1), th_w, th_0).unwrap();
        // The same grasp seen from other frames, in other units.
        let kb = PlanarStiffness::new(in_units(k.transform(&t).matrix(), 2, sf, sl)).unwrap();
        let vb: Vec<Point2<f64>> = v.iter().map(|p| t.map_point(p) * sl).collect();
        let a = planar_quality(&k, &v).unwrap();
        let b = planar_quality(&kb, &vb).unwrap();
        let stiff = sf / sl;
        for i in 0..2 {
            prop_assert!(rel_close(b.sigma[i], a.sigma[i] * stiff, 1e-9), "σ {:?} {:?}", a.sigma, b.sigma);
        }
        prop_assert!(rel_close(b.mu, a.mu * sf * sl, 1e-9), "μ {} {}", a.mu, b.mu);
        prop_assert!(rel_close(b.mu_eq, a.mu_eq * stiff, 1e-9), "μ_eq {} {}", a.mu_eq, b.mu_eq);
        prop_assert!(rel_close(b.q, a.q * stiff, 1e-9), "Q {} {}", a.q, b.q);
        prop_assert!(rel_close(b.rho_max, a.rho_max * sl, 1e-9));
        let c = t.map_point(&a.center) * sl;
        prop_assert!((b.center - c).norm() <= 1e-9 * sl * (a.rho_max + a.center.coords.norm()));
        let p = planar_principal(&kb).unwrap();
        prop_assert!(rel_close(p.mu, b.mu, 1e-12) && (p.center - b.center).norm() <= 1e-12 * sl * a.rho_max);
    }

    #[test]
    fn spatial_answers_are_homogeneous_and_frame_invariant(
        l in prop::collection::vec(-2.0..2.0f64, 36),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 4..9),
        d in prop::collection::vec(-3.0..3.0f64, 3),
        aw in prop::collection::vec(-3.0..3.0f64, 3),
        a0 in prop::collection::vec(-3.0..3.0f64, 3),
        sf in decade(),
        sl in decade(),
    ) {
        let k = SpatialStiffness::new(spd::<6>(&l)).unwrap();
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let t = SpatialFrameChange::new(Vector3::new(d[0], d[1], d[2]), rot3(&aw), rot3(&a0)).unwrap();
        let kb = SpatialStiffness::new(in_units(k.transform(&t).matrix(), 3, sf, sl)).unwrap();
        let vb: Vec<Point3<f64>> = v.iter().map(|p| t.map_point(p) * sl).collect();
        let a = spatial_quality(&k, &v).unwrap();
        let b = spatial_quality(&kb, &vb).unwrap();
        let stiff = sf / sl;
        for i in 0..3 {
            prop_assert!(rel_close(b.sigma[i], a.sigma[i] * stiff, 1e-9), "σ {:?} {:?}", a.sigma, b.sigma);
            prop_assert!(rel_close(b.mu[i], a.mu[i] * sf * sl, 1e-9), "μ {:?} {:?}", a.mu, b.mu);
            prop_assert!(rel_close(b.mu_eq[i], a.mu_eq[i] * stiff, 1e-9), "μ_eq {:?} {:?}", a.mu_eq, b.mu_eq);
            prop_assert!(rel_close(b.rho_max[i], a.rho_max[i] * sl, 1e-9));
            let reach = sl * (a.rho_max[i] + a.pitch[i].abs());
            prop_assert!(within(b.pitch[i], a.pitch[i] * sl, reach), "pitch {:?} {:?}", a.pitch, b.pitch);
        }
        prop_assert!(rel_close(b.q, a.q * stiff, 1e-9), "Q {} {}", a.q, b.q);
        prop_assert_eq!(a.limiting, b.limiting);
    }

    #[test]
    fn power_of_two_units_give_bit_identical_answers(
        l in prop::collection::vec(-2.0..2.0f64, 36),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 4..9),
        i in -300i32..300,
        j in -300i32..300,
    ) {
        // Units 2^i (force) and 2^j (length): every input changes exactly, so every answer must
        // be exactly the original one rescaled.
        let (sf, sl) = (2f64.powi(i), 2f64.powi(j));
        let k = spd::<6>(&l);
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let vb: Vec<Point3<f64>> = v.iter().map(|p| p * sl).collect();
        let a = spatial_quality(&SpatialStiffness::new(k).unwrap(), &v).unwrap();
        let b = spatial_quality(&SpatialStiffness::new(in_units(&k, 3, sf, sl)).unwrap(), &vb).unwrap();
        prop_assert_eq!(b.q, a.q * (sf / sl));
        prop_assert_eq!(b.sigma, a.sigma.map(|x| x * (sf / sl)));
        prop_assert_eq!(b.mu, a.mu.map(|x| x * (sf * sl)));
        prop_assert_eq!(b.mu_eq, a.mu_eq.map(|x| x * (sf / sl)));
        prop_assert_eq!(b.rho_max, a.rho_max.map(|x| x * sl));
        prop_assert_eq!(b.pitch, a.pitch.map(|x| x * sl));
        prop_assert_eq!(b.omega, a.omega);
        let k3 = spd::<3>(&l[..9]);
        let v2: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.0, p.1)).collect();
        let v2b: Vec<Point2<f64>> = v2.iter().map(|p| p * sl).collect();
        let a = planar_quality(&PlanarStiffness::new(k3).unwrap(), &v2).unwrap();
        let b = planar_quality(&PlanarStiffness::new(in_units(&k3, 2, sf, sl)).unwrap(), &v2b).unwrap();
        prop_assert_eq!(b.q, a.q * (sf / sl));
        prop_assert_eq!(b.mu, a.mu * (sf * sl));
        prop_assert_eq!(b.center, a.center * sl);
    }

    #[test]
    fn max_deflection_scales_inversely_with_k(
        l in prop::collection::vec(-2.0..2.0f64, 36),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 1..9),
        s in decade(),
    ) {
        let k = spd::<6>(&l);
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let v = if v.len() == 1 { vec![v[0], Point3::origin()] } else { v };
        let a = spatial_max_deflection(&SpatialStiffness::new(k).unwrap(), &v).unwrap();
        let b = spatial_max_deflection(&SpatialStiffness::new(k * s).unwrap(), &v).unwrap();
        prop_assert!(rel_close(b.value, a.value / s, 1e-9), "{} {}", a.value, b.value);
        prop_assert!(rel_close(b.displacement.norm(), a.displacement.norm() / s, 1e-9));
        prop_assert!((b.wrench.norm() - 1.0).abs() <= 1e-12);
        let k3 = spd::<3>(&l[..9]);
        let v2: Vec<Point2<f64>> = v.iter().map(|p| Point2::new(p.x, p.y)).collect();
        let a = planar_max_deflection(&PlanarStiffness::new(k3).unwrap(), &v2);
        let b = planar_max_deflection(&PlanarStiffness::new(k3 * s).unwrap(), &v2);
        if let (Ok(a), Ok(b)) = (a, b) {
            prop_assert!(rel_close(b.value, a.value / s, 1e-9), "{} {}", a.value, b.value);
        }
    }

    #[test]
    fn spring_stiffness_is_homogeneous(
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 1..6),
        ang in prop::collection::vec((0.0..6.3f64, -1.5..1.5f64), 6),
        kn in 0.1..10.0f64,
        kt in 0.0..10.0f64,
        sf in decade(),
        sl in decade(),
    ) {
        // Contacts at lengths × sl with stiffnesses (force/length) × sf/sl: K in units (sf, sl).
        let p: Vec<Point3<f64>> = pts.iter().map(|q| Point3::new(q.0, q.1, q.2)).collect();
        let n: Vec<Vector3<f64>> = ang[..p.len()]
            .iter()
            .map(|(a, b)| Vector3::new(b.cos() * a.cos(), b.cos() * a.sin(), b.sin()))
            .collect();
        let a = spatial_spring_stiffness(&p, &n, &[kn], &[kt]).unwrap();
        let ps: Vec<Point3<f64>> = p.iter().map(|q| q * sl).collect();
        let ks = sf / sl;
        let b = spatial_spring_stiffness(&ps, &n, &[kn * ks], &[kt * ks]).unwrap();
        let expect = in_units(&a, 3, sf, sl);
        let units = in_units(&Matrix6::from_element(1.0), 3, sf, sl);
        for r in 0..6 {
            for c in 0..6 {
                // Entry by entry, relative to the entry's own units' scale of the whole matrix.
                let scale = a.amax() * units[(r, c)];
                prop_assert!(within(b[(r, c)], expect[(r, c)], scale), "({r}, {c}): {} vs {}", b[(r, c)], expect[(r, c)]);
            }
        }
    }
}
