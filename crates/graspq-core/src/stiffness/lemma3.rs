//! The stiffness of a three-finger frictionless grasp of a polygon (LBR Lemma 3, eq. 10).
//!
//! Three disc fingers of radius `r` hold a polygon on an edge triplet with preload forces summing
//! to `f_T`. With the frames at the concurrency point of the contact normals,
//! `K = diag(Σ k_i n_i n_iᵀ, μ)`, `μ = f_T (2 a ζ + r)`, where `a` is the circumradius of the
//! triangle formed by the three edge lines and `ζ = Π sin α_i / Σ sin α_i` from its interior
//! angles. `ζ > 0` for compressive grasps (every inward normal points into that triangle),
//! `ζ < 0` for expansive ones (every normal points out of it, LBR footnote 5); any other
//! combination of normals does not positively span the plane, so there is no equilibrium.
use crate::error::{GraspqError, Result};
use crate::geometry::frame::PlanarFrameChange;
use crate::geometry::scale::{ldexp, max_exponent};
use crate::stiffness::matrix::PlanarStiffness;
use crate::stiffness::springs::unit_normal;
use crate::stiffness::units::unrepresentable;
use nalgebra::{Matrix2, Matrix3, Point2, Vector2};

/// Edge lines closer to parallel than this (`|n_i × n_j|`) make the triplet degenerate.
pub const PARALLEL_TOLERANCE: f64 = 1e-9;

/// The result of LBR Lemma 3 for one edge triplet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeFingerStiffness {
    /// `K = diag(Σ k_i n_i n_iᵀ, μ)` with the origin at the concurrency point (eq. 10).
    pub matrix: Matrix3<f64>,
    /// `μ = f_T (2 a ζ + r)`.
    pub mu: f64,
    /// Circumradius `a` of the triangle of the three edge lines.
    pub circumradius: f64,
    /// `ζ = ± Π sin α_i / Σ sin α_i` (+ compressive, − expansive); `ζ ≤ 1/4`.
    pub zeta: f64,
    /// The triangle's vertices; `triangle[i]` is opposite edge line `i`.
    pub triangle: [Point2<f64>; 3],
}

impl ThreeFingerStiffness {
    /// `K` with the body origin at `origin` instead of the concurrency point `p` (both in the
    /// polygon's coordinates): `K̄ = Tᵀ K T` with `T` moving the origin by `origin − p` (eq. 3).
    pub fn expressed_at(&self, p: &Point2<f64>, origin: &Point2<f64>) -> Result<Matrix3<f64>> {
        let t = PlanarFrameChange::translation(origin - p)?;
        let k = PlanarStiffness::new(self.matrix)?;
        Ok(*k.transform(&t).matrix())
    }
}

fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// LBR Lemma 3: `edge_points[i]` is any point of edge line `i` (e.g. the contact), `normals[i]`
/// its inward unit normal, `k[i] ≥ 0` the contact stiffness, `f_total > 0` the total preload and
/// `finger_radius ≥ 0`.
///
/// Errors: `NonFinite`, `NotUnit` normals, `OutOfRange` stiffness/preload/radius, `Degenerate`
/// when two edge lines are parallel or the normals do not positively span the plane.
pub fn three_finger_polygon_stiffness(
    edge_points: &[Point2<f64>; 3],
    normals: &[Vector2<f64>; 3],
    k: &[f64; 3],
    f_total: f64,
    finger_radius: f64,
) -> Result<ThreeFingerStiffness> {
    let mut n = [Vector2::zeros(); 3];
    for i in 0..3 {
        for (j, &x) in edge_points[i].coords.iter().enumerate() {
            if !x.is_finite() {
                return Err(GraspqError::NonFinite {
                    item: "edge_points".into(),
                    index: 2 * i + j,
                    value: x,
                });
            }
        }
        n[i] = unit_normal("normals", i, &normals[i])?;
    }
    let positive = |item: &str, index: usize, value: f64, strict: bool| -> Result<f64> {
        if !value.is_finite() {
            return Err(GraspqError::NonFinite {
                item: item.into(),
                index,
                value,
            });
        }
        if value < 0.0 || (strict && value == 0.0) {
            return Err(GraspqError::OutOfRange {
                item: item.into(),
                index,
                requirement: if strict { "> 0" } else { ">= 0" }.into(),
                value,
            });
        }
        Ok(value)
    };
    for (i, &ki) in k.iter().enumerate() {
        positive("k", i, ki, false)?;
    }
    let f_total = positive("f_total", 0, f_total, true)?;
    let r = positive("finger_radius", 0, finger_radius, false)?;

    // Triangle vertex i = intersection of the lines j, l (the two other than i).
    // Lengths in the unit 2^e of the largest coordinate (exact), restored at the end: the
    // triangle's sides can neither overflow nor underflow, and the result is homogeneous.
    let e = max_exponent(edge_points.iter().flat_map(|p| [p.x, p.y])).unwrap_or(0);
    let edge_points = edge_points.map(|p| p.map(|x| ldexp(x, -e)));
    let c: [f64; 3] = std::array::from_fn(|i| n[i].dot(&edge_points[i].coords));
    let mut triangle = [Point2::origin(); 3];
    let mut sines = [0.0; 3];
    for i in 0..3 {
        let (j, l) = ((i + 1) % 3, (i + 2) % 3);
        let det = cross(&n[j], &n[l]);
        if det.abs() < PARALLEL_TOLERANCE {
            return Err(GraspqError::Degenerate {
                item: "edges".into(),
                reason: format!(
                    "edge lines {j} and {l} are parallel (|n_{j} × n_{l}| = {:e})",
                    det.abs()
                ),
            });
        }
        let m = Matrix2::new(n[j].x, n[j].y, n[l].x, n[l].y);
        let x = m
            .try_inverse()
            .map(|inv| inv * Vector2::new(c[j], c[l]))
            .unwrap_or_else(Vector2::zeros);
        triangle[i] = Point2::from(x);
        sines[i] = det.abs(); // sine of the interior angle at vertex i
    }
    let side = (triangle[1] - triangle[2]).norm();
    let circumradius = side / (2.0 * sines[0]);
    let scale = (triangle[0] - triangle[1]).norm().max(side);
    let mut zeta = sines.iter().product::<f64>() / sines.iter().sum::<f64>();
    // The triangle's orientation is meaningful only when it is resolved against the size of the
    // coordinates it was computed from (a relative test: no length unit enters).
    let reach = edge_points
        .iter()
        .map(|p| p.coords.amax())
        .fold(0.0_f64, f64::max);
    if scale > 1e-12 * reach {
        let side_of: [f64; 3] = std::array::from_fn(|i| n[i].dot(&(triangle[i] - edge_points[i])));
        if side_of.iter().all(|&s| s < 0.0) {
            zeta = -zeta;
        } else if !side_of.iter().all(|&s| s > 0.0) {
            return Err(GraspqError::Degenerate {
                item: "normals".into(),
                reason: format!(
                    "the inward normals do not positively span the plane (signed distances of the opposite triangle vertices: {:?}): no equilibrium",
                    side_of.map(|x| ldexp(x, e))
                ),
            });
        }
    }
    let mu = ldexp(f_total * (2.0 * circumradius * zeta + ldexp(r, -e)), e);
    let circumradius = ldexp(circumradius, e);
    let triangle = triangle.map(|p| p.map(|x| ldexp(x, e)));
    let mut extent = triangle
        .iter()
        .flat_map(|p| [p.x, p.y])
        .chain([circumradius]);
    if let Some(bad) = extent.find(|x| !x.is_finite()) {
        return Err(unrepresentable(
            "edge_points",
            "triangle of the edge lines",
            bad,
        ));
    }
    if !mu.is_finite() {
        return Err(unrepresentable(
            "f_total",
            "rotational stiffness μ = f_T (2aζ + r)",
            mu,
        ));
    }
    let k11: Matrix2<f64> = (0..3).map(|i| n[i] * n[i].transpose() * k[i]).sum();
    if let Some(&bad) = k11.iter().find(|x| !x.is_finite()) {
        return Err(unrepresentable(
            "k",
            "translational stiffness Σ k n nᵀ",
            bad,
        ));
    }
    let matrix = Matrix3::new(
        k11[(0, 0)],
        k11[(0, 1)],
        0.0,
        k11[(1, 0)],
        k11[(1, 1)],
        0.0,
        0.0,
        0.0,
        mu,
    );
    Ok(ThreeFingerStiffness {
        matrix,
        mu,
        circumradius,
        zeta,
        triangle,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stiffness::quality::planar_quality;

    fn hexagon(b: f64) -> Vec<Point2<f64>> {
        (0..6)
            .map(|i| {
                let t = std::f64::consts::PI / 3.0 * i as f64;
                Point2::new(b * t.cos(), b * t.sin())
            })
            .collect()
    }

    #[test]
    fn example2_hexagon_alternate_edges() {
        // LBR Example 2: regular hexagon of side b, zero-radius fingers on alternate edges:
        // aζ = (√3/4) b and, with p at the centre, Q = μ_eq = (√3/2) f_T / b.
        let b = 2.0;
        let v = hexagon(b);
        let mut pts = [Point2::origin(); 3];
        let mut ns = [Vector2::zeros(); 3];
        for (slot, e) in [0usize, 2, 4].iter().enumerate() {
            let (p, q) = (v[*e], v[(*e + 1) % 6]);
            let mid = Point2::from((p.coords + q.coords) / 2.0);
            pts[slot] = mid;
            ns[slot] = -mid.coords.normalize();
        }
        let f_t = 0.01;
        let g = three_finger_polygon_stiffness(&pts, &ns, &[100.0; 3], f_t, 0.0).unwrap();
        assert!((g.circumradius * g.zeta - 3f64.sqrt() / 4.0 * b).abs() < 1e-12);
        assert!((g.zeta - 0.25).abs() < 1e-12);
        let q = planar_quality(&PlanarStiffness::new(g.matrix).unwrap(), &v).unwrap();
        assert!((q.q - 3f64.sqrt() / 2.0 * f_t / b).abs() < 1e-12);
        // The same grasp seen from another origin has the same Q.
        let k2 = g
            .expressed_at(&Point2::origin(), &Point2::new(1.0, -0.5))
            .unwrap();
        let v2: Vec<_> = v
            .iter()
            .map(|p| p - nalgebra::Vector2::new(1.0, -0.5))
            .collect();
        let q2 = planar_quality(&PlanarStiffness::new(k2).unwrap(), &v2).unwrap();
        assert!((q2.q - q.q).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_triplets() {
        let pts = [
            Point2::new(0.0, -1.0),
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 0.0),
        ];
        let ns = [Vector2::y(), -Vector2::y(), -Vector2::x()];
        let e = three_finger_polygon_stiffness(&pts, &ns, &[1.0; 3], 1.0, 0.0).unwrap_err();
        assert_eq!(e.kind(), "Degenerate");
        let e = three_finger_polygon_stiffness(&pts, &ns, &[1.0; 3], 0.0, 0.0).unwrap_err();
        assert_eq!(e.kind(), "OutOfRange");
        // Normals that do not positively span.
        let pts = [
            Point2::new(0.0, 0.0),
            Point2::new(1.0, 0.0),
            Point2::new(0.0, 1.0),
        ];
        let ns = [
            Vector2::new(0.0, 1.0),
            Vector2::new(-1.0, 1.0) / 2f64.sqrt(),
            Vector2::new(-1.0, 0.0),
        ];
        let e = three_finger_polygon_stiffness(&pts, &ns, &[1.0; 3], 1.0, 0.0).unwrap_err();
        assert_eq!(e.kind(), "Degenerate");
    }
}
