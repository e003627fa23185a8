//! `graspq mesh sample|score|search`: contacts on a mesh (OBJ or STL), scoring grasps given in
//! JSON, and grasp search on the surface. Progress bars go to stderr ([`crate::out`]);
//! `sample` streams its samples, so it takes any `--n`.
//!
//! `graspq mesh score FILE CONTACTS.json` reads a [`ScoreDoc`] (the one schema of
//! [`graspq_core::schema`]): `{"contacts": [{"point": [x, y, z], "normal": [nx, ny, nz]}, ...]}`
//! for one grasp, `{"grasps": [[...], ...]}` for many, with the contacts' `model`, `mu`, `mu_s`
//! and the springs `kn`, `kt` per contact or at the top level.
//!
//! `graspq mesh search` is the core's multi-start search ([`gs::optimize_on_mesh`]) with every
//! start sampled: the same starts as Python's `optimize_grasp(mesh, kinds, None, starts=…,
//! seed=…)`. `--svg PATH` draws the best grasp in three views and `--ply PATH` writes it as a
//! 3-D scene ([`graspq_core::draw`]).
use crate::error::{Context, Result, read_json, write_text};
use crate::out::Progress;
use graspq_core::draw;
use graspq_core::grasp_search as gs;
use graspq_core::mesh::Mesh;
use graspq_core::schema::ScoreDoc;
use graspq_core::wrench::ContactKind;
use serde_json::{Value, json};
use std::path::PathBuf;

/// Arguments of `graspq mesh`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: MeshCommand,
}

#[derive(clap::Subcommand)]
enum MeshCommand {
    /// Area-weighted contact samples with inward normals.
    Sample {
        /// The mesh (.obj or .stl).
        file: PathBuf,
        /// Number of contacts.
        #[arg(long, default_value_t = 10)]
        n: usize,
        /// Seed (same seed, same contacts).
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Score the grasp(s) of a JSON file on the mesh: ZQ distances (invariant and GraspIt!
    /// frames) and LBR's stiffness Q.
    Score {
        /// The mesh (.obj or .stl).
        file: PathBuf,
        /// The contacts (schema in the module docs / README).
        contacts: PathBuf,
        /// Print JSON.
        #[arg(long)]
        json: bool,
    },
    /// Search contact positions on the surface that minimise d(0, W_c^1) (or W_c^M, or
    /// maximise Q).
    Search {
        /// The mesh (.obj or .stl).
        file: PathBuf,
        /// Number of contacts.
        #[arg(long, default_value_t = 4)]
        contacts: usize,
        /// Contact model: fpc, pcwf, sfcl, sfce.
        #[arg(long, default_value = "pcwf")]
        contact: String,
        /// Friction coefficient.
        #[arg(long, default_value_t = 0.5)]
        mu: f64,
        /// Torsional friction (a length), soft fingers.
        #[arg(long, default_value_t = 0.0)]
        mu_s: f64,
        /// w1, wm or q.
        #[arg(long, default_value = "w1")]
        criterion: String,
        /// Number of random starts.
        #[arg(long, default_value_t = 16)]
        starts: usize,
        /// Steps per start.
        #[arg(long, default_value_t = 40)]
        max_iter: usize,
        /// Seed.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Print JSON.
        #[arg(long)]
        json: bool,
        /// Draw the best grasp: the mesh's outline with the contacts, their normals and friction
        /// cones in front, top and side views, as an SVG file.
        #[arg(long)]
        svg: Option<PathBuf>,
        /// Write the best grasp as a PLY scene (the mesh, a marker and a cone per contact) that
        /// any 3-D viewer opens.
        #[arg(long)]
        ply: Option<PathBuf>,
    },
}

/// An error of grasp `g` of the JSON input, named as the file names it: `contacts[i]` for a
/// single grasp, `grasps[g][i]` for many ([`graspq_core::GraspqError::InGrasp`]).
fn single_grasp(single: bool, e: graspq_core::GraspqError) -> graspq_core::GraspqError {
    match e {
        graspq_core::GraspqError::InGrasp { source, .. } if single => *source,
        e => e,
    }
}

fn score_json(s: &gs::GraspScore) -> Value {
    let inv = s.invariant.as_ref();
    let gi = s.graspit.as_ref();
    json!({
        "w1": inv.map(|p| p.w1.d), "wm": inv.map(|p| p.wm.d),
        "force_closure": inv.map(|p| p.w1.force_closure),
        "w1_graspit": gi.map(|p| p.w1.d), "wm_graspit": gi.map(|p| p.wm.d),
        "q": s.q(),
    })
}

/// Runs `graspq mesh ...`.
pub fn run(args: Args) -> Result<()> {
    match args.command {
        MeshCommand::Sample {
            file,
            n,
            seed,
            json,
        } => {
            let mesh = Mesh::load(&file)?;
            // Streamed: any count, nothing held in memory, and `| head` stops it early.
            let pb = Progress::new(n as u64, "sampling");
            let samples = mesh.sample_iter(seed).take(n);
            if json {
                outln!("{{\"contacts\": [");
                for (k, p) in samples.enumerate() {
                    let sep = if k + 1 < n { "," } else { "" };
                    outln!(
                        "{}{sep}",
                        json!({"point": [p.point.x, p.point.y, p.point.z], "normal": [p.normal.x, p.normal.y, p.normal.z]})
                    );
                    pb.inc();
                }
                outln!("]}}");
            } else {
                outln!(
                    "{:>12} {:>12} {:>12}   {:>9} {:>9} {:>9}",
                    "x",
                    "y",
                    "z",
                    "nx",
                    "ny",
                    "nz"
                );
                for p in samples {
                    outln!(
                        "{:>12.6} {:>12.6} {:>12.6}   {:>9.6} {:>9.6} {:>9.6}",
                        p.point.x,
                        p.point.y,
                        p.point.z,
                        p.normal.x,
                        p.normal.y,
                        p.normal.z
                    );
                    pb.inc();
                }
            }
            pb.finish();
            Ok(())
        }
        MeshCommand::Score {
            file,
            contacts,
            json,
        } => {
            let mesh = Mesh::load(&file)?;
            let doc: ScoreDoc = read_json(&contacts)?;
            let origin = contacts.display();
            let grasps = doc.grasps().context(&origin)?;
            let geo = gs::ObjectGeometry::of_mesh(&mesh);
            let opts = gs::ScoreOptions {
                springs: Some(doc.springs().context(&origin)?),
                ..Default::default()
            };
            let pb = Progress::new(grasps.len() as u64, "scoring");
            let scores = gs::score_batch_checked(&geo, &grasps, &opts, &pb.control());
            pb.finish();
            let scores = scores
                .map_err(|e| single_grasp(doc.is_single(), e))
                .context(&origin)?;
            if json {
                let v: Vec<Value> = scores.iter().map(score_json).collect();
                outln!("{}", json!({ "scores": v }));
            } else {
                outln!(
                    "{:>6} {:>12} {:>12} {:>12} {:>12} {:>12}  closure",
                    "grasp",
                    "d(W1)",
                    "d(WM)",
                    "W1 GraspIt",
                    "WM GraspIt",
                    "Q"
                );
                for (i, s) in scores.iter().enumerate() {
                    let (a, b) = s
                        .invariant
                        .map_or((f64::NAN, f64::NAN), |p| (p.w1.d, p.wm.d));
                    let (c, d) = s.graspit.map_or((f64::NAN, f64::NAN), |p| (p.w1.d, p.wm.d));
                    let fc = s.invariant.is_some_and(|p| p.w1.force_closure);
                    outln!(
                        "{i:>6} {a:>12.6} {b:>12.6} {c:>12.6} {d:>12.6} {:>12.6}  {}",
                        s.q(),
                        if fc { "yes" } else { "no" }
                    );
                }
            }
            Ok(())
        }
        MeshCommand::Search {
            file,
            contacts,
            contact,
            mu,
            mu_s,
            criterion,
            starts,
            max_iter,
            seed,
            json,
            svg,
            ply,
        } => {
            let mesh = Mesh::load(&file)?;
            let kind: ContactKind = contact.parse().flags()?;
            let measure: gs::Measure = criterion.parse().flags()?;
            let crit = measure.criterion(1.0, 1.0, || Ok(gs::ObjectGeometry::of_mesh(&mesh)))?;
            graspq_core::limits::check_contacts(contacts).flags()?;
            let pb = Progress::new(starts as u64, "search");
            let opts = gs::SearchOptions {
                criterion: crit,
                starts,
                seed,
                max_iter,
                control: pb.control(),
                ..Default::default()
            };
            opts.validate().flags()?;
            let models = vec![kind.spatial_model(mu, mu_s); contacts];
            let result = gs::optimize_on_mesh(&mesh, &models, None, &opts);
            pb.finish();
            let result = result?;
            let best = result.best_trial();
            let value = best.value;
            let name = match measure {
                gs::Measure::Stiffness => "-Q",
                gs::Measure::Distance(_) => "d",
            };
            if svg.is_some() || ply.is_some() {
                let label = file.display().to_string();
                let bodies = [draw::Body {
                    mesh: &mesh,
                    label: &label,
                }];
                let drawn = draw::DrawContact::from_frames(&result.frames, &models)?;
                if let Some(path) = &svg {
                    let opts = draw::ViewOptions {
                        title: format!("{} {kind} contacts on {label}", models.len()),
                        subtitle: format!(
                            "best {name} = {value:.6} over {starts} starts ({measure})"
                        ),
                        ..Default::default()
                    };
                    write_text(path, &draw::views_svg(&bodies, &drawn, &opts)?)?;
                }
                if let Some(path) = &ply {
                    write_text(path, &draw::ply(&bodies, &drawn, &Default::default())?)?;
                }
            }
            if json {
                let pts: Vec<Value> = result
                    .frames
                    .iter()
                    .map(|f| json!({"point": [f.r.x, f.r.y, f.r.z], "normal": [f.n.x, f.n.y, f.n.z]}))
                    .collect();
                let hist: Vec<Value> = result
                    .history
                    .iter()
                    .map(|t| json!({"start_value": t.start_value, "value": t.value, "evaluations": t.evaluations, "iterations": t.iterations}))
                    .collect();
                outln!(
                    "{}",
                    json!({"criterion": measure.name(), "value": value, "best": result.best, "contacts": pts, "history": hist})
                );
            } else {
                outln!("best {name} = {value:.6} over {starts} starts ({measure})");
                for f in &result.frames {
                    outln!(
                        "  point ({:>10.4}, {:>10.4}, {:>10.4})  normal ({:>7.4}, {:>7.4}, {:>7.4})",
                        f.r.x,
                        f.r.y,
                        f.r.z,
                        f.n.x,
                        f.n.y,
                        f.n.z
                    );
                }
            }
            Ok(())
        }
    }
}
