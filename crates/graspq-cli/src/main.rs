//! `graspq`: the command-line face of graspq.
//!
//! Every subcommand is one file; this file only parses arguments and dispatches. Human-readable
//! tables by default, JSON with `--json`. Errors ([`error::CliError`]) print on one line and
//! exit with status 2; a closed output pipe exits quietly with status 0 ([`out`]). The JSON
//! inputs are the core's one schema ([`graspq_core::schema`]).
use clap::{Parser, Subcommand};
use std::io::Write;
use std::process::ExitCode;

#[macro_use]
mod out;
mod bench_cmd;
mod bench_symmetric;
mod demo;
mod error;
mod eval_cmd;
mod eval_measures;
mod fixture_cmd;
mod json_path;
mod mesh_cmd;
mod stiffness_cmd;
mod svg;

#[derive(Parser)]
#[command(
    name = "graspq",
    version,
    about = "Exact, frame-invariant grasp and fixture quality"
)]
struct Cli {
    /// No progress bars on stderr (they are shown only on a terminal, for work over a second).
    #[arg(long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the papers' examples: paper-vs-computed tables and SVG pictures.
    Demo(demo::Args),
    /// Evaluate the stiffness quality of a grasp described in JSON.
    Stiffness(stiffness_cmd::Args),
    /// Wrench-space distances d(0, W_c^1), d(0, W_c^M) of a grasp described in JSON (ZQ).
    Eval(eval_cmd::Args),
    /// Globally optimal three- or four-finger frictionless fixture of a polygon (LBR V).
    Fixture(fixture_cmd::Args),
    /// Meshes: sample contacts, score grasps (ZQ + stiffness Q), search grasps on the surface.
    Mesh(mesh_cmd::Args),
    /// Grasps per second of the ZQ distances on seeded random grasps.
    Bench(bench_cmd::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    out::set_quiet(cli.quiet);
    let result = match cli.command {
        Command::Demo(a) => demo::run(a),
        Command::Stiffness(a) => stiffness_cmd::run(a),
        Command::Eval(a) => eval_cmd::run(a),
        Command::Bench(a) => bench_cmd::run(a),
        Command::Fixture(a) => fixture_cmd::run(a),
        Command::Mesh(a) => mesh_cmd::run(a),
    };
    match result.and_then(|()| out::flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Whatever was written before the error still goes out; stderr errors are ignored.
            let _ = out::flush();
            let _ = writeln!(std::io::stderr(), "graspq: {e}");
            ExitCode::from(2)
        }
    }
}
