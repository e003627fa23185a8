//! Rectangular box: six planar faces, each parametrised by in-face coordinates `(u, v)`.
//! Parameters `(face, u, v)`: `face ∈ {0..5}` for `+x, −x, +y, −y, +z, −z`; on the face of axis
//! `k` the position is `s·h_k e_k + u e_{k+1} + v e_{k+2}` (axes cyclic), `|u| ≤ h_{k+1}`,
//! `|v| ≤ h_{k+2}`; `o = e_{k+1}`, `t = n × o`, and `∂n/∂u = ∂n/∂v = 0`.
use super::surface::{Surface, check_params, check_point, check_positive, place};
use crate::mesh::frame::{ContactFrame, FrameGradient};
use crate::mesh::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Rotation3, Vector3};

/// A box with half-extents `half_extents` along its local axes, placed by `center`, `rotation`.
#[derive(Debug, Clone, PartialEq)]
pub struct Cuboid {
    /// Centre.
    pub center: Point3<f64>,
    /// Half-extents along the local x, y, z axes.
    pub half_extents: Vector3<f64>,
    /// Orientation of the local axes.
    pub rotation: Rotation3<f64>,
}

impl Cuboid {
    /// An axis-aligned box. Errors if a half-extent is not finite and positive.
    pub fn new(center: Point3<f64>, half_extents: Vector3<f64>) -> Result<Self> {
        check_point("center", &center)?;
        check_positive("half_extents", half_extents.as_slice())?;
        Ok(Cuboid {
            center,
            half_extents,
            rotation: Rotation3::identity(),
        })
    }

    /// The same box rotated by `rotation`.
    pub fn rotated(mut self, rotation: Rotation3<f64>) -> Self {
        self.rotation = rotation;
        self
    }

    /// Axis `k` and sign `s` of face `face`.
    fn face_axis(face: usize) -> (usize, f64) {
        (face / 2, if face % 2 == 0 { 1.0 } else { -1.0 })
    }
}

impl Surface for Cuboid {
    fn param_count(&self) -> usize {
        3
    }
    fn param_bounds(&self) -> Vec<(f64, f64)> {
        let h = self.half_extents;
        vec![(0.0, 5.0), (-h.max(), h.max()), (-h.max(), h.max())]
    }
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)> {
        check_params(params, 3)?;
        let fr = params[0];
        if fr.fract() != 0.0 || !(0.0..=5.0).contains(&fr) {
            return Err(GraspqError::OutOfRange {
                item: "params".into(),
                index: 0,
                requirement: "a face index in {0, 1, 2, 3, 4, 5}".into(),
                value: fr,
            });
        }
        let (k, s) = Cuboid::face_axis(fr as usize);
        let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
        let h = self.half_extents;
        for (i, (val, lim)) in [(params[1], h[k1]), (params[2], h[k2])]
            .into_iter()
            .enumerate()
        {
            if val.abs() > lim * (1.0 + 1e-12) {
                return Err(GraspqError::OutOfRange {
                    item: "params".into(),
                    index: i + 1,
                    requirement: format!("within ±{lim} (the face's half-extent)"),
                    value: val,
                });
            }
        }
        let e = |i: usize| Vector3::ith(i, 1.0);
        let r = Point3::from(e(k) * (s * h[k]) + e(k1) * params[1] + e(k2) * params[2]);
        let n = -e(k) * s;
        let o = e(k1);
        let t = n.cross(&o);
        let z = Vector3::zeros();
        let frame = ContactFrame { r, n, o, t };
        let grad = FrameGradient {
            dr: vec![z, e(k1), e(k2)],
            dn: vec![z; 3],
            d_o: vec![z; 3],
            dt: vec![z; 3],
        };
        Ok(place(&self.center, &self.rotation, frame, grad))
    }
    fn to_mesh(&self, resolution: usize) -> Result<Mesh> {
        super::surface::check_resolution(resolution, 1)?;
        // Each face is a (res × res) grid; shared edge vertices are welded by Mesh::new.
        let res = resolution.max(1);
        let h = self.half_extents;
        let (faces, vertices) = (12 * res * res, 6 * (res + 1) * (res + 1));
        crate::mesh::triangle_mesh::probe_mesh(
            faces,
            vertices,
            super::surface::GENERATOR_BYTES_PER_FACE,
        )?;
        let mut v = crate::alloc::with_capacity("vertices", vertices)?;
        let mut f = crate::alloc::with_capacity("faces", faces)?;
        for face in 0..6 {
            let (k, s) = Cuboid::face_axis(face);
            let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
            let base = v.len();
            for i in 0..=res {
                for j in 0..=res {
                    // h·(2i − res)/res is exactly ±h at the ends, so the edges of adjacent
                    // faces weld bit for bit (−h + 2h·i/res rounds at i = res for some res)
                    let u = h[k1] * (((2 * i) as f64 - res as f64) / res as f64);
                    let w = h[k2] * (((2 * j) as f64 - res as f64) / res as f64);
                    let mut p = Vector3::zeros();
                    p[k] = s * h[k];
                    p[k1] = u;
                    p[k2] = w;
                    v.push(self.center + self.rotation * p);
                }
            }
            let id = |i: usize, j: usize| base + i * (res + 1) + j;
            for i in 0..res {
                for j in 0..res {
                    // e_k1 × e_k2 = e_k: counter-clockwise seen from +e_k; flip for s < 0.
                    let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
                    if s > 0.0 {
                        f.push([a, b, c]);
                        f.push([a, c, d]);
                    } else {
                        f.push([a, c, b]);
                        f.push([a, d, c]);
                    }
                }
            }
        }
        Mesh::new(v, f)
    }
}
