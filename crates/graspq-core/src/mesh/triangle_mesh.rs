//! The closed triangle mesh object: validated arrays, outward-oriented faces, and parry's
//! [`TriMesh`](parry3d_f64::shape::TriMesh) (a BVH) for point projection and ray casting.
use super::mass::{MassProperties, volume_and_centroid};
use super::validate::{check_arrays, check_closed};
use crate::{GraspqError, Result};
use nalgebra::{Point3, Vector3};
use parry3d_f64::shape::TriMesh;
use std::sync::OnceLock;

/// Bytes per face probed by [`Mesh::new`] before building: the edge list of the closedness
/// check (48), the `u32` faces and parry's copy (24), normals and area table (32), parry's
/// bounding-volume tree (about 80), rounded up.
pub const MESH_BYTES_PER_FACE: usize = 192;

/// Bytes per vertex probed by [`Mesh::new`]: parry's copy (24), the weld order and canonical
/// index (8), the sort's keys (24), rounded up.
pub const MESH_BYTES_PER_VERTEX: usize = 64;

/// A closed, manifold, consistently oriented triangle mesh of a solid object.
///
/// Faces are stored with outward orientation (counter-clockwise seen from outside; inward-wound
/// input is flipped), so every contact normal graspq returns is the *inward* normal `n` of
/// ZQ section 2.1.
#[derive(Clone)]
pub struct Mesh {
    vertices: Vec<Point3<f64>>,
    faces: Vec<[u32; 3]>,
    shape: TriMesh,
    /// Unit outward normal of each face.
    normals: Vec<Vector3<f64>>,
    /// Cumulative face areas (for area-weighted sampling).
    area_cdf: Vec<f64>,
    mass: MassProperties,
    hull: OnceLock<Vec<Point3<f64>>>,
}

impl std::fmt::Debug for Mesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mesh")
            .field("vertices", &self.vertices.len())
            .field("faces", &self.faces.len())
            .field("area", &self.area())
            .field("volume", &self.mass.volume)
            .finish()
    }
}

/// Probes ([`crate::alloc::probe`]) the peak memory of building a mesh of `faces` triangles and
/// `vertices` vertices: [`MESH_BYTES_PER_FACE`] and [`MESH_BYTES_PER_VERTEX`], plus
/// `extra_per_face` for a generator's own arrays (a primitive's `to_mesh` holds its faces and
/// vertices while the mesh is built). `AllocationFailed` (`item = "mesh"`) when it cannot be had.
pub(crate) fn probe_mesh(faces: usize, vertices: usize, extra_per_face: usize) -> Result<()> {
    crate::alloc::probe::<u8>(
        "mesh",
        faces as u128 * (MESH_BYTES_PER_FACE + extra_per_face) as u128
            + vertices as u128 * MESH_BYTES_PER_VERTEX as u128,
    )
}

impl Mesh {
    /// A mesh from vertex positions and triangles (indices into `vertices`).
    ///
    /// Errors: [`GraspqError::Empty`] (fewer than 3 vertices or no faces),
    /// [`GraspqError::NonFinite`] (a NaN/∞ coordinate, `vertices[vertex, axis]`),
    /// [`GraspqError::OutOfRange`] (a face index ≥ the vertex count, flat index `3·face + corner`),
    /// [`GraspqError::Degenerate`] (a zero-area triangle; an open, non-manifold or inconsistently
    /// oriented surface; zero enclosed volume).
    ///
    /// Memory: before building, about [`MESH_BYTES_PER_FACE`] per face and
    /// [`MESH_BYTES_PER_VERTEX`] per vertex are probed fallibly (the peak of the checks, the
    /// mesh's own arrays and parry's acceleration structure), so a mesh the system cannot hold
    /// is [`GraspqError::AllocationFailed`] (`item = "mesh"`), not an abort.
    pub fn new(vertices: Vec<Point3<f64>>, faces: Vec<[usize; 3]>) -> Result<Mesh> {
        probe_mesh(faces.len(), vertices.len(), 0)?;
        let weld = check_arrays(&vertices, &faces)?;
        check_closed(&faces, &weld)?;
        let mut faces32: Vec<[u32; 3]> = crate::alloc::collect(
            "faces",
            faces.len(),
            faces
                .iter()
                .map(|f| [f[0] as u32, f[1] as u32, f[2] as u32]),
        )?;
        let (volume, _) = volume_and_centroid(&vertices, &faces32);
        let (lo, hi) = super::validate::bounds(&vertices);
        let scale = (hi - lo).norm();
        if volume.abs() <= 1e-12 * scale.powi(3) {
            return Err(GraspqError::Degenerate {
                item: "mesh".into(),
                reason: format!("the closed surface encloses zero volume ({volume:e})"),
            });
        }
        if volume < 0.0 {
            for f in &mut faces32 {
                f.swap(1, 2);
            }
        }
        let mass = MassProperties::of(&vertices, &faces32);
        let mut normals = crate::alloc::with_capacity("face normals", faces32.len())?;
        let mut area_cdf = crate::alloc::with_capacity("face areas", faces32.len())?;
        let mut acc = 0.0;
        for f in &faces32 {
            let (a, b, c) = (
                vertices[f[0] as usize],
                vertices[f[1] as usize],
                vertices[f[2] as usize],
            );
            let m = (b - a).cross(&(c - a));
            let norm = m.norm();
            normals.push(m / norm);
            acc += 0.5 * norm;
            area_cdf.push(acc);
        }
        let shape = TriMesh::new(vertices.clone(), faces32.clone()).map_err(|e| {
            GraspqError::Degenerate {
                item: "mesh".into(),
                reason: format!("parry rejected the mesh: {e:?}"),
            }
        })?;
        Ok(Mesh {
            vertices,
            faces: faces32,
            shape,
            normals,
            area_cdf,
            mass,
            hull: OnceLock::new(),
        })
    }

    /// A mesh from flat row-major arrays: `vertices` of length `3·nv`, `faces` of length `3·nf`
    /// with signed 64-bit indices (trimesh's `mesh.vertices` / `mesh.faces` dtypes).
    pub fn from_flat(vertices: &[f64], faces: &[i64]) -> Result<Mesh> {
        if vertices.len() % 3 != 0 {
            return Err(GraspqError::Shape {
                item: "vertices".into(),
                expected: "(n, 3)".into(),
                got: format!("({},)", vertices.len()),
            });
        }
        if faces.len() % 3 != 0 {
            return Err(GraspqError::Shape {
                item: "faces".into(),
                expected: "(m, 3)".into(),
                got: format!("({},)", faces.len()),
            });
        }
        let v = crate::alloc::collect(
            "vertices",
            vertices.len() / 3,
            vertices
                .chunks_exact(3)
                .map(|c| Point3::new(c[0], c[1], c[2])),
        )?;
        let mut f = crate::alloc::with_capacity("faces", faces.len() / 3)?;
        for (i, c) in faces.chunks_exact(3).enumerate() {
            let mut tri = [0usize; 3];
            for k in 0..3 {
                if c[k] < 0 {
                    return Err(GraspqError::OutOfRange {
                        item: "faces".into(),
                        index: 3 * i + k,
                        requirement: ">= 0".into(),
                        value: c[k] as f64,
                    });
                }
                tri[k] = c[k] as usize;
            }
            f.push(tri);
        }
        Mesh::new(v, f)
    }

    /// Vertex positions.
    pub fn vertices(&self) -> &[Point3<f64>] {
        &self.vertices
    }

    /// Triangles (outward oriented).
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }

    /// Unit outward normal of each face.
    pub fn face_normals(&self) -> &[Vector3<f64>] {
        &self.normals
    }

    /// Total surface area.
    pub fn area(&self) -> f64 {
        self.area_cdf.last().copied().unwrap_or(0.0)
    }

    /// Cumulative face areas (last entry = total area), for area-weighted sampling.
    pub fn area_cdf(&self) -> &[f64] {
        &self.area_cdf
    }

    /// Enclosed volume (> 0).
    pub fn volume(&self) -> f64 {
        self.mass.volume
    }

    /// Centre of mass of the solid of uniform density (volume-weighted, divergence theorem).
    pub fn center_of_mass(&self) -> Point3<f64> {
        self.mass.center_of_mass
    }

    /// GraspIt!'s torque length scale: the greatest distance from the centre of mass to a
    /// vertex (the torques of the GraspIt! convention are divided by it).
    pub fn max_radius(&self) -> f64 {
        let c = self.center_of_mass();
        self.hull_vertices()
            .iter()
            .map(|v| (v - c).norm())
            .fold(0.0, f64::max)
    }

    /// Vertices of the convex hull (computed once, by parry's quickhull). Distances to a line
    /// are convex, so `ρ_max` (LBR eq. 9) over the object equals its maximum over these points.
    pub fn hull_vertices(&self) -> &[Point3<f64>] {
        self.hull
            .get_or_init(|| super::hull::hull_vertices(&self.vertices))
    }

    /// The smallest sphere enclosing the mesh (Welzl's algorithm on the hull vertices).
    pub fn bounding_sphere(&self) -> super::bounding_sphere::Sphere3 {
        super::bounding_sphere::bounding_sphere(self.hull_vertices())
    }

    /// The parry shape (BVH) — for the other algorithms of this module only.
    pub(crate) fn shape(&self) -> &TriMesh {
        &self.shape
    }

    /// Axis-aligned bounds `(min, max)`.
    pub fn bounds(&self) -> (Point3<f64>, Point3<f64>) {
        super::validate::bounds(&self.vertices)
    }
}
