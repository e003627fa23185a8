//! Principal stiffnesses (LBR Definition 1), their screw axes (section III-B), the planar centre
//! of compliance (eq. 7) and the energy-ellipsoid semi-axes (section III-C).
//!
//! `σ_i = eig(K11)` and `μ_i = eig(K_V)` with `K_V = K22 − K12ᵀ K11⁻¹ K12`, the restriction of `K`
//! to the displacements `V = {(v, ω): v = −K11⁻¹ K12 ω}` (eq. 5) that cause a pure reaction
//! torque. `K_V` is a Schur complement: it is formed with a Cholesky factorisation of `K11`,
//! never an explicit inverse.
//!
//! Everything is computed on `K'`, the matrix in the force and length units in which it is of
//! order one (`units.rs`), and scaled back: σ by the stiffness unit, μ by the rotational one,
//! centres, axis points and pitches by the length unit. The answers are therefore homogeneous
//! in the caller's units (exactly so for powers of two), and an answer too large for `f64` is an
//! `OutOfRange` error, never an infinity.
use crate::error::{GraspqError, Result};
use crate::stiffness::eigen::{normalise_sign3, sym2, sym3};
use crate::stiffness::matrix::{PlanarStiffness, SpatialStiffness};
use crate::stiffness::units::{StiffnessUnits, finite};
use nalgebra::{Matrix3, Point2, Point3, SVector, Vector1, Vector2, Vector3};
use std::f64::consts::SQRT_2;

/// Semi-axis lengths of the frame-invariant sections and projections of the unit-energy level
/// sets of LBR section III-C. `S = {q̇: ½ q̇ᵀ K q̇ = 1}` (twists), `T = {w: ½ wᵀ C w = 1}` (wrenches).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EnergySemiAxes<const NT: usize, const NR: usize> {
    /// `S ∩ {ω = 0}`: `√(2/σ_i)`.
    pub twist_translation: SVector<f64, NT>,
    /// The projection of `S` onto `{v = 0}`: `√(2/μ_i)`.
    pub twist_rotation: SVector<f64, NR>,
    /// The projection of `T` onto `{τ = 0}`: `√(2σ_i)`.
    pub wrench_force: SVector<f64, NT>,
    /// `T ∩ {f = 0}`: `√(2μ_i)`. (The paper's text prints `√(2/μ_i)` here; its general formula
    /// `(μ_i (2 − fᵀK11⁻¹f))^{1/2}` and Fig. 2 give `√(2μ_i)`, which is what `C22 = K_V⁻¹` implies.)
    pub wrench_torque: SVector<f64, NR>,
}

fn semi_axes<const NT: usize, const NR: usize>(
    sigma: &SVector<f64, NT>,
    mu: &SVector<f64, NR>,
) -> EnergySemiAxes<NT, NR> {
    // √2/√x and √2·√x: finite for every finite x > 0 (2/x and 2x may overflow).
    let (inv, dir) = (|x: f64| SQRT_2 / x.sqrt(), |x: f64| SQRT_2 * x.sqrt());
    EnergySemiAxes {
        twist_translation: sigma.map(inv),
        twist_rotation: mu.map(inv),
        wrench_force: sigma.map(dir),
        wrench_torque: mu.map(dir),
    }
}

fn block_not_pd(item: &str, value: f64) -> GraspqError {
    GraspqError::NotPositiveDefinite {
        item: item.to_string(),
        index: 0,
        value,
    }
}

/// Principal stiffness parameters of a planar grasp.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarPrincipal {
    /// Principal translational stiffnesses `σ1 ≤ σ2` (eigenvalues of `K11`).
    pub sigma: Vector2<f64>,
    /// Unit eigenvectors of `K11` (the force directions of pure translations), same order.
    pub sigma_directions: [Vector2<f64>; 2],
    /// The principal rotational stiffness `μ = K22 − K12ᵀ K11⁻¹ K12`.
    pub mu: f64,
    /// The translational part `v = −K11⁻¹ K12` of the unit rotation `(v, 1) ∈ V` (eq. 5).
    pub v: Vector2<f64>,
    /// The centre of compliance (eq. 7 with `R0 = I`): `J K11⁻¹ K12`, in the coordinates of `K`.
    /// With the body origin there `K̄` is block-diagonal, `diag(K11, μ)`.
    pub center: Point2<f64>,
}

impl PlanarPrincipal {
    /// The energy-ellipsoid semi-axes of LBR section III-C.
    pub fn energy_semi_axes(&self) -> EnergySemiAxes<2, 1> {
        semi_axes(&self.sigma, &Vector1::new(self.mu))
    }
}

/// Definition 1 of a planar grasp in the units of `K'` (module docs): `σ'`, their directions,
/// `μ'` and `x' = K11'⁻¹ K12'` (a length in the unit `2^ℓ`).
pub(crate) struct PlanarCore {
    pub units: StiffnessUnits,
    pub sigma: [f64; 2],
    pub sigma_directions: [Vector2<f64>; 2],
    pub mu: f64,
    pub x: Vector2<f64>,
}

pub(crate) fn planar_core(k: &PlanarStiffness) -> Result<PlanarCore> {
    let units = StiffnessUnits::of(k.matrix());
    let kn = PlanarStiffness::trusted(&units.normalise(k.matrix()));
    let (k11, k12) = (kn.k11(), kn.k12());
    let ch = k11
        .cholesky()
        .ok_or_else(|| block_not_pd("K11", k.k11().determinant()))?;
    let x = ch.solve(&k12); // K11⁻¹ K12
    let mu = kn.k22() - k12.dot(&x);
    if mu.is_nan() || mu <= 0.0 {
        return Err(block_not_pd("K_V", units.rotational(mu)));
    }
    let (sigma, sigma_directions) = sym2(&k11);
    Ok(PlanarCore {
        units,
        sigma,
        sigma_directions,
        mu,
        x,
    })
}

/// LBR Definition 1 and eq. 7 for a planar grasp.
pub fn planar_principal(k: &PlanarStiffness) -> Result<PlanarPrincipal> {
    let c = planar_core(k)?;
    let u = c.units;
    let [s1, s2, mu] = finite(
        "K",
        "principal stiffness",
        [
            u.stiffness(c.sigma[0]),
            u.stiffness(c.sigma[1]),
            u.rotational(c.mu),
        ],
    )?;
    let [x, y] = finite(
        "K",
        "centre of compliance",
        [u.length(c.x.x), u.length(c.x.y)],
    )?;
    Ok(PlanarPrincipal {
        sigma: Vector2::new(s1, s2),
        sigma_directions: c.sigma_directions,
        mu,
        v: -Vector2::new(x, y),
        // J x = (x_y, −x_x).
        center: Point2::new(y, -x),
    })
}

/// Principal stiffness parameters of a spatial grasp, with the six screw axes of section III-B.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialPrincipal {
    /// Principal translational stiffnesses `σ1 ≤ σ2 ≤ σ3` (eigenvalues of `K11`).
    pub sigma: Vector3<f64>,
    /// Unit eigenvectors `f_i` of `K11`, same order.
    pub sigma_directions: [Vector3<f64>; 3],
    /// Points on the axes of the translational screws: the wrench `w_i = (f_i, K12ᵀK11⁻¹ f_i) ∈ W`
    /// (eq. 6) acts along the line through `f_i × τ_i` and produces the pure translation `f_i/σ_i`.
    pub translation_axis_point: [Point3<f64>; 3],
    /// Pitches `f_i · τ_i` of those wrenches.
    pub translation_pitch: Vector3<f64>,
    /// Principal rotational stiffnesses `μ1 ≤ μ2 ≤ μ3` (eigenvalues of `K_V`).
    pub mu: Vector3<f64>,
    /// Unit eigenvectors `ω_i` of `K_V`, same order. For a repeated `μ` any orthonormal basis
    /// of the eigenspace is returned here; [`crate::stiffness::spatial_quality`] picks the
    /// worst-case one.
    pub omega: [Vector3<f64>; 3],
    /// `v_i = −K11⁻¹ K12 ω_i`: the twist `(v_i, ω_i) ∈ V` produces the pure torque `μ_i ω_i`.
    pub v: [Vector3<f64>; 3],
    /// Pitches `v_i · ω_i` of the rotational screws (lengths).
    pub pitch: Vector3<f64>,
    /// The point `ω_i × v_i` of each rotational screw axis closest to the origin.
    pub axis_point: [Point3<f64>; 3],
}

impl SpatialPrincipal {
    /// The energy-ellipsoid semi-axes of LBR section III-C.
    pub fn energy_semi_axes(&self) -> EnergySemiAxes<3, 3> {
        semi_axes(&self.sigma, &self.mu)
    }
}

/// The parts of Definition 1 the quality measure needs, in the units of `K'` (module docs):
/// `A = −K11⁻¹ K12` (lengths), `K_V` and `eig(K11)`.
pub(crate) struct SpatialCore {
    pub units: StiffnessUnits,
    pub a: Matrix3<f64>,
    pub kv: Matrix3<f64>,
    pub sigma: [f64; 3],
    pub sigma_directions: [Vector3<f64>; 3],
}

pub(crate) fn spatial_core(k: &SpatialStiffness) -> Result<SpatialCore> {
    let units = StiffnessUnits::of(k.matrix());
    let kn = SpatialStiffness::trusted(&units.normalise(k.matrix()));
    let (k11, k12) = (kn.k11(), kn.k12());
    let ch = k11
        .cholesky()
        .ok_or_else(|| block_not_pd("K11", k.k11().determinant()))?;
    let a = -ch.solve(&k12);
    let kv = kn.k22() + k12.transpose() * a;
    let kv = kv * 0.5 + kv.transpose() * 0.5;
    let (sigma, sigma_directions) = sym3(&k11);
    Ok(SpatialCore {
        units,
        a,
        kv,
        sigma,
        sigma_directions,
    })
}

fn finite3(quantity: &str, v: Vector3<f64>) -> Result<Vector3<f64>> {
    finite("K", quantity, [v.x, v.y, v.z]).map(Vector3::from)
}

/// LBR Definition 1 and section III-B for a spatial grasp.
pub fn spatial_principal(k: &SpatialStiffness) -> Result<SpatialPrincipal> {
    let core = spatial_core(k)?;
    let u = core.units;
    let (mu, omega) = sym3(&core.kv);
    if mu[0].is_nan() || mu[0] <= 0.0 {
        return Err(block_not_pd("K_V", u.rotational(mu[0])));
    }
    let length = |v: Vector3<f64>| v.map(|x| u.length(x));
    let mut v = [Vector3::zeros(); 3];
    let mut pitch = [0.0; 3];
    let mut axis_point = [Point3::origin(); 3];
    let mut translation_axis_point = [Point3::origin(); 3];
    let mut translation_pitch = [0.0; 3];
    for i in 0..3 {
        let vi = core.a * omega[i];
        v[i] = finite3("rotational screw", length(vi))?;
        [pitch[i]] = finite("K", "rotational pitch", [u.length(vi.dot(&omega[i]))])?;
        axis_point[i] = Point3::from(finite3(
            "rotational screw axis",
            length(omega[i].cross(&vi)),
        )?);
        let f = core.sigma_directions[i];
        let tau = -core.a.transpose() * f; // K12ᵀ K11⁻¹ f
        translation_axis_point[i] =
            Point3::from(finite3("translational screw axis", length(f.cross(&tau)))?);
        [translation_pitch[i]] = finite("K", "translational pitch", [u.length(f.dot(&tau))])?;
    }
    Ok(SpatialPrincipal {
        sigma: finite(
            "K",
            "principal stiffness",
            core.sigma.map(|s| u.stiffness(s)),
        )?
        .into(),
        sigma_directions: core.sigma_directions.map(normalise_sign3),
        translation_axis_point,
        translation_pitch: translation_pitch.into(),
        mu: finite(
            "K",
            "principal rotational stiffness",
            mu.map(|m| u.rotational(m)),
        )?
        .into(),
        omega,
        v,
        pitch: pitch.into(),
        axis_point,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix6;

    #[test]
    fn planar_centre_of_compliance_is_the_contact_centroid_for_equal_springs() {
        // K11 = 3kI, K12 = kΣ(−y_i, x_i): the centre is the centroid (docs/design.md, Example 1).
        let pts = [(1.0, 0.5), (-0.3, 0.2), (0.4, -1.0)];
        let k12 = Vector2::new(
            -pts.iter().map(|p| p.1).sum::<f64>(),
            pts.iter().map(|p| p.0).sum::<f64>(),
        );
        let k22: f64 = pts.iter().map(|p| p.0 * p.0 + p.1 * p.1).sum();
        let m = Matrix3::new(3.0, 0.0, k12.x, 0.0, 3.0, k12.y, k12.x, k12.y, k22);
        let p = planar_principal(&PlanarStiffness::new(m).unwrap()).unwrap();
        assert!((p.center - Point2::new(1.1 / 3.0, -0.3 / 3.0)).norm() < 1e-15);
        let mu: f64 = pts
            .iter()
            .map(|q| (q.0 - 1.1 / 3.0).powi(2) + (q.1 + 0.1).powi(2))
            .sum();
        assert!((p.mu - mu).abs() < 1e-14);
        let ax = p.energy_semi_axes();
        assert!((ax.wrench_torque[0] - (2.0 * mu).sqrt()).abs() < 1e-14);
    }

    #[test]
    fn spatial_block_diagonal_has_axes_through_origin() {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0)));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&Matrix3::from_diagonal(&Vector3::new(6.0, 5.0, 4.0)));
        let p = spatial_principal(&SpatialStiffness::new(m).unwrap()).unwrap();
        assert_eq!(p.sigma, Vector3::new(1.0, 2.0, 3.0));
        assert!((p.mu[0] - 4.0).abs() < 1e-14 && (p.mu[2] - 6.0).abs() < 1e-14);
        assert!((p.omega[0] - Vector3::z()).norm() < 1e-14);
        for i in 0..3 {
            assert!(p.pitch[i].abs() < 1e-14 && p.axis_point[i].coords.norm() < 1e-14);
        }
    }
}
