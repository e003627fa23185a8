//! The pictures of the demo and the subcommands are drawn by [`graspq_core::draw`]; this file
//! only re-exports what the CLI uses (documents are written by [`crate::error::write_text`]).
pub use graspq_core::draw::{Annotation, LinePlot, Marker, Series};
