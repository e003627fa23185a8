//! Exact wrench sets and signed distances `d(0, W_c^1)`, `d(0, W_c^M)` (Zheng & Qian 2009).
//!
//! * [`contact`] — contact models and frames (ZQ eqs. 1–4).
//! * [`grasp_matrix`] — `G_i`, invariant (eqs. 28–32) and classic (eqs. 5–7) forms.
//! * [`support`] — support functions `q_{W_i}` (eqs. 42–45, 48) and their gradients (46–47).
//! * [`aggregate`] — `W_c^1` (eq. 38) and `W_c^M` (eqs. 39–40, `O(m)` and by enumeration).
//! * [`distance`] — the certified global maximiser (internally: GJK/Wolfe `nearest_point`,
//!   the inner polytope `inscribed_radius` from an `initial_simplex`, the KKT Newton polish
//!   `active_set`, the `coaxial` slice; see `docs/design.md`).
//! * [`grasp`] — the user-facing spatial and planar grasp API, [`classic`] metrics, [`batch`].
//! * [`forces`] — ray shooting `t(w)` and the least contact forces balancing a load (SOCPs).
//! * [`min_friction`] — the minimal friction `μ*` for force closure; [`robust_quality`] — Monte
//!   Carlo statistics of `d` under contact noise.
//! * [`names`] — the names of contact kinds, criteria and cones (`FromStr`/`Display`).
//! * [`zq_cuboid`] — ZQ Example 1's cuboid grasp.
//!
//! # Examples
//!
//! ZQ Example 1's optimal grasp of the 80 × 30 × 30 mm cuboid (section 5): two antipodal couples
//! of PCwF contacts (`μ = 0.2`) at the ends of the long facets, `s1 = s2 = 40` mm. The paper's
//! Fig. 4 minimum is reproduced with a full certificate (`tol = 1e-10`):
//!
//! ```
//! use graspq_core::wrench::{Criterion, CuboidTangents, DistanceOptions, zq_cuboid_grasp};
//!
//! let grasp = zq_cuboid_grasp(40.0, 40.0, CuboidTangents::Axis)?;
//! let exact = DistanceOptions { tol: 1e-10, ..Default::default() };
//! let w1 = grasp.distance_with(Criterion::W1, &exact); // d(0, W_c^1), ZQ eq. 36
//! let wm = grasp.distance_with(Criterion::WM, &exact); // d(0, W_c^M), ZQ eq. 37
//! assert_eq!(format!("{:.4} {:.4}", w1.d, wm.d), "-2.8854 -11.4535");
//! assert!(w1.force_closure && w1.certified && w1.d <= w1.bound);
//! assert!(wm.d < w1.d); // W_c^1 ⊂ W_c^M
//! # Ok::<(), graspq_core::GraspqError>(())
//! ```
pub(crate) mod active_set;
pub mod aggregate;
pub mod batch;
pub mod classic;
mod coaxial;
mod coaxial_distance;
pub mod contact;
mod criteria_agree;
pub mod distance;
pub mod forces;
mod friction_flat;
mod friction_newton;
mod friction_ratio;
pub mod grasp;
pub mod grasp_matrix;
mod initial_simplex;
mod inner_hull;
pub(crate) mod inscribed_radius;
pub(crate) mod linalg;
pub mod min_friction;
pub mod names;
mod near_coaxial;
pub(crate) mod nearest_point;
mod physical;
pub(crate) mod polish;
mod preimage;
pub(crate) mod ray_exit;
pub mod robust_quality;
mod spin_cap;
pub mod support;
mod support_map;
pub mod task_scale;
pub mod zq_cuboid;

pub use aggregate::{Criterion, MAX_ENUMERATION_CONTACTS, ZERO, q_w1, q_wm, q_wm_enumerated};
pub use batch::{BatchSpec, check_threads, distance_batch, distance_batch_with, on_threads};
pub use classic::ClassicMetrics;
pub use contact::{ContactModel, PlanarContact, PlanarModel, SpatialContact, tangent_from_normal};
pub use distance::{AUDIT_TOL, DEFAULT_TOL, Distance, DistanceOptions};
pub(crate) use distance::{distance_exceeds, local_worst_direction};
pub use forces::{ContactForces, ForceObjective, Ray};
pub use grasp::check_contact_count;
pub use grasp_matrix::{MAX_EXTENT_RATIO, PlanarGrasp, SpatialGrasp, TorqueFrame};
pub use min_friction::{
    FrictionBatchSpec, MIN_FRICTION_TOL, MinFriction, min_friction_batch, min_friction_batch_with,
};
pub use names::ContactKind;
pub use robust_quality::{
    Noise, RobustQuality, WILSON_Z, robust_quality_batch, robust_quality_batch_with,
    wilson_interval,
};
pub use support::Cone;
pub use task_scale::{TaskScale, TaskWorst};
pub use zq_cuboid::{CuboidTangents, ZQ_CUBOID_MU, zq_cuboid_grasp};
