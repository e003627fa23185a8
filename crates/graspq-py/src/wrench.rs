//! Bindings of `graspq_core::wrench` (ZQ): contacts, grasps, the signed distances
//! `d(0, W_c^1)`, `d(0, W_c^M)`, the classic grasp-matrix metrics and the GIL-free batch call.
//! Planar or spatial is decided by the shape of the point (2 or 3 coordinates).
use crate::convert::{Int, dense, fixed, matrix, matrix_of, opt_count, shape_error, vec1, vector};
use crate::errors::py;
use crate::run::interruptible;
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

/// `(B, m, dim, points, normals)`, flat row-major.
pub(crate) type Arrays = (usize, usize, usize, Vec<f64>, Vec<f64>);

/// Points and normals `(B, m, dim)` (or `(m, dim)` for one grasp when `single`), checked alike:
/// the arrays of every batch call.
pub(crate) fn point_arrays(
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    single: bool,
) -> PyResult<Arrays> {
    let get = |obj: &Bound<'_, PyAny>, item: &str| -> PyResult<(usize, usize, usize, Vec<f64>)> {
        if single {
            let a = dense(obj, item)?;
            if a.shape.len() != 2 || !(a.shape[1] == 2 || a.shape[1] == 3) {
                return Err(shape_error(item, "(m, 3) or (m, 2)", &a.shape));
            }
            Ok((1, a.shape[0], a.shape[1], a.data))
        } else {
            batch3(obj, item)
        }
    };
    let (b, m, dim, p) = get(points, "points")?;
    let (b2, m2, dim2, n) = get(normals, "normals")?;
    if (b2, m2, dim2) != (b, m, dim) {
        let want = if single {
            format!("({m}, {dim}) like points")
        } else {
            format!("({b}, {m}, {dim}) like points")
        };
        let got = if single {
            vec![m2, dim2]
        } else {
            vec![b2, m2, dim2]
        };
        return Err(shape_error("normals", &want, &got));
    }
    Ok((b, m, dim, p, n))
}

/// `μ_s` of a batch call (`None`: zero, ignored by hard contacts), checked as
/// [`coefficients`].
pub(crate) fn mu_s_values(
    mu_s: Option<&Bound<'_, PyAny>>,
    b: usize,
    m: usize,
    single: bool,
) -> PyResult<Vec<f64>> {
    match mu_s {
        Some(v) => coefficients(v, "mu_s", b, m, single),
        None => Ok(vec![0.0]),
    }
}

/// A coefficient array of a batch call (`mu`, `mu_s`), flat: a scalar, one value per grasp
/// `(B,)` or one per contact `(B, m)` (for one grasp: a scalar or `(m,)`). Any other
/// multi-dimensional shape is a `ShapeError` stating the shape as passed (a `(5, 5)` `mu` is
/// `(5, 5)`, not its 25 entries); the lengths of flat arrays are checked by the core.
pub(crate) fn coefficients(
    obj: &Bound<'_, PyAny>,
    item: &str,
    b: usize,
    m: usize,
    single: bool,
) -> PyResult<Vec<f64>> {
    let a = dense(obj, item)?;
    let ok = match a.shape.as_slice() {
        [] | [_] => true,
        [g, i] => !single && (*g, *i) == (b, m),
        _ => false,
    };
    if !ok {
        let expected = if single {
            format!("a scalar or ({m},)")
        } else {
            format!("a scalar, ({b},) or ({b}, {m})")
        };
        return Err(shape_error(item, &expected, &a.shape));
    }
    Ok(a.data)
}

/// A batch call's classic-form torque origin, `dim` coordinates.
pub(crate) fn torque_origin_of(
    origin: Option<&Bound<'_, PyAny>>,
    dim: usize,
) -> PyResult<Option<Vec<f64>>> {
    origin
        .map(|o| vector(o, "torque_origin", Some(dim)))
        .transpose()
}

pub(crate) fn batch3(
    obj: &Bound<'_, PyAny>,
    item: &str,
) -> PyResult<(usize, usize, usize, Vec<f64>)> {
    let a = dense(obj, item)?;
    if a.shape.len() != 3 || !(a.shape[2] == 2 || a.shape[2] == 3) {
        return Err(shape_error(item, "(B, m, 3) or (B, m, 2)", &a.shape));
    }
    Ok((a.shape[0], a.shape[1], a.shape[2], a.data))
}

/// The signed distances `d(0, W_c^1)` or `d(0, W_c^M)` (ZQ eqs. 36–37, `criterion` `"w1"` or
/// `"wm"`) of a batch of grasps with `m` contacts each (`points`, `normals` `(B, m, 3)` or
/// `(B, m, 2)`), all of the model `contact` (ZQ eqs. 1–4); `(B,)` values, and with
/// `return_u=True` also the worst directions `u*` `(B, 6)` or `(B, 3)`. The GIL is released and
/// the work runs on rayon (`threads` = size of a local pool, at most 256; None = all cores),
/// and Ctrl-C interrupts it. `tol` is the certificate width of `Grasp.distance` (None = the default
/// 1e-4; 1e-10 is the audit mode). Errors name entries as passed: `mu[g]` or `mu[g, i]`,
/// `normals[g, i]`, `grasp g: ...`.
#[pyfunction]
#[pyo3(signature = (points, normals, mu, criterion="w1", contact="pcwf", mu_s=None, torque_origin=None, length_scale=None, cone_edges=None, threads=None, tangents=None, return_u=false, tol=None, threshold=None))]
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
) -> PyResult<Py<PyAny>> {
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
        w::distance_batch_with(&spec, threads, c)
    })?)?;
    let d = vec1(py_, r.d).into_any().unbind();
    if return_u {
        let u = matrix(py_, b, r.wrench_dim, r.u).into_any().unbind();
        Ok(pyo3::types::PyTuple::new(py_, [d, u])?.into_any().unbind())
    } else {
        Ok(d)
    }
}

/// Adds the wrench classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyContact>()?;
    m.add_class::<PyGrasp>()?;
    m.add_class::<PyDistance>()?;
    m.add_function(wrap_pyfunction!(distance_batch, m)?)?;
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
