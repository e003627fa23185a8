//! Meshes: loading, scoring, and the ZQ hammer search.
//!
//! One test binary per area (modules inside), so that the suite links a few binaries, not one
//! per file.
mod hammer;
mod hammer_readings;
mod objects;
mod scoring;
