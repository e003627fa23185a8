//! The certified signed distances `d(0, W_c^1)`, `d(0, W_c^M)` (ZQ eqs. 8, 10, 36–37): the
//! global maximiser and its answer, the exactly and nearly coaxial slices, torsion beyond the
//! cap, one force closure for both criteria, the grasp API and batches.
//!
//! * [`certified`] — the entry point: normalisation, the exact slices, the cap;
//!   `unit` solves the normalised set, `active_set` and `polish` refine it (KKT Newton).
//! * [`result`] — [`result::Distance`], [`result::DistanceOptions`] and the tolerances.
//! * [`grasp`] — the user-facing spatial and planar grasp API; [`batch`] — many grasps.
pub(crate) mod active_set;
pub mod batch;
pub mod certified;
mod coaxial;
mod coaxial_distance;
mod criteria_agree;
pub mod grasp;
mod near_coaxial;
pub(crate) mod polish;
pub(crate) mod ray_exit;
pub mod result;
mod spin_cap;
mod unit;
