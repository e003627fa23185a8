//! LBR Example 1 (section IV), the paper's object and grasps built once for the demo, the tests
//! and the docs: a regular pentagon of edge `a` with vertices `A, B, C, D, E` clockwise from the
//! top (`A` opposite the edge `CD`, `x ∥ CD`, origin at the centre), and three frictional
//! fingers with `k_n = k_t = k`: one at the midpoint of `CD`, two on `AB` and `AE` at distance
//! `λa` from `A`. With equal springs `K11 = 3kI`, `K12 = k Σ (−y_i, x_i)`, `K22 = k Σ |r_i|²`,
//! so the centre of compliance is the centroid of the contacts.
//!
//! The paper reports `Q = 2.34k` at `λ = 1` and `1.98k` for Mirtich and Canny's fingers at
//! `A, C, D` ([`LBR_EXAMPLE1_PAPER_Q`], [`LBR_EXAMPLE1_PAPER_Q_ACD`]); both follow from the
//! exact geometry, not from the rounded matrix the paper prints.
use super::springs::planar_spring_stiffness;
use crate::Result;
use nalgebra::{Matrix3, Point2, Vector2};
use std::f64::consts::{FRAC_PI_2, PI};

/// The paper's `Q / k` of the grasp at `λ = 1` (fingers at mid-`CD`, `B` and `E`).
pub const LBR_EXAMPLE1_PAPER_Q: f64 = 2.34;
/// The paper's `Q / k` of Mirtich and Canny's grasp (fingers at `A`, `C`, `D`).
pub const LBR_EXAMPLE1_PAPER_Q_ACD: f64 = 1.98;

/// Vertices `A, B, C, D, E` (clockwise from the top) of the regular pentagon of edge `a`,
/// centred at the origin, `CD` horizontal at the bottom.
pub fn lbr_pentagon(a: f64) -> [Point2<f64>; 5] {
    let r = a / (2.0 * (PI / 5.0).sin());
    std::array::from_fn(|i| {
        let t = FRAC_PI_2 - 2.0 * PI / 5.0 * i as f64;
        Point2::new(r * t.cos(), r * t.sin())
    })
}

/// The inward unit normal of the clockwise edge `p → q`.
fn inward(p: &Point2<f64>, q: &Point2<f64>) -> Vector2<f64> {
    Vector2::new(q.y - p.y, p.x - q.x).normalize()
}

/// The fingers of the family of Example 1 and their inward normals: mid-`CD`, then on `AB`
/// and on `AE` at distance `λa` from `A` (`λ = 1`: at `B` and `E`).
pub fn lbr_example1_fingers(a: f64, lambda: f64) -> ([Point2<f64>; 3], [Vector2<f64>; 3]) {
    let [pa, pb, pc, pd, pe] = lbr_pentagon(a);
    let at = |p: &Point2<f64>, q: &Point2<f64>, t: f64| p + (q - p) * t;
    (
        [
            at(&pc, &pd, 0.5),
            at(&pa, &pb, lambda),
            at(&pa, &pe, lambda),
        ],
        [inward(&pc, &pd), inward(&pa, &pb), inward(&pe, &pa)],
    )
}

/// Mirtich and Canny's grasp of the pentagon: fingers at the vertices `A`, `C`, `D`, each
/// pushing towards the centre.
pub fn lbr_example1_vertex_fingers(a: f64) -> ([Point2<f64>; 3], [Vector2<f64>; 3]) {
    let v = lbr_pentagon(a);
    let fingers = [v[0], v[2], v[3]];
    (fingers, fingers.map(|p| -p.coords.normalize()))
}

/// The planar stiffness `K` (LBR Example 1's model: linear springs `k_n = k_t = k`) of the
/// fingers of [`lbr_example1_fingers`] at `λ`.
pub fn lbr_example1_stiffness(a: f64, k: f64, lambda: f64) -> Result<Matrix3<f64>> {
    let (fingers, normals) = lbr_example1_fingers(a, lambda);
    planar_spring_stiffness(&fingers, &normals, &[k], &[k])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pentagon_has_edge_a_and_a_horizontal_bottom_edge() {
        let v = lbr_pentagon(2.0);
        for i in 0..5 {
            assert!(((v[(i + 1) % 5] - v[i]).norm() - 2.0).abs() < 1e-12);
        }
        assert!((v[2].y - v[3].y).abs() < 1e-12 && v[2].x > v[3].x);
        assert!(v[0].x.abs() < 1e-12 && v[0].y > 0.0);
        // λ = 1 puts the fingers at B and E with the edges' normals
        let (f, n) = lbr_example1_fingers(2.0, 1.0);
        assert!((f[1] - v[1]).norm() < 1e-12 && (f[2] - v[4]).norm() < 1e-12);
        assert!((n[0] - Vector2::y()).norm() < 1e-12);
    }
}
