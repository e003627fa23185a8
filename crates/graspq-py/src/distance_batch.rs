//! `graspq.distance_batch`: the signed distances of many grasps, GIL-free on all cores
//! (`graspq_core::wrench::distance_batch_with`).
use crate::batch_arrays::{batch3, coefficients, mu_s_values, point_arrays, torque_origin_of};
use crate::convert::{Int, matrix, opt_count, vec1};
use crate::errors::{py, row_errors};
use crate::run::interruptible;
use crate::wrench::{opts, with_threshold};
use graspq_core::wrench as w;
use pyo3::prelude::*;

/// The signed distances `d(0, W_c^1)` or `d(0, W_c^M)` (ZQ eqs. 36–37, `criterion` `"w1"` or
/// `"wm"`) of a batch of grasps with `m` contacts each (`points`, `normals` `(B, m, 3)` or
/// `(B, m, 2)`), all of the model `contact` (ZQ eqs. 1–4); `(B,)` values, and with
/// `return_u=True` also the worst directions `u*` `(B, 6)` or `(B, 3)`. The GIL is released and
/// the work runs on rayon (`threads` = size of a local pool, at most 256; None = all cores),
/// and Ctrl-C interrupts it. `tol` is the certificate width of `Grasp.distance` (None = the default
/// 1e-4; 1e-10 is the audit mode). Errors name entries as passed: `mu[g]` or `mu[g, i]`,
/// `normals[g, i]`, `grasp g: ...`. `on_error="skip"` leaves bad grasps out instead of raising
/// for the first: their `d` and `u` are NaN, and a list of `(row, exception)` pairs comes last.
#[pyfunction]
#[pyo3(signature = (points, normals, mu, criterion="w1", contact="pcwf", mu_s=None, torque_origin=None, length_scale=None, cone_edges=None, threads=None, tangents=None, return_u=false, tol=None, threshold=None, on_error="raise"))]
#[allow(clippy::too_many_arguments)]
fn distance_batch<'py>(
    py_: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    criterion: &str,
    contact: &str,
    mu_s: Option<&Bound<'py, PyAny>>,
    torque_origin: Option<&Bound<'py, PyAny>>,
    length_scale: Option<f64>,
    cone_edges: Option<Int>,
    threads: Option<Int>,
    tangents: Option<&Bound<'py, PyAny>>,
    return_u: bool,
    tol: Option<f64>,
    threshold: Option<f64>,
    on_error: &str,
) -> PyResult<Py<PyAny>> {
    let on_error: w::OnError = py(on_error.parse())?;
    let (b, m, dim, p, n) = point_arrays(points, normals, false)?;
    let t = match tangents {
        Some(t) => Some(batch3(t, "tangents")?.3),
        None => None,
    };
    let mu = coefficients(mu, "mu", b, m, false)?;
    let mu_s = mu_s_values(mu_s, b, m, false)?;
    let origin = torque_origin_of(torque_origin, dim)?;
    let spec = w::BatchSpec {
        dim,
        grasps: b,
        contacts: m,
        points: &p,
        normals: &n,
        tangents: t.as_deref(),
        mu: &mu,
        mu_s: &mu_s,
        contact: py(contact.parse())?,
        torque_origin: origin.as_deref(),
        length_scale,
        criterion: py(criterion.parse())?,
        options: with_threshold(opts(cone_edges, tol)?, threshold)?,
    };
    let threads = opt_count(threads, "threads", 1)?;
    let r = py(interruptible(py_, |c| {
        w::distance_batch_rows(&spec, threads, c, on_error)
    })?)?;
    let mut out = vec![vec1(py_, r.d).into_any().unbind()];
    if return_u {
        out.push(matrix(py_, b, r.wrench_dim, r.u).into_any().unbind());
    }
    if on_error == w::OnError::Skip {
        out.push(row_errors(py_, r.errors)?.into_any().unbind());
    }
    if out.len() == 1 {
        Ok(out.remove(0))
    } else {
        Ok(pyo3::types::PyTuple::new(py_, out)?.into_any().unbind())
    }
}

/// Adds `distance_batch` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(distance_batch, m)?)?;
    Ok(())
}
