//! Pickling and `copy` of every graspq class: results come back from a
//! `multiprocessing` pool or a Dask task as objects, and a notebook can cache them.
//!
//! Each class's `__reduce__` returns `(graspq._pickle._rebuild, (name, state))`: `name` is the
//! class's name and `state` a tuple of plain Python values (floats, ints, lists, other graspq
//! objects), so a pickle holds no Rust layout and `copy.copy` / `copy.deepcopy` work through the
//! same protocol. [`rebuild`] turns `(name, state)` back into the object, bit for bit: result
//! classes from their fields, `Contact`, `Grasp`, the primitives from their exact inner values,
//! `Mesh` from its vertices and faces, a `FixtureResult` (and its rows) by re-running the
//! deterministic search on its recorded inputs.
use crate::convert::shape_error;
use crate::errors::{error, py};
use crate::mesh::PyMesh;
use crate::primitive::{PyBox, PyCylinder, PyEllipsoid, PyPrimitive, PySphere};
use crate::wrench::{AnyContact, AnyGrasp, PyContact, PyGrasp};
use graspq_core::GraspqError;
use graspq_core::mesh as gm;
use graspq_core::wrench as w;
use nalgebra::{Matrix3, Rotation3, Vector2, Vector3};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};

/// `(graspq._pickle._rebuild, (name, state))`, the value of a `__reduce__`.
pub(crate) fn reduce<'py, S>(
    py_: Python<'py>,
    name: &str,
    state: S,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)>
where
    S: IntoPyObject<'py>,
{
    let state = state.into_bound_py_any(py_)?;
    let rebuild = py_.import("graspq._pickle")?.getattr("_rebuild")?;
    let args = PyTuple::new(py_, [PyString::new(py_, name).into_any(), state])?;
    Ok((rebuild, args))
}

/// `__reduce__` and `from_state` for a class whose fields are all plain values: the state is the
/// tuple of `$field`s in order, each converted by pyo3 (`$fty` is the type it is read back as).
macro_rules! picklable {
    ($ty:ident, $name:literal, $($field:ident: $fty:ty),+ $(,)?) => {
        #[pyo3::pymethods]
        impl $ty {
            fn __reduce__<'py>(
                &self,
                py_: pyo3::Python<'py>,
            ) -> pyo3::PyResult<(
                pyo3::Bound<'py, pyo3::PyAny>,
                pyo3::Bound<'py, pyo3::types::PyTuple>,
            )> {
                crate::pickle::reduce(py_, $name, ($(self.$field.clone(),)+))
            }
        }

        impl $ty {
            /// The object of a pickled `state` (see `crate::pickle`).
            pub(crate) fn from_state(
                state: &pyo3::Bound<'_, pyo3::PyAny>,
            ) -> pyo3::PyResult<Self> {
                let ($($field,)+): ($($fty,)+) = state.extract()?;
                Ok($ty { $($field),+ })
            }
        }
    };
}
pub(crate) use picklable;

/// The object pickled as `(name, state)` by a `__reduce__` of this crate.
#[pyfunction]
#[pyo3(name = "_rebuild")]
fn rebuild(py_: Python<'_>, name: &str, state: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
    fn new<T: pyo3::PyClass + Into<PyClassInitializer<T>>>(
        py_: Python<'_>,
        v: PyResult<T>,
    ) -> PyResult<Py<PyAny>> {
        Ok(Py::new(py_, v?)?.into_any())
    }
    match name {
        "Contact" => new(py_, PyContact::from_state(state)),
        "Grasp" => new(py_, PyGrasp::from_state(state)),
        "Distance" => new(py_, crate::wrench::PyDistance::from_state(state)),
        "Ray" => new(py_, crate::forces::PyRay::from_state(state)),
        "ContactForces" => new(py_, crate::forces::PyContactForces::from_state(state)),
        "TaskScale" => new(py_, crate::task::PyTaskScale::from_state(state)),
        "RobustQuality" => new(py_, crate::friction::PyRobustQuality::from_state(state)),
        "Score" => new(py_, crate::score::PyScore::from_state(state)),
        "ScoreBatch" => new(py_, crate::score::PyScoreBatch::from_state(state)),
        "Trial" => new(py_, crate::search::PyTrial::from_state(state)),
        "SearchResult" => new(py_, crate::search::PySearchResult::from_state(state)),
        "Mesh" => new(py_, PyMesh::from_state(py_, state)),
        "Primitive" => primitive_of(py_, state),
        "PrincipalStiffness" | "StiffnessQuality" | "MaxDeflection" => {
            crate::stiffness::from_state(py_, name, state)
        }
        "FixtureResult" | "FixtureRow" => crate::fixture::from_state(py_, name, state),
        _ => Err(error(GraspqError::unknown_name(
            "pickled class",
            name,
            &[
                "Contact",
                "Grasp",
                "Distance",
                "Ray",
                "ContactForces",
                "TaskScale",
                "RobustQuality",
                "Score",
                "ScoreBatch",
                "Trial",
                "SearchResult",
                "Mesh",
                "Primitive",
                "PrincipalStiffness",
                "StiffnessQuality",
                "MaxDeflection",
                "FixtureResult",
                "FixtureRow",
            ],
        ))),
    }
}

/// Adds `_rebuild` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(rebuild, m)?)?;
    Ok(())
}

/// A contact's state: `(point, normal, tangent or None, model, mu, mu_s)`, 2 or 3 coordinates.
type ContactState = (Vec<f64>, Vec<f64>, Option<Vec<f64>>, String, f64, f64);

pub(crate) fn model_name(m: &w::ContactModel) -> &'static str {
    match m {
        w::ContactModel::Fpc => "fpc",
        w::ContactModel::Pcwf { .. } => "pcwf",
        w::ContactModel::Sfcl { .. } => "sfcl",
        w::ContactModel::Sfce { .. } => "sfce",
    }
}

pub(crate) fn model_of(name: &str, mu: f64, mu_s: f64) -> PyResult<w::ContactModel> {
    Ok(match name {
        "fpc" => w::ContactModel::Fpc,
        "pcwf" => w::ContactModel::Pcwf { mu },
        "sfcl" => w::ContactModel::Sfcl { mu, mu_s },
        "sfce" => w::ContactModel::Sfce { mu, mu_s },
        _ => {
            return Err(error(GraspqError::unknown_name(
                "model",
                name,
                &["fpc", "pcwf", "sfcl", "sfce"],
            )));
        }
    })
}

fn contact_state(c: &AnyContact) -> ContactState {
    match c {
        AnyContact::Spatial(c) => (
            c.point.as_slice().to_vec(),
            c.normal.as_slice().to_vec(),
            Some(c.tangent.as_slice().to_vec()),
            model_name(&c.model).into(),
            c.model.mu(),
            c.model.mu_s(),
        ),
        AnyContact::Planar(c) => (
            c.point.as_slice().to_vec(),
            c.normal.as_slice().to_vec(),
            None,
            match c.model {
                w::PlanarModel::Fpc => "fpc",
                w::PlanarModel::Pcwf { .. } => "pcwf",
            }
            .into(),
            c.model.mu(),
            0.0,
        ),
    }
}

/// The contact of `contact_state`, field for field (no re-validation: it was valid).
fn contact_of(s: ContactState) -> PyResult<AnyContact> {
    let (p, n, t, model, mu, mu_s) = s;
    match (p.len(), n.len(), t) {
        (3, 3, Some(t)) if t.len() == 3 => Ok(AnyContact::Spatial(w::SpatialContact {
            point: Vector3::from_column_slice(&p),
            normal: Vector3::from_column_slice(&n),
            tangent: Vector3::from_column_slice(&t),
            model: model_of(&model, mu, mu_s)?,
        })),
        (2, 2, None) => Ok(AnyContact::Planar(w::PlanarContact {
            point: Vector2::from_column_slice(&p),
            normal: Vector2::from_column_slice(&n),
            model: match model_of(&model, mu, 0.0)? {
                w::ContactModel::Fpc => w::PlanarModel::Fpc,
                _ => w::PlanarModel::Pcwf { mu },
            },
        })),
        _ => Err(shape_error(
            "pickled contact",
            "2 or 3 coordinates",
            &[p.len()],
        )),
    }
}

#[pymethods]
impl PyContact {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        reduce(py_, "Contact", contact_state(&self.inner))
    }
}

impl PyContact {
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(PyContact {
            inner: contact_of(state.extract()?)?,
        })
    }
}

/// A grasp's state: its contacts and its frame (None: invariant; `(origin, length)`: classic).
type GraspState = (Vec<ContactState>, Option<(Vec<f64>, f64)>);

fn frame_state<const D: usize>(
    f: &w::TorqueFrame<nalgebra::SVector<f64, D>>,
) -> Option<(Vec<f64>, f64)> {
    match f {
        w::TorqueFrame::Invariant => None,
        w::TorqueFrame::Classic { origin, length } => Some((origin.as_slice().to_vec(), *length)),
    }
}

#[pymethods]
impl PyGrasp {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let state: GraspState = match &self.inner {
            AnyGrasp::Spatial(g) => (
                (g.contacts().iter())
                    .map(|c| contact_state(&AnyContact::Spatial(*c)))
                    .collect(),
                frame_state(&g.frame()),
            ),
            AnyGrasp::Planar(g) => (
                (g.contacts().iter())
                    .map(|c| contact_state(&AnyContact::Planar(*c)))
                    .collect(),
                frame_state(&g.frame()),
            ),
        };
        reduce(py_, "Grasp", state)
    }
}

impl PyGrasp {
    /// The grasp of the same contacts in the same frame (the constructor is deterministic).
    pub(crate) fn from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let (contacts, frame): GraspState = state.extract()?;
        let contacts = contacts
            .into_iter()
            .map(contact_of)
            .collect::<PyResult<Vec<_>>>()?;
        let planar = matches!(contacts.first(), Some(AnyContact::Planar(_)));
        let origin = frame.as_ref().map(|f| f.0.as_slice());
        let length = frame.as_ref().map(|f| f.1);
        let inner = if planar {
            let cs = (contacts.iter())
                .map(|c| match c {
                    AnyContact::Planar(p) => Ok(*p),
                    AnyContact::Spatial(_) => {
                        Err(shape_error("pickled grasp", "one dimension", &[]))
                    }
                })
                .collect::<PyResult<Vec<_>>>()?;
            let frame = w::TorqueFrame::from_options(origin, length);
            AnyGrasp::Planar(py(w::PlanarGrasp::new(cs, frame))?)
        } else {
            let cs = (contacts.iter())
                .map(|c| match c {
                    AnyContact::Spatial(s) => Ok(*s),
                    AnyContact::Planar(_) => {
                        Err(shape_error("pickled grasp", "one dimension", &[]))
                    }
                })
                .collect::<PyResult<Vec<_>>>()?;
            let frame = w::TorqueFrame::from_options(origin, length);
            AnyGrasp::Spatial(py(w::SpatialGrasp::new(cs, frame))?)
        };
        Ok(PyGrasp { inner })
    }
}

#[pymethods]
impl PyMesh {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let v: Vec<f64> = (self.inner.vertices().iter())
            .flat_map(|p| [p.x, p.y, p.z])
            .collect();
        let f: Vec<i64> = (self.inner.faces().iter())
            .flat_map(|t| t.map(i64::from))
            .collect();
        reduce(py_, "Mesh", (v, f))
    }
}

impl PyMesh {
    /// The mesh of the same vertices and faces (`Mesh::from_flat` is deterministic).
    pub(crate) fn from_state(py_: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let (v, f): (Vec<f64>, Vec<i64>) = state.extract()?;
        let inner = py(py_.detach(|| gm::Mesh::from_flat(&v, &f)))?;
        Ok(PyMesh { inner })
    }
}

/// A primitive's state: `(kind, center, shape values, rotation's 9 entries, column-major)`.
type PrimitiveState = (String, Vec<f64>, Vec<f64>, Vec<f64>);

#[pymethods]
impl PyPrimitive {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let rot = |r: &Rotation3<f64>| r.matrix().as_slice().to_vec();
        let c = |p: &nalgebra::Point3<f64>| p.coords.as_slice().to_vec();
        let state: PrimitiveState = match &self.inner {
            gm::Primitive::Sphere(s) => ("sphere".into(), c(&s.center), vec![s.radius], vec![]),
            gm::Primitive::Ellipsoid(s) => (
                "ellipsoid".into(),
                c(&s.center),
                s.semi_axes.as_slice().to_vec(),
                rot(&s.rotation),
            ),
            gm::Primitive::Cylinder(s) => (
                "cylinder".into(),
                c(&s.center),
                vec![s.radii.x, s.radii.y, s.y_range.0, s.y_range.1],
                rot(&s.rotation),
            ),
            gm::Primitive::Cuboid(s) => (
                "box".into(),
                c(&s.center),
                s.half_extents.as_slice().to_vec(),
                rot(&s.rotation),
            ),
        };
        reduce(py_, "Primitive", state)
    }
}

/// The `Sphere`, `Ellipsoid`, `Cylinder` or `Box` of a primitive's state, field for field.
pub(crate) fn primitive_of(py_: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
    let (kind, center, v, r): PrimitiveState = state.extract()?;
    let bad = || shape_error("pickled primitive", "its kind's values", &[v.len()]);
    if center.len() != 3 || !(r.is_empty() || r.len() == 9) {
        return Err(bad());
    }
    let center = nalgebra::Point3::from_slice(&center);
    let rotation = if r.is_empty() {
        Rotation3::identity()
    } else {
        Rotation3::from_matrix_unchecked(Matrix3::from_column_slice(&r))
    };
    let base = |inner| PyClassInitializer::from(PyPrimitive { inner });
    Ok(match (kind.as_str(), v.len()) {
        ("sphere", 1) => Py::new(
            py_,
            base(gm::Primitive::Sphere(gm::Sphere {
                center,
                radius: v[0],
            }))
            .add_subclass(PySphere),
        )?
        .into_any(),
        ("ellipsoid", 3) => Py::new(
            py_,
            base(gm::Primitive::Ellipsoid(gm::Ellipsoid {
                center,
                semi_axes: Vector3::from_column_slice(&v),
                rotation,
            }))
            .add_subclass(PyEllipsoid),
        )?
        .into_any(),
        ("cylinder", 4) => Py::new(
            py_,
            base(gm::Primitive::Cylinder(gm::Cylinder {
                center,
                radii: Vector2::new(v[0], v[1]),
                y_range: (v[2], v[3]),
                rotation,
            }))
            .add_subclass(PyCylinder),
        )?
        .into_any(),
        ("box", 3) => Py::new(
            py_,
            base(gm::Primitive::Cuboid(gm::Cuboid {
                center,
                half_extents: Vector3::from_column_slice(&v),
                rotation,
            }))
            .add_subclass(PyBox),
        )?
        .into_any(),
        _ => return Err(bad()),
    })
}
