//! Fixed-size vector helpers for the hot paths of the wrench-space algorithms.
//!
//! The wrench algorithms are generic over the wrench-space dimension `D` (6 spatial, 3 planar)
//! and work on plain `[f64; D]` arrays; these helpers keep that code readable. Not a paper
//! equation: plain linear algebra.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths

/// `aᵀb`.
#[inline(always)]
pub fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    let mut s = 0.0;
    for k in 0..D {
        s += a[k] * b[k];
    }
    s
}

/// `a − b`.
#[inline(always)]
pub fn sub<const D: usize>(a: &[f64; D], b: &[f64; D]) -> [f64; D] {
    let mut r = [0.0; D];
    for k in 0..D {
        r[k] = a[k] - b[k];
    }
    r
}

/// `a + s·b`.
#[inline(always)]
pub fn axpy<const D: usize>(a: &[f64; D], s: f64, b: &[f64; D]) -> [f64; D] {
    let mut r = *a;
    for k in 0..D {
        r[k] += s * b[k];
    }
    r
}

/// `s·a`.
#[inline(always)]
pub fn scale<const D: usize>(s: f64, a: &[f64; D]) -> [f64; D] {
    let mut r = *a;
    for v in r.iter_mut() {
        *v *= s;
    }
    r
}

/// `‖a‖`.
#[inline(always)]
pub fn norm<const D: usize>(a: &[f64; D]) -> f64 {
    dot(a, a).sqrt()
}

/// `a/‖a‖`, or `None` when `‖a‖` is zero or not finite.
#[inline(always)]
pub fn unit<const D: usize>(a: &[f64; D]) -> Option<[f64; D]> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| a.map(|x| x / n))
}

/// Solves the `n × n` leading block of `a x = b` by Gaussian elimination with partial pivoting
/// (`n ≤ D`). Returns `None` when a pivot falls below `rel_eps` times the largest entry.
pub fn solve<const D: usize>(
    mut a: [[f64; D]; D],
    mut b: [f64; D],
    n: usize,
    rel_eps: f64,
) -> Option<[f64; D]> {
    let mut amax = 0.0f64;
    for row in a.iter().take(n) {
        for v in row.iter().take(n) {
            amax = amax.max(v.abs());
        }
    }
    if amax == 0.0 || !amax.is_finite() {
        return None;
    }
    let tiny = rel_eps * amax;
    for col in 0..n {
        let mut piv = col;
        for r in col + 1..n {
            if a[r][col].abs() > a[piv][col].abs() {
                piv = r;
            }
        }
        if a[piv][col].abs() <= tiny {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let p = a[col][col];
        for r in col + 1..n {
            let f = a[r][col] / p;
            if f != 0.0 {
                for k in col..n {
                    a[r][k] -= f * a[col][k];
                }
                b[r] -= f * b[col];
            }
        }
    }
    let mut x = [0.0; D];
    for col in (0..n).rev() {
        let mut s = b[col];
        for k in col + 1..n {
            s -= a[col][k] * x[k];
        }
        x[col] = s / a[col][col];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_small_system() {
        let a = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
        let x = solve(a, [3.0, 5.0, 5.0], 3, 1e-14).unwrap();
        for (k, v) in x.iter().enumerate() {
            assert!((v - 1.0).abs() < 1e-14, "x[{k}] = {v}");
        }
        assert!(solve([[1.0, 2.0], [2.0, 4.0]], [1.0, 2.0], 2, 1e-12).is_none());
    }
}
