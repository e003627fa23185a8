//! Exact wrench sets and signed distances `d(0, W_c^1)`, `d(0, W_c^M)` (Zheng & Qian 2009): the
//! public face of three layers, [`crate::wrench_set`] (contact models and sets), [`crate::distance`]
//! (the certified distance engine) and [`crate::load`] (the load measures), with
//! [`crate::convex`] under the engine. Nothing below imports this module.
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
pub use crate::distance::{batch, certified as distance, grasp};
pub use crate::load::{forces, min_friction, robust_quality, task_scale};
pub use crate::wrench_set::{aggregate, classic, contact, grasp_matrix, names, support, zq_cuboid};

pub use crate::distance::batch::{
    BatchResult, BatchSpec, check_threads, distance_batch, distance_batch_rows, distance_batch_with,
};
#[cfg(feature = "mesh")]
pub(crate) use crate::distance::certified::{distance_exceeds, local_worst_direction};
pub use crate::distance::grasp::check_contact_count;
pub use crate::distance::result::{AUDIT_TOL, DEFAULT_TOL, Distance, DistanceOptions};
pub use crate::load::forces::{ContactForces, ForceObjective, Ray};
pub use crate::load::min_friction::{
    FrictionBatchSpec, MIN_FRICTION_TOL, MinFriction, min_friction_batch, min_friction_batch_rows,
    min_friction_batch_with,
};
pub use crate::load::robust_quality::{
    Noise, RobustQuality, WILSON_Z, robust_quality_batch, robust_quality_batch_rows,
    robust_quality_batch_with, wilson_interval,
};
pub use crate::load::task_answer::{TaskScale, TaskWorst};
pub use crate::rows::{OnError, Rows, on_threads};
pub use crate::wrench_set::aggregate::{
    Criterion, MAX_ENUMERATION_CONTACTS, ZERO, q_w1, q_wm, q_wm_enumerated,
};
pub use crate::wrench_set::classic::ClassicMetrics;
pub use crate::wrench_set::contact::{
    ContactModel, PlanarContact, PlanarModel, SpatialContact, tangent_from_normal,
};
pub use crate::wrench_set::grasp_matrix::{
    MAX_EXTENT_RATIO, PlanarGrasp, SpatialGrasp, TorqueFrame,
};
pub use crate::wrench_set::names::ContactKind;
pub use crate::wrench_set::support::Cone;
pub use crate::wrench_set::zq_cuboid::{CuboidTangents, ZQ_CUBOID_MU, zq_cuboid_grasp};
