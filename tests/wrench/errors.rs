//! One test per input error the wrench API can produce (docs/design.md "Bad input").
#![allow(clippy::needless_range_loop)] // grid and fixed-size index loops read like the maths
use graspq::GraspqError;
use graspq::wrench::*;
use nalgebra::Vector3;

fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
    Vector3::new(x, y, z)
}

#[test]
fn non_finite_point_normal_mu() {
    let e = SpatialContact::pcwf(v(f64::NAN, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.5).unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, .. } if item == "points"),
        "{e}"
    );
    let e = SpatialContact::pcwf(v(0.0, 0.0, 0.0), v(0.0, f64::INFINITY, 1.0), 0.5).unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, .. } if item == "normals"),
        "{e}"
    );
    let e = SpatialContact::pcwf(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), f64::NAN).unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, .. } if item == "mu"),
        "{e}"
    );
}

#[test]
fn zero_and_non_unit_normals() {
    let e = SpatialContact::fpc(v(0.0, 0.0, 0.0), v(0.0, 0.0, 0.0)).unwrap_err();
    assert!(
        matches!(e, GraspqError::NotUnit { value, .. } if value == 0.0),
        "{e}"
    );
    let e = SpatialContact::fpc(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.01)).unwrap_err();
    assert!(matches!(e, GraspqError::NotUnit { .. }), "{e}");
    assert!(e.to_string().contains("normals[0]"));
    // within tolerance: normalised
    let c = SpatialContact::fpc(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0 + 1e-9)).unwrap();
    assert!((c.normal.norm() - 1.0).abs() < 1e-15);
}

#[test]
fn negative_mu_and_mu_s() {
    let e = SpatialContact::pcwf(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), -0.1).unwrap_err();
    assert!(
        matches!(e, GraspqError::OutOfRange { ref item, value, .. } if item == "mu" && value == -0.1),
        "{e}"
    );
    let e = SpatialContact::sfce(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.1, -2.0).unwrap_err();
    assert!(
        matches!(e, GraspqError::OutOfRange { ref item, .. } if item == "mu_s"),
        "{e}"
    );
    let e = SpatialContact::sfcl(v(0.0, 0.0, 0.0), v(0.0, 0.0, 1.0), 0.1, -2.0).unwrap_err();
    assert!(
        matches!(e, GraspqError::OutOfRange { ref item, .. } if item == "mu_s"),
        "{e}"
    );
}

#[test]
fn coincident_contacts_and_no_contacts() {
    let c = SpatialContact::pcwf(v(1.0, 2.0, 3.0), v(0.0, 0.0, 1.0), 0.5).unwrap();
    let e = SpatialGrasp::new(vec![c, c], TorqueFrame::Invariant).unwrap_err();
    assert!(matches!(e, GraspqError::Degenerate { .. }), "{e}");
    assert!(e.to_string().contains("R = 0"));
    let e = SpatialGrasp::new(vec![], TorqueFrame::Invariant).unwrap_err();
    assert!(matches!(e, GraspqError::Empty { min: 1, .. }), "{e}");
    // the classic form accepts a single contact
    assert!(
        SpatialGrasp::new(
            vec![c],
            TorqueFrame::Classic {
                origin: Vector3::zeros(),
                length: 1.0
            }
        )
        .is_ok()
    );
    let e = SpatialGrasp::new(
        vec![c],
        TorqueFrame::Classic {
            origin: Vector3::zeros(),
            length: 0.0,
        },
    )
    .unwrap_err();
    assert!(
        matches!(e, GraspqError::OutOfRange { ref item, .. } if item == "length_scale"),
        "{e}"
    );
}

#[test]
fn tangent_not_orthogonal() {
    let e = SpatialContact::new(
        v(0.0, 0.0, 0.0),
        v(0.0, 0.0, 1.0),
        ContactModel::Pcwf { mu: 0.5 },
        Some(v(0.6, 0.0, 0.8)),
    )
    .unwrap_err();
    assert!(
        matches!(e, GraspqError::NotOrthogonal { ref item, value, .. } if item == "tangents" && (value - 0.8).abs() < 1e-12),
        "{e}"
    );
    assert_eq!(e.kind(), "NotOrthogonal");
}

#[test]
fn enumeration_m_too_large() {
    let q = vec![0.5; MAX_ENUMERATION_CONTACTS + 1];
    let e = q_wm_enumerated(&q).unwrap_err();
    assert!(
        matches!(e, GraspqError::OutOfRange { value, .. } if value == 21.0),
        "{e}"
    );
    assert!(q_wm_enumerated(&q[..MAX_ENUMERATION_CONTACTS]).is_ok());
}

#[test]
fn batch_shape_and_indexed_errors() {
    let p = [0.0, 0.0, 1.0, 0.0, 0.0, -1.0];
    let n = [0.0, 0.0, -1.0, 0.0, 0.0, 2.0];
    let spec = BatchSpec {
        dim: 3,
        grasps: 1,
        contacts: 2,
        points: &p,
        normals: &n,
        tangents: None,
        mu: &[0.5],
        mu_s: &[0.0],
        contact: ContactKind::Pcwf,
        torque_origin: None,
        length_scale: None,
        criterion: Criterion::W1,
        options: DistanceOptions::default(),
    };
    let e = distance_batch(&spec, Some(1)).unwrap_err();
    assert!(
        matches!(&e, GraspqError::InGrasp { grasp: 0, source } if matches!(**source, GraspqError::NotUnit { index: 1, .. })),
        "{e}"
    );
    assert_eq!(e.kind(), "NotUnit");
    assert!(e.to_string().starts_with("normals[0, 1] has norm 2"), "{e}");
    let e = distance_batch(
        &BatchSpec {
            normals: &n[..3],
            ..spec
        },
        None,
    )
    .unwrap_err();
    assert!(matches!(e, GraspqError::Shape { .. }), "{e}");
    let e = distance_batch(
        &BatchSpec {
            mu: &[0.5, 0.5, 0.5],
            ..spec
        },
        None,
    )
    .unwrap_err();
    assert!(
        matches!(e, GraspqError::Shape { ref item, .. } if item == "mu"),
        "{e}"
    );
    assert!("w2".parse::<Criterion>().is_err());
}

#[test]
fn distance_options_out_of_range() {
    assert!(DistanceOptions::default().validate().is_ok());
    for (tol, max_iter, cone, item) in [
        (0.0, 300, Cone::Exact, "tol"),
        (-1e-3, 300, Cone::Exact, "tol"),
        (1.0, 300, Cone::Exact, "tol"),
        (f64::NAN, 300, Cone::Exact, "tol"),
        (1e-6, 0, Cone::Exact, "max_iter"),
        (1e-6, 300, Cone::Linearised { edges: 2 }, "cone_edges"),
    ] {
        let o = DistanceOptions {
            tol,
            max_iter,
            cone,
            threshold: None,
        };
        let e = o.validate().unwrap_err();
        assert!(
            matches!(e, GraspqError::OutOfRange { item: ref i, .. } if i == item),
            "{e}"
        );
        assert!(e.to_string().contains(item), "{e}");
    }
    let o = DistanceOptions {
        threshold: Some(f64::NAN),
        ..Default::default()
    };
    let e = o.validate().unwrap_err();
    assert!(
        matches!(e, GraspqError::NonFinite { ref item, .. } if item == "threshold"),
        "{e}"
    );
}
