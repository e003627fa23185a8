//! graspq-core: the mathematics of graspq.
//!
//! * [`stiffness`] — Lin, Burdick & Rimon (2000), "LBR": stiffness models, principal stiffnesses
//!   (Definition 1), the equivalent rotational stiffness (eqs. 8–9) and the stiffness quality
//!   measure `Q` (Definition 2).
//! * [`geometry`] — frames and the frame change `T` (LBR eq. 1), vertex sets, screw axes.
//! * [`wrench`] — Zheng & Qian (2009), "ZQ": exact friction cones and the signed distances
//!   `d(0, W_c^1)`, `d(0, W_c^M)`.
//! * [`fixture`] — LBR section V: globally optimal frictionless fixtures of polygons.
//! * [`mesh`] — objects: triangle meshes (through parry) and analytic primitives, contact
//!   sampling, projection, ray casting, antipodal pairs.
//! * [`grasp_search`] — scoring grasps on objects (both families of measures) and searching
//!   for the best contacts (parametric and on meshes).
//! * [`draw`] — pictures: a grasp in orthographic views (SVG) and as a 3-D scene (PLY), heat
//!   maps (ZQ Fig. 4), line plots; the SVG writing the fixture pictures share.
//! * [`schema`] — the JSON documents the CLI reads, one schema: `serde` input types and their
//!   conversion into validated objects.
//! * [`solve`] — the only module that talks to the conic solver (clarabel).
//! * [`error`] — the one error type, [`GraspqError`].
//! * [`limits`] — the largest requests accepted (checked before allocating).
//! * [`alloc`] — fallible allocation of caller-sized buffers (`AllocationFailed`, never an abort).
//! * [`control`] — cancellation and progress of long calls ([`control::Control`]).
//!
//! Planar and spatial problems are distinct types (`Planar*` / `Spatial*`), never a runtime flag.
pub mod alloc;
pub mod control;
pub mod convex;
pub mod distance;
#[cfg(feature = "draw")]
pub mod draw;
pub mod error;
pub mod fixture;
pub mod geometry;
#[cfg(feature = "mesh")]
pub mod grasp_search;
pub mod limits;
pub mod load;
pub mod mesh;
pub(crate) mod par;
pub mod rows;
#[cfg(feature = "serde")]
pub mod schema;
pub mod solve;
pub mod stiffness;
pub mod wrench;
pub mod wrench_set;

pub use error::{GraspqError, Result};
