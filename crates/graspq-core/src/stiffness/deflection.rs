//! Beyond the paper: the maximal deflection of any object point under a unit external wrench.
//!
//! An external wrench `w` displaces the object by the twist `q̇ = C w`, `C = K⁻¹` (LBR section II);
//! an object point `p` (relative to the body origin, in world axes) then moves by
//! `d(p) = v + ω × p = M_p C w`, with `M_p = [I, −[p]^]` (3×6) in 3-D and
//! `M_p = [[1, 0, −p_y], [0, 1, p_x]]` (2×3) in the plane. The largest displacement over unit
//! wrenches `‖w‖ = 1` is the largest singular value of `M_p C`; the displacement of a point is
//! convex in `p`, so over a polytope the maximum is attained at a vertex, and
//! `max_deflection = max_vertices σ_max(M_p C)`.
//!
//! Units: `‖w‖² = ‖f‖² + ‖τ‖²` mixes force and torque, so the number depends on the length unit
//! and on the torque origin (the body origin of `K`); it is *not* frame-invariant, unlike `Q`.
//! Use it to compare grasps in one fixed frame (e.g. in the workpiece's CAD frame).
//!
//! Computed scale-free: `C` is formed in the force unit of `K` (`C·2^f`, see `units.rs`), each
//! `M_p C` is divided by the power of two of its largest entry before `σ_max` is taken, and the
//! value is scaled back, so `K → sK` gives exactly `value/s` for powers of two (to rounding
//! otherwise) and the same worst wrench. A value too large for `f64` is `OutOfRange`.
use crate::error::Result;
use crate::geometry::frame::skew;
use crate::geometry::scale::{ldexp, max_exponent};
use crate::geometry::vertices::{PlanarVertices, SpatialVertices};
use crate::stiffness::eigen::{sym2, sym3};
use crate::stiffness::matrix::{PlanarStiffness, SpatialStiffness, inverse_spd_in_force_unit};
use crate::stiffness::units::unrepresentable;
use nalgebra::{Matrix2x3, Matrix3x6, Point2, Point3, SMatrix, Vector2, Vector3, Vector6};

/// The worst unit wrench of a planar grasp and the displacement it causes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarDeflection {
    /// The largest displacement of any vertex under a unit wrench.
    pub value: f64,
    /// The vertex that moves most.
    pub vertex: usize,
    /// A unit wrench `(f_x, f_y, τ)` attaining it.
    pub wrench: Vector3<f64>,
    /// The displacement of that vertex under that wrench (norm `value`).
    pub displacement: Vector2<f64>,
}

/// The worst unit wrench of a spatial grasp and the displacement it causes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialDeflection {
    /// The largest displacement of any vertex under a unit wrench.
    pub value: f64,
    /// The vertex that moves most.
    pub vertex: usize,
    /// A unit wrench `(f, τ)` attaining it.
    pub wrench: Vector6<f64>,
    /// The displacement of that vertex under that wrench (norm `value`).
    pub displacement: Vector3<f64>,
}

/// One vertex's `B = M_p C` divided by `2^e` (its largest entry's power of two), with `e`.
struct ScaledMap<const R: usize, const N: usize> {
    b: SMatrix<f64, R, N>,
    exponent: i32,
}

impl<const R: usize, const N: usize> ScaledMap<R, N> {
    fn new(b: SMatrix<f64, R, N>) -> Self {
        let exponent = max_exponent(b.iter().copied()).unwrap_or(0);
        Self {
            b: b.map(|x| ldexp(x, -exponent)),
            exponent,
        }
    }
}

/// The worst of the vertices' `(σ_max'' 2^e, index, left singular vector)`, compared exactly.
fn better(a: (f64, i32), b: (f64, i32)) -> bool {
    // σ·2^e > σ0·2^e0, both σ in [0, ~4): compare in the smaller exponent.
    let e = a.1.min(b.1);
    ldexp(a.0, a.1 - e) > ldexp(b.0, b.1 - e)
}

/// The deflection from the worst vertex's scaled map: `(value, wrench, displacement)` in the
/// caller's units, or `OutOfRange` when the value overflows.
fn finish<const R: usize, const N: usize>(
    map: &ScaledMap<R, N>,
    sigma: f64,
    u: nalgebra::SVector<f64, R>,
    force: i32,
) -> Result<(f64, nalgebra::SVector<f64, N>, nalgebra::SVector<f64, R>)> {
    let value = ldexp(sigma, map.exponent - force);
    if !value.is_finite() {
        return Err(unrepresentable("K", "max_deflection", value));
    }
    let wrench = (map.b.transpose() * u) / sigma;
    let displacement = (map.b * wrench).map(|x| ldexp(x, map.exponent - force));
    Ok((value, wrench, displacement))
}

/// `max_p σ_max(M_p C)` for a planar grasp (module docs).
pub fn planar_max_deflection(
    k: &PlanarStiffness,
    vertices: &[Point2<f64>],
) -> Result<PlanarDeflection> {
    let verts = PlanarVertices::new(vertices)?;
    let (c, force) = inverse_spd_in_force_unit(k.matrix());
    let map = |p: &Point2<f64>| ScaledMap::new(Matrix2x3::new(1.0, 0.0, -p.y, 0.0, 1.0, p.x) * c);
    let mut best = ((f64::NEG_INFINITY, 0), 0, Vector2::zeros());
    for (i, p) in verts.points().iter().enumerate() {
        let m = map(p);
        let (l, u) = sym2(&(m.b * m.b.transpose()));
        let cand = (l[1].max(0.0).sqrt(), m.exponent);
        if i == 0 || better(cand, best.0) {
            best = (cand, i, u[1]);
        }
    }
    let ((sigma, _), vertex, u) = best;
    let (value, wrench, displacement) = finish(&map(&verts.points()[vertex]), sigma, u, force)?;
    Ok(PlanarDeflection {
        value,
        vertex,
        wrench,
        displacement,
    })
}

fn spatial_map(c: &nalgebra::Matrix6<f64>, p: &Point3<f64>) -> Matrix3x6<f64> {
    let mut m = Matrix3x6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
    m.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-skew(&p.coords)));
    m * c
}

/// `max_p σ_max(M_p C)` for a spatial grasp (module docs).
pub fn spatial_max_deflection(
    k: &SpatialStiffness,
    vertices: &[Point3<f64>],
) -> Result<SpatialDeflection> {
    let verts = SpatialVertices::new(vertices)?;
    let (c, force) = inverse_spd_in_force_unit(k.matrix());
    let mut best = ((f64::NEG_INFINITY, 0), 0, Vector3::zeros());
    for (i, p) in verts.points().iter().enumerate() {
        let m = ScaledMap::new(spatial_map(&c, p));
        let (l, u) = sym3(&(m.b * m.b.transpose()));
        let cand = (l[2].max(0.0).sqrt(), m.exponent);
        if i == 0 || better(cand, best.0) {
            best = (cand, i, u[2]);
        }
    }
    let ((sigma, _), vertex, u) = best;
    let map = ScaledMap::new(spatial_map(&c, &verts.points()[vertex]));
    let (value, wrench, displacement) = finish(&map, sigma, u, force)?;
    Ok(SpatialDeflection {
        value,
        vertex,
        wrench,
        displacement,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix3, Matrix6};

    #[test]
    fn planar_deflection_of_a_decoupled_grasp() {
        // K = diag(4, 4, 1): C = diag(1/4, 1/4, 1). Point (2, 0): d = (f_x/4, f_y/4 + 2τ);
        // σ_max of [[1/4, 0, 0], [0, 1/4, 2]] is sqrt(1/16 + 4).
        let k = PlanarStiffness::new(Matrix3::from_diagonal(&Vector3::new(4.0, 4.0, 1.0))).unwrap();
        let d = planar_max_deflection(&k, &[Point2::new(2.0, 0.0), Point2::new(0.0, 1.0)]).unwrap();
        assert!((d.value - (1.0f64 / 16.0 + 4.0).sqrt()).abs() < 1e-14);
        assert_eq!(d.vertex, 0);
        assert!((d.wrench.norm() - 1.0).abs() < 1e-14);
        assert!((d.displacement.norm() - d.value).abs() < 1e-14);
    }

    #[test]
    fn spatial_deflection_brute_force() {
        let mut k = Matrix6::identity() * 3.0;
        k[(0, 4)] = 0.5;
        k[(4, 0)] = 0.5;
        k[(5, 5)] = 2.0;
        let k = SpatialStiffness::new(k).unwrap();
        let pts = [Point3::new(1.0, 0.5, -0.2), Point3::new(-0.7, 0.1, 0.9)];
        let d = spatial_max_deflection(&k, &pts).unwrap();
        // No sampled unit wrench does better.
        let c = k.compliance();
        let mut rng = 12345u64;
        for _ in 0..2000 {
            let mut w = Vector6::zeros();
            for j in 0..6 {
                rng = rng
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                w[j] = ((rng >> 11) as f64 / (1u64 << 53) as f64) - 0.5;
            }
            let w = w.normalize();
            for p in &pts {
                assert!((spatial_map(&c, p) * w).norm() <= d.value + 1e-12);
            }
        }
        assert!(((spatial_map(&c, &pts[d.vertex]) * d.wrench).norm() - d.value).abs() < 1e-12);
    }
}
