//! Bindings of `graspq_core::mesh`'s triangle meshes: `graspq.Mesh` from files or
//! trimesh-style arrays, its mass properties, surface sampling, projection and ray casting.
use crate::convert::{
    Int, array, flat, indices, matrix, points_of, rows, shape_error, stack, try_stack, vec1,
};
use crate::errors::py;
use crate::run::interruptible;
use graspq_core::mesh as gm;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

/// Two `(n, 3)` arrays (points and normals).
type Pair2<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);
/// A point and a normal.
type Pair1<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// A 3-vector argument as a point.
pub(crate) fn point3(obj: &Bound<'_, PyAny>, item: &str) -> PyResult<nalgebra::Point3<f64>> {
    Ok(crate::convert::fixed::<3>(obj, item)?.into())
}

/// Surface points as `(points (n, 3), inward normals (n, 3))`.
fn surface_arrays<'py>(py_: Python<'py>, s: &[gm::SurfacePoint]) -> PyResult<Pair2<'py>> {
    Ok((
        try_stack(py_, "points", s.len(), s.iter().map(|x| x.point.coords))?,
        try_stack(py_, "normals", s.len(), s.iter().map(|x| x.normal))?,
    ))
}

/// A closed triangle mesh of a solid object.
///
/// `Mesh(vertices, faces)` takes an `(n, 3)` float array and an `(m, 3)` integer array —
/// exactly trimesh's `mesh.vertices` and `mesh.faces` (int64) — and `Mesh.load(path)` reads
/// OBJ or STL (ASCII or binary). Meshes must be closed, manifold and consistently oriented.
#[pyclass(frozen, name = "Mesh", module = "graspq")]
pub struct PyMesh {
    pub(crate) inner: gm::Mesh,
}

#[pymethods]
impl PyMesh {
    #[new]
    fn new(
        py_: Python<'_>,
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let (_, _, v) = rows(vertices, "vertices", &[3])?;
        let f = indices(faces, "faces")?;
        if f.shape.len() != 2 || f.shape[1] != 3 {
            return Err(shape_error("faces", "(m, 3) integers", &f.shape));
        }
        let fi: Vec<i64> = f.data.iter().map(|&x| x as i64).collect();
        let inner = py(py_.detach(|| gm::Mesh::from_flat(&v, &fi)))?;
        Ok(PyMesh { inner })
    }

    /// Loads an OBJ or STL file.
    #[staticmethod]
    fn load(py_: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        Ok(PyMesh {
            inner: py(py_.detach(|| gm::Mesh::load(&path)))?,
        })
    }

    /// Vertex positions `(n, 3)`.
    #[getter]
    fn vertices<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        stack(py_, self.inner.vertices().iter().map(|p| p.coords))
    }

    /// Triangles `(m, 3)` (int64, outward oriented).
    #[getter]
    fn faces<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        let f = self.inner.faces();
        let data: Vec<i64> = f.iter().flat_map(|t| t.map(i64::from)).collect();
        matrix(py_, f.len(), 3, data)
    }

    /// Centre of mass of the uniform solid `(3,)`.
    #[getter]
    fn center_of_mass<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = self.inner.center_of_mass();
        vec1(py_, vec![c.x, c.y, c.z])
    }

    /// Convex hull vertices `(h, 3)`.
    #[getter]
    fn hull_vertices<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        stack(py_, self.inner.hull_vertices().iter().map(|p| p.coords))
    }

    /// Enclosed volume.
    #[getter]
    fn volume(&self) -> f64 {
        self.inner.volume()
    }

    /// Surface area.
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area()
    }

    /// Greatest distance from the centre of mass to the surface (GraspIt!'s torque scale).
    #[getter]
    fn max_radius(&self) -> f64 {
        self.inner.max_radius()
    }

    /// Smallest enclosing sphere: `(center, radius)`.
    #[getter]
    fn bounding_sphere<'py>(&self, py_: Python<'py>) -> (Bound<'py, PyArray1<f64>>, f64) {
        let s = self.inner.bounding_sphere();
        (
            vec1(py_, vec![s.center.x, s.center.y, s.center.z]),
            s.radius,
        )
    }

    /// `n` area-weighted surface samples: `(points (n, 3), inward normals (n, 3))`; `n` at
    /// most 10 000 000 (`ResourceLimitError` beyond).
    #[pyo3(signature = (n, seed=Int::from(0)))]
    #[pyo3(text_signature = "($self, n, seed=0)")]
    fn sample_contacts<'py>(&self, py_: Python<'py>, n: Int, seed: Int) -> PyResult<Pair2<'py>> {
        let (n, seed) = (n.count("n")?, seed.seed("seed")?);
        let s = py(interruptible(py_, |c| {
            self.inner.sample_contacts_with(n, seed, c)
        })?)?;
        surface_arrays(py_, &s)
    }

    /// Up to `n` antipodal pairs within friction `mu`: `(points (k, 2, 3), normals (k, 2, 3))`;
    /// `n` at most 100 000.
    #[pyo3(signature = (n, mu, seed=Int::from(0)))]
    #[pyo3(text_signature = "($self, n, mu, seed=0)")]
    fn sample_antipodal<'py>(
        &self,
        py_: Python<'py>,
        n: Int,
        mu: f64,
        seed: Int,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let (n, seed) = (n.count("n")?, seed.seed("seed")?);
        let pairs = py(interruptible(py_, |_| {
            self.inner.sample_antipodal(n, mu, seed)
        })?)?;
        let k = pairs.len();
        let p = flat(
            pairs
                .iter()
                .flat_map(|x| [x.a.point.coords, x.b.point.coords]),
        );
        let q = flat(pairs.iter().flat_map(|x| [x.a.normal, x.b.normal]));
        Ok((
            array(py_, &[k, 2, 3], p).into_any(),
            array(py_, &[k, 2, 3], q).into_any(),
        ))
    }

    /// Closest surface points and inward normals of `points (n, 3)`.
    fn project<'py>(&self, py_: Python<'py>, points: &Bound<'py, PyAny>) -> PyResult<Pair2<'py>> {
        let (_, _, data) = rows(points, "points", &[3])?;
        let pts = points_of(&data);
        let r = py(py_.detach(|| self.inner.project_many(&pts)))?;
        surface_arrays(py_, &r)
    }

    /// First hit of the ray `origin + s·direction`: `(point, inward normal)` or `None`.
    fn cast_ray<'py>(
        &self,
        py_: Python<'py>,
        origin: &Bound<'py, PyAny>,
        direction: &Bound<'py, PyAny>,
    ) -> PyResult<Option<Pair1<'py>>> {
        let o = point3(origin, "origin")?;
        let d = crate::convert::fixed::<3>(direction, "direction")?;
        Ok(py(self.inner.cast_ray(&o, &d))?.map(|h| {
            (
                vec1(py_, vec![h.point.x, h.point.y, h.point.z]),
                vec1(py_, vec![h.normal.x, h.normal.y, h.normal.z]),
            )
        }))
    }

    fn __repr__(&self) -> String {
        format!(
            "Mesh(vertices={}, faces={}, volume={})",
            self.inner.vertices().len(),
            self.inner.faces().len(),
            self.inner.volume()
        )
    }
}

/// Adds `Mesh` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMesh>()
}
