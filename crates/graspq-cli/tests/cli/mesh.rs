//! `graspq mesh sample|score|search` end to end on the example objects.
use crate::common::{example, fails, graspq, json, ok, scratch};
use std::path::PathBuf;

fn object(name: &str) -> PathBuf {
    example("objects").join(name)
}

#[test]
fn sample_prints_seeded_contacts_with_inward_normals() {
    let sample_20 = || {
        ok(graspq()
            .args(["mesh", "sample"])
            .arg(object("cuboid.obj"))
            .args(["--n", "20", "--seed", "3", "--json"]))
    };
    let out = sample_20();
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let cs = v["contacts"].as_array().unwrap();
    assert_eq!(cs.len(), 20);
    for c in cs {
        let p: Vec<f64> = c["point"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let n: Vec<f64> = c["normal"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!((n.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(
            p.iter().zip(&n).map(|(a, b)| a * b).sum::<f64>() < 0.0,
            "inward"
        );
    }
    assert_eq!(out, sample_20());
    let table = ok(graspq()
        .args(["mesh", "sample"])
        .arg(object("cuboid.stl"))
        .args(["--n", "3"]));
    assert!(table.lines().count() == 4, "{table}");
}

#[test]
fn score_reads_contacts_json_and_prints_both_measures() {
    let dir = scratch("mesh");
    let c = dir.join("contacts.json");
    // ZQ Example 1 style: two antipodal couples on the 80×30×30 cuboid.
    std::fs::write(
        &c,
        r#"{"model": "pcwf", "mu": 0.2, "contacts": [
            {"point": [30, 15, 0], "normal": [0, -1, 0]}, {"point": [30, -15, 0], "normal": [0, 1, 0]},
            {"point": [-25, 0, 15], "normal": [0, 0, -1]}, {"point": [-25, 0, -15], "normal": [0, 0, 1]}]}"#,
    )
    .unwrap();
    let f = object("cuboid.obj");
    let v = json(
        graspq()
            .args(["mesh", "score"])
            .arg(&f)
            .arg(&c)
            .arg("--json"),
    );
    let s = &v["scores"][0];
    assert!(s["w1"].as_f64().unwrap() < 0.0 && s["force_closure"].as_bool().unwrap());
    assert!(s["wm"].as_f64().unwrap() <= s["w1"].as_f64().unwrap());
    assert!(s["q"].as_f64().unwrap() > 0.0 && s["w1_graspit"].as_f64().unwrap() < 0.0);
    // Errors: a bad normal names the contact; a bad file says so; exit status 2.
    std::fs::write(
        &c,
        r#"{"contacts": [{"point": [0, 0, 0], "normal": [0, 0, 0]}]}"#,
    )
    .unwrap();
    let err = fails(graspq().args(["mesh", "score"]).arg(&f).arg(&c));
    assert!(err.contains("contacts[0].normal has norm 0"), "{err}");
    let err = fails(graspq().args(["mesh", "sample", "/nonexistent/x.obj"]));
    assert_eq!(
        err.trim_end(),
        "graspq: cannot read /nonexistent/x.obj: No such file or directory"
    );
}

#[test]
fn search_improves_on_the_cuboid() {
    let v = json(
        graspq()
            .args(["mesh", "search"])
            .arg(object("cuboid.obj"))
            .args([
                "--contacts",
                "4",
                "--mu",
                "0.3",
                "--starts",
                "3",
                "--max-iter",
                "10",
                "--seed",
                "1",
                "--json",
            ]),
    );
    let value = v["value"].as_f64().unwrap();
    assert_eq!(v["contacts"].as_array().unwrap().len(), 4);
    let hist = v["history"].as_array().unwrap();
    assert_eq!(hist.len(), 3);
    let best_start = hist
        .iter()
        .map(|h| h["start_value"].as_f64().unwrap())
        .fold(f64::INFINITY, f64::min);
    assert!(value <= best_start);
}

#[test]
fn demo_zq_hammer_searches_both_criteria_to_the_certified_grid_optimum() {
    let dir = scratch("demo-hammer");
    let out = ok(graspq()
        .args(["demo", "--only", "zq_hammer", "--out"])
        .arg(&dir));
    // `d(W_c^1)  paper  graspq  α4=… β4=… α5=… β5=…  16 trials, … s/trial`
    for (name, paper, grid) in [
        ("d(W_c^1)", -3.0704, -1.18408),
        ("d(W_c^M)", -8.6342, -2.33888),
    ] {
        let row = out
            .lines()
            .find(|l| l.trim_start().starts_with(name))
            .unwrap_or_else(|| panic!("no row {name:?} in\n{out}"));
        let w: Vec<&str> = row.split_whitespace().collect();
        let (p, d): (f64, f64) = (w[1].parse().unwrap(), w[2].parse().unwrap());
        assert_eq!(p, paper, "{row}");
        // the search reaches the 9⁴ grid's certified optimum (printed to 4 decimals), at the
        // grid's corner α4 = α5 = 40, β4 = 0, β5 = π, or at its mirror image β4 = π, β5 = 2π
        // (the same two contact points, the fingers swapped)
        assert!(d <= grid + 5e-5 && d > paper, "{row}");
        assert_eq!([w[3], w[5]], ["α4=40.0", "α5=40.0"], "{row}");
        let beta = |s: &str, k: &str| -> f64 { s.strip_prefix(k).unwrap().parse().unwrap() };
        let (b4, b5) = (beta(w[4], "β4="), beta(w[6], "β5="));
        let pi = std::f64::consts::PI;
        let at = |b: f64, want: f64| (b - want).abs() < 0.01;
        assert!(
            at(b4, 0.0) && at(b5, pi) || at(b4, pi) && at(b5, 2.0 * pi),
            "{row}"
        );
        assert!(row.contains("16 trials"), "{row}");
    }
    // no claim of reproducing the paper, nor of a cause that the checks did not support
    assert!(out.contains("the gap is unexplained"), "{out}");
    assert!(!out.contains("local maximum"), "{out}");
}

#[test]
fn search_is_the_cores_multi_start_search() {
    // `graspq mesh search` runs the core's search with every start sampled: the same trials as
    // `optimize_on_mesh(mesh, models, None, opts)` (and Python's `optimize_grasp(mesh, kinds,
    // None, ...)`), value for value.
    use graspq_core::grasp_search::{SearchCriterion, SearchOptions, optimize_on_mesh};
    use graspq_core::mesh::Mesh;
    use graspq_core::wrench::ContactModel;
    let v = json(
        graspq()
            .args(["mesh", "search"])
            .arg(object("cuboid.obj"))
            .args(["--contacts", "3", "--mu", "0.3", "--starts", "3"])
            .args([
                "--max-iter",
                "6",
                "--seed",
                "5",
                "--criterion",
                "wm",
                "--json",
            ]),
    );
    let mesh = Mesh::load(object("cuboid.obj")).unwrap();
    let opts = SearchOptions {
        criterion: SearchCriterion::wm(),
        starts: 3,
        seed: 5,
        max_iter: 6,
        ..Default::default()
    };
    let models = [ContactModel::Pcwf { mu: 0.3 }; 3];
    let r = optimize_on_mesh(&mesh, &models, None, &opts).unwrap();
    assert_eq!(v["value"].as_f64(), Some(r.best_trial().value));
    assert_eq!(v["best"].as_u64(), Some(r.best as u64));
    let hist = v["history"].as_array().unwrap();
    assert_eq!(hist.len(), r.history.len());
    for (h, t) in hist.iter().zip(&r.history) {
        assert_eq!(h["start_value"].as_f64(), Some(t.start_value));
        assert_eq!(h["value"].as_f64(), Some(t.value));
        assert_eq!(h["evaluations"].as_u64(), Some(t.evaluations as u64));
    }
    for (c, f) in v["contacts"].as_array().unwrap().iter().zip(&r.frames) {
        let p: Vec<f64> = c["point"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(p, f.r.coords.as_slice());
    }
    // the trials differ: every start is its own sample
    assert_ne!(hist[0]["start_value"], hist[1]["start_value"]);
}

#[test]
fn score_reads_the_one_contact_schema() {
    let f = object("cuboid.obj");
    let dir = scratch("mesh-schema");
    let c = dir.join("contacts.json");
    // Top-level defaults and per-contact fields, under either name.
    let four = r#"[
        {"point": [30, 15, 0], "normal": [0, -1, 0]}, {"point": [30, -15, 0], "normal": [0, 1, 0]},
        {"point": [-25, 0, 15], "normal": [0, 0, -1], "model": "PCWF", "mu": 0.2},
        {"point": [-25, 0, -15], "normal": [0, 0, 1]}]"#;
    std::fs::write(
        &c,
        format!(r#"{{"model": "pcwf", "mu": 0.2, "contacts": {four}}}"#),
    )
    .unwrap();
    let a = json(
        graspq()
            .args(["mesh", "score"])
            .arg(&f)
            .arg(&c)
            .arg("--json"),
    );
    std::fs::write(
        &c,
        format!(r#"{{"model": "pcwf", "mu": 0.2, "grasps": [{four}, {four}]}}"#),
    )
    .unwrap();
    let b = json(
        graspq()
            .args(["mesh", "score"])
            .arg(&f)
            .arg(&c)
            .arg("--json"),
    );
    assert_eq!(b["scores"][0], a["scores"][0]);
    assert_eq!(b["scores"][1], a["scores"][0]);
    // A different μ at one contact changes the score.
    std::fs::write(
        &c,
        format!(
            r#"{{"mu": 0.2, "contacts": {}}}"#,
            four.replace(r#""mu": 0.2"#, r#""mu": 0.6"#)
        ),
    )
    .unwrap();
    let m = json(
        graspq()
            .args(["mesh", "score"])
            .arg(&f)
            .arg(&c)
            .arg("--json"),
    );
    assert_ne!(m["scores"][0]["w1"], a["scores"][0]["w1"]);
    // Errors name the contact as the file does.
    std::fs::write(
        &c,
        format!(r#"{{"grasps": [{four}, [{{"point": [1, 0, 15], "normal": [0, 0, 0]}}]]}}"#),
    )
    .unwrap();
    let err = fails(graspq().args(["mesh", "score"]).arg(&f).arg(&c));
    assert!(err.contains("grasps[1][0].normal has norm 0"), "{err}");
    // mesh score's μ_s defaults to 0: soft fingers need not give it
    std::fs::write(
        &c,
        r#"{"model": "sfcl", "contacts": [{"point": [1, 0, 15], "normal": [0, 0, -1]},
            {"point": [1, 0, -15], "normal": [0, 0, 1]}]}"#,
    )
    .unwrap();
    let soft = json(
        graspq()
            .args(["mesh", "score"])
            .arg(&f)
            .arg(&c)
            .arg("--json"),
    );
    assert!(soft["scores"][0]["w1"].as_f64().unwrap().is_finite());
    std::fs::write(
        &c,
        r#"{"kn": 2, "contacts": [{"point": [1, 0, 15], "normal": [0, 0, -1], "kn": 3}]}"#,
    )
    .unwrap();
    let err = fails(graspq().args(["mesh", "score"]).arg(&f).arg(&c));
    assert!(
        err.contains("cannot parse contacts[0]: kn and kt are one pair for the whole document"),
        "{err}"
    );
    std::fs::write(&c, r#"{"contacts": [], "grasps": []}"#).unwrap();
    let err = fails(graspq().args(["mesh", "score"]).arg(&f).arg(&c));
    assert!(
        err.contains("give exactly one of \"contacts\" and \"grasps\""),
        "{err}"
    );
}
