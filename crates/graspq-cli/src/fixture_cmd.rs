//! `graspq fixture FILE.json [--fingers 3|4] [--svg OUT.svg] [--json]`: the globally optimal
//! frictionless fixture of a polygon (LBR V).
//!
//! Input schema (README, section "Optimal fixtures"):
//! `{"vertices": [[x, y], …], "fingers": 3, "k": 1.0 | [k per edge], "f_total": 1.0,
//!   "finger_radius": 0.0}` — only `vertices` is required; `--fingers` overrides `fingers`.
use crate::out::Progress;
use graspq_core::fixture::{self as fx, Fixture};
use graspq_core::geometry::Polygon;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `graspq fixture`.
#[derive(clap::Args)]
pub struct Args {
    /// The polygon and options, as JSON.
    pub file: PathBuf,
    /// Number of fingers (3 or 4); default: the file's "fingers", else 3.
    #[arg(long)]
    pub fingers: Option<usize>,
    /// Write the picture of the optimal fixture here.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `k` in the input: one value or one per edge.
#[derive(Deserialize)]
#[serde(untagged)]
enum Stiffness {
    One(f64),
    PerEdge(Vec<f64>),
}

/// The input file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Input {
    vertices: Vec<[f64; 2]>,
    fingers: Option<usize>,
    k: Option<Stiffness>,
    f_total: Option<f64>,
    finger_radius: Option<f64>,
}

fn pt(p: &nalgebra::Point2<f64>) -> Value {
    json!([p.x, p.y])
}

/// The result as JSON (`--json`).
pub fn to_json(f: &Fixture) -> Value {
    let table: Vec<Value> = f
        .combinations
        .iter()
        .map(|c| {
            json!({
                "edges": c.edges,
                "status": c.status.as_str(),
                "q": c.q(),
                "sigma_min": c.sigma_min,
                "mu_eq": c.grasp.as_ref().map(|g| g.mu_eq),
                "q_upper": c.grasp.as_ref().map(|g| g.q_upper),
                "center": c.grasp.as_ref().map(|g| pt(&g.center)),
                "points": c.grasp.as_ref().map(|g| g.fingers.iter().map(|x| pt(&x.point)).collect::<Vec<_>>()),
            })
        })
        .collect();
    let g = f.grasp();
    json!({
        "fingers": f.fingers,
        "status": f.status(),
        "q": f.q(),
        "gap": f.gap,
        "sigma": g.map(|g| g.sigma.to_vec()),
        "mu": g.map(|g| g.mu),
        "mu_eq": g.map(|g| g.mu_eq),
        "rho_max": g.map(|g| g.rho_max),
        "limiting": g.map(|g| g.limiting.as_str()),
        "center": g.map(|g| pt(&g.center)),
        "farthest_vertex": g.map(|g| pt(&g.farthest_vertex)),
        "edges": g.map(|g| g.fingers.iter().map(|x| x.edge).collect::<Vec<_>>()),
        "points": g.map(|g| g.fingers.iter().map(|x| pt(&x.point)).collect::<Vec<_>>()),
        "preloads": g.map(|g| g.fingers.iter().map(|x| x.preload).collect::<Vec<_>>()),
        "table": table,
    })
}

/// Reads and solves a fixture file.
pub fn solve_file(path: &std::path::Path, fingers: Option<usize>) -> Result<Fixture, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let input: Input = serde_json::from_str(&text)
        .map_err(|e| format!("{}: invalid fixture JSON: {e}", path.display()))?;
    let count = fx::FingerCount::from_count(fingers.or(input.fingers).unwrap_or(3))
        .map_err(|e| e.to_string())?;
    // Before the polygon's O(n²) simplicity check.
    graspq_core::limits::check_fixture("vertices", count.get(), input.vertices.len())
        .map_err(|e| e.to_string())?;
    let polygon = Polygon::from_rows(&input.vertices).map_err(|e| e.to_string())?;
    let defaults = fx::FixtureOptions::new(count);
    let options = fx::FixtureOptions {
        stiffness: match input.k {
            None => defaults.stiffness.clone(),
            Some(Stiffness::One(k)) => vec![k],
            Some(Stiffness::PerEdge(k)) => k,
        },
        f_total: input.f_total.unwrap_or(defaults.f_total),
        finger_radius: input.finger_radius.unwrap_or(defaults.finger_radius),
        ..defaults
    };
    let pb = Progress::new(0, "edge combinations");
    let options = fx::FixtureOptions {
        control: pb.control(),
        ..options
    };
    let r = fx::optimal_fixture(&polygon, &options).map_err(|e| e.to_string());
    pb.finish();
    r
}

fn print_table(f: &Fixture) -> Result<(), String> {
    outln!("optimal {}-finger fixture: {}", f.fingers, f.status());
    if let Some(g) = f.grasp() {
        outln!(
            "  Q = {:.6}  (σ = {:.6}, {:.6};  μ = {:.6};  μ_eq = {:.6};  limited by {})",
            g.q,
            g.sigma[0],
            g.sigma[1],
            g.mu,
            g.mu_eq,
            g.limiting.as_str()
        );
        outln!(
            "  centre ({:.6}, {:.6}), ρ_max = {:.6} to vertex ({:.6}, {:.6}); certified relative gap {:.1e}",
            g.center.x,
            g.center.y,
            g.rho_max,
            g.farthest_vertex.x,
            g.farthest_vertex.y,
            f.gap
        );
        for (i, x) in g.fingers.iter().enumerate() {
            outln!(
                "  finger {i}: edge {:>3} at ({:.6}, {:.6}), preload {:.6}",
                x.edge,
                x.point.x,
                x.point.y,
                x.preload
            );
        }
    }
    outln!(
        "  {:<18} {:<22} {:>10} {:>10} {:>10}",
        "edges",
        "status",
        "σ_min",
        "μ_eq",
        "Q"
    );
    for c in &f.combinations {
        let mu_eq = c
            .grasp
            .as_ref()
            .map_or("-".to_string(), |g| format!("{:.6}", g.mu_eq));
        outln!(
            "  {:<18} {:<22} {:>10.6} {:>10} {:>10.6}",
            format!("{:?}", c.edges),
            c.status.as_str(),
            c.sigma_min,
            mu_eq,
            c.q()
        );
    }
    Ok(())
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<(), String> {
    let f = solve_file(&args.file, args.fingers)?;
    if let Some(path) = &args.svg {
        let title = args
            .file
            .file_name()
            .map_or("fixture".into(), |n| n.to_string_lossy().into_owned());
        std::fs::write(path, fx::fixture_svg(&f, &title))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if args.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&to_json(&f)).expect("JSON values serialise")
        );
    } else {
        print_table(&f)?;
    }
    Ok(())
}
