//! Small symmetric eigenproblems with sorted, sign-normalised eigenvectors (allocation-free).
//! Internal helpers of Definition 1 (σ = eig K11, μ = eig K_V).
//!
//! Both solvers are scale-free: the matrix is first divided by the power of two nearest its
//! largest entry (exact), so no product of entries can overflow or underflow, and the
//! eigenvalues are multiplied back. Scaling the input by `2^j` scales the eigenvalues by exactly
//! `2^j` and leaves the eigenvectors bit-identical.
use crate::geometry::scale::{ldexp, max_exponent};
use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

/// Eigenvalues (ascending) and unit eigenvectors of a symmetric 2×2 matrix, closed form.
/// The smaller eigenvalue is computed as `det / λ_max`, which keeps its relative accuracy.
pub(crate) fn sym2(m: &Matrix2<f64>) -> ([f64; 2], [Vector2<f64>; 2]) {
    let Some(e) = max_exponent(m.iter().copied()) else {
        return ([0.0; 2], [Vector2::x(), Vector2::y()]);
    };
    let (l, v) = sym2_unit(&m.map(|x| ldexp(x, -e)));
    (l.map(|x| ldexp(x, e)), v)
}

/// [`sym2`] of a matrix with entries of order one.
fn sym2_unit(m: &Matrix2<f64>) -> ([f64; 2], [Vector2<f64>; 2]) {
    let (a, b, c) = (m[(0, 0)], 0.5 * m[(0, 1)] + 0.5 * m[(1, 0)], m[(1, 1)]);
    let mean = 0.5 * (a + c);
    let r = (0.5 * (a - c)).hypot(b);
    let hi = mean + r;
    let lo = if hi > 0.0 && mean > 0.0 {
        (a * c - b * b) / hi
    } else {
        mean - r
    };
    if r == 0.0 {
        return ([lo, hi], [Vector2::x(), Vector2::y()]);
    }
    let theta = 0.5 * (2.0 * b).atan2(a - c);
    let (s, co) = theta.sin_cos();
    let v_hi = normalise_sign2(Vector2::new(co, s));
    let v_lo = normalise_sign2(Vector2::new(-s, co));
    ([lo, hi], [v_lo, v_hi])
}

fn normalise_sign2(v: Vector2<f64>) -> Vector2<f64> {
    if v.x.abs() >= v.y.abs() {
        if v.x < 0.0 { -v } else { v }
    } else if v.y < 0.0 {
        -v
    } else {
        v
    }
}

/// Flips `v` so that its largest-magnitude component is positive (a deterministic sign).
pub(crate) fn normalise_sign3(v: Vector3<f64>) -> Vector3<f64> {
    let i = v.iamax();
    if v[i] < 0.0 { -v } else { v }
}

/// Eigenvalues (ascending) and unit eigenvectors (same order) of a symmetric 3×3 matrix, by
/// cyclic Jacobi rotations: allocation-free, high relative accuracy, robust for repeated
/// eigenvalues, and several times faster than a general iterative QR at this size.
pub(crate) fn sym3(m: &Matrix3<f64>) -> ([f64; 3], [Vector3<f64>; 3]) {
    let Some(e) = max_exponent(m.iter().copied()) else {
        return ([0.0; 3], [Vector3::x(), Vector3::y(), Vector3::z()]);
    };
    let (l, v) = sym3_unit(&m.map(|x| ldexp(x, -e)));
    (l.map(|x| ldexp(x, e)), v)
}

/// [`sym3`] of a matrix with entries of order one.
fn sym3_unit(m: &Matrix3<f64>) -> ([f64; 3], [Vector3<f64>; 3]) {
    let mut a = [[0.0; 3]; 3];
    for (r, row) in a.iter_mut().enumerate() {
        for (c, x) in row.iter_mut().enumerate() {
            *x = 0.5 * m[(r, c)] + 0.5 * m[(c, r)];
        }
    }
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]; // columns are eigenvectors
    for _sweep in 0..32 {
        let mut rotated = false;
        for (p, q, r) in [(0usize, 1usize, 2usize), (0, 2, 1), (1, 2, 0)] {
            let apq = a[p][q];
            // Negligible against the diagonal (each root taken first: no underflow).
            if apq == 0.0 || apq.abs() <= 1e-18 * a[p][p].abs().sqrt() * a[q][q].abs().sqrt() {
                continue;
            }
            rotated = true;
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            // t = sgn θ / (|θ| + √(θ² + 1)), ≈ 1/(2θ) where θ² would overflow.
            let t = if theta.abs() > 1e150 {
                0.5 / theta
            } else {
                theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt())
            };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            a[p][p] -= t * apq;
            a[q][q] += t * apq;
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            let (arp, arq) = (a[r][p], a[r][q]);
            a[r][p] = c * arp - s * arq;
            a[p][r] = a[r][p];
            a[r][q] = s * arp + c * arq;
            a[q][r] = a[r][q];
            for row in v.iter_mut() {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
        if !rotated {
            break;
        }
    }
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    let col = |j: usize| normalise_sign3(Vector3::new(v[0][j], v[1][j], v[2][j]).normalize());
    (
        [a[idx[0]][idx[0]], a[idx[1]][idx[1]], a[idx[2]][idx[2]]],
        [col(idx[0]), col(idx[1]), col(idx[2])],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sym2_matches_definition() {
        let m = Matrix2::new(3.0, 1.0, 1.0, 2.0);
        let (l, v) = sym2(&m);
        assert!(l[0] < l[1]);
        for i in 0..2 {
            assert!((m * v[i] - v[i] * l[i]).norm() < 1e-14);
        }
        let (l, _) = sym2(&Matrix2::identity());
        assert_eq!(l, [1.0, 1.0]);
    }

    #[test]
    fn sym3_repeated_and_diagonal() {
        let (l, v) = sym3(&Matrix3::from_diagonal(&Vector3::new(2.0, 2.0, -1.0)));
        assert_eq!(l, [-1.0, 2.0, 2.0]);
        assert!((v[0] - Vector3::z()).norm() < 1e-15);
        let m = Matrix3::new(1.0, 1e-9, 0.0, 1e-9, 1.0, 0.0, 0.0, 0.0, 3.0);
        let (l, v) = sym3(&m);
        for i in 0..3 {
            assert!((m * v[i] - v[i] * l[i]).norm() < 1e-15);
        }
    }

    #[test]
    fn sym3_sorted() {
        let m = Matrix3::new(2.0, 0.3, 0.0, 0.3, 1.0, 0.1, 0.0, 0.1, 5.0);
        let (l, v) = sym3(&m);
        assert!(l[0] <= l[1] && l[1] <= l[2]);
        for i in 0..3 {
            assert!((m * v[i] - v[i] * l[i]).norm() < 1e-13);
        }
    }
}
