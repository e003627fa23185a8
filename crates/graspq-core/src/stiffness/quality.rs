//! The equivalent rotational stiffness `μ_eq` (LBR eqs. 8, 9) and the stiffness quality measure
//! `Q` (Definition 2), reporting which term is the minimum.
//!
//! * Planar: `μ_eq = μ / ρ_max²`, `ρ_max` the greatest distance from the centre of compliance to
//!   the object's vertices (eq. 8); `Q = min(σ1, σ2, μ_eq)`.
//! * Spatial: `μ_eq,i = μ_i / (ρ_max,i² + (v_i·ω_i)²)` with `ρ_max,i` the greatest distance from
//!   the `i`-th rotational screw axis to the vertices (eq. 9); `Q = min(σ_min, μ_eq,min)`.
//!
//! Distances to a point or a line are convex, so for a polygon/polytope object the vertices
//! (hull vertices suffice) give the exact `ρ_max`. Vertices are expressed in the coordinates in
//! which `K` is expressed (relative to the body origin, in world axes).
//!
//! **Repeated rotational eigenvalues (3-D).** When `μ_i` is repeated (within
//! [`REPEATED_TOLERANCE`] of `μ_max`) its eigenvectors are not unique and `μ_eq` depends on the
//! choice. Every unit `ω` of the eigenspace is a legitimate principal direction, so graspq takes
//! the worst case: the deflection of the unit twist `(Aω, ω)`, `A = −K11⁻¹K12`, at vertex `p` is
//! `‖(A − [p]^) ω‖`, hence `max_ω max_p = max_p λ_max(Eᵀ M_pᵀ M_p E)` over an orthonormal basis
//! `E` of the eigenspace, in closed form. The first direction of the cluster is that maximiser;
//! the next is the maximiser over the orthogonal complement within the eigenspace, and so on.
//! The reported `μ_eq,min` is thus the minimum over the whole eigenspace.
//!
//! **Units.** `σ`, `μ` and the screw axes come from `K'`, the matrix in units in which it is of
//! order one (see [`crate::stiffness::principal`]); distances are measured in a second power-of-two
//! unit `2^g`, the size of the largest coordinate among the vertices and the centre (or axes),
//! so `ρ_max²` can neither overflow nor underflow. Every answer is then scaled back exactly:
//! under `K → sK` the stiffnesses scale by `s`; under lengths `× λ`, `σ, μ_eq, Q → /λ`,
//! `μ → λμ`, `ρ_max`, centres and pitches `→ λ·`. Answers too large for `f64` are `OutOfRange`.
use crate::error::{GraspqError, Result};
use crate::geometry::frame::skew;
use crate::geometry::scale::{ldexp, max_exponent, pow2};
use crate::geometry::screw::ScrewAxis;
use crate::geometry::vertices::{PlanarVertices, SpatialVertices};
use crate::stiffness::eigen::{normalise_sign3, sym2, sym3};
use crate::stiffness::matrix::{PlanarStiffness, SpatialStiffness};
use crate::stiffness::principal::{planar_core, spatial_core};
use crate::stiffness::units::{finite, unrepresentable};
use nalgebra::{Matrix2, Matrix3, Point2, Point3, Vector2, Vector3};

/// Two rotational stiffnesses closer than this fraction of the largest count as repeated.
pub const REPEATED_TOLERANCE: f64 = 1e-8;

/// Which term of Definition 2 attains `Q`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Limiting {
    /// `Q = σ_min`: the grasp is weakest against some translation (ties go here).
    Translational,
    /// `Q = μ_eq,min`: the grasp is weakest against some rotation.
    Rotational,
}

impl Limiting {
    /// `"translational"` or `"rotational"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Limiting::Translational => "translational",
            Limiting::Rotational => "rotational",
        }
    }
}

/// The stiffness quality of a planar grasp (LBR eq. 8, Definition 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarQuality {
    /// `Q = min(σ1, σ2, μ_eq)`.
    pub q: f64,
    /// Principal translational stiffnesses, ascending.
    pub sigma: Vector2<f64>,
    /// Principal rotational stiffness.
    pub mu: f64,
    /// Equivalent rotational stiffness `μ / ρ_max²` (eq. 8).
    pub mu_eq: f64,
    /// Greatest distance from the centre of compliance to a vertex.
    pub rho_max: f64,
    /// Centre of compliance (eq. 7), in the coordinates of `K`.
    pub center: Point2<f64>,
    /// Which term is the minimum.
    pub limiting: Limiting,
    /// Index of the vertex farthest from the centre of compliance (the one that sets `ρ_max`).
    pub farthest_vertex: usize,
}

fn limiting(sigma_min: f64, mu_eq_min: f64) -> (f64, Limiting) {
    if sigma_min <= mu_eq_min {
        (sigma_min, Limiting::Translational)
    } else {
        (mu_eq_min, Limiting::Rotational)
    }
}

/// The measuring unit `2^g` for distances (module docs): the largest of the given binary
/// exponents (vertices; centre or axes in the caller's unit), clamped so that `2^−g` is a
/// nonzero `f64` and no normal coordinate becomes infinite.
fn measuring_exponent(exponents: [Option<i32>; 2]) -> i32 {
    exponents
        .into_iter()
        .flatten()
        .max()
        .unwrap_or(0)
        .clamp(-1022, 1074)
}

/// `μ_eq = μ / d²` in the caller's units, from `μ'` (unit `2^{f+ℓ}`) and `d''²` (unit `2^{2g}`).
fn equivalent(i: usize, mu: f64, d2: f64, rotational_exponent: i32, g: i32) -> Result<f64> {
    let m = ldexp(mu / d2, rotational_exponent - 2 * g);
    if d2 > 0.0 && m.is_finite() {
        Ok(m)
    } else if d2 > 0.0 {
        Err(unrepresentable(
            "vertices",
            "equivalent rotational stiffness μ_eq",
            m,
        ))
    } else {
        Err(degenerate_extent(i, ldexp(d2, 2 * g)))
    }
}

fn degenerate_extent(i: usize, d2: f64) -> GraspqError {
    GraspqError::Degenerate {
        item: "vertices".into(),
        reason: format!(
            "the deflection ρ_max² + pitch² about rotational screw {i} is {d2:e}: every vertex lies on the axis, so μ_eq is unbounded"
        ),
    }
}

/// `Q` of a planar grasp with stiffness `k` holding the object with `vertices` (LBR eq. 8,
/// Definition 2).
///
/// Errors: `Empty`/`NonFinite`/`Degenerate` vertex sets (see [`PlanarVertices::new`]).
pub fn planar_quality(k: &PlanarStiffness, vertices: &[Point2<f64>]) -> Result<PlanarQuality> {
    let verts = PlanarVertices::new(vertices)?;
    let c = planar_core(k)?;
    let u = c.units;
    let centre = Point2::new(c.x.y, -c.x.x); // J x (eq. 7), unit 2^ℓ
    let [cx, cy] = finite(
        "K",
        "centre of compliance",
        centre.coords.map(|x| u.length(x)).into(),
    )?;
    let centre_exponent = max_exponent([centre.x, centre.y]).map(|e| e + u.length);
    let g = measuring_exponent([verts.max_exponent(), centre_exponent]);
    let cg = centre.map(|x| ldexp(x, u.length - g));
    let (farthest_vertex, rho2) = verts.farthest_from_point_scaled(&cg, pow2(-g));
    let mu_eq = equivalent(0, c.mu, rho2, u.force + u.length, g)?;
    let [s1, s2, mu] = finite(
        "K",
        "principal stiffness",
        [
            u.stiffness(c.sigma[0]),
            u.stiffness(c.sigma[1]),
            u.rotational(c.mu),
        ],
    )?;
    let (q, limiting) = limiting(s1, mu_eq);
    let [rho_max] = finite("vertices", "ρ_max", [ldexp(rho2.sqrt(), g)])?;
    Ok(PlanarQuality {
        q,
        sigma: Vector2::new(s1, s2),
        mu,
        mu_eq,
        rho_max,
        center: Point2::new(cx, cy),
        limiting,
        farthest_vertex,
    })
}

/// The stiffness quality of a spatial grasp (LBR eq. 9, Definition 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialQuality {
    /// `Q = min(σ_min, μ_eq,min)`.
    pub q: f64,
    /// Principal translational stiffnesses, ascending.
    pub sigma: Vector3<f64>,
    /// Principal rotational stiffnesses, ascending.
    pub mu: Vector3<f64>,
    /// Equivalent rotational stiffnesses `μ_i / (ρ_max,i² + pitch_i²)` (eq. 9), same order as `mu`.
    pub mu_eq: Vector3<f64>,
    /// Greatest distance from each rotational screw axis to a vertex.
    pub rho_max: Vector3<f64>,
    /// Pitches `v_i·ω_i` of the rotational screws.
    pub pitch: Vector3<f64>,
    /// The point `ω_i × v_i` of each rotational screw axis.
    pub axis_point: [Point3<f64>; 3],
    /// Unit directions `ω_i` of the rotational screws (worst case within repeated eigenspaces).
    pub omega: [Vector3<f64>; 3],
    /// Which term is the minimum.
    pub limiting: Limiting,
    /// Index of the vertex farthest from each screw axis.
    pub farthest_vertex: [usize; 3],
}

/// Deflection² of the unit twist `(Aω, ω)` at `p`: `‖(A − [p]^) ω‖²` = `ρ(p)² + pitch²`.
fn deflection_map(a: &Matrix3<f64>, p: &Point3<f64>) -> Matrix3<f64> {
    a - skew(&p.coords)
}

/// The unit vector of span(`basis[..m]`) with the largest deflection over the vertices, all
/// lengths (`a` and the vertices times `factor`) in one unit.
fn worst_direction(
    a: &Matrix3<f64>,
    verts: &SpatialVertices<'_>,
    factor: f64,
    basis: &[Vector3<f64>],
) -> Vector3<f64> {
    let mut best = (f64::NEG_INFINITY, basis[0]);
    for p in verts.points() {
        let m = deflection_map(a, &(p * factor));
        let g = m.transpose() * m;
        let cand = match basis.len() {
            2 => {
                let (e0, e1) = (basis[0], basis[1]);
                let h = Matrix2::new(
                    e0.dot(&(g * e0)),
                    e0.dot(&(g * e1)),
                    e1.dot(&(g * e0)),
                    e1.dot(&(g * e1)),
                );
                let (l, u) = sym2(&h);
                (l[1], e0 * u[1].x + e1 * u[1].y)
            }
            _ => {
                let (l, u) = sym3(&g);
                (l[2], u[2])
            }
        };
        if cand.0 > best.0 {
            best = cand;
        }
    }
    normalise_sign3(best.1.normalize())
}

/// Two orthonormal vectors orthogonal to the unit vector `w`.
fn complement(w: &Vector3<f64>) -> [Vector3<f64>; 2] {
    let e = if w.x.abs() <= w.y.abs() && w.x.abs() <= w.z.abs() {
        Vector3::x()
    } else if w.y.abs() <= w.z.abs() {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let t1 = w.cross(&e).normalize();
    [t1, w.cross(&t1)]
}

/// `Q` of a spatial grasp with stiffness `k` holding the object with `vertices` (LBR eq. 9,
/// Definition 2); repeated rotational eigenvalues are resolved to the worst case (module docs).
///
/// Errors: `Empty`/`NonFinite`/`Degenerate` vertex sets (see [`SpatialVertices::new`]), or a
/// `Degenerate` object whose vertices all lie on a rotational screw axis of zero pitch.
pub fn spatial_quality(k: &SpatialStiffness, vertices: &[Point3<f64>]) -> Result<SpatialQuality> {
    let verts = SpatialVertices::new(vertices)?;
    let core = spatial_core(k)?;
    let u = core.units;
    let (mu, mut omega) = sym3(&core.kv);
    if mu[0].is_nan() || mu[0] <= 0.0 {
        return Err(GraspqError::NotPositiveDefinite {
            item: "K_V".into(),
            index: 0,
            value: u.rotational(mu[0]),
        });
    }
    // The measuring unit 2^g covers the vertices and every axis point ω × Aω and pitch ω·Aω
    // (|Aω| < 3·2^{e+1} for the largest entry 2^e of A, in the unit 2^ℓ).
    let axes_exponent = max_exponent(core.a.iter().copied()).map(|e| e + u.length + 3);
    let g = measuring_exponent([verts.max_exponent(), axes_exponent]);
    let factor = pow2(-g);
    let a = core.a.map(|x| ldexp(x, u.length - g));
    // Resolve repeated eigenvalues to the worst case over the eigenspace.
    let tol = REPEATED_TOLERANCE * mu[2];
    let gap01 = mu[1] - mu[0] <= tol;
    let gap12 = mu[2] - mu[1] <= tol;
    if gap01 && gap12 {
        let xyz = [Vector3::x(), Vector3::y(), Vector3::z()];
        let w0 = worst_direction(&a, &verts, factor, &xyz);
        let c = complement(&w0);
        let w1 = worst_direction(&a, &verts, factor, &c);
        omega = [w0, w1, normalise_sign3(w0.cross(&w1))];
    } else if gap01 || gap12 {
        let (i, j) = if gap01 { (0, 1) } else { (1, 2) };
        let w = worst_direction(&a, &verts, factor, &[omega[i], omega[j]]);
        let other = omega[i] + omega[j] - w * w.dot(&(omega[i] + omega[j]));
        let other = if other.norm() > 0.5 {
            other.normalize()
        } else {
            // ω_i + ω_j almost parallel to w: the complement is w × ω_k.
            w.cross(&omega[3 - i - j]).normalize()
        };
        omega[i] = w;
        omega[j] = normalise_sign3(other);
    }
    let mut mu_eq = [0.0; 3];
    let mut rho_max = [0.0; 3];
    let mut pitch = [0.0; 3];
    let mut axis_point = [Point3::origin(); 3];
    let mut farthest_vertex = [0; 3];
    for i in 0..3 {
        let v = a * omega[i];
        let axis = ScrewAxis::of_twist(&v, &omega[i]).ok_or_else(|| degenerate_extent(i, 0.0))?;
        let (idx, rho2) = verts.farthest_from_axis_scaled(&axis, factor);
        let d2 = rho2 + axis.pitch * axis.pitch;
        mu_eq[i] = equivalent(i, mu[i], d2, u.force + u.length, g)?;
        [rho_max[i]] = finite("vertices", "ρ_max", [ldexp(rho2.sqrt(), g)])?;
        [pitch[i]] = finite("K", "rotational pitch", [ldexp(axis.pitch, g)])?;
        axis_point[i] = Point3::from(
            finite(
                "K",
                "rotational screw axis",
                axis.point.coords.map(|x| ldexp(x, g)).into(),
            )
            .map(Vector3::from)?,
        );
        farthest_vertex[i] = idx;
    }
    let sigma = finite(
        "K",
        "principal stiffness",
        core.sigma.map(|s| u.stiffness(s)),
    )?;
    let mu = finite(
        "K",
        "principal rotational stiffness",
        mu.map(|m| u.rotational(m)),
    )?;
    let mu_eq_min = mu_eq.iter().copied().fold(f64::INFINITY, f64::min);
    let (q, limiting) = limiting(sigma[0], mu_eq_min);
    Ok(SpatialQuality {
        q,
        sigma: sigma.into(),
        mu: mu.into(),
        mu_eq: mu_eq.into(),
        rho_max: rho_max.into(),
        pitch: pitch.into(),
        axis_point,
        omega,
        limiting,
        farthest_vertex,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix6, Vector6};

    #[test]
    fn planar_block_diagonal() {
        let k = PlanarStiffness::new(Matrix3::from_diagonal(&Vector3::new(4.0, 5.0, 2.0))).unwrap();
        let v = [Point2::new(1.0, 0.0), Point2::new(0.0, -0.5)];
        let q = planar_quality(&k, &v).unwrap();
        assert_eq!(q.mu_eq, 2.0);
        assert_eq!(q.q, 2.0);
        assert_eq!(q.limiting, Limiting::Rotational);
        assert_eq!(q.farthest_vertex, 0);
    }

    #[test]
    fn isotropic_rotation_takes_the_worst_axis() {
        // K = diag(10 I, I): K_V = I (triply repeated), A = 0. Box vertices (±2, ±1, ±0.5),
        // all at |p|² = 5.25: the distance² from an axis u through the origin is
        // 5.25 − (p·u)², worst (5.25) for an axis orthogonal to a vertex; the coordinate axes
        // would give only 5 (z), 4.25 (y) or 1.25 (x).
        let k = SpatialStiffness::new(Matrix6::from_diagonal(&Vector6::new(
            10.0, 10.0, 10.0, 1.0, 1.0, 1.0,
        )))
        .unwrap();
        let mut v = Vec::new();
        for sx in [-2.0, 2.0] {
            for sy in [-1.0, 1.0] {
                for sz in [-0.5, 0.5] {
                    v.push(Point3::new(sx, sy, sz));
                }
            }
        }
        let q = spatial_quality(&k, &v).unwrap();
        assert!((q.mu_eq[0] - 1.0 / 5.25).abs() < 1e-12, "{:?}", q.mu_eq);
        assert!((q.q - 1.0 / 5.25).abs() < 1e-12);
        assert_eq!(q.limiting, Limiting::Rotational);
    }

    #[test]
    fn vertices_on_the_only_axis_are_degenerate() {
        let k = SpatialStiffness::new(Matrix6::from_diagonal(&Vector6::new(
            1.0, 1.0, 1.0, 1.0, 2.0, 3.0,
        )))
        .unwrap();
        let v = [Point3::new(-1.0, 0.0, 0.0), Point3::new(1.0, 0.0, 0.0)];
        assert_eq!(spatial_quality(&k, &v).unwrap_err().kind(), "Degenerate");
    }
}
