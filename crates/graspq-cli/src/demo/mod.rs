//! `graspq demo`: the embedded examples of both papers, each in its own file. Every section
//! prints a paper-vs-computed table and may write SVG pictures into the output folder.
use crate::error::Result;
use graspq_core::GraspqError;
use std::path::PathBuf;

pub mod lbr_example1;
pub mod lbr_fixtures;
pub mod zq_example1;
pub mod zq_hammer;

/// Arguments of `graspq demo`.
#[derive(clap::Args)]
pub struct Args {
    /// Folder for the SVG pictures (created if missing).
    #[arg(long, default_value = "graspq-demo")]
    pub out: PathBuf,
    /// Run only the sections whose name contains this text (e.g. `lbr_example1`).
    #[arg(long)]
    pub only: Option<String>,
}

/// Runs every demo section in order.
pub fn run(args: Args) -> Result<()> {
    std::fs::create_dir_all(&args.out).map_err(|e| GraspqError::io(&args.out, "create", &e))?;
    outln!("graspq demo — pictures go to {}/", args.out.display());
    let want = |name: &str| args.only.as_deref().is_none_or(|o| name.contains(o));
    if want("lbr_example1") {
        lbr_example1::run(&args.out)?;
    }
    if want("zq_example1") {
        zq_example1::run(&args.out)?;
    }
    if want("zq_hammer") {
        zq_hammer::run(&args.out)?;
    }
    if want("lbr_fixtures") {
        lbr_fixtures::run(&args.out)?;
    }
    Ok(())
}
