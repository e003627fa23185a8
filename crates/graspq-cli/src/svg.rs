//! The pictures of the demo and the subcommands are drawn by [`graspq_core::draw`]; this file
//! only re-exports what the CLI uses and writes documents to files.
pub use graspq_core::draw::{Annotation, LinePlot, Marker, Series};
use std::path::Path;

/// Writes an SVG (or PLY) document to `path`, with the path in the error.
pub fn write(path: &Path, document: &str) -> Result<(), String> {
    std::fs::write(path, document).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
