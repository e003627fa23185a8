//! Minimum-norm point of a grasp wrench set given by its support mapping: Wolfe's nearest point
//! method (Wolfe 1976) driven by a support oracle, i.e. GJK (Gilbert, Johnson & Keerthi 1988)
//! with Wolfe's exact minor cycles on the corral.
//!
//! This is the non-force-closure branch of ZQ eqs. 36–37 (docs/design.md): when `0 ∉ int W`,
//! `d(0, W) = max_{‖u‖≤1} q_W(u) = min_{x∈W} ‖x‖`, a convex problem. Every major iteration
//! yields a certificate: the current corral point `x ∈ W` bounds the distance above by `‖x‖`;
//! `u = x/‖x‖` bounds it below by `q_W(u) = min_{y∈W} uᵀy` (support value). The loop stops when
//! the two agree to the relative tolerance, or reports that the origin lies in `W`.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::wrench_set::aggregate::WrenchSet;
use crate::wrench_set::linalg::{axpy, dot, norm, scale, sub};

/// A convex body given by its support mapping, as [`nearest_point`] needs it.
pub trait SupportMap<const D: usize> {
    /// `h(ν) = max_{x∈W} νᵀx` and a maximiser.
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]);
    /// An upper bound of `‖x‖` over the body (for tolerances).
    fn radius(&self) -> f64;
    /// Some point of the body (the start of the search).
    fn any_point(&self) -> [f64; D];
}

impl<const D: usize> SupportMap<D> for WrenchSet<'_, D> {
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]) {
        WrenchSet::support(self, nu)
    }
    fn radius(&self) -> f64 {
        WrenchSet::radius(self)
    }
    fn any_point(&self) -> [f64; D] {
        self.cols[0].a
    }
}

/// The convex hull of a finite point set (non-empty), e.g. one facet of an inner polytope.
pub struct PointHull<'a, const D: usize>(pub &'a [[f64; D]]);

impl<const D: usize> SupportMap<D> for PointHull<'_, D> {
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]) {
        let mut best = (f64::NEG_INFINITY, self.0[0]);
        for p in self.0 {
            let h = dot(nu, p);
            if h > best.0 {
                best = (h, *p);
            }
        }
        best
    }
    fn radius(&self) -> f64 {
        self.0.iter().map(norm).fold(0.0, f64::max)
    }
    fn any_point(&self) -> [f64; D] {
        self.0[0]
    }
}

/// What [`nearest_point`] found.
#[derive(Debug, Clone, PartialEq)]
pub enum Nearest<const D: usize> {
    /// The origin is separated from `W` (or touches it within the tolerance).
    Separated {
        /// Best direction found: `q_W(u) = lower`.
        u: [f64; D],
        /// `q_W(u)`, a lower bound of the distance that is attained at `u`.
        lower: f64,
        /// `‖x‖` of the corral point `x ∈ W`, an upper bound of the distance.
        upper: f64,
        /// Whether the bounds met the tolerance (false: iteration limit or numerical stall).
        converged: bool,
        /// Major iterations used.
        iterations: usize,
    },
    /// The origin is in `W` (within `1e-13·radius`): the corral points, a simplex around it.
    Inside {
        /// Corral points (affinely independent, at most `D + 1`).
        corral: Vec<[f64; D]>,
        /// Major iterations used.
        iterations: usize,
    },
}

/// The point of the affine hull of `p` nearest the origin and its affine weights: least squares
/// `min ‖p_0 + E α‖`, `E = [p_j − p_0]`, by modified Gram–Schmidt (no squared condition number).
pub(crate) fn affine_min<const D: usize>(p: &[[f64; D]]) -> Option<([f64; D], Vec<f64>)> {
    let k = p.len();
    if k == 1 {
        return Some((p[0], vec![1.0]));
    }
    let n = k - 1;
    if n > D {
        return None;
    }
    let mut q: Vec<[f64; D]> = p[1..].iter().map(|x| sub(x, &p[0])).collect();
    let mut r = [[0.0; D]; D];
    for j in 0..n {
        let len0 = norm(&q[j]);
        for i in 0..j {
            let t = dot(&q[i], &q[j]);
            r[i][j] = t;
            q[j] = axpy(&q[j], -t, &q[i]);
        }
        let len = norm(&q[j]);
        if len.is_nan() || len <= 1e-12 * len0 || len == 0.0 {
            return None;
        }
        r[j][j] = len;
        q[j] = scale(1.0 / len, &q[j]);
    }
    // R α = −Qᵀ p_0
    let mut alpha = [0.0; D];
    for j in (0..n).rev() {
        let mut s = -dot(&q[j], &p[0]);
        for i in j + 1..n {
            s -= r[j][i] * alpha[i];
        }
        alpha[j] = s / r[j][j];
    }
    let mut y = p[0];
    for (i, qi) in q.iter().enumerate().take(n) {
        y = axpy(&y, -dot(qi, &p[0]), qi);
        let _ = i;
    }
    let mut w = vec![0.0; k];
    let mut s = 0.0;
    for i in 0..n {
        w[i + 1] = alpha[i];
        s += alpha[i];
    }
    w[0] = 1.0 - s;
    Some((y, w))
}

/// Wolfe/GJK minimum-norm point of `set` to relative gap `tol` (module docs).
pub fn nearest_point<const D: usize, S: SupportMap<D>>(
    set: &S,
    tol: f64,
    max_iter: usize,
) -> Nearest<D> {
    let eps = 1e-13 * set.radius().max(f64::MIN_POSITIVE);
    let start = scale(-1.0, &set.any_point());
    let (_, p0) = set.support(&start);
    let mut corral = vec![p0];
    let mut lam = vec![1.0];
    let mut x = p0;
    let mut best = (f64::NEG_INFINITY, [0.0; D]);
    let mut it = 0;
    loop {
        let nx = norm(&x);
        if nx <= eps || corral.len() > D {
            return Nearest::Inside {
                corral,
                iterations: it,
            };
        }
        let (h, w) = set.support(&scale(-1.0, &x));
        let lower = -h / nx;
        if lower > best.0 {
            best = (lower, scale(1.0 / nx, &x));
        }
        let gap = nx - best.0;
        // Relative to the attained lower bound (the reported `d`), so that `converged` means
        // `upper − d ≤ tol·d`; `eps` stops a search that rounding no longer lets narrow.
        let done = gap <= tol * best.0.max(0.0) || gap <= eps;
        if done || it >= max_iter {
            return Nearest::Separated {
                u: best.1,
                lower: best.0,
                upper: nx,
                converged: done,
                iterations: it,
            };
        }
        it += 1;
        corral.push(w);
        lam.push(0.0);
        // Wolfe's minor cycles.
        loop {
            let Some((y, mu)) = affine_min(&corral) else {
                corral.pop();
                lam.pop();
                return Nearest::Separated {
                    u: best.1,
                    lower: best.0,
                    upper: nx,
                    converged: false,
                    iterations: it,
                };
            };
            if mu.iter().all(|&m| m > 0.0) {
                lam = mu;
                x = y;
                break;
            }
            // The step towards the affine minimum stops where the first weight reaches zero;
            // that point leaves the corral. (A weight that is already zero — the point just
            // added — leaves at once; one whose affine weight is exactly zero leaves at the
            // full step. Picking the first point instead, as a `t < 1` test alone would at
            // `t = 1`, dropped a point the minimum needed: GJK then cycled, 1000 iterations on
            // a grasp whose origin is the midpoint of two antipodal wrenches.)
            let mut step: Option<(f64, usize)> = None;
            for j in 0..corral.len() {
                if mu[j] <= 0.0 {
                    let t = if lam[j] > 0.0 {
                        lam[j] / (lam[j] - mu[j])
                    } else {
                        0.0
                    };
                    if step.is_none_or(|(s, _)| t < s) {
                        step = Some((t, j));
                    }
                }
            }
            let Some((theta, drop)) = step.map(|(t, j)| (t.min(1.0), j)) else {
                // NaN weights (no finite affine minimum): stop with the bounds so far
                return Nearest::Separated {
                    u: best.1,
                    lower: best.0,
                    upper: nx,
                    converged: false,
                    iterations: it,
                };
            };
            for j in 0..corral.len() {
                lam[j] = (1.0 - theta) * lam[j] + theta * mu[j];
            }
            lam[drop] = 0.0;
            let mut j = 0;
            while j < corral.len() {
                if lam[j] <= 0.0 {
                    corral.swap_remove(j);
                    lam.swap_remove(j);
                } else {
                    j += 1;
                }
            }
            let s: f64 = lam.iter().sum();
            x = [0.0; D];
            for (p, l) in corral.iter().zip(lam.iter_mut()) {
                *l /= s;
                x = axpy(&x, *l, p);
            }
        }
    }
}
