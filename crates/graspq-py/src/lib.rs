//! Python bindings of graspq: `import graspq as gq`.
//!
//! Thin by design: argument conversion (numpy row-major ↔ nalgebra column-major, explicitly),
//! error mapping ([`errors`]) and GIL release around batch calls. No mathematics lives here.
// pyo3's `multiple-pymethods` registers each #[pymethods] block through the `inventory` crate,
// whose macro tests `cfg(target_os = "qnx")`, a value this toolchain does not know.
#![allow(unexpected_cfgs)]
use pyo3::prelude::*;

mod batch_arrays;
mod convert;
mod distance_batch;
mod errors;
mod fixture;
mod forces;
mod friction;
mod mesh;
mod pickle;
mod primitive;
mod run;
mod score;
mod search;
mod stiffness;
mod task;
mod wrench;

/// The native module `graspq._graspq`, re-exported by `graspq/__init__.py`.
#[pymodule]
fn _graspq(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    distance_batch::register(m)?;
    fixture::register(m)?;
    forces::register(m)?;
    friction::register(m)?;
    mesh::register(m)?;
    pickle::register(m)?;
    primitive::register(m)?;
    score::register(m)?;
    search::register(m)?;
    stiffness::register(m)?;
    task::register(m)?;
    wrench::register(m)?;
    Ok(())
}
