//! The minimal friction coefficient for force closure:
//! `μ* = inf{μ : the grasp is force closure when every frictional contact has friction μ}`,
//! with `μ_s` held fixed for soft fingers and FPC contacts frictionless. Exact, with a
//! certified interval `[lower, upper]`, `upper/lower − 1 ≤ 1e−9`.
//!
//! # Method
//!
//! Force closure does not depend on `W_c^1` vs `W_c^M` nor on the frame, so the grasp is
//! taken as `W_c^1` in its invariant columns (ZQ eqs. 28–32). Contact `i`'s support function
//! (ZQ eqs. 42–45) with `f = a_i·u`, `ψ = ‖B_iᵀu‖` (`B_i = [b_i c_i]`), `σ = s_i·u` is
//! `q_i(u; μ) = f − μψ` (PCwF), `f − max(μψ, μ_s|σ|)` (SFCl), `f − (μ²ψ² + μ_s²σ²)^½` (SFCe),
//! `f` (FPC), and the grasp is not force closure at `μ` iff some `u ≠ 0` has `q_i(u; μ) ≥ 0`
//! for every `i` (ZQ eq. 8). Cones grow with `μ`, so
//!
//! `μ* = sup_u r(u)`, `r(u) = min_i ρ_i(u)`, `ρ_i(u) = max{μ ≥ 0 : q_i(u; μ) ≥ 0}`
//!
//! in closed form: `f/ψ` (PCwF, SFCl when `f ≥ μ_s|σ|`), `(f² − μ_s²σ²)^½/ψ` (SFCe when
//! `f ≥ μ_s|σ|`), `+∞` where `ψ = 0` and the μ-free part holds (`f ≥ 0`, `f ≥ μ_s|σ|`), and
//! `u` is no witness where the μ-free part fails. This is a generalised fractional program
//! (a max-min of ratios of a linear and a convex function over a cone). It is solved by the
//! Crouzeix–Ferland–Schaible iteration: with `μ_k = r(u_{k−1})`,
//!
//! `u_k = argmax_{‖u‖≤1} min_i w_i q_i(u; μ_k)`, `w_i = 1/ψ_i(u_{k−1})`,
//!
//! which is exactly the `W_c^1` distance of the grasp at `μ = μ_k` with contact `i`'s columns
//! scaled by `w_i` — its separated (GJK) branch, a convex problem solved to the audit width.
//! Every `u_k` with a positive value has `q_i(u_k; μ_k) > 0` for all `i`, so
//! `μ_{k+1} = r(u_k) > μ_k`: the iterates are certified lower bounds, each attained by a
//! direction `u_k` that separates the origin from `W_c^1(μ_{k+1})` (to rounding). The weights
//! make the iteration superlinear (CFS 1985): a handful of GJK solves from `μ = 0`.
//!
//! # To `1e−9`: exact subproblems, second order, flat contacts
//!
//! Near `μ*` GJK stops about `1e−8` short, so the last rounds solve the subproblem as an SOCP
//! (`solve::separating_direction`, to about `1e−12`). The witness is then polished, first by
//! sequential linear programming on `max_u r(u)` (`polish_witness`: `r` has a kink where
//! contacts tie), then by Newton's method on the KKT system of the ties with the ratios'
//! Hessians (`friction_newton`), which converges where fewer contacts tie than the sphere has
//! dimensions (a curved ridge, on which linear steps crawl). Two kinds of maximiser no smooth
//! iteration reaches are looked for directly (`friction_flat`): a contact lying *flat* on the
//! hyperplane `u⊥` (all its columns orthogonal to `u`, so `q_i ≡ 0` and `ρ_i` is `0/0`), and
//! the twist about the line through two point contacts, orthogonal to both of their column
//! spans, which only the other contacts resist.
//!
//! # The upper bound
//!
//! The upper bound is a certificate of force closure at `μ_hi = μ_lo(1 + δ)` for the smallest
//! `δ` of `5e−10, 9e−10, 1e−8, …, 1e−3` that shows it. First a strictly internal force
//! (`solve::internal_force`): forces strictly inside every cone that balance (an SOCP), checked
//! in closed form after a least-norm correction of the solver's residual, with the grasp matrix
//! onto. Then, if that fails, a polytope built for the purpose (`certify_closure`): the support
//! points of every contact around the worst direction `u*` of the lower bound, whose inscribed
//! radius about the origin is positive — `0 ∈ int conv P ⊂ W_c^1(μ_hi)` (the inner-polytope
//! certificate of ZQ eq. 36's distance, on a finite set). Where it is shown only above `1e−9`,
//! sign-only distances at the smaller steps (`probe_witness`) look for a better witness, and
//! the iteration resumes from one (at most three times). If both fail, the flat witnesses are
//! tried once (the iteration resumes from a better one), then a full distance at
//! `μ_lo(1 + 1e−3)`, which gives either a new witness or a loose upper bound
//! (`certified = false`).
//!
//! # `μ* = +∞`, decided exactly
//!
//! `μ* = +∞` iff some `u ≠ 0` has `B_iᵀu = 0` for every frictional contact and its μ-free parts
//! hold (a sequence `u_k` on the sphere with `r(u_k) → ∞` has `ψ_i(u_k) → 0`; its limit point
//! is such a `u`, the conditions being closed). Such a `u` exists iff the origin is not in the
//! interior of the polytope of the points `a_i` (FPC, PCwF), `a_i ± μ_s s_i` (soft fingers) and
//! `±b_i, ±c_i` (every frictional contact): `u·(±b_i) ≥ 0` forces `b_iᵀu = 0`. This is one
//! `W_c^1` distance of frictionless contacts — the grasp "at `μ = ∞`".
//!
//! `μ* = 0` (with `upper = 0`) where the grasp is force closure at `μ = 0`.
use crate::control::Control;
use crate::convex::inscribed_radius::{Inscribed, inscribed_radius};
use crate::convex::nearest_point::{Nearest, nearest_point};
use crate::distance::batch::{BatchSpec, Built, batch_builder};
use crate::distance::certified::distance_of;
use crate::distance::result::{AUDIT_TOL, DistanceOptions};
use crate::error::Result;
use crate::load::friction_flat::{flat_rounds, pair_witness};
use crate::load::friction_newton::newton_polish;
use crate::load::friction_ratio::{ratio, ratio_model, weights};
use crate::load::friction_socp::socp_rounds;
use crate::rows::{self, OnError, Rows};
use crate::solve::{internal_force_certifies, max_min_step};
use crate::wrench_set::aggregate::{Criterion, WrenchSet};
use crate::wrench_set::contact::ContactModel;
use crate::wrench_set::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp, TorqueFrame};
use crate::wrench_set::linalg::norm;
use crate::wrench_set::names::ContactKind;
use crate::wrench_set::support::{Cone, contact_support};

/// The minimal friction coefficient `μ*` for force closure and its certified interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinFriction {
    /// `μ*`: the certified lower bound (attained: the grasp is not force closure at `lower`,
    /// to rounding); `+∞` where no `μ` suffices, `0` where the grasp is force closure
    /// without friction.
    pub mu: f64,
    /// Certified lower bound of `μ*` (a direction separates the origin from `W_c^1(lower)`).
    pub lower: f64,
    /// Certified upper bound: the grasp is force closure at `upper` (`+∞` if none was found).
    pub upper: f64,
    /// Whether `upper/lower − 1 ≤ 1e−9` (or both are `0` or both `+∞`; `upper ≤ 1e−9` when
    /// `lower = 0`).
    pub certified: bool,
    /// Convex subproblems solved (GJK solves and distances).
    pub iterations: usize,
}

/// The relative width at which the interval counts as exact.
pub const MIN_FRICTION_TOL: f64 = 1e-9;

/// The step above the lower bound at which force closure is certified.
const DELTA: f64 = 5e-10;

/// The relative steps above the lower bound at which force closure is tried, smallest first.
const STEPS: [f64; 8] = [DELTA, 9e-10, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3];

/// Steps of the witness polish ([`polish_witness`]).
const POLISH_STEPS: usize = 12;

/// Rounds of distance probes below an upper bound wider than `1e−9` ([`probe_witness`]).
const MAX_PROBES: usize = 3;

/// Iteration limit of the fractional iteration (it usually stops after 3–8).
const MAX_ROUNDS: usize = 60;

/// The columns with every frictional contact's `μ` replaced (FPC stays frictionless).
fn with_mu<const D: usize>(cols: &[ContactColumns<D>], mu: f64) -> Vec<ContactColumns<D>> {
    cols.iter()
        .map(|c| ContactColumns {
            model: c.model.with_mu(mu),
            ..*c
        })
        .collect()
}

/// The linear model of `r` at `u` for [`max_min_step`]: every contact's ratio `ρ_i` with its
/// gradient (pieces), and the μ-free parts `a_i·u − μ_s|s_i·u| ≥ 0` where the ratio does not
/// hold them (frictionless contacts, soft fingers' spin, contacts with `B_iᵀu = 0`).
type Linear = (f64, Vec<f64>);
fn linear_model<const D: usize>(
    cols: &[ContactColumns<D>],
    u: &[f64; D],
) -> (Vec<Linear>, Vec<Linear>) {
    let (pieces, ties) = ratio_model(cols, u);
    (
        pieces.iter().map(|p| (p.value, p.grad.to_vec())).collect(),
        ties.iter().map(|g| (g.value, g.grad.to_vec())).collect(),
    )
}

/// Polishes the witness `u` of the lower bound by sequential linear programming on
/// `max_u r(u)` ([`max_min_step`], trust region on the sphere): near `μ*` the convex subproblem
/// stops at its budget with `u` off by about `1e−8`, and `r` has a kink at its maximiser, where
/// the linear model is exact to first order. Every accepted `u` is checked by the closed-form
/// `r(u)`, so the lower bound stays certified whatever the steps do.
fn polish_witness<const D: usize>(
    cols: &[ContactColumns<D>],
    lower: f64,
    u: [f64; D],
) -> (f64, [f64; D]) {
    let (mut best, mut u) = (lower, u);
    let mut trust = 1e-3;
    for _ in 0..POLISH_STEPS {
        let (pieces, cons) = linear_model(cols, &u);
        if pieces.is_empty() {
            break;
        }
        let Some((step, _)) = max_min_step(&pieces, &cons, &u, trust) else {
            break;
        };
        let v: [f64; D] = std::array::from_fn(|k| u[k] + step[k]);
        let n = norm(&v);
        let v = v.map(|x| x / n);
        let r = ratio(cols, &v);
        if r > best {
            let gain = r - best;
            (best, u) = (r, v);
            trust = (2.0 * trust).min(0.1);
            if gain <= 1e-13 * best {
                break;
            }
        } else {
            trust *= 0.25;
            if trust < 1e-13 {
                break;
            }
        }
    }
    (best, u)
}

/// The subproblem: the maximiser of `min_i w_i q_i(u; μ)` over the unit ball when it is
/// positive (the separated branch of the `W_c^1` distance), `None` when the origin is in the
/// weighted set (to GJK's tolerance). Returns the GJK iterations too.
fn separate<const D: usize>(
    cols: &[ContactColumns<D>],
    mu: f64,
    w: &[f64],
) -> (Option<[f64; D]>, usize) {
    let set_cols: Vec<ContactColumns<D>> = with_mu(cols, mu)
        .iter()
        .zip(w)
        .map(|(c, &wi)| c.folded().scaled(wi))
        .collect();
    let set = WrenchSet {
        cols: &set_cols,
        criterion: Criterion::W1,
        cone: Cone::Exact,
    };
    match nearest_point(&set, AUDIT_TOL, 1000) {
        // any direction GJK ends on is a candidate witness: its ratio decides (near `μ*` GJK
        // stops at its iteration limit with a gap of about 1e-8 of the set's size)
        Nearest::Separated { u, iterations, .. } => (Some(u), iterations),
        Nearest::Inside { iterations, .. } => (None, iterations),
    }
}

/// The fractional iteration on the subproblem solved as an SOCP
/// ([`separating_direction`]), from the witness `u` of `lower`, until a round gains less than
/// `1e−13` relative. Every accepted direction is checked by the closed-form `r(u)`.
fn exact_rounds<const D: usize>(
    cols: &[ContactColumns<D>],
    lower: f64,
    u: [f64; D],
    iterations: &mut usize,
) -> (f64, [f64; D]) {
    if !(lower > 0.0 && lower.is_finite()) {
        return (lower, u);
    }
    socp_rounds(
        cols,
        &[],
        lower,
        u,
        |v| Some((ratio(cols, v), *v)),
        iterations,
    )
}

/// A witness of "not force closure at `mu`" from a full distance that asks only the sign
/// ([`closure`] with the oracle's budget, [`PROBE`]): its worst direction `u` when `d ≥ 0`
/// (attained), with `r(u) ≥ mu` (to rounding).
fn probe_witness<const D: usize>(cols: &[ContactColumns<D>], mu: f64) -> Option<(f64, [f64; D])> {
    let (Some(false), u) = closure(&with_mu(cols, mu), &PROBE) else {
        return None;
    };
    let value = ratio(cols, &u);
    (value.is_finite() && value > 0.0).then_some((value, u))
}

/// Only the sign is asked of a [`closure`] distance: it stops as soon as `[d, bound]` excludes
/// zero.
const SIGN: DistanceOptions = DistanceOptions {
    cone: Cone::Exact,
    tol: 0.5,
    max_iter: 1000,
    threshold: Some(0.0),
};

/// The budget of a probe ([`probe_witness`]) within `1e−9 … 1e−3` of `μ*`, where the inner
/// polytope needs more than the default 1000 points.
const PROBE: DistanceOptions = DistanceOptions {
    cone: Cone::Exact,
    tol: 1e-6,
    max_iter: 20_000,
    threshold: Some(0.0),
};

/// The verdict of a full distance: `Some(true)` certified force closure (`bound < 0`),
/// `Some(false)` with a witness `u` (`d ≥ 0` attained), `None` undecided.
fn closure<const D: usize>(
    cols: &[ContactColumns<D>],
    opts: &DistanceOptions,
) -> (Option<bool>, [f64; D]) {
    let r = distance_of(cols, Criterion::W1, opts);
    let u: [f64; D] = r.u.into();
    if r.bound < 0.0 {
        (Some(true), u)
    } else if r.d >= 0.0 {
        (Some(false), u)
    } else {
        (None, u)
    }
}

/// Whether the grasp is force closure at `μ`, shown by a polytope inside `W_c^1(μ)` that holds
/// the origin in its interior (its inscribed radius about the origin is positive): the support
/// points of every `W_i(μ)` (ZQ eqs. 42–45) in the directions `u`, `u ± η e_k` (rings
/// `η = 1e−6 … 1e−3`) and `±e_k`. With `u` the worst direction at the lower bound, the
/// polytope's facets near the origin are within `O(η²)` of `W_c^1(μ)`'s boundary, while the
/// origin lies `O((μ − μ*)ψ)` inside it. `false` means only "not shown".
fn certify_closure<const D: usize>(cols: &[ContactColumns<D>], mu: f64, u: &[f64; D]) -> bool {
    let hi: Vec<ContactColumns<D>> = with_mu(cols, mu).iter().map(|c| c.folded()).collect();
    let mut dirs = vec![*u];
    for k in 0..D {
        for sign in [1.0, -1.0] {
            for eta in [1e-6, 1e-5, 1e-4, 1e-3] {
                let mut v = *u;
                v[k] += sign * eta;
                dirs.push(v);
            }
            let mut e = [0.0; D];
            e[k] = sign;
            dirs.push(e);
        }
    }
    let pts: Vec<ContactColumns<D>> = hi
        .iter()
        .flat_map(|c| {
            dirs.iter()
                .map(|v| fpc_point(contact_support(c, &v.map(|x| -x), Cone::Exact).1))
        })
        .collect();
    let set = WrenchSet {
        cols: &pts,
        criterion: Criterion::W1,
        cone: Cone::Exact,
    };
    matches!(
        inscribed_radius(&set, &[], 0.5, 3000, Some(0.0)),
        Inscribed::Radius { lower, .. } if lower > 0.0
    )
}

/// A frictionless "contact" whose wrench set is the single point `a`.
fn fpc_point<const D: usize>(a: [f64; D]) -> ContactColumns<D> {
    ContactColumns {
        a,
        b: [0.0; D],
        c: [0.0; D],
        s: [0.0; D],
        model: ContactModel::Fpc,
    }
}

/// Whether `μ* = +∞` (module docs): the frictionless grasp of the points `a_i`, `a_i ± μ_s s_i`
/// and `±b_i, ±c_i` is not force closure.
fn needs_infinite_friction<const D: usize>(cols: &[ContactColumns<D>]) -> bool {
    let point = fpc_point::<D>;
    let mut pts = Vec::with_capacity(5 * cols.len());
    for c in cols {
        let mu_s = c.model.mu_s();
        if mu_s > 0.0 && c.s.iter().any(|&x| x != 0.0) {
            for sign in [1.0, -1.0] {
                pts.push(point(std::array::from_fn(|k| {
                    c.a[k] + sign * mu_s * c.s[k]
                })));
            }
        } else {
            pts.push(point(c.a));
        }
        if c.model != ContactModel::Fpc {
            for t in [c.b, c.c] {
                if t.iter().any(|&x| x != 0.0) {
                    pts.push(point(t));
                    pts.push(point(t.map(|x| -x)));
                }
            }
        }
    }
    closure(&pts, &SIGN).0 != Some(true)
}

/// `μ*` of the contacts' columns (module docs).
pub(crate) fn min_friction_of<const D: usize>(cols: &[ContactColumns<D>]) -> MinFriction {
    let mut iterations = 1;
    if needs_infinite_friction(cols) {
        return MinFriction {
            mu: f64::INFINITY,
            lower: f64::INFINITY,
            upper: f64::INFINITY,
            certified: true,
            iterations,
        };
    }
    let done = |lower: f64, upper: f64, iterations: usize| MinFriction {
        mu: lower,
        lower,
        upper,
        certified: upper == lower || upper <= lower * (1.0 + MIN_FRICTION_TOL),
        iterations,
    };
    // μ = 0: a separating direction starts the iteration; otherwise the grasp is force
    // closure without friction (μ* = 0) or on the boundary there.
    iterations += 1;
    let (mut lower, mut u) = match separate(cols, 0.0, &vec![1.0; cols.len()]) {
        (Some(u), _) => (ratio(cols, &u).max(0.0), u),
        (None, _) => match closure(&with_mu(cols, 0.0), &SIGN) {
            (Some(true), _) => return done(0.0, 0.0, iterations),
            (_, u) => (ratio(cols, &u).max(0.0), u),
        },
    };
    // the twists about the lines through two point contacts (no iteration reaches them)
    if let Some((r, v)) = pair_witness(cols)
        && r > lower
    {
        (lower, u) = (r, v);
    }
    let mut upper = f64::INFINITY;
    let mut flat_tried = false;
    let mut probes = 0;
    for _ in 0..MAX_ROUNDS {
        // the fractional iteration from the witness u
        for _ in 0..MAX_ROUNDS {
            if !(lower > 0.0 && lower.is_finite()) {
                break;
            }
            iterations += 1;
            let (next, _) = separate(cols, lower, &weights(cols, &u));
            let Some(v) = next else { break };
            let r = ratio(cols, &v);
            if r.is_nan() || r <= lower {
                break;
            }
            let stalled = r <= lower * (1.0 + 1e-13);
            (lower, u) = (r, v);
            if stalled {
                break;
            }
        }
        // the same iteration on exact subproblems (an SOCP to ~1e-12 where GJK stops ~1e-8
        // short), then the witness polish
        (lower, u) = exact_rounds(cols, lower, u, &mut iterations);
        if lower > 0.0 && lower.is_finite() {
            (lower, u) = polish_witness(cols, lower, u);
            (lower, u) = newton_polish(cols, lower, u);
        }
        // the certificate above it: a polytope of support points inside W_c^1(hi) that holds
        // the origin in its interior, at the smallest step that shows it
        iterations += 1;
        if let Some(hi) = STEPS.iter().find_map(|&step| {
            let hi = if lower > 0.0 {
                lower * (1.0 + step)
            } else {
                step
            };
            (internal_force_certifies(cols, hi) || certify_closure(cols, hi, &u)).then_some(hi)
        }) {
            upper = hi;
            // shown only above 1e-9: a distance below it may find a better witness (a maximiser
            // none of the iterations reached), and the iteration resumes from it
            if upper > lower * (1.0 + MIN_FRICTION_TOL) && probes < MAX_PROBES && lower > 0.0 {
                probes += 1;
                let better = STEPS
                    .iter()
                    .map(|&step| lower * (1.0 + step))
                    .take_while(|&mu| mu < upper)
                    .find_map(|mu| {
                        iterations += 1;
                        probe_witness(cols, mu).filter(|&(r, _)| r > lower)
                    });
                if let Some((r, v)) = better {
                    (lower, u) = (r, v);
                    continue;
                }
            }
            break;
        }
        // none did: a witness on which a contact lies flat, or the full distance a little
        // higher, a witness or a (loose) upper bound
        if !flat_tried {
            flat_tried = true;
            if let Some((r, v)) = flat_rounds(cols, lower, &u, &mut iterations) {
                (lower, u) = (r, v);
                continue;
            }
        }
        let hi = if lower > 0.0 { lower * 1.001 } else { 1e-3 };
        iterations += 1;
        match closure(&with_mu(cols, hi), &SIGN) {
            (Some(true), _) => {
                upper = hi;
                break;
            }
            (Some(false), v) if ratio(cols, &v) > lower => (lower, u) = (ratio(cols, &v), v),
            _ => {
                // a loose bracket by doubling (μ* is finite: the test at μ = ∞ passed)
                let mut h = hi;
                for _ in 0..60 {
                    h *= 2.0;
                    iterations += 1;
                    if closure(&with_mu(cols, h), &SIGN).0 == Some(true) {
                        upper = h;
                        break;
                    }
                }
                break;
            }
        }
    }
    let mut r = done(lower, upper, iterations);
    if lower == 0.0 && upper <= MIN_FRICTION_TOL {
        // boundary at μ = 0: the infimum is 0, to the absolute width 1e-9
        r.certified = true;
    }
    r
}

/// The invariant-frame columns of a grasp's contacts (force closure does not depend on the
/// frame); the grasp's own columns when it already is, or when its points coincide.
macro_rules! min_friction_api {
    ($ty:ty) => {
        impl $ty {
            /// The minimal friction coefficient `μ*` for force closure with its certified
            /// interval (module [`crate::load::min_friction`]; ZQ eqs. 8, 36, 42–45). The
            /// contacts' own `μ` is ignored; `μ_s` is kept.
            pub fn min_friction(&self) -> MinFriction {
                if self.frame() == TorqueFrame::Invariant {
                    return min_friction_of(self.columns());
                }
                match <$ty>::new(self.contacts().to_vec(), TorqueFrame::Invariant) {
                    Ok(g) => min_friction_of(g.columns()),
                    Err(_) => min_friction_of(self.columns()),
                }
            }
        }
    };
}

min_friction_api!(SpatialGrasp);
min_friction_api!(PlanarGrasp);

/// A batch of grasps for [`min_friction_batch`]: flat row-major arrays as in
/// [`crate::distance::batch::BatchSpec`], without `μ` (it is what is computed).
#[derive(Debug, Clone, Copy)]
pub struct FrictionBatchSpec<'a> {
    /// 3 (spatial) or 2 (planar).
    pub dim: usize,
    /// Number of grasps `B`.
    pub grasps: usize,
    /// Contacts per grasp `m`.
    pub contacts: usize,
    /// `B·m·dim` contact positions.
    pub points: &'a [f64],
    /// `B·m·dim` unit inward normals.
    pub normals: &'a [f64],
    /// Optional `B·m·3` first tangents (spatial only; `μ*` does not depend on them).
    pub tangents: Option<&'a [f64]>,
    /// Contact model kind (`fpc` contacts need no friction: `μ*` is `0` or `+∞`).
    pub contact: ContactKind,
    /// `μ_s` for soft fingers: one value, one per grasp or one per contact.
    pub mu_s: &'a [f64],
}

/// `μ*` for every grasp of the batch, in parallel ([`min_friction_batch_with`] without a
/// [`Control`]).
pub fn min_friction_batch(
    spec: &FrictionBatchSpec<'_>,
    threads: Option<usize>,
) -> Result<Vec<MinFriction>> {
    min_friction_batch_with(spec, threads, &Control::default())
}

/// `μ*` for every grasp of the batch, in parallel on the shared pool of
/// [`crate::distance::batch::distance_batch`], checking `control` between grasps (one progress step per grasp).
/// The arrays are checked as by [`crate::distance::batch::distance_batch`] (each grasp is built with the
/// placeholder `μ = 1`, so errors name the same entries).
pub fn min_friction_batch_with(
    spec: &FrictionBatchSpec<'_>,
    threads: Option<usize>,
    control: &Control,
) -> Result<Vec<MinFriction>> {
    min_friction_batch_rows(spec, threads, control, OnError::Raise)?
        .into_all("min_friction_batch results")
}

/// [`min_friction_batch_with`], with bad grasps either the batch's error ([`OnError::Raise`])
/// or left out and listed by index with their errors ([`OnError::Skip`]).
pub fn min_friction_batch_rows(
    spec: &FrictionBatchSpec<'_>,
    threads: Option<usize>,
    control: &Control,
    on_error: OnError,
) -> Result<Rows<MinFriction>> {
    let batch = BatchSpec {
        dim: spec.dim,
        grasps: spec.grasps,
        contacts: spec.contacts,
        points: spec.points,
        normals: spec.normals,
        tangents: spec.tangents,
        mu: &[1.0],
        mu_s: spec.mu_s,
        contact: spec.contact,
        torque_origin: None,
        length_scale: None,
        criterion: Criterion::W1,
        options: DistanceOptions::default(),
    };
    let build = batch_builder(&batch, threads)?;
    let one = |g: usize| -> Result<MinFriction> {
        control.step()?;
        Ok(match build(g)? {
            Built::Spatial(s) => s.min_friction(),
            Built::Planar(p) => p.min_friction(),
        })
    };
    let b = spec.grasps;
    let check = |g: usize| build(g).map(|_| ());
    rows::run(
        "min_friction_batch results",
        b,
        threads,
        control,
        on_error,
        check,
        one,
    )
}
