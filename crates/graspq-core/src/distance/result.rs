//! The answer of a certified distance: `d(0, W)` with its worst direction `u*`, its certified
//! upper bound and whether the interval met the tolerance (ZQ eqs. 36–37), and the options and
//! tolerances of the maximiser.
use crate::error::{GraspqError, Result};
use crate::wrench_set::support::Cone;
use nalgebra::SVector;

/// Options of the maximiser.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceOptions {
    /// Exact or linearised cones.
    pub cone: Cone,
    /// Relative width of the certified interval at which the global search stops
    /// (`bound − d ≤ tol·|d|`). With exact cones the value `d` is then polished by Newton's
    /// method on the KKT system of the touched face ([`crate::distance::active_set`]), so a loose `tol`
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
