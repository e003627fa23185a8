//! The signed distances `d(0, W_c^1)` and `d(0, W_c^M)` (ZQ eqs. 8, 10, 36–37): the global
//! maximum of `q_W(u)` over the unit sphere, with the worst direction `u*` and a certified
//! upper bound.
//!
//! The objective is concave and positively homogeneous (docs/design.md), which splits the problem:
//!
//! 1. [`nearest_point`] (GJK/Wolfe) on `W_c^1`. If the origin is separated from the set, the
//!    maximum over the sphere equals the maximum over the ball = the minimum-norm point of the
//!    set, a convex problem solved to a certified gap. For such grasps `d(0, W_c^1) = d(0, W_c^M)`
//!    (where every `q_{W_i} ≥ 0` the two objectives coincide, and elsewhere both are negative),
//!    so the value serves both criteria.
//! 2. Otherwise [`inscribed_radius`] (EPA-style inner polytope) on the requested set gives
//!    `r ∈ [r_lo, r_hi]` globally; `d = −r_hi` is attained at `u = −ν_best`, and `−r_lo` bounds
//!    the true value from above.
//! 3. With exact cones, [`active_set_newton`] then solves the KKT system of the face the search
//!    ended on (polar form, quadratic convergence, whole friction discs lying flat on the face
//!    handled), so `d` is the optimum of the certified region to machine precision rather than
//!    to `tol`. This makes `tol` a speed knob: it sets the width of the global certificate only.
//!
//! The returned `d` is always the objective at the returned `u` (`q(u*) = d` exactly), so it is a
//! lower bound of the true maximum; `bound` is a certified upper bound.
use super::active_set::active_set_newton;
use super::aggregate::{Criterion, WrenchSet};
use super::coaxial_distance::coaxial_distance;
use super::contact::ContactModel;
use super::criteria_agree::{agree_with_w1, needs_w1};
use super::grasp_matrix::ContactColumns;
use super::inscribed_radius::{Inscribed, inscribed_radius};
use super::linalg::{axpy, norm, scale};
use super::nearest_point::{Nearest, nearest_point};
use super::polish::polish;
use super::ray_exit::ray_exit_normal;
use super::spin_cap::{spin_capped, uncapped};
use super::support::Cone;
use crate::error::{GraspqError, Result};
use nalgebra::SVector;

/// Options of the maximiser.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceOptions {
    /// Exact or linearised cones.
    pub cone: Cone,
    /// Relative width of the certified interval at which the global search stops
    /// (`bound − d ≤ tol·|d|`). With exact cones the value `d` is then polished by Newton's
    /// method on the KKT system of the touched face ([`super::active_set`]), so a loose `tol`
    /// still returns the local optimum of the certified region to machine precision; the
    /// certificate only says that no other optimum is better by more than `tol`. Grasps that
    /// are not force closure are always solved to the audit width ([`AUDIT_TOL`]) (a cheap convex
    /// problem); linearised cones get no polish, their `d` is within `tol`.
    pub tol: f64,
    /// Iteration limit of each phase (support points added). The default, 1000, lets nearly
    /// every grasp certify: at 300 a quarter of 16-contact `W_c^M` grasps stopped at the limit.
    pub max_iter: usize,
    /// Answer only "is `d < τ`?" (a ranking or a filter): with `Some(τ)` the search stops as
    /// soon as its certified interval `[d, bound]` excludes `τ`, so `d < τ` is then exactly the
    /// answer, while `d` itself need not be polished and `certified` (the width `tol`) may be
    /// false. A grasp whose value is `τ` to the width `tol` is solved as without a threshold.
    pub threshold: Option<f64>,
}

/// The default certificate width: the true value lies in `[d, bound]` with
/// `bound − d ≤ 1e−4·|d|`. Exact-cone values are Newton-polished whatever the width, so `d` is
/// the optimum of the region the search certified: often the audit value, but only the
/// interval is promised (`docs/wrench.md` reports how often and by how much it differs).
pub const DEFAULT_TOL: f64 = 1e-4;

/// The audit certificate width, [`DistanceOptions::audit`]: the tests that reproduce the
/// papers and the oracle values run at it.
pub const AUDIT_TOL: f64 = 1e-10;

impl Default for DistanceOptions {
    /// Exact cones, `tol =` [`DEFAULT_TOL`] (`1e−4`), 1000 iterations per phase.
    fn default() -> Self {
        DistanceOptions {
            cone: Cone::Exact,
            tol: DEFAULT_TOL,
            max_iter: 1000,
            threshold: None,
        }
    }
}

impl DistanceOptions {
    /// The audit mode: the default options with `tol =` [`AUDIT_TOL`] (`1e−10`).
    pub fn audit() -> Self {
        DistanceOptions {
            tol: AUDIT_TOL,
            ..Self::default()
        }
    }

    /// Checks options that come from a user: `0 < tol < 1`, `max_iter ≥ 1`, and at least three
    /// edges for linearised cones.
    pub fn validate(&self) -> Result<()> {
        let bad = |item: &str, requirement: &str, value: f64| GraspqError::OutOfRange {
            item: item.into(),
            index: 0,
            requirement: requirement.into(),
            value,
        };
        if !(self.tol > 0.0 && self.tol < 1.0) {
            return Err(bad("tol", "in (0, 1)", self.tol));
        }
        if self.max_iter == 0 {
            return Err(bad("max_iter", ">= 1", 0.0));
        }
        if let Some(t) = self.threshold
            && !t.is_finite()
        {
            return Err(GraspqError::NonFinite {
                item: "threshold".into(),
                index: 0,
                value: t,
            });
        }
        if let Cone::Linearised { edges } = self.cone {
            if edges < 3 {
                return Err(bad("cone_edges", ">= 3", edges as f64));
            }
        }
        Ok(())
    }
}

/// A signed distance `d(0, W)` with its worst direction and certificate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Distance<const D: usize> {
    /// `d = q_W(u)`: negative ⇔ force closure; a lower bound of the global maximum, attained.
    pub d: f64,
    /// The worst direction of infinitesimal motion `u*` (unit).
    pub u: SVector<f64, D>,
    /// Whether the grasp is force closure: `d < 0`. A certified answer has `bound < 0` too; an
    /// uncertified interval that straddles zero (`d < 0 ≤ bound`, a budget run out) leaves it
    /// undecided, and `bound < 0` is the certificate to check.
    pub force_closure: bool,
    /// Certified upper bound of the true distance: `d ≤ d_true ≤ bound`.
    pub bound: f64,
    /// Whether `bound − d` met the tolerance (false only at the iteration limit or a numerical
    /// stall; the interval is still valid).
    pub certified: bool,
    /// Support points used by the two phases together.
    pub iterations: usize,
}

impl<const D: usize> Distance<D> {
    /// Width of the certified interval, `bound − d ≥ 0`.
    pub fn gap(&self) -> f64 {
        self.bound - self.d
    }
}

/// The directions a local look near `u` tries (module docs of [`super::ray_exit`]): `u` itself,
/// then `−n` for the normals `n` where the rays from the origin along `−u` and along `u` leave
/// `W` — the second ray because grasps near a symmetric one often have two worst directions,
/// nearly opposite. The rays start inside `W` only where the grasp looks force closure
/// (`q(u) < 0`), so elsewhere only `u` is tried. `visit(u, q(u))` returns `true` to stop.
fn local_look<const D: usize>(
    set: &WrenchSet<'_, D>,
    u: &[f64; D],
    mut visit: impl FnMut(&[f64; D], f64) -> bool,
) {
    // Values count only at unit directions (`q(0) = 0` is no value on the sphere): a hint that
    // is not one (e.g. the zero direction of a flat set) is normalised, or gives no look.
    let len = norm(u);
    if !(len.is_finite() && len > 1e-6) {
        return;
    }
    let u = &scale(1.0 / len, u);
    let q0 = set.q(u);
    if visit(u, q0) || q0.is_nan() || q0 >= 0.0 {
        return;
    }
    for e in [scale(-1.0, u), *u] {
        if let Some((n, h)) = ray_exit_normal(set, &e, RAY_STEPS) {
            if visit(&scale(-1.0, &n), -h) {
                return;
            }
        }
    }
}

/// Whether `d(0, W) > threshold` is shown by a value the objective attains near `u`, a worst
/// direction of a nearby grasp (e.g. the previous point of a search): `q` (eq. 9) at the
/// directions of a local look (see [`local_worst_direction`]). Every attained value is a lower
/// bound of the maximum over the sphere, so `true` is never wrong; `false` means only that the
/// look could not tell. Used to reject line-search points of grasp searches without the global
/// certificate ([`crate::grasp_search::optimizer`]).
pub(crate) fn distance_exceeds<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    cone: Cone,
    u: &[f64; D],
    threshold: f64,
) -> bool {
    let set = WrenchSet {
        cols,
        criterion,
        cone,
    };
    let mut exceeds = false;
    local_look(&set, u, |_, q| {
        exceeds = q > threshold;
        exceeds
    });
    exceeds
}

/// The best direction of a local look near `u` and its value `q`: `u`, and the supporting
/// normals where the rays from the origin along `∓u` leave `W` ([`ray_exit_normal`]). It is
/// usually the worst direction of the nearby local maximum (exactly so on a flat facet of `W`),
/// but it is not certified: `q` is only a lower bound of `d(0, W)`. Grasp searches take their
/// gradient samples from it ([`crate::grasp_search::optimizer`]).
pub(crate) fn local_worst_direction<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    cone: Cone,
    u: &[f64; D],
) -> ([f64; D], f64) {
    let set = WrenchSet {
        cols,
        criterion,
        cone,
    };
    let mut best = (*u, f64::NEG_INFINITY);
    local_look(&set, u, |v, q| {
        if q > best.1 {
            best = (*v, q);
        }
        false
    });
    best
}

/// Advancement steps per ray of a local look. On the ZQ hammer's line searches one step (one
/// GJK solve from the supporting hyperplane of `u`) rejects nearly as many points as four (a
/// `W_c^M` trial kept 85 evaluations instead of 77) at 40% of the cost per look.
const RAY_STEPS: usize = 1;

/// `2^k` nearest `x > 0` (and its inverse), clamped to the normal range: multiplying by it is
/// exact, so a set and its normalised copy have the same shape to the last bit.
fn power_of_two(x: f64) -> (f64, f64) {
    if !(x.is_finite() && x > 0.0) {
        return (1.0, 1.0);
    }
    let k = (x.log2().round() as i64).clamp(-1000, 1000);
    let pow = |k: i64| f64::from_bits(((1023 + k) as u64) << 52);
    (pow(k), pow(-k))
}

/// `d(0, W)` for the contacts' columns (the core of every public distance call).
///
/// The wrench set is first scaled by a power of two so that its extent is about one: `d` is
/// homogeneous of degree one in `W` (ZQ Theorem 1's `G' = λG`), the scaling is exact, and
/// every tolerance below is then relative to the set's size. Lengths of 1e±100, friction
/// coefficients of 1e13 and torsion coefficients of 1e6 give the same digits as unit ones.
/// Extreme coefficients are first folded into their columns ([`ContactColumns::folded`]).
pub(crate) fn distance_of<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Distance<D> {
    distance_of_columns(cols, criterion, opts, true)
}

/// [`distance_of`] for columns that need not come from contacts (e.g. a linear image `T⁻¹ W`
/// of a task ellipsoid): the coaxial slices of [`super::coaxial`] rest on the rotational
/// symmetry of real contacts, which a general linear map breaks, so they are not tried.
pub(crate) fn distance_of_linear_image<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
) -> Distance<D> {
    distance_of_columns(cols, criterion, opts, false)
}

fn distance_of_columns<const D: usize>(
    cols: &[ContactColumns<D>],
    criterion: Criterion,
    opts: &DistanceOptions,
    coaxial: bool,
) -> Distance<D> {
    let folded: Vec<ContactColumns<D>> = cols.iter().map(|c| c.folded()).collect();
    let extent = |cols: &[ContactColumns<D>]| cols.iter().map(|c| c.extent()).fold(0.0, f64::max);
    if let Some((capped, mask)) = spin_capped(&folded) {
        // torsion that dwarfs the grasp: solved capped, the interval carried back
        // (super::spin_cap)
        let (size, inv) = power_of_two(extent(&capped));
        let r = distance_of_folded(capped, size, inv, criterion, opts, coaxial);
        let (size, inv) = power_of_two(extent(&folded));
        let unit: Vec<ContactColumns<D>> = folded.iter().map(|c| c.scaled(inv)).collect();
        return uncapped(&unit, &mask, size, criterion, opts, r);
    }
    let (size, inv) = power_of_two(extent(&folded));
    distance_of_folded(folded, size, inv, criterion, opts, coaxial)
}

/// [`distance_of_columns`] of folded columns, normalised by the exact power of two `inv`
/// (`size = 1/inv`).
fn distance_of_folded<const D: usize>(
    mut unit: Vec<ContactColumns<D>>,
    size: f64,
    inv: f64,
    criterion: Criterion,
    opts: &DistanceOptions,
    coaxial: bool,
) -> Distance<D> {
    for c in &mut unit {
        *c = c.scaled(inv);
    }
    let opts = &DistanceOptions {
        threshold: opts.threshold.map(|t| t * inv),
        ..*opts
    };
    let solve = |cols: &[ContactColumns<D>], criterion: Criterion, opts: &DistanceOptions| {
        coaxial
            .then(|| coaxial_distance(cols, criterion, opts))
            .flatten()
            .unwrap_or_else(|| unit_distance(cols, criterion, opts))
    };
    let w1_columns = |unit: &[ContactColumns<D>]| {
        if opts.cone == Cone::Exact {
            linear_soft_fingers_as_pieces(unit)
        } else {
            unit.to_vec()
        }
    };
    let mut r = match criterion {
        Criterion::W1 => solve(&w1_columns(&unit), criterion, opts).0,
        Criterion::WM => {
            let (r, flat) = solve(&unit, criterion, opts);
            let set1 = WrenchSet {
                cols: &unit,
                criterion: Criterion::W1,
                cone: opts.cone,
            };
            if needs_w1(&r, flat, unit.len(), set1.zero()) {
                // the W_c^1 answer exactly as a W_c^1 call computes it (no threshold)
                let plain = DistanceOptions {
                    threshold: None,
                    ..*opts
                };
                let (r1, _) = solve(&w1_columns(&unit), Criterion::W1, &plain);
                let set = WrenchSet { criterion, ..set1 };
                agree_with_w1(&set, r, &r1, opts.tol)
            } else {
                r
            }
        }
    };
    r.d *= size;
    r.bound *= size;
    r
}

/// `W_c^1` with every SFCl contact replaced by the pieces of its bicone (eq. 3): the disc of its
/// tangential forces (a PCwF contact, eq. 2) and its two spin tips `a ± μ_s s` (frictionless
/// points, eq. 1). The bicone is the convex hull of its rim and its tips, so `W_c^1 = conv ⋃ W_i`
/// (eqs. 24, 38) is the same set to the last bit of every support value; but a worst direction
/// where rim and tip tie — common with soft fingers, e.g. at the optimum of every parallel-jaw
/// grasp — is then a tie between two contacts, which the KKT solve of
/// [`super::active_set`] handles, instead of a kink inside one contact's support function,
/// which it cannot (the polished `d` stayed 7e-5 away from the optimum there). Not valid for
/// `W_c^M`, whose Minkowski sums take each contact whole.
fn linear_soft_fingers_as_pieces<const D: usize>(
    cols: &[ContactColumns<D>],
) -> Vec<ContactColumns<D>> {
    let mut out = Vec::with_capacity(cols.len() + 2);
    for c in cols {
        match c.model {
            ContactModel::Sfcl { mu, mu_s } => {
                out.push(ContactColumns {
                    model: ContactModel::Pcwf { mu },
                    s: [0.0; D],
                    ..*c
                });
                for sign in [1.0, -1.0] {
                    out.push(ContactColumns {
                        a: axpy(&c.a, sign * mu_s, &c.s),
                        b: [0.0; D],
                        c: [0.0; D],
                        s: [0.0; D],
                        model: ContactModel::Fpc,
                    });
                }
            }
            _ => out.push(*c),
        }
    }
    out
}

/// The answer from a certified interval `[d, bound]` attained at `u` (ZQ eq. 8's three cases):
/// values within the set's zero of the origin are the boundary case `d = 0` (not force
/// closure, whatever the rounding in this frame); `force_closure ⇔ d < 0`; `certified` only
/// when `bound − d ≤ tol·|d|`.
pub(super) fn answer<const D: usize>(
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
/// the criterion, see [`super::criteria_agree`]).
pub(super) fn unit_distance<const D: usize>(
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
