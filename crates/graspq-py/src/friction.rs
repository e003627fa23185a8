//! Bindings of the minimal friction `μ*` (`wrench::min_friction`) and the robust quality
//! (`wrench::robust_quality`): `Grasp.min_friction()`, `min_friction_batch`, `robust_quality`,
//! `robust_quality_batch` and the `RobustQuality` result.
use crate::batch_arrays::{coefficients, mu_s_values, point_arrays, torque_origin_of};
use crate::convert::{Int, opt_count, vec1};
use crate::errors::{py, with_row_errors};
use crate::mesh::PyMesh;
use crate::primitive::PyPrimitive;
use crate::run::interruptible;
use crate::wrench::{AnyGrasp, PyGrasp, opts};
use graspq_core::mesh::Projection;
use graspq_core::wrench as w;
use numpy::PyArray1;
use pyo3::prelude::*;

#[pymethods]
impl PyGrasp {
    /// The minimal friction coefficient `μ*` for force closure (every frictional contact at the
    /// same `μ`, `μ_s` kept): `inf` where no `μ` suffices, `0` where the grasp is force closure
    /// without friction. The value is the certified lower bound (see `min_friction_interval`).
    fn min_friction(&self, py_: Python<'_>) -> f64 {
        self.min_friction_result(py_).mu
    }

    /// `(lower, upper, certified)`: the grasp is not force closure at `lower` and is at `upper`;
    /// `certified` when `upper/lower − 1 ≤ 1e−9`.
    fn min_friction_interval(&self, py_: Python<'_>) -> (f64, f64, bool) {
        let r = self.min_friction_result(py_);
        (r.lower, r.upper, r.certified)
    }
}

impl PyGrasp {
    fn min_friction_result(&self, py_: Python<'_>) -> w::MinFriction {
        py_.detach(|| match &self.inner {
            AnyGrasp::Spatial(g) => g.min_friction(),
            AnyGrasp::Planar(g) => g.min_friction(),
        })
    }
}

/// `μ*` for every grasp of a batch (`points`, `normals` `(B, m, 3)` or `(B, m, 2)`, one contact
/// model): `(B,)` values, `inf` where no `μ` suffices. The GIL is released, the work runs on
/// rayon (`threads` = a local pool, None = all cores), Ctrl-C interrupts it.
#[pyfunction]
#[pyo3(signature = (points, normals, contact="pcwf", mu_s=None, threads=None, on_error="raise"))]
fn min_friction_batch<'py>(
    py_: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    contact: &str,
    mu_s: Option<&Bound<'py, PyAny>>,
    threads: Option<Int>,
    on_error: &str,
) -> PyResult<Py<PyAny>> {
    let on_error: w::OnError = py(on_error.parse())?;
    let (b, m, dim, p, n) = point_arrays(points, normals, false)?;
    let mu_s = mu_s_values(mu_s, b, m, false)?;
    let spec = w::FrictionBatchSpec {
        dim,
        grasps: b,
        contacts: m,
        points: &p,
        normals: &n,
        tangents: None,
        contact: py(contact.parse())?,
        mu_s: &mu_s,
    };
    let threads = opt_count(threads, "threads", 1)?;
    let r = py(interruptible(py_, |c| {
        w::min_friction_batch_rows(&spec, threads, c, on_error)
    })?)?;
    let mu: Vec<f64> = r
        .values
        .iter()
        .map(|x| x.map_or(f64::NAN, |x| x.mu))
        .collect();
    let mu = vec1(py_, mu).into_any().unbind();
    with_row_errors(py_, mu, on_error, r.errors)
}

/// Monte Carlo statistics of the distance `d` under contact noise (`docs/robust.md`).
#[pyclass(frozen, name = "RobustQuality", module = "graspq")]
pub struct PyRobustQuality {
    inner: w::RobustQuality,
}

#[pymethods]
impl PyRobustQuality {
    /// Fraction of the samples that are force closure.
    #[getter]
    fn p_force_closure(&self) -> f64 {
        self.inner.p_force_closure
    }
    /// The 95 % Wilson score interval of `p_force_closure`.
    #[getter]
    fn p_interval(&self) -> (f64, f64) {
        self.inner.p_interval
    }
    /// Mean of `d`.
    #[getter]
    fn mean(&self) -> f64 {
        self.inner.mean
    }
    /// Sample standard deviation of `d` (`ddof=1`).
    #[getter]
    fn std(&self) -> f64 {
        self.inner.std
    }
    /// Quantiles of `d` at 5, 25, 50, 75, 95 % (numpy's "linear"), shape `(5,)`.
    #[getter]
    fn quantiles<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.inner.quantiles.to_vec())
    }
    /// Number of samples.
    #[getter]
    fn samples(&self) -> usize {
        self.inner.samples
    }
    /// Each sample's `d`, shape `(samples,)`.
    #[getter]
    fn values<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.inner.values.clone())
    }
    fn __repr__(&self) -> String {
        let r = &self.inner;
        format!(
            "RobustQuality(p_force_closure={}, p_interval=({}, {}), mean={}, std={}, samples={})",
            r.p_force_closure, r.p_interval.0, r.p_interval.1, r.mean, r.std, r.samples
        )
    }
}

/// The object a robust quality re-projects perturbed points onto: a mesh, or an analytic
/// primitive (projected exactly).
#[derive(FromPyObject)]
pub(crate) enum RobustObject<'py> {
    Mesh(PyRef<'py, PyMesh>),
    Primitive(PyRef<'py, PyPrimitive>),
}

#[allow(clippy::too_many_arguments)]
fn robust<'py>(
    py_: Python<'py>,
    single: bool,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    criterion: &str,
    contact: &str,
    mu_s: Option<&Bound<'py, PyAny>>,
    noise: w::Noise,
    torque_origin: Option<&Bound<'py, PyAny>>,
    length_scale: Option<f64>,
    object: Option<RobustObject<'py>>,
    tol: Option<f64>,
    threads: Option<Int>,
    on_error: w::OnError,
) -> PyResult<w::Rows<w::RobustQuality>> {
    let (b, m, dim, p, n) = point_arrays(points, normals, single)?;
    let mu = coefficients(mu, "mu", b, m, single)?;
    let mu_s = mu_s_values(mu_s, b, m, single)?;
    let origin = torque_origin_of(torque_origin, dim)?;
    let spec = w::BatchSpec {
        dim,
        grasps: b,
        contacts: m,
        points: &p,
        normals: &n,
        tangents: None,
        mu: &mu,
        mu_s: &mu_s,
        contact: py(contact.parse())?,
        torque_origin: origin.as_deref(),
        length_scale,
        criterion: py(criterion.parse())?,
        options: opts(None, tol)?,
    };
    let threads = opt_count(threads, "threads", 1)?;
    let object: Option<&dyn Projection> = match &object {
        Some(RobustObject::Mesh(m)) => Some(&m.inner),
        Some(RobustObject::Primitive(p)) => Some(&p.inner),
        None => None,
    };
    py(interruptible(py_, |c| {
        w::robust_quality_batch_rows(&spec, &noise, object, threads, c, on_error)
    })?)
}

fn noise_of(
    position_sigma: f64,
    normal_sigma: f64,
    mu_sigma: f64,
    samples: Int,
    seed: Int,
) -> PyResult<w::Noise> {
    Ok(w::Noise {
        position_sigma,
        normal_sigma,
        mu_sigma,
        samples: samples.count_min("samples", 1)?,
        seed: seed.seed("seed")?,
    })
}

/// Robust quality of one grasp (`points`, `normals` `(m, 3)` or `(m, 2)`, friction `mu`, one
/// contact model): the probability of force closure with its 95 % Wilson interval and the
/// mean, std and quantiles of `d` over `samples` perturbed copies (`docs/robust.md`). `object`
/// (a `Mesh`, or a primitive `Sphere`, `Ellipsoid`, `Cylinder` or `Box`, projected exactly)
/// re-projects perturbed points onto its surface. Seeded: the same `seed` gives the
/// same bits whatever `threads`.
#[pyfunction]
#[pyo3(signature = (points, normals, mu, criterion="w1", contact="pcwf", mu_s=None, position_sigma=0.0, normal_sigma=0.0, mu_sigma=0.0, samples=Int::from(100), seed=Int::from(0), torque_origin=None, length_scale=None, object=None, tol=None, threads=None))]
#[allow(clippy::too_many_arguments)]
fn robust_quality<'py>(
    py_: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    criterion: &str,
    contact: &str,
    mu_s: Option<&Bound<'py, PyAny>>,
    position_sigma: f64,
    normal_sigma: f64,
    mu_sigma: f64,
    samples: Int,
    seed: Int,
    torque_origin: Option<&Bound<'py, PyAny>>,
    length_scale: Option<f64>,
    object: Option<RobustObject<'py>>,
    tol: Option<f64>,
    threads: Option<Int>,
) -> PyResult<PyRobustQuality> {
    let noise = noise_of(position_sigma, normal_sigma, mu_sigma, samples, seed)?;
    let r = robust(
        py_,
        true,
        points,
        normals,
        mu,
        criterion,
        contact,
        mu_s,
        noise,
        torque_origin,
        length_scale,
        object,
        tol,
        threads,
        w::OnError::Raise,
    )?;
    let inner = r.values.into_iter().flatten().next();
    Ok(PyRobustQuality {
        inner: inner.expect("a single grasp without an error has its value"),
    })
}

/// [`robust_quality`] for a batch (`points`, `normals` `(B, m, 3)` or `(B, m, 2)`, `mu` as in
/// `distance_batch`): a list of `RobustQuality`, every grasp with the same seeded streams.
#[pyfunction]
#[pyo3(signature = (points, normals, mu, criterion="w1", contact="pcwf", mu_s=None, position_sigma=0.0, normal_sigma=0.0, mu_sigma=0.0, samples=Int::from(100), seed=Int::from(0), torque_origin=None, length_scale=None, object=None, tol=None, threads=None, on_error="raise"))]
#[allow(clippy::too_many_arguments)]
fn robust_quality_batch<'py>(
    py_: Python<'py>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    criterion: &str,
    contact: &str,
    mu_s: Option<&Bound<'py, PyAny>>,
    position_sigma: f64,
    normal_sigma: f64,
    mu_sigma: f64,
    samples: Int,
    seed: Int,
    torque_origin: Option<&Bound<'py, PyAny>>,
    length_scale: Option<f64>,
    object: Option<RobustObject<'py>>,
    tol: Option<f64>,
    threads: Option<Int>,
    on_error: &str,
) -> PyResult<Py<PyAny>> {
    let on_error: w::OnError = py(on_error.parse())?;
    let noise = noise_of(position_sigma, normal_sigma, mu_sigma, samples, seed)?;
    let r = robust(
        py_,
        false,
        points,
        normals,
        mu,
        criterion,
        contact,
        mu_s,
        noise,
        torque_origin,
        length_scale,
        object,
        tol,
        threads,
        on_error,
    )?;
    let values: Vec<Option<PyRobustQuality>> = r
        .values
        .into_iter()
        .map(|q| q.map(|inner| PyRobustQuality { inner }))
        .collect();
    let values = pyo3::types::PyList::new(py_, values)?.into_any().unbind();
    with_row_errors(py_, values, on_error, r.errors)
}

/// Adds the friction and robust-quality classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobustQuality>()?;
    m.add_function(wrap_pyfunction!(min_friction_batch, m)?)?;
    m.add_function(wrap_pyfunction!(robust_quality, m)?)?;
    m.add_function(wrap_pyfunction!(robust_quality_batch, m)?)?;
    Ok(())
}

/// A `RobustQuality`'s fields in order.
type RobustState = (f64, (f64, f64), f64, f64, [f64; 5], usize, Vec<f64>);

#[pymethods]
impl PyRobustQuality {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        let r = &self.inner;
        let state: RobustState = (
            r.p_force_closure,
            r.p_interval,
            r.mean,
            r.std,
            r.quantiles,
            r.samples,
            r.values.clone(),
        );
        crate::pickle::reduce(py_, "RobustQuality", state)
    }
}

impl PyRobustQuality {
    /// The statistics of a pickled state (`crate::pickle`).
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let (p_force_closure, p_interval, mean, std, quantiles, samples, values): RobustState =
            state.extract()?;
        Ok(PyRobustQuality {
            inner: w::RobustQuality {
                p_force_closure,
                p_interval,
                mean,
                std,
                quantiles,
                samples,
                values,
            },
        })
    }
}
