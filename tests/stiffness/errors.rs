//! One test per error the stiffness API can raise, through the public facade.
use graspq::GraspqError;
use graspq::geometry::PlanarFrameChange;
use graspq::stiffness::*;
use nalgebra::{Matrix2, Matrix3, Matrix6, Point2, Point3, Vector2, Vector3};

fn good() -> PlanarStiffness {
    PlanarStiffness::new(Matrix3::from_diagonal(&Vector3::new(3.0, 3.0, 1.0))).unwrap()
}

#[test]
fn non_finite_entry_is_named() {
    let mut m = Matrix3::identity();
    m[(1, 2)] = f64::INFINITY;
    let e = PlanarStiffness::new(m).unwrap_err();
    assert_eq!(
        e,
        GraspqError::NonFiniteAt {
            item: "K".into(),
            index: vec![1, 2],
            value: f64::INFINITY
        }
    );
    assert_eq!(e.to_string(), "K[1, 2] is not finite (got inf)");
    assert_eq!(e.kind(), "NonFinite");
}

#[test]
fn non_symmetric_names_the_pair() {
    let mut m = Matrix6::identity();
    m[(2, 4)] = 0.25;
    let e = SpatialStiffness::new(m).unwrap_err();
    assert_eq!(
        e,
        GraspqError::NotSymmetric {
            item: "K".into(),
            row: 2,
            col: 4,
            value: 0.25
        }
    );
}

#[test]
fn non_positive_definite_names_the_eigenvalue() {
    // Eigenvalues 4, −2 (of [[1, 3], [3, 1]]) and 1.
    let m = Matrix3::new(1.0, 3.0, 0.0, 3.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    match PlanarStiffness::new(m).unwrap_err() {
        GraspqError::NotPositiveDefinite { item, index, value } => {
            assert_eq!(item, "K");
            assert_eq!(index, 0);
            assert!((value + 2.0).abs() < 1e-12);
        }
        e => panic!("{e}"),
    }
    let e = PlanarStiffness::new(m).unwrap_err().to_string();
    assert!(e.contains("eigenvalue 0"), "{e}");
}

#[test]
fn wrong_shapes() {
    assert_eq!(
        SpatialStiffness::from_row_slice(&[1.0; 9])
            .unwrap_err()
            .kind(),
        "Shape"
    );
    let e = planar_spring_stiffness(
        &[Point2::origin(), Point2::new(1.0, 0.0)],
        &[Vector2::y()],
        &[1.0],
        &[1.0],
    )
    .unwrap_err();
    assert_eq!(e.kind(), "Shape");
    assert!(e.to_string().contains("normals"), "{e}");
    let e = spatial_spring_stiffness(&[Point3::origin()], &[Vector3::z()], &[1.0, 2.0], &[1.0])
        .unwrap_err();
    assert!(e.to_string().contains("kn"), "{e}");
}

#[test]
fn empty_and_degenerate_vertex_sets() {
    let e = planar_quality(&good(), &[]).unwrap_err();
    assert_eq!(
        e,
        GraspqError::Empty {
            item: "vertices".into(),
            min: 1
        }
    );
    let e = planar_quality(&good(), &[Point2::new(1.0, 1.0); 4]).unwrap_err();
    assert_eq!(e.kind(), "Degenerate");
    let e = planar_max_deflection(&good(), &[Point2::new(f64::NAN, 0.0)]).unwrap_err();
    assert_eq!(e.kind(), "NonFinite");
    let k6 = SpatialStiffness::new(Matrix6::identity()).unwrap();
    assert_eq!(spatial_quality(&k6, &[]).unwrap_err().kind(), "Empty");
}

#[test]
fn zero_and_non_unit_normals() {
    let p = [Point2::origin(), Point2::new(1.0, 0.0)];
    let e =
        planar_frictionless_stiffness(&p, &[Vector2::y(), Vector2::zeros()], &[1.0]).unwrap_err();
    assert_eq!(
        e,
        GraspqError::NotUnit {
            item: "normals".into(),
            index: 1,
            value: 0.0,
            tolerance: springs::NORMAL_TOLERANCE
        }
    );
    let e = spatial_spring_stiffness(
        &[Point3::origin()],
        &[Vector3::new(0.0, 0.0, 2.0)],
        &[1.0],
        &[1.0],
    )
    .unwrap_err();
    assert_eq!(e.kind(), "NotUnit");
}

#[test]
fn negative_stiffness_and_bad_materials() {
    let e =
        planar_spring_stiffness(&[Point2::origin()], &[Vector2::x()], &[1.0], &[-0.5]).unwrap_err();
    assert_eq!(
        e,
        GraspqError::OutOfRange {
            item: "kt".into(),
            index: 0,
            requirement: ">= 0".into(),
            value: -0.5
        }
    );
    let steel = HertzBody {
        young_modulus: 2e11,
        poisson_ratio: 0.3,
        radius: 0.01,
    };
    let soft = HertzBody {
        young_modulus: -1.0,
        ..steel
    };
    assert_eq!(
        hertz_contact(10.0, &steel, &soft).unwrap_err().kind(),
        "OutOfRange"
    );
}

#[test]
fn frame_change_needs_rotations() {
    let e = PlanarFrameChange::new(
        Vector2::zeros(),
        Matrix2::new(0.0, 1.0, 1.0, 0.0),
        Matrix2::identity(),
    )
    .unwrap_err();
    assert_eq!(e.kind(), "OutOfRange");
    assert!(e.to_string().contains("R_w"), "{e}");
}
