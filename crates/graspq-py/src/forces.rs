//! Bindings of `graspq_core::wrench::forces`: ray shooting `g.ray(w, about, criterion)` and the
//! least contact forces `g.contact_forces(w_ext, about, objective)` (exact cones of ZQ
//! eqs. 1–4, SOCPs solved by clarabel in the core).
use crate::convert::{fixed, matrix, vec1};
use crate::errors::py;
use crate::wrench::{AnyGrasp, PyGrasp};
use graspq_core::wrench as w;
use nalgebra::SVector;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

/// Row-major `(m, D)` data of the forces.
fn flat<const D: usize>(v: &[SVector<f64, D>]) -> Vec<f64> {
    v.iter().flat_map(|f| f.iter().copied()).collect()
}

/// The result of `Grasp.ray`: `t * w` is produced by `forces` and `spins`.
#[pyclass(frozen, name = "Ray", module = "graspq")]
pub struct PyRay {
    /// The largest `t >= 0` with `t * w` produced by admissible forces.
    #[pyo3(get)]
    t: f64,
    forces: Vec<f64>,
    dim: usize,
    spins: Vec<f64>,
    /// `|primal - dual objective|`, in the units of `t` (`inf`: no interval).
    #[pyo3(get)]
    gap: f64,
    /// Whether the solver met its full tolerance.
    #[pyo3(get)]
    solved: bool,
}

#[pymethods]
impl PyRay {
    /// World-frame contact forces, shape `(m, 3)` (planar `(m, 2)`).
    #[getter]
    fn forces<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(
            py_,
            self.forces.len() / self.dim,
            self.dim,
            self.forces.clone(),
        )
    }

    /// Spin moments about the normals, shape `(m,)` (zero for hard contacts).
    #[getter]
    fn spins<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.spins.clone())
    }

    fn __repr__(&self) -> String {
        format!(
            "Ray(t={}, gap={}, solved={})",
            self.t, self.gap, self.solved
        )
    }
}

/// The result of `Grasp.contact_forces`: the least forces balancing `w_ext`.
#[pyclass(frozen, name = "ContactForces", module = "graspq")]
pub struct PyContactForces {
    /// Whether admissible forces balance `w_ext`.
    #[pyo3(get)]
    feasible: bool,
    /// The least `sum f_n` or `max f_n` (`inf` if infeasible).
    #[pyo3(get)]
    value: f64,
    forces: Vec<f64>,
    dim: usize,
    spins: Vec<f64>,
    /// `|primal - dual objective|` in force units (0 if infeasible, `inf`: no interval).
    #[pyo3(get)]
    gap: f64,
    /// Whether the solver met its full tolerance or certified infeasibility.
    #[pyo3(get)]
    solved: bool,
}

#[pymethods]
impl PyContactForces {
    /// World-frame contact forces, shape `(m, 3)` (planar `(m, 2)`; zeros if infeasible).
    #[getter]
    fn forces<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(
            py_,
            self.forces.len() / self.dim,
            self.dim,
            self.forces.clone(),
        )
    }

    /// Spin moments about the normals, shape `(m,)`.
    #[getter]
    fn spins<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.spins.clone())
    }

    fn __repr__(&self) -> String {
        format!(
            "ContactForces(feasible={}, value={}, gap={}, solved={})",
            self.feasible, self.value, self.gap, self.solved
        )
    }
}

fn ray_py<const D: usize>(r: w::Ray<SVector<f64, D>>) -> PyRay {
    PyRay {
        t: r.t,
        forces: flat(&r.forces),
        dim: D,
        spins: r.spins,
        gap: r.gap,
        solved: r.solved,
    }
}

fn forces_py<const D: usize>(r: w::ContactForces<SVector<f64, D>>) -> PyContactForces {
    PyContactForces {
        feasible: r.feasible,
        value: r.value,
        forces: flat(&r.forces),
        dim: D,
        spins: r.spins,
        gap: r.gap,
        solved: r.solved,
    }
}

#[pymethods]
impl PyGrasp {
    /// Ray shooting: the largest `t` such that `t * w` (`w = (F, T)`, torque about `about`,
    /// default the origin; planar `(f_x, f_y, tau)`) is produced by contact forces in the exact
    /// cones (ZQ eqs. 1-4) with `sum f_n <= 1` (`"w1"`) or every `f_n <= 1` (`"wm"`).
    #[pyo3(signature = (w, about=None, criterion="w1"))]
    fn ray(
        &self,
        w: &Bound<'_, PyAny>,
        about: Option<&Bound<'_, PyAny>>,
        criterion: &str,
    ) -> PyResult<PyRay> {
        let crit: w::Criterion = py(criterion.parse())?;
        match &self.inner {
            AnyGrasp::Spatial(g) => {
                let wv: [f64; 6] = fixed::<6>(w, "w")?.into();
                let a = about.map(|a| fixed::<3>(a, "about")).transpose()?;
                Ok(ray_py(py(g.ray(&wv, a, crit))?))
            }
            AnyGrasp::Planar(g) => {
                let wv: [f64; 3] = fixed::<3>(w, "w")?.into();
                let a = about.map(|a| fixed::<2>(a, "about")).transpose()?;
                Ok(ray_py(py(g.ray(&wv, a, crit))?))
            }
        }
    }

    /// The least contact forces balancing `w_ext` (`sum of contact wrenches + w_ext = 0`),
    /// minimising `sum f_n` (`"sum"`) or `max f_n` (`"max"`). A load the grasp cannot hold gives
    /// `feasible = False`.
    #[pyo3(signature = (w_ext, about=None, objective="sum"))]
    fn contact_forces(
        &self,
        w_ext: &Bound<'_, PyAny>,
        about: Option<&Bound<'_, PyAny>>,
        objective: &str,
    ) -> PyResult<PyContactForces> {
        let obj: w::ForceObjective = py(objective.parse())?;
        match &self.inner {
            AnyGrasp::Spatial(g) => {
                let wv: [f64; 6] = fixed::<6>(w_ext, "w_ext")?.into();
                let a = about.map(|a| fixed::<3>(a, "about")).transpose()?;
                Ok(forces_py(py(g.contact_forces(&wv, a, obj))?))
            }
            AnyGrasp::Planar(g) => {
                let wv: [f64; 3] = fixed::<3>(w_ext, "w_ext")?.into();
                let a = about.map(|a| fixed::<2>(a, "about")).transpose()?;
                Ok(forces_py(py(g.contact_forces(&wv, a, obj))?))
            }
        }
    }
}

/// Adds the result classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRay>()?;
    m.add_class::<PyContactForces>()?;
    Ok(())
}

crate::pickle::picklable!(
    PyRay,
    "Ray",
    t: f64,
    forces: Vec<f64>,
    dim: usize,
    spins: Vec<f64>,
    gap: f64,
    solved: bool,
);
crate::pickle::picklable!(
    PyContactForces,
    "ContactForces",
    feasible: bool,
    value: f64,
    forces: Vec<f64>,
    dim: usize,
    spins: Vec<f64>,
    gap: f64,
    solved: bool,
);
