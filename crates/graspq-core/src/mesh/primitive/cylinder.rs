//! Elliptic cylinder in ZQ's convention (Example 2, surface `S4`):
//! `r = c + R (a cos β, α, b sin β)` — the axis is the local `y`, `α` the axial coordinate and
//! `β` the angle; `o` is the axis direction and `t = n × o`.
use super::surface::{Surface, check_params, check_point, check_positive, d_normalized, place};
use crate::mesh::frame::{ContactFrame, FrameGradient};
use crate::mesh::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Rotation3, Vector2, Vector3};
use std::f64::consts::TAU;

/// The lateral surface of a cylinder with elliptic cross-section (semi-axes `a` along local x,
/// `b` along local z) between `y_range.0 ≤ y ≤ y_range.1`; the solid is closed by flat caps.
#[derive(Debug, Clone, PartialEq)]
pub struct Cylinder {
    /// Origin of the local frame (on the axis, at `y = 0`).
    pub center: Point3<f64>,
    /// Cross-section semi-axes `(a, b)` along local x and z; equal for a circular cylinder.
    pub radii: Vector2<f64>,
    /// Axial extent `(y_min, y_max)` in the local frame.
    pub y_range: (f64, f64),
    /// Orientation of the local axes.
    pub rotation: Rotation3<f64>,
}

impl Cylinder {
    /// A cylinder along the local `y` axis. Errors unless radii are finite and positive and
    /// `y_min < y_max`.
    pub fn new(center: Point3<f64>, radii: Vector2<f64>, y_range: (f64, f64)) -> Result<Self> {
        check_point("center", &center)?;
        check_positive("radii", radii.as_slice())?;
        for (i, y) in [y_range.0, y_range.1].into_iter().enumerate() {
            if !y.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: "y_range".into(),
                    index: i,
                    value: y,
                });
            }
        }
        if y_range.1 <= y_range.0 {
            return Err(GraspqError::OutOfRange {
                item: "y_range".into(),
                index: 1,
                requirement: format!("> y_range[0] = {}", y_range.0),
                value: y_range.1,
            });
        }
        Ok(Cylinder {
            center,
            radii,
            y_range,
            rotation: Rotation3::identity(),
        })
    }

    /// The same cylinder with its local axes rotated by `rotation`.
    pub fn rotated(mut self, rotation: Rotation3<f64>) -> Self {
        self.rotation = rotation;
        self
    }
}

impl Surface for Cylinder {
    fn param_count(&self) -> usize {
        2
    }
    fn param_bounds(&self) -> Vec<(f64, f64)> {
        vec![self.y_range, (0.0, TAU)]
    }
    fn contact_gradient(&self, params: &[f64]) -> Result<(ContactFrame, FrameGradient)> {
        check_params(params, 2)?;
        let (alpha, beta) = (params[0], params[1]);
        let (a, b) = (self.radii.x, self.radii.y);
        let (sb, cb) = beta.sin_cos();
        let r = Point3::new(a * cb, alpha, b * sb);
        let m = Vector3::new(cb / a, 0.0, sb / b);
        let m_b = Vector3::new(-sb / a, 0.0, cb / b);
        let n = -m.normalize();
        let dn = [Vector3::zeros(), -d_normalized(&m, &m_b)];
        let o = Vector3::y();
        let t = n.cross(&o);
        let dt = [Vector3::zeros(), dn[1].cross(&o)];
        let frame = ContactFrame { r, n, o, t };
        let grad = FrameGradient {
            dr: vec![Vector3::y(), Vector3::new(-a * sb, 0.0, b * cb)],
            dn: dn.to_vec(),
            d_o: vec![Vector3::zeros(); 2],
            dt: dt.to_vec(),
        };
        Ok(place(&self.center, &self.rotation, frame, grad))
    }
    fn to_mesh(&self, resolution: usize) -> Result<Mesh> {
        super::surface::check_resolution(resolution, 3)?;
        let nb = (2 * resolution).max(6);
        let (a, b) = (self.radii.x, self.radii.y);
        let (y0, y1) = self.y_range;
        let nrings = ((y1 - y0) / (TAU * a.max(b) / nb as f64))
            .ceil()
            .clamp(1.0, 4096.0) as usize;
        let (faces, vertices) = (2 * nrings * nb + 2 * nb, (nrings + 1) * nb + 2);
        crate::mesh::triangle_mesh::probe_mesh(
            faces,
            vertices,
            super::surface::GENERATOR_BYTES_PER_FACE,
        )?;
        let mut v = crate::alloc::with_capacity("vertices", vertices)?;
        for i in 0..=nrings {
            let y = y0 + (y1 - y0) * i as f64 / nrings as f64;
            for j in 0..nb {
                let beta = TAU * j as f64 / nb as f64;
                v.push(Vector3::new(a * beta.cos(), y, b * beta.sin()));
            }
        }
        let c0 = v.len();
        v.push(Vector3::new(0.0, y0, 0.0));
        let c1 = v.len();
        v.push(Vector3::new(0.0, y1, 0.0));
        let idx = |i: usize, j: usize| i * nb + j % nb;
        let mut f = crate::alloc::with_capacity("faces", faces)?;
        for i in 0..nrings {
            for j in 0..nb {
                f.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                f.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
            }
        }
        for j in 0..nb {
            f.push([c0, idx(0, j), idx(0, j + 1)]);
            f.push([c1, idx(nrings, j + 1), idx(nrings, j)]);
        }
        Mesh::new(
            v.into_iter()
                .map(|p| self.center + self.rotation * p)
                .collect(),
            f,
        )
    }
}
