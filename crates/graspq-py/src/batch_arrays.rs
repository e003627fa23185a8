//! The arrays of the batch calls: points and normals `(B, m, dim)` checked alike, `mu` and
//! `mu_s` broadcast from a value, one per grasp or one per contact, and the torque origin.
use crate::convert::{dense, shape_error, vector};
use pyo3::prelude::*;

/// `(B, m, dim, points, normals)`, flat row-major.
pub(crate) type Arrays = (usize, usize, usize, Vec<f64>, Vec<f64>);

/// Points and normals `(B, m, dim)` (or `(m, dim)` for one grasp when `single`), checked alike:
/// the arrays of every batch call.
pub(crate) fn point_arrays(
    points: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    single: bool,
) -> PyResult<Arrays> {
    let get = |obj: &Bound<'_, PyAny>, item: &str| -> PyResult<(usize, usize, usize, Vec<f64>)> {
        if single {
            let a = dense(obj, item)?;
            if a.shape.len() != 2 || !(a.shape[1] == 2 || a.shape[1] == 3) {
                return Err(shape_error(item, "(m, 3) or (m, 2)", &a.shape));
            }
            Ok((1, a.shape[0], a.shape[1], a.data))
        } else {
            batch3(obj, item)
        }
    };
    let (b, m, dim, p) = get(points, "points")?;
    let (b2, m2, dim2, n) = get(normals, "normals")?;
    if (b2, m2, dim2) != (b, m, dim) {
        let want = if single {
            format!("({m}, {dim}) like points")
        } else {
            format!("({b}, {m}, {dim}) like points")
        };
        let got = if single {
            vec![m2, dim2]
        } else {
            vec![b2, m2, dim2]
        };
        return Err(shape_error("normals", &want, &got));
    }
    Ok((b, m, dim, p, n))
}

/// `μ_s` of a batch call (`None`: zero, ignored by hard contacts), checked as
/// [`coefficients`].
pub(crate) fn mu_s_values(
    mu_s: Option<&Bound<'_, PyAny>>,
    b: usize,
    m: usize,
    single: bool,
) -> PyResult<Vec<f64>> {
    match mu_s {
        Some(v) => coefficients(v, "mu_s", b, m, single),
        None => Ok(vec![0.0]),
    }
}

/// A coefficient array of a batch call (`mu`, `mu_s`), flat: a scalar, one value per grasp
/// `(B,)` or one per contact `(B, m)` (for one grasp: a scalar or `(m,)`). Any other
/// multi-dimensional shape is a `ShapeError` stating the shape as passed (a `(5, 5)` `mu` is
/// `(5, 5)`, not its 25 entries); the lengths of flat arrays are checked by the core.
pub(crate) fn coefficients(
    obj: &Bound<'_, PyAny>,
    item: &str,
    b: usize,
    m: usize,
    single: bool,
) -> PyResult<Vec<f64>> {
    let a = dense(obj, item)?;
    let ok = match a.shape.as_slice() {
        [] | [_] => true,
        [g, i] => !single && (*g, *i) == (b, m),
        _ => false,
    };
    if !ok {
        let expected = if single {
            format!("a scalar or ({m},)")
        } else {
            format!("a scalar, ({b},) or ({b}, {m})")
        };
        return Err(shape_error(item, &expected, &a.shape));
    }
    Ok(a.data)
}

/// A batch call's classic-form torque origin, `dim` coordinates.
pub(crate) fn torque_origin_of(
    origin: Option<&Bound<'_, PyAny>>,
    dim: usize,
) -> PyResult<Option<Vec<f64>>> {
    origin
        .map(|o| vector(o, "torque_origin", Some(dim)))
        .transpose()
}

pub(crate) fn batch3(
    obj: &Bound<'_, PyAny>,
    item: &str,
) -> PyResult<(usize, usize, usize, Vec<f64>)> {
    let a = dense(obj, item)?;
    if a.shape.len() != 3 || !(a.shape[2] == 2 || a.shape[2] == 3) {
        return Err(shape_error(item, "(B, m, 3) or (B, m, 2)", &a.shape));
    }
    Ok((a.shape[0], a.shape[1], a.shape[2], a.data))
}
