//! The change of world and body frames, LBR eq. 1, and its action on object points.
//!
//! Hybrid coordinates: a twist `(v, ω)` is the velocity `v` of the body frame's origin and the
//! angular velocity `ω`, both in world axes; a wrench `(f, τ)` is the force and the torque about
//! the body origin. Moving the world frame by `(d_w, R_w)` and the body frame by `(d_b, R_b)`
//! changes coordinates by `q̇ = T q̄̇` (eq. 2) with
//!
//! ```text
//!   planar:  T = [ R_w   J R0 d_b ]        spatial:  T = [ R_w   [R0 d_b]^ R_w ]
//!                [ 0     1        ]                      [ 0     R_w           ]
//! ```
//!
//! where `J = [[0, 1], [−1, 0]]`, `R0` is the orientation of the body frame relative to the world
//! frame at the grasp configuration and `[x]^` the skew matrix (`[x]^ y = x × y`).
//!
//! **Erratum (docs/design.md).** LBR print the spatial block as `R0ᵀ d_b R_w`, which is not even
//! dimensionally a matrix. The form used here, `[R0 d_b]^ R_w`, is the one that follows from
//! rigid-body kinematics (the old origin moves with `v = R_w v̄ + (R0 d_b) × ω`), that reduces to
//! the planar block `J R0 d_b` for rotations about `z`, and that makes eq. 7 place the centre of
//! compliance correctly. The invariants (σ, μ, μ_eq, Q) do not depend on the choice; the
//! transformed matrix `K̄ = Tᵀ K T` (eq. 3) does.
//!
//! Object points move consistently with [`PlanarFrameChange::map_point`]: a point at `p`
//! (relative to the old body origin, in old world axes) is at `R_wᵀ (p − R0 d_b)` in the new
//! coordinates.
use crate::error::{GraspqError, Result};
use nalgebra::{Matrix2, Matrix3, Matrix6, Point2, Point3, Vector2, Vector3};

/// Accepted deviation of a rotation matrix from orthonormality, `max |RᵀR − I|`.
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// `J = [[0, 1], [−1, 0]]` of LBR eq. 1 (a rotation by −90°).
pub fn j_matrix() -> Matrix2<f64> {
    Matrix2::new(0.0, 1.0, -1.0, 0.0)
}

/// The skew-symmetric matrix `[x]^` with `[x]^ y = x × y` (LBR section II).
pub fn skew(x: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -x.z, x.y, x.z, 0.0, -x.x, -x.y, x.x, 0.0)
}

fn check_finite(item: &str, values: &[f64]) -> Result<()> {
    for (index, &value) in values.iter().enumerate() {
        if !value.is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.to_string(),
                index,
                value,
            });
        }
    }
    Ok(())
}

/// Checks that a row-major `n × n` matrix is a proper rotation (orthonormal, determinant +1).
fn check_rotation(item: &str, n: usize, rows: &[f64], det: f64) -> Result<()> {
    check_finite(item, rows)?;
    let mut worst = 0.0_f64;
    for i in 0..n {
        for j in 0..n {
            let dot: f64 = (0..n).map(|k| rows[k * n + i] * rows[k * n + j]).sum();
            let target = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((dot - target).abs());
        }
    }
    if worst > ROTATION_TOLERANCE || det.is_nan() || det <= 0.0 {
        return Err(GraspqError::OutOfRange {
            item: item.to_string(),
            index: 0,
            requirement: format!(
                "a rotation matrix (max |RᵀR − I| ≤ {ROTATION_TOLERANCE:e}, det = +1; det is {det})"
            ),
            value: worst,
        });
    }
    Ok(())
}

fn row_major2(m: &Matrix2<f64>) -> [f64; 4] {
    [m[(0, 0)], m[(0, 1)], m[(1, 0)], m[(1, 1)]]
}

fn row_major3(m: &Matrix3<f64>) -> [f64; 9] {
    let mut out = [0.0; 9];
    for r in 0..3 {
        for c in 0..3 {
            out[r * 3 + c] = m[(r, c)];
        }
    }
    out
}

/// A planar change of frames: the 3×3 matrix `T` of LBR eq. 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarFrameChange {
    t: Matrix3<f64>,
    r_w: Matrix2<f64>,
    offset: Vector2<f64>,
}

impl PlanarFrameChange {
    /// `T = [[R_w, J R0 d_b], [0, 1]]` (LBR eq. 1, planar). `d_b` is the displacement of the new
    /// body origin expressed in the old body frame, `r_w` the rotation of the new world frame
    /// relative to the old one, `r0` the body's orientation relative to the world at the grasp.
    /// Errors: non-finite entries, or `r_w`/`r0` not rotations.
    pub fn new(d_b: Vector2<f64>, r_w: Matrix2<f64>, r0: Matrix2<f64>) -> Result<Self> {
        check_finite("d_b", d_b.as_slice())?;
        check_rotation("R_w", 2, &row_major2(&r_w), r_w.determinant())?;
        check_rotation("R0", 2, &row_major2(&r0), r0.determinant())?;
        let offset = r0 * d_b;
        let col = j_matrix() * offset;
        let t = Matrix3::new(
            r_w[(0, 0)],
            r_w[(0, 1)],
            col.x,
            r_w[(1, 0)],
            r_w[(1, 1)],
            col.y,
            0.0,
            0.0,
            1.0,
        );
        Ok(Self { t, r_w, offset })
    }

    /// A frame change from an angle `theta_w` of the new world frame, the new body origin `d_b`
    /// and the body orientation angle `theta_0` (all in radians).
    pub fn from_angles(d_b: Vector2<f64>, theta_w: f64, theta_0: f64) -> Result<Self> {
        check_finite("theta_w", &[theta_w])?;
        check_finite("theta_0", &[theta_0])?;
        Self::new(d_b, rotation2(theta_w), rotation2(theta_0))
    }

    /// Moves only the body origin, to `d_b` (world and body frames aligned).
    pub fn translation(d_b: Vector2<f64>) -> Result<Self> {
        Self::new(d_b, Matrix2::identity(), Matrix2::identity())
    }

    /// The matrix `T`.
    pub fn matrix(&self) -> &Matrix3<f64> {
        &self.t
    }

    /// Where an object point `p` (old coordinates) is in the new coordinates: `R_wᵀ (p − R0 d_b)`.
    pub fn map_point(&self, p: &Point2<f64>) -> Point2<f64> {
        Point2::from(self.r_w.transpose() * (p.coords - self.offset))
    }
}

/// A spatial change of frames: the 6×6 matrix `T` of LBR eq. 1 (corrected block, see module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialFrameChange {
    t: Matrix6<f64>,
    r_w: Matrix3<f64>,
    offset: Vector3<f64>,
}

impl SpatialFrameChange {
    /// `T = [[R_w, [R0 d_b]^ R_w], [0, R_w]]` (LBR eq. 1 with the docs/design.md erratum).
    /// Errors: non-finite entries, or `r_w`/`r0` not rotations.
    pub fn new(d_b: Vector3<f64>, r_w: Matrix3<f64>, r0: Matrix3<f64>) -> Result<Self> {
        check_finite("d_b", d_b.as_slice())?;
        check_rotation("R_w", 3, &row_major3(&r_w), r_w.determinant())?;
        check_rotation("R0", 3, &row_major3(&r0), r0.determinant())?;
        let offset = r0 * d_b;
        let mut t = Matrix6::zeros();
        t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r_w);
        t.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(skew(&offset) * r_w));
        t.fixed_view_mut::<3, 3>(3, 3).copy_from(&r_w);
        Ok(Self { t, r_w, offset })
    }

    /// Moves only the body origin, to `d_b` (world and body frames aligned).
    pub fn translation(d_b: Vector3<f64>) -> Result<Self> {
        Self::new(d_b, Matrix3::identity(), Matrix3::identity())
    }

    /// The matrix `T`.
    pub fn matrix(&self) -> &Matrix6<f64> {
        &self.t
    }

    /// Where an object point `p` (old coordinates) is in the new coordinates: `R_wᵀ (p − R0 d_b)`.
    pub fn map_point(&self, p: &Point3<f64>) -> Point3<f64> {
        Point3::from(self.r_w.transpose() * (p.coords - self.offset))
    }
}

/// The planar rotation by `theta` radians.
pub fn rotation2(theta: f64) -> Matrix2<f64> {
    let (s, c) = theta.sin_cos();
    Matrix2::new(c, -s, s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planar_block_matches_spatial_block_for_z_rotations() {
        let d = Vector2::new(0.3, -1.2);
        let th = 0.7;
        let p = PlanarFrameChange::from_angles(d, th, 0.0).unwrap();
        let r3 = nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), th).into_inner();
        let s =
            SpatialFrameChange::new(Vector3::new(d.x, d.y, 0.0), r3, Matrix3::identity()).unwrap();
        // The (x, y) rows of the ω_z column of the spatial T equal the planar column J R0 d_b.
        assert!((s.matrix()[(0, 5)] - p.matrix()[(0, 2)]).abs() < 1e-15);
        assert!((s.matrix()[(1, 5)] - p.matrix()[(1, 2)]).abs() < 1e-15);
    }

    #[test]
    fn velocity_of_old_origin_follows_rigid_body_kinematics() {
        // New body origin at c: v_old = v_c + ω × (o_old − c) = v_c + c × ω.
        let c = Vector3::new(0.2, -0.5, 1.1);
        let t = SpatialFrameChange::translation(c).unwrap();
        let vc = Vector3::new(1.0, 2.0, 3.0);
        let w = Vector3::new(-0.4, 0.3, 0.9);
        let twist_new = nalgebra::Vector6::new(vc.x, vc.y, vc.z, w.x, w.y, w.z);
        let old = t.matrix() * twist_new;
        let expect = vc + c.cross(&w);
        assert!((old.fixed_rows::<3>(0) - expect).norm() < 1e-14);
    }

    #[test]
    fn rejects_non_rotations() {
        let e = PlanarFrameChange::new(
            Vector2::zeros(),
            Matrix2::new(1.0, 0.0, 0.0, 2.0),
            Matrix2::identity(),
        )
        .unwrap_err();
        assert_eq!(e.kind(), "OutOfRange");
        let refl = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
        let e = SpatialFrameChange::new(Vector3::zeros(), Matrix3::identity(), refl).unwrap_err();
        assert!(e.to_string().contains("R0"), "{e}");
        let e = SpatialFrameChange::translation(Vector3::new(f64::NAN, 0.0, 0.0)).unwrap_err();
        assert_eq!(e.kind(), "NonFinite");
    }
}
