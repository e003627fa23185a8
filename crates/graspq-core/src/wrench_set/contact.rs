//! Contact models of ZQ section 2.1: frictionless point (FPC, eq. 1), point contact with Coulomb
//! friction (PCwF, eq. 2), soft finger with linear (SFCl, eq. 3) and elliptic (SFCe, eq. 4)
//! torsion limits, each with its contact frame `{n, o, t}` (`n = o × t`).
//!
//! Inputs are validated here (docs/design.md "Bad input"): non-finite numbers, normals whose norm
//! differs from 1 by more than [`UNIT_TOLERANCE`] (relative; within it they are normalised),
//! negative `μ` or `μ_s`, and tangents not orthogonal to the normal are errors.
use crate::error::{GraspqError, Result};
use nalgebra::{Vector2, Vector3};

/// Accepted relative deviation of a normal's (or tangent's) norm from 1; within it the vector is
/// normalised, beyond it the input is rejected with [`GraspqError::NotUnit`].
pub const UNIT_TOLERANCE: f64 = 1e-6;

/// Accepted `|n·t|` for a caller-given unit tangent `t` ([`GraspqError::NotOrthogonal`] beyond).
pub const ORTHOGONALITY_TOLERANCE: f64 = 1e-6;

/// The friction law at a spatial contact (ZQ eqs. 1–4). `μ_s` of the soft fingers is a length
/// (torsional friction coefficient, same length unit as the contact positions).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "type", rename_all = "lowercase"))]
pub enum ContactModel {
    /// Frictionless point contact, eq. (1): `f_1 ≥ 0`.
    Fpc,
    /// Point contact with Coulomb friction, eq. (2): `‖(f_2, f_3)‖ ≤ μ f_1`.
    Pcwf {
        /// Tangential friction coefficient `μ ≥ 0`.
        mu: f64,
    },
    /// Soft finger, linear model, eq. (3): `‖(f_2, f_3)‖/μ + |f_4|/μ_s ≤ f_1`.
    Sfcl {
        /// Tangential friction coefficient `μ ≥ 0`.
        mu: f64,
        /// Torsional friction coefficient `μ_s ≥ 0` (a length).
        mu_s: f64,
    },
    /// Soft finger, elliptic model, eq. (4): `√(‖(f_2, f_3)‖²/μ² + f_4²/μ_s'²) ≤ f_1`.
    Sfce {
        /// Tangential friction coefficient `μ ≥ 0`.
        mu: f64,
        /// Torsional friction coefficient `μ_s' ≥ 0` (a length).
        mu_s: f64,
    },
}

impl ContactModel {
    /// Tangential friction coefficient (0 for FPC).
    pub fn mu(&self) -> f64 {
        match *self {
            ContactModel::Fpc => 0.0,
            ContactModel::Pcwf { mu }
            | ContactModel::Sfcl { mu, .. }
            | ContactModel::Sfce { mu, .. } => mu,
        }
    }

    /// Torsional friction coefficient (0 for FPC and PCwF).
    pub fn mu_s(&self) -> f64 {
        match *self {
            ContactModel::Sfcl { mu_s, .. } | ContactModel::Sfce { mu_s, .. } => mu_s,
            _ => 0.0,
        }
    }

    /// Whether the model transmits a spin moment (a soft finger, eq. 7).
    pub fn is_soft(&self) -> bool {
        matches!(self, ContactModel::Sfcl { .. } | ContactModel::Sfce { .. })
    }

    /// The same model with its torsional coefficient (a length) multiplied by `lambda`: what a
    /// change of length unit does to it (Theorem 1 holds only when `μ_s` is converted too).
    pub fn with_length_scaled(&self, lambda: f64) -> ContactModel {
        match *self {
            ContactModel::Sfcl { mu, mu_s } => ContactModel::Sfcl {
                mu,
                mu_s: lambda * mu_s,
            },
            ContactModel::Sfce { mu, mu_s } => ContactModel::Sfce {
                mu,
                mu_s: lambda * mu_s,
            },
            m => m,
        }
    }

    /// The same model with friction coefficient `mu` and torsional coefficient `mu_s` where it
    /// has them (FPC stays frictionless; PCwF has no `μ_s`).
    pub fn with_coefficients(&self, mu: f64, mu_s: f64) -> ContactModel {
        match *self {
            ContactModel::Fpc => ContactModel::Fpc,
            ContactModel::Pcwf { .. } => ContactModel::Pcwf { mu },
            ContactModel::Sfcl { .. } => ContactModel::Sfcl { mu, mu_s },
            ContactModel::Sfce { .. } => ContactModel::Sfce { mu, mu_s },
        }
    }

    /// The same model with friction coefficient `mu` (FPC stays frictionless; `μ_s` is kept).
    pub fn with_mu(&self, mu: f64) -> ContactModel {
        self.with_coefficients(mu, self.mu_s())
    }

    /// Checks `μ ≥ 0`, `μ_s ≥ 0`, both finite; `index` names the contact in errors. (How large
    /// they may be relative to the contact's normal wrench is checked where the grasp is built,
    /// see [`crate::wrench_set::grasp_matrix`].)
    pub fn validate(&self, index: usize) -> Result<()> {
        let check = |item: &str, v: f64| -> Result<()> {
            if !v.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: item.into(),
                    index,
                    value: v,
                });
            }
            if v < 0.0 {
                return Err(GraspqError::OutOfRange {
                    item: item.into(),
                    index,
                    requirement: ">= 0".into(),
                    value: v,
                });
            }
            Ok(())
        };
        match *self {
            ContactModel::Fpc => Ok(()),
            ContactModel::Pcwf { mu } => check("mu", mu),
            ContactModel::Sfcl { mu, mu_s } | ContactModel::Sfce { mu, mu_s } => {
                check("mu", mu)?;
                check("mu_s", mu_s)
            }
        }
    }
}

/// A contact on a 3-D object: position `r`, unit inward normal `n`, first unit tangent `o`
/// (`t = n × o` completes the frame, so that `n = o × t` as in ZQ section 2.1) and its model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialContact {
    /// Contact position `r_i` (object frame).
    pub point: Vector3<f64>,
    /// Unit inward normal `n_i`.
    pub normal: Vector3<f64>,
    /// First unit tangent `o_i` (orthogonal to `n_i`); only linearised cones depend on it.
    pub tangent: Vector3<f64>,
    /// Friction law.
    pub model: ContactModel,
}

fn check_finite(item: &str, index: usize, v: &[f64]) -> Result<()> {
    for &x in v {
        if !x.is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.into(),
                index,
                value: x,
            });
        }
    }
    Ok(())
}

fn unit3(item: &str, index: usize, v: Vector3<f64>) -> Result<Vector3<f64>> {
    check_finite(item, index, v.as_slice())?;
    let n = v.norm();
    if (n - 1.0).abs() > UNIT_TOLERANCE {
        return Err(GraspqError::NotUnit {
            item: item.into(),
            index,
            value: n,
            tolerance: UNIT_TOLERANCE,
        });
    }
    Ok(v / n)
}

/// A unit tangent orthogonal to the unit normal `n`, continuous except on one meridian
/// (Duff et al. 2017, "Building an orthonormal basis, revisited"); `n × tangent_from_normal(n)`
/// is the second tangent.
pub fn tangent_from_normal(n: &Vector3<f64>) -> Vector3<f64> {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    Vector3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x)
}

impl SpatialContact {
    /// A validated contact; `tangent = None` builds it from the normal
    /// ([`tangent_from_normal`]). `index` names the contact in error messages.
    pub fn new_indexed(
        index: usize,
        point: Vector3<f64>,
        normal: Vector3<f64>,
        model: ContactModel,
        tangent: Option<Vector3<f64>>,
    ) -> Result<Self> {
        check_finite("points", index, point.as_slice())?;
        let n = unit3("normals", index, normal)?;
        model.validate(index)?;
        let t = match tangent {
            None => tangent_from_normal(&n),
            Some(t) => {
                let t = unit3("tangents", index, t)?;
                let c = t.dot(&n);
                if c.abs() > ORTHOGONALITY_TOLERANCE {
                    return Err(GraspqError::NotOrthogonal {
                        item: "tangents".into(),
                        index,
                        value: c,
                        tolerance: ORTHOGONALITY_TOLERANCE,
                    });
                }
                (t - c * n).normalize()
            }
        };
        Ok(SpatialContact {
            point,
            normal: n,
            tangent: t,
            model,
        })
    }

    /// A validated contact (index 0 in error messages).
    pub fn new(
        point: Vector3<f64>,
        normal: Vector3<f64>,
        model: ContactModel,
        tangent: Option<Vector3<f64>>,
    ) -> Result<Self> {
        Self::new_indexed(0, point, normal, model, tangent)
    }

    /// Frictionless point contact (eq. 1).
    pub fn fpc(point: Vector3<f64>, normal: Vector3<f64>) -> Result<Self> {
        Self::new(point, normal, ContactModel::Fpc, None)
    }

    /// Point contact with Coulomb friction `μ` (eq. 2).
    pub fn pcwf(point: Vector3<f64>, normal: Vector3<f64>, mu: f64) -> Result<Self> {
        Self::new(point, normal, ContactModel::Pcwf { mu }, None)
    }

    /// Soft finger, linear torsion model (eq. 3).
    pub fn sfcl(point: Vector3<f64>, normal: Vector3<f64>, mu: f64, mu_s: f64) -> Result<Self> {
        Self::new(point, normal, ContactModel::Sfcl { mu, mu_s }, None)
    }

    /// Soft finger, elliptic torsion model (eq. 4).
    pub fn sfce(point: Vector3<f64>, normal: Vector3<f64>, mu: f64, mu_s: f64) -> Result<Self> {
        Self::new(point, normal, ContactModel::Sfce { mu, mu_s }, None)
    }

    /// The second tangent `t = n × o`.
    pub fn tangent2(&self) -> Vector3<f64> {
        self.normal.cross(&self.tangent)
    }
}

/// The friction law at a planar contact: a planar wrench space has no spin moment, so only FPC
/// and PCwF exist (the planar friction "cone" is the pair of edges `n ± μ t`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(tag = "type", rename_all = "lowercase"))]
pub enum PlanarModel {
    /// Frictionless point contact (eq. 1).
    Fpc,
    /// Point contact with Coulomb friction (eq. 2 restricted to the plane): `|f_2| ≤ μ f_1`.
    Pcwf {
        /// Friction coefficient `μ ≥ 0`.
        mu: f64,
    },
}

impl PlanarModel {
    /// The friction coefficient (0 for FPC).
    pub fn mu(&self) -> f64 {
        match *self {
            PlanarModel::Fpc => 0.0,
            PlanarModel::Pcwf { mu } => mu,
        }
    }
}

/// A contact on a planar object: position, unit inward normal and model. The tangent is
/// `J n = (−n_y, n_x)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarContact {
    /// Contact position.
    pub point: Vector2<f64>,
    /// Unit inward normal.
    pub normal: Vector2<f64>,
    /// Friction law.
    pub model: PlanarModel,
}

impl PlanarContact {
    /// A validated planar contact; `index` names it in error messages.
    pub fn new_indexed(
        index: usize,
        point: Vector2<f64>,
        normal: Vector2<f64>,
        model: PlanarModel,
    ) -> Result<Self> {
        check_finite("points", index, point.as_slice())?;
        check_finite("normals", index, normal.as_slice())?;
        let nn = normal.norm();
        if (nn - 1.0).abs() > UNIT_TOLERANCE {
            return Err(GraspqError::NotUnit {
                item: "normals".into(),
                index,
                value: nn,
                tolerance: UNIT_TOLERANCE,
            });
        }
        if let PlanarModel::Pcwf { mu } = model {
            ContactModel::Pcwf { mu }.validate(index)?;
        }
        Ok(PlanarContact {
            point,
            normal: normal / nn,
            model,
        })
    }

    /// Frictionless planar point contact.
    pub fn fpc(point: Vector2<f64>, normal: Vector2<f64>) -> Result<Self> {
        Self::new_indexed(0, point, normal, PlanarModel::Fpc)
    }

    /// Planar point contact with friction `μ`.
    pub fn pcwf(point: Vector2<f64>, normal: Vector2<f64>, mu: f64) -> Result<Self> {
        Self::new_indexed(0, point, normal, PlanarModel::Pcwf { mu })
    }

    /// The tangent `J n = (−n_y, n_x)`.
    pub fn tangent(&self) -> Vector2<f64> {
        Vector2::new(-self.normal.y, self.normal.x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_mu_replaces_friction_only_where_there_is_friction() {
        assert_eq!(ContactModel::Fpc.with_mu(0.7), ContactModel::Fpc);
        assert_eq!(
            ContactModel::Pcwf { mu: 0.2 }.with_mu(0.7),
            ContactModel::Pcwf { mu: 0.7 }
        );
        assert_eq!(
            ContactModel::Sfcl { mu: 0.2, mu_s: 0.1 }.with_mu(0.7),
            ContactModel::Sfcl { mu: 0.7, mu_s: 0.1 }
        );
        assert_eq!(
            ContactModel::Sfce { mu: 0.2, mu_s: 0.1 }.with_coefficients(0.7, 0.3),
            ContactModel::Sfce { mu: 0.7, mu_s: 0.3 }
        );
        assert_eq!(
            ContactModel::Pcwf { mu: 0.2 }.with_coefficients(0.7, 0.3),
            ContactModel::Pcwf { mu: 0.7 }
        );
    }

    #[test]
    fn default_tangent_completes_a_right_handed_frame() {
        for n in [
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(0.0, 0.0, -1.0),
            Vector3::new(0.3, -0.4, 0.5).normalize(),
        ] {
            let t = tangent_from_normal(&n);
            assert!((t.norm() - 1.0).abs() < 1e-14 && t.dot(&n).abs() < 1e-14);
            let t2 = n.cross(&t);
            assert!((t.cross(&t2) - n).norm() < 1e-14, "n = o × t");
        }
    }
}
