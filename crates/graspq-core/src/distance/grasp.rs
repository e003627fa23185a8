//! The user-facing distance API on [`SpatialGrasp`] and [`PlanarGrasp`]: ZQ eqs. 36–37 (the
//! distances), 38–40 (objectives), 46–47 (gradients) and eq. 48 (linearised cones).
use crate::distance::certified::{distance_exceeds, distance_of, local_worst_direction};
use crate::distance::result::{Distance, DistanceOptions};
use crate::error::{GraspqError, Result};
use crate::wrench_set::aggregate::{Criterion, WrenchSet, objective, q_wm_enumerated};
use crate::wrench_set::classic::ClassicMetrics;
use crate::wrench_set::grasp_matrix::{ContactColumns, PlanarGrasp, SpatialGrasp};
use crate::wrench_set::support::{Cone, contact_q, linearised_generators};
use nalgebra::SVector;

/// Checks that `m` contacts can make a grasp in the chosen form of `G_i`, saying what is
/// needed: the invariant form (ZQ eqs. 28–32, `invariant`) scales torques by `R`, the mean
/// distance of the contacts from their centroid (eq. 32), so it needs at least 2 contacts at
/// distinct points (one contact has `R = 0`); the classic form (eqs. 5–7, a torque origin or a
/// length scale) takes any nonempty set. Errors: `Empty` (no contacts, with the minimum of the
/// form), `Degenerate` (one contact in the invariant form). Used by the Python `Grasp`, the
/// batches and the JSON schema; [`crate::wrench_set::grasp_matrix::SpatialGrasp::new`] then checks the points.
pub fn check_contact_count(m: usize, invariant: bool) -> Result<()> {
    match (m, invariant) {
        (0, _) => Err(GraspqError::Empty {
            item: "contacts".into(),
            min: if invariant { 2 } else { 1 },
        }),
        (1, true) => Err(GraspqError::Degenerate {
            item: "contacts".into(),
            reason: "a single contact has no invariant torque scale: R (ZQ eq. 32) is the mean \
                     distance of the contacts from their centroid, so the invariant form needs \
                     at least 2 contacts at distinct points (give torque_origin or length_scale \
                     for the classic form, which takes one)"
                .into(),
        }),
        _ => Ok(()),
    }
}

/// `m` contacts within [`crate::wrench_set::aggregate::MAX_ENUMERATION_CONTACTS`] for the `2^m − 1` subset enumeration.
fn check_enumeration(m: usize) -> Result<()> {
    let max = crate::wrench_set::aggregate::MAX_ENUMERATION_CONTACTS;
    crate::limits::check("contacts", m as u128, max as u128, || {
        let subsets = (1u128 << m.min(127)) - 1;
        format!("the enumeration of W_c^M would visit 2^{m} - 1 = {subsets} subsets")
    })
}

fn q_vector<const D: usize>(cols: &[ContactColumns<D>], u: &[f64; D], cone: Cone) -> Vec<f64> {
    cols.iter().map(|c| contact_q(c, u, cone).0).collect()
}

/// A caller's direction `u` must be finite (the objective is positively homogeneous, so any
/// finite `u`, zero included, has a value); a linearised cone must be within the limits.
fn check_direction(u: &[f64], cone: Cone) -> Result<()> {
    for (i, &x) in u.iter().enumerate() {
        if !x.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "u".into(),
                index: i,
                value: x,
            });
        }
    }
    if let Cone::Linearised { edges } = cone {
        Cone::linearised(edges)?;
    }
    Ok(())
}

macro_rules! grasp_api {
    ($ty:ty, $d:literal) => {
        impl $ty {
            /// `d(0, W_c^1)` or `d(0, W_c^M)` with exact cones and default options (ZQ eqs. 36–37).
            pub fn distance(&self, criterion: Criterion) -> Distance<$d> {
                distance_of(self.columns(), criterion, &DistanceOptions::default())
            }

            /// The distance with explicit options (linearised cones, tolerance).
            pub fn distance_with(
                &self,
                criterion: Criterion,
                opts: &DistanceOptions,
            ) -> Distance<$d> {
                distance_of(self.columns(), criterion, opts)
            }

            /// The objective `q_{W_c^1}(u)` or `q_{W_c^M}(u)` (eqs. 38–40, `O(m)` form) and its
            /// gradient (eqs. 46–47) at any `u`.
            pub fn objective(
                &self,
                u: &SVector<f64, $d>,
                criterion: Criterion,
                cone: Cone,
            ) -> (f64, SVector<f64, $d>) {
                let (q, g) = objective(self.columns(), &(*u).into(), criterion, cone);
                (q, SVector::from(g))
            }

            /// [`Self::objective`] at a caller's `u`, checked: every entry finite and the cone's
            /// edges within [`crate::limits::MAX_CONE_EDGES`] (`q(NaN)` is an error, not `inf`).
            pub fn objective_checked(
                &self,
                u: &SVector<f64, $d>,
                criterion: Criterion,
                cone: Cone,
            ) -> Result<(f64, SVector<f64, $d>)> {
                check_direction(u.as_slice(), cone)?;
                Ok(self.objective(u, criterion, cone))
            }

            /// [`Self::q_wm_enumerated`] at a caller's `u`, checked as by
            /// [`Self::objective_checked`].
            pub fn q_wm_enumerated_checked(&self, u: &SVector<f64, $d>, cone: Cone) -> Result<f64> {
                check_direction(u.as_slice(), cone)?;
                self.q_wm_enumerated(u, cone)
            }

            /// The per-contact support values `q_{W_i}(u)` (eqs. 42–45 or 48).
            pub fn contact_q(&self, u: &SVector<f64, $d>, cone: Cone) -> Vec<f64> {
                q_vector(self.columns(), &(*u).into(), cone)
            }

            /// `q_{W_c^M}(u)` by the literal `2^m − 1` subset enumeration (eqs. 39–40), the
            /// reference for the `O(m)` identity. More than `MAX_ENUMERATION_CONTACTS`
            /// contacts is `ResourceLimit` (docs/limits.md), refused before any support value.
            pub fn q_wm_enumerated(&self, u: &SVector<f64, $d>, cone: Cone) -> Result<f64> {
                check_enumeration(self.columns().len())?;
                q_wm_enumerated(&q_vector(self.columns(), &(*u).into(), cone))
            }

            /// The support function of `W_c^1` or `W_c^M` in max form, `h_W(ν) = max_{x∈W} νᵀx
            /// = −q_W(−ν)` (eq. 9 with eqs. 38–40), and a maximiser `x ∈ W`.
            pub fn support(
                &self,
                nu: &SVector<f64, $d>,
                criterion: Criterion,
                cone: Cone,
            ) -> (f64, SVector<f64, $d>) {
                let (h, x) = self.wrench_set(criterion, cone).support(&(*nu).into());
                (h, SVector::from(x))
            }

            /// An upper bound of `‖x‖` over `W_c^1` or `W_c^M` (the scale against which the
            /// distances' "zero", [`crate::wrench_set::aggregate::ZERO`], is measured).
            pub fn radius(&self, criterion: Criterion, cone: Cone) -> f64 {
                self.wrench_set(criterion, cone).radius()
            }

            /// Whether `d(0, W) > threshold` is shown by a value `q` attains near `u` (a worst
            /// direction of a nearby grasp): never a wrong `true`, `false` when the look cannot
            /// tell. Grasp searches reject line-search points with it
            /// ([`crate::grasp_search::optimizer`]).
            pub fn exceeds_near(
                &self,
                u: &SVector<f64, $d>,
                threshold: f64,
                criterion: Criterion,
                cone: Cone,
            ) -> bool {
                distance_exceeds(self.columns(), criterion, cone, &(*u).into(), threshold)
            }

            /// The best direction of a local look near `u` and its value `q` (attained, so a
            /// lower bound of `d(0, W)`; not certified): `u` and the supporting normals where
            /// the rays from the origin along `∓u` leave `W`.
            pub fn local_worst_direction(
                &self,
                u: &SVector<f64, $d>,
                criterion: Criterion,
                cone: Cone,
            ) -> (SVector<f64, $d>, f64) {
                let (v, q) = local_worst_direction(self.columns(), criterion, cone, &(*u).into());
                (SVector::from(v), q)
            }

            /// The set's support mapping on fixed-size arrays (the algorithms' own interface).
            pub(crate) fn wrench_set(&self, criterion: Criterion, cone: Cone) -> WrenchSet<'_, $d> {
                WrenchSet {
                    cols: self.columns(),
                    criterion,
                    cone,
                }
            }

            /// All generators of the linearised primitive wrench sets (eq. 48), contact by contact:
            /// `W_c^1` of the linearised grasp is their convex hull.
            pub fn linearised_generators(&self, edges: usize) -> Vec<SVector<f64, $d>> {
                self.columns()
                    .iter()
                    .flat_map(|c| linearised_generators(c, edges))
                    .map(SVector::from)
                    .collect()
            }

            /// Smallest singular value, isotropy index and wrench-ellipsoid volume of `G`.
            pub fn classic_metrics(&self) -> ClassicMetrics {
                ClassicMetrics::of(&self.grasp_matrix())
            }
        }
    };
}

grasp_api!(SpatialGrasp, 6);
grasp_api!(PlanarGrasp, 3);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench_set::contact::SpatialContact;
    use crate::wrench_set::grasp_matrix::SpatialGrasp;
    use crate::wrench_set::grasp_matrix::TorqueFrame;
    use nalgebra::Vector3;

    fn ring(m: usize) -> SpatialGrasp {
        let cs = (0..m)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / m as f64;
                let p = Vector3::new(a.cos(), a.sin(), 0.0);
                SpatialContact::pcwf(p, -p, 0.5).unwrap()
            })
            .collect();
        SpatialGrasp::new(cs, TorqueFrame::Invariant).unwrap()
    }

    #[test]
    fn the_subset_enumeration_beyond_its_limit_is_a_resource_limit() {
        let u = SVector::<f64, 6>::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        assert!(ring(20).q_wm_enumerated(&u, Cone::Exact).is_ok());
        let e = ring(21).q_wm_enumerated(&u, Cone::Exact).unwrap_err();
        assert_eq!(e.kind(), "ResourceLimit");
        assert_eq!(
            e.to_string(),
            "contacts = 21 exceeds the limit of 20: the enumeration of W_c^M would visit \
             2^21 - 1 = 2097151 subsets"
        );
    }

    #[test]
    fn what_a_grasp_needs_is_said() {
        let e = check_contact_count(0, true).unwrap_err();
        assert_eq!(e.to_string(), "contacts is empty: at least 2 needed");
        let e = check_contact_count(0, false).unwrap_err();
        assert_eq!(e.to_string(), "contacts is empty: at least 1 needed");
        let e = check_contact_count(1, true).unwrap_err();
        assert_eq!(e.kind(), "Degenerate");
        assert_eq!(
            e.to_string(),
            "contacts is degenerate: a single contact has no invariant torque scale: R (ZQ eq. \
             32) is the mean distance of the contacts from their centroid, so the invariant form \
             needs at least 2 contacts at distinct points (give torque_origin or length_scale \
             for the classic form, which takes one)"
        );
        assert!(check_contact_count(1, false).is_ok());
        assert!(check_contact_count(2, true).is_ok());
    }
}
