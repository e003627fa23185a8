//! What robust quality re-projects perturbed contacts with: the closest surface point and its
//! inward normal. Meshes and the analytic primitives implement it (with the `mesh` feature);
//! it needs nothing of parry.
use crate::error::Result;
use nalgebra::{Point3, Vector3};

/// An object surface that any point can be projected onto: the closest surface point with the
/// unit inward normal there. A `Mesh` (the closest point of its triangles) and the analytic
/// primitives (exactly, `Primitive`) are both; the robust quality re-projects
/// perturbed contacts with it (`wrench::robust_quality`).
pub trait Projection: Sync {
    /// The closest surface point to `p` and the unit inward normal there (`NonFinite` for a
    /// point that is not finite).
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)>;
}
