//! End to end: the CLI's errors name things as the document and the flags do
//! (docs/schema.md).
use crate::common::{example, fails, graspq, scratch};

#[test]
fn a_value_of_the_wrong_type_is_named_by_its_key_path() {
    let dir = scratch("messages");
    let f = dir.join("edges.json");
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0]}], "mu": 0.5, "cone_edges": -1}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    let head = format!("graspq: {}: invalid JSON at line 1, column ", f.display());
    assert!(err.starts_with(&head), "{err}");
    assert!(
        err.trim_end()
            .ends_with(": cone_edges: invalid value: integer `-1`, expected usize"),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "mu": "x"}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.contains(": contacts[0].mu: invalid type: string \"x\", expected f64"),
        "{err}"
    );
}

#[test]
fn a_bad_contact_is_named_as_the_document_names_it() {
    let dir = scratch("messages");
    let f = dir.join("normal.json");
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [2, 0, 0]}], "mu": 0.5}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert_eq!(
        err.trim_end(),
        format!(
            "graspq: {}: contacts[1].normal has norm 2; expected a unit vector (tolerance 1e-6)",
            f.display()
        )
    );
    // one contact in the invariant form: what is needed, not "all points coincide"
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}], "mu": 0.5}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.contains("at least 2 contacts at distinct points"),
        "{err}"
    );
}

#[test]
fn inline_task_json_is_parsed_as_json() {
    let err = fails(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--task")
            .arg("{bad json"),
    );
    assert!(
        err.starts_with("graspq: --task: invalid JSON at line 1, column 2: key must be a string"),
        "{err}"
    );
    // and good inline JSON is used
    let out = graspq()
        .arg("eval")
        .arg(example("grasp_cuboid.json"))
        .arg("--json")
        .arg("--task")
        .arg(r#"{"ellipsoid": [[1,0],[0,1],[0,0],[0,0],[0,0],[0,0]]}"#)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["task"][0]["scale"].as_f64().unwrap() > 0.0, "{v}");
}
