//! `graspq mesh sample|score|search`: contacts on a mesh (OBJ or STL), scoring grasps given in
//! JSON, and grasp search on the surface. Progress bars go to stderr ([`crate::out`]);
//! `sample` streams its samples, so it takes any `--n`.
//!
//! `graspq mesh score FILE CONTACTS.json` reads
//!
//! ```json
//! { "contact": "pcwf", "mu": 0.5, "mu_s": 0.0, "kn": 1.0, "kt": 1.0,
//!   "contacts": [ { "point": [x, y, z], "normal": [nx, ny, nz] }, ... ] }
//! ```
//!
//! or, for many grasps of the same object, `"grasps": [[{...}, ...], ...]` instead of
//! `"contacts"`. Normals are unit inward normals; `contact` is `fpc`, `pcwf`, `sfcl` or `sfce`.
use crate::out::Progress;
use graspq_core::grasp_search as gs;
use graspq_core::mesh::Mesh;
use graspq_core::wrench::{self as w, ContactModel, SpatialContact};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;
use serde::Deserialize;
use serde_json::{Value, json};
use std::path::PathBuf;
use std::str::FromStr;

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
    },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ContactIn {
    point: [f64; 3],
    normal: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScoreIn {
    #[serde(default = "default_contact")]
    contact: String,
    #[serde(default = "default_mu")]
    mu: f64,
    #[serde(default)]
    mu_s: f64,
    #[serde(default = "one")]
    kn: f64,
    #[serde(default = "one")]
    kt: f64,
    contacts: Option<Vec<ContactIn>>,
    grasps: Option<Vec<Vec<ContactIn>>>,
}

fn default_contact() -> String {
    "pcwf".into()
}
fn default_mu() -> f64 {
    0.5
}
fn one() -> f64 {
    1.0
}

fn model(kind: &str, mu: f64, mu_s: f64) -> Result<ContactModel, String> {
    Ok(w::BatchContact::from_str(kind)
        .map_err(|e| e.to_string())?
        .spatial_model(mu, mu_s))
}

/// An error of grasp `g` of the JSON input, named as the file names it: `contacts[i]` for a
/// single grasp, `grasps[g][i]` for many.
fn grasp_error(single: bool, g: usize, e: graspq_core::GraspqError) -> String {
    if single {
        e.to_string()
    } else {
        e.in_grasp(g).to_string()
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
pub fn run(args: Args) -> Result<(), String> {
    match args.command {
        MeshCommand::Sample {
            file,
            n,
            seed,
            json,
        } => {
            let mesh = Mesh::load(&file).map_err(|e| e.to_string())?;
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
            let mesh = Mesh::load(&file).map_err(|e| e.to_string())?;
            let text = std::fs::read_to_string(&contacts)
                .map_err(|e| format!("cannot read {}: {e}", contacts.display()))?;
            let input: ScoreIn =
                serde_json::from_str(&text).map_err(|e| format!("{}: {e}", contacts.display()))?;
            let m = model(&input.contact, input.mu, input.mu_s)?;
            let single = input.contacts.is_some();
            let grasps: Vec<Vec<ContactIn>> = match (input.contacts, input.grasps) {
                (Some(c), None) => vec![c],
                (None, Some(g)) => g,
                _ => return Err("give exactly one of \"contacts\" and \"grasps\"".into()),
            };
            let grasps: Vec<Vec<SpatialContact>> = grasps
                .iter()
                .enumerate()
                .map(|(g, contacts)| {
                    contacts
                        .iter()
                        .enumerate()
                        .map(|(i, c)| {
                            SpatialContact::new_indexed(
                                i,
                                Vector3::from(c.point),
                                Vector3::from(c.normal),
                                m,
                                None,
                            )
                        })
                        .collect::<graspq_core::Result<Vec<_>>>()
                        .map_err(|e| grasp_error(single, g, e))
                })
                .collect::<Result<Vec<_>, String>>()?;
            let geo = gs::ObjectGeometry::of_mesh(&mesh);
            let opts = gs::ScoreOptions {
                springs: Some((input.kn, input.kt)),
                ..Default::default()
            };
            let pb = Progress::new(grasps.len() as u64, "scoring");
            let scores = gs::score_batch_checked(&geo, &grasps, &opts, &pb.control());
            pb.finish();
            let scores = scores.map_err(|e| match e {
                graspq_core::GraspqError::InGrasp { grasp, source } => {
                    grasp_error(single, grasp, *source)
                }
                e => e.to_string(),
            })?;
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
        } => {
            let mesh = Mesh::load(&file).map_err(|e| e.to_string())?;
            let m = model(&contact, mu, mu_s)?;
            let crit = match criterion.as_str() {
                "q" => gs::SearchCriterion::Stiffness {
                    kn: 1.0,
                    kt: 1.0,
                    object: gs::ObjectGeometry::of_mesh(&mesh),
                },
                c => gs::SearchCriterion::Distance {
                    criterion: w::Criterion::from_str(c).map_err(|e| e.to_string())?,
                    frame: w::TorqueFrame::Invariant,
                },
            };
            let opts = gs::SearchOptions {
                criterion: crit,
                starts: 1,
                seed,
                max_iter,
                ..Default::default()
            };
            // This command runs the starts itself (each from area samples): check the counts
            // the core would check for `starts` starts.
            gs::SearchOptions {
                starts,
                ..opts.clone()
            }
            .validate()
            .map_err(|e| format!("--{}", e.to_string().replace('_', "-")))?;
            graspq_core::limits::check_contacts(contacts).map_err(|e| format!("--{e}"))?;
            let models = vec![m; contacts];
            let pb = Progress::new(starts as u64, "search");
            let control = pb.control();
            control.begin(starts as u64);
            let trials: Vec<gs::SearchResult> = (0..starts as u64)
                .into_par_iter()
                .map(|s| {
                    control.check()?;
                    let init: Vec<Point3<f64>> = mesh
                        .sample_iter(seed.wrapping_add(s))
                        .take(contacts)
                        .map(|p| p.point)
                        .collect();
                    let r = gs::optimize_on_mesh(&mesh, &models, &init, &opts);
                    control.step()?;
                    r
                })
                .collect::<graspq_core::Result<Vec<_>>>()
                .map_err(|e| e.to_string())?;
            pb.finish();
            let best = trials
                .iter()
                .min_by(|a, b| a.best_trial().value.total_cmp(&b.best_trial().value))
                .ok_or("no starts")?;
            let value = best.best_trial().value;
            let name = if criterion == "q" { "-Q" } else { "d" };
            if json {
                let pts: Vec<Value> = best
                    .frames
                    .iter()
                    .map(|f| json!({"point": [f.r.x, f.r.y, f.r.z], "normal": [f.n.x, f.n.y, f.n.z]}))
                    .collect();
                let hist: Vec<Value> = trials
                    .iter()
                    .map(|t| json!({"start_value": t.best_trial().start_value, "value": t.best_trial().value, "evaluations": t.best_trial().evaluations}))
                    .collect();
                outln!(
                    "{}",
                    json!({"criterion": criterion, "value": value, "contacts": pts, "history": hist})
                );
            } else {
                outln!("best {name} = {value:.6} over {starts} starts ({criterion})");
                for f in &best.frames {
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
