//! `graspq eval FILE.json [--json] [--tol X]`: the wrench-space distances of ZQ (eqs. 36–37)
//! and the classic grasp-matrix metrics of one grasp described in JSON: a [`GraspDoc`] of the
//! core's one schema ([`graspq_core::schema`]).
use crate::error::{Context, Result, read_json};
use crate::eval_measures::measures;
use graspq_core::schema::{AnyGrasp, GraspDoc};
use graspq_core::wrench as w;
use std::path::PathBuf;

/// Arguments of `graspq eval`.
#[derive(clap::Args)]
pub struct Args {
    /// The grasp, as JSON (the core's schema; example in examples/grasp_cuboid.json).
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
    /// Load measures: rays, contact forces, task wrench sets.
    #[command(flatten)]
    pub loads: crate::eval_measures::LoadArgs,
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

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    let base = w::DistanceOptions {
        tol: args.tol,
        ..Default::default()
    };
    base.validate().flag("--tol")?;
    let doc: GraspDoc = read_json(&args.file)?;
    let origin = args.file.display();
    let criteria = doc.criteria().context(&origin)?;
    let cones = doc.cones().context(&origin)?;
    let classic = doc.is_classic();
    let (rows, metrics, r, r0, planar, loads) = match doc.grasp().context(&origin)? {
        AnyGrasp::Spatial(g) => (
            distance_rows(&criteria, &cones, &base, |c, o| g.distance_with(c, o)),
            g.classic_metrics(),
            g.length_scale(),
            g.torque_origin().as_slice().to_vec(),
            false,
            measures(&g, &args.loads, &criteria, &base)?,
        ),
        AnyGrasp::Planar(g) => (
            distance_rows(&criteria, &cones, &base, |c, o| g.distance_with(c, o)),
            g.classic_metrics(),
            g.length_scale(),
            g.torque_origin().as_slice().to_vec(),
            true,
            measures(&g, &args.loads, &criteria, &base)?,
        ),
    };
    if args.json {
        let mut out = serde_json::json!({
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
        for (k, v) in loads.json {
            out[k] = v;
        }
        outln!(
            "{}",
            serde_json::to_string_pretty(&out).expect("JSON values serialise")
        );
    } else {
        outln!(
            "grasp of {} {} contacts, {} form (length scale {r:.6}, torque origin {r0:?}), tol {:e}",
            doc.contacts.len(),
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
        for line in &loads.lines {
            outln!("{line}");
        }
    }
    Ok(())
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
                criterion: crit.to_string(),
                cone: cone.to_string(),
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
