//! The weak Wolfe line search of Lewis & Overton (2013, §4.2): the line search of BFGS on
//! nonsmooth functions.
use super::oracle::{Oracle, Point, dot};

/// Sufficient decrease and curvature constants of the weak Wolfe conditions.
pub(super) const WOLFE_C1: f64 = 1e-4;
pub(super) const WOLFE_C2: f64 = 0.9;

/// Evaluations per line search: at most 8 halvings without a decrease, and a decrease that
/// never meets the curvature condition is taken as it is after 10.
const LINE_SEARCH_EVALS: usize = 10;

/// The weak Wolfe line search of Lewis & Overton (2013, §4.2) along `d` from `p`, with the step
/// cut at `t_max` (where `d` meets the box): bisection and doubling on the bracket of steps that
/// satisfy the sufficient-decrease but not yet the curvature condition. Returns the point
/// reached, or `None` when no step gave a sufficient decrease.
pub(super) fn weak_wolfe<H>(
    oracle: &mut Oracle<'_, H>,
    p: &Point<H>,
    d: &[f64],
    t_max: f64,
) -> Option<Point<H>> {
    let slope = dot(&p.g, d);
    let (mut alpha, mut beta) = (0.0, f64::INFINITY);
    let mut t = t_max.min(1.0);
    let mut best: Option<Point<H>> = None;
    for k in 0..LINE_SEARCH_EVALS {
        let s: Vec<f64> =
            p.s.iter()
                .zip(d)
                .map(|(x, dx)| (x + t * dx).clamp(0.0, 1.0))
                .collect();
        match oracle.below(s, &p.hint, p.f + WOLFE_C1 * t * slope) {
            Some(q) => {
                let curved = dot(&q.g, d) >= WOLFE_C2 * slope;
                best = Some(q);
                if curved || t >= t_max {
                    return best;
                }
                alpha = t;
            }
            None => beta = t,
        }
        // no decrease down to 1/128 of the step: a kink here, for gradient sampling
        if best.is_none() && k + 1 >= 8 {
            break;
        }
        t = if beta.is_finite() {
            0.5 * (alpha + beta)
        } else {
            (2.0 * alpha).min(t_max)
        };
    }
    best
}
