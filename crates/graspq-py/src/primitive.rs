//! Bindings of `graspq_core::mesh`'s analytic primitives (ZQ Example 2's surfaces): sphere,
//! ellipsoid, elliptic cylinder and box, their contact frames `(r, n, o, t)` at surface
//! parameters, and their tessellations.
use crate::convert::{Int, dense, fixed, flat, matrix, shape_error, stack, vec1};
use crate::errors::py;
use crate::mesh::{PyMesh, point3};
use graspq_core::mesh::{self as gm, Surface};
use nalgebra::{Vector2, Vector3};
use numpy::PyArray2;
use pyo3::prelude::*;

/// A frame `(r, n, o, t)`.
type Frame4<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
);

/// An analytic primitive (sphere, ellipsoid, cylinder, box) with contact frames.
#[pyclass(frozen, subclass, name = "Primitive", module = "graspq")]
pub struct PyPrimitive {
    pub(crate) inner: gm::Primitive,
}

fn frames_to_py<'py>(py_: Python<'py>, frames: &[gm::ContactFrame], single: bool) -> Frame4<'py> {
    let get = |f: &dyn Fn(&gm::ContactFrame) -> Vector3<f64>| -> Bound<'py, PyAny> {
        if single {
            vec1(py_, flat(frames.iter().map(f))).into_any()
        } else {
            stack(py_, frames.iter().map(f)).into_any()
        }
    };
    (
        get(&|f| f.r.coords),
        get(&|f| f.n),
        get(&|f| f.o),
        get(&|f| f.t),
    )
}

#[pymethods]
impl PyPrimitive {
    /// Contact frames at surface parameters `params` (`(p,)` or `(k, p)`):
    /// `(r, n, o, t)`, each `(3,)` or `(k, 3)`; `n` is the unit inward normal, `n = o × t`.
    fn contact<'py>(&self, py_: Python<'py>, params: &Bound<'py, PyAny>) -> PyResult<Frame4<'py>> {
        let a = dense(params, "params")?;
        let p = self.inner.param_count();
        let (single, k) = match a.shape.as_slice() {
            [n] if *n == p => (true, 1),
            [k, n] if *n == p => (false, *k),
            _ => {
                return Err(shape_error(
                    "params",
                    &format!("({p},) or (k, {p})"),
                    &a.shape,
                ));
            }
        };
        let frames = (0..k)
            .map(|i| py(self.inner.contact(&a.data[i * p..(i + 1) * p])))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(frames_to_py(py_, &frames, single))
    }

    /// Natural parameter bounds `(p, 2)`.
    #[getter]
    fn param_bounds<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let b = self.inner.param_bounds();
        matrix(
            py_,
            b.len(),
            2,
            b.iter().flat_map(|(l, h)| [*l, *h]).collect(),
        )
    }

    /// A closed triangle mesh of the solid (`resolution` from 3 — 1 for a `Box` — to 1024;
    /// smaller values raise `OutOfRangeError`, they are not clamped).
    #[pyo3(signature = (resolution=Int::from(32)))]
    #[pyo3(text_signature = "($self, resolution=32)")]
    fn to_mesh(&self, py_: Python<'_>, resolution: Int) -> PyResult<PyMesh> {
        let min = self.inner.min_resolution();
        let resolution = resolution.count_min("resolution", min)?;
        Ok(PyMesh {
            inner: py(py_.detach(|| self.inner.to_mesh(resolution)))?,
        })
    }
}

/// A sphere `r = c + ρ(cos α cos β, cos α sin β, sin α)`; parameters `(α, β)`.
#[pyclass(frozen, extends = PyPrimitive, name = "Sphere", module = "graspq")]
pub struct PySphere;

#[pymethods]
impl PySphere {
    #[new]
    fn new(center: &Bound<'_, PyAny>, radius: f64) -> PyResult<PyClassInitializer<Self>> {
        let s = py(gm::Sphere::new(point3(center, "center")?, radius))?;
        Ok(PyClassInitializer::from(PyPrimitive {
            inner: gm::Primitive::Sphere(s),
        })
        .add_subclass(PySphere))
    }
}

/// An ellipsoid `r = c + (a cos α cos β, b cos α sin β, c sin α)`; parameters `(α, β)`.
#[pyclass(frozen, extends = PyPrimitive, name = "Ellipsoid", module = "graspq")]
pub struct PyEllipsoid;

#[pymethods]
impl PyEllipsoid {
    #[new]
    fn new(
        center: &Bound<'_, PyAny>,
        semi_axes: &Bound<'_, PyAny>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let a = fixed::<3>(semi_axes, "semi_axes")?;
        let s = py(gm::Ellipsoid::new(point3(center, "center")?, a))?;
        Ok(PyClassInitializer::from(PyPrimitive {
            inner: gm::Primitive::Ellipsoid(s),
        })
        .add_subclass(PyEllipsoid))
    }
}

/// An elliptic cylinder along local y (ZQ's `S4`): `r = c + (a cos β, α, b sin β)`,
/// `y_range[0] ≤ α ≤ y_range[1]`; parameters `(α, β)`.
#[pyclass(frozen, extends = PyPrimitive, name = "Cylinder", module = "graspq")]
pub struct PyCylinder;

#[pymethods]
impl PyCylinder {
    #[new]
    fn new(
        center: &Bound<'_, PyAny>,
        radii: (f64, f64),
        y_range: (f64, f64),
    ) -> PyResult<PyClassInitializer<Self>> {
        let radii = Vector2::new(radii.0, radii.1);
        let s = py(gm::Cylinder::new(point3(center, "center")?, radii, y_range))?;
        Ok(PyClassInitializer::from(PyPrimitive {
            inner: gm::Primitive::Cylinder(s),
        })
        .add_subclass(PyCylinder))
    }
}

/// A box with half-extents; parameters `(face, u, v)`, face 0..5 = +x, −x, +y, −y, +z, −z.
#[pyclass(frozen, extends = PyPrimitive, name = "Box", module = "graspq")]
pub struct PyBox;

#[pymethods]
impl PyBox {
    #[new]
    fn new(
        center: &Bound<'_, PyAny>,
        half_extents: &Bound<'_, PyAny>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let h = fixed::<3>(half_extents, "half_extents")?;
        let s = py(gm::Cuboid::new(point3(center, "center")?, h))?;
        Ok(PyClassInitializer::from(PyPrimitive {
            inner: gm::Primitive::Cuboid(s),
        })
        .add_subclass(PyBox))
    }
}

/// Adds the primitive classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPrimitive>()?;
    m.add_class::<PySphere>()?;
    m.add_class::<PyEllipsoid>()?;
    m.add_class::<PyCylinder>()?;
    m.add_class::<PyBox>()?;
    Ok(())
}
