//! Bindings of `graspq_core::wrench` (ZQ): contacts, grasps, the signed distances
//! `d(0, W_c^1)`, `d(0, W_c^M)`, the classic grasp-matrix metrics and the GIL-free batch call.
//! Planar or spatial is decided by the shape of the point (2 or 3 coordinates).
use crate::convert::{Int, fixed, matrix_of, opt_count, shape_error, vec1, vector};
use crate::errors::py;
use graspq_core::wrench as w;
use nalgebra::{Vector2, Vector3};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

#[derive(Clone)]
pub(crate) enum AnyContact {
    Spatial(w::SpatialContact),
    Planar(w::PlanarContact),
}

/// A contact: position, unit inward normal, friction law (ZQ eqs. 1–4).
#[pyclass(frozen, name = "Contact", module = "graspq")]
#[derive(Clone)]
pub struct PyContact {
    pub(crate) inner: AnyContact,
}

/// `NonFiniteError` naming `item[k]` for the first NaN or infinite coordinate.
fn finite(item: &str, v: &[f64]) -> PyResult<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(crate::errors::error(graspq_core::GraspqError::NonFinite {
            item: item.into(),
            index: k,
            value: v[k],
        })),
        None => Ok(()),
    }
}

fn make(
    p: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    kind: w::ContactKind,
    mu: f64,
    mu_s: f64,
    tangent: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyContact> {
    let p = vector(p, "p", None)?;
    let n = vector(n, "n", Some(p.len()))?;
    // A single contact's coordinates are named by the argument and the coordinate (`p[1]`),
    // not as the core names contacts of a grasp (`points[0]`).
    finite("p", &p)?;
    finite("n", &n)?;
    match p.len() {
        3 => {
            let t = tangent.map(|t| fixed::<3>(t, "tangent")).transpose()?;
            if let Some(t) = &t {
                finite("tangent", t.as_slice())?;
            }
            let c = py(w::SpatialContact::new(
                Vector3::from_column_slice(&p),
                Vector3::from_column_slice(&n),
                kind.spatial_model(mu, mu_s),
                t,
            ))?;
            Ok(PyContact {
                inner: AnyContact::Spatial(c),
            })
        }
        2 => {
            if tangent.is_some() {
                return Err(shape_error(
                    "tangent",
                    "None for planar contacts (the tangent is J n)",
                    &[2],
                ));
            }
            let model = py(kind.planar_model(mu))?;
            let c = py(w::PlanarContact::new_indexed(
                0,
                Vector2::from_column_slice(&p),
                Vector2::from_column_slice(&n),
                model,
            ))?;
            Ok(PyContact {
                inner: AnyContact::Planar(c),
            })
        }
        k => Err(shape_error("p", "(2,) or (3,)", &[k])),
    }
}

#[pymethods]
impl PyContact {
    /// Frictionless point contact (eq. 1).
    #[staticmethod]
    #[pyo3(signature = (p, n, *, tangent=None))]
    fn fpc(
        p: &Bound<'_, PyAny>,
        n: &Bound<'_, PyAny>,
        tangent: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(p, n, w::ContactKind::Fpc, 0.0, 0.0, tangent)
    }

    /// Point contact with Coulomb friction `mu` (eq. 2).
    #[staticmethod]
    #[pyo3(signature = (p, n, mu, *, tangent=None))]
    fn pcwf(
        p: &Bound<'_, PyAny>,
        n: &Bound<'_, PyAny>,
        mu: f64,
        tangent: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(p, n, w::ContactKind::Pcwf, mu, 0.0, tangent)
    }

    /// Soft finger, linear torsion model (eq. 3); `mu_s` is a length.
    #[staticmethod]
    #[pyo3(signature = (p, n, mu, mu_s, *, tangent=None))]
    fn sfcl(
        p: &Bound<'_, PyAny>,
        n: &Bound<'_, PyAny>,
        mu: f64,
        mu_s: f64,
        tangent: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(p, n, w::ContactKind::Sfcl, mu, mu_s, tangent)
    }

    /// Soft finger, elliptic torsion model (eq. 4); `mu_s` is a length.
    #[staticmethod]
    #[pyo3(signature = (p, n, mu, mu_s, *, tangent=None))]
    fn sfce(
        p: &Bound<'_, PyAny>,
        n: &Bound<'_, PyAny>,
        mu: f64,
        mu_s: f64,
        tangent: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        make(p, n, w::ContactKind::Sfce, mu, mu_s, tangent)
    }

    /// Contact position.
    #[getter]
    fn point<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        match &self.inner {
            AnyContact::Spatial(c) => vec1(py_, c.point.as_slice().to_vec()),
            AnyContact::Planar(c) => vec1(py_, c.point.as_slice().to_vec()),
        }
    }

    /// Unit inward normal (normalised).
    #[getter]
    fn normal<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        match &self.inner {
            AnyContact::Spatial(c) => vec1(py_, c.normal.as_slice().to_vec()),
            AnyContact::Planar(c) => vec1(py_, c.normal.as_slice().to_vec()),
        }
    }

    /// First unit tangent (spatial: given or built from the normal; planar: `J n`).
    #[getter]
    fn tangent<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        match &self.inner {
            AnyContact::Spatial(c) => vec1(py_, c.tangent.as_slice().to_vec()),
            AnyContact::Planar(c) => vec1(py_, c.tangent().as_slice().to_vec()),
        }
    }

    /// `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"`.
    #[getter]
    fn model(&self) -> &'static str {
        match &self.inner {
            AnyContact::Spatial(c) => c.model.kind().name(),
            AnyContact::Planar(c) => c.model.kind().name(),
        }
    }

    fn __repr__(&self) -> String {
        match &self.inner {
            AnyContact::Spatial(c) => format!(
                "Contact.{}(p={:?}, n={:?}, mu={}, mu_s={})",
                self.model(),
                c.point.as_slice(),
                c.normal.as_slice(),
                c.model.mu(),
                c.model.mu_s()
            ),
            AnyContact::Planar(c) => format!(
                "Contact.{}(p={:?}, n={:?}, mu={})",
                self.model(),
                c.point.as_slice(),
                c.normal.as_slice(),
                c.model.mu()
            ),
        }
    }
}

/// The result of a distance computation.
#[pyclass(frozen, name = "Distance", module = "graspq")]
pub struct PyDistance {
    /// The signed distance `d = q(u)` (negative = force closure).
    #[pyo3(get)]
    d: f64,
    u: Vec<f64>,
    /// Whether the grasp is force closure (certified).
    #[pyo3(get)]
    force_closure: bool,
    /// Certified upper bound: `d <= true distance <= bound`.
    #[pyo3(get)]
    bound: f64,
    /// Whether `bound - d` met the tolerance.
    #[pyo3(get)]
    certified: bool,
    /// Support points used.
    #[pyo3(get)]
    iterations: usize,
}

#[pymethods]
impl PyDistance {
    /// The worst direction `u*` (length 6, or 3 planar).
    #[getter]
    fn u<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.u.clone())
    }

    /// `bound - d`, the width of the certified interval.
    #[getter]
    fn gap(&self) -> f64 {
        self.bound - self.d
    }

    fn __repr__(&self) -> String {
        format!(
            "Distance(d={}, force_closure={}, bound={}, certified={})",
            self.d, self.force_closure, self.bound, self.certified
        )
    }
}

fn to_py<const D: usize>(r: w::Distance<D>) -> PyDistance {
    PyDistance {
        d: r.d,
        u: r.u.as_slice().to_vec(),
        force_closure: r.force_closure,
        bound: r.bound,
        certified: r.certified,
        iterations: r.iterations,
    }
}

pub(crate) enum AnyGrasp {
    Spatial(w::SpatialGrasp),
    Planar(w::PlanarGrasp),
}

/// A grasp: contacts and their `G_i` (invariant form by default, ZQ eqs. 28–32; classic form
/// eqs. 5–7 with `torque_origin` / `length_scale`).
#[pyclass(frozen, name = "Grasp", module = "graspq")]
pub struct PyGrasp {
    pub(crate) inner: AnyGrasp,
}

pub(crate) fn cone(edges: Option<Int>) -> PyResult<w::Cone> {
    match opt_count(edges, "cone_edges", 3)? {
        None => Ok(w::Cone::Exact),
        Some(n) => py(w::Cone::linearised(n)),
    }
}

/// The distance options of `cone_edges` and `tol` (None = the core default), checked by
/// [`w::DistanceOptions::validate`] so that a bad `tol` raises `OutOfRangeError` naming it.
pub(crate) fn opts(edges: Option<Int>, tol: Option<f64>) -> PyResult<w::DistanceOptions> {
    let d = w::DistanceOptions::default();
    let o = w::DistanceOptions {
        cone: cone(edges)?,
        tol: tol.unwrap_or(d.tol),
        ..d
    };
    py(o.validate())?;
    Ok(o)
}

/// `o` with a caller's `threshold` (checked: finite).
pub(crate) fn with_threshold(
    o: w::DistanceOptions,
    threshold: Option<f64>,
) -> PyResult<w::DistanceOptions> {
    let o = w::DistanceOptions { threshold, ..o };
    py(o.validate())?;
    Ok(o)
}

/// Every contact's inner value when all are of the kind `pick` accepts.
fn all_of<T>(
    contacts: &[PyRef<'_, PyContact>],
    pick: impl Fn(&AnyContact) -> Option<T>,
) -> PyResult<Vec<T>> {
    contacts
        .iter()
        .map(|c| {
            pick(&c.inner).ok_or_else(|| {
                shape_error("contacts", "all planar or all spatial", &[contacts.len()])
            })
        })
        .collect()
}

impl PyGrasp {
    fn metrics(&self) -> w::ClassicMetrics {
        match &self.inner {
            AnyGrasp::Spatial(g) => g.classic_metrics(),
            AnyGrasp::Planar(g) => g.classic_metrics(),
        }
    }
}

#[pymethods]
impl PyGrasp {
    #[new]
    #[pyo3(signature = (contacts, torque_origin=None, length_scale=None))]
    fn new(
        contacts: Vec<PyRef<'_, PyContact>>,
        torque_origin: Option<&Bound<'_, PyAny>>,
        length_scale: Option<f64>,
    ) -> PyResult<Self> {
        // What the form of `G_i` needs: 2 contacts in the invariant form, 1 in the classic.
        let invariant = torque_origin.is_none() && length_scale.is_none();
        py(w::check_contact_count(contacts.len(), invariant))?;
        let planar = matches!(
            contacts.first().map(|c| &c.inner),
            Some(AnyContact::Planar(_))
        );
        let dim = if planar { 2 } else { 3 };
        let origin = torque_origin
            .map(|o| vector(o, "torque_origin", Some(dim)))
            .transpose()?;
        let origin = origin.as_deref();
        let inner = if planar {
            let cs = all_of(&contacts, |c| match c {
                AnyContact::Planar(p) => Some(*p),
                AnyContact::Spatial(_) => None,
            })?;
            let frame = w::TorqueFrame::from_options(origin, length_scale);
            AnyGrasp::Planar(py(w::PlanarGrasp::new(cs, frame))?)
        } else {
            let cs = all_of(&contacts, |c| match c {
                AnyContact::Spatial(s) => Some(*s),
                AnyContact::Planar(_) => None,
            })?;
            let frame = w::TorqueFrame::from_options(origin, length_scale);
            AnyGrasp::Spatial(py(w::SpatialGrasp::new(cs, frame))?)
        };
        Ok(PyGrasp { inner })
    }

    /// The signed distance `d(0, W_c^1)` (`"w1"`) or `d(0, W_c^M)` (`"wm"`) of ZQ eqs. 36–37:
    /// `max` over unit `u` of the objective of eq. 38 or 39–40 (negative: force closure), with
    /// exact cones unless `cone_edges` is given (N-sided pyramids, eq. 48).
    ///
    /// `tol` (in (0, 1); None = the default 1e-4; 1e-10 is the audit mode) is the relative width of
    /// the certificate at which the global search stops: `bound - d <= tol * |d|` when `certified`.
    /// With exact cones the value `d` is polished by Newton's method afterwards whatever `tol`, so
    /// a loose `tol` (e.g. 1e-3) is faster and returns the same `d` in nearly all grasps; only the
    /// certificate is wider.
    ///
    /// `threshold=τ` answers only "is `d < τ`?" (a filter or a ranking): the search stops as soon
    /// as its interval `[d, bound]` excludes `τ`, so `d < τ` is exact while `d` need not be
    /// polished and `certified` may be false.
    #[pyo3(signature = (criterion="w1", cone_edges=None, tol=None, threshold=None))]
    fn distance(
        &self,
        py_: Python<'_>,
        criterion: &str,
        cone_edges: Option<Int>,
        tol: Option<f64>,
        threshold: Option<f64>,
    ) -> PyResult<PyDistance> {
        let crit: w::Criterion = py(criterion.parse())?;
        let o = with_threshold(opts(cone_edges, tol)?, threshold)?;
        Ok(match &self.inner {
            AnyGrasp::Spatial(g) => to_py(py_.detach(|| g.distance_with(crit, &o))),
            AnyGrasp::Planar(g) => to_py(py_.detach(|| g.distance_with(crit, &o))),
        })
    }

    /// The objective `q(u)` at any `u` — `q_{W_c^1}` (ZQ eq. 38) or `q_{W_c^M}` (eqs. 39–40, `O(m)`
    /// form) — and its (super)gradient (eqs. 46–47).
    #[pyo3(signature = (u, criterion="w1", cone_edges=None))]
    fn objective<'py>(
        &self,
        py_: Python<'py>,
        u: &Bound<'py, PyAny>,
        criterion: &str,
        cone_edges: Option<Int>,
    ) -> PyResult<(f64, Bound<'py, PyArray1<f64>>)> {
        let crit: w::Criterion = py(criterion.parse())?;
        let c = cone(cone_edges)?;
        match &self.inner {
            AnyGrasp::Spatial(g) => {
                let (q, gr) = py(g.objective_checked(&fixed::<6>(u, "u")?, crit, c))?;
                Ok((q, vec1(py_, gr.as_slice().to_vec())))
            }
            AnyGrasp::Planar(g) => {
                let (q, gr) = py(g.objective_checked(&fixed::<3>(u, "u")?, crit, c))?;
                Ok((q, vec1(py_, gr.as_slice().to_vec())))
            }
        }
    }

    /// `q_{W_c^M}(u)` by the literal `2^m − 1` subset enumeration (eqs. 39–40).
    fn q_wm_enumerated(&self, u: &Bound<'_, PyAny>) -> PyResult<f64> {
        match &self.inner {
            AnyGrasp::Spatial(g) => {
                py(g.q_wm_enumerated_checked(&fixed::<6>(u, "u")?, w::Cone::Exact))
            }
            AnyGrasp::Planar(g) => {
                py(g.q_wm_enumerated_checked(&fixed::<3>(u, "u")?, w::Cone::Exact))
            }
        }
    }

    /// The grasp matrix `G = [G_1 … G_m]` (6 × k, or 3 × k planar).
    fn grasp_matrix<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        match &self.inner {
            AnyGrasp::Spatial(g) => matrix_of(py_, &g.grasp_matrix()),
            AnyGrasp::Planar(g) => matrix_of(py_, &g.grasp_matrix()),
        }
    }

    /// Smallest singular value of `G`.
    fn min_singular_value(&self) -> f64 {
        self.metrics().min_singular_value
    }

    /// Isotropy index `σ_min/σ_max` of `G`.
    fn isotropy(&self) -> f64 {
        self.metrics().isotropy
    }

    /// Volume of the wrench ellipsoid `{G f : ‖f‖ ≤ 1}`.
    fn ellipsoid_volume(&self) -> f64 {
        self.metrics().ellipsoid_volume
    }

    /// Whether the grasp is planar (3-D wrench space).
    #[getter]
    fn planar(&self) -> bool {
        matches!(self.inner, AnyGrasp::Planar(_))
    }

    /// `R` (eq. 32) in the invariant form, `L` in the classic form.
    #[getter]
    fn length_scale(&self) -> f64 {
        match &self.inner {
            AnyGrasp::Spatial(g) => g.length_scale(),
            AnyGrasp::Planar(g) => g.length_scale(),
        }
    }

    /// Torque origin (`r0`, eq. 31, in the invariant form).
    #[getter]
    fn torque_origin<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        match &self.inner {
            AnyGrasp::Spatial(g) => vec1(py_, g.torque_origin().as_slice().to_vec()),
            AnyGrasp::Planar(g) => vec1(py_, g.torque_origin().as_slice().to_vec()),
        }
    }
}

/// Adds the wrench classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyContact>()?;
    m.add_class::<PyGrasp>()?;
    m.add_class::<PyDistance>()?;
    Ok(())
}

crate::pickle::picklable!(
    PyDistance,
    "Distance",
    d: f64,
    u: Vec<f64>,
    force_closure: bool,
    bound: f64,
    certified: bool,
    iterations: usize,
);
