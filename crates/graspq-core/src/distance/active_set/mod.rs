//! Local solution of the force-closure problem `r = min_{‖ν‖=1} h_W(ν)` (ZQ eqs. 36–37 in max
//! form) by an active-set Newton method on its KKT system in the polar form.
//!
//! With `u = ν / h_W(ν)` the problem reads `1/r = max ‖u‖` subject to `h_W(u) ≤ 1`, where
//!
//! * `W_c^1` (eq. 38): `h_W = max_i h_i`, one constraint `h_i(u) ≤ 1` per contact;
//! * `W_c^M` (eqs. 39–40, the `O(m)` form): `h_W = Σ_i max(0, h_i)`, one constraint
//!   `Σ_{i∈P} h_i(u) ≤ 1` over the contacts `P` with `h_i > 0`, and `h_i(u) = 0` for the
//!   contacts `Z` on the switch, whose sets `conv(0 ∪ W_i)` touch with a whole segment.
//!
//! On an active set the KKT conditions are `u = Σ_c λ_c ∇g_c(u)` and `g_c(u) = 0`: the foot of
//! the perpendicular from the origin on the touched face is a combination of support points
//! `x_i = ∇h_i` (eqs. 46–47). A contact *term* touches either at its support point or — when
//! `ν` is normal to the affine hull of `W_i`, the apex of its polar cone, where the support
//! point is undetermined — with the whole of `W_i` (*flat*: `h_i(u) = aᵢᵀu` and `dᵀu = 0` for
//! its tangential columns `d`, with free multipliers). Newton's method uses the exact residual
//! and the Jacobian `[[I − Σ λ ∇²g, −∇g], [∇gᵀ, 0]]`, the Hessians `∇²h_i = ∂x_i/∂u` in closed
//! form ([`support_hessian`]; forward differences of the support points where `h_i` is not twice
//! differentiable); active sets that several first guesses lead to are solved once (a memo of
//! converged systems). It converges quadratically on the curved
//! parts of `W`, where a polytope needs very many points (Levenberg–Marquardt steps take over
//! when Newton's do not descend, from a loose start). Between Newton solves the active set
//! changes by the signs of the multipliers (and, for flat terms, whether the combination lies in
//! `W_i`) and by the most violated contact; a few first active sets are tried (terms at a point,
//! then the least determined one or two flat; for `W_c^M` several widths of "on the switch").
//!
//! The method is local. It only tightens an attained value: the returned `h_W(ν)` is evaluated
//! at the returned `ν` over the whole set, so it is an upper bound of `r` whatever the active
//! set, and callers keep it only when it improves on what they had.
#![allow(clippy::needless_range_loop)] // fixed-size index loops read like the maths
mod driver;
mod kkt;
mod newton;
mod terms;
mod update;

pub use driver::active_set_newton;

#[cfg(test)]
mod tests;
