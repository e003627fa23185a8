//! `graspq fixture FILE.json [--fingers 3|4] [--svg OUT.svg] [--json]`: the globally optimal
//! frictionless fixture of a polygon (LBR V). The input is a [`FixtureDoc`] of the core's one
//! schema ([`graspq_core::schema`]): `{"vertices": [[x, y], …], "fingers": 3, "k": 1.0 | [k per
//! edge], "f_total": 1.0, "finger_radius": 0.0}` — only `vertices` is required; `--fingers`
//! overrides `fingers`.
use crate::error::{Context, Result, read_json, write_text};
use crate::out::Progress;
use graspq_core::fixture::{self as fx, Fixture};
use graspq_core::schema::FixtureDoc;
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
        "sigma": g.map(|g| g.sigma.as_slice().to_vec()),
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
pub fn solve_file(path: &std::path::Path, fingers: Option<usize>) -> Result<Fixture> {
    let doc: FixtureDoc = read_json(path)?;
    let (polygon, options) = doc.problem(fingers).context(path.display())?;
    let pb = Progress::new(0, "edge combinations");
    let options = fx::FixtureOptions {
        control: pb.control(),
        ..options
    };
    let r = fx::optimal_fixture(&polygon, &options).context(path.display());
    pb.finish();
    r
}

fn print_table(f: &Fixture) -> Result<()> {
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
pub fn run(args: Args) -> Result<()> {
    let f = solve_file(&args.file, args.fingers)?;
    if let Some(path) = &args.svg {
        let title = args
            .file
            .file_name()
            .map_or("fixture".into(), |n| n.to_string_lossy().into_owned());
        write_text(path, &fx::fixture_svg(&f, &title))?;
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
