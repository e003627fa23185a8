//! Antipodal contact pairs within a friction cone (Nguyen 1988's two-finger force-closure
//! condition): the line between the contacts lies inside both friction cones.
use super::rng::SeededRng;
use super::sample::SurfacePoint;
use super::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::Vector3;

/// Two contacts whose connecting line lies within both friction cones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntipodalPair {
    /// First contact (the sampled one).
    pub a: SurfacePoint,
    /// Second contact (where the grasp axis leaves the object).
    pub b: SurfacePoint,
}

/// Maximum attempts per requested pair before giving up (the result is then shorter).
pub const ANTIPODAL_ATTEMPTS_PER_PAIR: usize = 64;

impl Mesh {
    /// Up to `n` antipodal pairs for friction coefficient `mu`: a contact `a` is sampled by
    /// area, a grasp axis `d` uniformly within its friction cone (half-angle `atan μ`), the
    /// axis is cast through the object to its exit `b`, and the pair is kept when `−d` lies in
    /// `b`'s friction cone too. Stops after `64·n` attempts, so fewer than `n` pairs may come
    /// back for objects that have few (an outcome, not an error). Seeded and reproducible. `n`
    /// beyond [`crate::limits::MAX_ANTIPODAL_PAIRS`] is refused (`ResourceLimit`).
    pub fn sample_antipodal(&self, n: usize, mu: f64, seed: u64) -> Result<Vec<AntipodalPair>> {
        self.sample_antipodal_with(n, mu, seed, &crate::control::Control::default())
    }

    /// [`Mesh::sample_antipodal`], checking `control` every 4096 attempts.
    pub fn sample_antipodal_with(
        &self,
        n: usize,
        mu: f64,
        seed: u64,
        control: &crate::control::Control,
    ) -> Result<Vec<AntipodalPair>> {
        if !mu.is_finite() {
            return Err(GraspqError::NonFinite {
                item: "mu".into(),
                index: 0,
                value: mu,
            });
        }
        if mu < 0.0 {
            return Err(GraspqError::OutOfRange {
                item: "mu".into(),
                index: 0,
                requirement: ">= 0".into(),
                value: mu,
            });
        }
        crate::limits::check(
            "n",
            n as u128,
            crate::limits::MAX_ANTIPODAL_PAIRS as u128,
            || {
                format!(
                    "{n} pairs would take up to {} ray casts",
                    ANTIPODAL_ATTEMPTS_PER_PAIR as u128 * n as u128
                )
            },
        )?;
        let cos_max = 1.0 / (1.0 + mu * mu).sqrt();
        let (lo, hi) = self.bounds();
        let eps = 1e-9 * (hi - lo).norm();
        let mut rng = SeededRng::new(seed);
        let mut out = crate::alloc::with_capacity("antipodal pairs", n)?;
        let mut attempts = 0usize;
        while out.len() < n && attempts < ANTIPODAL_ATTEMPTS_PER_PAIR * n {
            if attempts % 4096 == 0 {
                control.check()?;
            }
            attempts += 1;
            let face = self.face_at_area_fraction(rng.uniform());
            let (u1, u2) = (rng.uniform(), rng.uniform());
            let a = self.point_on_face(face, u1, u2);
            let d = cone_direction(&a.normal, cos_max, rng.uniform(), rng.uniform());
            let Some(b) = self.cast_ray_unchecked(&(a.point + d * eps), &d) else {
                continue;
            };
            if b.normal.dot(&(-d)) >= cos_max - 1e-12 && (b.point - a.point).norm() > 2.0 * eps {
                out.push(AntipodalPair { a, b });
            }
        }
        Ok(out)
    }
}

/// A direction uniform over the spherical cap `{d : d·n ≥ cos_max}` from two uniforms.
fn cone_direction(n: &Vector3<f64>, cos_max: f64, u1: f64, u2: f64) -> Vector3<f64> {
    let (o, t) = super::frame::tangent_basis(n);
    let c = 1.0 - u1 * (1.0 - cos_max);
    let s = (1.0 - c * c).max(0.0).sqrt();
    let phi = std::f64::consts::TAU * u2;
    n * c + (o * phi.cos() + t * phi.sin()) * s
}
