//! The grasp wrench sets `W_c^1` and `W_c^M` through their support functions: ZQ eq. 38
//! (`q_{W_c^1} = min_i q_{W_i}`) and eqs. 39–40 (`q_{W_c^M}` = the minimum over all nonempty
//! subsets `S` of `Σ_{i∈S} q_{W_i}`), with gradients (eqs. 46–47).
//!
//! The `2^m − 1` subset minimum of eqs. 39–40 equals, exactly, the sum of the negative `q_{W_i}`
//! if any is negative, else the smallest `q_{W_i}` (a subset sum is smallest when it takes every
//! negative term and nothing else; if there is none, the best nonempty subset is the single
//! smallest term). [`q_wm`] uses that `O(m)` identity; [`q_wm_enumerated`] is the literal
//! enumeration, kept as the reference (an error beyond [`MAX_ENUMERATION_CONTACTS`]).
use crate::error::{GraspqError, Result};
use crate::wrench_set::grasp_matrix::ContactColumns;
use crate::wrench_set::linalg::{axpy, scale};
use crate::wrench_set::support::{Cone, contact_q, contact_support};

/// Which grasp wrench set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Criterion {
    /// `W_c^1`: contact forces with `Σ f_i1 = 1` (eq. 25, k = 1).
    #[default]
    #[cfg_attr(feature = "serde", serde(rename = "w1"))]
    W1,
    /// `W_c^M`: contact forces with `Σ f_i1 ≥ 1`, `max f_i1 ≤ 1` (eq. 26).
    #[cfg_attr(feature = "serde", serde(rename = "wm"))]
    WM,
}

impl std::str::FromStr for Criterion {
    type Err = GraspqError;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "w1" => Ok(Criterion::W1),
            "wm" => Ok(Criterion::WM),
            _ => Err(GraspqError::unknown_name("criterion", s, &["w1", "wm"])),
        }
    }
}

/// Relative size of "zero" in a wrench set (see [`WrenchSet::zero`]): far above rounding
/// (~1e-16 of the set's radius, a few ulps more after a hull's solves), far below any grasp
/// quality that means something.
pub const ZERO: f64 = 1e-12;

/// Largest `m` accepted by [`q_wm_enumerated`] (`2^20 − 1` ≈ 10⁶ subsets).
pub const MAX_ENUMERATION_CONTACTS: usize = 20;

/// ZQ eq. 38.
pub fn q_w1(q: &[f64]) -> f64 {
    q.iter().copied().fold(f64::INFINITY, f64::min)
}

/// ZQ eqs. 39–40 by the exact `O(m)` identity (module docs).
pub fn q_wm(q: &[f64]) -> f64 {
    let neg: f64 = q.iter().filter(|&&v| v < 0.0).sum();
    if q.iter().any(|&v| v < 0.0) {
        neg
    } else {
        q_w1(q)
    }
}

/// ZQ eqs. 39–40 literally: the minimum over all `2^m − 1` nonempty subsets of the subset sums
/// (Gray-code order, one addition per subset). Errors beyond [`MAX_ENUMERATION_CONTACTS`].
pub fn q_wm_enumerated(q: &[f64]) -> Result<f64> {
    let m = q.len();
    if m == 0 {
        return Err(GraspqError::Empty {
            item: "contacts".into(),
            min: 1,
        });
    }
    if m > MAX_ENUMERATION_CONTACTS {
        return Err(GraspqError::OutOfRange {
            item: "contacts (2^m - 1 subset enumeration)".into(),
            index: 0,
            requirement: format!("<= {MAX_ENUMERATION_CONTACTS} contacts"),
            value: m as f64,
        });
    }
    let mut best = f64::INFINITY;
    let mut sum = 0.0;
    let mut mask = 0u32;
    for k in 1u32..(1u32 << m) {
        let bit = k.trailing_zeros() as usize; // Gray code: flip one bit per step
        mask ^= 1 << bit;
        if mask & (1 << bit) != 0 {
            sum += q[bit];
        } else {
            sum -= q[bit];
        }
        best = best.min(sum);
    }
    Ok(best)
}

/// The objective of eq. 36 or 37 at `u` (not necessarily unit) and its gradient (eqs. 46–47).
pub(crate) fn objective<const D: usize>(
    cols: &[ContactColumns<D>],
    u: &[f64; D],
    criterion: Criterion,
    cone: Cone,
) -> (f64, [f64; D]) {
    match criterion {
        Criterion::W1 => {
            let mut best = (f64::INFINITY, [0.0; D]);
            for c in cols {
                let (q, g) = contact_q(c, u, cone);
                if q < best.0 {
                    best = (q, g);
                }
            }
            best
        }
        Criterion::WM => {
            let (mut neg, mut gneg, mut any) = (0.0, [0.0; D], false);
            let mut best = (f64::INFINITY, [0.0; D]);
            for c in cols {
                let (q, g) = contact_q(c, u, cone);
                if q < 0.0 {
                    neg += q;
                    gneg = axpy(&gneg, 1.0, &g);
                    any = true;
                }
                if q < best.0 {
                    best = (q, g);
                }
            }
            if any { (neg, gneg) } else { best }
        }
    }
}

/// A grasp wrench set given by its support mapping (max form `h(ν) = max_{x∈W} νᵀx`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct WrenchSet<'a, const D: usize> {
    /// The contacts' wrench columns.
    pub cols: &'a [ContactColumns<D>],
    /// `W_c^1` or `W_c^M`.
    pub criterion: Criterion,
    /// Exact or linearised cones.
    pub cone: Cone,
}

impl<const D: usize> WrenchSet<'_, D> {
    /// `h(ν) = −q(−ν)` and a maximiser in the set (eq. 38 or 39–40 in max form).
    #[inline]
    pub fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]) {
        match self.criterion {
            Criterion::W1 => {
                let mut best = (f64::NEG_INFINITY, [0.0; D]);
                for c in self.cols {
                    let (h, x) = contact_support(c, nu, self.cone);
                    if h > best.0 {
                        best = (h, x);
                    }
                }
                best
            }
            Criterion::WM => {
                let (mut pos, mut xpos, mut any) = (0.0, [0.0; D], false);
                let mut best = (f64::NEG_INFINITY, [0.0; D]);
                for c in self.cols {
                    let (h, x) = contact_support(c, nu, self.cone);
                    if h > 0.0 {
                        pos += h;
                        xpos = axpy(&xpos, 1.0, &x);
                        any = true;
                    }
                    if h > best.0 {
                        best = (h, x);
                    }
                }
                if any { (pos, xpos) } else { best }
            }
        }
    }

    /// Per-contact support values `h_i(ν)`.
    pub fn contact_values(&self, nu: &[f64; D]) -> Vec<f64> {
        self.cols
            .iter()
            .map(|c| contact_support(c, nu, self.cone).0)
            .collect()
    }

    /// ZQ's `q(u) = min_{x∈W} uᵀx` (eq. 9).
    #[inline]
    pub fn q(&self, u: &[f64; D]) -> f64 {
        self.q_argmin(u).0
    }

    /// `q(u)` and the minimising wrench, which is a supergradient of `q` at `u` (eqs. 46–47).
    #[inline]
    pub fn q_argmin(&self, u: &[f64; D]) -> (f64, [f64; D]) {
        let (h, x) = self.support(&scale(-1.0, u));
        (-h, x)
    }

    /// An upper bound of `‖x‖` over the set (for tolerances).
    pub fn radius(&self) -> f64 {
        let r = self.cols.iter().map(|c| c.radius());
        match self.criterion {
            Criterion::W1 => r.fold(0.0, f64::max),
            Criterion::WM => r.sum(),
        }
    }

    /// The size below which a support value or a width of this set counts as zero:
    /// [`ZERO`] times [`WrenchSet::radius`]. A grasp whose origin lies on the boundary of `W`
    /// (`d = 0`) computes to `|d|` of order 1e-16 of the radius in one frame and 1e-15 in
    /// another; every such value is reported as exactly zero (see [`crate::distance::certified`]).
    pub fn zero(&self) -> f64 {
        ZERO * self.radius()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_matches_enumeration_on_small_cases() {
        for q in [
            vec![1.0, 2.0, 3.0],
            vec![-1.0, 2.0, -3.0],
            vec![0.5],
            vec![-0.5, -0.25],
            vec![0.0, 1.0],
        ] {
            assert_eq!(q_wm(&q), q_wm_enumerated(&q).unwrap(), "{q:?}");
        }
        assert!(q_wm_enumerated(&[0.0; 21]).is_err());
    }
}
