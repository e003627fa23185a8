//! Scoring grasps on objects and searching for the best one.
//!
//! * [`score()`], [`score_batch`] — `d(0, W_c^1)`, `d(0, W_c^M)` (ZQ eqs. 36–37) in the
//!   invariant (eqs. 28–32) and GraspIt! (eqs. 5–7, centre of mass / max radius) frames, and the
//!   stiffness `Q` (LBR Definition 2) of linear springs with `ρ_max` over the hull.
//! * [`optimize_parametric`] — search over surface parameters within bounds (ZQ Example 2).
//! * [`optimize_on_mesh`] — search with contact points moved along a mesh surface.
//! * [`multi_start`] — the multi-start search both share: options, trials, results.
//! * [`optimizer`] — the box-constrained nonsmooth local minimiser of the parametric search.
//! * [`Measure`] — the names `"w1"`, `"wm"`, `"q"` of what a search optimises.
//! * [`zq_hammer`] — ZQ Example 2's hammer search problem.
//! * [`objective_sensitivity`] — the chain-rule gradient of a distance in the contact frames.
//!
//! Geometry comes from [`crate::mesh`] types only; this module does not use parry itself.
//!
//! # Examples
//!
//! ZQ Example 1's optimal grasp scored on the cuboid's mesh (the invariant distances with a
//! full certificate, and the stiffness `Q` of unit springs), then a short search that moves four
//! contacts along the surface:
//!
//! ```
//! use graspq_core::grasp_search::{ObjectGeometry, ScoreOptions, SearchOptions, optimize_on_mesh, score};
//! use graspq_core::mesh::{Cuboid, Surface};
//! use graspq_core::wrench::{ContactModel, DistanceOptions, SpatialContact};
//! use nalgebra::{Point3, Vector3};
//!
//! let mesh = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))?.to_mesh(2)?;
//! let pcwf = ContactModel::Pcwf { mu: 0.2 };
//! let contact = |p: [f64; 3], n: [f64; 3]| SpatialContact::new(p.into(), n.into(), pcwf, None);
//! let grasp = [
//!     contact([40.0, 15.0, 0.0], [0.0, -1.0, 0.0])?,
//!     contact([40.0, -15.0, 0.0], [0.0, 1.0, 0.0])?,
//!     contact([-40.0, 0.0, 15.0], [0.0, 0.0, -1.0])?,
//!     contact([-40.0, 0.0, -15.0], [0.0, 0.0, 1.0])?,
//! ];
//! let exact = ScoreOptions {
//!     distance: DistanceOptions { tol: 1e-10, ..Default::default() },
//!     ..Default::default()
//! };
//! let s = score(&ObjectGeometry::of_mesh(&mesh), &grasp, &exact)?;
//! let w1 = s.invariant.unwrap().w1;
//! assert_eq!(format!("{:.4}", w1.d), "-2.8854");
//! assert!(w1.force_closure && s.q() > 0.0);
//!
//! let opts = SearchOptions { starts: 2, max_iter: 5, ..Default::default() };
//! let r = optimize_on_mesh(&mesh, &[ContactModel::Pcwf { mu: 0.5 }; 4], None, &opts)?;
//! assert_eq!(r.history.len(), 2);
//! assert!(r.history.iter().all(|t| t.value <= t.start_value)); // a trial never gets worse
//! assert_eq!(r.frames.len(), 4); // the best grasp's contact frames, on the surface
//! # Ok::<(), graspq_core::GraspqError>(())
//! ```
pub mod batch;
pub mod criterion;
pub mod mesh_search;
pub mod multi_start;
pub mod object;
pub mod optimizer;
pub mod parametric;
pub mod score;
pub mod sensitivity;
pub mod zq_hammer;

pub use batch::{score_batch, score_batch_checked, score_batch_rows};
pub use criterion::{
    Evaluation, Measure, SearchCriterion, contacts_of, evaluate, evaluate_near, exceeds,
};
pub use mesh_search::optimize_on_mesh;
pub use multi_start::{SearchOptions, SearchResult, Trial, search_distance_options};
pub use object::{ObjectGeometry, PRIMITIVE_RESOLUTION};
pub use optimizer::{LocalMin, minimize_box, minimize_box_screened};
pub use parametric::{ParamContact, optimize_parametric};
pub use score::{DistancePair, GraspScore, ScoreOptions, score, stiffness_q};
pub use sensitivity::{FrameSensitivity, contact_forces, objective_sensitivity};
pub use zq_hammer::{ZQ_HAMMER_PAPER_W1, ZQ_HAMMER_PAPER_WM, zq_hammer};
