//! Ellipsoid `r = c + R (a cos α cos β, b cos α sin β, c sin α)` (ZQ Example 2, surface `S3`)
//! with its inward normal, tangents `o = ∂r/∂α / ‖∂r/∂α‖`, `t = n × o`, and their gradients.
use super::surface::{
    GENERATOR_BYTES_PER_FACE, Surface, check_params, check_point, check_positive, d_normalized,
    place,
};
use crate::Result;
use crate::mesh::frame::{ContactFrame, FrameGradient};
use crate::mesh::triangle_mesh::Mesh;
use nalgebra::{Point3, Rotation3, Vector3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// An ellipsoid with semi-axes `(a, b, c)` along its local axes, placed by `center` and
/// `rotation`. Parameters `(α, β)`: latitude `α ∈ [−π/2, π/2]` and longitude `β`.
#[derive(Debug, Clone, PartialEq)]
pub struct Ellipsoid {
    /// Centre.
    pub center: Point3<f64>,
    /// Semi-axes along the local x, y, z axes.
    pub semi_axes: Vector3<f64>,
    /// Orientation of the local axes.
    pub rotation: Rotation3<f64>,
}

impl Ellipsoid {
    /// An axis-aligned ellipsoid. Errors if a semi-axis is not finite and positive.
    pub fn new(center: Point3<f64>, semi_axes: Vector3<f64>) -> Result<Self> {
        check_point("center", &center)?;
        check_positive("semi_axes", semi_axes.as_slice())?;
        Ok(Ellipsoid {
            center,
            semi_axes,
            rotation: Rotation3::identity(),
        })
    }

    /// The same ellipsoid with its local axes rotated by `rotation`.
    pub fn rotated(mut self, rotation: Rotation3<f64>) -> Self {
        self.rotation = rotation;
        self
    }

    /// The local (unplaced) frame and gradient.
    pub(crate) fn local(&self, alpha: f64, beta: f64) -> (ContactFrame, FrameGradient) {
        let (a, b, c) = (self.semi_axes.x, self.semi_axes.y, self.semi_axes.z);
        let (sa, ca) = alpha.sin_cos();
        let (sb, cb) = beta.sin_cos();
        let r = Point3::new(a * ca * cb, b * ca * sb, c * sa);
        // Outward implicit gradient and its derivatives.
        let m = Vector3::new(ca * cb / a, ca * sb / b, sa / c);
        let m_a = Vector3::new(-sa * cb / a, -sa * sb / b, ca / c);
        let m_b = Vector3::new(-ca * sb / a, ca * cb / b, 0.0);
        let n = -m.normalize();
        let dn = [-d_normalized(&m, &m_a), -d_normalized(&m, &m_b)];
        // First tangent along the meridian.
        let e = Vector3::new(-a * sa * cb, -b * sa * sb, c * ca);
        let e_a = Vector3::new(-a * ca * cb, -b * ca * sb, -c * sa);
        let e_b = Vector3::new(a * sa * sb, -b * sa * cb, 0.0);
        let o = e.normalize();
        let d_o = [d_normalized(&e, &e_a), d_normalized(&e, &e_b)];
        let t = n.cross(&o);
        let dt = [
            dn[0].cross(&o) + n.cross(&d_o[0]),
            dn[1].cross(&o) + n.cross(&d_o[1]),
        ];
        let dr = [e, Vector3::new(-a * ca * sb, b * ca * cb, 0.0)];
        (
            ContactFrame { r, n, o, t },
            FrameGradient {
                dr: dr.to_vec(),
                dn: dn.to_vec(),
                d_o: d_o.to_vec(),
                dt: dt.to_vec(),
            },
        )
    }
}

impl Surface for Ellipsoid {
    fn param_count(&self) -> usize {
        2
    }
    fn param_bounds(&self) -> Vec<(f64, f64)> {
        vec![(-FRAC_PI_2, FRAC_PI_2), (0.0, TAU)]
    }
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)> {
        check_params(params, 2)?;
        let (f, g) = self.local(params[0], params[1]);
        Ok(place(&self.center, &self.rotation, f, g))
    }
    fn to_mesh(&self, resolution: usize) -> Result<Mesh> {
        super::surface::check_resolution(resolution, 3)?;
        let map = |p: Vector3<f64>| self.center + self.rotation * p.component_mul(&self.semi_axes);
        let (v, f) = uv_sphere(resolution)?;
        Mesh::new(v.into_iter().map(map).collect(), f)
    }
}

/// Vertices and triangles of a generated surface.
pub(crate) type Soup = (Vec<Vector3<f64>>, Vec<[usize; 3]>);

/// A unit UV sphere: `nlat = max(resolution, 3)` latitude bands, `2·nlat` longitudes, outward
/// oriented; vertices as vectors. The mesh's memory is probed first
/// ([`crate::mesh::triangle_mesh::probe_mesh`]).
pub(crate) fn uv_sphere(resolution: usize) -> Result<Soup> {
    let nlat = resolution.max(3);
    let nlon = 2 * nlat;
    let (faces, vertices) = (2 * nlon * (nlat - 1), 2 + nlon * (nlat - 1));
    crate::mesh::triangle_mesh::probe_mesh(faces, vertices, GENERATOR_BYTES_PER_FACE)?;
    let mut v = crate::alloc::with_capacity("vertices", vertices)?;
    v.push(Vector3::new(0.0, 0.0, -1.0));
    for i in 1..nlat {
        let alpha = -FRAC_PI_2 + PI * i as f64 / nlat as f64;
        for j in 0..nlon {
            let beta = TAU * j as f64 / nlon as f64;
            v.push(Vector3::new(
                alpha.cos() * beta.cos(),
                alpha.cos() * beta.sin(),
                alpha.sin(),
            ));
        }
    }
    v.push(Vector3::new(0.0, 0.0, 1.0));
    let top = v.len() - 1;
    let ring = |i: usize, j: usize| 1 + (i - 1) * nlon + j % nlon;
    let mut f = crate::alloc::with_capacity("faces", faces)?;
    for j in 0..nlon {
        f.push([0, ring(1, j + 1), ring(1, j)]);
        f.push([top, ring(nlat - 1, j), ring(nlat - 1, j + 1)]);
    }
    for i in 1..nlat - 1 {
        for j in 0..nlon {
            f.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
            f.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
        }
    }
    Ok((v, f))
}
