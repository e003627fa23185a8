//! What scoring needs to know about an object: the centre of mass and max radius of GraspIt!'s
//! torque convention, and the convex hull vertices over which `ρ_max` (LBR eq. 9) is taken.
use crate::Result;
use crate::mesh::{Mesh, Primitive, Surface};
use nalgebra::Point3;

/// Tessellation used to summarise an analytic primitive (segments around).
pub const PRIMITIVE_RESOLUTION: usize = 48;

/// The object data used by [`score`](super::score).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectGeometry {
    /// Centre of mass (GraspIt!'s torque origin).
    pub center_of_mass: Point3<f64>,
    /// Greatest distance from the centre of mass to the object (GraspIt!'s torque scale).
    pub max_radius: f64,
    /// Convex hull vertices (for `ρ_max`).
    pub hull_vertices: Vec<Point3<f64>>,
}

impl ObjectGeometry {
    /// The geometry of a mesh.
    pub fn of_mesh(mesh: &Mesh) -> Self {
        ObjectGeometry {
            center_of_mass: mesh.center_of_mass(),
            max_radius: mesh.max_radius(),
            hull_vertices: mesh.hull_vertices().to_vec(),
        }
    }

    /// The geometry of an analytic primitive, from a fine tessellation
    /// ([`PRIMITIVE_RESOLUTION`]); the centre of mass is exact by symmetry, the hull and max
    /// radius are those of the inscribed polyhedron (relative error below `1 − cos(π/48)` ≈ 0.2%).
    pub fn of_primitive(p: &Primitive) -> Result<Self> {
        Ok(ObjectGeometry::of_mesh(&p.to_mesh(PRIMITIVE_RESOLUTION)?))
    }

    /// The geometry of an object assembled from analytic primitives (ZQ Example 2's hammer:
    /// spheres, an ellipsoid and a cylinder), each tessellated as in
    /// [`ObjectGeometry::of_primitive`]: the volume-weighted centre of mass of the parts
    /// (overlaps counted once per part), the hull vertices of the union (the union of the
    /// parts' hull vertices — a superset of the union's hull vertices, which leaves every
    /// maximum of a convex function such as `ρ_max` unchanged), and the max radius about that
    /// centre. A part listed twice (two contacts on one cylinder) counts once. Errors when
    /// `parts` is empty.
    pub fn of_primitives(parts: &[Primitive]) -> Result<Self> {
        let mut distinct: Vec<&Primitive> = Vec::new();
        for p in parts {
            if !distinct.contains(&p) {
                distinct.push(p);
            }
        }
        let parts = distinct;
        if parts.is_empty() {
            return Err(crate::GraspqError::Empty {
                item: "object".into(),
                min: 1,
            });
        }
        let meshes = parts
            .iter()
            .map(|p| p.to_mesh(PRIMITIVE_RESOLUTION))
            .collect::<Result<Vec<_>>>()?;
        let total: f64 = meshes.iter().map(|m| m.volume()).sum();
        let mut com = nalgebra::Vector3::zeros();
        for m in &meshes {
            com += m.center_of_mass().coords * (m.volume() / total);
        }
        let center_of_mass = Point3::from(com);
        let hull_vertices: Vec<Point3<f64>> = meshes
            .iter()
            .flat_map(|m| m.hull_vertices().iter().copied())
            .collect();
        let max_radius = hull_vertices
            .iter()
            .map(|v| (v - center_of_mass).norm())
            .fold(0.0, f64::max);
        Ok(ObjectGeometry {
            center_of_mass,
            max_radius,
            hull_vertices,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{Primitive, Sphere};
    use nalgebra::Point3;

    fn sphere(x: f64, r: f64) -> Primitive {
        Primitive::Sphere(Sphere::new(Point3::new(x, 0.0, 0.0), r).unwrap())
    }

    #[test]
    fn an_assembly_weights_its_parts_by_volume_and_counts_repeats_once() {
        // Two spheres, radii 1 and 2 (volumes 1 : 8), centres at x = 0 and x = 9.
        let (a, b) = (sphere(0.0, 1.0), sphere(9.0, 2.0));
        let g = ObjectGeometry::of_primitives(&[a.clone(), b.clone(), b.clone()]).unwrap();
        let (va, vb) = (
            a.to_mesh(PRIMITIVE_RESOLUTION).unwrap().volume(),
            b.to_mesh(PRIMITIVE_RESOLUTION).unwrap().volume(),
        );
        let x = 9.0 * vb / (va + vb);
        assert!((g.center_of_mass - Point3::new(x, 0.0, 0.0)).norm() < 1e-9);
        assert!((va * 8.0 - vb).abs() < 1e-9 * vb);
        // farthest point: the far side of the small sphere, x = −1 (tessellated: ≤ 1 + 1e-9)
        assert!(g.max_radius <= x + 1.0 + 1e-9 && g.max_radius > x + 1.0 - 3e-3);
        let single = ObjectGeometry::of_primitive(&b).unwrap();
        assert!(g.hull_vertices.len() > single.hull_vertices.len());
        assert!(ObjectGeometry::of_primitives(&[]).is_err());
    }
}
