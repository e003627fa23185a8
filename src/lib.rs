//! graspq: exact, frame-invariant quality measures for compliant grasps and fixtures.
//!
//! This is the facade crate: everything lives in [`graspq_core`] and is re-exported here, so the
//! integration tests in `tests/` and the benches in `benches/` exercise the public API exactly as a
//! user's `cargo add graspq` does.
pub use graspq_core::*;

// Every ```rust block of the README and of the docs pages that have them compiles and runs as
// a doctest of this crate (`cargo test --doc -p graspq`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;

#[cfg(doctest)]
#[doc = include_str!("../docs/stiffness.md")]
struct StiffnessDocDoctests;

#[cfg(doctest)]
#[doc = include_str!("../docs/wrench.md")]
struct WrenchDocDoctests;

#[cfg(doctest)]
#[doc = include_str!("../docs/task.md")]
struct TaskDocDoctests;

#[cfg(doctest)]
#[doc = include_str!("../docs/fixtures.md")]
struct FixturesDocDoctests;
