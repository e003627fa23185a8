//! numpy ↔ plain Rust buffers. numpy arrays are row-major, nalgebra matrices column-major: all
//! conversion goes through row-major `Vec<f64>` here, explicitly, and every returned array is
//! C-ordered. Shape problems become the core's [`GraspqError::Shape`] so Python sees a
//! `ShapeError` (a `ValueError`) with the same message the Rust API would give.
//!
//! Between the flat buffers and nalgebra: [`fixed`], [`points_of`] and [`vectors_of`] read;
//! [`flat`], [`stack`] and [`matrix_of`] write (always row by row).
use crate::errors::error;
use graspq_core::GraspqError;
use nalgebra::{Dim, Matrix, Point, RawStorage, SVector};
use numpy::ndarray::{Array1, Array2, ArrayD, IxDyn};
use numpy::{
    AllowTypeChange, Element, IntoPyArray, PyArray1, PyArray2, PyArrayDyn, PyArrayLikeDyn,
};
use pyo3::prelude::*;

/// A dense array read from Python: its shape and its entries in row-major (C) order.
#[derive(Debug, Clone)]
pub struct Dense {
    /// The numpy shape.
    pub shape: Vec<usize>,
    /// Entries in row-major order.
    pub data: Vec<f64>,
}

fn shape_str(shape: &[usize]) -> String {
    match shape.len() {
        0 => "()".to_string(),
        1 => format!("({},)", shape[0]),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Reads any array-like (numpy array, nested lists, scalars) as `f64`, the argument `item`.
/// The copy is reserved fallibly: an array too large to copy (e.g. a broadcast view of 10¹²
/// grasps, which numpy holds in a few bytes) raises `MemoryError` naming `item`, before any
/// entry is read.
pub fn dense(obj: &Bound<'_, PyAny>, item: &str) -> PyResult<Dense> {
    let arr: PyArrayLikeDyn<'_, f64, AllowTypeChange> = obj.extract()?;
    let view = arr.as_array();
    let shape = view.shape().to_vec();
    let count = shape
        .iter()
        .try_fold(1usize, |n, &k| n.checked_mul(k))
        .ok_or_else(|| {
            let total = shape
                .iter()
                .fold(1u128, |n, &k| n.saturating_mul(k as u128));
            error(graspq_core::alloc::failed::<f64>(item, total))
        })?;
    let data = graspq_core::alloc::collect(item, count, view.iter().copied()).map_err(error)?;
    Ok(Dense { shape, data })
}

/// `count` bytes of `T` for a numpy result `item`, overflow-checked: `MemoryError` naming the
/// result when the size does not fit (numpy's own refusal is a `MemoryError` too).
pub fn result_len<T>(item: &str, dims: &[usize]) -> PyResult<usize> {
    let n = dims
        .iter()
        .try_fold(1usize, |n, &k| n.checked_mul(k))
        .filter(|n| {
            n.checked_mul(std::mem::size_of::<T>())
                .is_some_and(|b| b <= isize::MAX as usize)
        });
    n.ok_or_else(|| {
        let total = dims.iter().fold(1u128, |n, &k| n.saturating_mul(k as u128));
        error(graspq_core::alloc::failed::<T>(item, total))
    })
}

/// A `ShapeError` for `item`.
pub fn shape_error(item: &str, expected: &str, got: &[usize]) -> PyErr {
    error(GraspqError::Shape {
        item: item.to_string(),
        expected: expected.to_string(),
        got: shape_str(got),
    })
}

/// Reads an `(n, d)` array whose `d` is one of `dims`; returns `(n, d, row-major data)`.
pub fn rows(
    obj: &Bound<'_, PyAny>,
    item: &str,
    dims: &[usize],
) -> PyResult<(usize, usize, Vec<f64>)> {
    let a = dense(obj, item)?;
    let expected = dims
        .iter()
        .map(|d| format!("(n, {d})"))
        .collect::<Vec<_>>()
        .join(" or ");
    if a.shape.len() != 2 || !dims.contains(&a.shape[1]) {
        return Err(shape_error(item, &expected, &a.shape));
    }
    Ok((a.shape[0], a.shape[1], a.data))
}

/// Reads a square matrix whose size is one of `sizes`; returns `(n, row-major data)`.
pub fn square(obj: &Bound<'_, PyAny>, item: &str, sizes: &[usize]) -> PyResult<(usize, Vec<f64>)> {
    let a = dense(obj, item)?;
    let ok = a.shape.len() == 2 && a.shape[0] == a.shape[1] && sizes.contains(&a.shape[0]);
    if !ok {
        let expected = sizes
            .iter()
            .map(|s| format!("({s}, {s})"))
            .collect::<Vec<_>>()
            .join(" or ");
        return Err(shape_error(item, &expected, &a.shape));
    }
    Ok((a.shape[0], a.data))
}

/// Reads a vector of length `len` (or, with `len == None`, any length).
pub fn vector(obj: &Bound<'_, PyAny>, item: &str, len: Option<usize>) -> PyResult<Vec<f64>> {
    let a = dense(obj, item)?;
    match (a.shape.as_slice(), len) {
        ([n], Some(l)) if *n == l => Ok(a.data),
        ([_], None) => Ok(a.data),
        _ => Err(shape_error(
            item,
            &len.map_or("(n,)".into(), |l| format!("({l},)")),
            &a.shape,
        )),
    }
}

/// Reads a vector of length `D` into nalgebra.
pub fn fixed<const D: usize>(obj: &Bound<'_, PyAny>, item: &str) -> PyResult<SVector<f64, D>> {
    Ok(SVector::from_column_slice(&vector(obj, item, Some(D))?))
}

/// Row-major `(n, D)` data (from [`rows`]) as `n` points.
pub fn points_of<const D: usize>(data: &[f64]) -> Vec<Point<f64, D>> {
    data.chunks_exact(D).map(Point::from_slice).collect()
}

/// Row-major `(n, D)` data (from [`rows`]) as `n` vectors.
pub fn vectors_of<const D: usize>(data: &[f64]) -> Vec<SVector<f64, D>> {
    data.chunks_exact(D)
        .map(SVector::from_column_slice)
        .collect()
}

/// Reads a scalar or an `(n,)` array and broadcasts it to length `n`.
pub fn scalar_or_vector(obj: &Bound<'_, PyAny>, item: &str, n: usize) -> PyResult<Vec<f64>> {
    let a = dense(obj, item)?;
    match a.shape.as_slice() {
        [] => Ok(vec![a.data[0]; n]),
        [m] if *m == n => Ok(a.data),
        _ => Err(shape_error(item, &format!("a scalar or ({n},)"), &a.shape)),
    }
}

/// A C-ordered `(rows, cols)` numpy array from row-major data.
pub fn matrix<'py, T: Element>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: Vec<T>,
) -> Bound<'py, PyArray2<T>> {
    Array2::from_shape_vec((rows, cols), data)
        .expect("row-major data matches its shape")
        .into_pyarray(py)
}

/// A C-ordered numpy array of any shape from row-major data.
pub fn array<'py>(py: Python<'py>, shape: &[usize], data: Vec<f64>) -> Bound<'py, PyArrayDyn<f64>> {
    ArrayD::from_shape_vec(IxDyn(shape), data)
        .expect("row-major data matches its shape")
        .into_pyarray(py)
}

/// A 1-D numpy array.
pub fn vec1<'py, T: Element>(py: Python<'py>, data: Vec<T>) -> Bound<'py, PyArray1<T>> {
    Array1::from_vec(data).into_pyarray(py)
}

/// The entries of `D`-vectors, one vector after the other (row-major rows).
pub fn flat<const D: usize>(v: impl IntoIterator<Item = SVector<f64, D>>) -> Vec<f64> {
    v.into_iter().flat_map(<[f64; D]>::from).collect()
}

/// A C-ordered `(k, D)` numpy array with one row per vector.
pub fn stack<'py, const D: usize>(
    py: Python<'py>,
    v: impl IntoIterator<Item = SVector<f64, D>>,
) -> Bound<'py, PyArray2<f64>> {
    let data = flat(v);
    matrix(py, data.len() / D, D, data)
}

/// [`stack`] of `n` vectors for the result `item`, its buffer reserved fallibly (`MemoryError`
/// naming `item` when it cannot be).
pub fn try_stack<'py, const D: usize>(
    py: Python<'py>,
    item: &str,
    n: usize,
    v: impl IntoIterator<Item = SVector<f64, D>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let len = result_len::<f64>(item, &[n, D])?;
    let data = graspq_core::alloc::collect(item, len, v.into_iter().flat_map(<[f64; D]>::from))
        .map_err(error)?;
    Ok(matrix(py, data.len() / D, D, data))
}

/// A C-ordered numpy copy of a (column-major) nalgebra matrix.
pub fn matrix_of<'py, R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
    py: Python<'py>,
    m: &Matrix<f64, R, C, S>,
) -> Bound<'py, PyArray2<f64>> {
    let (r, c) = m.shape();
    let data = (0..r)
        .flat_map(|i| (0..c).map(move |j| m[(i, j)]))
        .collect();
    matrix(py, r, c, data)
}

/// A Python integer argument, kept as given until it is checked under its name ([`Int::count`],
/// [`Int::seed`]): pyo3's own `usize`/`u64` extraction would raise a bare `OverflowError` that
/// names neither the argument nor the value for `-1` or `10**30`.
#[derive(Debug, Clone, Copy)]
pub enum Int {
    /// A value that fits in an `i128`.
    Value(i128),
    /// An integer beyond `i128`, with its sign and value as a float (for messages).
    Huge(f64),
    /// Not an integer (a float, a string, ...): the type's name is kept for the message.
    Other(&'static str),
}

impl<'a, 'py> FromPyObject<'a, 'py> for Int {
    type Error = PyErr;

    fn extract(obj: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        use pyo3::types::{PyFloat, PyInt};
        if let Ok(v) = obj.extract::<i64>() {
            return Ok(Int::Value(v as i128));
        }
        if let Ok(v) = obj.extract::<u64>() {
            return Ok(Int::Value(v as i128));
        }
        if obj.is_instance_of::<PyInt>() {
            let f = obj.extract::<f64>().unwrap_or(f64::INFINITY);
            let negative = obj.lt(0).unwrap_or(false);
            return Ok(Int::Huge(if negative { -f.abs() } else { f.abs() }));
        }
        Ok(Int::Other(if obj.is_instance_of::<PyFloat>() {
            "float"
        } else {
            "not an integer"
        }))
    }
}

impl From<i64> for Int {
    fn from(v: i64) -> Self {
        Int::Value(v as i128)
    }
}

impl Int {
    fn value(self, item: &str, min: usize) -> PyResult<i128> {
        match self {
            Int::Value(v) => Ok(v),
            Int::Huge(f) if f < 0.0 => Err(below(item, min, f)),
            Int::Huge(f) => Err(error(GraspqError::OutOfRange {
                item: item.into(),
                index: 0,
                requirement: "< 2**64".into(),
                value: f,
            })),
            Int::Other(t) => Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "{item} must be an integer (got {t})"
            ))),
        }
    }

    /// A count (`>= 0`; the core checks its limit and names it).
    pub fn count(self, item: &str) -> PyResult<usize> {
        self.count_min(item, 0)
    }

    /// A count whose smallest accepted value is `min` (`cone_edges` 3, `threads` 1): a
    /// negative value is refused with that bound, not `>= 0`; `0 .. min` is left to the core's
    /// own check, which states the same bound.
    pub fn count_min(self, item: &str, min: usize) -> PyResult<usize> {
        let v = self.value(item, min)?;
        if v < 0 {
            return Err(below(item, min, v as f64));
        }
        usize::try_from(v).map_err(|_| {
            error(GraspqError::OutOfRange {
                item: item.into(),
                index: 0,
                requirement: "< 2**64".into(),
                value: v as f64,
            })
        })
    }

    /// A seed: any integer in `0 .. 2**64`.
    pub fn seed(self, item: &str) -> PyResult<u64> {
        let v = self.count(item)?;
        Ok(v as u64)
    }
}

/// `item` below its smallest accepted value `min`.
fn below(item: &str, min: usize, value: f64) -> PyErr {
    error(GraspqError::OutOfRange {
        item: item.into(),
        index: 0,
        requirement: format!(">= {min}"),
        value,
    })
}

/// An optional count argument whose smallest accepted value is `min` ([`Int::count_min`]).
pub fn opt_count(v: Option<Int>, item: &str, min: usize) -> PyResult<Option<usize>> {
    v.map(|v| v.count_min(item, min)).transpose()
}

/// Integer indices (e.g. mesh faces) from any array-like: every entry must be a whole number
/// (`1.5` is an error naming its flat index, never truncated), `>= 0` and finite.
pub fn indices(obj: &Bound<'_, PyAny>, item: &str) -> PyResult<Dense> {
    let a = dense(obj, item)?;
    for (i, &x) in a.data.iter().enumerate() {
        if !x.is_finite() {
            let e = GraspqError::NonFinite {
                item: item.into(),
                index: i,
                value: x,
            };
            return Err(error(e.at_shape(item, &a.shape)));
        }
        if x.fract() != 0.0 || x < 0.0 || x > i64::MAX as f64 {
            return Err(error(GraspqError::OutOfRange {
                item: item.into(),
                index: i,
                requirement: "a whole number >= 0 (a vertex index)".into(),
                value: x,
            }));
        }
    }
    Ok(a)
}
