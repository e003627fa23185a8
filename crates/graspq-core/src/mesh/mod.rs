//! Objects to grasp: triangle meshes (through parry — the only module that imports it) and
//! analytic primitives, with contact sampling, projection, ray casting and antipodal pairs.
//!
//! * [`Mesh`] — a closed, oriented triangle mesh from OBJ/STL files or vertex/face arrays, its
//!   centre of mass, convex hull vertices (for `ρ_max`, LBR eq. 9), max radius and bounding
//!   sphere.
//! * [`primitive`] — [`Sphere`], [`Ellipsoid`], [`Cylinder`], [`Cuboid`] with contact frames
//!   from surface parameters (ZQ Example 2) and their gradients.
//! * [`ContactFrame`] — `(r, n, o, t)` of ZQ section 2.1, `n` the unit inward normal.
//!
//! # Examples
//!
//! ZQ Example 1's 80 × 30 × 30 cuboid as a mesh: mass properties, seeded area-weighted
//! sampling with inward normals, projection, a ray cast and antipodal pairs:
//!
//! ```
//! use graspq_core::mesh::{Cuboid, Mesh, Surface};
//! use nalgebra::{Point3, Vector3};
//!
//! let mesh: Mesh = Cuboid::new(Point3::origin(), Vector3::new(40.0, 15.0, 15.0))?.to_mesh(2)?;
//! assert!((mesh.volume() - 72_000.0).abs() < 1e-6 && (mesh.area() - 11_400.0).abs() < 1e-6);
//! assert!(mesh.center_of_mass().coords.norm() < 1e-9);
//!
//! let samples = mesh.sample_contacts(100, 1)?; // the same points for the same seed, everywhere
//! assert!(samples.iter().all(|s| s.normal.dot(&s.point.coords) < 0.0)); // inward normals
//!
//! let p = mesh.project(&Point3::new(100.0, 1.0, 4.5))?; // the closest surface point
//! assert!((p.point - Point3::new(40.0, 1.0, 4.5)).norm() < 1e-9 && p.normal.x == -1.0);
//!
//! let hit = mesh.cast_ray(&Point3::new(0.0, 0.0, 200.0), &-Vector3::z())?.expect("a hit");
//! assert!((hit.point.z - 15.0).abs() < 1e-9); // the top face, normal −z
//!
//! let pairs = mesh.sample_antipodal(10, 0.5, 3)?; // the grasp axis inside both friction cones
//! assert!(pairs.iter().all(|pair| pair.a.normal.dot(&pair.b.normal) < 0.0));
//! # Ok::<(), graspq_core::GraspqError>(())
//! ```
#[cfg(feature = "mesh")]
mod antipodal;
#[cfg(feature = "mesh")]
mod bounding_sphere;
mod frame;
#[cfg(feature = "mesh")]
mod hull;
#[cfg(feature = "mesh")]
mod load;
#[cfg(feature = "mesh")]
mod mass;
#[cfg(feature = "mesh")]
pub mod primitive;
#[cfg(feature = "mesh")]
pub(crate) mod project;
mod projection;
#[cfg(feature = "mesh")]
mod raycast;
mod rng;
#[cfg(feature = "mesh")]
mod sample;
#[cfg(feature = "mesh")]
mod triangle_mesh;
#[cfg(feature = "mesh")]
mod validate;

#[cfg(feature = "mesh")]
pub use antipodal::{ANTIPODAL_ATTEMPTS_PER_PAIR, AntipodalPair};
#[cfg(feature = "mesh")]
pub use bounding_sphere::{Sphere3, bounding_sphere};
pub use frame::{ContactFrame, FrameGradient, tangent_basis};
#[cfg(feature = "mesh")]
pub use hull::hull_vertices;
#[cfg(feature = "mesh")]
pub use mass::MassProperties;
#[cfg(feature = "mesh")]
pub use primitive::{Cuboid, Cylinder, Ellipsoid, Primitive, Sphere, Surface};
pub use projection::Projection;
pub use rng::SeededRng;
#[cfg(feature = "mesh")]
pub use sample::SurfacePoint;
#[cfg(feature = "mesh")]
pub use triangle_mesh::Mesh;
#[cfg(feature = "mesh")]
pub use validate::AREA_TOL;
