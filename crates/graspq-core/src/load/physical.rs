//! The contacts' wrench columns in the user's own units and frame, for the measures that take a
//! physical load: ray shooting, contact forces, task wrench sets.
//!
//! A contact `i` at `r_i` with world force `f_i` and spin moment `s_i` about its normal `n_i`
//! exerts the wrench `(f_i, (r_i − about) × f_i + s_i n_i)` (ZQ eqs. 5–7 with the torque origin
//! `about` and no length scale, `L = 1`). The columns `a, b, c, s` of each contact are the
//! wrenches of a unit normal force, unit tangential forces along `o_i` and `n_i × o_i`, and a unit
//! spin moment, exactly as the classic form of [`crate::wrench_set::grasp_matrix`] builds them.
//!
//! These columns are not a new grasp: the grasp was accepted when it was built, in its own frame
//! (by default the invariant one of ZQ eqs. 28–32, unit-free), and the measures here accept
//! exactly that grasp. The friction-ratio check of the grasp's construction is *not* repeated
//! on them: with `L = 1` it would compare a force with a torque, so a contact `10¹⁰¹` from
//! `about` whose normal passes through `about` (a torque-free normal column, tangential torques
//! of `10¹⁰¹`) would be refused for "friction", although nothing about its friction changed. The
//! conic solver divides the torque rows by the largest moment arm anyway
//! ([`crate::solve::contact_forces`]). What remains is representability: every torque `(r_i −
//! about) × f` of a unit force, and its products with `μ` and `μ_s`, must be a finite `f64`.
use crate::error::{GraspqError, Result};
use crate::wrench_set::contact::{ContactModel, PlanarModel};
use crate::wrench_set::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp};
use nalgebra::{SVector, Vector2, Vector3};

/// `about` must be finite; it is named `item` in the error.
fn check_about<const N: usize>(item: &str, about: &SVector<f64, N>) -> Result<()> {
    match about.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(GraspqError::NonFinite {
            item: item.into(),
            index: i,
            value: about[i],
        }),
        None => Ok(()),
    }
}

/// Every column entry and the contact's extent (columns times `μ`, `μ_s`) must be finite: the
/// one limit of the physical columns (module docs). `arm` is `‖r_i − about‖` for the message.
fn check_representable<const D: usize>(i: usize, c: &ContactColumns<D>, arm: f64) -> Result<()> {
    let e = c.extent();
    if e.is_finite() && [c.a, c.b, c.c, c.s].iter().flatten().all(|x| x.is_finite()) {
        return Ok(());
    }
    Err(GraspqError::OutOfRange {
        item: "contacts".into(),
        index: i,
        requirement: "a distance from `about` whose torques (distance times a unit force, and \
                      times mu, mu_s) are finite f64 numbers"
            .into(),
        value: if arm.is_finite() { e } else { arm },
    })
}

impl SpatialGrasp {
    /// The columns of every contact with torques about `about` in the user's units (module
    /// docs): the classic form of ZQ eqs. 5–7 with origin `about` and `L = 1`, whatever frame
    /// the grasp itself was built in.
    pub(crate) fn physical_columns(&self, about: &Vector3<f64>) -> Result<Vec<ContactColumns<6>>> {
        check_about("about", about)?;
        let mut cols = Vec::with_capacity(self.contacts().len());
        for (i, c) in self.contacts().iter().enumerate() {
            let arm = c.point - about;
            let col = |f: Vector3<f64>| {
                let t = arm.cross(&f);
                [f.x, f.y, f.z, t.x, t.y, t.z]
            };
            let n = c.normal;
            let cc = ContactColumns {
                a: col(n),
                b: col(c.tangent),
                c: col(c.tangent2()),
                s: [0.0, 0.0, 0.0, n.x, n.y, n.z],
                model: c.model,
            };
            check_representable(i, &cc, arm.amax())?;
            cols.push(cc);
        }
        Ok(cols)
    }
}

impl PlanarGrasp {
    /// Planar analogue of [`SpatialGrasp::physical_columns`]: `(f_x, f_y, τ)` with
    /// `τ = (r − about) × f`.
    pub(crate) fn physical_columns(&self, about: &Vector2<f64>) -> Result<Vec<ContactColumns<3>>> {
        check_about("about", about)?;
        let mut cols = Vec::with_capacity(self.contacts().len());
        for (i, c) in self.contacts().iter().enumerate() {
            let arm = c.point - about;
            let col = |f: Vector2<f64>| [f.x, f.y, arm.x * f.y - arm.y * f.x];
            let cc = ContactColumns {
                a: col(c.normal),
                b: col(c.tangent()),
                c: [0.0; 3],
                s: [0.0; 3],
                model: match c.model {
                    PlanarModel::Fpc => ContactModel::Fpc,
                    PlanarModel::Pcwf { mu } => ContactModel::Pcwf { mu },
                },
            };
            check_representable(i, &cc, arm.amax())?;
            cols.push(cc);
        }
        Ok(cols)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::contact::SpatialContact;
    use crate::wrench_set::grasp_matrix::TorqueFrame;

    #[test]
    fn columns_are_force_and_moment_about_the_given_point() {
        let c = SpatialContact::sfce(
            Vector3::new(1.0, 2.0, 3.0),
            Vector3::new(0.0, 0.0, 1.0),
            0.5,
            0.1,
        )
        .unwrap();
        let g = SpatialGrasp::new(
            vec![c],
            TorqueFrame::Classic {
                origin: Vector3::zeros(),
                length: 7.0,
            },
        )
        .unwrap();
        let cols = g.physical_columns(&Vector3::new(1.0, 0.0, 0.0)).unwrap();
        // n = z at r − about = (0, 2, 3): moment (2, 0, 0)
        assert_eq!(cols[0].a, [0.0, 0.0, 1.0, 2.0, 0.0, 0.0]);
        assert_eq!(cols[0].s, [0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        assert!(
            g.physical_columns(&Vector3::new(f64::NAN, 0.0, 0.0))
                .is_err()
        );
    }
}
