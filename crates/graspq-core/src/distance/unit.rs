//! The certified distance of a wrench set normalised to extent about one (the scale that
//! [`super::certified`] sets exactly): the separated branch by GJK/Wolfe [`nearest_point`], the
//! force-closure branch by the inner polytope [`inscribed_radius`], both polished (ZQ eqs. 36–37).
use super::result::{AUDIT_TOL, Distance, DistanceOptions};
use crate::convex::inscribed_radius::{Inscribed, inscribed_radius};
use crate::convex::nearest_point::{Nearest, nearest_point};
use crate::distance::active_set::active_set_newton;
use crate::distance::polish::polish;
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::scale;
use crate::wrench_set::support::Cone;
use nalgebra::SVector;

/// The answer from a certified interval `[d, bound]` attained at `u` (ZQ eq. 8's three cases):
/// values within the set's zero of the origin are the boundary case `d = 0` (not force
/// closure, whatever the rounding in this frame); `force_closure ⇔ d < 0`; `certified` only
/// when `bound − d ≤ tol·|d|`.
pub(crate) fn answer<const D: usize>(
    d: f64,
    bound: f64,
    u: [f64; D],
    zero: f64,
    tol: f64,
    iterations: usize,
) -> Distance<D> {
    let (d, bound) = if d >= -zero && bound <= zero {
        (0.0, 0.0)
    } else {
        (d, bound.max(d))
    };
    Distance {
        d,
        u: SVector::from(u),
        force_closure: d < 0.0,
        bound,
        certified: bound - d <= tol * d.abs(),
        iterations,
    }
}

/// [`distance_of`] on a wrench set of extent about one: GJK, then the inner polytope and the
/// polish; and whether the set was found flat (no interior, the origin on it: `d = 0` whatever
/// the criterion, see [`crate::distance::criteria_agree`]).
pub(crate) fn unit_distance<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> (Distance<D>, bool) {
    let set1 = WrenchSet {
        cols,
        criterion: Criterion::W1,
        cone: opts.cone,
    };
    // The convex (separated) case is cheap, so it is always solved to the audit width: the
    // value does not depend on a loose `tol` there either.
    let gjk_tol = opts.tol.min(AUDIT_TOL);
    let (corral, iterations) = match nearest_point(&set1, gjk_tol, opts.max_iter) {
        Nearest::Separated {
            u,
            lower,
            upper,
            iterations,
            converged,
        } if converged || lower > 0.0 => {
            // `W_c^1` is separated from the origin (or touches it to the audit width), and
            // then `d(0, W_c^M) = d(0, W_c^1)` (module docs), so the interval serves both.
            return (
                answer(lower, upper, u, set1.zero(), opts.tol, iterations),
                false,
            );
        }
        // GJK stalled (a degenerate corral) with the origin within its gap of the set: its
        // interval straddles zero and says nothing of force closure, so the inner polytope
        // settles it, and the tighter of the two intervals is kept (both are valid: `upper`
        // bounds `d(0, W_c^1) ≥ d(0, W_c^M)`). GJK's `lower` is a value of `q_{W_c^1}` at `u`;
        // for `W_c^M` the value attained there is `q_{W_c^M}(u)`, lower (eq. 39–40 ≤ eq. 38):
        // taking `W_c^1`'s gave a `d` above the true `W_c^M` distance on a coaxial soft pair.
        Nearest::Separated {
            u,
            lower,
            upper,
            iterations,
            ..
        } => {
            let lower = match criterion {
                Criterion::W1 => lower,
                Criterion::WM => WrenchSet { criterion, ..set1 }.q(&u),
            };
            let (r, flat) = unit_distance_inside(cols, criterion, opts, &[], iterations);
            let (d, du) = if lower > r.d {
                (lower, u)
            } else {
                (r.d, r.u.into())
            };
            let r = answer(
                d,
                r.bound.min(upper),
                du,
                set1.zero(),
                opts.tol,
                r.iterations,
            );
            return (r, flat);
        }
        Nearest::Inside { corral, iterations } => (corral, iterations),
    };
    unit_distance_inside(cols, criterion, opts, &corral, iterations)
}

/// The inside phase of [`unit_distance_search`]: the inner polytope from `corral` (GJK's, or
/// none), then the polish.
fn unit_distance_inside<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
    corral: &[[f64; D]],
    iterations: usize,
) -> (Distance<D>, bool) {
    let set1 = WrenchSet {
        cols,
        criterion: Criterion::W1,
        cone: opts.cone,
    };
    let set = WrenchSet {
        cols,
        criterion,
        cone: opts.cone,
    };
    let zero = set.zero();
    // GJK found the origin within this of `W_c^1 ⊂ W`, so `q ≤ inside` everywhere: an upper
    // bound of `d` whatever the inner polytope has reached (e.g. an origin on the boundary,
    // found at once by a support value of zero while the polytope still excludes it).
    let inside = 1e-13 * set1.radius();
    // "is d < τ?" in radii: d = −r, so decided once r_lo > −τ or r_hi < −τ
    let decide = opts.threshold.map(|t| -t);
    match inscribed_radius(&set, corral, opts.tol, opts.max_iter, decide) {
        Inscribed::Radius {
            lower,
            upper,
            nu,
            converged,
            iterations: it2,
        } if !converged && decide.is_some_and(|r| lower > r || upper < r) => {
            // decided by the threshold: the interval is all that was asked
            let r = answer(
                -upper,
                (-lower).min(inside),
                scale(-1.0, &nu),
                zero,
                opts.tol,
                iterations + it2,
            );
            (r, false)
        }
        Inscribed::Radius {
            lower,
            upper,
            nu,
            converged,
            iterations: it2,
        } => {
            // The best attained `(ν, h_W(ν))`; each refinement below only replaces it when it
            // is lower.
            let mut best = (nu, upper);
            let keep = |best: &mut ([f64; D], f64), n: [f64; D], h: f64| {
                if h < best.1 {
                    *best = (n, h);
                }
            };
            let gap = (upper - lower).max(0.0);
            // Boundary grasps (`upper` zero to rounding) have nothing to polish.
            if upper > zero {
                // At the point budget: first a supergradient ascent (it also helps where the
                // Newton step below does not apply, e.g. linearised cones).
                if !converged {
                    let (u1, q1) = polish(&set, scale(-1.0, &nu), 100);
                    keep(&mut best, scale(-1.0, &u1), -q1);
                }
                // The value of the certified region exactly: Newton on the KKT system of the
                // near-active contacts (the search leaves `gap` in the value).
                if (opts.cone == Cone::Exact || !converged) && gap > 1e-15 * upper.abs() {
                    let delta =
                        (3.0 * (gap * upper.abs()).sqrt()).clamp(1e-9 * upper.abs(), upper.abs());
                    let (n2, h2) = active_set_newton(&set, best.0, delta);
                    keep(&mut best, n2, h2);
                }
                if !converged {
                    let (u3, q3) = polish(&set, scale(-1.0, &best.0), 50);
                    keep(&mut best, scale(-1.0, &u3), -q3);
                }
            }
            let (nu_b, r_hi) = best;
            let r = answer(
                -r_hi,
                (-lower).min(inside),
                scale(-1.0, &nu_b),
                zero,
                opts.tol,
                iterations + it2,
            );
            (r, false)
        }
        // The origin is outside after all, but within GJK's tolerance of the set:
        // `d ∈ [−h, 1e-13·radius]`, zero to rounding.
        Inscribed::Separated { nu, h } => {
            let r = answer(-h, inside, scale(-1.0, &nu), zero, opts.tol, iterations);
            (r, false)
        }
        // Empty interior, the origin in the set (to GJK's tolerance): `d = 0`, attained (to
        // rounding) on both sides of the flat set's normal.
        Inscribed::Flat { nu } => {
            let neg = scale(-1.0, &nu);
            let (qp, qn) = (set.q(&nu), set.q(&neg));
            let (u, q) = if qp >= qn { (nu, qp) } else { (neg, qn) };
            (answer(q, inside, u, zero, opts.tol, iterations), true)
        }
    }
}
