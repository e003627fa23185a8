//! `graspq eval FILE.json [--json] [--tol X]`: the wrench-space distances of ZQ (eqs. 36–37)
//! and the classic grasp-matrix metrics of one grasp described in JSON (schema in the README).
use graspq_core::wrench as w;
use nalgebra::{Vector2, Vector3};
use serde::Deserialize;
use std::path::PathBuf;

/// Arguments of `graspq eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The grasp, as JSON (schema in the README; example in examples/grasp_cuboid.json).
    pub file: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Relative width of the certified interval at which the search stops
    /// (`bound − d ≤ tol·|d|`), in (0, 1). The exact-cone value `d` is polished afterwards
    /// whatever tol, so a loose tol (e.g. 1e-3) is faster and in nearly all grasps gives the
    /// same `d`, with a certificate of width tol.
    #[arg(long, default_value_t = w::DistanceOptions::default().tol)]
    pub tol: f64,
}

/// One contact of the JSON input.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactIn {
    p: Vec<f64>,
    n: Vec<f64>,
    #[serde(default = "default_model")]
    model: String,
    #[serde(default)]
    mu: Option<f64>,
    #[serde(default)]
    mu_s: Option<f64>,
    #[serde(default)]
    tangent: Option<Vec<f64>>,
}

impl ContactIn {
    /// The coefficient `what` (`"mu"`, `"mu_s"`) of contact `i`, which its model needs: an
    /// error naming the contact when it is missing (never a silent 0).
    fn needs(&self, i: usize, what: &str) -> Result<f64, String> {
        let v = if what == "mu" { self.mu } else { self.mu_s };
        v.ok_or_else(|| {
            format!(
                "contacts[{i}].{what} is missing: a {:?} contact needs it",
                self.model
            )
        })
    }
}

fn default_model() -> String {
    "pcwf".into()
}

/// The JSON input.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct GraspIn {
    contacts: Vec<ContactIn>,
    #[serde(default)]
    torque_origin: Option<Vec<f64>>,
    #[serde(default)]
    length_scale: Option<f64>,
    #[serde(default)]
    criteria: Option<Vec<String>>,
    #[serde(default)]
    cone_edges: Option<usize>,
}

#[derive(serde::Serialize)]
struct Row {
    criterion: String,
    cone: String,
    d: f64,
    bound: f64,
    force_closure: bool,
    certified: bool,
    u: Vec<f64>,
}

fn dim_err(i: usize, what: &str, len: usize) -> String {
    format!(
        "contacts[{i}].{what} has {len} coordinates; expected 2 (planar) or 3 (spatial), like contacts[0].p"
    )
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    let base = w::DistanceOptions {
        tol: args.tol,
        ..Default::default()
    };
    base.validate().map_err(|e| format!("--tol: {e}"))?;
    let text = std::fs::read_to_string(&args.file)
        .map_err(|e| format!("cannot read {}: {e}", args.file.display()))?;
    let g: GraspIn =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", args.file.display()))?;
    if g.contacts.is_empty() {
        return Err(graspq_core::GraspqError::Empty {
            item: "contacts".into(),
            min: 1,
        }
        .to_string());
    }
    let dim = g.contacts[0].p.len();
    if dim != 2 && dim != 3 {
        return Err(dim_err(0, "p", dim));
    }
    for (i, c) in g.contacts.iter().enumerate() {
        if c.p.len() != dim {
            return Err(dim_err(i, "p", c.p.len()));
        }
        if c.n.len() != dim {
            return Err(dim_err(i, "n", c.n.len()));
        }
    }
    let criteria: Vec<w::Criterion> = g
        .criteria
        .clone()
        .unwrap_or_else(|| vec!["w1".into(), "wm".into()])
        .iter()
        .map(|s| s.parse::<w::Criterion>().map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let mut cones = vec![w::Cone::Exact];
    if let Some(n) = g.cone_edges {
        cones.push(w::Cone::linearised(n).map_err(|e| e.to_string())?);
    }
    let classic = g.torque_origin.is_some() || g.length_scale.is_some();
    if let Some(o) = &g.torque_origin
        && o.len() != dim
    {
        return Err(format!(
            "torque_origin has {} coordinates; expected {dim}",
            o.len()
        ));
    }
    let rows;
    let (metrics, r, r0, planar) = if dim == 3 {
        let mut cs = Vec::new();
        for (i, c) in g.contacts.iter().enumerate() {
            let model = match c.model.as_str() {
                "fpc" => w::ContactModel::Fpc,
                "pcwf" => w::ContactModel::Pcwf {
                    mu: c.needs(i, "mu")?,
                },
                "sfcl" => w::ContactModel::Sfcl {
                    mu: c.needs(i, "mu")?,
                    mu_s: c.needs(i, "mu_s")?,
                },
                "sfce" => w::ContactModel::Sfce {
                    mu: c.needs(i, "mu")?,
                    mu_s: c.needs(i, "mu_s")?,
                },
                m => {
                    return Err(graspq_core::GraspqError::unknown_name(
                        &format!("contacts[{i}].model"),
                        m,
                        &["fpc", "pcwf", "sfcl", "sfce"],
                    )
                    .to_string());
                }
            };
            let t = match &c.tangent {
                Some(t) if t.len() == 3 => Some(Vector3::from_column_slice(t)),
                Some(t) => {
                    return Err(format!(
                        "contacts[{i}].tangent has {} coordinates; expected 3",
                        t.len()
                    ));
                }
                None => None,
            };
            cs.push(
                w::SpatialContact::new_indexed(
                    i,
                    Vector3::from_column_slice(&c.p),
                    Vector3::from_column_slice(&c.n),
                    model,
                    t,
                )
                .map_err(|e| e.to_string())?,
            );
        }
        let frame = w::TorqueFrame::from_options(g.torque_origin.as_deref(), g.length_scale);
        let grasp = w::SpatialGrasp::new(cs, frame).map_err(|e| e.to_string())?;
        rows = distance_rows(&criteria, &cones, &base, |c, o| grasp.distance_with(c, o));
        (
            grasp.classic_metrics(),
            grasp.length_scale(),
            grasp.torque_origin().as_slice().to_vec(),
            false,
        )
    } else {
        let mut cs = Vec::new();
        for (i, c) in g.contacts.iter().enumerate() {
            let model = match c.model.as_str() {
                "fpc" => w::PlanarModel::Fpc,
                "pcwf" => w::PlanarModel::Pcwf {
                    mu: c.needs(i, "mu")?,
                },
                m => {
                    return Err(graspq_core::GraspqError::unknown_name(
                        &format!("contacts[{i}].model (planar)"),
                        m,
                        &["fpc", "pcwf"],
                    )
                    .to_string());
                }
            };
            cs.push(
                w::PlanarContact::new_indexed(
                    i,
                    Vector2::from_column_slice(&c.p),
                    Vector2::from_column_slice(&c.n),
                    model,
                )
                .map_err(|e| e.to_string())?,
            );
        }
        let frame = w::TorqueFrame::from_options(g.torque_origin.as_deref(), g.length_scale);
        let grasp = w::PlanarGrasp::new(cs, frame).map_err(|e| e.to_string())?;
        rows = distance_rows(&criteria, &cones, &base, |c, o| grasp.distance_with(c, o));
        (
            grasp.classic_metrics(),
            grasp.length_scale(),
            grasp.torque_origin().as_slice().to_vec(),
            true,
        )
    };
    if args.json {
        let out = serde_json::json!({
            "planar": planar,
            "form": if classic { "classic" } else { "invariant" },
            "length_scale": r,
            "torque_origin": r0,
            "tol": base.tol,
            "distances": rows,
            "min_singular_value": metrics.min_singular_value,
            "isotropy": metrics.isotropy,
            "ellipsoid_volume": metrics.ellipsoid_volume,
        });
        outln!(
            "{}",
            serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
        );
    } else {
        outln!(
            "grasp of {} {} contacts, {} form (length scale {r:.6}, torque origin {r0:?}), tol {:e}",
            g.contacts.len(),
            if planar { "planar" } else { "spatial" },
            if classic { "classic" } else { "invariant" },
            base.tol
        );
        outln!(
            "{:<10} {:<14} {:>14} {:>14} {:>14} {:>10}",
            "criterion",
            "cone",
            "d",
            "bound",
            "gap",
            "closure"
        );
        for r in &rows {
            outln!(
                "{:<10} {:<14} {:>14.8} {:>14.8} {:>14.3e} {:>10}",
                r.criterion,
                r.cone,
                r.d,
                r.bound,
                r.bound - r.d,
                if r.force_closure { "yes" } else { "no" }
            );
        }
        outln!(
            "smallest singular value {:.6}, isotropy {:.6}, ellipsoid volume {:.6e}",
            metrics.min_singular_value,
            metrics.isotropy,
            metrics.ellipsoid_volume
        );
    }
    Ok(())
}

/// The name of a cone in the tables and the JSON: `exact` or `linearised-{edges}`.
pub fn cone_name(cone: w::Cone) -> String {
    match cone {
        w::Cone::Exact => "exact".into(),
        w::Cone::Linearised { edges } => format!("linearised-{edges}"),
    }
}

/// One row per (criterion, cone): the distance computed by `distance` (planar or spatial grasp)
/// with the options `base` on that cone.
fn distance_rows<const D: usize>(
    criteria: &[w::Criterion],
    cones: &[w::Cone],
    base: &w::DistanceOptions,
    distance: impl Fn(w::Criterion, &w::DistanceOptions) -> w::Distance<D>,
) -> Vec<Row> {
    let mut rows = Vec::new();
    for &crit in criteria {
        for &cone in cones {
            let d = distance(crit, &w::DistanceOptions { cone, ..*base });
            rows.push(Row {
                criterion: match crit {
                    w::Criterion::W1 => "w1".into(),
                    w::Criterion::WM => "wm".into(),
                },
                cone: cone_name(cone),
                d: d.d,
                bound: d.bound,
                force_closure: d.force_closure,
                certified: d.certified,
                u: d.u.as_slice().to_vec(),
            });
        }
    }
    rows
}
