//! `graspq fixture` and the LBR fixture part of `graspq demo`, end to end.
use crate::common::{example, fails, graspq, json, ok, scratch};

#[test]
fn example4_json_and_svg() {
    let dir = scratch("fixture");
    let svg = dir.join("quad.svg");
    let v = json(
        graspq()
            .args(["fixture"])
            .arg(example("fixture_quadrilateral.json"))
            .args(["--fingers", "4", "--json", "--svg"])
            .arg(&svg),
    );
    assert_eq!(v["status"], "optimal");
    assert_eq!(format!("{:.3}", v["q"].as_f64().unwrap()), "1.684");
    assert_eq!(format!("{:.3}", v["mu_eq"].as_f64().unwrap()), "1.882");
    assert_eq!(v["edges"], serde_json::json!([0, 0, 1, 3]));
    let c = v["center"].as_array().unwrap();
    assert!((c[0].as_f64().unwrap() - 0.5).abs() < 1e-6);
    assert!((c[1].as_f64().unwrap() - 0.125).abs() < 1e-6);
    assert!(v["gap"].as_f64().unwrap() <= 1e-6);
    assert!(!v["table"].as_array().unwrap().is_empty());
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(pic.starts_with("<svg") && pic.trim_end().ends_with("</svg>"));
}

#[test]
fn three_fingers_table_and_flag_overrides_file() {
    // The file says 3 fingers; the default table output lists the best triplet first.
    let text = ok(graspq()
        .args(["fixture"])
        .arg(example("fixture_hexagon_notched.json")));
    assert!(text.contains("optimal 3-finger fixture: optimal"), "{text}");
    assert!(text.contains("Q = 0.866025"), "{text}");
    assert!(text.contains("[0, 4, 6]"));
    // --fingers 4 overrides the file.
    let v = json(
        graspq()
            .args(["fixture"])
            .arg(example("fixture_hexagon_notched.json"))
            .args(["--fingers", "4", "--json"]),
    );
    assert_eq!(v["fingers"], 4);
}

#[test]
fn non_convex_example_with_disc_fingers() {
    let v = json(
        graspq()
            .args(["fixture"])
            .arg(example("fixture_v_notch.json"))
            .args(["--fingers", "3", "--json"]),
    );
    assert!(v["q"].as_f64().unwrap() > 0.0);
    let pre: f64 = v["preloads"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .sum();
    assert!((pre - 5.0).abs() < 1e-9);
}

#[test]
fn bad_input_exits_2_with_the_core_message() {
    let dir = scratch("fixture");
    let bad = dir.join("bowtie.json");
    std::fs::write(&bad, r#"{"vertices": [[0,0],[2,2],[2,0],[0,2]]}"#).unwrap();
    let err = fails(graspq().args(["fixture"]).arg(&bad));
    assert!(err.contains("not simple"), "{err}");
    let err = fails(
        graspq()
            .args(["fixture"])
            .arg(example("fixture_quadrilateral.json"))
            .args(["--fingers", "5"]),
    );
    assert!(err.contains("fingers[0] must be 3 or 4"), "{err}");
    std::fs::write(&bad, r#"{"vertices": [[0,0],[1,0],[1,1]], "k": -1}"#).unwrap();
    let err = fails(graspq().args(["fixture"]).arg(&bad));
    assert!(err.contains("k[0] must be > 0"), "{err}");
}

#[test]
fn no_admissible_combination_is_reported_not_an_error() {
    let dir = scratch("fixture");
    let sq = dir.join("square.json");
    std::fs::write(&sq, r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]]}"#).unwrap();
    let v = json(graspq().args(["fixture", "--json"]).arg(&sq));
    assert_eq!(v["status"], "no admissible combination");
    assert_eq!(v["q"], 0.0);
}

#[test]
fn demo_prints_lbr_examples_and_writes_pictures() {
    let dir = scratch("fixture-demo");
    // Only the section that prints the `Ex. …` rows: the whole demo (the hammer search) is slow
    // in a debug build.
    let text = ok(graspq()
        .args(["demo", "--only", "lbr_fixtures", "--out"])
        .arg(&dir));
    let lbr: Vec<&str> = text
        .lines()
        .filter(|l| l.trim_start().starts_with("Ex. "))
        .collect();
    assert!(lbr.len() >= 15, "{text}");
    assert!(lbr.iter().all(|l| l.trim_end().ends_with("ok")), "{text}");
    for n in ["2", "3a", "3b", "3c", "4", "5", "6"] {
        let p = dir.join(format!("lbr_example{n}.svg"));
        assert!(
            std::fs::read_to_string(&p).unwrap().contains("</svg>"),
            "{p:?}"
        );
    }
}
