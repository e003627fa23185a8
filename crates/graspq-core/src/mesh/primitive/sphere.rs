//! Sphere `r = c + ρ (cos α cos β, cos α sin β, sin α)` (ZQ Example 2, surfaces `S1`, `S2`): the
//! ellipsoid with equal semi-axes.
use super::ellipsoid::{Ellipsoid, uv_sphere};
use super::surface::{Surface, check_params, check_point, check_positive, place};
use crate::Result;
use crate::mesh::frame::{ContactFrame, FrameGradient};
use crate::mesh::triangle_mesh::Mesh;
use nalgebra::{Point3, Rotation3, Vector3};
use std::f64::consts::{FRAC_PI_2, TAU};

/// A sphere; parameters `(α, β)`: latitude and longitude as in ZQ Example 2.
#[derive(Debug, Clone, PartialEq)]
pub struct Sphere {
    /// Centre.
    pub center: Point3<f64>,
    /// Radius.
    pub radius: f64,
}

impl Sphere {
    /// A sphere. Errors if the radius is not finite and positive.
    pub fn new(center: Point3<f64>, radius: f64) -> Result<Self> {
        check_point("center", &center)?;
        check_positive("radius", &[radius])?;
        Ok(Sphere { center, radius })
    }

    fn as_ellipsoid(&self) -> Ellipsoid {
        Ellipsoid {
            center: self.center,
            semi_axes: Vector3::repeat(self.radius),
            rotation: Rotation3::identity(),
        }
    }
}

impl Surface for Sphere {
    fn param_count(&self) -> usize {
        2
    }
    fn param_bounds(&self) -> Vec<(f64, f64)> {
        vec![(-FRAC_PI_2, FRAC_PI_2), (0.0, TAU)]
    }
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)> {
        check_params(params, 2)?;
        let (f, g) = self.as_ellipsoid().local(params[0], params[1]);
        Ok(place(&self.center, &Rotation3::identity(), f, g))
    }
    fn to_mesh(&self, resolution: usize) -> Result<Mesh> {
        super::surface::check_resolution(resolution, 3)?;
        let (v, f) = uv_sphere(resolution)?;
        Mesh::new(
            v.into_iter()
                .map(|p| self.center + p * self.radius)
                .collect(),
            f,
        )
    }
}
