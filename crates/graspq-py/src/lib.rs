//! Python bindings of graspq: `import graspq as gq`.
//!
//! Thin by design: argument conversion (numpy row-major ↔ nalgebra column-major, explicitly),
//! error mapping ([`errors`]) and GIL release around batch calls. No mathematics lives here.
use pyo3::prelude::*;

mod convert;
mod errors;
mod fixture;
mod friction;
mod legacy;
mod mesh;
mod primitive;
mod run;
mod score;
mod search;
mod stiffness;
mod wrench;

/// The native module `graspq._graspq`, re-exported by `graspq/__init__.py`.
#[pymodule]
fn _graspq(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    errors::register(m)?;
    fixture::register(m)?;
    friction::register(m)?;
    mesh::register(m)?;
    primitive::register(m)?;
    score::register(m)?;
    search::register(m)?;
    stiffness::register(m)?;
    wrench::register(m)?;
    Ok(())
}
