//! Stiffness models, principal stiffnesses (LBR Definition 1), `μ_eq` (eqs. 8–9) and `Q`
//! (Definition 2).
//!
//! LBR Example 1 ([`lbr_example1`]: a regular pentagon of edge `a = 1`, three fingers with
//! `k_n = k_t = k = 1`, one at the midpoint of `CD`, two on `AB`, `AE` at `λ = 1` from `A`, i.e.
//! at `B` and `E`):
//!
//! ```
//! use graspq_core::stiffness::{
//!     Limiting, PlanarStiffness, lbr_example1_fingers, lbr_pentagon, planar_quality,
//!     planar_spring_stiffness,
//! };
//! let (fingers, normals) = lbr_example1_fingers(1.0, 1.0);
//! let k = planar_spring_stiffness(&fingers, &normals, &[1.0], &[1.0]).unwrap();
//! let q = planar_quality(&PlanarStiffness::new(k).unwrap(), &lbr_pentagon(1.0)).unwrap();
//! assert_eq!(format!("{:.2}", q.q), "2.34"); // the paper's Q = 2.34k
//! assert_eq!(q.limiting, Limiting::Rotational);
//! assert_eq!(q.farthest_vertex, 0); // vertex A sets ρ_max
//! ```
pub mod deflection;
mod eigen;
pub mod hertz;
pub mod lbr_example1;
pub mod lemma3;
pub mod matrix;
pub mod principal;
pub mod quality;
pub mod springs;
mod units;

pub use deflection::{
    PlanarDeflection, SpatialDeflection, planar_max_deflection, spatial_max_deflection,
};
pub use hertz::{HertzBody, HertzContact, hertz_contact, hertz_normal_stiffness};
pub use lbr_example1::{
    LBR_EXAMPLE1_PAPER_Q, LBR_EXAMPLE1_PAPER_Q_ACD, lbr_example1_fingers, lbr_example1_stiffness,
    lbr_example1_vertex_fingers, lbr_pentagon,
};
pub use lemma3::{ThreeFingerStiffness, three_finger_polygon_stiffness};
pub use matrix::{PlanarStiffness, SpatialStiffness};
pub use principal::{
    EnergySemiAxes, PlanarPrincipal, SpatialPrincipal, planar_principal, spatial_principal,
};
pub use quality::{Limiting, PlanarQuality, SpatialQuality, planar_quality, spatial_quality};
pub use springs::{
    planar_frictionless_stiffness, planar_spring_stiffness, spatial_frictionless_stiffness,
    spatial_spring_stiffness,
};
