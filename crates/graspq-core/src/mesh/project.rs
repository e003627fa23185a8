//! Projection of arbitrary points onto the mesh surface: the closest surface point (parry's BVH
//! descent) with the inward normal of the triangle it lies on.
use super::primitive::check_point;
use super::projection::Projection;
use super::sample::SurfacePoint;
use super::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::{Point3, Vector3};
use parry3d_f64::shape::CompositeShapeRef;

impl Projection for Mesh {
    fn project_point(&self, p: &Point3<f64>) -> Result<(Point3<f64>, Vector3<f64>)> {
        self.project(p).map(|sp| (sp.point, sp.normal))
    }
}

impl Mesh {
    /// The closest point of the surface to `p`, with the unit inward normal of its triangle
    /// (on an edge or vertex the triangle parry reports first is used).
    pub fn project(&self, p: &Point3<f64>) -> Result<SurfacePoint> {
        check_point("points", p)?;
        Ok(self.project_unchecked(p))
    }

    /// [`Mesh::project`] for a point known to be finite.
    pub fn project_unchecked(&self, p: &Point3<f64>) -> SurfacePoint {
        let (face, proj) = CompositeShapeRef(self.shape()).project_local_point(p, false);
        SurfacePoint {
            point: proj.point,
            normal: -self.face_normals()[face as usize],
            face,
        }
    }

    /// `sp` moved 1e-7 of the way towards the centroid of its triangle: strictly inside it, so
    /// projecting the point again gives the same triangle and normal. A point on an edge or a
    /// vertex belongs to several triangles and its normal is ambiguous; searches settle every
    /// point they evaluate, so that the points they return determine the normals they scored.
    pub fn settle(&self, sp: SurfacePoint) -> SurfacePoint {
        let f = self.faces()[sp.face as usize];
        let v = self.vertices();
        let centroid =
            (v[f[0] as usize].coords + v[f[1] as usize].coords + v[f[2] as usize].coords) / 3.0;
        SurfacePoint {
            point: sp.point + (centroid - sp.point.coords) * 1e-7,
            ..sp
        }
    }

    /// Projects many points (a bad coordinate is named `points[i, axis]` in errors).
    pub fn project_many(&self, points: &[Point3<f64>]) -> Result<Vec<SurfacePoint>> {
        let mut out = crate::alloc::with_capacity("projections", points.len())?;
        for (i, p) in points.iter().enumerate() {
            out.push(self.project(p).map_err(|e| match e {
                GraspqError::NonFinite { item, index, value } => GraspqError::NonFiniteAt {
                    item,
                    index: vec![i, index],
                    value,
                },
                e => e,
            })?);
        }
        Ok(out)
    }
}
