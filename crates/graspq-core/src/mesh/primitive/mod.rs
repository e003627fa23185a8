//! Analytic primitives — sphere, ellipsoid, cylinder, box — with contact frames `(r, n, o, t)`
//! from surface parameters and their parameter gradients (ZQ Example 2).
mod cuboid;
mod cylinder;
mod ellipsoid;
mod project;
mod sphere;
mod surface;

pub use cuboid::Cuboid;
pub use cylinder::Cylinder;
pub use ellipsoid::Ellipsoid;
pub use sphere::Sphere;
pub(crate) use surface::check_point;
pub use surface::{Primitive, Surface};
