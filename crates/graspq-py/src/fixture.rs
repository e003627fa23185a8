//! Bindings of `graspq_core::fixture` (LBR V): `optimal_fixture` and its result object. The
//! search runs with the GIL released, on all cores, and Ctrl-C interrupts it.
use crate::convert::{Int, dense, points_of, rows, shape_error, stack, vec1};
use crate::errors::py;
use crate::run::interruptible;
use graspq_core::fixture::{self as fx, Fixture, FixtureFinger};
use graspq_core::geometry::Polygon;
use nalgebra::{Point2, Vector2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use std::sync::Arc;

/// The optimal fixture of a polygon: the best grasp over every admissible edge combination, and
/// the per-combination table. When no combination admits a stable grasp, `found` is False, `q`
/// is 0, `points` is empty and `status` is "no admissible combination".
#[pyclass(module = "graspq", name = "FixtureResult", frozen)]
struct PyFixture {
    inner: Fixture,
    /// What it was computed from: it pickles as these (`crate::pickle`).
    inputs: Arc<FixtureInputs>,
}

/// The arguments of an `optimal_fixture` call, checked: a result (and each of its rows) pickles
/// as these and is recomputed when unpickled. The search is deterministic, so the copy equals
/// the original bit for bit; unpickling costs the search again.
#[derive(Debug, Clone, PartialEq)]
struct FixtureInputs {
    vertices: Vec<f64>,
    fingers: usize,
    k: Vec<f64>,
    f_total: f64,
    finger_radius: f64,
}

/// [`FixtureInputs`] in order, as pickled.
type InputsState = (Vec<f64>, usize, Vec<f64>, f64, f64);

impl PyFixture {
    /// `(fingers, 2)` rows of `of(finger)`; `(0, 2)` when nothing was found.
    fn finger_rows<'py>(
        &self,
        py_: Python<'py>,
        of: impl Fn(&FixtureFinger) -> Vector2<f64>,
    ) -> Bound<'py, PyArray2<f64>> {
        let fingers = self.inner.grasp().map_or(&[][..], |g| &g.fingers[..]);
        stack(py_, fingers.iter().map(of))
    }
}

fn pt<'py>(py_: Python<'py>, p: &Point2<f64>) -> Bound<'py, PyArray1<f64>> {
    vec1(py_, vec![p.x, p.y])
}

#[pymethods]
impl PyFixture {
    /// Whether a grasp was found.
    #[getter]
    fn found(&self) -> bool {
        self.inner.best.is_some()
    }

    /// "optimal", "supremum on boundary" or "no admissible combination".
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status()
    }

    /// Number of fingers (3 or 4).
    #[getter]
    fn fingers(&self) -> usize {
        self.inner.fingers
    }

    /// Q = min(σ1, σ2, μ_eq) of the optimum (Definition 2); 0 when nothing was found.
    #[getter]
    fn q(&self) -> f64 {
        self.inner.q()
    }

    /// Finger contact points, (fingers, 2); (0, 2) when nothing was found.
    #[getter]
    fn points<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.finger_rows(py_, |f| f.point.coords)
    }

    /// Edge of each finger (edge i runs from input vertex i to i + 1).
    #[getter]
    fn edges(&self) -> Vec<usize> {
        self.inner
            .grasp()
            .map_or_else(Vec::new, |g| g.fingers.iter().map(|f| f.edge).collect())
    }

    /// Preload of each finger (they sum to f_total).
    #[getter]
    fn preloads<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self
            .inner
            .grasp()
            .map_or_else(Vec::new, |g| g.fingers.iter().map(|f| f.preload).collect());
        vec1(py_, v)
    }

    /// Inward unit normal of each finger's edge, (fingers, 2).
    #[getter]
    fn normals<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.finger_rows(py_, |f| f.normal)
    }

    /// Concurrency point (three fingers) or centre of compliance (four); None if not found.
    #[getter]
    fn center<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.grasp().map(|g| pt(py_, &g.center))
    }

    /// The vertex farthest from the centre (it sets ρ_max); None if not found.
    #[getter]
    fn farthest_vertex<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.grasp().map(|g| pt(py_, &g.farthest_vertex))
    }

    /// Principal translational stiffnesses (σ1 ≤ σ2); None if not found.
    #[getter]
    fn sigma<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .grasp()
            .map(|g| vec1(py_, g.sigma.as_slice().to_vec()))
    }

    /// Principal rotational stiffness μ; 0 if not found.
    #[getter]
    fn mu(&self) -> f64 {
        self.inner.grasp().map_or(0.0, |g| g.mu)
    }

    /// Equivalent rotational stiffness μ/ρ_max²; 0 if not found.
    #[getter]
    fn mu_eq(&self) -> f64 {
        self.inner.grasp().map_or(0.0, |g| g.mu_eq)
    }

    /// ρ_max; 0 if not found.
    #[getter]
    fn rho_max(&self) -> f64 {
        self.inner.grasp().map_or(0.0, |g| g.rho_max)
    }

    /// "translational" or "rotational" (which term of Definition 2 is the minimum); None if not
    /// found.
    #[getter]
    fn limiting(&self) -> Option<&'static str> {
        self.inner.grasp().map(|g| g.limiting.as_str())
    }

    /// Certified relative optimality gap of Q (0 for three fingers: convex problems).
    #[getter]
    fn gap(&self) -> f64 {
        self.inner.gap
    }

    /// Three fingers: the region S of concurrency points, (k, 2); (0, 2) otherwise.
    #[getter]
    fn region<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let r = self.inner.grasp().map_or(&[][..], |g| &g.region[..]);
        stack(py_, r.iter().map(|p| p.coords))
    }

    /// One `FixtureRow` per admissible edge combination, best first.
    #[getter]
    fn table(&self) -> Vec<PyFixtureRow> {
        (self.inner.combinations.iter().enumerate())
            .map(|(i, c)| PyFixtureRow {
                inner: c.clone(),
                source: (self.inputs.clone(), i),
            })
            .collect()
    }

    /// The picture (SVG text): polygon, fingers, normals meeting at the centre, region S, the
    /// farthest vertex.
    #[pyo3(signature = (title=None))]
    fn svg(&self, title: Option<&str>) -> String {
        let t = title.map_or_else(
            || format!("optimal {}-finger fixture", self.inner.fingers),
            str::to_string,
        );
        fx::fixture_svg(&self.inner, &t)
    }

    fn __repr__(&self) -> String {
        format!(
            "FixtureResult(fingers={}, q={:.6}, edges={:?}, status='{}', gap={:.1e})",
            self.inner.fingers,
            self.inner.q(),
            self.edges(),
            self.inner.status(),
            self.inner.gap
        )
    }
}

/// One admissible edge combination of an optimal-fixture search (a row of
/// `FixtureResult.table`): its best grasp's quality `Q = min(σ1, σ2, μ_eq)` (LBR Definition 2)
/// and where the search ended.
#[pyclass(module = "graspq", name = "FixtureRow", frozen)]
struct PyFixtureRow {
    inner: fx::Combination,
    /// The fixture's inputs and this row's index in its table (what it pickles as).
    source: (Arc<FixtureInputs>, usize),
}

#[pymethods]
impl PyFixtureRow {
    /// The edge of each finger (an edge appears twice when two fingers share it).
    #[getter]
    fn edges(&self) -> Vec<usize> {
        self.inner.edges.clone()
    }
    /// `Q` of the combination's best grasp (Definition 2); 0 when it has none.
    #[getter]
    fn q(&self) -> f64 {
        self.inner.q()
    }
    /// "optimal", "supremum on boundary", "no equilibrium" or "unstable".
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.as_str()
    }
    /// `σ_min` of `Σ k_i n_i n_iᵀ` (constant on the combination; an upper bound of its `Q`).
    #[getter]
    fn sigma_min(&self) -> f64 {
        self.inner.sigma_min
    }
    /// `μ_eq = μ / ρ_max²` (eq. 8) of the best grasp; None when it has none.
    #[getter]
    fn mu_eq(&self) -> Option<f64> {
        self.inner.grasp.as_ref().map(|g| g.mu_eq)
    }
    /// The certified upper bound of `Q` on the combination (= `q` for three fingers); 0 when
    /// it has no grasp.
    #[getter]
    fn q_upper(&self) -> f64 {
        self.inner.grasp.as_ref().map_or(0.0, |g| g.q_upper)
    }
    /// The concurrency point (three fingers) or centre of compliance (four) `(2,)`; None when
    /// it has no grasp.
    #[getter]
    fn center<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.grasp.as_ref().map(|g| pt(py_, &g.center))
    }
    /// The fingers' contact points `(fingers, 2)`; `(0, 2)` when it has no grasp.
    #[getter]
    fn points<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let fingers = self
            .inner
            .grasp
            .as_ref()
            .map_or(&[][..], |g| &g.fingers[..]);
        stack(py_, fingers.iter().map(|f| f.point.coords))
    }
    /// The arc-length interval `(lo, hi)` each finger was allowed on (reachable pieces).
    #[getter]
    fn intervals(&self) -> Vec<(f64, f64)> {
        self.inner.intervals.clone()
    }
    fn __repr__(&self) -> String {
        format!(
            "FixtureRow(edges={:?}, q={}, status='{}')",
            self.inner.edges,
            self.inner.q(),
            self.inner.status.as_str()
        )
    }
}

/// Contact stiffness argument: a scalar or one value per edge (shape-checked like every array).
struct EdgeStiffness(Vec<f64>);

impl<'a, 'py> FromPyObject<'a, 'py> for EdgeStiffness {
    type Error = PyErr;

    fn extract(obj: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        let a = dense(&obj.to_owned(), "k")?;
        match a.shape.as_slice() {
            [] | [_] => Ok(EdgeStiffness(a.data)),
            s => Err(shape_error("k", "a scalar or (n,)", s)),
        }
    }
}

/// The globally optimal frictionless fixture of a simple polygon (LBR V): `vertices` (n, 2) in
/// either orientation, `fingers` 3 or 4, `k` a scalar or one per edge, `f_total` the total
/// preload, `finger_radius` the disc fingers' radius.
#[pyfunction]
#[pyo3(signature = (vertices, fingers=Int::from(3), k=EdgeStiffness(vec![1.0]), f_total=1.0, finger_radius=0.0))]
#[pyo3(text_signature = "(vertices, fingers=3, k=..., f_total=1.0, finger_radius=0.0)")]
fn optimal_fixture(
    py_: Python<'_>,
    vertices: &Bound<'_, PyAny>,
    fingers: Int,
    k: EdgeStiffness,
    f_total: f64,
    finger_radius: f64,
) -> PyResult<PyFixture> {
    let (_, _, v) = rows(vertices, "vertices", &[2])?;
    let inputs = FixtureInputs {
        vertices: v,
        fingers: fingers.count_min("fingers", 3)?,
        k: k.0,
        f_total,
        finger_radius,
    };
    Ok(PyFixture {
        inner: solve(py_, &inputs)?,
        inputs: Arc::new(inputs),
    })
}

/// The optimal fixture of `inputs` (interruptible, the GIL released).
fn solve(py_: Python<'_>, inputs: &FixtureInputs) -> PyResult<Fixture> {
    let count = py(fx::FingerCount::from_count(inputs.fingers))?;
    // Before the polygon's O(n²) simplicity check.
    py(graspq_core::limits::check_fixture(
        "vertices",
        count.get(),
        inputs.vertices.len() / 2,
    ))?;
    let polygon = py(Polygon::new(&points_of::<2>(&inputs.vertices)))?;
    let options = fx::FixtureOptions {
        stiffness: inputs.k.clone(),
        f_total: inputs.f_total,
        finger_radius: inputs.finger_radius,
        ..fx::FixtureOptions::new(count)
    };
    py(interruptible(py_, |c| {
        let options = fx::FixtureOptions {
            control: c.clone(),
            ..options
        };
        fx::optimal_fixture(&polygon, &options)
    })?)
}

fn inputs_state(i: &FixtureInputs) -> InputsState {
    (
        i.vertices.clone(),
        i.fingers,
        i.k.clone(),
        i.f_total,
        i.finger_radius,
    )
}

#[pymethods]
impl PyFixture {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        crate::pickle::reduce(py_, "FixtureResult", inputs_state(&self.inputs))
    }
}

#[pymethods]
impl PyFixtureRow {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        let (inputs, index) = &self.source;
        crate::pickle::reduce(py_, "FixtureRow", (inputs_state(inputs), *index))
    }
}

/// The `FixtureResult` (state: its inputs) or `FixtureRow` (its fixture's inputs and index)
/// of a pickled state, recomputed.
pub(crate) fn from_state(
    py_: Python<'_>,
    name: &str,
    state: &Bound<'_, PyAny>,
) -> PyResult<Py<PyAny>> {
    let of = |s: InputsState| FixtureInputs {
        vertices: s.0,
        fingers: s.1,
        k: s.2,
        f_total: s.3,
        finger_radius: s.4,
    };
    if name == "FixtureRow" {
        let (inputs, index): (InputsState, usize) = state.extract()?;
        let inputs = Arc::new(of(inputs));
        let fixture = solve(py_, &inputs)?;
        let inner = fixture.combinations.get(index).cloned().ok_or_else(|| {
            shape_error(
                "pickled fixture row",
                "an index within its table",
                &[fixture.combinations.len()],
            )
        })?;
        let row = PyFixtureRow {
            inner,
            source: (inputs, index),
        };
        return Ok(Py::new(py_, row)?.into_any());
    }
    let inputs = of(state.extract()?);
    let inner = solve(py_, &inputs)?;
    let fixture = PyFixture {
        inner,
        inputs: Arc::new(inputs),
    };
    Ok(Py::new(py_, fixture)?.into_any())
}

/// Adds the fixture functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFixture>()?;
    m.add_class::<PyFixtureRow>()?;
    m.add_function(wrap_pyfunction!(optimal_fixture, m)?)?;
    Ok(())
}
