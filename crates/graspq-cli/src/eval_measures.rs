//! The load measures of `graspq eval`: a ray and the least contact forces for one wrench
//! (`--wrench`), the scale of a task wrench set (`--task`), in the user's units with torques about
//! `--about` (graspq_core::wrench::forces, task_scale).
use crate::error::{Context, Result, read_json};
use graspq_core::wrench as w;
use nalgebra::{DMatrix, SVector};
use serde_json::{Value, json};
use std::path::PathBuf;

/// The flags of the load measures.
#[derive(clap::Args)]
pub struct LoadArgs {
    /// A wrench (F then T, comma separated: 6 numbers, or f_x,f_y,τ planar): shoot a ray along
    /// it (the largest t with t·W produced by admissible contact forces, per criterion) and
    /// balance it as an external load with the least contact forces.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub wrench: Option<Vec<f64>>,
    /// What the least contact forces minimise: `sum` (Σ f_n) or `max` (the largest f_n).
    #[arg(long, default_value = "sum")]
    pub objective: String,
    /// The point the torques of --wrench and --task are taken about (default the origin).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub about: Option<Vec<f64>>,
    /// A task wrench set as JSON: `{"ellipsoid": T}` (rows of the 6 × k matrix T, S = {T v :
    /// |v| ≤ 1}) or `{"wrenches": [[...], ...]}` (S = their convex hull): the largest λ with
    /// λ·S inside the grasp's wrench set, per criterion.
    #[arg(long)]
    pub task: Option<PathBuf>,
}

/// A task file (`--task`).
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TaskDoc {
    #[serde(default)]
    ellipsoid: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    wrenches: Option<Vec<Vec<f64>>>,
}

/// The measures of one grasp: JSON values keyed by name, and the table's lines.
pub struct Report {
    /// `(key, value)` pairs for the JSON output.
    pub json: Vec<(&'static str, Value)>,
    /// Lines of the table output.
    pub lines: Vec<String>,
}

/// `v` as a fixed-size array of `D`, or an error naming `flag`.
fn fixed<const D: usize>(flag: &str, v: &[f64]) -> Result<[f64; D]> {
    <[f64; D]>::try_from(v).map_err(|_| {
        format!(
            "{flag} needs {D} comma-separated numbers for this grasp, got {}",
            v.len()
        )
        .into()
    })
}

/// The grasp the measures need: its dimension's vectors, rays, forces and task scales.
pub trait LoadGrasp<const D: usize, const N: usize> {
    /// `t(w)` of one criterion.
    fn ray_of(
        &self,
        w: &[f64; D],
        about: Option<SVector<f64, N>>,
        c: w::Criterion,
    ) -> graspq_core::Result<(f64, f64, bool)>;
    /// The least forces balancing `w`, each force as a list.
    fn balance_of(
        &self,
        w: &[f64; D],
        about: Option<SVector<f64, N>>,
        o: w::ForceObjective,
    ) -> graspq_core::Result<w::ContactForces<Vec<f64>>>;
    /// The scale of an ellipsoid.
    fn ellipsoid_of(
        &self,
        t: &DMatrix<f64>,
        about: Option<SVector<f64, N>>,
        c: w::Criterion,
        o: &w::DistanceOptions,
    ) -> graspq_core::Result<w::TaskScale<D>>;
    /// The scale of a polytope.
    fn polytope_of(
        &self,
        ws: &[[f64; D]],
        about: Option<SVector<f64, N>>,
        c: w::Criterion,
        o: &w::DistanceOptions,
    ) -> graspq_core::Result<w::TaskScale<D>>;
}

macro_rules! load_grasp {
    ($ty:ty, $d:literal, $n:literal) => {
        impl LoadGrasp<$d, $n> for $ty {
            fn ray_of(
                &self,
                w: &[f64; $d],
                about: Option<SVector<f64, $n>>,
                c: w::Criterion,
            ) -> graspq_core::Result<(f64, f64, bool)> {
                let r = self.ray(w, about, c)?;
                Ok((r.t, r.gap, r.solved))
            }
            fn balance_of(
                &self,
                w: &[f64; $d],
                about: Option<SVector<f64, $n>>,
                o: w::ForceObjective,
            ) -> graspq_core::Result<w::ContactForces<Vec<f64>>> {
                let r = self.contact_forces(w, about, o)?;
                Ok(w::ContactForces {
                    forces: r.forces.iter().map(|f| f.as_slice().to_vec()).collect(),
                    feasible: r.feasible,
                    value: r.value,
                    spins: r.spins,
                    gap: r.gap,
                    solved: r.solved,
                })
            }
            fn ellipsoid_of(
                &self,
                t: &DMatrix<f64>,
                about: Option<SVector<f64, $n>>,
                c: w::Criterion,
                o: &w::DistanceOptions,
            ) -> graspq_core::Result<w::TaskScale<$d>> {
                self.task_scale_ellipsoid(t, about, c, o)
            }
            fn polytope_of(
                &self,
                ws: &[[f64; $d]],
                about: Option<SVector<f64, $n>>,
                c: w::Criterion,
                o: &w::DistanceOptions,
            ) -> graspq_core::Result<w::TaskScale<$d>> {
                self.task_scale_wrenches(ws, about, c, o)
            }
        }
    };
}
load_grasp!(w::SpatialGrasp, 6, 3);
load_grasp!(w::PlanarGrasp, 3, 2);

/// The load measures `args` ask for, on `g` with `criteria`.
pub fn measures<const D: usize, const N: usize>(
    g: &impl LoadGrasp<D, N>,
    args: &LoadArgs,
    criteria: &[w::Criterion],
    opts: &w::DistanceOptions,
) -> Result<Report> {
    let mut rep = Report {
        json: Vec::new(),
        lines: Vec::new(),
    };
    let about = match &args.about {
        Some(a) => Some(SVector::<f64, N>::from(fixed::<N>("--about", a)?)),
        None => None,
    };
    if let Some(wr) = &args.wrench {
        let wv = fixed::<D>("--wrench", wr)?;
        let objective: w::ForceObjective = args.objective.parse().flag("--objective")?;
        let mut rays = Vec::new();
        for &c in criteria {
            let (t, gap, solved) = g.ray_of(&wv, about, c).flag("--wrench")?;
            rep.lines.push(format!(
                "ray along the wrench, {c}: t = {t:.8} (gap {gap:.1e}{})",
                if solved { "" } else { ", solver stopped early" }
            ));
            rays.push(json!({"criterion": c.to_string(), "t": t, "gap": gap, "solved": solved}));
        }
        let w::ContactForces {
            feasible,
            value,
            gap,
            forces,
            spins,
            ..
        } = g.balance_of(&wv, about, objective).flag("--wrench")?;
        rep.lines.push(if feasible {
            format!("least contact forces holding the wrench: {objective} of f_n = {value:.8} (gap {gap:.1e})")
        } else {
            "least contact forces holding the wrench: none (the grasp cannot hold it)".into()
        });
        rep.json.push(("rays", Value::from(rays)));
        rep.json.push((
            "contact_forces",
            json!({"objective": objective.to_string(), "feasible": feasible,
                   "value": if feasible { Value::from(value) } else { Value::Null },
                   "gap": gap, "forces": forces, "spins": spins}),
        ));
    }
    if let Some(path) = &args.task {
        let doc: TaskDoc = read_json(path)?;
        let origin = path.display();
        let mut rows = Vec::new();
        for &c in criteria {
            let s = match (&doc.ellipsoid, &doc.wrenches) {
                (Some(t), None) => {
                    let k = t.first().map_or(0, Vec::len);
                    if t.iter().any(|r| r.len() != k) {
                        return Err(format!(
                            "{origin}: the rows of \"ellipsoid\" differ in length"
                        )
                        .into());
                    }
                    let flat: Vec<f64> = t.iter().flatten().copied().collect();
                    let m = DMatrix::from_row_slice(t.len(), k, &flat);
                    g.ellipsoid_of(&m, about, c, opts).context(&origin)?
                }
                (None, Some(ws)) => {
                    let ws: Vec<[f64; D]> = ws
                        .iter()
                        .enumerate()
                        .map(|(i, r)| fixed::<D>(&format!("{origin}: wrenches[{i}]"), r))
                        .collect::<Result<_>>()?;
                    g.polytope_of(&ws, about, c, opts).context(&origin)?
                }
                _ => {
                    return Err(format!(
                        "{origin}: give exactly one of \"ellipsoid\" or \"wrenches\""
                    )
                    .into());
                }
            };
            let worst = match s.worst {
                w::TaskWorst::Direction(v) => json!({"direction": v.as_slice()}),
                w::TaskWorst::Wrench(i) => json!({"wrench": i}),
            };
            rep.lines.push(format!(
                "task scale, {c}: λ = {:.8} (certified bound {:.8}{})",
                s.scale,
                s.bound,
                if s.certified { "" } else { ", not certified" }
            ));
            rows.push(
                json!({"criterion": c.to_string(), "scale": s.scale, "bound": s.bound,
                             "certified": s.certified, "worst": worst}),
            );
        }
        rep.json.push(("task", Value::from(rows)));
    }
    Ok(rep)
}
