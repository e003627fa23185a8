//! Validated grasp stiffness matrices (LBR section II): `K = D²Π(q0)`, symmetric positive
//! definite for a stable grasp, in hybrid coordinates `K = [[K11, K12], [K12ᵀ, K22]]` (eq. 4).
//!
//! Validation (docs/design.md, "Bad input"): every entry finite; symmetric within a relative
//! tolerance [`SYMMETRY_TOLERANCE`] (the stored matrix is then the exact symmetric part
//! `(K + Kᵀ)/2`); positive definite, i.e. every eigenvalue greater than
//! [`DEFINITENESS_TOLERANCE`] times the largest one — otherwise the error names the first
//! failing eigenvalue in ascending order and its value.
//!
//! Both tests are unit-free: they are applied to `K'`, the matrix in the force and length units
//! in which it is of order one (`units.rs`; a congruence by powers of two), because the raw
//! entries of `K11` (force/length) and `K22` (force·length) differ by the square of the length
//! unit. A grasp is thus accepted or rejected alike in millimetres and in metres. The
//! eigenvalue an error reports is that of `K` itself, with the same index: by Sylvester's law of
//! inertia (Ostrowski's theorem) the `i`-th eigenvalues of `K` and `K'` have the same sign.
use crate::error::{GraspqError, Result};
use crate::geometry::frame::{PlanarFrameChange, SpatialFrameChange};
use crate::geometry::scale::ldexp;
use crate::stiffness::units::{StiffnessUnits, unrepresentable};
use nalgebra::{Matrix2, Matrix3, Matrix6, SMatrix, Vector2};

/// Relative tolerance on `|K_ij − K_ji|`, as a fraction of `max |K_ij|` (in the units of `K'`).
pub const SYMMETRY_TOLERANCE: f64 = 1e-8;
/// An eigenvalue of `K'` counts as positive when it exceeds this fraction of the largest one.
pub const DEFINITENESS_TOLERANCE: f64 = 1e-13;

/// `(A + Aᵀ)/2` without overflow.
fn symmetrised<const N: usize>(k: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    k * 0.5 + k.transpose() * 0.5
}

/// Checks finiteness and symmetry; returns the symmetric part.
fn symmetric_part<const N: usize>(
    item: &str,
    k: &SMatrix<f64, N, N>,
) -> Result<SMatrix<f64, N, N>> {
    for r in 0..N {
        for c in 0..N {
            let x = k[(r, c)];
            if !x.is_finite() {
                return Err(GraspqError::NonFiniteAt {
                    item: item.to_string(),
                    index: vec![r, c],
                    value: x,
                });
            }
        }
    }
    let kn = StiffnessUnits::of(k).normalise(k);
    let scale = kn.amax();
    let mut worst = (0, 0, 0.0_f64);
    for r in 0..N {
        for c in (r + 1)..N {
            let d = (kn[(r, c)] - kn[(c, r)]).abs();
            if d > worst.2 {
                worst = (r, c, d);
            }
        }
    }
    if worst.2 > SYMMETRY_TOLERANCE * scale {
        let (r, c, _) = worst;
        return Err(GraspqError::NotSymmetric {
            item: item.to_string(),
            row: r,
            col: c,
            value: (k[(r, c)] - k[(c, r)]).abs(),
        });
    }
    Ok(symmetrised(k))
}

/// Positive definiteness of `K'` (module docs): a Cholesky factorisation with pivots above the
/// tolerance accepts cheaply; otherwise the sorted eigenvalues decide and name the failure.
fn check_definite<const N: usize>(
    item: &str,
    k: &SMatrix<f64, N, N>,
    eigenvalues: impl Fn(&SMatrix<f64, N, N>) -> [f64; N],
) -> Result<()> {
    let units = StiffnessUnits::of(k);
    let kn = units.normalise(k);
    let max_diag = (0..N).map(|i| kn[(i, i)]).fold(0.0_f64, f64::max);
    if let Some(ch) = kn.cholesky() {
        let l = ch.l_dirty();
        let min_pivot = (0..N)
            .map(|i| l[(i, i)] * l[(i, i)])
            .fold(f64::INFINITY, f64::min);
        if max_diag > 0.0 && min_pivot > DEFINITENESS_TOLERANCE * max_diag {
            return Ok(());
        }
    }
    let sorted = |m: &SMatrix<f64, N, N>| {
        let mut ev = eigenvalues(m);
        ev.sort_by(f64::total_cmp);
        ev
    };
    let ev = sorted(&kn);
    let top = ev[N - 1];
    let failing = (0..N).find(|&i| {
        let value = ev[i];
        value.is_nan() || value <= DEFINITENESS_TOLERANCE * top.max(0.0) || top <= 0.0
    });
    match failing {
        None => Ok(()),
        Some(index) => {
            // The same eigenvalue of K, computed in the force unit only (a similarity).
            let own = sorted(&k.map(|x| ldexp(x, -units.force)));
            Err(GraspqError::NotPositiveDefinite {
                item: item.to_string(),
                index,
                value: ldexp(own[index], units.force),
            })
        }
    }
}

/// `Tᵀ K T` computed in the units of `K` (`T`'s translational-by-rotational block is a length),
/// symmetrised: exact under power-of-two changes of unit, and overflowing only if the answer does.
fn congruence<const N: usize>(
    k: &SMatrix<f64, N, N>,
    t: &SMatrix<f64, N, N>,
) -> SMatrix<f64, N, N> {
    let units = StiffnessUnits::of(k);
    let nt = if N == 3 { 2 } else { 3 };
    let tn = SMatrix::<f64, N, N>::from_fn(|r, c| {
        if r < nt && c >= nt {
            ldexp(t[(r, c)], -units.length)
        } else {
            t[(r, c)]
        }
    });
    let kb = tn.transpose() * units.normalise(k) * tn;
    units.restore(&symmetrised(&kb))
}

/// A validated planar (3×3) grasp stiffness matrix in hybrid coordinates `(v_x, v_y, ω)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarStiffness {
    k: Matrix3<f64>,
}

impl PlanarStiffness {
    /// Validates `k`: finite, symmetric within [`SYMMETRY_TOLERANCE`], positive definite.
    pub fn new(k: Matrix3<f64>) -> Result<Self> {
        let s = symmetric_part("K", &k)?;
        check_definite("K", &s, |m| {
            let e = m.symmetric_eigenvalues();
            [e[0], e[1], e[2]]
        })?;
        Ok(Self { k: s })
    }

    /// Wraps a symmetric matrix known to be valid (internal: a normalised `K'`).
    pub(crate) fn trusted(k: &Matrix3<f64>) -> Self {
        Self { k: *k }
    }

    /// Builds from 9 entries in row-major order.
    pub fn from_row_slice(entries: &[f64]) -> Result<Self> {
        if entries.len() != 9 {
            return Err(GraspqError::Shape {
                item: "K".into(),
                expected: "(3, 3)".into(),
                got: format!("({},)", entries.len()),
            });
        }
        Self::new(Matrix3::from_row_slice(entries))
    }

    /// The (symmetric) matrix.
    pub fn matrix(&self) -> &Matrix3<f64> {
        &self.k
    }

    /// `K11`, the 2×2 translational block.
    pub fn k11(&self) -> Matrix2<f64> {
        self.k.fixed_view::<2, 2>(0, 0).into_owned()
    }

    /// `K12`, the 2×1 coupling block.
    pub fn k12(&self) -> Vector2<f64> {
        self.k.fixed_view::<2, 1>(0, 2).into_owned()
    }

    /// `K22`, the rotational entry.
    pub fn k22(&self) -> f64 {
        self.k[(2, 2)]
    }

    /// The compliance matrix `C = K⁻¹` (LBR section II).
    pub fn compliance(&self) -> Matrix3<f64> {
        inverse_spd(&self.k)
    }

    /// `K̄ = Tᵀ K T` (LBR eq. 3): the same grasp seen from the new frames.
    ///
    /// Computed in the units of `K`; an entry too large for `f64` comes out infinite — use
    /// [`Self::try_transform`] to have that reported.
    pub fn transform(&self, t: &PlanarFrameChange) -> Self {
        Self {
            k: congruence(&self.k, t.matrix()),
        }
    }

    /// [`Self::transform`], with `OutOfRange` when an entry of `K̄` is too large for `f64`.
    pub fn try_transform(&self, t: &PlanarFrameChange) -> Result<Self> {
        let k = self.transform(t);
        match k.k.iter().find(|x| !x.is_finite()) {
            Some(&bad) => Err(unrepresentable("d_b", "transformed stiffness Tᵀ K T", bad)),
            None => Ok(k),
        }
    }
}

/// A validated spatial (6×6) grasp stiffness matrix in hybrid coordinates `(v, ω)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialStiffness {
    k: Matrix6<f64>,
}

impl SpatialStiffness {
    /// Validates `k`: finite, symmetric within [`SYMMETRY_TOLERANCE`], positive definite.
    pub fn new(k: Matrix6<f64>) -> Result<Self> {
        let s = symmetric_part("K", &k)?;
        check_definite("K", &s, |m| {
            let e = m.symmetric_eigenvalues();
            [e[0], e[1], e[2], e[3], e[4], e[5]]
        })?;
        Ok(Self { k: s })
    }

    /// Wraps a symmetric matrix known to be valid (internal: a normalised `K'`).
    pub(crate) fn trusted(k: &Matrix6<f64>) -> Self {
        Self { k: *k }
    }

    /// Builds from 36 entries in row-major order.
    pub fn from_row_slice(entries: &[f64]) -> Result<Self> {
        if entries.len() != 36 {
            return Err(GraspqError::Shape {
                item: "K".into(),
                expected: "(6, 6)".into(),
                got: format!("({},)", entries.len()),
            });
        }
        Self::new(Matrix6::from_row_slice(entries))
    }

    /// The (symmetric) matrix.
    pub fn matrix(&self) -> &Matrix6<f64> {
        &self.k
    }

    /// `K11`, the 3×3 translational block.
    pub fn k11(&self) -> Matrix3<f64> {
        self.k.fixed_view::<3, 3>(0, 0).into_owned()
    }

    /// `K12`, the 3×3 coupling block.
    pub fn k12(&self) -> Matrix3<f64> {
        self.k.fixed_view::<3, 3>(0, 3).into_owned()
    }

    /// `K22`, the 3×3 rotational block.
    pub fn k22(&self) -> Matrix3<f64> {
        self.k.fixed_view::<3, 3>(3, 3).into_owned()
    }

    /// The compliance matrix `C = K⁻¹` (LBR section II).
    pub fn compliance(&self) -> Matrix6<f64> {
        inverse_spd(&self.k)
    }

    /// `K̄ = Tᵀ K T` (LBR eq. 3): the same grasp seen from the new frames.
    ///
    /// Computed in the units of `K`; an entry too large for `f64` comes out infinite — use
    /// [`Self::try_transform`] to have that reported.
    pub fn transform(&self, t: &SpatialFrameChange) -> Self {
        Self {
            k: congruence(&self.k, t.matrix()),
        }
    }

    /// [`Self::transform`], with `OutOfRange` when an entry of `K̄` is too large for `f64`.
    pub fn try_transform(&self, t: &SpatialFrameChange) -> Result<Self> {
        let k = self.transform(t);
        match k.k.iter().find(|x| !x.is_finite()) {
            Some(&bad) => Err(unrepresentable("d_b", "transformed stiffness Tᵀ K T", bad)),
            None => Ok(k),
        }
    }
}

/// `K⁻¹` of a validated SPD matrix through the Cholesky factor of `K'` (LU as a fallback for
/// matrices that a frame change made numerically indefinite), restored to the caller's units.
fn inverse_spd<const N: usize>(k: &SMatrix<f64, N, N>) -> SMatrix<f64, N, N> {
    let (c, force) = inverse_spd_in_force_unit(k);
    c.map(|x| ldexp(x, -force))
}

/// `(K⁻¹·2^f, f)`: the compliance in the force unit `2^f` of `K` (lengths in the caller's unit),
/// for callers that must not overflow where only `K⁻¹` itself would.
pub(crate) fn inverse_spd_in_force_unit<const N: usize>(
    k: &SMatrix<f64, N, N>,
) -> (SMatrix<f64, N, N>, i32) {
    let units = StiffnessUnits::of(k);
    let kn = units.normalise(k);
    let cn = match kn.cholesky() {
        Some(ch) => ch.inverse(),
        None => kn
            .try_inverse()
            .unwrap_or_else(|| SMatrix::from_element(f64::NAN)),
    };
    let restore = StiffnessUnits {
        force: 0,
        length: units.length,
    };
    (restore.restore_compliance(&cn), units.force)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_spd_and_symmetrises() {
        let mut m = Matrix3::new(3.0, 0.0, 0.1, 0.0, 3.0, 0.0, 0.1, 0.0, 2.0);
        m[(0, 2)] += 1e-12;
        let k = PlanarStiffness::new(m).unwrap();
        assert_eq!(k.matrix()[(0, 2)], k.matrix()[(2, 0)]);
        let c = k.compliance() * k.matrix();
        assert!((c - Matrix3::identity()).norm() < 1e-14);
    }

    #[test]
    fn names_the_failing_eigenvalue() {
        let m = Matrix3::from_diagonal(&nalgebra::Vector3::new(2.0, -1.0, 5.0));
        match PlanarStiffness::new(m).unwrap_err() {
            GraspqError::NotPositiveDefinite { index, value, .. } => {
                assert_eq!(index, 0);
                assert!((value + 1.0).abs() < 1e-14);
            }
            e => panic!("{e}"),
        }
        let singular =
            Matrix6::from_diagonal(&nalgebra::Vector6::new(1.0, 1.0, 1.0, 0.0, 2.0, 3.0));
        match SpatialStiffness::new(singular).unwrap_err() {
            GraspqError::NotPositiveDefinite { index, value, .. } => {
                assert_eq!(index, 0);
                assert_eq!(value, 0.0);
            }
            e => panic!("{e}"),
        }
        assert!(PlanarStiffness::new(Matrix3::zeros()).is_err());
    }

    #[test]
    fn rejects_asymmetry_and_nan() {
        let m = Matrix3::new(3.0, 0.5, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 2.0);
        match PlanarStiffness::new(m).unwrap_err() {
            GraspqError::NotSymmetric {
                row, col, value, ..
            } => {
                assert_eq!((row, col), (0, 1));
                assert_eq!(value, 0.5);
            }
            e => panic!("{e}"),
        }
        let mut m = Matrix6::identity();
        m[(4, 1)] = f64::NAN;
        match SpatialStiffness::new(m).unwrap_err() {
            GraspqError::NonFiniteAt { index, .. } => assert_eq!(index, vec![4, 1]),
            e => panic!("{e}"),
        }
        assert_eq!(
            PlanarStiffness::from_row_slice(&[1.0; 4])
                .unwrap_err()
                .kind(),
            "Shape"
        );
    }
}
