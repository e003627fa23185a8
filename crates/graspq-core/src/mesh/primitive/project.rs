//! The closest surface point of an analytic primitive to any point, with the unit inward normal
//! there: what the robust quality re-projects perturbed contacts with
//! (`wrench::robust_quality`), exactly rather than on a tessellation.
//!
//! * Sphere: radial projection.
//! * Ellipsoid and the elliptic cross-section of a cylinder: the closest point of
//!   `Σ x_k²/e_k² = 1` to `y` is `x_k = e_k² y_k/(t + e_k²)`, with `t` the root of
//!   `F(t) = Σ (e_k y_k/(t + e_k²))² − 1` above `−min e_k²`, where `F` decreases (Eberly's
//!   method, solved by bisection to the last bit). The signs of `y` are folded into the first
//!   orthant; a zero coordinate is lifted to `1e−12` of the size (both sides are closest there).
//! * Cylinder (its lateral surface): the height clamped to `y_range`, the cross-section as above.
//! * Box: outside, the clamp onto the box; inside, the nearest face.
use super::surface::check_point;
use super::{Cuboid, Cylinder, Ellipsoid, Primitive, Sphere};
use crate::Result;
use crate::mesh::projection::Projection;
use nalgebra::{Point3, Vector3};

/// The closest point of the ellipse or ellipsoid `Σ x_k²/e_k² = 1` to `y` (module docs).
fn closest_on_quadric<const N: usize>(e: [f64; N], y: [f64; N]) -> [f64; N] {
    let size = e.iter().copied().fold(0.0, f64::max);
    let sign: [f64; N] = std::array::from_fn(|k| if y[k] < 0.0 { -1.0 } else { 1.0 });
    let z: [f64; N] = std::array::from_fn(|k| y[k].abs().max(1e-12 * size));
    let f = |t: f64| -> f64 {
        (0..N)
            .map(|k| (e[k] * z[k] / (t + e[k] * e[k])).powi(2))
            .sum::<f64>()
            - 1.0
    };
    let (kmin, emin) =
        e.iter().copied().enumerate().fold(
            (0, f64::INFINITY),
            |m, (k, v)| if v < m.1 { (k, v) } else { m },
        );
    // F(lo) ≥ 0 (its k_min term alone is 1), F(hi) ≤ 0 (every term at most (e_k z_k/√Σ)²)
    let mut lo = -emin * emin + emin * z[kmin];
    let mut hi = -emin * emin + (0..N).map(|k| (e[k] * z[k]).powi(2)).sum::<f64>().sqrt();
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let t = 0.5 * (lo + hi);
    std::array::from_fn(|k| sign[k] * e[k] * e[k] * z[k] / (t + e[k] * e[k]))
}

/// The inward unit normal of `Σ x_k²/e_k² = 1` at `x`.
fn quadric_inward<const N: usize>(e: [f64; N], x: [f64; N]) -> [f64; N] {
    let g: [f64; N] = std::array::from_fn(|k| -x[k] / (e[k] * e[k]));
    let n = g.iter().map(|v| v * v).sum::<f64>().sqrt();
    g.map(|v| v / n)
}

impl Projection for Sphere {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        check_point("points", p)?;
        let d = p - self.center;
        let dir = if d.norm() > 0.0 {
            d.normalize()
        } else {
            Vector3::z()
        };
        Ok((self.center + self.radius * dir, -dir))
    }
}

impl Projection for Ellipsoid {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        check_point("points", p)?;
        let q = self.rotation.inverse() * (p - self.center);
        let e: [f64; 3] = self.semi_axes.into();
        let x = closest_on_quadric(e, q.into());
        let n = quadric_inward(e, x);
        Ok((
            self.center + self.rotation * Vector3::from(x),
            self.rotation * Vector3::from(n),
        ))
    }
}

impl Projection for Cylinder {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        check_point("points", p)?;
        let q = self.rotation.inverse() * (p - self.center);
        let e = [self.radii.x, self.radii.y];
        let x = closest_on_quadric(e, [q.x, q.z]);
        let n = quadric_inward(e, x);
        let y = q.y.clamp(self.y_range.0, self.y_range.1);
        Ok((
            self.center + self.rotation * Vector3::new(x[0], y, x[1]),
            self.rotation * Vector3::new(n[0], 0.0, n[1]),
        ))
    }
}

impl Projection for Cuboid {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        check_point("points", p)?;
        let q = self.rotation.inverse() * (p - self.center);
        let h = self.half_extents;
        // the face: outside, the axis of largest excess; inside, the nearest face
        let excess: Vector3<f64> = Vector3::from_fn(|k, _| q[k].abs() - h[k]);
        let k = excess.imax();
        let mut x: Vector3<f64> = Vector3::from_fn(|j, _| q[j].clamp(-h[j], h[j]));
        let s = if q[k] < 0.0 { -1.0 } else { 1.0 };
        x[k] = s * h[k];
        let mut n = Vector3::zeros();
        n[k] = -s;
        Ok((self.center + self.rotation * x, self.rotation * n))
    }
}

impl Projection for Primitive {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        match self {
            Primitive::Sphere(s) => s.project_point(p),
            Primitive::Ellipsoid(s) => s.project_point(p),
            Primitive::Cylinder(s) => s.project_point(p),
            Primitive::Cuboid(s) => s.project_point(p),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector2};

    /// The projection is on the surface, it is the closest of many surface points, and a point
    /// on the surface projects to itself; the normal points inwards.
    #[test]
    fn projections_are_closest_surface_points() {
        let rot = Rotation3::from_euler_angles(0.3, -0.7, 1.1);
        let mut e =
            Ellipsoid::new(Point3::new(0.1, -0.2, 0.3), Vector3::new(2.0, 1.0, 0.5)).unwrap();
        e.rotation = rot;
        let mut c = Cylinder::new(
            Point3::new(0.0, 0.5, 0.0),
            Vector2::new(1.0, 0.4),
            (-1.0, 2.0),
        )
        .unwrap();
        c.rotation = rot;
        let mut b = Cuboid::new(Point3::new(1.0, 0.0, 0.0), Vector3::new(0.5, 1.0, 0.2)).unwrap();
        b.rotation = rot;
        let s = Sphere::new(Point3::new(0.0, 0.0, 1.0), 0.7).unwrap();
        let prims = [
            Primitive::Ellipsoid(e),
            Primitive::Cylinder(c),
            Primitive::Cuboid(b),
            Primitive::Sphere(s),
        ];
        let queries = [
            Point3::new(3.0, 1.0, -2.0),
            Point3::new(0.2, -0.1, 0.25),
            Point3::new(-0.4, 0.9, 0.0),
            Point3::new(0.0, 0.0, 0.0),
        ];
        use crate::mesh::Surface;
        for prim in &prims {
            // surface points: a fine grid of the parameters (the cylinder's lateral surface),
            // the vertices of a fine tessellation otherwise
            let surface: Vec<Point3<f64>> = match prim {
                Primitive::Cylinder(c) => (0..=200)
                    .flat_map(|i| (0..400).map(move |j| (i, j)))
                    .map(|(i, j)| {
                        let y = c.y_range.0 + (c.y_range.1 - c.y_range.0) * i as f64 / 200.0;
                        let beta = std::f64::consts::TAU * j as f64 / 400.0;
                        c.contact(&[y, beta]).unwrap().r
                    })
                    .collect(),
                _ => prim.to_mesh(96).unwrap().vertices().to_vec(),
            };
            for q in &queries {
                let (x, n) = prim.project_point(q).unwrap();
                assert!((n.norm() - 1.0).abs() < 1e-12);
                // closest: no sampled surface point is nearer
                let best = surface
                    .iter()
                    .map(|v| (v - q).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!((x - q).norm() <= best + 1e-9, "{prim:?} {q}");
                // on the surface: projecting it again gives the same point (and, off a box's
                // edges, where either face's normal is right, the same normal)
                let (x2, n2) = prim.project_point(&x).unwrap();
                assert!(
                    (x2 - x).norm() < 1e-9 && n2.dot(&n) >= -1e-12,
                    "{prim:?} {q}"
                );
                if !matches!(prim, Primitive::Cuboid(_)) {
                    assert!((n2 - n).norm() < 1e-6, "{prim:?} {q}");
                }
                // inward: every primitive is convex about its centre (a cylinder about its
                // axis, and its normal has no axial part), so an inward normal points to it
                let centre = match prim {
                    Primitive::Sphere(p) => p.center,
                    Primitive::Ellipsoid(p) => p.center,
                    Primitive::Cylinder(p) => p.center,
                    Primitive::Cuboid(p) => p.center,
                };
                assert!(n.dot(&(centre - x)) > 0.0, "{prim:?} {q}: n = {n}");
            }
        }
        // a box's inside point goes to its nearest face
        let b = Cuboid::new(Point3::origin(), Vector3::new(1.0, 2.0, 3.0)).unwrap();
        let (x, n) = b.project_point(&Point3::new(0.5, 1.8, -1.0)).unwrap();
        assert_eq!(
            (x, n),
            (Point3::new(0.5, 2.0, -1.0), Vector3::new(0.0, -1.0, 0.0))
        );
        assert!(
            prims[0]
                .project_point(&Point3::new(f64::NAN, 0.0, 0.0))
                .is_err()
        );
    }

    /// Every primitive tessellates into a closed mesh at every resolution (the box's edges
    /// once failed to weld at resolutions 48 and 96).
    #[test]
    fn every_resolution_gives_a_closed_mesh() {
        use crate::mesh::Surface;
        let rot = Rotation3::from_euler_angles(0.3, -0.7, 1.1);
        let prims = [
            Primitive::Ellipsoid(
                Ellipsoid::new(Point3::new(0.1, 0.2, 0.3), Vector3::new(2.0, 1.0, 0.5)).unwrap(),
            ),
            Primitive::Cuboid(
                Cuboid::new(Point3::new(0.1, 0.2, 0.3), Vector3::new(0.5, 1.0, 0.2))
                    .unwrap()
                    .rotated(rot),
            ),
            Primitive::Cuboid(Cuboid::new(Point3::origin(), Vector3::new(0.3, 0.7, 0.1)).unwrap()),
            Primitive::Sphere(Sphere::new(Point3::origin(), 0.7).unwrap()),
            Primitive::Cylinder(
                Cylinder::new(Point3::origin(), Vector2::new(1.0, 0.4), (-1.0, 2.0)).unwrap(),
            ),
        ];
        for p in &prims {
            for res in (3..=20).chain([47, 48, 49, 95, 96, 97, 128]) {
                assert!(
                    p.to_mesh(res).is_ok(),
                    "{p:?} at {res}: {:?}",
                    p.to_mesh(res).err()
                );
            }
        }
    }
}
