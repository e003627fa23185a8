//! The load measures of `graspq eval`: a ray and the least contact forces for one wrench
//! (`--wrench`), the scale of a task wrench set (`--task`), in the user's units with torques about
//! `--about` (graspq_core::wrench::forces, task_scale).
use crate::error::{Context, Result, parse_json, read_json};
use graspq_core::wrench as w;
use nalgebra::{DMatrix, SVector};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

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
    /// λ·S inside the grasp's wrench set, per criterion. A file, or the JSON text itself (an
    /// argument starting with `{` or `[`).
    #[arg(long)]
    pub task: Option<PathBuf>,
    /// μ*: the least friction coefficient at which the grasp is force closure (every frictional
    /// contact at μ*, μ_s kept), with its certified interval.
    #[arg(long)]
    pub min_friction: bool,
    /// Robust quality: d over seeded perturbed copies of the grasp (each point moved by
    /// N(0, σ_p²) per coordinate, each normal tilted by σ_n, one μ + N(0, σ_μ²) per sample):
    /// probability of force closure with its 95 % Wilson interval, mean, std, quantiles.
    #[arg(long)]
    pub robust: bool,
    /// Samples of --robust.
    #[arg(long, default_value_t = 100)]
    pub samples: usize,
    /// Seed of --robust (the same seed gives the same samples whatever the thread count).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// σ_p of --robust, in the contacts' length unit.
    #[arg(long, default_value_t = 0.0)]
    pub position_sigma: f64,
    /// σ_n of --robust (radians, to first order).
    #[arg(long, default_value_t = 0.0)]
    pub normal_sigma: f64,
    /// σ_μ of --robust.
    #[arg(long, default_value_t = 0.0)]
    pub mu_sigma: f64,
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
    /// `μ*` and its interval.
    fn min_friction_of(&self) -> w::MinFriction;
    /// Robust quality of one criterion.
    fn robust_of(
        &self,
        c: w::Criterion,
        o: &w::DistanceOptions,
        noise: &w::Noise,
    ) -> graspq_core::Result<w::RobustQuality>;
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
    // `$robust`: the grasp type's robust quality without an object, on all cores (a spatial
    // grasp takes an object, a planar one does not)
    ($ty:ty, $d:literal, $n:literal, |$g:ident, $c:ident, $o:ident, $noise:ident| $robust:expr) => {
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
            fn min_friction_of(&self) -> w::MinFriction {
                self.min_friction()
            }
            fn robust_of(
                &self,
                $c: w::Criterion,
                $o: &w::DistanceOptions,
                $noise: &w::Noise,
            ) -> graspq_core::Result<w::RobustQuality> {
                let $g = self;
                $robust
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
load_grasp!(w::SpatialGrasp, 6, 3, |g, c, o, noise| g.robust_quality(
    c,
    o,
    noise,
    None,
    None,
    &Default::default()
));
load_grasp!(w::PlanarGrasp, 3, 2, |g, c, o, noise| g.robust_quality(
    c,
    o,
    noise,
    None,
    &Default::default()
));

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
        // Inline JSON is told from a path by its first character, so that `{bad json` is
        // reported as JSON, not as a missing file.
        let inline = path
            .to_str()
            .filter(|s| s.trim_start().starts_with(['{', '[']));
        let doc: TaskDoc = match inline {
            Some(text) => parse_json(Path::new("--task"), text)?,
            None => read_json(path)?,
        };
        let origin = if inline.is_some() {
            "--task".to_string()
        } else {
            path.display().to_string()
        };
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
    if args.min_friction {
        let f = g.min_friction_of();
        rep.lines.push(format!(
            "least friction for force closure: mu* = {} in [{}, {}]{}",
            f.mu,
            f.lower,
            f.upper,
            if f.certified {
                ""
            } else {
                " (interval wider than 1e-9 relative)"
            }
        ));
        let num = |x: f64| {
            if x.is_finite() {
                Value::from(x)
            } else {
                Value::from("inf")
            }
        };
        rep.json.push((
            "min_friction",
            json!({"mu": num(f.mu), "lower": num(f.lower), "upper": num(f.upper),
                   "certified": f.certified}),
        ));
    }
    if args.robust {
        let noise = w::Noise {
            position_sigma: args.position_sigma,
            normal_sigma: args.normal_sigma,
            mu_sigma: args.mu_sigma,
            samples: args.samples,
            seed: args.seed,
        };
        noise.validate().flags()?;
        let mut rows = Vec::new();
        for &c in criteria {
            let r = g.robust_of(c, opts, &noise).flags()?;
            rep.lines.push(format!(
                "robust quality, {c}: P(force closure) = {:.4} [{:.4}, {:.4}], d mean {:.6} std {:.6}, median {:.6} ({} samples)",
                r.p_force_closure, r.p_interval.0, r.p_interval.1, r.mean, r.std, r.quantiles[2], r.samples
            ));
            rows.push(
                json!({"criterion": c.to_string(), "p_force_closure": r.p_force_closure,
                             "p_interval": [r.p_interval.0, r.p_interval.1], "mean": r.mean,
                             "std": r.std, "quantiles": r.quantiles, "samples": r.samples}),
            );
        }
        rep.json.push(("robust", Value::from(rows)));
    }
    Ok(rep)
}
