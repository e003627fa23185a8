//! The support mapping the global searches need: any compact convex set given by
//! `h(ν) = max_{x∈S} νᵀx` and a maximiser, with a size for its tolerances. The grasp wrench sets
//! of ZQ eqs. 38–40 ([`crate::wrench_set::aggregate::WrenchSet`]) are one; the sections of a task ellipsoid
//! ([`crate::load::preimage`]) are another.
use crate::wrench_set::aggregate::WrenchSet;

/// A compact convex set known by its support mapping.
pub(crate) trait SupportMap<const D: usize> {
    /// `h(ν) = max_{x∈S} νᵀx` and a maximiser `x ∈ S`.
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]);
    /// An upper bound of `‖x‖` over the set.
    fn radius(&self) -> f64;
    /// The size below which a support value or a width of the set counts as zero.
    fn zero(&self) -> f64;
}

impl<const D: usize> SupportMap<D> for WrenchSet<'_, D> {
    #[inline]
    fn support(&self, nu: &[f64; D]) -> (f64, [f64; D]) {
        WrenchSet::support(self, nu)
    }
    fn radius(&self) -> f64 {
        WrenchSet::radius(self)
    }
    fn zero(&self) -> f64 {
        WrenchSet::zero(self)
    }
}
