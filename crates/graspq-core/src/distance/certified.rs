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
use super::result::{Distance, DistanceOptions};
use super::unit::unit_distance;
use crate::distance::coaxial_distance::coaxial_distance;
use crate::distance::criteria_agree::{agree_with_w1, needs_w1};
use crate::distance::ray_exit::ray_exit_normal;
use crate::distance::spin_cap::{spin_capped, uncapped};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{axpy, norm, scale};
use crate::wrench_set::support::Cone;

/// The directions a local look near `u` tries (module docs of [`crate::distance::ray_exit`]): `u` itself,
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
/// of a task ellipsoid): the coaxial slices of [`crate::distance::coaxial`] rest on the rotational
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
        // (crate::distance::spin_cap)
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
/// [`crate::distance::active_set`] handles, instead of a kink inside one contact's support function,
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
