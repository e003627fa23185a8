//! End-to-end tests of `graspq stiffness` and of the LBR Example 1 demo section.
use crate::common::{example, fails, graspq, json, ok, scratch};

#[test]
fn pentagon_example_table_and_json() {
    let file = example("stiffness_pentagon.json");
    let table = ok(graspq().arg("stiffness").arg(&file));
    assert!(table.contains("planar grasp stiffness K (3×3)"), "{table}");
    let q_line = table
        .lines()
        .find(|l| l.starts_with("stiffness quality Q"))
        .expect("a Q line");
    assert!(
        q_line.contains("2.335522") && q_line.contains("rotational"),
        "{q_line}"
    );
    assert!(table.contains("3.000000  3.000000"), "σ = 3k, 3k: {table}");

    let r = json(graspq().arg("stiffness").arg(&file).arg("--json"));
    assert_eq!(r["dim"], 2);
    let q = r["q"].as_f64().unwrap();
    assert_eq!(format!("{q:.2}"), "2.34");
    assert_eq!(r["limiting"], "rotational");
    assert_eq!(r["farthest_vertex"], serde_json::json!([0]));
    assert!((r["mu_eq"][0].as_f64().unwrap() - q).abs() < 1e-12);
    // K13 at λ = 1: a(1.18 − 1.01) in the paper's rounding.
    assert_eq!(format!("{:.2}", r["K"][0][2].as_f64().unwrap()), "0.16");
    assert!(r["max_deflection"]["value"].as_f64().unwrap() > 0.0);
}

#[test]
fn spatial_box_and_raw_matrix() {
    let r = json(
        graspq()
            .arg("stiffness")
            .arg(example("stiffness_box.json"))
            .arg("--json"),
    );
    assert_eq!(r["dim"], 3);
    assert_eq!(r["K"].as_array().unwrap().len(), 6);
    let sigma: Vec<f64> = r["sigma"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    // K11 = Σ kn nnᵀ + kt (I − nnᵀ): x: 2·1000 + 2·300, y: 2·800 + 2·400, z: 2·400 + 2·300.
    assert_eq!(sigma, vec![1400.0, 2400.0, 2600.0]);
    let q = r["q"].as_f64().unwrap();
    let mu_eq_min = r["mu_eq"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(q, mu_eq_min.min(1400.0));
    assert!(r["center"].is_null());

    let r = json(
        graspq()
            .arg("stiffness")
            .arg(example("stiffness_matrix.json"))
            .arg("--json"),
    );
    // The paper's rounded K: centre of compliance at y = −0.17/3.
    assert!((r["center"][1].as_f64().unwrap() + 0.17 / 3.0).abs() < 1e-12);
    // …and Q = 2.32k, not the paper's 2.34k: the paper's value follows from the exact geometry,
    // not from its rounded matrix (docs/design.md errata).
    assert_eq!(format!("{:.2}", r["q"].as_f64().unwrap()), "2.32");
}

#[test]
fn bad_input_exits_with_a_message() {
    let dir = scratch("stiff");
    let f = dir.join("bad.json");
    std::fs::write(
        &f,
        r#"{"stiffness": [[1,0,0],[0,-1,0],[0,0,1]], "vertices": [[0,0],[1,0]]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("stiffness").arg(&f));
    assert!(
        err.contains("not positive definite") && err.contains("eigenvalue 0"),
        "{err}"
    );
    fails(graspq().arg("stiffness").arg(dir.join("missing.json")));
}

#[test]
fn demo_prints_example1_and_writes_the_q_lambda_svg() {
    let dir = scratch("demo-stiff");
    let out = ok(graspq()
        .args(["demo", "--only", "lbr_example1", "--out"])
        .arg(&dir));
    let row = |name: &str| {
        out.lines()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("no row {name:?} in\n{out}"))
            .to_string()
    };
    assert!(row("Q at λ = 1").contains("2.34k") && row("Q at λ = 1").contains("2.3355k"));
    assert!(row("Q, Mirtich–Canny").contains("1.9751k"));
    assert!(row("Q(λ = 1) over Q(A, C, D)").contains("+18.25 %"));
    assert!(row("farthest vertex switches").contains("0.8618"));
    let svg = std::fs::read_to_string(dir.join("lbr_example1_q_lambda.svg")).expect("the SVG");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    // Parseable: balanced tags, and the curve has 201 points within the plot area.
    let opens = svg.matches("<svg").count();
    assert_eq!(opens, 1);
    let path = svg
        .lines()
        .find(|l| l.starts_with("<path d=\"M") && l.contains("stroke-width=\"2\""))
        .expect("the Q(λ) polyline");
    let d = path.split('"').nth(1).unwrap();
    let pts: Vec<(f64, f64)> = d
        .split(['M', 'L'])
        .filter(|s| !s.trim().is_empty())
        .map(|s| {
            let mut it = s.split_whitespace().map(|x| x.parse::<f64>().unwrap());
            (it.next().unwrap(), it.next().unwrap())
        })
        .collect();
    assert_eq!(pts.len(), 201);
    assert!(
        pts.iter()
            .all(|p| (0.0..=800.0).contains(&p.0) && (0.0..=500.0).contains(&p.1))
    );
    // Q rises from λ = 0 to λ = 1 (SVG y grows downwards).
    assert!(pts[200].1 < pts[0].1);
}
