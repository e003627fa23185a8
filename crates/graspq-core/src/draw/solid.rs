//! The solid common to several convex primitives, as a triangle mesh for drawing: ZQ Example 2's
//! hammer head is bounded by the ellipsoid `S3` and the caps of the spheres `S1`, `S2` — the
//! intersection of the three solids, not any one of them.
//!
//! The intersection of convex solids is convex, so it is star-shaped about any interior point
//! `c`: a UV sphere's directions `d` from `c` are mapped to `c + t(d) d` with `t(d)` the smallest
//! distance at which the ray leaves one of the solids (computed in closed form per primitive).
use crate::mesh::{Cuboid, Cylinder, Ellipsoid, Mesh, Primitive, Sphere, Surface};
use crate::{GraspqError, Result};
use nalgebra::{Point3, Rotation3, Vector3};

/// A closed mesh of the solid common to the convex `parts` (one part: that solid), about
/// `resolution` segments around (as [`Surface::to_mesh`]). The parts' centres' mean must lie
/// inside every part. Errors: no parts ([`GraspqError::Empty`]); a part not containing that
/// point ([`GraspqError::Degenerate`], naming the part); `resolution` beyond the limit.
pub fn solid_mesh(parts: &[Primitive], resolution: usize) -> Result<Mesh> {
    if parts.is_empty() {
        return Err(GraspqError::Empty {
            item: "parts".into(),
            min: 1,
        });
    }
    let centres: Vec<Point3<f64>> = parts.iter().map(centre).collect();
    let c =
        Point3::from(centres.iter().map(|p| p.coords).sum::<Vector3<f64>>() / parts.len() as f64);
    for (i, p) in parts.iter().enumerate() {
        if !inside(p, &c) {
            return Err(GraspqError::Degenerate {
                item: format!("parts[{i}]"),
                reason: format!(
                    "it does not contain the parts' mean centre ({}, {}, {}), so the parts have \
                     no common interior about it",
                    c.x, c.y, c.z
                ),
            });
        }
    }
    let unit = Sphere::new(Point3::origin(), 1.0)?.to_mesh(resolution)?;
    let vertices: Vec<Point3<f64>> = unit
        .vertices()
        .iter()
        .map(|d| {
            let t = parts
                .iter()
                .map(|p| exit(p, &c, &d.coords))
                .fold(f64::INFINITY, f64::min);
            c + d.coords * t
        })
        .collect();
    let faces = unit.faces().iter().map(|f| f.map(|i| i as usize)).collect();
    Mesh::new(vertices, faces)
}

fn centre(p: &Primitive) -> Point3<f64> {
    match p {
        Primitive::Sphere(s) => s.center,
        Primitive::Ellipsoid(e) => e.center,
        Primitive::Cylinder(c) => {
            let mid = 0.5 * (c.y_range.0 + c.y_range.1);
            c.center + c.rotation * Vector3::new(0.0, mid, 0.0)
        }
        Primitive::Cuboid(b) => b.center,
    }
}

/// `(local point, local direction)` of the world point and direction.
fn local(
    center: &Point3<f64>,
    rot: &Rotation3<f64>,
    p: &Point3<f64>,
    d: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>) {
    (rot.inverse() * (p - center), rot.inverse() * d)
}

fn inside(part: &Primitive, p: &Point3<f64>) -> bool {
    let z = Vector3::zeros();
    match part {
        Primitive::Sphere(Sphere { center, radius }) => (p - center).norm() < *radius,
        Primitive::Ellipsoid(Ellipsoid {
            center,
            semi_axes,
            rotation,
        }) => {
            let (q, _) = local(center, rotation, p, &z);
            q.component_div(semi_axes).norm() < 1.0
        }
        Primitive::Cylinder(Cylinder {
            center,
            radii,
            y_range,
            rotation,
        }) => {
            let (q, _) = local(center, rotation, p, &z);
            (q.x / radii.x).hypot(q.z / radii.y) < 1.0 && y_range.0 < q.y && q.y < y_range.1
        }
        Primitive::Cuboid(Cuboid {
            center,
            half_extents,
            rotation,
        }) => {
            let (q, _) = local(center, rotation, p, &z);
            (0..3).all(|k| q[k].abs() < half_extents[k])
        }
    }
}

/// The positive root `t` of `|P + tQ|² = 1` for `|P| < 1` (∞ when `Q = 0`).
fn quadric_exit(p: &[f64], q: &[f64]) -> f64 {
    let pq: f64 = p.iter().zip(q).map(|(a, b)| a * b).sum();
    let qq: f64 = q.iter().map(|b| b * b).sum();
    let pp: f64 = p.iter().map(|a| a * a).sum();
    if qq <= 0.0 {
        return f64::INFINITY;
    }
    (-pq + (pq * pq - qq * (pp - 1.0)).max(0.0).sqrt()) / qq
}

/// The slab `lo ≤ p + t q ≤ hi` is left at this `t` (∞ when `q = 0`).
fn slab_exit(p: f64, q: f64, lo: f64, hi: f64) -> f64 {
    if q > 0.0 {
        (hi - p) / q
    } else if q < 0.0 {
        (lo - p) / q
    } else {
        f64::INFINITY
    }
}

/// Where the ray `p + t d` (from inside) leaves the part.
fn exit(part: &Primitive, p: &Point3<f64>, d: &Vector3<f64>) -> f64 {
    match part {
        Primitive::Sphere(Sphere { center, radius }) => {
            let q = (p - center) / *radius;
            let e = d / *radius;
            quadric_exit(q.as_slice(), e.as_slice())
        }
        Primitive::Ellipsoid(Ellipsoid {
            center,
            semi_axes,
            rotation,
        }) => {
            let (q, e) = local(center, rotation, p, d);
            quadric_exit(
                q.component_div(semi_axes).as_slice(),
                e.component_div(semi_axes).as_slice(),
            )
        }
        Primitive::Cylinder(Cylinder {
            center,
            radii,
            y_range,
            rotation,
        }) => {
            let (q, e) = local(center, rotation, p, d);
            let side = quadric_exit(
                &[q.x / radii.x, q.z / radii.y],
                &[e.x / radii.x, e.z / radii.y],
            );
            side.min(slab_exit(q.y, e.y, y_range.0, y_range.1))
        }
        Primitive::Cuboid(Cuboid {
            center,
            half_extents,
            rotation,
        }) => {
            let (q, e) = local(center, rotation, p, d);
            (0..3)
                .map(|k| slab_exit(q[k], e[k], -half_extents[k], half_extents[k]))
                .fold(f64::INFINITY, f64::min)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_sphere_is_itself_and_two_overlapping_spheres_make_a_lens() {
        let s = Sphere::new(Point3::new(1.0, 2.0, 3.0), 2.0).unwrap();
        let m = solid_mesh(&[Primitive::Sphere(s.clone())], 12).unwrap();
        for v in m.vertices() {
            assert!(((v - s.center).norm() - 2.0).abs() < 1e-12);
        }
        let a = Sphere::new(Point3::new(0.0, 0.0, -0.6), 1.0).unwrap();
        let b = Sphere::new(Point3::new(0.0, 0.0, 0.6), 1.0).unwrap();
        let lens = solid_mesh(&[Primitive::Sphere(a), Primitive::Sphere(b)], 16).unwrap();
        let (lo, hi) = lens.bounds();
        assert!((hi.z - 0.4).abs() < 1e-12 && (lo.z + 0.4).abs() < 1e-12);
        assert!(hi.x <= 0.8 + 1e-12 && hi.x > 0.79); // rim radius √(1 − 0.6²) = 0.8
    }

    #[test]
    fn box_cut_by_a_cylinder_and_disjoint_parts() {
        let b = Cuboid::new(Point3::origin(), Vector3::new(1.0, 1.0, 1.0)).unwrap();
        let c = Cylinder::new(
            Point3::origin(),
            nalgebra::Vector2::new(0.5, 0.5),
            (-2.0, 2.0),
        )
        .unwrap();
        let m = solid_mesh(&[Primitive::Cuboid(b.clone()), Primitive::Cylinder(c)], 12).unwrap();
        let (lo, hi) = m.bounds();
        assert!((hi.y - 1.0).abs() < 1e-12 && (lo.y + 1.0).abs() < 1e-12);
        assert!(hi.x <= 0.5 + 1e-12 && hi.z <= 0.5 + 1e-12);
        let far = Sphere::new(Point3::new(10.0, 0.0, 0.0), 1.0).unwrap();
        let e = solid_mesh(&[Primitive::Cuboid(b), Primitive::Sphere(far)], 8).unwrap_err();
        assert!(e.to_string().contains("parts[0]"), "{e}");
        assert!(solid_mesh(&[], 8).is_err());
    }
}
