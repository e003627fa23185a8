//! Bindings of `graspq_core::stiffness` (LBR): stiffness models, the frame change, principal
//! stiffnesses, `Q` and the maximal deflection. Planar or spatial is decided by the shapes
//! (`(n, 2)` points / a 3×3 `K` ⇒ planar, `(n, 3)` / 6×6 ⇒ spatial); all mathematics is in the core.
use crate::convert::{
    fixed, flat, matrix, matrix_of, points_of, rows, scalar_or_vector, shape_error, square, vec1,
    vectors_of,
};
use crate::errors::py;
use graspq_core::geometry::{PlanarFrameChange, SpatialFrameChange};
use graspq_core::stiffness as st;
use nalgebra::{Matrix2, Matrix3, Point2, Vector2};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A validated stiffness matrix read from numpy: planar (3×3) or spatial (6×6).
enum Stiffness {
    Planar(st::PlanarStiffness),
    Spatial(Box<st::SpatialStiffness>),
}

fn read_k(k: &Bound<'_, PyAny>) -> PyResult<Stiffness> {
    let (n, data) = square(k, "K", &[3, 6])?;
    Ok(if n == 3 {
        Stiffness::Planar(py(st::PlanarStiffness::from_row_slice(&data))?)
    } else {
        Stiffness::Spatial(Box::new(py(st::SpatialStiffness::from_row_slice(&data))?))
    })
}

fn contact_model(
    py_: Python<'_>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    kn: &Bound<'_, PyAny>,
    kt: Option<&Bound<'_, PyAny>>,
    kn_name: &str,
) -> PyResult<Py<PyArray2<f64>>> {
    let (n, d, p) = rows(points, "points", &[2, 3])?;
    let (m, _, nr) = rows(normals, "normals", &[d])?;
    if m != n {
        return Err(shape_error("normals", &format!("({n}, {d})"), &[m, d]));
    }
    let kn = scalar_or_vector(kn, kn_name, n)?;
    let kt = kt.map(|k| scalar_or_vector(k, "kt", n)).transpose()?;
    if d == 2 {
        let (ps, ns) = (points_of::<2>(&p), vectors_of::<2>(&nr));
        let k = match &kt {
            Some(kt) => st::planar_spring_stiffness(&ps, &ns, &kn, kt),
            None => st::planar_frictionless_stiffness(&ps, &ns, &kn),
        };
        Ok(matrix_of(py_, &py(k)?).unbind())
    } else {
        let (ps, ns) = (points_of::<3>(&p), vectors_of::<3>(&nr));
        let k = match &kt {
            Some(kt) => st::spatial_spring_stiffness(&ps, &ns, &kn, kt),
            None => st::spatial_frictionless_stiffness(&ps, &ns, &kn),
        };
        Ok(matrix_of(py_, &py(k)?).unbind())
    }
}

/// Linear-spring grasp stiffness `Σ k_n φφᵀ + k_t ψψᵀ` (LBR Example 1; two tangents in 3-D).
#[pyfunction]
#[pyo3(signature = (points, normals, kn, kt))]
fn spring_stiffness(
    py_: Python<'_>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    kn: &Bound<'_, PyAny>,
    kt: &Bound<'_, PyAny>,
) -> PyResult<Py<PyArray2<f64>>> {
    contact_model(py_, points, normals, kn, Some(kt), "kn")
}

/// Frictionless grasp stiffness `Σ k_i w_i w_iᵀ` (LBR Lemma 5 form).
#[pyfunction]
#[pyo3(signature = (points, normals, k))]
fn frictionless_stiffness(
    py_: Python<'_>,
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    k: &Bound<'_, PyAny>,
) -> PyResult<Py<PyArray2<f64>>> {
    contact_model(py_, points, normals, k, None, "k")
}

/// Hertz normal contact stiffness `k = (6 E*² R F)^{1/3}` of two bodies at preload `F`.
#[pyfunction]
#[pyo3(signature = (preload, young1, poisson1, radius1, young2, poisson2, radius2=f64::INFINITY))]
#[allow(clippy::too_many_arguments)]
fn hertz_stiffness(
    preload: f64,
    young1: f64,
    poisson1: f64,
    radius1: f64,
    young2: f64,
    poisson2: f64,
    radius2: f64,
) -> PyResult<f64> {
    let b1 = st::HertzBody {
        young_modulus: young1,
        poisson_ratio: poisson1,
        radius: radius1,
    };
    let b2 = st::HertzBody {
        young_modulus: young2,
        poisson_ratio: poisson2,
        radius: radius2,
    };
    py(st::hertz_normal_stiffness(preload, &b1, &b2))
}

/// LBR Lemma 3: `K = diag(Σ k_i n_i n_iᵀ, f_T (2aζ + r))` at the concurrency point.
#[pyfunction]
#[pyo3(signature = (edge_points, normals, k, f_total, finger_radius=0.0))]
fn three_finger_stiffness(
    py_: Python<'_>,
    edge_points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    k: &Bound<'_, PyAny>,
    f_total: f64,
    finger_radius: f64,
) -> PyResult<Py<PyArray2<f64>>> {
    let (n, _, p) = rows(edge_points, "edge_points", &[2])?;
    if n != 3 {
        return Err(shape_error("edge_points", "(3, 2)", &[n, 2]));
    }
    let (m, _, nr) = rows(normals, "normals", &[2])?;
    if m != 3 {
        return Err(shape_error("normals", "(3, 2)", &[m, 2]));
    }
    let k = scalar_or_vector(k, "k", 3)?;
    let three = "three rows, checked above";
    let pts: [Point2<f64>; 3] = points_of(&p).try_into().expect(three);
    let ns: [Vector2<f64>; 3] = vectors_of(&nr).try_into().expect(three);
    let k: [f64; 3] = k.try_into().expect(three);
    let r = py(st::three_finger_polygon_stiffness(
        &pts,
        &ns,
        &k,
        f_total,
        finger_radius,
    ))?;
    Ok(matrix_of(py_, &r.matrix).unbind())
}

fn opt_square(obj: Option<&Bound<'_, PyAny>>, item: &str, n: usize) -> PyResult<Option<Vec<f64>>> {
    obj.map(|o| square(o, item, &[n]).map(|(_, d)| d))
        .transpose()
}

/// `K̄ = Tᵀ K T` (LBR eqs. 1, 3; spatial block `[R0 d_b]^ R_w`, see the README).
#[pyfunction]
#[pyo3(signature = (K, d_b, R_w=None, R0=None))]
#[allow(non_snake_case)]
fn transform_stiffness(
    py_: Python<'_>,
    K: &Bound<'_, PyAny>,
    d_b: &Bound<'_, PyAny>,
    R_w: Option<&Bound<'_, PyAny>>,
    R0: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyArray2<f64>>> {
    match read_k(K)? {
        Stiffness::Planar(k) => {
            let d = fixed::<2>(d_b, "d_b")?;
            let rw = opt_square(R_w, "R_w", 2)?
                .map_or_else(Matrix2::identity, |v| Matrix2::from_row_slice(&v));
            let r0 = opt_square(R0, "R0", 2)?
                .map_or_else(Matrix2::identity, |v| Matrix2::from_row_slice(&v));
            let t = py(PlanarFrameChange::new(d, rw, r0))?;
            Ok(matrix_of(py_, py(k.try_transform(&t))?.matrix()).unbind())
        }
        Stiffness::Spatial(k) => {
            let d = fixed::<3>(d_b, "d_b")?;
            let rw = opt_square(R_w, "R_w", 3)?
                .map_or_else(Matrix3::identity, |v| Matrix3::from_row_slice(&v));
            let r0 = opt_square(R0, "R0", 3)?
                .map_or_else(Matrix3::identity, |v| Matrix3::from_row_slice(&v));
            let t = py(SpatialFrameChange::new(d, rw, r0))?;
            Ok(matrix_of(py_, py(k.try_transform(&t))?.matrix()).unbind())
        }
    }
}

/// Principal stiffnesses of a grasp (LBR Definition 1, eq. 7, section III-B/C).
#[pyclass(module = "graspq", name = "PrincipalStiffness", frozen)]
struct PyPrincipal {
    /// 2 (planar) or 3 (spatial).
    #[pyo3(get)]
    dim: usize,
    sigma: Vec<f64>,
    sigma_directions: Vec<f64>,
    mu: Vec<f64>,
    omega: Vec<f64>,
    v: Vec<f64>,
    pitch: Vec<f64>,
    axis_point: Vec<f64>,
    semi_axes: [Vec<f64>; 4],
}

#[pymethods]
impl PyPrincipal {
    /// Principal translational stiffnesses (ascending).
    #[getter]
    fn sigma<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.sigma.clone())
    }
    /// Unit eigenvectors of K11 as rows, same order as `sigma`.
    #[getter]
    fn sigma_directions<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py_, self.dim, self.dim, self.sigma_directions.clone())
    }
    /// Principal rotational stiffnesses (ascending): shape (1,) planar, (3,) spatial.
    #[getter]
    fn mu<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.mu.clone())
    }
    /// Rotation directions: (1,) = [1.0] planar (about z), (3, 3) rows ω_i spatial.
    #[getter]
    fn omega<'py>(&self, py_: Python<'py>) -> Bound<'py, PyAny> {
        if self.dim == 2 {
            vec1(py_, self.omega.clone()).into_any()
        } else {
            matrix(py_, 3, 3, self.omega.clone()).into_any()
        }
    }
    /// `v_i = −K11⁻¹ K12 ω_i` as rows: (1, 2) planar, (3, 3) spatial.
    #[getter]
    fn v<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py_, self.mu.len(), self.dim, self.v.clone())
    }
    /// Pitches `v_i·ω_i` (zero in the plane).
    #[getter]
    fn pitch<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.pitch.clone())
    }
    /// A point on each rotational screw axis, as rows (planar: the centre of compliance).
    #[getter]
    fn axis_point<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py_, self.mu.len(), self.dim, self.axis_point.clone())
    }
    /// The centre of compliance (eq. 7; the planar `axis_point`), planar only; None in 3-D.
    #[getter]
    fn center<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        (self.dim == 2).then(|| vec1(py_, self.axis_point.clone()))
    }
    /// Energy-ellipsoid semi-axes (LBR III-C) as a dict of arrays.
    #[getter]
    fn energy_semi_axes<'py>(&self, py_: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py_);
        let names = [
            "twist_translation",
            "twist_rotation",
            "wrench_force",
            "wrench_torque",
        ];
        for (name, v) in names.iter().zip(&self.semi_axes) {
            d.set_item(name, vec1(py_, v.clone()))?;
        }
        Ok(d)
    }
    fn __repr__(&self) -> String {
        format!(
            "PrincipalStiffness(sigma={:?}, mu={:?})",
            self.sigma, self.mu
        )
    }
}

/// Principal stiffnesses of `K` (3×3 planar or 6×6 spatial; LBR Definition 1): `σ = eig K11`,
/// `μ = eig K_V` with `K_V = K22 − K12ᵀ K11⁻¹ K12`, the rotational screws `v_i = −K11⁻¹ K12 ω_i`
/// (section III-B), the planar centre of compliance (eq. 7) and the energy-ellipsoid semi-axes
/// (section III-C).
#[pyfunction]
#[pyo3(signature = (K))]
#[allow(non_snake_case)]
fn principal_stiffness(K: &Bound<'_, PyAny>) -> PyResult<PyPrincipal> {
    Ok(match read_k(K)? {
        Stiffness::Planar(k) => {
            let p = py(st::planar_principal(&k))?;
            let ax = p.energy_semi_axes();
            PyPrincipal {
                dim: 2,
                sigma: p.sigma.as_slice().to_vec(),
                sigma_directions: flat(p.sigma_directions),
                mu: vec![p.mu],
                omega: vec![1.0],
                v: vec![p.v.x, p.v.y],
                pitch: vec![0.0],
                axis_point: vec![p.center.x, p.center.y],
                semi_axes: [
                    ax.twist_translation.as_slice().to_vec(),
                    ax.twist_rotation.as_slice().to_vec(),
                    ax.wrench_force.as_slice().to_vec(),
                    ax.wrench_torque.as_slice().to_vec(),
                ],
            }
        }
        Stiffness::Spatial(k) => {
            let p = py(st::spatial_principal(&k))?;
            let ax = p.energy_semi_axes();
            PyPrincipal {
                dim: 3,
                sigma: p.sigma.as_slice().to_vec(),
                sigma_directions: flat(p.sigma_directions),
                mu: p.mu.as_slice().to_vec(),
                omega: flat(p.omega),
                v: flat(p.v),
                pitch: p.pitch.as_slice().to_vec(),
                axis_point: flat(p.axis_point.map(|q| q.coords)),
                semi_axes: [
                    ax.twist_translation.as_slice().to_vec(),
                    ax.twist_rotation.as_slice().to_vec(),
                    ax.wrench_force.as_slice().to_vec(),
                    ax.wrench_torque.as_slice().to_vec(),
                ],
            }
        }
    })
}

/// The stiffness quality measure of a grasp (LBR eqs. 8–9, Definition 2).
#[pyclass(module = "graspq", name = "StiffnessQuality", frozen)]
struct PyQuality {
    /// 2 (planar) or 3 (spatial).
    #[pyo3(get)]
    dim: usize,
    /// `Q = min(σ_min, μ_eq,min)`.
    #[pyo3(get)]
    q: f64,
    sigma: Vec<f64>,
    mu: Vec<f64>,
    mu_eq: Vec<f64>,
    rho_max: Vec<f64>,
    pitch: Vec<f64>,
    axis_point: Vec<f64>,
    /// `"translational"` or `"rotational"`: which term attains `Q`.
    #[pyo3(get)]
    limiting: &'static str,
    /// Index of the vertex setting each `rho_max`.
    #[pyo3(get)]
    farthest_vertex: Vec<usize>,
}

#[pymethods]
impl PyQuality {
    /// Principal translational stiffnesses (ascending).
    #[getter]
    fn sigma<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.sigma.clone())
    }
    /// Principal rotational stiffnesses (ascending): (1,) planar, (3,) spatial.
    #[getter]
    fn mu<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.mu.clone())
    }
    /// Equivalent rotational stiffnesses (eqs. 8, 9), same order as `mu`.
    #[getter]
    fn mu_eq<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.mu_eq.clone())
    }
    /// Greatest distance from each rotation's centre/axis to a vertex.
    #[getter]
    fn rho_max<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.rho_max.clone())
    }
    /// Pitches of the rotational screws (zero in the plane).
    #[getter]
    fn pitch<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.pitch.clone())
    }
    /// A point on each rotational screw axis, as rows (planar: the centre of compliance).
    #[getter]
    fn axis_point<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix(py_, self.mu.len(), self.dim, self.axis_point.clone())
    }
    /// The centre of compliance (the planar `axis_point`), else None.
    #[getter]
    fn center<'py>(&self, py_: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        (self.dim == 2).then(|| vec1(py_, self.axis_point.clone()))
    }
    fn __repr__(&self) -> String {
        format!(
            "StiffnessQuality(q={}, limiting='{}', sigma={:?}, mu_eq={:?})",
            self.q, self.limiting, self.sigma, self.mu_eq
        )
    }
}

/// The stiffness quality `Q = min(σ_min, μ_eq,min)` (LBR Definition 2) of the grasp with
/// stiffness `K` holding the object with `vertices` ((n, 2) or (n, 3), in the frame of `K`):
/// `μ_eq = μ / ρ_max²` (eq. 8) in the plane, `μ_i / (ρ_max,i² + pitch_i²)` (eq. 9) in space.
#[pyfunction]
#[pyo3(signature = (K, vertices))]
#[allow(non_snake_case)]
fn stiffness_quality(K: &Bound<'_, PyAny>, vertices: &Bound<'_, PyAny>) -> PyResult<PyQuality> {
    Ok(match read_k(K)? {
        Stiffness::Planar(k) => {
            let (_, _, v) = rows(vertices, "vertices", &[2])?;
            let q = py(st::planar_quality(&k, &points_of::<2>(&v)))?;
            PyQuality {
                dim: 2,
                q: q.q,
                sigma: q.sigma.as_slice().to_vec(),
                mu: vec![q.mu],
                mu_eq: vec![q.mu_eq],
                rho_max: vec![q.rho_max],
                pitch: vec![0.0],
                axis_point: vec![q.center.x, q.center.y],
                limiting: q.limiting.as_str(),
                farthest_vertex: vec![q.farthest_vertex],
            }
        }
        Stiffness::Spatial(k) => {
            let (_, _, v) = rows(vertices, "vertices", &[3])?;
            let q = py(st::spatial_quality(&k, &points_of::<3>(&v)))?;
            PyQuality {
                dim: 3,
                q: q.q,
                sigma: q.sigma.as_slice().to_vec(),
                mu: q.mu.as_slice().to_vec(),
                mu_eq: q.mu_eq.as_slice().to_vec(),
                rho_max: q.rho_max.as_slice().to_vec(),
                pitch: q.pitch.as_slice().to_vec(),
                axis_point: flat(q.axis_point.map(|p| p.coords)),
                limiting: q.limiting.as_str(),
                farthest_vertex: q.farthest_vertex.to_vec(),
            }
        }
    })
}

/// The largest displacement of any object vertex under a unit external wrench.
#[pyclass(module = "graspq", name = "MaxDeflection", frozen)]
struct PyDeflection {
    /// The maximal displacement.
    #[pyo3(get)]
    value: f64,
    /// Index of the vertex that moves most.
    #[pyo3(get)]
    vertex: usize,
    wrench: Vec<f64>,
    displacement: Vec<f64>,
}

#[pymethods]
impl PyDeflection {
    /// A unit wrench attaining it: (3,) planar `(f_x, f_y, τ)`, (6,) spatial `(f, τ)`.
    #[getter]
    fn wrench<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.wrench.clone())
    }
    /// That vertex's displacement under that wrench.
    #[getter]
    fn displacement<'py>(&self, py_: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py_, self.displacement.clone())
    }
    fn __float__(&self) -> f64 {
        self.value
    }
    fn __repr__(&self) -> String {
        format!(
            "MaxDeflection(value={}, vertex={})",
            self.value, self.vertex
        )
    }
}

/// `max over vertices p and unit wrenches w of ‖v + ω × p‖`, `(v, ω) = K⁻¹ w`.
#[pyfunction]
#[pyo3(signature = (K, vertices))]
#[allow(non_snake_case)]
fn max_deflection(K: &Bound<'_, PyAny>, vertices: &Bound<'_, PyAny>) -> PyResult<PyDeflection> {
    Ok(match read_k(K)? {
        Stiffness::Planar(k) => {
            let (_, _, v) = rows(vertices, "vertices", &[2])?;
            let d = py(st::planar_max_deflection(&k, &points_of::<2>(&v)))?;
            PyDeflection {
                value: d.value,
                vertex: d.vertex,
                wrench: d.wrench.as_slice().to_vec(),
                displacement: d.displacement.as_slice().to_vec(),
            }
        }
        Stiffness::Spatial(k) => {
            let (_, _, v) = rows(vertices, "vertices", &[3])?;
            let d = py(st::spatial_max_deflection(&k, &points_of::<3>(&v)))?;
            PyDeflection {
                value: d.value,
                vertex: d.vertex,
                wrench: d.wrench.as_slice().to_vec(),
                displacement: d.displacement.as_slice().to_vec(),
            }
        }
    })
}

/// Adds the stiffness functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(spring_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(frictionless_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(hertz_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(three_finger_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(transform_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(principal_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(stiffness_quality, m)?)?;
    m.add_function(wrap_pyfunction!(max_deflection, m)?)?;
    m.add_class::<PyPrincipal>()?;
    m.add_class::<PyQuality>()?;
    m.add_class::<PyDeflection>()?;
    Ok(())
}

crate::pickle::picklable!(
    PyPrincipal,
    "PrincipalStiffness",
    dim: usize,
    sigma: Vec<f64>,
    sigma_directions: Vec<f64>,
    mu: Vec<f64>,
    omega: Vec<f64>,
    v: Vec<f64>,
    pitch: Vec<f64>,
    axis_point: Vec<f64>,
    semi_axes: [Vec<f64>; 4],
);
crate::pickle::picklable!(
    PyDeflection,
    "MaxDeflection",
    value: f64,
    vertex: usize,
    wrench: Vec<f64>,
    displacement: Vec<f64>,
);

/// A `StiffnessQuality`'s fields in order (`limiting` as its name).
type QualityState = (
    usize,
    f64,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    String,
    Vec<usize>,
);

#[pymethods]
impl PyQuality {
    fn __reduce__<'py>(
        &self,
        py_: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, pyo3::types::PyTuple>)> {
        let state: QualityState = (
            self.dim,
            self.q,
            self.sigma.clone(),
            self.mu.clone(),
            self.mu_eq.clone(),
            self.rho_max.clone(),
            self.pitch.clone(),
            self.axis_point.clone(),
            self.limiting.into(),
            self.farthest_vertex.clone(),
        );
        crate::pickle::reduce(py_, "StiffnessQuality", state)
    }
}

/// The `PrincipalStiffness`, `StiffnessQuality` or `MaxDeflection` of a pickled state.
pub(crate) fn from_state(
    py_: Python<'_>,
    name: &str,
    state: &Bound<'_, PyAny>,
) -> PyResult<Py<PyAny>> {
    Ok(match name {
        "PrincipalStiffness" => Py::new(py_, PyPrincipal::from_state(state)?)?.into_any(),
        "MaxDeflection" => Py::new(py_, PyDeflection::from_state(state)?)?.into_any(),
        _ => {
            let (dim, q, sigma, mu, mu_eq, rho_max, pitch, axis_point, limiting, farthest_vertex): QualityState =
                state.extract()?;
            let limiting = [st::Limiting::Translational, st::Limiting::Rotational]
                .into_iter()
                .map(|l| l.as_str())
                .find(|l| *l == limiting)
                .ok_or_else(|| {
                    crate::errors::error(graspq_core::GraspqError::unknown_name(
                        "limiting",
                        &limiting,
                        &["translational", "rotational"],
                    ))
                })?;
            let quality = PyQuality {
                dim,
                q,
                sigma,
                mu,
                mu_eq,
                rho_max,
                pitch,
                axis_point,
                limiting,
                farthest_vertex,
            };
            Py::new(py_, quality)?.into_any()
        }
    })
}
