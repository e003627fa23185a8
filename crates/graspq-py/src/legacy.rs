//! Dict-style access (`result["w1"]`) to the typed results that replaced the dicts of
//! `score`, `score_batch`, `optimize_grasp` and `FixtureResult.table`, kept for one release: it
//! returns the attribute of that name with a `DeprecationWarning`.
use pyo3::exceptions::{PyDeprecationWarning, PyKeyError};
use pyo3::prelude::*;
use std::ffi::CString;

/// `obj.<key>` for one of `keys`, after a `DeprecationWarning` naming the attribute to use; a
/// key that is not one of them is a `KeyError`.
pub fn deprecated_item<'py>(
    obj: &Bound<'py, PyAny>,
    class: &str,
    key: &str,
    keys: &[&str],
) -> PyResult<Bound<'py, PyAny>> {
    if !keys.contains(&key) {
        return Err(PyKeyError::new_err(key.to_string()));
    }
    let py = obj.py();
    let message = CString::new(format!(
        "{class}[{key:?}] is deprecated and will be removed in the next release: use the attribute {class}.{key}"
    ))
    .expect("names have no NUL");
    PyErr::warn(py, &py.get_type::<PyDeprecationWarning>(), &message, 1)?;
    obj.getattr(key)
}
