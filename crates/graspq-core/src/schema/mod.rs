//! The JSON documents graspq reads, one schema for every command: `serde` input types and their
//! conversion into the core's validated objects. The CLI parses a file into one of these
//! documents and calls its conversion; every check and every error is the core's.
//!
//! # Contacts
//!
//! Every document that lists contacts lists them as objects of one shape ([`ContactIn`]):
//!
//! ```json
//! { "point": [x, y, z], "normal": [nx, ny, nz],
//!   "model": "pcwf", "mu": 0.5, "mu_s": 0.0, "tangent": [tx, ty, tz],
//!   "kn": 1.0, "kt": 1.0 }
//! ```
//!
//! | field | meaning |
//! |---|---|
//! | `point` (or `p`) | contact position: 2 numbers (planar) or 3 (spatial) |
//! | `normal` (or `n`) | unit inward normal, as many numbers as `point` (normalised within 1e-6 of unit length, rejected beyond) |
//! | `model` | `"fpc"`, `"pcwf"`, `"sfcl"` or `"sfce"` (ZQ eqs. 1–4; planar: `"fpc"`, `"pcwf"`); any ASCII case |
//! | `mu` | friction coefficient `μ ≥ 0`, needed by every model but `"fpc"` |
//! | `mu_s` | torsional friction `μ_s ≥ 0`, a length, needed by `"sfcl"` and `"sfce"` |
//! | `tangent` | first unit tangent, orthogonal to the normal (spatial; default: built from the normal; only linearised cones depend on it) |
//! | `kn`, `kt` | linear normal and tangential spring stiffnesses (LBR Example 1) |
//!
//! A field a contact leaves out takes the document's top-level field of the same name
//! (`model`, `mu`, `mu_s`, `kn`, `kt`; `contact` is read as `model`), then the command's
//! default below. A value a contact's model needs and nothing supplies is an error naming the
//! contact (`cannot parse contacts[1]: mu is missing: a "pcwf" contact needs it`), never a
//! silent zero. A command ignores the fields it does not use; a field the schema does not
//! know is an error.
//!
//! | command | reads | `model` | `mu` | `mu_s` | `kn` | `kt` |
//! |---|---|---|---|---|---|---|
//! | `graspq eval` | friction law | `"pcwf"` | required | required (soft fingers) | — | — |
//! | `graspq mesh score` | friction law, springs | `"pcwf"` | `0.5` | `0` | `1` | `1` (at frictional contacts only) |
//! | `graspq stiffness` | springs | — | — | — | required | `0` |
//!
//! # Documents
//!
//! * [`GraspDoc`] (`graspq eval`): `{"contacts": [...], "torque_origin": [..], "length_scale":
//!   L, "criteria": ["w1", "wm"], "cone_edges": N}` — only `contacts` is required; with
//!   `torque_origin` or `length_scale` the classic `G_i` (ZQ eqs. 5–7) replace the invariant
//!   ones (eqs. 28–32); `cone_edges` adds linearised cones (eq. 48) to the exact ones.
//! * [`ScoreDoc`] (`graspq mesh score`): `{"contacts": [...]}` for one grasp or `{"grasps":
//!   [[...], ...]}` for many, exactly one of the two; the grasps are spatial. `kn` and `kt`
//!   are one pair for the whole document (give them at the top level).
//! * [`StiffnessDoc`] (`graspq stiffness`): `{"name": "...", "stiffness": [[...], ...] |
//!   "contacts": [...], "vertices": [[x, y(, z)], ...]}` — exactly one of `stiffness` (a 3×3
//!   planar or 6×6 spatial `K`, row by row) and `contacts`; `vertices` are the object's (hull)
//!   vertices in the frame of `K`.
//! * [`FixtureDoc`] (`graspq fixture`): `{"vertices": [[x, y], ...], "fingers": 3, "k": 1.0 |
//!   [k per edge], "f_total": 1.0, "finger_radius": 0.0}` — only `vertices` is required (a
//!   simple polygon, either orientation).
//!
//! # Examples
//!
//! A [`GraspDoc`] as `graspq eval` reads it (the CLI parses the JSON with serde; here it is
//! built directly): the document's `mu` applies to every contact that gives none, a contact may
//! override it, and `grasp()` turns the document into a validated grasp:
//!
//! ```
//! use graspq_core::schema::{AnyGrasp, ContactIn, GraspDoc};
//! use graspq_core::wrench::{ContactModel, Criterion};
//!
//! let contact = |p: [f64; 3], n: [f64; 3]| ContactIn {
//!     point: p.to_vec(),
//!     normal: n.to_vec(),
//!     ..Default::default()
//! };
//! let mut contacts = vec![
//!     contact([40.0, 15.0, 0.0], [0.0, -1.0, 0.0]),
//!     contact([40.0, -15.0, 0.0], [0.0, 1.0, 0.0]),
//!     contact([-40.0, 0.0, 15.0], [0.0, 0.0, -1.0]),
//!     contact([-40.0, 0.0, -15.0], [0.0, 0.0, 1.0]),
//! ];
//! contacts[3].mu = Some(0.2); // the contact's own field wins over the document's
//! let doc = GraspDoc { contacts, mu: Some(0.2), ..Default::default() };
//! let AnyGrasp::Spatial(grasp) = doc.grasp()? else { panic!("3-D points: a spatial grasp") };
//! assert!(grasp.contacts().iter().all(|c| c.model == ContactModel::Pcwf { mu: 0.2 }));
//! assert_eq!(format!("{:.4}", grasp.distance(Criterion::W1).d), "-2.8854"); // ZQ Example 1
//!
//! // Without any `mu` the document is an error that names the contact.
//! let bare = GraspDoc { contacts: vec![contact([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0])], ..Default::default() };
//! let e = bare.grasp().unwrap_err().to_string();
//! assert!(e.contains("contacts[0]") && e.contains("mu is missing"), "{e}");
//! # Ok::<(), graspq_core::GraspqError>(())
//! ```
pub mod contact;
pub mod fixture;
pub mod grasp;
pub mod score;
pub mod stiffness;

pub use contact::{ContactDefaults, ContactIn};
pub use fixture::{FixtureDoc, FixtureStiffness};
pub use grasp::{AnyGrasp, GraspDoc};
pub use score::ScoreDoc;
pub use stiffness::{StiffnessDoc, StiffnessProblem};

#[cfg(test)]
mod tests;
