//! Bindings of the core's one multi-start grasp search (`graspq_core::grasp_search`):
//! `graspq.optimize_grasp` over primitives' surface parameters (ZQ Example 2) or over a mesh's
//! surface, returning a `SearchResult` with one `Trial` per start. The search runs with the GIL
//! released, on all cores, and Ctrl-C interrupts it.
use crate::convert::{Int, points_of, rows, stack, vec1, vector};
use crate::errors::py;
use crate::mesh::PyMesh;
use crate::primitive::PyPrimitive;
use crate::run::interruptible;
use graspq_core::GraspqError;
use graspq_core::grasp_search as gs;
use graspq_core::wrench as w;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyList;

/// One start of a search: where it began and the local optimum it reached.
#[pyclass(frozen, name = "Trial", module = "graspq")]
pub struct PyTrial {
    inner: gs::Trial,
}

#[pymethods]
impl PyTrial {
    /// The starting parameters (flattened over contacts; on a mesh the points' `(x, y, z)`).
    #[getter]
    fn start<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.inner.start.clone())
    }
    /// The value at the start: `d`, or `−Q`.
    #[getter]
    fn start_value(&self) -> f64 {
        self.inner.start_value
    }
    /// The local optimum's parameters.
    #[getter]
    fn params<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.inner.params.clone())
    }
    /// The value there (`d`, or `−Q`; lower is better).
    #[getter]
    fn value(&self) -> f64 {
        self.inner.value
    }
    /// Certified evaluations of the objective.
    #[getter]
    fn evaluations(&self) -> usize {
        self.inner.evaluations
    }
    /// Line-search points rejected without an evaluation, by a value attained near the worst
    /// direction (parametric searches; 0 on meshes).
    #[getter]
    fn screened(&self) -> usize {
        self.inner.screened
    }
    /// Gradient samples taken from a local look instead of an evaluation (parametric
    /// searches; 0 on meshes).
    #[getter]
    fn local_looks(&self) -> usize {
        self.inner.local_looks
    }
    /// Accepted steps.
    #[getter]
    fn iterations(&self) -> usize {
        self.inner.iterations
    }
    fn __repr__(&self) -> String {
        let t = &self.inner;
        format!(
            "Trial(start_value={}, value={}, evaluations={}, iterations={})",
            t.start_value, t.value, t.evaluations, t.iterations
        )
    }
}

/// The result of `optimize_grasp`: the best grasp found and every trial.
#[pyclass(frozen, name = "SearchResult", module = "graspq")]
pub struct PySearchResult {
    inner: gs::SearchResult,
    /// The contacts' models, for the pictures (their `μ` sets the cones).
    models: Vec<w::ContactModel>,
    /// What was searched on: a `Mesh` or the list of primitives (drawn by `svg` and `ply`).
    object: Py<PyAny>,
}

/// The bodies a picture of `result` draws: `bodies` if given, else the mesh searched on, else
/// each primitive as a mesh (`Surface::to_mesh`, 32 segments).
fn scene_meshes(
    result: &PySearchResult,
    py_: Python<'_>,
    bodies: Option<Vec<PyRef<'_, PyMesh>>>,
) -> PyResult<Vec<(graspq_core::mesh::Mesh, String)>> {
    use graspq_core::mesh::Surface;
    if let Some(b) = bodies {
        return Ok((b.iter().enumerate())
            .map(|(i, m)| (m.inner.clone(), format!("body {}", i + 1)))
            .collect());
    }
    let object = result.object.bind(py_);
    if let Ok(mesh) = object.cast::<PyMesh>() {
        return Ok(vec![(mesh.get().inner.clone(), "object".into())]);
    }
    (primitives(object)?.iter().enumerate())
        .map(|(i, p)| Ok((py(p.to_mesh(32))?, format!("primitive {}", i + 1))))
        .collect()
}

/// Writes `text` to `path` when one is given (errors: `OSError` naming the path).
fn save(path: Option<std::path::PathBuf>, text: &str) -> PyResult<()> {
    if let Some(p) = path {
        py(std::fs::write(&p, text).map_err(|e| GraspqError::io(&p, "write", &e)))?;
    }
    Ok(())
}

#[pymethods]
impl PySearchResult {
    /// The best value: `d` (ZQ eq. 36 or 37), or `−Q` (LBR Definition 2).
    #[getter]
    fn value(&self) -> f64 {
        self.inner.best_trial().value
    }
    /// The best trial's parameters (flattened; on a mesh the contact points).
    #[getter]
    fn params<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.inner.best_trial().params.clone())
    }
    /// The best grasp's contact points `(m, 3)`.
    #[getter]
    fn points<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        stack(py_, self.inner.frames.iter().map(|f| f.r.coords))
    }
    /// The best grasp's unit inward normals `(m, 3)`.
    #[getter]
    fn normals<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        stack(py_, self.inner.frames.iter().map(|f| f.n))
    }
    /// The index of the best trial in `history`.
    #[getter]
    fn best(&self) -> usize {
        self.inner.best
    }
    /// Every trial, in start order.
    #[getter]
    fn history<'py>(&self, py_: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let trials = (self.inner.history.iter())
            .map(|t| Py::new(py_, PyTrial { inner: t.clone() }))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py_, trials)
    }
    /// The best grasp in front, top and side views as an SVG document: each body's outline,
    /// the contacts, their inward normals and friction cones (half-angle `atan μ`, ZQ eq. 2);
    /// contacts hidden behind a body are dashed. Returns the SVG text and writes it to `path`
    /// if given. `bodies` (a list of `Mesh`) replaces what is drawn: by default the mesh
    /// searched on, or each primitive as a mesh.
    #[pyo3(signature = (path=None, *, bodies=None, title=None))]
    fn svg(
        &self,
        py_: Python<'_>,
        path: Option<std::path::PathBuf>,
        bodies: Option<Vec<PyRef<'_, PyMesh>>>,
        title: Option<String>,
    ) -> PyResult<String> {
        use graspq_core::draw;
        let meshes = scene_meshes(self, py_, bodies)?;
        let scene: Vec<draw::Body> = (meshes.iter())
            .map(|(mesh, label)| draw::Body { mesh, label })
            .collect();
        let contacts = py(draw::DrawContact::from_frames(
            &self.inner.frames,
            &self.models,
        ))?;
        let opts = draw::ViewOptions {
            title: title.unwrap_or_else(|| format!("{} contacts", self.models.len())),
            subtitle: format!(
                "best value {:.6} over {} starts",
                self.value(),
                self.inner.history.len()
            ),
            ..Default::default()
        };
        let text = py(draw::views_svg(&scene, &contacts, &opts))?;
        save(path, &text)?;
        Ok(text)
    }
    /// The best grasp as an ASCII PLY scene that any 3-D viewer opens: the bodies (as in
    /// `svg`), a marker and a friction cone per contact, with vertex colours. Returns the text
    /// and writes it to `path` if given.
    #[pyo3(signature = (path=None, *, bodies=None))]
    fn ply(
        &self,
        py_: Python<'_>,
        path: Option<std::path::PathBuf>,
        bodies: Option<Vec<PyRef<'_, PyMesh>>>,
    ) -> PyResult<String> {
        use graspq_core::draw;
        let meshes = scene_meshes(self, py_, bodies)?;
        let scene: Vec<draw::Body> = (meshes.iter())
            .map(|(mesh, label)| draw::Body { mesh, label })
            .collect();
        let contacts = py(draw::DrawContact::from_frames(
            &self.inner.frames,
            &self.models,
        ))?;
        let text = py(draw::ply(&scene, &contacts, &Default::default()))?;
        save(path, &text)?;
        Ok(text)
    }
    fn __repr__(&self) -> String {
        format!(
            "SearchResult(value={}, best={}, trials={})",
            self.value(),
            self.inner.best,
            self.inner.history.len()
        )
    }
}

/// The primitives of a list `object`.
fn primitives(object: &Bound<'_, PyAny>) -> PyResult<Vec<graspq_core::mesh::Primitive>> {
    let list = object.cast::<PyList>().map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(
            "object must be a graspq.Mesh or a list of primitives",
        )
    })?;
    list.iter()
        .map(|o| {
            o.cast::<PyPrimitive>()
                .map(|p| p.get().inner.clone())
                .map_err(|_| {
                    pyo3::exceptions::PyTypeError::new_err("object entries must be primitives")
                })
        })
        .collect()
}

/// Searches for the best grasp (ZQ Example 2): minimises the distance `d(0, W_c^1)` or
/// `d(0, W_c^M)` (`criterion` `"w1"`, `"wm"`; ZQ eqs. 36–37, certified) or maximises LBR's
/// stiffness quality `Q` (`"q"`, Definition 2, linear springs `kn`, `kt`), from `starts` starts
/// in parallel (start 0 is `initial`, the others seeded random starts).
///
/// * `object` a list of primitives (one per contact): the search is over their surface
///   parameters within `bounds` `(P, 2)` (default: each primitive's natural bounds); `initial`
///   the flattened parameters (default: the centre of the bounds). The gradient is the chain
///   rule through ZQ eqs. 46–47.
/// * `object` a `Mesh`: the contacts move along the surface; `initial` `(m, 3)` points, or None
///   for a seeded area-weighted sample (then every start is sampled: the starts of
///   `graspq mesh search`).
///
/// `contact_types` names each contact's model (`"fpc"`, `"pcwf"`, `"sfcl"`, `"sfce"`) with
/// coefficients `mu`, `mu_s`. `local_look=False` certifies every point a parametric search
/// evaluates (slower; e.g. as a baseline).
#[pyfunction]
#[pyo3(signature = (object, contact_types, initial=None, bounds=None, criterion="w1", starts=Int::from(8), seed=Int::from(0), mu=0.5, mu_s=0.0, max_iter=Int::from(40), kn=1.0, kt=1.0, local_look=true))]
#[pyo3(
    text_signature = "(object, contact_types, initial=None, bounds=None, criterion=\"w1\", starts=8, seed=0, mu=0.5, mu_s=0.0, max_iter=40, kn=1.0, kt=1.0, local_look=True)"
)]
#[allow(clippy::too_many_arguments)]
fn optimize_grasp(
    py_: Python<'_>,
    object: &Bound<'_, PyAny>,
    contact_types: Vec<String>,
    initial: Option<&Bound<'_, PyAny>>,
    bounds: Option<&Bound<'_, PyAny>>,
    criterion: &str,
    starts: Int,
    seed: Int,
    mu: f64,
    mu_s: f64,
    max_iter: Int,
    kn: f64,
    kt: f64,
    local_look: bool,
) -> PyResult<PySearchResult> {
    let starts = starts.count_min("starts", 1)?;
    let seed = seed.seed("seed")?;
    let max_iter = max_iter.count("max_iter")?;
    let measure: gs::Measure = py(criterion.parse())?;
    let models = (contact_types.iter())
        .map(|k| Ok(py(k.parse::<w::ContactKind>())?.spatial_model(mu, mu_s)))
        .collect::<PyResult<Vec<_>>>()?;
    let base = gs::SearchOptions {
        starts,
        seed,
        max_iter,
        local_look,
        ..Default::default()
    };
    let inner = if let Ok(mesh) = object.cast::<PyMesh>() {
        let pts = match initial {
            Some(i) => Some(points_of::<3>(&rows(i, "initial", &[3])?.2)),
            None => None,
        };
        let opts = gs::SearchOptions {
            criterion: py(measure.criterion(kn, kt, || {
                Ok(gs::ObjectGeometry::of_mesh(&mesh.get().inner))
            }))?,
            ..base
        };
        let m = &mesh.get().inner;
        py(interruptible(py_, |c| {
            let opts = gs::SearchOptions {
                control: c.clone(),
                ..opts
            };
            gs::optimize_on_mesh(m, &models, pts.as_deref(), &opts)
        })?)?
    } else {
        let surfaces = primitives(object)?;
        let flat = match bounds {
            Some(b) => {
                let (_, _, d) = rows(b, "bounds", &[2])?;
                Some(d.chunks_exact(2).map(|c| (c[0], c[1])).collect::<Vec<_>>())
            }
            None => None,
        };
        let contacts = py(gs::ParamContact::from_flat_bounds(
            &surfaces,
            &models,
            flat.as_deref(),
        ))?;
        let x0 = initial.map(|i| vector(i, "initial", None)).transpose()?;
        // Q needs the whole object: the assembly of all the primitives.
        let object = || {
            if surfaces.is_empty() {
                return Err(GraspqError::Empty {
                    item: "object".into(),
                    min: 1,
                });
            }
            gs::ObjectGeometry::of_primitives(&surfaces)
        };
        let opts = gs::SearchOptions {
            criterion: py(measure.criterion(kn, kt, object))?,
            ..base
        };
        py(interruptible(py_, |c| {
            let opts = gs::SearchOptions {
                control: c.clone(),
                ..opts
            };
            gs::optimize_parametric(&contacts, x0.as_deref(), &opts)
        })?)?
    };
    Ok(PySearchResult {
        inner,
        models,
        object: object.clone().unbind(),
    })
}

/// Adds the search function and its result classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PySearchResult>()?;
    m.add_class::<PyTrial>()?;
    m.add_function(wrap_pyfunction!(optimize_grasp, m)?)?;
    Ok(())
}

/// A `Trial`'s fields in order.
type TrialState = (Vec<f64>, f64, Vec<f64>, f64, usize, usize, usize, usize);

fn trial_state(t: &gs::Trial) -> TrialState {
    (
        t.start.clone(),
        t.start_value,
        t.params.clone(),
        t.value,
        t.evaluations,
        t.screened,
        t.local_looks,
        t.iterations,
    )
}

fn trial_of(s: TrialState) -> gs::Trial {
    let (start, start_value, params, value, evaluations, screened, local_looks, iterations) = s;
    gs::Trial {
        start,
        start_value,
        params,
        value,
        evaluations,
        screened,
        local_looks,
        iterations,
    }
}

#[pymethods]
impl PyTrial {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        crate::pickle::reduce(py_, "Trial", trial_state(&self.inner))
    }
}

impl PyTrial {
    /// The trial of a pickled state (`crate::pickle`).
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyTrial {
            inner: trial_of(state.extract()?),
        })
    }
}

/// A `SearchResult`'s state: best, frames `(r, n, o, t)` (12 values each), trials, the
/// contacts' models `(name, μ, μ_s)`, and the object searched on (pickled as itself).
type SearchState<'py> = (
    usize,
    Vec<[f64; 12]>,
    Vec<TrialState>,
    Vec<(String, f64, f64)>,
    Bound<'py, PyAny>,
);

#[pymethods]
impl PySearchResult {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        let r = &self.inner;
        let frames: Vec<[f64; 12]> = (r.frames.iter())
            .map(|f| {
                let mut a = [0.0; 12];
                for (k, v) in [f.r.coords, f.n, f.o, f.t].iter().enumerate() {
                    a[3 * k..3 * k + 3].copy_from_slice(v.as_slice());
                }
                a
            })
            .collect();
        let models = (self.models.iter())
            .map(|m| (crate::pickle::model_name(m).to_string(), m.mu(), m.mu_s()))
            .collect();
        let state: SearchState<'py> = (
            r.best,
            frames,
            r.history.iter().map(trial_state).collect(),
            models,
            self.object.bind(py_).clone(),
        );
        crate::pickle::reduce(py_, "SearchResult", state)
    }
}

impl PySearchResult {
    /// The result of a pickled state (`crate::pickle`).
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let (best, frames, history, models, object): SearchState<'_> = state.extract()?;
        let v =
            |a: &[f64; 12], k: usize| nalgebra::Vector3::new(a[3 * k], a[3 * k + 1], a[3 * k + 2]);
        let frames = (frames.iter())
            .map(|a| graspq_core::mesh::ContactFrame {
                r: nalgebra::Point3::from(v(a, 0)),
                n: v(a, 1),
                o: v(a, 2),
                t: v(a, 3),
            })
            .collect();
        let models = (models.into_iter())
            .map(|(name, mu, mu_s)| crate::pickle::model_of(&name, mu, mu_s))
            .collect::<PyResult<Vec<_>>>()?;
        if best >= history.len() {
            return Err(crate::convert::shape_error(
                "pickled search result",
                "a best trial within its history",
                &[history.len()],
            ));
        }
        Ok(PySearchResult {
            inner: gs::SearchResult {
                best,
                frames,
                history: history.into_iter().map(trial_of).collect(),
            },
            models,
            object: object.unbind(),
        })
    }
}
