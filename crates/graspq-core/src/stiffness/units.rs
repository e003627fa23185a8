//! The units of a stiffness matrix, normalised away by powers of two (LBR section II's hybrid
//! coordinates: `K11` is force/length, `K12` force, `K22` force·length).
//!
//! With a force unit `2^f` and a length unit `2^ℓ`, the matrix in those units is
//! `K' = [[K11 2^{ℓ−f}, K12 2^{−f}], [K12ᵀ 2^{−f}, K22 2^{−ℓ−f}]]`. Choosing `f` and `ℓ` from
//! the binary exponents `a`, `b` of the largest entries of `K11` and `K22`
//! (`f = ⌊(a+b)/2⌋`, `ℓ = ⌊(b−a)/2⌋`) puts both diagonal blocks' largest entries in `[1, 4)`,
//! and `|K12'| ≤ √(K11' K22')` (positive definiteness) keeps the coupling there too. The
//! choice is exactly homogeneous: `K → 2^j K` shifts `f` by `j`, a length unit `2^j` shifts `ℓ`
//! by `j`, and `K'` does not change at all. Every computation on `K'` is then free of overflow,
//! underflow and absolute thresholds, and its answers are scaled back by their units:
//! stiffnesses (σ, μ_eq, Q) by `2^{f−ℓ}`, rotational stiffnesses (μ) by `2^{f+ℓ}`, lengths
//! (centres, axis points, pitches, ρ_max) by `2^ℓ`.
use crate::error::{GraspqError, Result};
use crate::geometry::scale::{ldexp, max_exponent};
use nalgebra::SMatrix;

/// The force and length units (binary exponents) in which a stiffness matrix is of order one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct StiffnessUnits {
    /// The force unit is `2^force`.
    pub force: i32,
    /// The length unit is `2^length`.
    pub length: i32,
}

/// Number of translational coordinates of an `N × N` hybrid matrix (planar 3 → 2, spatial 6 → 3).
const fn translational(n: usize) -> usize {
    if n == 3 { 2 } else { 3 }
}

/// `+1` for a translational index, `−1` for a rotational one: an entry `(r, c)` has the units
/// force · length^{−(t_r + t_c)/2}.
fn kind<const N: usize>(i: usize) -> i32 {
    if i < translational(N) { 1 } else { -1 }
}

impl StiffnessUnits {
    /// The units of `k` (finite entries; any matrix, so validation can use them too).
    #[inline]
    pub fn of<const N: usize>(k: &SMatrix<f64, N, N>) -> Self {
        let nt = translational(N);
        let block = |lo: usize, hi: usize| {
            max_exponent(
                (lo..hi)
                    .flat_map(|r| (lo..hi).map(move |c| (r, c)))
                    .map(|i| k[i]),
            )
        };
        match (block(0, nt), block(nt, N)) {
            (Some(a), Some(b)) => Self {
                force: (a + b).div_euclid(2),
                length: (b - a).div_euclid(2),
            },
            _ => Self {
                force: max_exponent(k.iter().copied()).unwrap_or(0),
                length: 0,
            },
        }
    }

    /// The binary exponent by which entry `(r, c)` of a stiffness in the caller's units is
    /// multiplied to express it in these units (and of a compliance entry to restore it).
    #[inline]
    fn entry_exponent<const N: usize>(&self, r: usize, c: usize) -> i32 {
        // (t_r + t_c)/2 ∈ {1, 0, −1}: K11 entries gain ℓ, K22 entries lose ℓ.
        (kind::<N>(r) + kind::<N>(c)) / 2 * self.length - self.force
    }

    /// `K'`: `k` in these units.
    #[inline]
    pub fn normalise<const N: usize>(&self, k: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|r, c| ldexp(k[(r, c)], self.entry_exponent::<N>(r, c)))
    }

    /// A stiffness matrix in these units, back in the caller's.
    #[inline]
    pub fn restore<const N: usize>(&self, k: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|r, c| ldexp(k[(r, c)], -self.entry_exponent::<N>(r, c)))
    }

    /// A compliance `C' = K'⁻¹` in these units, back in the caller's: `C11 = C11' 2^{ℓ−f}`,
    /// `C12 = C12' 2^{−f}`, `C22 = C22' 2^{−ℓ−f}`.
    #[inline]
    pub fn restore_compliance<const N: usize>(&self, c: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|r, col| ldexp(c[(r, col)], self.entry_exponent::<N>(r, col)))
    }

    /// A translational stiffness (force/length: σ, μ_eq, Q) in the caller's units.
    #[inline]
    pub fn stiffness(&self, x: f64) -> f64 {
        ldexp(x, self.force - self.length)
    }

    /// A rotational stiffness (force·length: μ) in the caller's units.
    #[inline]
    pub fn rotational(&self, x: f64) -> f64 {
        ldexp(x, self.force + self.length)
    }

    /// A length in the caller's units.
    #[inline]
    pub fn length(&self, x: f64) -> f64 {
        ldexp(x, self.length)
    }
}

/// The error for an answer that does not fit in `f64` although the inputs do (e.g. `σ ≈ 2·K11`
/// near `f64::MAX`): `OutOfRange` naming the input, the quantity and its value.
pub(crate) fn unrepresentable(item: &str, quantity: &str, value: f64) -> GraspqError {
    GraspqError::OutOfRange {
        item: item.to_string(),
        index: 0,
        requirement: format!(
            "of a magnitude whose {quantity} is representable as a finite f64 (the answer overflows)"
        ),
        value,
    }
}

/// `Ok(values)` when every value is finite, else [`unrepresentable`].
pub(crate) fn finite<const M: usize>(
    item: &str,
    quantity: &str,
    values: [f64; M],
) -> Result<[f64; M]> {
    match values.iter().find(|x| !x.is_finite()) {
        Some(&bad) => Err(unrepresentable(item, quantity, bad)),
        None => Ok(values),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Matrix6};

    #[test]
    fn units_are_exactly_homogeneous() {
        let k = Matrix3::new(3.0e8, 1e7, 20.0, 1e7, 5e8, -3.0, 20.0, -3.0, 2e-6);
        let u = StiffnessUnits::of(&k);
        let kn = u.normalise(&k);
        assert!(kn.iter().all(|x| x.abs() < 4.0));
        assert!(kn[(0, 0)].abs().max(kn[(1, 1)].abs()) >= 1.0 && kn[(2, 2)] >= 1.0);
        assert_eq!(u.restore(&kn), k);
        // Force × 2^7, lengths × 2^−5: the same K', units shifted exactly.
        let mut k2 = k * 128.0;
        for r in 0..3 {
            for c in 0..3 {
                let t = (r < 2) as i32 + (c < 2) as i32;
                k2[(r, c)] *= crate::geometry::scale::pow2(-5 * (1 - t));
            }
        }
        let u2 = StiffnessUnits::of(&k2);
        assert_eq!((u2.force, u2.length), (u.force + 7, u.length - 5));
        assert_eq!(u2.normalise(&k2), kn);
        let m = Matrix6::identity() * 1e-300;
        let u6 = StiffnessUnits::of(&m);
        assert_eq!(
            u6.normalise(&m),
            Matrix6::identity() * u6.normalise(&m)[(0, 0)]
        );
        assert!(u6.normalise(&m)[(0, 0)] >= 1.0);
    }
}
