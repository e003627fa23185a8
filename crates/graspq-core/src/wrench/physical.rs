//! The contacts' wrench columns in the user's own units and frame, for the measures that take a
//! physical load: ray shooting, contact forces, task wrench sets.
//!
//! A contact `i` at `r_i` with world force `f_i` and spin moment `s_i` about its normal `n_i`
//! exerts the wrench `(f_i, (r_i − about) × f_i + s_i n_i)` (ZQ eqs. 5–7 with the torque origin
//! `about` and no length scale, `L = 1`). The columns `a, b, c, s` of each contact are the
//! wrenches of a unit normal force, unit tangential forces along `o_i` and `n_i × o_i`, and a unit
//! spin moment, exactly as the classic form of [`super::grasp_matrix`] builds them.
use super::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp, TorqueFrame};
use crate::error::{GraspqError, Result};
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

impl SpatialGrasp {
    /// The columns of every contact with torques about `about` in the user's units (module
    /// docs): the classic form of ZQ eqs. 5–7 with origin `about` and `L = 1`, whatever frame
    /// the grasp itself was built in.
    pub(crate) fn physical_columns(&self, about: &Vector3<f64>) -> Result<Vec<ContactColumns<6>>> {
        check_about("about", about)?;
        let g = SpatialGrasp::new(
            self.contacts().to_vec(),
            TorqueFrame::Classic {
                origin: *about,
                length: 1.0,
            },
        )?;
        Ok(g.columns().to_vec())
    }
}

impl PlanarGrasp {
    /// Planar analogue of [`SpatialGrasp::physical_columns`]: `(f_x, f_y, τ)` with
    /// `τ = (r − about) × f`.
    pub(crate) fn physical_columns(&self, about: &Vector2<f64>) -> Result<Vec<ContactColumns<3>>> {
        check_about("about", about)?;
        let g = PlanarGrasp::new(
            self.contacts().to_vec(),
            TorqueFrame::Classic {
                origin: *about,
                length: 1.0,
            },
        )?;
        Ok(g.columns().to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench::SpatialContact;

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
