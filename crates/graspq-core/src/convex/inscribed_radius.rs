//! Inscribed radius of a grasp wrench set about the origin, with a certified interval: EPA-style
//! growth of an inner polytope from closed-form support points (the force-closure branch of
//! ZQ eqs. 36–37).
//!
//! For force closure `d(0, W) = −r`, `r = min_{‖ν‖=1} h_W(ν)`, `h_W(ν) = max_{x∈W} νᵀx`. The
//! problem is nonconvex on the sphere, so a local method can stop at a local optimum, and no
//! choice of starts (ZQ section 4.3 uses the seven vertices of a regular 6-simplex) bounds how far
//! it then is from the global one. Why this method is global:
//!
//! * every vertex of the inner polytope `P` is a support point of `W`, so `P ⊂ W` and the
//!   smallest facet offset `r_lo = min_F b_F` of `P` (the inradius of `P` about the origin) is a
//!   **lower** bound of `r` — over the whole sphere at once, not near one start;
//! * for any unit `ν`, `h_W(ν) ≥ r`, so the best support value seen, `r_hi = min h_W(ν_F)`, is an
//!   **upper** bound, attained at `ν_best` (hence `q(−ν_best) = −r_hi` exactly);
//! * each step queries the support point in the normal of the facet with the smallest offset and
//!   adds it to `P` (beneath–beyond update of the hull), which removes that facet; the loop stops
//!   when `r_hi − r_lo ≤ tol·r_hi`. The returned interval `[r_lo, r_hi]` therefore contains the
//!   global value, whatever the number of local optima.
//!
//! The search starts from the GJK corral when it is a simplex holding the origin strictly inside
//! (then `r_lo > 0` from the first step); otherwise from [`initial_simplex`], which also tells
//! a flat set (empty interior, inscribed radius zero) from a thin one by asking the support
//! mapping; that simplex need not contain the origin (the hull's facets are oriented outward
//! from the simplex's centroid, see [`crate::convex::inner_hull`]).
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
use crate::convex::initial_simplex::{Start, initial_simplex};
use crate::convex::inner_hull::Hull;
use crate::convex::support_map::SupportMap;
use crate::wrench_set::linalg::{dot, norm, scale, sub};

/// Live facets beyond which the search stops with the interval it has (~90 MB of facets).
const MAX_FACETS: usize = 1 << 19;

/// The outcome of [`inscribed_radius`].
#[derive(Debug, Clone, PartialEq)]
pub enum Inscribed<const D: usize> {
    /// A certified interval of the inscribed radius.
    Radius {
        /// Lower bound `r_lo` (inradius of the inner polytope).
        lower: f64,
        /// Upper bound `r_hi = h_W(ν)`, attained.
        upper: f64,
        /// The unit `ν` with `h_W(ν) = upper`.
        nu: [f64; D],
        /// Whether `upper − lower ≤ tol·upper` (false: iteration limit or numerical stall).
        converged: bool,
        /// Support points added.
        iterations: usize,
    },
    /// A direction with `h_W(ν) < 0`: the origin is outside `W` after all.
    Separated {
        /// The unit direction.
        nu: [f64; D],
        /// `h_W(ν) < 0`.
        h: f64,
    },
    /// `W` has empty interior: it lies within [`SupportMap::zero`] of a hyperplane
    /// ([`initial_simplex`]), so its inscribed radius is zero.
    Flat {
        /// Unit normal of the flat set (or of its thinnest direction).
        nu: [f64; D],
    },
}

/// The inscribed radius of `set` about the origin with a certified interval (module docs).
/// `seeds` are extra support points to start from (e.g. the GJK corral). With `decide = Some(r)`
/// the search also stops as soon as its interval excludes `r` (a threshold query).
pub fn inscribed_radius<const D: usize>(
    set: &impl SupportMap<D>,
    seeds: &[[f64; D]],
    tol: f64,
    max_iter: usize,
    decide: Option<f64>,
) -> Inscribed<D> {
    let radius = set.radius().max(f64::MIN_POSITIVE);
    let eps = 1e-12 * radius;
    let zero = set.zero();
    // A GJK corral of D + 1 points holds the origin strictly inside: the best initial simplex
    // (its inradius about the origin is already a positive lower bound).
    let from_seeds = (seeds.len() == D + 1)
        .then(|| Hull::simplex(seeds.to_vec()))
        .flatten()
        .filter(|h| h.facets.iter().all(|f| f.offset > eps));
    let mut hull = match from_seeds {
        Some(h) => h,
        None => match initial_simplex(set, seeds) {
            Start::Flat(nu) => return Inscribed::Flat { nu },
            Start::Simplex(pts) => {
                // The last point found is the one off the thinnest direction.
                let thin = sub(&pts[D], &pts[0]);
                let Some(h) = Hull::simplex(pts) else {
                    // Numerically flat even so (a sliver simplex no solve can resolve).
                    let n = norm(&thin);
                    return Inscribed::Flat {
                        nu: if n > 0.0 { scale(1.0 / n, &thin) } else { thin },
                    };
                };
                h
            }
        },
    };
    let mut upper = f64::INFINITY;
    let mut best_nu = [0.0; D];
    // Offsets of facets that could not be refined numerically: the lower bound cannot rise
    // above them.
    let mut floor = f64::INFINITY;
    let mut best_lower = f64::NEG_INFINITY;
    let mut it = 0;
    loop {
        let Some(f) = hull.min_facet() else {
            // Every live facet is frozen (offset at or above the target when it was made).
            let lower = best_lower.max(hull.frozen_min.min(floor)).min(upper);
            return Inscribed::Radius {
                lower,
                upper,
                nu: best_nu,
                converged: upper - lower <= tol * lower.max(0.0),
                iterations: it,
            };
        };
        let (normal, offset) = {
            let fa = &hull.facets[f as usize];
            (fa.query, fa.offset)
        };
        // Each step's bound is valid and the polytope only grows, so the best one so far holds
        // (the polytope's inradius is at least the smaller of the queue's minimum and the
        // smallest frozen offset).
        best_lower = best_lower.max(offset.min(hull.frozen_min).min(floor));
        let lower = best_lower;
        let (h, x) = set.support(&normal);
        attained(h, normal, tol, &mut upper, &mut best_nu, &mut hull.freeze);
        if upper < 0.0 {
            return Inscribed::Separated {
                nu: best_nu,
                h: upper,
            };
        }
        let gap = upper - lower;
        // Relative to the lower bound: then the polished `d ∈ [−upper, −lower]` meets
        // `bound − d ≤ tol·|d|` too.
        let converged = gap <= tol * lower.max(0.0);
        // Rounding: no narrower interval can be told apart (reported, not certified), or the
        // origin is on the boundary (`upper` is zero to rounding: `d = 0`).
        let noise = gap <= eps || upper <= zero;
        let stuck = floor <= offset;
        // The facet budget bounds memory (and time) where symmetric grasps make the hull
        // explode: ZQ Example 1's cuboid needs 235k facets for 280 support points.
        let full = hull.live > MAX_FACETS;
        // a caller asking only whether r exceeds a value has its answer
        let decided = decide.is_some_and(|r| lower > r || upper < r);
        if converged || decided || noise || stuck || full || it >= max_iter || h - offset <= eps {
            return Inscribed::Radius {
                lower: lower.min(upper),
                upper,
                nu: best_nu,
                converged,
                iterations: it,
            };
        }
        // Near-coplanar facets count as hidden; if that makes the horizon inconsistent, retry
        // with them counted as visible. Hidden first matters: a flat face of `W` (the simplex
        // of the touching contacts' support points) holds many support points on one
        // hyperplane, and counting its facets visible would rebuild the whole face at every
        // insertion — hundreds of facets late in a search; 2.6× the time on 4-contact `W_c^1`.
        let mut inserted = hull.insert(x, f, -eps, lower) || hull.insert(x, f, eps, lower);
        // A sliver facet is queried in the direction of its simplex's nearest point, whose
        // support point need not lie beyond the facet's own hyperplane (the insertion refuses
        // it: forced in, the same point came back at every step); then the support point in
        // the facet's normal.
        let (plane, is_sliver) = {
            let fa = &hull.facets[f as usize];
            (fa.normal, fa.query != fa.normal)
        };
        if !inserted && is_sliver {
            let (hn, xn) = set.support(&plane);
            attained(hn, plane, tol, &mut upper, &mut best_nu, &mut hull.freeze);
            inserted = hull.insert(xn, f, -eps, lower) || hull.insert(xn, f, eps, lower);
        }
        // A degenerate update (many support points on one hyperplane, e.g. symmetric grasps):
        // retry with support points in slightly tilted directions — still points of W.
        let mut k = 0;
        while !inserted && k < 4 {
            k += 1;
            let mut tilted = normal;
            for (j, t) in tilted.iter_mut().enumerate() {
                *t += 1e-7 * (k as f64) * (((j * 7 + k * 13) % 11) as f64 - 5.0) / 5.0;
            }
            let tilted = scale(1.0 / norm(&tilted), &tilted);
            let (_, xt) = set.support(&tilted);
            if dot(&normal, &xt) > offset + eps {
                inserted = hull.insert(xt, f, eps, lower);
            }
        }
        if !inserted {
            // Keep the facet (its offset stays a valid floor) and refine the others.
            hull.retire(f);
            floor = floor.min(offset);
        }
        it += 1;
    }
}

/// A support value `h = h_W(ν)` attained at `ν`: the upper bound if it is lower. Facets made
/// from then on at or above the target offset need no refinement (`freeze`): the upper bound
/// only falls, so the target only falls with it.
fn attained<const D: usize>(
    h: f64,
    nu: [f64; D],
    tol: f64,
    upper: &mut f64,
    best_nu: &mut [f64; D],
    freeze: &mut f64,
) {
    if h < *upper {
        *upper = h;
        *best_nu = nu;
        *freeze = h - tol * h.abs();
    }
}
