//! Bindings of `graspq_core::mesh` and `graspq_core::grasp_search`: meshes (from files or
//! trimesh-style arrays), analytic primitives with contact frames, scoring on objects (single
//! and GIL-free batch) and grasp search.
use crate::convert::{
    Int, array, dense, fixed, flat, indices, matrix, points_of, rows, shape_error, stack, vec1,
    vector,
};
use crate::errors::{error, py};
use crate::run::interruptible;
use graspq_core::GraspqError;
use graspq_core::grasp_search as gs;
use graspq_core::mesh::{self as gm, Surface};
use graspq_core::wrench as w;
use nalgebra::{Point3, Vector3};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::str::FromStr;

/// Two `(n, 3)` arrays (points and normals).
type Pair2<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);
/// A point and a normal.
type Pair1<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);
/// A frame `(r, n, o, t)`.
type Frame4<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
);

fn point3(obj: &Bound<'_, PyAny>, item: &str) -> PyResult<Point3<f64>> {
    Ok(fixed::<3>(obj, item)?.into())
}

/// Surface points as `(points (n, 3), inward normals (n, 3))`.
fn surface_arrays<'py>(py_: Python<'py>, s: &[gm::SurfacePoint]) -> Pair2<'py> {
    (
        stack(py_, s.iter().map(|x| x.point.coords)),
        stack(py_, s.iter().map(|x| x.normal)),
    )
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
        Ok(surface_arrays(py_, &s))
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
        Ok(surface_arrays(py_, &r))
    }

    /// First hit of the ray `origin + s·direction`: `(point, inward normal)` or `None`.
    fn cast_ray<'py>(
        &self,
        py_: Python<'py>,
        origin: &Bound<'py, PyAny>,
        direction: &Bound<'py, PyAny>,
    ) -> PyResult<Option<Pair1<'py>>> {
        let o = point3(origin, "origin")?;
        let d = fixed::<3>(direction, "direction")?;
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

/// An analytic primitive (sphere, ellipsoid, cylinder, box) with contact frames.
#[pyclass(frozen, subclass, name = "Primitive", module = "graspq")]
pub struct PyPrimitive {
    pub(crate) inner: gm::Primitive,
}

fn frames_to_py<'py>(
    py_: Python<'py>,
    frames: &[gm::ContactFrame],
    single: bool,
) -> (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
) {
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
        let a = dense(params)?;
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

    /// A closed triangle mesh of the solid (`resolution` at most 1024).
    #[pyo3(signature = (resolution=Int::from(32)))]
    #[pyo3(text_signature = "($self, resolution=32)")]
    fn to_mesh(&self, resolution: Int) -> PyResult<PyMesh> {
        Ok(PyMesh {
            inner: py(self.inner.to_mesh(resolution.count("resolution")?))?,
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

fn model_of(kind: &str, mu: f64, mu_s: f64) -> PyResult<w::ContactModel> {
    Ok(py(w::BatchContact::from_str(kind))?.spatial_model(mu, mu_s))
}

fn geometry_of(object: &Bound<'_, PyAny>) -> PyResult<gs::ObjectGeometry> {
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

fn score_dict<'py>(py_: Python<'py>, s: &gs::GraspScore) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py_);
    if let Some(p) = &s.invariant {
        d.set_item("w1", p.w1.d)?;
        d.set_item("wm", p.wm.d)?;
        d.set_item("force_closure", p.w1.force_closure)?;
    }
    if let Some(p) = &s.graspit {
        d.set_item("w1_graspit", p.w1.d)?;
        d.set_item("wm_graspit", p.wm.d)?;
    }
    if s.stiffness.is_some() {
        d.set_item("q", s.q())?;
    }
    Ok(d)
}

/// Scores one grasp on `object` (a Mesh or primitive): `{"w1", "wm", "force_closure",
/// "w1_graspit", "wm_graspit", "q"}` — ZQ distances in the invariant frame and in GraspIt!'s
/// (centre of mass, max radius), and LBR's `Q` for linear springs `kn`, `kt`. `tol` (in
/// (0, 1); None = 1e-10) is the distances' certificate width, as in `Grasp.distance`: the
/// values are polished afterwards, so a loose `tol` mainly saves time.
#[pyfunction]
#[pyo3(signature = (object, points, normals, contact="pcwf", mu=0.5, mu_s=0.0, kn=1.0, kt=1.0, stiffness=true, tol=None))]
#[allow(clippy::too_many_arguments)]
fn score<'py>(
    py_: Python<'py>,
    object: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    contact: &str,
    mu: f64,
    mu_s: f64,
    kn: f64,
    kt: f64,
    stiffness: bool,
    tol: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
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
    score_dict(py_, &s)
}

/// Scores `B` grasps of `m` contacts on one object (`points`, `normals` of shape `(B, m, 3)`)
/// on all cores with the GIL released: a dict of `(B,)` arrays with the keys of `score`
/// (`tol` as there).
#[pyfunction]
#[pyo3(signature = (object, points, normals, contact="pcwf", mu=0.5, mu_s=0.0, kn=1.0, kt=1.0, stiffness=true, tol=None))]
#[allow(clippy::too_many_arguments)]
fn score_batch<'py>(
    py_: Python<'py>,
    object: &Bound<'py, PyAny>,
    points: &Bound<'py, PyAny>,
    normals: &Bound<'py, PyAny>,
    contact: &str,
    mu: f64,
    mu_s: f64,
    kn: f64,
    kt: f64,
    stiffness: bool,
    tol: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let geo = geometry_of(object)?;
    let a = dense(points)?;
    let b = dense(normals)?;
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
    let scores = py(interruptible(py_, |c| {
        let grasps = (0..bn)
            .map(|g| {
                let span = g * m * 3..(g + 1) * m * 3;
                contacts_from(&a.data[span.clone()], &b.data[span], model)
                    .map_err(|e| e.in_grasp(g))
            })
            .collect::<graspq_core::Result<Vec<_>>>()?;
        gs::score_batch_checked(&geo, &grasps, &opts, c)
    })?)?;
    let col = |f: &dyn Fn(&gs::GraspScore) -> f64| vec1(py_, scores.iter().map(f).collect());
    let d = PyDict::new(py_);
    d.set_item("w1", col(&|s| s.invariant.map_or(f64::NAN, |p| p.w1.d)))?;
    d.set_item("wm", col(&|s| s.invariant.map_or(f64::NAN, |p| p.wm.d)))?;
    d.set_item(
        "w1_graspit",
        col(&|s| s.graspit.map_or(f64::NAN, |p| p.w1.d)),
    )?;
    d.set_item(
        "wm_graspit",
        col(&|s| s.graspit.map_or(f64::NAN, |p| p.wm.d)),
    )?;
    if stiffness {
        d.set_item("q", col(&|s| s.q()))?;
    }
    Ok(d)
}

/// The search criterion; `object` (None: no object was given) is needed only for `Q`.
fn criterion_of(
    criterion: &str,
    object: Option<&Bound<'_, PyAny>>,
    kn: f64,
    kt: f64,
) -> PyResult<gs::SearchCriterion> {
    match criterion.to_ascii_lowercase().as_str() {
        "q" | "stiffness" => Ok(gs::SearchCriterion::Stiffness {
            kn,
            kt,
            object: geometry_of(object.ok_or_else(|| {
                error(GraspqError::Empty {
                    item: "object".into(),
                    min: 1,
                })
            })?)?,
        }),
        c => Ok(gs::SearchCriterion::Distance {
            criterion: w::Criterion::from_str(c).map_err(|_| {
                error(GraspqError::unknown_name(
                    "criterion",
                    criterion,
                    &["w1", "wm", "q"],
                ))
            })?,
            frame: w::TorqueFrame::Invariant,
        }),
    }
}

/// Searches for the best grasp.
///
/// * `object` a list of primitives (one per contact): search over surface parameters,
///   `initial` the flattened parameters, `bounds` `(P, 2)` (default: each primitive's natural
///   bounds).
/// * `object` a Mesh: contacts move along the surface, `initial` `(m, 3)` points.
///
/// `criterion` `"w1"`/`"wm"` (minimise `d`) or `"q"` (maximise LBR's `Q`). Returns a dict
/// `{"value", "params", "points", "normals", "history"}` (`value` is `d`, or `−Q`); each trial
/// of `history` is `{"start", "start_value", "params", "value", "evaluations", "screened",
/// "local_looks"}`: certified evaluations, line-search points rejected without one, and
/// gradient samples taken from a local look (parametric searches; 0 on meshes).
/// `local_look=False` certifies every point a parametric search evaluates (slower; e.g. as a
/// baseline).
#[pyfunction]
#[pyo3(signature = (object, contact_types, initial, bounds=None, criterion="w1", starts=Int::from(8), seed=Int::from(0), mu=0.5, mu_s=0.0, max_iter=Int::from(40), kn=1.0, kt=1.0, local_look=true))]
#[pyo3(
    text_signature = "(object, contact_types, initial, bounds=None, criterion=\"w1\", starts=8, seed=0, mu=0.5, mu_s=0.0, max_iter=40, kn=1.0, kt=1.0, local_look=True)"
)]
#[allow(clippy::too_many_arguments)]
fn optimize_grasp<'py>(
    py_: Python<'py>,
    object: &Bound<'py, PyAny>,
    contact_types: Vec<String>,
    initial: &Bound<'py, PyAny>,
    bounds: Option<&Bound<'py, PyAny>>,
    criterion: &str,
    starts: Int,
    seed: Int,
    mu: f64,
    mu_s: f64,
    max_iter: Int,
    kn: f64,
    kt: f64,
    local_look: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let starts = starts.count("starts")?;
    let seed = seed.seed("seed")?;
    let max_iter = max_iter.count("max_iter")?;
    let models = contact_types
        .iter()
        .map(|k| model_of(k, mu, mu_s))
        .collect::<PyResult<Vec<_>>>()?;
    let result = if let Ok(mesh) = object.cast::<PyMesh>() {
        let (_, _, p) = rows(initial, "initial", &[3])?;
        let opts = gs::SearchOptions {
            criterion: criterion_of(criterion, Some(object), kn, kt)?,
            starts,
            seed,
            max_iter,
            ..Default::default()
        };
        let pts = points_of::<3>(&p);
        let m = &mesh.get().inner;
        py(interruptible(py_, |c| {
            let opts = gs::SearchOptions {
                control: c.clone(),
                ..opts
            };
            gs::optimize_on_mesh(m, &models, &pts, &opts)
        })?)?
    } else {
        let list = object.cast::<PyList>().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(
                "object must be a graspq.Mesh or a list of primitives",
            )
        })?;
        if list.len() != models.len() {
            return Err(shape_error(
                "contact_types",
                &format!("({},) like object", list.len()),
                &[models.len()],
            ));
        }
        let prims = list
            .iter()
            .map(|o| {
                o.cast::<PyPrimitive>()
                    .map(|p| p.get().inner.clone())
                    .map_err(|_| {
                        pyo3::exceptions::PyTypeError::new_err("object entries must be primitives")
                    })
            })
            .collect::<PyResult<Vec<_>>>()?;
        let x0 = vector(initial, "initial", None)?;
        let total: usize = prims.iter().map(|p| p.param_count()).sum();
        let b: Vec<(f64, f64)> = match bounds {
            Some(b) => {
                let (n, _, d) = rows(b, "bounds", &[2])?;
                if n != total {
                    return Err(shape_error("bounds", &format!("({total}, 2)"), &[n, 2]));
                }
                d.chunks_exact(2).map(|c| (c[0], c[1])).collect()
            }
            None => prims.iter().flat_map(|p| p.param_bounds()).collect(),
        };
        let mut off = 0;
        let contacts: Vec<gs::ParamContact> = prims
            .into_iter()
            .zip(&models)
            .map(|(surface, model)| {
                let k = surface.param_count();
                let c = gs::ParamContact {
                    bounds: b[off..off + k].to_vec(),
                    surface,
                    model: *model,
                };
                off += k;
                c
            })
            .collect();
        // Q needs the whole object: the assembly of all the primitives.
        let crit = match criterion.to_ascii_lowercase().as_str() {
            "q" | "stiffness" => gs::SearchCriterion::Stiffness {
                kn,
                kt,
                object: py(gs::ObjectGeometry::of_primitives(
                    &contacts
                        .iter()
                        .map(|c| c.surface.clone())
                        .collect::<Vec<_>>(),
                ))?,
            },
            _ => criterion_of(criterion, None, kn, kt)?,
        };
        let opts = gs::SearchOptions {
            criterion: crit,
            starts,
            seed,
            max_iter,
            local_look,
            ..Default::default()
        };
        py(interruptible(py_, |c| {
            let opts = gs::SearchOptions {
                control: c.clone(),
                ..opts
            };
            gs::optimize_parametric(&contacts, &x0, &opts)
        })?)?
    };
    let d = PyDict::new(py_);
    let best = result.best_trial();
    d.set_item("value", best.value)?;
    d.set_item("params", vec1(py_, best.params.clone()))?;
    d.set_item(
        "points",
        stack(py_, result.frames.iter().map(|f| f.r.coords)),
    )?;
    d.set_item("normals", stack(py_, result.frames.iter().map(|f| f.n)))?;
    let hist = PyList::empty(py_);
    for t in &result.history {
        let h = PyDict::new(py_);
        h.set_item("start", vec1(py_, t.start.clone()))?;
        h.set_item("start_value", t.start_value)?;
        h.set_item("params", vec1(py_, t.params.clone()))?;
        h.set_item("value", t.value)?;
        h.set_item("evaluations", t.evaluations)?;
        h.set_item("screened", t.screened)?;
        h.set_item("local_looks", t.local_looks)?;
        hist.append(h)?;
    }
    d.set_item("history", hist)?;
    Ok(d)
}

/// Adds the mesh classes and functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMesh>()?;
    m.add_class::<PyPrimitive>()?;
    m.add_class::<PySphere>()?;
    m.add_class::<PyEllipsoid>()?;
    m.add_class::<PyCylinder>()?;
    m.add_class::<PyBox>()?;
    m.add_function(wrap_pyfunction!(score, m)?)?;
    m.add_function(wrap_pyfunction!(score_batch, m)?)?;
    m.add_function(wrap_pyfunction!(optimize_grasp, m)?)?;
    Ok(())
}
