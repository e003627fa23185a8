//! The documents: every page with Rust blocks is a doctest, docs/design.md names only what
//! exists, and the drawings.
//!
//! One test binary per area (modules inside), so that the suite links a few binaries, not one
//! per file.
mod design_names;
mod drawings;
mod pages_are_doctests;
