//! The exact stage of the minimal friction `μ*` ([`crate::load::min_friction`]): a fractional
//! iteration on SOCP subproblems ([`crate::solve::separating_direction`]), shared by the general
//! witnesses and the flat ones ([`crate::load::friction_flat`]).
use crate::load::friction_ratio::unit_weights;
use crate::solve::separating_direction;
use crate::wrench_set::grasp_matrix::ContactColumns;

/// Rounds of the fractional iteration on exact (SOCP) subproblems.
const EXACT_ROUNDS: usize = 8;

/// The fractional iteration on SOCP subproblems over the contacts `sub`, with the extra
/// conditions `e·u = 0` for `e` in `orthogonal`, from `(mu, u)`: each round maximises
/// [`separating_direction`] at the current `mu` and moves to the direction's value as `judge`
/// gives it (the closed-form `r` on all the grasp's contacts, with the direction it holds for),
/// until a round gains less than `1e−13` relative, or none ([`EXACT_ROUNDS`] at most).
pub(crate) fn socp_rounds<const D: usize>(
    sub: &[ContactColumns<D>],
    orthogonal: &[[f64; D]],
    mut mu: f64,
    mut u: [f64; D],
    judge: impl Fn(&[f64; D]) -> Option<(f64, [f64; D])>,
    iterations: &mut usize,
) -> (f64, [f64; D]) {
    for _ in 0..EXACT_ROUNDS {
        *iterations += 1;
        let w = unit_weights(sub, &u);
        let Some((next, s)) = separating_direction(sub, mu, &w, orthogonal) else {
            break;
        };
        // s ≤ 0: some contact's weighted support is not positive at `mu`, no gain
        if s.is_nan() || s <= 0.0 {
            break;
        }
        let Some((r, next)) = judge(&next) else {
            break;
        };
        if r.is_nan() || r <= mu {
            break;
        }
        let gain = r - mu;
        (mu, u) = (r, next);
        if gain <= 1e-13 * mu {
            break;
        }
    }
    (mu, u)
}
