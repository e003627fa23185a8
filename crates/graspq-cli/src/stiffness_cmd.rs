//! `graspq stiffness FILE.json [--json]`: the stiffness quality (LBR Definition 2) of a grasp
//! described in JSON. Schema (README "Stiffness"):
//!
//! ```json
//! { "name": "optional text",
//!   "stiffness": [[...], ...],            // a 3×3 (planar) or 6×6 (spatial) K, row by row, or
//!   "contacts": [ { "point": [x, y(, z)], "normal": [nx, ny(, nz)], "kn": 1.0, "kt": 1.0 } ],
//!   "vertices": [[x, y(, z)], ...] }      // the object's (hull) vertices, in the frame of K
//! ```
//!
//! Exactly one of `stiffness` and `contacts`. `kt` defaults to 0 (frictionless contact).
use graspq_core::stiffness as st;
use nalgebra::{Matrix3, Matrix6, Point2, Point3, Vector2, Vector3};
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `graspq stiffness`.
#[derive(clap::Args)]
pub struct Args {
    /// The grasp, as JSON (schema in the README).
    pub file: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// One linear-spring contact of the input.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactIn {
    point: Vec<f64>,
    normal: Vec<f64>,
    kn: f64,
    #[serde(default)]
    kt: f64,
}

/// The input document.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    stiffness: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    contacts: Option<Vec<ContactIn>>,
    vertices: Vec<Vec<f64>>,
}

fn fixed<'a, const D: usize>(
    item: &str,
    rows: impl IntoIterator<Item = &'a Vec<f64>>,
) -> Result<Vec<[f64; D]>, String> {
    rows.into_iter()
        .enumerate()
        .map(|(i, r)| {
            <[f64; D]>::try_from(r.as_slice())
                .map_err(|_| format!("{item}[{i}] has {} numbers, expected {D}", r.len()))
        })
        .collect()
}

fn matrix_rows<const N: usize>(rows: &[Vec<f64>]) -> Result<Vec<f64>, String> {
    if rows.len() != N || rows.iter().any(|r| r.len() != N) {
        return Err(format!("stiffness must be {N}×{N}"));
    }
    Ok(rows.iter().flatten().copied().collect())
}

fn contacts_dim(c: &[ContactIn]) -> Result<usize, String> {
    let d = c
        .first()
        .map(|c| c.point.len())
        .ok_or("contacts is empty: at least 1 needed")?;
    if d != 2 && d != 3 {
        return Err(format!(
            "contacts[0].point has {d} numbers, expected 2 or 3"
        ));
    }
    Ok(d)
}

fn mat_json<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Value {
    Value::from(
        (0..R)
            .map(|r| (0..C).map(|c| m[(r, c)]).collect::<Vec<f64>>())
            .collect::<Vec<_>>(),
    )
}

fn err(e: graspq_core::GraspqError) -> String {
    e.to_string()
}

/// Evaluates the grasp; the report as JSON (also the source of the table).
pub fn evaluate(text: &str) -> Result<Value, String> {
    let input: Input =
        serde_json::from_str(text).map_err(|e| format!("invalid grasp JSON: {e}"))?;
    let dim = match (&input.stiffness, &input.contacts) {
        (Some(_), Some(_)) => {
            return Err("give either \"stiffness\" or \"contacts\", not both".into());
        }
        (None, None) => {
            return Err("missing \"stiffness\" (a 3×3 or 6×6 matrix) or \"contacts\"".into());
        }
        (Some(k), None) => match k.len() {
            3 => 2,
            6 => 3,
            n => {
                return Err(format!(
                    "stiffness has {n} rows, expected 3 (planar) or 6 (spatial)"
                ));
            }
        },
        (None, Some(c)) => contacts_dim(c)?,
    };
    let mut report = json!({ "name": input.name, "dim": dim });
    if dim == 2 {
        let k = match (&input.stiffness, &input.contacts) {
            (Some(k), _) => Matrix3::from_row_slice(&matrix_rows::<3>(k)?),
            (_, Some(c)) => {
                let p: Vec<Point2<f64>> = fixed::<2>("contacts.point", c.iter().map(|c| &c.point))?
                    .into_iter()
                    .map(Point2::from)
                    .collect();
                let n: Vec<Vector2<f64>> =
                    fixed::<2>("contacts.normal", c.iter().map(|c| &c.normal))?
                        .into_iter()
                        .map(Vector2::from)
                        .collect();
                let kn: Vec<f64> = c.iter().map(|c| c.kn).collect();
                let kt: Vec<f64> = c.iter().map(|c| c.kt).collect();
                st::planar_spring_stiffness(&p, &n, &kn, &kt).map_err(err)?
            }
            _ => unreachable!("checked above"),
        };
        let v: Vec<Point2<f64>> = fixed::<2>("vertices", &input.vertices)?
            .into_iter()
            .map(Point2::from)
            .collect();
        let ks = st::PlanarStiffness::new(k).map_err(err)?;
        let q = st::planar_quality(&ks, &v).map_err(err)?;
        let d = st::planar_max_deflection(&ks, &v).map_err(err)?;
        let obj = report.as_object_mut().expect("object");
        obj.insert("K".into(), mat_json(ks.matrix()));
        obj.insert("q".into(), json!(q.q));
        obj.insert("limiting".into(), json!(q.limiting.as_str()));
        obj.insert("sigma".into(), json!(q.sigma));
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
    } else {
        let k = match (&input.stiffness, &input.contacts) {
            (Some(k), _) => Matrix6::from_row_slice(&matrix_rows::<6>(k)?),
            (_, Some(c)) => {
                let p: Vec<Point3<f64>> = fixed::<3>("contacts.point", c.iter().map(|c| &c.point))?
                    .into_iter()
                    .map(Point3::from)
                    .collect();
                let n: Vec<Vector3<f64>> =
                    fixed::<3>("contacts.normal", c.iter().map(|c| &c.normal))?
                        .into_iter()
                        .map(Vector3::from)
                        .collect();
                let kn: Vec<f64> = c.iter().map(|c| c.kn).collect();
                let kt: Vec<f64> = c.iter().map(|c| c.kt).collect();
                st::spatial_spring_stiffness(&p, &n, &kn, &kt).map_err(err)?
            }
            _ => unreachable!("checked above"),
        };
        let v: Vec<Point3<f64>> = fixed::<3>("vertices", &input.vertices)?
            .into_iter()
            .map(Point3::from)
            .collect();
        let ks = st::SpatialStiffness::new(k).map_err(err)?;
        let q = st::spatial_quality(&ks, &v).map_err(err)?;
        let d = st::spatial_max_deflection(&ks, &v).map_err(err)?;
        let obj = report.as_object_mut().expect("object");
        obj.insert("K".into(), mat_json(ks.matrix()));
        obj.insert("q".into(), json!(q.q));
        obj.insert("limiting".into(), json!(q.limiting.as_str()));
        obj.insert("sigma".into(), json!(q.sigma));
        obj.insert("mu".into(), json!(q.mu));
        obj.insert("mu_eq".into(), json!(q.mu_eq));
        obj.insert("rho_max".into(), json!(q.rho_max));
        obj.insert("pitch".into(), json!(q.pitch));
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
pub fn run(args: Args) -> Result<(), String> {
    let text = std::fs::read_to_string(&args.file)
        .map_err(|e| format!("cannot read {}: {e}", args.file.display()))?;
    let report = evaluate(&text)?;
    if args.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&report).map_err(|e| e.to_string())?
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

    #[test]
    fn planar_raw_k() {
        let r = evaluate(
            r#"{"stiffness": [[3,0,0],[0,3,0],[0,0,2]], "vertices": [[1,0],[0,1],[-1,0]]}"#,
        )
        .unwrap();
        assert_eq!(r["q"], json!(2.0));
        // σ = 3, μ_eq = 2 / 1² = 2: rotational.
        assert_eq!(r["limiting"], json!("rotational"));
        assert!(table(&r).contains("stiffness quality Q"));
    }

    #[test]
    fn schema_errors_are_clear() {
        let e = evaluate(r#"{"vertices": [[0,0]]}"#).unwrap_err();
        assert!(e.contains("missing"), "{e}");
        let e = evaluate(r#"{"stiffness": [[1,0],[0,1]], "vertices": [[0,0]]}"#).unwrap_err();
        assert!(e.contains("expected 3"), "{e}");
        let e = evaluate(r#"{"stiffness": [[1,0,0],[0,1,0],[0,0,1]], "vertices": [[0,0,0]]}"#)
            .unwrap_err();
        assert!(e.contains("vertices[0]"), "{e}");
        let e = evaluate(r#"{"contacts": [{"point": [0,0], "normal": [0,0], "kn": 1}], "vertices": [[0,0],[1,0]]}"#).unwrap_err();
        assert!(e.contains("normals[0]"), "{e}");
        let e = evaluate(r#"{"stiffness": [[1,0,0],[0,1,0],[0,0,1]], "vertices": [], "extra": 1}"#)
            .unwrap_err();
        assert!(e.contains("unknown field"), "{e}");
    }
}
