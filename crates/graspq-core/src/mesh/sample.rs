//! Area-weighted uniform sampling of contact points on a mesh surface with inward normals
//! (inverse-CDF face choice, square-root barycentric mapping; Osada et al. 2002, eq. 1).
use super::rng::SeededRng;
use super::triangle_mesh::Mesh;
use crate::Result;
use crate::control::Control;
use crate::limits::{self, MAX_SAMPLES};
use nalgebra::{Point3, Vector3};

/// A point on the surface with its unit inward normal and the face it lies on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Position on the surface.
    pub point: Point3<f64>,
    /// Unit inward normal (ZQ's `n`).
    pub normal: Vector3<f64>,
    /// Index of the triangle.
    pub face: u32,
}

impl Mesh {
    /// A uniformly random point on triangle `face` from two uniforms `(u1, u2)` in `[0, 1)`.
    pub fn point_on_face(&self, face: u32, u1: f64, u2: f64) -> SurfacePoint {
        let f = self.faces()[face as usize];
        let v = self.vertices();
        let (a, b, c) = (v[f[0] as usize], v[f[1] as usize], v[f[2] as usize]);
        let s = u1.sqrt();
        let point =
            Point3::from(a.coords * (1.0 - s) + b.coords * (s * (1.0 - u2)) + c.coords * (s * u2));
        SurfacePoint {
            point,
            normal: -self.face_normals()[face as usize],
            face,
        }
    }

    /// The face whose cumulative area first exceeds `x · area` (`x` in `[0, 1)`).
    pub fn face_at_area_fraction(&self, x: f64) -> u32 {
        let cdf = self.area_cdf();
        let target = x * self.area();
        let i = cdf.partition_point(|&c| c <= target);
        i.min(cdf.len() - 1) as u32
    }

    /// `n` points distributed uniformly by area over the surface, with unit inward normals.
    /// The same `seed` gives the same points (the first `n` of [`Mesh::sample_iter`]).
    /// `n` beyond [`MAX_SAMPLES`] is refused (`ResourceLimit`) before allocating.
    pub fn sample_contacts(&self, n: usize, seed: u64) -> Result<Vec<SurfacePoint>> {
        self.sample_contacts_with(n, seed, &Control::default())
    }

    /// [`Mesh::sample_contacts`], checking `control` every 65 536 samples.
    pub fn sample_contacts_with(
        &self,
        n: usize,
        seed: u64,
        control: &Control,
    ) -> Result<Vec<SurfacePoint>> {
        limits::check("n", n as u128, MAX_SAMPLES as u128, || {
            let b = n as u128 * std::mem::size_of::<SurfacePoint>() as u128;
            format!("{n} samples would need {}", limits::bytes(b))
        })?;
        let mut out = crate::alloc::with_capacity("samples", n)?;
        for (k, p) in self.sample_iter(seed).take(n).enumerate() {
            if k % (1 << 16) == 0 {
                control.check()?;
            }
            out.push(p);
        }
        Ok(out)
    }

    /// The endless seeded stream of area-weighted samples that [`Mesh::sample_contacts`]
    /// takes its first `n` from: for callers that write samples out as they come (no limit).
    pub fn sample_iter(&self, seed: u64) -> impl Iterator<Item = SurfacePoint> + '_ {
        let mut rng = SeededRng::new(seed);
        std::iter::repeat_with(move || {
            let face = self.face_at_area_fraction(rng.uniform());
            let (u1, u2) = (rng.uniform(), rng.uniform());
            self.point_on_face(face, u1, u2)
        })
    }
}
