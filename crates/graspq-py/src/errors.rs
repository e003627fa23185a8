//! Core errors as Python exceptions: `GraspqError(ValueError)` and one subclass per
//! [`graspq_core::GraspqError::kind`], each carrying the core's message verbatim, except two
//! kinds that Python has its own classes for: `Io` is an `OSError` built from the error number,
//! message and path (so `FileNotFoundError`, `PermissionError`, ... with `.filename`),
//! `AllocationFailed` is `MemoryError` (a buffer the caller sized could not be allocated; not an
//! input error, so not a `ValueError`), and `Interrupted` is `KeyboardInterrupt`. Every core error reaches Python through [`py`]
//! (results) or [`error`] (an error the bindings raise). `graspq.ERROR_CLASSES` maps every kind
//! to its class.
use graspq_core::GraspqError as CoreError;
use pyo3::exceptions::{PyKeyboardInterrupt, PyMemoryError, PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

pyo3::create_exception!(
    graspq,
    GraspqError,
    PyValueError,
    "Base class of every graspq input error (a ValueError)."
);

/// The Python exception of a kind that Python has its own class for.
fn builtin(e: &CoreError) -> Option<PyErr> {
    match e {
        CoreError::Io {
            path,
            errno: Some(n),
            message,
            ..
        } => Some(PyOSError::new_err((*n, message.clone(), path.clone()))),
        CoreError::Io { .. } => Some(PyOSError::new_err(e.to_string())),
        CoreError::Interrupted => Some(PyKeyboardInterrupt::new_err(e.to_string())),
        CoreError::AllocationFailed { .. } => Some(PyMemoryError::new_err(e.to_string())),
        CoreError::InGrasp { source, .. } if source.kind() == "Interrupted" => {
            Some(PyKeyboardInterrupt::new_err(source.to_string()))
        }
        CoreError::InGrasp { source, .. } if source.kind() == "AllocationFailed" => {
            Some(PyMemoryError::new_err(e.to_string()))
        }
        _ => None,
    }
}

macro_rules! kinds {
    ($($kind:ident => $class:ident),* $(,)?) => {
        $( pyo3::create_exception!(graspq, $class, GraspqError, concat!("graspq input error of kind ", stringify!($kind), ".")); )*

        fn to_pyerr(e: &CoreError) -> PyErr {
            if let Some(b) = builtin(e) {
                return b;
            }
            let msg = e.to_string();
            match e.kind() {
                $( stringify!($kind) => $class::new_err(msg), )*
                _ => GraspqError::new_err(msg),
            }
        }

        /// Adds the base class, every subclass and `ERROR_CLASSES` (kind → class) to the module.
        pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
            let py = m.py();
            m.add("GraspqError", py.get_type::<GraspqError>())?;
            $( m.add(stringify!($class), py.get_type::<$class>())?; )*
            let classes = PyDict::new(py);
            $( classes.set_item(stringify!($kind), py.get_type::<$class>())?; )*
            classes.set_item("Io", py.get_type::<PyOSError>())?;
            classes.set_item("Interrupted", py.get_type::<PyKeyboardInterrupt>())?;
            classes.set_item("AllocationFailed", py.get_type::<PyMemoryError>())?;
            m.add("ERROR_CLASSES", classes)?;
            Ok(())
        }

        #[cfg(test)]
        const CLASSES: &[&str] = &[$(stringify!($kind)),*, "Io", "Interrupted", "AllocationFailed"];
    };
}

kinds! {
    NonFinite => NonFiniteError,
    Shape => ShapeError,
    Empty => EmptyError,
    NotSymmetric => NotSymmetricError,
    NotPositiveDefinite => NotPositiveDefiniteError,
    OutOfRange => OutOfRangeError,
    NotUnit => NotUnitError,
    Degenerate => DegenerateError,
    NotOrthogonal => NotOrthogonalError,
    UnknownName => UnknownNameError,
    Parse => ParseError,
    ResourceLimit => ResourceLimitError,
}

/// The Python exception of a core error (for input errors the bindings detect themselves).
pub fn error(e: CoreError) -> PyErr {
    to_pyerr(&e)
}

/// The rows a batch left out (`on_error="skip"`) as Python sees them: a list of
/// `(row, exception)` pairs in row order, each exception of the class a single call raises.
pub fn row_errors<'py>(
    py_: Python<'py>,
    errors: Vec<(usize, CoreError)>,
) -> PyResult<Bound<'py, pyo3::types::PyList>> {
    let items: Vec<(usize, Py<PyAny>)> = errors
        .into_iter()
        .map(|(g, e)| (g, to_pyerr(&e).into_value(py_).into_any()))
        .collect();
    pyo3::types::PyList::new(py_, items)
}

/// What a batch call returns: `value`, or with `on_error="skip"` the pair `(value, errors)` of
/// [`row_errors`].
pub fn with_row_errors(
    py_: Python<'_>,
    value: Py<PyAny>,
    on_error: graspq_core::rows::OnError,
    errors: Vec<(usize, CoreError)>,
) -> PyResult<Py<PyAny>> {
    Ok(match on_error {
        graspq_core::rows::OnError::Raise => value,
        graspq_core::rows::OnError::Skip => {
            let errors = row_errors(py_, errors)?.into_any().unbind();
            pyo3::types::PyTuple::new(py_, [value, errors])?
                .into_any()
                .unbind()
        }
    })
}

/// Converts a core result into a Python result.
pub fn py<T>(r: graspq_core::Result<T>) -> PyResult<T> {
    r.map_err(|e| to_pyerr(&e))
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_core_kind_has_a_python_class() {
        for k in graspq_core::GraspqError::KINDS {
            assert!(super::CLASSES.contains(k), "no Python class for kind {k}");
        }
        assert_eq!(super::CLASSES.len(), graspq_core::GraspqError::KINDS.len());
    }
}
