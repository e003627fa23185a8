//! Stiffness models, principal stiffnesses (LBR Definition 1), `μ_eq` (eqs. 8–9) and `Q`
//! (Definition 2).
//!
//! LBR Example 1 (regular pentagon of edge `a = 1`, three fingers with `k_n = k_t = k = 1`, one at
//! the midpoint of `CD`, two on `AB`, `AE` at `λ = 1` from `A`, i.e. at `B` and `E`):
//!
//! ```
//! use graspq_core::stiffness::{planar_quality, planar_spring_stiffness, Limiting, PlanarStiffness};
//! use nalgebra::{Point2, Vector2};
//! let r = 0.5 / (std::f64::consts::PI / 5.0).sin(); // circumradius of the unit pentagon
//! let v: Vec<Point2<f64>> = (0..5) // A (top), B, C, D, E clockwise; CD is horizontal
//!     .map(|i| {
//!         let t = std::f64::consts::FRAC_PI_2 - 2.0 * std::f64::consts::PI / 5.0 * i as f64;
//!         Point2::new(r * t.cos(), r * t.sin())
//!     })
//!     .collect();
//! let mid_cd = Point2::from((v[2].coords + v[3].coords) / 2.0);
//! let fingers = [mid_cd, v[1], v[4]];
//! // Inward normals of the edges CD, AB and AE.
//! let inward = |p: &Point2<f64>, q: &Point2<f64>| Vector2::new(q.y - p.y, p.x - q.x).normalize();
//! let normals = [inward(&v[2], &v[3]), inward(&v[0], &v[1]), inward(&v[4], &v[0])];
//! let k = planar_spring_stiffness(&fingers, &normals, &[1.0], &[1.0]).unwrap();
//! let q = planar_quality(&PlanarStiffness::new(k).unwrap(), &v).unwrap();
//! assert_eq!(format!("{:.2}", q.q), "2.34"); // the paper's Q = 2.34k
//! assert_eq!(q.limiting, Limiting::Rotational);
//! assert_eq!(q.farthest_vertex, 0); // vertex A sets ρ_max
//! ```
pub mod deflection;
mod eigen;
pub mod hertz;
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
