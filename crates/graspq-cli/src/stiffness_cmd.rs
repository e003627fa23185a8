//! `graspq stiffness FILE.json [--json]`: the stiffness quality (LBR Definition 2) of a grasp
//! described in JSON: a [`StiffnessDoc`] of the core's one schema ([`graspq_core::schema`]) —
//! a 3×3 or 6×6 `K`, or linear-spring contacts `{"point", "normal", "kn", "kt"}`, and the
//! object's vertices in the frame of `K`.
use crate::error::{Context, Result, parse_json, read_text};
use graspq_core::schema::{StiffnessDoc, StiffnessProblem};
use graspq_core::stiffness as st;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

/// Arguments of `graspq stiffness`.
#[derive(clap::Args)]
pub struct Args {
    /// The grasp, as JSON (the core's schema).
    pub file: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn mat_json<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Value {
    Value::from(
        (0..R)
            .map(|r| (0..C).map(|c| m[(r, c)]).collect::<Vec<f64>>())
            .collect::<Vec<_>>(),
    )
}

/// Evaluates the grasp of the document `text` (read from `path`); the report as JSON (also the
/// source of the table).
pub fn evaluate(path: &Path, text: &str) -> Result<Value> {
    let doc: StiffnessDoc = parse_json(path, text)?;
    let origin = path.display();
    let mut report = json!({ "name": doc.name });
    let obj = report.as_object_mut().expect("an object");
    match doc.problem().context(&origin)? {
        StiffnessProblem::Planar { k, vertices } => {
            let q = st::planar_quality(&k, &vertices).context(&origin)?;
            let d = st::planar_max_deflection(&k, &vertices).context(&origin)?;
            obj.insert("dim".into(), json!(2));
            obj.insert("K".into(), mat_json(k.matrix()));
            obj.insert("q".into(), json!(q.q));
            obj.insert("limiting".into(), json!(q.limiting.as_str()));
            obj.insert("sigma".into(), json!(q.sigma.as_slice()));
            obj.insert("mu".into(), json!([q.mu]));
            obj.insert("mu_eq".into(), json!([q.mu_eq]));
            obj.insert("rho_max".into(), json!([q.rho_max]));
            obj.insert("pitch".into(), json!([0.0]));
            obj.insert("axis_point".into(), json!([[q.center.x, q.center.y]]));
            obj.insert("center".into(), json!([q.center.x, q.center.y]));
            obj.insert("farthest_vertex".into(), json!([q.farthest_vertex]));
            obj.insert(
                "max_deflection".into(),
                json!({ "value": d.value, "vertex": d.vertex, "wrench": d.wrench.as_slice() }),
            );
        }
        StiffnessProblem::Spatial { k, vertices } => {
            let q = st::spatial_quality(&k, &vertices).context(&origin)?;
            let d = st::spatial_max_deflection(&k, &vertices).context(&origin)?;
            obj.insert("dim".into(), json!(3));
            obj.insert("K".into(), mat_json(k.matrix()));
            obj.insert("q".into(), json!(q.q));
            obj.insert("limiting".into(), json!(q.limiting.as_str()));
            obj.insert("sigma".into(), json!(q.sigma.as_slice()));
            obj.insert("mu".into(), json!(q.mu.as_slice()));
            obj.insert("mu_eq".into(), json!(q.mu_eq.as_slice()));
            obj.insert("rho_max".into(), json!(q.rho_max.as_slice()));
            obj.insert("pitch".into(), json!(q.pitch.as_slice()));
            obj.insert(
                "axis_point".into(),
                json!(
                    q.axis_point
                        .iter()
                        .map(|p| [p.x, p.y, p.z])
                        .collect::<Vec<_>>()
                ),
            );
            obj.insert(
                "omega".into(),
                json!(q.omega.iter().map(|w| [w.x, w.y, w.z]).collect::<Vec<_>>()),
            );
            obj.insert("center".into(), Value::Null);
            obj.insert("farthest_vertex".into(), json!(q.farthest_vertex));
            obj.insert(
                "max_deflection".into(),
                json!({ "value": d.value, "vertex": d.vertex, "wrench": d.wrench.as_slice() }),
            );
        }
    }
    Ok(report)
}

fn nums(v: &Value) -> String {
    v.as_array()
        .map(|a| {
            a.iter()
                .map(|x| match x.as_f64() {
                    Some(f) => format!("{f:.6}"),
                    None => nums(x),
                })
                .collect::<Vec<_>>()
                .join("  ")
        })
        .unwrap_or_default()
}

/// The human-readable table of a report.
pub fn table(r: &Value) -> String {
    let mut s = String::new();
    let dim = r["dim"].as_u64().unwrap_or(2);
    if let Some(n) = r["name"].as_str() {
        s.push_str(&format!("{n}\n"));
    }
    s.push_str(&format!(
        "{} grasp stiffness K ({}×{}):\n",
        if dim == 2 { "planar" } else { "spatial" },
        if dim == 2 { 3 } else { 6 },
        if dim == 2 { 3 } else { 6 }
    ));
    for row in r["K"].as_array().into_iter().flatten() {
        s.push_str(&format!("  [ {} ]\n", nums(row)));
    }
    let line = |s: &mut String, k: &str, v: String| s.push_str(&format!("{k:<44} {v}\n"));
    line(
        &mut s,
        "principal translational stiffness σ",
        nums(&r["sigma"]),
    );
    line(&mut s, "principal rotational stiffness μ", nums(&r["mu"]));
    if dim == 2 {
        line(&mut s, "centre of compliance", nums(&r["center"]));
    } else {
        line(&mut s, "rotational screw pitch", nums(&r["pitch"]));
        for (i, p) in r["axis_point"].as_array().into_iter().flatten().enumerate() {
            line(
                &mut s,
                &format!("rotational screw {i}: point / direction"),
                format!("{}  /  {}", nums(p), nums(&r["omega"][i])),
            );
        }
    }
    line(
        &mut s,
        "ρ_max (farthest vertex)",
        format!(
            "{}  (vertex {})",
            nums(&r["rho_max"]),
            r["farthest_vertex"]
                .as_array()
                .into_iter()
                .flatten()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    );
    line(
        &mut s,
        "equivalent rotational stiffness μ_eq",
        nums(&r["mu_eq"]),
    );
    line(
        &mut s,
        "stiffness quality Q",
        format!(
            "{:.6}  ({})",
            r["q"].as_f64().unwrap_or(f64::NAN),
            r["limiting"].as_str().unwrap_or("")
        ),
    );
    line(
        &mut s,
        "max deflection under a unit wrench",
        format!(
            "{:.6}  (vertex {})",
            r["max_deflection"]["value"].as_f64().unwrap_or(f64::NAN),
            r["max_deflection"]["vertex"]
        ),
    );
    s
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    let report = evaluate(&args.file, &read_text(&args.file)?)?;
    if args.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&report).expect("JSON values serialise")
        );
    } else {
        let t = table(&report);
        outln!("{}", t.strip_suffix('\n').unwrap_or(&t));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(text: &str) -> Result<Value> {
        evaluate(Path::new("k.json"), text)
    }

    #[test]
    fn planar_raw_k() {
        let r =
            eval(r#"{"stiffness": [[3,0,0],[0,3,0],[0,0,2]], "vertices": [[1,0],[0,1],[-1,0]]}"#)
                .unwrap();
        assert_eq!(r["q"], json!(2.0));
        // σ = 3, μ_eq = 2 / 1² = 2: rotational.
        assert_eq!(r["limiting"], json!("rotational"));
        assert!(table(&r).contains("stiffness quality Q"));
    }

    #[test]
    fn schema_errors_are_clear() {
        let e = eval(r#"{"vertices": [[0,0]]}"#).unwrap_err().to_string();
        assert!(
            e.starts_with("k.json: cannot parse document: missing"),
            "{e}"
        );
        let e = eval(r#"{"stiffness": [[1,0],[0,1]], "vertices": [[0,0]]}"#).unwrap_err();
        assert!(
            e.to_string().contains("expected 3×3 (planar) or 6×6"),
            "{e}"
        );
        let e =
            eval(r#"{"stiffness": [[1,0,0],[0,1,0],[0,0,1]], "vertices": [[0,0,0]]}"#).unwrap_err();
        assert!(
            e.to_string()
                .contains("vertices[0] has shape (3,), expected (2,)"),
            "{e}"
        );
        let e = eval(r#"{"contacts": [{"point": [0,0], "normal": [0,0], "kn": 1}], "vertices": [[0,0],[1,0]]}"#).unwrap_err();
        assert!(e.to_string().contains("normals[0]"), "{e}");
        let e =
            eval(r#"{"contacts": [{"point": [0,0], "normal": [0,1]}], "vertices": [[0,0],[1,0]]}"#)
                .unwrap_err();
        assert_eq!(
            e.to_string(),
            "k.json: cannot parse contacts[0]: kn is missing: the stiffness model needs a normal spring"
        );
        let e = eval(r#"{"stiffness": [[1,0,0],[0,1,0],[0,0,1]], "vertices": [], "extra": 1}"#)
            .unwrap_err();
        assert!(e.to_string().contains("unknown field `extra`"), "{e}");
        // no short names: `p`, `n` and a top-level `contact` are unknown fields, not aliases
        let e =
            eval(r#"{"contacts": [{"p": [0,0], "normal": [0,1], "kn": 1}], "vertices": [[0,0]]}"#)
                .unwrap_err();
        assert!(e.to_string().contains("unknown field `p`"), "{e}");
        let e =
            eval(r#"{"contacts": [{"point": [0,0], "n": [0,1], "kn": 1}], "vertices": [[0,0]]}"#)
                .unwrap_err();
        assert!(e.to_string().contains("unknown field `n`"), "{e}");
        let e = eval(
            r#"{"contact": "pcwf", "stiffness": [[1,0,0],[0,1,0],[0,0,1]], "vertices": [[0,0]]}"#,
        )
        .unwrap_err();
        assert!(e.to_string().contains("unknown field `contact`"), "{e}");
    }

    #[test]
    fn top_level_springs_are_the_contacts_defaults() {
        let own = eval(r#"{"contacts": [{"point": [1,0], "normal": [-1,0], "kn": 2, "kt": 0.5}, {"point": [-1,0], "normal": [1,0], "kn": 2, "kt": 0.5}, {"point": [0,1], "normal": [0,-1], "kn": 2, "kt": 0.5}], "vertices": [[1,0],[0,1],[-1,0]]}"#).unwrap();
        let top = eval(r#"{"kn": 2, "kt": 0.5, "contacts": [{"point": [1,0], "normal": [-1,0]}, {"point": [-1,0], "normal": [1,0]}, {"point": [0,1], "normal": [0,-1]}], "vertices": [[1,0],[0,1],[-1,0]]}"#).unwrap();
        assert_eq!(own["K"], top["K"]);
        // kt defaults to 0: no tangential spring
        let bare = eval(
            r#"{"kn": 2, "contacts": [{"point": [1,0], "normal": [-1,0]}, {"point": [-1,0], "normal": [1,0]}, {"point": [0,1], "normal": [0,-1]}], "vertices": [[1,0],[0,1],[-1,0]]}"#,
        );
        assert!(
            bare.is_err(),
            "three frictionless contacts are not definite here"
        );
    }
}
