//! End-to-end tests of `graspq eval` and `graspq bench`.
use crate::common::{example, fails, graspq, json, ok, scratch};

#[test]
fn eval_json_reports_both_criteria_exact_and_linearised() {
    let v = json(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--json"),
    );
    let rows = v["distances"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    let get = |c: &str, cone: &str| {
        rows.iter()
            .find(|r| r["criterion"] == c && r["cone"] == cone)
            .unwrap()["d"]
            .as_f64()
            .unwrap()
    };
    let (w1, wm, l1, lm) = (
        get("w1", "exact"),
        get("wm", "exact"),
        get("w1", "linearised-4"),
        get("wm", "linearised-4"),
    );
    // ZQ Example 1 at s1 = s2 = 40 mm: force closure, |d1| < |dM|, linearised less negative
    assert!(w1 < 0.0 && wm < w1 && l1 > w1 && lm > wm);
    assert!((w1 + 2.8854).abs() < 1e-3, "{w1}");
    assert!((wm + 11.4535).abs() < 1e-3, "{wm}");
    assert_eq!(v["form"], "invariant");
    assert!((v["length_scale"].as_f64().unwrap() - (40f64.hypot(15.0))).abs() < 1e-9);
    assert!(v["min_singular_value"].as_f64().unwrap() > 0.0);
}

#[test]
fn eval_table_and_planar() {
    let s = ok(graspq().arg("eval").arg(example("grasp_planar.json")));
    assert!(
        s.contains("planar") && s.contains("w1") && s.contains("wm") && s.contains("yes"),
        "{s}"
    );
}

#[test]
fn eval_rejects_bad_input_with_status_2() {
    let dir = scratch("wrench");
    let f = dir.join("bad.json");
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [0,0,0], "normal": [0,0,2], "mu": 0.5}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(err.contains("contacts[0].normal has norm 2"), "{err}");
    std::fs::write(&f, r#"{"contacts": []}"#).unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(err.contains("empty"), "{err}");
}

#[test]
fn bench_reports_medians_and_per_grasp_latency() {
    let s = ok(graspq().args(["bench", "--count", "3", "--contacts", "4", "--threads", "2"]));
    let lines: Vec<&str> = s.lines().collect();
    let header = lines
        .iter()
        .find(|l| l.trim_start().starts_with("contacts"))
        .unwrap_or_else(|| panic!("no header in\n{s}"));
    for col in [
        "1 thread g/s",
        "2 threads g/s",
        "speedup",
        "median us",
        "FC median us",
        "closure",
    ] {
        assert!(header.contains(col), "{col:?} missing from {header:?}");
    }
    // data rows: contacts criterion cone g/s(1) g/s(N) speedup median-us fc-median-us closure
    let rows: Vec<Vec<&str>> = lines
        .iter()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|t| t.first().is_some_and(|c| c.parse::<usize>().is_ok()))
        .collect();
    assert_eq!(rows.len(), 4, "{s}");
    let num = |t: &str| -> f64 { t.parse().unwrap_or_else(|_| panic!("{t:?} in\n{s}")) };
    let mut exact_closures = Vec::new();
    for t in &rows {
        assert_eq!(t.len(), 9, "{t:?}");
        assert_eq!(t[0], "4");
        assert!(t[1] == "w1" || t[1] == "wm", "{t:?}");
        assert!(t[2] == "exact" || t[2] == "linearised-8", "{t:?}");
        for &g in &t[3..6] {
            assert!(num(g) > 0.0 && num(g).is_finite(), "{t:?}");
        }
        let med = num(t[6]);
        assert!(med > 0.0 && med.is_finite(), "{t:?}");
        assert!(t[7] == "-" || num(t[7]) > 0.0, "{t:?}");
        let (k, of) = t[8].split_once('/').unwrap();
        let k: usize = k.parse().unwrap();
        assert_eq!(of, "3", "{t:?}");
        assert!(k <= 3, "{t:?}");
        // the FC median is "-" exactly when no grasp is force closure
        assert_eq!(t[7] == "-", k == 0, "{t:?}");
        if t[2] == "exact" {
            exact_closures.push(k);
        }
    }
    let variants: Vec<(&str, &str)> = rows.iter().map(|t| (t[1], t[2])).collect();
    assert_eq!(
        variants,
        [
            ("w1", "exact"),
            ("wm", "exact"),
            ("w1", "linearised-8"),
            ("wm", "linearised-8")
        ]
    );
    // W_c^1 and W_c^M share their force-closure verdicts
    assert_eq!(exact_closures.len(), 2);
    assert_eq!(exact_closures[0], exact_closures[1], "{s}");
    assert!(
        s.contains("medians of 3 rounds; per-grasp medians single-threaded"),
        "{s}"
    );
}

#[test]
fn bench_rejects_zero_repeats() {
    let err = fails(graspq().args(["bench", "--count", "3", "--contacts", "4", "--repeats", "0"]));
    assert!(err.contains("--repeats must be >= 1"), "{err}");
}

#[test]
fn demo_zq_example1_reproduces_the_argmins_and_writes_the_grid() {
    let dir = scratch("demo-zq1");
    let out = ok(graspq()
        .args(["demo", "--only", "zq_example1", "--out"])
        .arg(&dir));
    let row = |name: &str| {
        out.lines()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("no row {name:?} in\n{out}"))
            .to_string()
    };
    // Paper and computed columns: the grid's optimum is at s1 = s2 = 40 mm for both criteria.
    for name in ["argmin d(0,W_c^1)", "argmin d(0,W_c^M)"] {
        assert_eq!(row(name).matches("(40, 40)").count(), 2, "{out}");
    }
    assert!(
        row("min d(0,W_c^1)").ends_with("-2.8854, -11.4535"),
        "{out}"
    );
    let abs_order = row("|d(0,W_c^1)| < |d(0,W_c^M)| everywhere");
    assert!(
        abs_order
            .split_whitespace()
            .rev()
            .take(2)
            .all(|w| w == "yes"),
        "{abs_order}"
    );
    let csv = std::fs::read_to_string(dir.join("zq_example1_grid.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 21 * 21);
}

/// The `(criterion, cone) -> (d, bound, certified)` rows of `graspq eval --json`.
fn eval_rows(v: &serde_json::Value) -> Vec<(String, String, f64, f64, bool)> {
    v["distances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["criterion"].as_str().unwrap().to_string(),
                r["cone"].as_str().unwrap().to_string(),
                r["d"].as_f64().unwrap(),
                r["bound"].as_f64().unwrap(),
                r["certified"].as_bool().unwrap(),
            )
        })
        .collect()
}

/// `graspq eval examples/grasp_cuboid.json --json`, with `--tol` if given.
fn eval_cuboid(tol: Option<&str>) -> serde_json::Value {
    let mut cmd = graspq();
    cmd.arg("eval")
        .arg(example("grasp_cuboid.json"))
        .arg("--json");
    if let Some(t) = tol {
        cmd.args(["--tol", t]);
    }
    json(&mut cmd)
}

#[test]
fn eval_tol_loosens_the_certificate_not_the_value() {
    let audit = eval_cuboid(Some("1e-10"));
    assert_eq!(audit["tol"].as_f64(), Some(1e-10));
    let a = eval_rows(&audit);
    assert_eq!(a.len(), 4);
    // the default certificate is 1e-4 wide; --tol 1e-3 is looser still
    for (arg, tol) in [(None, 1e-4), (Some("1e-3"), 1e-3)] {
        let loose = eval_cuboid(arg);
        assert_eq!(loose["tol"].as_f64(), Some(tol));
        let b = eval_rows(&loose);
        assert_eq!(b.len(), 4);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!((&x.0, &x.1), (&y.0, &y.1));
            let (d, bound) = (y.2, y.3);
            // the loose certificate has width tol, and both intervals hold the true distance
            assert!(y.4 && d < 0.0 && d <= bound, "{y:?}");
            assert!(bound - d <= tol * d.abs(), "{y:?}");
            assert!(x.2 <= bound && d <= x.3, "{x:?} vs {y:?}");
            // the exact-cone value is polished whatever tol; linearised rows are within tol
            let rel = if x.1 == "exact" { 1e-9 } else { tol };
            assert!((d - x.2).abs() <= rel * x.2.abs(), "{x:?} vs {y:?}");
        }
    }
    // the table states the tol too
    let s = ok(graspq()
        .arg("eval")
        .arg(example("grasp_cuboid.json"))
        .args(["--tol", "1e-3"]));
    assert!(s.lines().next().unwrap().ends_with("tol 1e-3"), "{s}");
}

#[test]
fn eval_and_bench_reject_bad_tol_with_status_2() {
    for bad in ["0", "-1", "1.5", "1", "NaN"] {
        let err = fails(
            graspq()
                .arg("eval")
                .arg(example("grasp_cuboid.json"))
                .arg(format!("--tol={bad}")),
        );
        assert!(err.contains("--tol must be in (0, 1)"), "{bad}: {err}");
    }
    let err = fails(graspq().args(["bench", "--count", "3", "--contacts", "4", "--tol", "0"]));
    assert!(err.contains("--tol must be in (0, 1)"), "{err}");
}

#[test]
fn bench_reports_the_tol_used() {
    let s = ok(graspq().args([
        "bench",
        "--count",
        "3",
        "--contacts",
        "4",
        "--threads",
        "2",
        "--tol",
        "1e-3",
    ]));
    let first = s.lines().next().unwrap();
    assert!(first.ends_with(", tol 1e-3"), "{s}");
    assert!(
        s.contains("medians of 3 rounds; per-grasp medians single-threaded; tol 1e-3"),
        "{s}"
    );
    let rows = s
        .lines()
        .filter(|l| {
            l.split_whitespace()
                .next()
                .is_some_and(|c| c.parse::<usize>().is_ok())
        })
        .count();
    assert_eq!(rows, 4, "{s}");
    // and the default is the core's
    let s = ok(graspq().args(["bench", "--count", "2", "--contacts", "4", "--repeats", "1"]));
    assert!(s.contains("tol 1e-4"), "{s}");
}

/// `bench --symmetric` times the symmetric set grasp by grasp: every grasp of it is force
/// closure and certified at the default width, and the values with a closed form come out.
#[test]
fn bench_symmetric_times_every_grasp_of_the_set() {
    let s = ok(graspq().args(["bench", "--symmetric", "--repeats", "1"]));
    assert!(s.lines().next().unwrap().ends_with("tol 1e-4"), "{s}");
    let rows: Vec<Vec<&str>> = s
        .lines()
        .skip(2)
        .filter(|l| l.contains(" w1 ") || l.contains(" wm "))
        .map(|l| l.split_whitespace().collect())
        .collect();
    assert_eq!(rows.len(), 32, "16 grasps x 2 criteria:\n{s}");
    for r in &rows {
        let n = r.len();
        assert_eq!((r[n - 5], r[n - 3]), ("yes", "true"), "{r:?}");
    }
    let d = |grasp: &str, crit: &str| -> f64 {
        let row = rows
            .iter()
            .find(|r| r.join(" ").starts_with(&format!("{grasp} {crit}")))
            .unwrap_or_else(|| panic!("no row {grasp} {crit}:\n{s}"));
        row[row.len() - 4].parse().unwrap()
    };
    // W_c^M's worst directions, in closed form. The octahedral grasp (unit sphere): the torque
    // about an axis, from four friction forces mu = 0.5 at unit lever arm, 4 mu = 2 (a force
    // along an axis reaches 1 + 4 mu = 3). ZQ's cuboid with both couples at x = 0: the torque
    // about y, from the z couple's friction along x at 15 mm, 2 mu 15 = 15.
    assert!((d("sphere octahedral", "wm") + 2.0).abs() < 1e-6, "{s}");
    assert!((d("zq cuboid s1+s2=0", "wm") + 15.0).abs() < 1e-5, "{s}");
    // the parallel jaw of two SFCl fingers: h(θ) = max(μ_s cos θ, μ sin θ) between the spin
    // and a tangential force, least at tan θ = μ_s/μ: d = −μ μ_s/√(μ² + μ_s²); and SFCe: −μ_s
    let (mu, mu_s) = (0.5f64, 0.05f64);
    let sfcl = -mu * mu_s / (mu * mu + mu_s * mu_s).sqrt();
    assert!((d("parallel jaw 2 SFCl", "w1") - sfcl).abs() < 1e-6, "{s}");
    assert!((d("parallel jaw 2 SFCe", "w1") + mu_s).abs() < 1e-6, "{s}");
    assert!(s.contains("w1 over the PCwF grasps: set median"), "{s}");
}

#[test]
fn eval_reads_the_one_contact_schema() {
    let dir = scratch("wrench-schema");
    let f = dir.join("grasp.json");
    // `p`/`n` are read as `point`/`normal`; top-level `model` and `mu` are the contacts'
    // defaults: the same grasp as examples/grasp_cuboid.json.
    std::fs::write(
        &f,
        r#"{"model": "pcwf", "mu": 0.2, "cone_edges": 4, "contacts": [
            {"point": [40, 15, 0], "normal": [0, -1, 0]}, {"point": [40, -15, 0], "normal": [0, 1, 0]},
            {"point": [-40, 0, 15], "normal": [0, 0, -1]}, {"point": [-40, 0, -15], "normal": [0, 0, 1]}]}"#,
    )
    .unwrap();
    let a = json(graspq().arg("eval").arg(&f).arg("--json"));
    let b = json(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--json"),
    );
    assert_eq!(a["distances"], b["distances"]);
    // Planar contacts have no tangent and no soft fingers; names are checked per contact.
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0], "normal": [-1, 0], "model": "fpc", "tangent": [0, 1]}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.contains("contacts[0].tangent has shape (2,), expected none"),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0], "normal": [-1, 0], "model": "sfce", "mu": 0.5, "mu_s": 0.1}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.contains("contacts[0].model \"sfce\" is not known; expected one of \"fpc\", \"pcwf\""),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"criteria": ["w1", "w2"], "contacts": [{"point": [1, 0], "normal": [-1, 0], "model": "fpc"}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(err.contains("criteria[1] \"w2\" is not known"), "{err}");
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0, 0], "normal": [-1, 0, 0, 0]}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.contains("contacts[0].point has shape (4,), expected (2,) or (3,)"),
        "{err}"
    );
    std::fs::write(
        &f,
        r#"{"contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "mu": "x"}]}"#,
    )
    .unwrap();
    let err = fails(graspq().arg("eval").arg(&f));
    assert!(
        err.starts_with(&format!(
            "graspq: {}: invalid JSON at line 1, column ",
            f.display()
        )),
        "{err}"
    );
}

#[test]
fn eval_wrench_rays_and_least_forces_tie_out() {
    let run = |w: &str| {
        json(
            graspq()
                .arg("eval")
                .arg(example("grasp_cuboid.json"))
                .arg("--json")
                .arg(format!("--wrench={w}")),
        )
    };
    let (up, down) = (run("0,0,9.81,0,0,0"), run("0,0,-9.81,0,0,0"));
    let t_up = up["rays"][0]["t"].as_f64().unwrap();
    assert_eq!(up["rays"][0]["criterion"], "w1");
    // the least Σ f_n holding the load −(−w) = w is 1/t(w)
    let sum = down["contact_forces"]["value"].as_f64().unwrap();
    assert!((sum * t_up - 1.0).abs() < 1e-7, "{sum} {t_up}");
    let forces = down["contact_forces"]["forces"].as_array().unwrap();
    assert_eq!(forces.len(), 4);
    let fz: f64 = forces.iter().map(|f| f[2].as_f64().unwrap()).sum();
    assert!((fz - 9.81).abs() < 1e-6, "{fz}");
    // max objective and a table
    let s = ok(graspq()
        .arg("eval")
        .arg(example("grasp_cuboid.json"))
        .args(["--wrench=1,0,0,0,0,0", "--objective", "max"]));
    assert!(
        s.contains("ray along the wrench, w1: t =") && s.contains("max of f_n"),
        "{s}"
    );
    // wrong length, bad objective
    let err = fails(
        graspq()
            .arg("eval")
            .arg(example("grasp_planar.json"))
            .arg("--wrench=1,0,0,0,0,0"),
    );
    assert!(err.contains("--wrench needs 3"), "{err}");
    let err = fails(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .args(["--wrench=1,0,0,0,0,0", "--objective", "mean"]),
    );
    assert!(err.contains("--objective") && err.contains("mean"), "{err}");
}

#[test]
fn eval_task_ellipsoid_and_polytope() {
    let dir = scratch("task");
    let ell = dir.join("ell.json");
    // forces in the plane of the long facets' normals and the axis: a section of W
    std::fs::write(
        &ell,
        r#"{"ellipsoid": [[1,0],[0,1],[0,0],[0,0],[0,0],[0,0]]}"#,
    )
    .unwrap();
    let v = json(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--json")
            .arg("--task")
            .arg(&ell),
    );
    let row = &v["task"][0];
    assert_eq!(row["criterion"], "w1");
    let (scale, bound) = (
        row["scale"].as_f64().unwrap(),
        row["bound"].as_f64().unwrap(),
    );
    assert!(
        row["certified"].as_bool().unwrap() && bound <= scale && scale > 0.0,
        "{row}"
    );
    assert_eq!(row["worst"]["direction"].as_array().unwrap().len(), 6);
    // the square of the same four forces, as a polytope, is inside the disc: at least as large
    let poly = dir.join("poly.json");
    std::fs::write(
        &poly,
        r#"{"wrenches": [[1,0,0,0,0,0],[-1,0,0,0,0,0],[0,1,0,0,0,0],[0,-1,0,0,0,0]]}"#,
    )
    .unwrap();
    let v = json(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--json")
            .arg("--task")
            .arg(&poly),
    );
    let p = v["task"][0]["scale"].as_f64().unwrap();
    assert!(p >= bound * (1.0 - 1e-9), "{p} {bound}");
    assert!(v["task"][0]["worst"]["wrench"].as_u64().unwrap() < 4);
    // both or neither given
    let bad = dir.join("bad.json");
    std::fs::write(&bad, r#"{"ellipsoid": [[1]], "wrenches": [[1,0,0,0,0,0]]}"#).unwrap();
    let err = fails(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--task")
            .arg(&bad),
    );
    assert!(err.contains("exactly one"), "{err}");
    std::fs::write(&bad, r#"{"ellipsoid": [[1,0],[0,1],[0,0]]}"#).unwrap();
    let err = fails(
        graspq()
            .arg("eval")
            .arg(example("grasp_cuboid.json"))
            .arg("--task")
            .arg(&bad),
    );
    assert!(err.contains("ellipsoid") && err.contains("(6, k)"), "{err}");
}

#[test]
fn eval_min_friction_and_robust_quality() {
    // a planar pinch whose normals are tilted by θ from the line joining the fingers: μ* = tan θ
    let th: f64 = 0.3;
    let dir = scratch("friction");
    let f = dir.join("tilted.json");
    std::fs::write(
        &f,
        format!(
            r#"{{"model": "pcwf", "mu": 0.5, "contacts": [
                {{"point": [1, 0], "normal": [{c}, {s}]}}, {{"point": [-1, 0], "normal": [{nc}, {s}]}}]}}"#,
            c = -th.cos(),
            nc = th.cos(),
            s = th.sin()
        ),
    )
    .unwrap();
    let v = json(
        graspq()
            .arg("eval")
            .arg(&f)
            .args(["--json", "--min-friction"]),
    );
    let mu = v["min_friction"]["mu"].as_f64().unwrap();
    assert!((mu - th.tan()).abs() < 1e-8 * th.tan(), "{mu}");
    assert!(v["min_friction"]["certified"].as_bool().unwrap());
    // robust quality: zero noise is the nominal grasp; noise is reproducible by seed
    let nominal = v["distances"][0]["d"].as_f64().unwrap();
    let v = json(
        graspq()
            .arg("eval")
            .arg(&f)
            .args(["--json", "--robust", "--samples", "16"]),
    );
    let r = &v["robust"][0];
    assert_eq!(r["samples"], 16);
    assert_eq!(r["mean"].as_f64().unwrap(), nominal);
    assert_eq!(r["p_force_closure"].as_f64().unwrap(), 1.0);
    let noisy = |seed: &str| {
        json(graspq().arg("eval").arg(&f).args([
            "--json",
            "--robust",
            "--samples",
            "40",
            "--seed",
            seed,
            "--position-sigma",
            "0.05",
            "--normal-sigma",
            "0.2",
            "--mu-sigma",
            "0.1",
        ]))["robust"][0]
            .clone()
    };
    let (a, b) = (noisy("3"), noisy("3"));
    assert_eq!(a, b);
    let p = a["p_force_closure"].as_f64().unwrap();
    assert!(p > 0.0 && p < 1.0, "{a}");
    let table =
        ok(graspq()
            .arg("eval")
            .arg(&f)
            .args(["--min-friction", "--robust", "--samples", "8"]));
    assert!(
        table.contains("mu* = 0.3093") && table.contains("P(force closure) = 1.0000"),
        "{table}"
    );
    let err = fails(
        graspq()
            .arg("eval")
            .arg(&f)
            .args(["--robust", "--normal-sigma=-1"]),
    );
    assert!(
        err.contains("--normal-sigma") && err.contains(">= 0"),
        "{err}"
    );
}
