//! `Grasp.task_scale`: task wrench sets (ellipsoids and polytopes), wrapping
//! `graspq_core::wrench::task_scale`.
use crate::convert::{dense, rows, shape_error, vec1};
use crate::errors::py;
use crate::run::interruptible;
use crate::wrench::{AnyGrasp, PyGrasp, opts};
use graspq_core::wrench as w;
use nalgebra::{DMatrix, SVector};
use pyo3::IntoPyObjectExt;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

/// The largest `λ` with `λ·S` inside the grasp's wrench set, with its certificate.
#[pyclass(frozen, name = "TaskScale", module = "graspq")]
pub struct PyTaskScale {
    /// `λ` (see `bound`).
    #[pyo3(get)]
    scale: f64,
    /// The other end of the certified interval: the true `λ` lies between `scale` and `bound`.
    #[pyo3(get)]
    bound: f64,
    /// Whether `|scale − bound| ≤ tol·scale`.
    #[pyo3(get)]
    certified: bool,
    direction: Option<Vec<f64>>,
    index: Option<usize>,
}

#[pymethods]
impl PyTaskScale {
    /// The worst direction `T v*` of an ellipsoid (an array), or the index of the polytope's
    /// worst wrench (an int).
    #[getter]
    fn worst<'py>(&self, py_: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match (&self.direction, self.index) {
            (Some(d), _) => Ok(vec1(py_, d.clone()).into_any()),
            (None, Some(i)) => i.into_bound_py_any(py_),
            (None, None) => Ok(py_.None().into_bound(py_)),
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "TaskScale(scale={}, bound={}, certified={})",
            self.scale, self.bound, self.certified
        )
    }
}

fn to_py<const D: usize>(r: w::TaskScale<D>) -> PyTaskScale {
    let (direction, index) = match r.worst {
        w::TaskWorst::Direction(v) => (Some(v.as_slice().to_vec()), None),
        w::TaskWorst::Wrench(i) => (None, Some(i)),
    };
    PyTaskScale {
        scale: r.scale,
        bound: r.bound,
        certified: r.certified,
        direction,
        index,
    }
}

/// `T` of shape `(D, k)` (a `(D,)` vector is one column); a NaN or infinite entry is named as
/// the caller indexed it (`ellipsoid[2, 3]`).
fn ellipsoid_matrix(obj: &Bound<'_, PyAny>, d: usize) -> PyResult<DMatrix<f64>> {
    let a = dense(obj, "ellipsoid")?;
    if let Some(j) = a.data.iter().position(|x| !x.is_finite()) {
        let e = graspq_core::GraspqError::NonFinite {
            item: "ellipsoid".into(),
            index: j,
            value: a.data[j],
        };
        return Err(crate::errors::error(e.at_shape("ellipsoid", &a.shape)));
    }
    match a.shape.as_slice() {
        [r, k] if *r == d => Ok(DMatrix::from_row_slice(d, *k, &a.data)),
        [r] if *r == d => Ok(DMatrix::from_column_slice(d, 1, &a.data)),
        _ => Err(shape_error("ellipsoid", &format!("({d}, k)"), &a.shape)),
    }
}

fn about_of<const N: usize>(about: Option<&Bound<'_, PyAny>>) -> PyResult<Option<SVector<f64, N>>> {
    about
        .map(|a| crate::convert::fixed::<N>(a, "about"))
        .transpose()
}

#[pymethods]
impl PyGrasp {
    /// The largest `λ` such that `λ·S` lies inside the grasp's wrench set (`W_c^1` or `W_c^M`,
    /// exact cones), for a task ellipsoid `S = {T v : ‖v‖ ≤ 1}` (`ellipsoid=T`, shape `(6, k)`
    /// or `(3, k)` planar) or a task polytope `S = conv{w_k}` (`wrenches=W`, shape `(n, 6)` or
    /// `(n, 3)`). Wrenches are `(F, T)` with torques about `about` (default the origin), in
    /// the user's units.
    #[pyo3(signature = (*, ellipsoid=None, wrenches=None, about=None, criterion="w1", tol=None))]
    fn task_scale(
        &self,
        py_: Python<'_>,
        ellipsoid: Option<&Bound<'_, PyAny>>,
        wrenches: Option<&Bound<'_, PyAny>>,
        about: Option<&Bound<'_, PyAny>>,
        criterion: &str,
        tol: Option<f64>,
    ) -> PyResult<PyTaskScale> {
        let crit: w::Criterion = py(criterion.parse())?;
        let o = opts(None, tol)?;
        let dim = match &self.inner {
            AnyGrasp::Spatial(_) => 6,
            AnyGrasp::Planar(_) => 3,
        };
        match (ellipsoid, wrenches) {
            (Some(e), None) => {
                let t = ellipsoid_matrix(e, dim)?;
                match &self.inner {
                    AnyGrasp::Spatial(g) => {
                        let about = about_of::<3>(about)?;
                        let r =
                            interruptible(py_, |_| g.task_scale_ellipsoid(&t, about, crit, &o))?;
                        Ok(to_py(py(r)?))
                    }
                    AnyGrasp::Planar(g) => {
                        let about = about_of::<2>(about)?;
                        let r =
                            interruptible(py_, |_| g.task_scale_ellipsoid(&t, about, crit, &o))?;
                        Ok(to_py(py(r)?))
                    }
                }
            }
            (None, Some(ws)) => {
                let (_, _, data) = rows(ws, "wrenches", &[dim])?;
                match &self.inner {
                    AnyGrasp::Spatial(g) => {
                        let about = about_of::<3>(about)?;
                        let ws: Vec<[f64; 6]> = data
                            .chunks(6)
                            .map(|c| std::array::from_fn(|i| c[i]))
                            .collect();
                        let r =
                            interruptible(py_, |_| g.task_scale_wrenches(&ws, about, crit, &o))?;
                        Ok(to_py(py(r)?))
                    }
                    AnyGrasp::Planar(g) => {
                        let about = about_of::<2>(about)?;
                        let ws: Vec<[f64; 3]> = data
                            .chunks(3)
                            .map(|c| std::array::from_fn(|i| c[i]))
                            .collect();
                        let r =
                            interruptible(py_, |_| g.task_scale_wrenches(&ws, about, crit, &o))?;
                        Ok(to_py(py(r)?))
                    }
                }
            }
            _ => Err(PyTypeError::new_err(
                "task_scale takes exactly one of ellipsoid= or wrenches=",
            )),
        }
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyTaskScale>()?;
    Ok(())
}

crate::pickle::picklable!(
    PyTaskScale,
    "TaskScale",
    scale: f64,
    bound: f64,
    certified: bool,
    direction: Option<Vec<f64>>,
    index: Option<usize>,
);
