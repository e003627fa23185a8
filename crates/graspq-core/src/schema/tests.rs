//! Tests of the schema's conversions, on documents built directly (the core does not parse
//! JSON; the CLI's tests run the same documents from files).
use super::*;
use crate::fixture::FingerCount;
use crate::wrench::{ContactModel, PlanarModel};

fn contact(point: &[f64], normal: &[f64]) -> ContactIn {
    ContactIn {
        point: point.to_vec(),
        normal: normal.to_vec(),
        ..Default::default()
    }
}

fn antipodal() -> Vec<ContactIn> {
    vec![
        contact(&[1.0, 0.0, 0.0], &[-1.0, 0.0, 0.0]),
        contact(&[-1.0, 0.0, 0.0], &[1.0, 0.0, 0.0]),
    ]
}

#[test]
fn a_contact_takes_its_own_field_then_the_documents_then_the_commands() {
    let mut c = antipodal();
    c[1].mu = Some(0.7);
    c[1].model = Some("SFCL".into());
    c[1].mu_s = Some(0.1);
    let doc = GraspDoc {
        contacts: c,
        mu: Some(0.3),
        ..Default::default()
    };
    let AnyGrasp::Spatial(g) = doc.grasp().unwrap() else {
        panic!("3-D points make a spatial grasp")
    };
    let models: Vec<ContactModel> = g.contacts().iter().map(|c| c.model).collect();
    assert_eq!(
        models,
        [
            ContactModel::Pcwf { mu: 0.3 },
            ContactModel::Sfcl { mu: 0.7, mu_s: 0.1 }
        ]
    );
    // mesh score's own defaults: μ = 0.5, k_n = k_t = 1
    let score = ScoreDoc {
        contacts: Some(antipodal()),
        ..Default::default()
    };
    assert_eq!(
        score.grasps().unwrap()[0][0].model,
        ContactModel::Pcwf { mu: 0.5 }
    );
    assert_eq!(score.springs().unwrap(), (1.0, 1.0));
}

#[test]
fn what_a_model_needs_and_nothing_gives_is_an_error_naming_the_contact() {
    let doc = GraspDoc {
        contacts: antipodal(),
        ..Default::default()
    };
    let e = doc.grasp().unwrap_err();
    assert_eq!(
        e.to_string(),
        "cannot parse contacts[0]: mu is missing: a \"pcwf\" contact needs it"
    );
    assert_eq!(e.kind(), "Parse");
    let mut c = antipodal();
    c[1].model = Some("sfce".into());
    let doc = GraspDoc {
        contacts: c,
        mu: Some(0.5),
        ..Default::default()
    };
    assert!(
        doc.grasp()
            .unwrap_err()
            .to_string()
            .starts_with("cannot parse contacts[1]: mu_s is missing")
    );
    let stiff = StiffnessDoc {
        contacts: Some(antipodal()),
        vertices: vec![vec![0.0, 0.0, 0.0]],
        ..Default::default()
    };
    assert!(
        stiff
            .problem()
            .unwrap_err()
            .to_string()
            .starts_with("cannot parse contacts[0]: kn is missing")
    );
}

#[test]
fn unknown_names_and_wrong_lengths_name_their_place() {
    let mut c = antipodal();
    c[1].model = Some("soft".into());
    let doc = GraspDoc {
        contacts: c,
        mu: Some(0.5),
        ..Default::default()
    };
    assert!(
        doc.grasp()
            .unwrap_err()
            .to_string()
            .starts_with("contacts[1].model \"soft\" is not known")
    );
    let doc = GraspDoc {
        contacts: antipodal(),
        model: Some("soft".into()),
        ..Default::default()
    };
    assert!(
        doc.grasp()
            .unwrap_err()
            .to_string()
            .starts_with("model \"soft\"")
    );
    let mut c = antipodal();
    c[1].normal = vec![1.0, 0.0];
    let doc = GraspDoc {
        contacts: c,
        mu: Some(0.5),
        ..Default::default()
    };
    assert_eq!(
        doc.grasp().unwrap_err().to_string(),
        "contacts[1].normal has shape (2,), expected (3,)"
    );
    let doc = GraspDoc {
        contacts: antipodal(),
        criteria: Some(vec!["wm".into(), "w3".into()]),
        ..Default::default()
    };
    assert!(
        doc.criteria()
            .unwrap_err()
            .to_string()
            .starts_with("criteria[1] \"w3\"")
    );
}

#[test]
fn planar_documents_make_planar_grasps_without_soft_fingers_or_tangents() {
    let planar = |model: &str| GraspDoc {
        contacts: vec![
            contact(&[1.0, 0.0], &[-1.0, 0.0]),
            contact(&[-1.0, 0.0], &[1.0, 0.0]),
        ],
        model: Some(model.into()),
        mu: Some(0.4),
        ..Default::default()
    };
    let AnyGrasp::Planar(g) = planar("pcwf").grasp().unwrap() else {
        panic!("2-D points make a planar grasp")
    };
    assert_eq!(g.contacts()[0].model, PlanarModel::Pcwf { mu: 0.4 });
    assert_eq!(planar("sfcl").grasp().unwrap_err().kind(), "UnknownName");
    let mut doc = planar("fpc");
    doc.contacts[0].tangent = Some(vec![0.0, 1.0]);
    assert_eq!(doc.grasp().unwrap_err().kind(), "Shape");
}

#[test]
fn many_grasps_name_their_contacts_by_grasp() {
    let mut bad = antipodal();
    bad[1].normal = vec![0.0, 0.0, 0.0];
    let doc = ScoreDoc {
        grasps: Some(vec![antipodal(), bad]),
        ..Default::default()
    };
    assert_eq!(
        doc.grasps().unwrap_err().to_string(),
        "grasps[1][1].normal has norm 0; expected a unit vector (tolerance 1e-6)"
    );
    let mut own = antipodal();
    own[0].kt = Some(2.0);
    let doc = ScoreDoc {
        contacts: Some(own),
        ..Default::default()
    };
    assert!(
        doc.springs()
            .unwrap_err()
            .to_string()
            .starts_with("cannot parse contacts[0]")
    );
    let both = ScoreDoc {
        contacts: Some(antipodal()),
        grasps: Some(vec![]),
        ..Default::default()
    };
    assert_eq!(both.grasps().unwrap_err().kind(), "Parse");
}

#[test]
fn stiffness_and_fixture_documents_build_their_problems() {
    let doc = StiffnessDoc {
        stiffness: Some(vec![
            vec![3.0, 0.0, 0.0],
            vec![0.0, 3.0, 0.0],
            vec![0.0, 0.0, 2.0],
        ]),
        vertices: vec![vec![1.0, 0.0], vec![0.0, 1.0]],
        ..Default::default()
    };
    assert!(matches!(
        doc.problem().unwrap(),
        StiffnessProblem::Planar { .. }
    ));
    let doc = StiffnessDoc {
        stiffness: Some(vec![vec![1.0, 0.0], vec![0.0, 1.0]]),
        vertices: vec![],
        ..Default::default()
    };
    assert_eq!(
        doc.problem().unwrap_err().to_string(),
        "stiffness has shape 2×2, expected 3×3 (planar) or 6×6 (spatial)"
    );
    let fixture = FixtureDoc {
        vertices: vec![vec![0.0, 0.0], vec![1.0, 0.0], vec![0.0, 1.0]],
        k: Some(FixtureStiffness::PerEdge(vec![1.0, 2.0, 3.0])),
        ..Default::default()
    };
    let (polygon, options) = fixture.problem(Some(4)).unwrap();
    assert_eq!(polygon.vertices().len(), 3);
    assert_eq!(options.fingers, FingerCount::Four);
    assert_eq!(options.stiffness, vec![1.0, 2.0, 3.0]);
    let mut bad = fixture.clone();
    bad.vertices[2] = vec![0.0, 1.0, 5.0];
    assert_eq!(
        bad.problem(None).unwrap_err().to_string(),
        "vertices[2] has shape (3,), expected (2,)"
    );
}
