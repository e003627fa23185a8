//! Bindings of `graspq_core::grasp_search::score`: every measure of one grasp on an object
//! (`graspq.score` → `Score`) and of many grasps on all cores with the GIL released
//! (`graspq.score_batch` → `ScoreBatch`).
use crate::convert::{Int, dense, opt_count, rows, shape_error, vec1};
use crate::errors::{py, with_row_errors};
use crate::mesh::PyMesh;
use crate::primitive::PyPrimitive;
use crate::run::interruptible;
use graspq_core::grasp_search as gs;
use graspq_core::wrench as w;
use nalgebra::Vector3;
use numpy::PyArray1;
use pyo3::prelude::*;

/// The scoring geometry of `object`: a `Mesh` or a primitive.
pub(crate) fn geometry_of(object: &Bound<'_, PyAny>) -> PyResult<gs::ObjectGeometry> {
    if let Ok(m) = object.cast::<PyMesh>() {
        return Ok(gs::ObjectGeometry::of_mesh(&m.get().inner));
    }
    if let Ok(p) = object.cast::<PyPrimitive>() {
        return py(gs::ObjectGeometry::of_primitive(&p.get().inner));
    }
    Err(pyo3::exceptions::PyTypeError::new_err(
        "object must be a graspq.Mesh or a primitive",
    ))
}

/// The contacts of one grasp from row-major `(m, 3)` points and normals, all of `model`.
fn contacts_from(
    p: &[f64],
    n: &[f64],
    model: w::ContactModel,
) -> graspq_core::Result<Vec<w::SpatialContact>> {
    p.chunks_exact(3)
        .zip(n.chunks_exact(3))
        .enumerate()
        .map(|(i, (a, b))| {
            w::SpatialContact::new_indexed(
                i,
                Vector3::from_column_slice(a),
                Vector3::from_column_slice(b),
                model,
                None,
            )
        })
        .collect()
}

/// The contact model named `contact` with coefficients `mu`, `mu_s`.
fn model_of(contact: &str, mu: f64, mu_s: f64) -> PyResult<w::ContactModel> {
    Ok(py(contact.parse::<w::ContactKind>())?.spatial_model(mu, mu_s))
}

/// The options of [`score`] / [`score_batch`]; `tol` (None = the core default) is the distance
/// maximiser's certificate width, checked by [`w::DistanceOptions::validate`].
fn score_opts(kn: f64, kt: f64, stiffness: bool, tol: Option<f64>) -> PyResult<gs::ScoreOptions> {
    let base = gs::ScoreOptions::default();
    let distance = w::DistanceOptions {
        tol: tol.unwrap_or(base.distance.tol),
        ..base.distance
    };
    py(distance.validate())?;
    Ok(gs::ScoreOptions {
        springs: if stiffness { Some((kn, kt)) } else { None },
        distance,
        ..base
    })
}

/// Every measure of one grasp: the ZQ distances `d(0, W_c^1)`, `d(0, W_c^M)` (eqs. 36–37) with
/// the invariant `G_i` (eqs. 28–32) and with GraspIt!'s (eqs. 5–7: torques about the centre of
/// mass, divided by the max radius), and LBR's stiffness quality `Q` (Definition 2).
#[pyclass(frozen, name = "Score", module = "graspq")]
pub struct PyScore {
    /// `d(0, W_c^1)` in the invariant frame (negative: force closure).
    #[pyo3(get)]
    w1: f64,
    /// `d(0, W_c^M)` in the invariant frame.
    #[pyo3(get)]
    wm: f64,
    /// Whether the grasp is force closure (`d < 0`, certified).
    #[pyo3(get)]
    force_closure: bool,
    /// `d(0, W_c^1)` in GraspIt!'s frame (GraspIt!'s epsilon quality is `−w1_graspit` for a
    /// force-closure grasp with linearised cones).
    #[pyo3(get)]
    w1_graspit: f64,
    /// `d(0, W_c^M)` in GraspIt!'s frame.
    #[pyo3(get)]
    wm_graspit: f64,
    /// `Q = min(σ_min, μ_eq,min)` of linear springs `kn`, `kt` (0 for a singular stiffness);
    /// None when `stiffness=False`.
    #[pyo3(get)]
    q: Option<f64>,
}

impl PyScore {
    /// The score of a grasp a batch left out: NaN values, not force closure.
    fn missing(stiffness: bool) -> Self {
        PyScore {
            w1: f64::NAN,
            wm: f64::NAN,
            force_closure: false,
            w1_graspit: f64::NAN,
            wm_graspit: f64::NAN,
            q: stiffness.then_some(f64::NAN),
        }
    }

    fn of(s: &gs::GraspScore) -> Self {
        let (inv, gi) = (s.invariant.as_ref(), s.graspit.as_ref());
        PyScore {
            w1: inv.map_or(f64::NAN, |p| p.w1.d),
            wm: inv.map_or(f64::NAN, |p| p.wm.d),
            force_closure: inv.is_some_and(|p| p.w1.force_closure),
            w1_graspit: gi.map_or(f64::NAN, |p| p.w1.d),
            wm_graspit: gi.map_or(f64::NAN, |p| p.wm.d),
            q: s.stiffness.is_some().then(|| s.q()),
        }
    }
}

#[pymethods]
impl PyScore {
    fn __repr__(&self) -> String {
        format!(
            "Score(w1={}, wm={}, force_closure={}, w1_graspit={}, wm_graspit={}, q={})",
            self.w1,
            self.wm,
            if self.force_closure { "True" } else { "False" },
            self.w1_graspit,
            self.wm_graspit,
            self.q.map_or("None".into(), |q| q.to_string())
        )
    }
}

/// The measures of `B` grasps, one `(B,)` array per measure of `Score`.
#[pyclass(frozen, name = "ScoreBatch", module = "graspq")]
pub struct PyScoreBatch {
    scores: Vec<PyScore>,
    stiffness: bool,
}

impl PyScoreBatch {
    fn column<'py>(
        &self,
        py_: Python<'py>,
        f: impl Fn(&PyScore) -> f64,
    ) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.scores.iter().map(f).collect())
    }
}

#[pymethods]
impl PyScoreBatch {
    /// `d(0, W_c^1)` per grasp, invariant frame (ZQ eq. 36).
    #[getter]
    fn w1<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py_, |s| s.w1)
    }
    /// `d(0, W_c^M)` per grasp, invariant frame (ZQ eq. 37).
    #[getter]
    fn wm<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py_, |s| s.wm)
    }
    /// Force closure per grasp (`d < 0`).
    #[getter]
    fn force_closure<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        vec1(py_, self.scores.iter().map(|s| s.force_closure).collect())
    }
    /// `d(0, W_c^1)` per grasp in GraspIt!'s frame (ZQ eqs. 5–7).
    #[getter]
    fn w1_graspit<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py_, |s| s.w1_graspit)
    }
    /// `d(0, W_c^M)` per grasp in GraspIt!'s frame.
    #[getter]
    fn wm_graspit<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.column(py_, |s| s.wm_graspit)
    }
    /// LBR's `Q` per grasp (Definition 2); None when `stiffness=False`.
    #[getter]
    fn q<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.stiffness
            .then(|| self.column(py_, |s| s.q.unwrap_or(f64::NAN)))
    }
    /// The number of grasps `B`.
    fn __len__(&self) -> usize {
        self.scores.len()
    }
    fn __repr__(&self) -> String {
        format!("ScoreBatch(grasps={})", self.scores.len())
    }
}

/// Scores one grasp on `object` (a `Mesh` or a primitive): the ZQ distances (eqs. 36–37) in
/// the invariant frame (eqs. 28–32) and in GraspIt!'s (eqs. 5–7: centre of mass, max radius),
/// and LBR's `Q` (Definition 2) for linear springs `kn`, `kt` (`kt` only at frictional
/// contacts) with `ρ_max` over the object's hull (eqs. 8–9). `contact` names the model of every
/// contact (`"fpc"`, `"pcwf"`, `"sfcl"`, `"sfce"`, ZQ eqs. 1–4) with coefficients `mu`, `mu_s`.
/// `tol` (in (0, 1); None = the default 1e-4; 1e-10 is the audit mode) is the distances'
/// certificate width, as in
/// `Grasp.distance`: the values are polished afterwards, so a loose `tol` mainly saves time.
#[pyfunction]
#[pyo3(signature = (object, points, normals, contact="pcwf", mu=0.5, mu_s=0.0, kn=1.0, kt=1.0, stiffness=true, tol=None))]
#[allow(clippy::too_many_arguments)]
fn score(
    py_: Python<'_>,
    object: &Bound<'_, PyAny>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    contact: &str,
    mu: f64,
    mu_s: f64,
    kn: f64,
    kt: f64,
    stiffness: bool,
    tol: Option<f64>,
) -> PyResult<PyScore> {
    let geo = geometry_of(object)?;
    let (m, _, p) = rows(points, "points", &[3])?;
    let (m2, _, n) = rows(normals, "normals", &[3])?;
    if m2 != m {
        return Err(shape_error(
            "normals",
            &format!("({m}, 3) like points"),
            &[m2, 3],
        ));
    }
    let c = py(contacts_from(&p, &n, model_of(contact, mu, mu_s)?))?;
    let o = score_opts(kn, kt, stiffness, tol)?;
    let s = py(py_.detach(|| gs::score(&geo, &c, &o)))?;
    Ok(PyScore::of(&s))
}

/// Scores `B` grasps of `m` contacts on one object (`points`, `normals` of shape `(B, m, 3)`)
/// on all cores with the GIL released (Ctrl-C interrupts): the measures of `score`, one `(B,)`
/// array each (arguments as there). Errors name entries as passed: `normals[g, i]`,
/// `grasp g: ...`. `threads` (None = all cores) sizes the pool, as in `distance_batch`.
#[pyfunction]
#[pyo3(signature = (object, points, normals, contact="pcwf", mu=0.5, mu_s=0.0, kn=1.0, kt=1.0, stiffness=true, tol=None, threads=None, on_error="raise"))]
#[allow(clippy::too_many_arguments)]
fn score_batch(
    py_: Python<'_>,
    object: &Bound<'_, PyAny>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    contact: &str,
    mu: f64,
    mu_s: f64,
    kn: f64,
    kt: f64,
    stiffness: bool,
    tol: Option<f64>,
    threads: Option<Int>,
    on_error: &str,
) -> PyResult<Py<PyAny>> {
    let on_error: w::OnError = py(on_error.parse())?;
    let threads = opt_count(threads, "threads", 1)?;
    if let Some(t) = threads {
        py(w::check_threads(t))?;
    }
    let geo = geometry_of(object)?;
    let a = dense(points, "points")?;
    let b = dense(normals, "normals")?;
    if a.shape.len() != 3 || a.shape[2] != 3 {
        return Err(shape_error("points", "(B, m, 3)", &a.shape));
    }
    if b.shape != a.shape {
        return Err(shape_error("normals", "the shape of points", &b.shape));
    }
    let (bn, m) = (a.shape[0], a.shape[1]);
    let model = model_of(contact, mu, mu_s)?;
    let opts = score_opts(kn, kt, stiffness, tol)?;
    // Building the B·m contacts is part of the batch work: also without the GIL.
    let rows = py(interruptible(py_, |c| {
        let mut grasps = graspq_core::alloc::with_capacity("score_batch grasps", bn)?;
        grasps.extend((0..bn).map(|g| {
            let span = g * m * 3..(g + 1) * m * 3;
            contacts_from(&a.data[span.clone()], &b.data[span], model)
        }));
        gs::score_batch_rows(&geo, &grasps, &opts, threads, c, on_error)
    })?)?;
    let mut out = py(graspq_core::alloc::with_capacity(
        "score_batch scores",
        rows.values.len(),
    ))?;
    out.extend(rows.values.iter().map(|s| match s {
        Some(s) => PyScore::of(s),
        None => PyScore::missing(stiffness),
    }));
    let batch = Py::new(
        py_,
        PyScoreBatch {
            scores: out,
            stiffness,
        },
    )?
    .into_any();
    with_row_errors(py_, batch, on_error, rows.errors)
}

/// Adds the scoring functions and their result classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyScore>()?;
    m.add_class::<PyScoreBatch>()?;
    m.add_function(wrap_pyfunction!(score, m)?)?;
    m.add_function(wrap_pyfunction!(score_batch, m)?)?;
    Ok(())
}

crate::pickle::picklable!(
    PyScore,
    "Score",
    w1: f64,
    wm: f64,
    force_closure: bool,
    w1_graspit: f64,
    wm_graspit: f64,
    q: Option<f64>,
);

/// A `Score`'s fields in order (the state of a `ScoreBatch` is a list of them).
type ScoreState = (f64, f64, bool, f64, f64, Option<f64>);

#[pymethods]
impl PyScoreBatch {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        let scores: Vec<ScoreState> = (self.scores.iter())
            .map(|s| (s.w1, s.wm, s.force_closure, s.w1_graspit, s.wm_graspit, s.q))
            .collect();
        crate::pickle::reduce(py_, "ScoreBatch", (scores, self.stiffness))
    }
}

impl PyScoreBatch {
    /// The batch of a pickled state (`crate::pickle`).
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let (scores, stiffness): (Vec<ScoreState>, bool) = state.extract()?;
        let scores = (scores.into_iter())
            .map(
                |(w1, wm, force_closure, w1_graspit, wm_graspit, q)| PyScore {
                    w1,
                    wm,
                    force_closure,
                    w1_graspit,
                    wm_graspit,
                    q,
                },
            )
            .collect();
        Ok(PyScoreBatch { scores, stiffness })
    }
}
