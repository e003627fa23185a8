//! Local refinement of a direction on the unit sphere: projected supergradient ascent of the
//! concave, positively homogeneous objective `q(u)` (ZQ eqs. 36–37) with backtracking, using the
//! closed-form gradients of eqs. 46–47.
//!
//! Used after the certified phases to tighten the attained value `d = q(u)` when the inner
//! polytope stopped at its point budget on a smooth (curved) part of the wrench set, where a
//! polytope needs many points but a gradient step converges fast. Every accepted step increases
//! `q`, so the result is never worse than the start; at non-differentiable points (ties) the
//! step length shrinks to zero and the loop stops, it never stalls or yields NaN.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::wrench_set::aggregate::WrenchSet;
use crate::wrench_set::linalg::{axpy, dot, norm, scale};

/// Refines `u` (unit) locally; returns the improved unit direction and `q` there.
pub fn polish<const D: usize>(
    set: &WrenchSet<'_, D>,
    u: [f64; D],
    max_iter: usize,
) -> ([f64; D], f64) {
    let grad = |u: &[f64; D]| set.q_argmin(u);
    let (mut q, mut g) = grad(&u);
    let mut u = u;
    let r = set.radius().max(f64::MIN_POSITIVE);
    let mut step = 0.1 / r;
    for _ in 0..max_iter {
        let gt = axpy(&g, -dot(&g, &u), &u); // tangential part
        let gn = norm(&gt);
        if gn <= 1e-15 * r {
            break;
        }
        let mut accepted = false;
        while step * gn > 1e-13 {
            let cand = axpy(&u, step, &gt);
            let cand = scale(1.0 / norm(&cand), &cand);
            let (qc, gc) = grad(&cand);
            if qc > q {
                u = cand;
                q = qc;
                g = gc;
                step *= 2.0;
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    (u, q)
}
