//! The parametric-surface interface shared by the analytic primitives: contact frames
//! `(r, n, o, t)` from surface parameters as in ZQ Example 2, with their parameter gradients.
use super::{Cuboid, Cylinder, Ellipsoid, Sphere};
use crate::mesh::frame::{ContactFrame, FrameGradient};
use crate::mesh::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Rotation3, Vector3};

/// An object surface parametrised by a few real parameters.
pub trait Surface {
    /// How many parameters a contact position takes.
    fn param_count(&self) -> usize;
    /// The natural parameter bounds `(lo, hi)` per parameter.
    fn param_bounds(&self) -> Vec<(f64, f64)>;
    /// The contact frame at `params` and its derivatives with respect to each parameter.
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)>;
    /// The contact frame at `params`.
    fn contact(&self, params: &[f64]) -> Result<ContactFrame> {
        self.contact_gradient(params).map(|(f, _)| f)
    }
    /// A closed triangle mesh of the solid, with about `resolution` segments around
    /// (`resolution` beyond [`crate::limits::MAX_RESOLUTION`] is `ResourceLimit`).
    fn to_mesh(&self, resolution: usize) -> Result<Mesh>;
}

/// Checks the parameter count and finiteness.
pub(crate) fn check_params(params: &[f64], count: usize) -> Result<()> {
    if params.len() != count {
        return Err(GraspqError::Shape {
            item: "params".into(),
            expected: format!("({count},)"),
            got: format!("({},)", params.len()),
        });
    }
    for (i, p) in params.iter().enumerate() {
        if !p.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "params".into(),
                index: i,
                value: *p,
            });
        }
    }
    Ok(())
}

/// Checks that a size parameter is finite and positive.
pub(crate) fn check_positive(item: &str, values: &[f64]) -> Result<()> {
    for (i, v) in values.iter().enumerate() {
        if !v.is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.into(),
                index: i,
                value: *v,
            });
        }
        if *v <= 0.0 {
            return Err(GraspqError::OutOfRange {
                item: item.into(),
                index: i,
                requirement: "> 0".into(),
                value: *v,
            });
        }
    }
    Ok(())
}

/// Checks that a point is finite (`NonFinite` names `item` and the coordinate): a primitive's
/// centre, or a point to project onto a surface.
pub(crate) fn check_point(item: &str, p: &Point3<f64>) -> Result<()> {
    for k in 0..3 {
        if !p[k].is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.into(),
                index: k,
                value: p[k],
            });
        }
    }
    Ok(())
}

/// Derivative of `m/‖m‖` in the direction `dm`.
pub(crate) fn d_normalized(m: &Vector3<f64>, dm: &Vector3<f64>) -> Vector3<f64> {
    let norm = m.norm();
    let v = m / norm;
    (dm - v * v.dot(dm)) / norm
}

/// Maps a local frame and gradient by the pose `(center, rotation)`.
pub(crate) fn place(
    center: &Point3<f64>,
    rot: &Rotation3<f64>,
    f: ContactFrame,
    g: FrameGradient,
) -> (ContactFrame, FrameGradient) {
    let frame = ContactFrame {
        r: center + rot * f.r.coords,
        n: rot * f.n,
        o: rot * f.o,
        t: rot * f.t,
    };
    let m = |v: Vec<Vector3<f64>>| v.into_iter().map(|x| rot * x).collect();
    let grad = FrameGradient {
        dr: m(g.dr),
        dn: m(g.dn),
        d_o: m(g.d_o),
        dt: m(g.dt),
    };
    (frame, grad)
}

/// One of the analytic primitives.
#[derive(Debug, Clone, PartialEq)]
pub enum Primitive {
    /// A sphere.
    Sphere(Sphere),
    /// An axis-scaled sphere.
    Ellipsoid(Ellipsoid),
    /// The lateral surface of an (elliptic) cylinder.
    Cylinder(Cylinder),
    /// A rectangular box.
    Cuboid(Cuboid),
}

impl Surface for Primitive {
    fn param_count(&self) -> usize {
        match self {
            Primitive::Sphere(s) => s.param_count(),
            Primitive::Ellipsoid(s) => s.param_count(),
            Primitive::Cylinder(s) => s.param_count(),
            Primitive::Cuboid(s) => s.param_count(),
        }
    }
    fn param_bounds(&self) -> Vec<(f64, f64)> {
        match self {
            Primitive::Sphere(s) => s.param_bounds(),
            Primitive::Ellipsoid(s) => s.param_bounds(),
            Primitive::Cylinder(s) => s.param_bounds(),
            Primitive::Cuboid(s) => s.param_bounds(),
        }
    }
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)> {
        match self {
            Primitive::Sphere(s) => s.contact_gradient(params),
            Primitive::Ellipsoid(s) => s.contact_gradient(params),
            Primitive::Cylinder(s) => s.contact_gradient(params),
            Primitive::Cuboid(s) => s.contact_gradient(params),
        }
    }
    fn to_mesh(&self, resolution: usize) -> Result<Mesh> {
        match self {
            Primitive::Sphere(s) => s.to_mesh(resolution),
            Primitive::Ellipsoid(s) => s.to_mesh(resolution),
            Primitive::Cylinder(s) => s.to_mesh(resolution),
            Primitive::Cuboid(s) => s.to_mesh(resolution),
        }
    }
}

/// Bytes per face of a primitive's own arrays while its mesh is built (its `[usize; 3]` faces,
/// and its vertices and their placed copy at about one vertex per two faces), added to the
/// mesh's probe ([`crate::mesh::triangle_mesh::probe_mesh`]).
pub(crate) const GENERATOR_BYTES_PER_FACE: usize = 48;

impl Primitive {
    /// The smallest `resolution` [`Surface::to_mesh`] accepts: 1 for a box (one square per
    /// face), 3 for the round solids (three segments around).
    pub fn min_resolution(&self) -> usize {
        match self {
            Primitive::Cuboid(_) => 1,
            _ => 3,
        }
    }
}

/// `resolution` of [`Surface::to_mesh`]: at least `min` (3 segments around for the round
/// solids, 1 per edge for the box; smaller values are refused, not clamped) and within
/// [`crate::limits::MAX_RESOLUTION`].
pub(crate) fn check_resolution(resolution: usize, min: usize) -> Result<()> {
    if resolution < min {
        return Err(GraspqError::OutOfRange {
            item: "resolution".into(),
            index: 0,
            requirement: format!(">= {min}"),
            value: resolution as f64,
        });
    }
    let max = crate::limits::MAX_RESOLUTION;
    crate::limits::check("resolution", resolution as u128, max as u128, || {
        let t = 2 * resolution as u128 * resolution as u128;
        format!("the mesh would have about {t} triangles")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_resolution_below_the_minimum_is_refused_not_clamped() {
        let sphere = Primitive::Sphere(Sphere::new(Point3::origin(), 1.0).unwrap());
        for r in 0..3 {
            let e = sphere.to_mesh(r).unwrap_err();
            assert_eq!(
                e.to_string(),
                format!("resolution[0] must be >= 3 (got {r})")
            );
        }
        assert!(sphere.to_mesh(3).is_ok());
        let cuboid =
            Primitive::Cuboid(Cuboid::new(Point3::origin(), Vector3::new(1.0, 1.0, 1.0)).unwrap());
        assert_eq!(
            cuboid.to_mesh(0).unwrap_err().to_string(),
            "resolution[0] must be >= 1 (got 0)"
        );
        assert_eq!(cuboid.to_mesh(1).unwrap().faces().len(), 12);
        assert_eq!((sphere.min_resolution(), cuboid.min_resolution()), (3, 1));
    }
}
