//! Property tests of the stiffness quality measure (LBR Propositions 1–2, eq. 3, eq. 7):
//! frame invariance, the centre of compliance, and how everything scales with size and units.
use graspq::geometry::{PlanarFrameChange, SpatialFrameChange};
use graspq::stiffness::{
    PlanarStiffness, SpatialStiffness, planar_principal, planar_quality, spatial_quality,
};
use nalgebra::{Matrix3, Matrix6, Point2, Point3, Rotation3, Vector2, Vector3};
use proptest::prelude::*;

fn rel_close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1e-300)
}

fn planar_k(l: &[f64]) -> PlanarStiffness {
    let l = Matrix3::from_row_slice(&l[..9]);
    PlanarStiffness::new(l * l.transpose() + Matrix3::identity() * 0.5).unwrap()
}

fn spatial_k(l: &[f64]) -> SpatialStiffness {
    let l = Matrix6::from_row_slice(&l[..36]);
    SpatialStiffness::new(l * l.transpose() + Matrix6::identity() * 0.5).unwrap()
}

fn rot3(a: &[f64]) -> Matrix3<f64> {
    Rotation3::new(Vector3::new(a[0], a[1], a[2])).into_inner()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn planar_invariants_under_frame_changes(
        l in prop::collection::vec(-2.0..2.0f64, 9),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64), 3..9),
        d in (-3.0..3.0f64, -3.0..3.0f64),
        th_w in -3.2..3.2f64,
        th_0 in -3.2..3.2f64,
    ) {
        let k = planar_k(&l);
        let v: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.0, p.1)).collect();
        let t = PlanarFrameChange::from_angles(Vector2::new(d.0, d.1), th_w, th_0).unwrap();
        let kb = k.transform(&t);
        let vb: Vec<Point2<f64>> = v.iter().map(|p| t.map_point(p)).collect();
        let a = planar_quality(&k, &v).unwrap();
        let b = planar_quality(&kb, &vb).unwrap();
        for i in 0..2 {
            prop_assert!(rel_close(a.sigma[i], b.sigma[i], 1e-9), "σ {:?} {:?}", a.sigma, b.sigma);
        }
        prop_assert!(rel_close(a.mu, b.mu, 1e-9), "μ {} {}", a.mu, b.mu);
        prop_assert!(rel_close(a.mu_eq, b.mu_eq, 1e-9), "μ_eq {} {}", a.mu_eq, b.mu_eq);
        prop_assert!(rel_close(a.q, b.q, 1e-9));
        prop_assert!(rel_close(a.rho_max, b.rho_max, 1e-9));
        // The centre of compliance is a point of the object: it moves like the vertices.
        prop_assert!((t.map_point(&a.center) - b.center).norm() <= 1e-9 * (1.0 + a.center.coords.norm()));
    }

    #[test]
    fn origin_at_the_centre_of_compliance_makes_k_block_diagonal(
        l in prop::collection::vec(-2.0..2.0f64, 9),
        th_w in -3.2..3.2f64,
        th_0 in -3.2..3.2f64,
    ) {
        let k = planar_k(&l);
        // eq. 7: d_b = R0ᵀ J K11⁻¹ K12 (in body axes) = R0ᵀ c.
        let c = planar_principal(&k).unwrap().center;
        let (s, co) = th_0.sin_cos();
        let r0 = nalgebra::Matrix2::new(co, -s, s, co);
        let d_b = r0.transpose() * c.coords;
        let t = PlanarFrameChange::from_angles(d_b, th_w, th_0).unwrap();
        let kb = k.transform(&t);
        let m = kb.matrix();
        let scale = m.norm();
        prop_assert!(m[(0, 2)].abs() <= 1e-12 * scale && m[(1, 2)].abs() <= 1e-12 * scale, "{m}");
        // …and then K̄ = diag(R_wᵀ K11 R_w, μ).
        let p = planar_principal(&k).unwrap();
        prop_assert!(rel_close(m[(2, 2)], p.mu, 1e-9));
    }

    #[test]
    fn spatial_invariants_under_frame_changes(
        l in prop::collection::vec(-2.0..2.0f64, 36),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 4..9),
        d in prop::collection::vec(-3.0..3.0f64, 3),
        aw in prop::collection::vec(-3.0..3.0f64, 3),
        a0 in prop::collection::vec(-3.0..3.0f64, 3),
    ) {
        let k = spatial_k(&l);
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let t = SpatialFrameChange::new(Vector3::new(d[0], d[1], d[2]), rot3(&aw), rot3(&a0)).unwrap();
        let kb = k.transform(&t);
        let vb: Vec<Point3<f64>> = v.iter().map(|p| t.map_point(p)).collect();
        let a = spatial_quality(&k, &v).unwrap();
        let b = spatial_quality(&kb, &vb).unwrap();
        for i in 0..3 {
            prop_assert!(rel_close(a.sigma[i], b.sigma[i], 1e-9), "σ {:?} {:?}", a.sigma, b.sigma);
            prop_assert!(rel_close(a.mu[i], b.mu[i], 1e-9), "μ {:?} {:?}", a.mu, b.mu);
            prop_assert!(rel_close(a.mu_eq[i], b.mu_eq[i], 1e-9), "μ_eq {:?} {:?}", a.mu_eq, b.mu_eq);
            prop_assert!(rel_close(a.pitch[i].abs(), b.pitch[i].abs(), 1e-8) || (a.pitch[i] - b.pitch[i]).abs() < 1e-12);
        }
        prop_assert!(rel_close(a.q, b.q, 1e-9));
    }

    #[test]
    fn repeated_rotational_stiffness_is_resolved_frame_invariantly(
        sig in prop::collection::vec(1.0..5.0f64, 3),
        mu in 0.5..3.0f64,
        third in prop::bool::ANY,
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 4..9),
        d in prop::collection::vec(-3.0..3.0f64, 3),
        aw in prop::collection::vec(-3.0..3.0f64, 3),
    ) {
        // K = diag(σ, μ, μ, μ or 2μ): a 3- or 2-fold repeated μ; the worst case over the
        // eigenspace does not depend on the eigenbasis a frame change happens to produce.
        let mut k = Matrix6::zeros();
        for i in 0..3 {
            k[(i, i)] = sig[i];
        }
        k[(3, 3)] = mu;
        k[(4, 4)] = mu;
        k[(5, 5)] = if third { mu } else { 2.0 * mu };
        let k = SpatialStiffness::new(k).unwrap();
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let t = SpatialFrameChange::new(Vector3::new(d[0], d[1], d[2]), rot3(&aw), Matrix3::identity()).unwrap();
        let vb: Vec<Point3<f64>> = v.iter().map(|p| t.map_point(p)).collect();
        let a = spatial_quality(&k, &v).unwrap();
        let b = spatial_quality(&k.transform(&t), &vb).unwrap();
        let min = |m: Vector3<f64>| m.min();
        prop_assert!(rel_close(min(a.mu_eq), min(b.mu_eq), 1e-9), "{:?} {:?}", a.mu_eq, b.mu_eq);
        prop_assert!(rel_close(a.q, b.q, 1e-9));
    }

    #[test]
    fn scaling_the_geometry(
        l in prop::collection::vec(-2.0..2.0f64, 36),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, -3.0..3.0f64), 4..9),
        s in 0.01..100.0f64,
    ) {
        // Scale every length of the grasp by s with the same springs: (v, ω) ↦ (s v, ω) relates
        // the two, so K' = S K S with S = diag(I, s I): K11' = K11, K12' = s K12, K22' = s² K22.
        // Hence σ' = σ, μ' = s² μ, pitch' = s pitch, ρ' = s ρ, μ_eq' = μ_eq and Q' = Q.
        let k = spatial_k(&l);
        let mut sm = Matrix6::identity();
        for i in 3..6 {
            sm[(i, i)] = s;
        }
        let ks = SpatialStiffness::new(sm * k.matrix() * sm).unwrap();
        let v: Vec<Point3<f64>> = pts.iter().map(|p| Point3::new(p.0, p.1, p.2)).collect();
        let vs: Vec<Point3<f64>> = v.iter().map(|p| Point3::from(p.coords * s)).collect();
        let a = spatial_quality(&k, &v).unwrap();
        let b = spatial_quality(&ks, &vs).unwrap();
        for i in 0..3 {
            prop_assert!(rel_close(b.sigma[i], a.sigma[i], 1e-9));
            prop_assert!(rel_close(b.mu[i], s * s * a.mu[i], 1e-9));
            prop_assert!(rel_close(b.mu_eq[i], a.mu_eq[i], 1e-9));
            prop_assert!(rel_close(b.rho_max[i], s * a.rho_max[i], 1e-9));
        }
        prop_assert!(rel_close(b.q, a.q, 1e-9));
    }

    #[test]
    fn changing_the_length_unit(
        l in prop::collection::vec(-2.0..2.0f64, 9),
        pts in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64), 3..9),
        s in 0.01..100.0f64,
    ) {
        // Lengths measured in a unit s times smaller (numbers × s): v' = s v, τ' = s τ, so
        // K11' = K11/s, K12' = K12, K22' = s K22. Every stiffness with units force/length
        // (σ, μ_eq, Q) scales by 1/s, μ (force·length) by s, ρ_max by s.
        let k = planar_k(&l);
        let m = k.matrix();
        let mut m2 = *m;
        for r in 0..2 {
            for c in 0..2 {
                m2[(r, c)] = m[(r, c)] / s;
            }
        }
        m2[(2, 2)] = m[(2, 2)] * s;
        let ks = PlanarStiffness::new(m2).unwrap();
        let v: Vec<Point2<f64>> = pts.iter().map(|p| Point2::new(p.0, p.1)).collect();
        let vs: Vec<Point2<f64>> = v.iter().map(|p| Point2::from(p.coords * s)).collect();
        let a = planar_quality(&k, &v).unwrap();
        let b = planar_quality(&ks, &vs).unwrap();
        prop_assert!(rel_close(b.sigma[0], a.sigma[0] / s, 1e-9));
        prop_assert!(rel_close(b.mu, a.mu * s, 1e-9));
        prop_assert!(rel_close(b.rho_max, a.rho_max * s, 1e-9));
        prop_assert!(rel_close(b.mu_eq, a.mu_eq / s, 1e-9));
        prop_assert!(rel_close(b.q, a.q / s, 1e-9));
        prop_assert_eq!(a.limiting, b.limiting);
    }
}
