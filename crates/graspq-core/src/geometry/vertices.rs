//! Validated vertex sets of an object (its boundary or hull vertices), with the distances LBR
//! section IV needs: `ρ_max`, the greatest distance from a point (planar, eq. 8) or from a screw
//! axis (spatial, eq. 9) to the object. Both distances are convex in the object point, so over a
//! polygon or polytope the maximum is attained at a vertex and the vertices suffice.
//!
//! The sets borrow the caller's slice: validation allocates nothing. The `*_scaled` queries
//! measure the points multiplied by a power of two (exact), so callers can measure in a unit in
//! which the object is of order one and no squared distance overflows or underflows.
use crate::error::{GraspqError, Result};
use crate::geometry::scale::max_exponent;
use crate::geometry::screw::ScrewAxis;
use nalgebra::{Point2, Point3};

fn validate<const D: usize>(item: &str, coords: impl Iterator<Item = [f64; D]>) -> Result<usize> {
    let mut n = 0;
    let mut first = [0.0; D];
    let mut spread = false;
    for (i, c) in coords.enumerate() {
        for (j, &x) in c.iter().enumerate() {
            if !x.is_finite() {
                return Err(GraspqError::NonFiniteAt {
                    item: item.to_string(),
                    index: vec![i, j],
                    value: x,
                });
            }
        }
        if i == 0 {
            first = c;
        } else {
            // Exact comparison: a squared distance would underflow for tiny objects.
            spread |= c != first;
        }
        n += 1;
    }
    if n == 0 {
        return Err(GraspqError::Empty {
            item: item.to_string(),
            min: 1,
        });
    }
    if !spread {
        return Err(GraspqError::Degenerate {
            item: item.to_string(),
            reason: format!(
                "all {n} vertices coincide with vertex 0 at {first:?}: the object has no extent"
            ),
        });
    }
    Ok(n)
}

/// `(index, value)` of the largest squared distance `d2(p)` over non-empty `points`; ties go to
/// the lowest index.
fn farthest<P>(points: &[P], d2: impl Fn(&P) -> f64) -> (usize, f64) {
    let mut best = (0, f64::NEG_INFINITY);
    for (i, p) in points.iter().enumerate() {
        let v = d2(p);
        if v > best.1 {
            best = (i, v);
        }
    }
    best
}

/// A nonempty set of finite planar vertices that do not all coincide.
#[derive(Debug, Clone, Copy)]
pub struct PlanarVertices<'a> {
    points: &'a [Point2<f64>],
}

impl<'a> PlanarVertices<'a> {
    /// Validates `points`: errors `Empty`, `NonFinite` (`points[i, j]`), or `Degenerate`
    /// when every vertex coincides (no extent, so `ρ_max` could vanish).
    pub fn new(points: &'a [Point2<f64>]) -> Result<Self> {
        validate::<2>("vertices", points.iter().map(|p| [p.x, p.y]))?;
        Ok(Self { points })
    }

    /// The vertices.
    pub fn points(&self) -> &'a [Point2<f64>] {
        self.points
    }

    /// The farthest vertex from `c`: `(index, squared distance)` — `ρ_max²` of LBR eq. 8 when
    /// `c` is the centre of compliance. Ties go to the lowest index.
    pub fn farthest_from_point(&self, c: &Point2<f64>) -> (usize, f64) {
        farthest(self.points, |p| (p - c).norm_squared())
    }

    /// [`Self::farthest_from_point`] for the points multiplied by `factor` (a power of two).
    pub fn farthest_from_point_scaled(&self, c: &Point2<f64>, factor: f64) -> (usize, f64) {
        farthest(self.points, |p| (p * factor - c).norm_squared())
    }

    /// The binary exponent of the largest coordinate magnitude (`None` if all are zero).
    pub fn max_exponent(&self) -> Option<i32> {
        max_exponent(self.points.iter().flat_map(|p| [p.x, p.y]))
    }
}

/// A nonempty set of finite spatial vertices that do not all coincide.
#[derive(Debug, Clone, Copy)]
pub struct SpatialVertices<'a> {
    points: &'a [Point3<f64>],
}

impl<'a> SpatialVertices<'a> {
    /// Validates `points` (see [`PlanarVertices::new`]; `points[i, j]`).
    pub fn new(points: &'a [Point3<f64>]) -> Result<Self> {
        validate::<3>("vertices", points.iter().map(|p| [p.x, p.y, p.z]))?;
        Ok(Self { points })
    }

    /// The vertices.
    pub fn points(&self) -> &'a [Point3<f64>] {
        self.points
    }

    /// The farthest vertex from `c`: `(index, squared distance)`.
    pub fn farthest_from_point(&self, c: &Point3<f64>) -> (usize, f64) {
        farthest(self.points, |p| (p - c).norm_squared())
    }

    /// The farthest vertex from the screw axis: `(index, squared distance)` — `ρ_max,i²` of LBR
    /// eq. 9. Ties go to the lowest index.
    pub fn farthest_from_axis(&self, axis: &ScrewAxis) -> (usize, f64) {
        farthest(self.points, |p| axis.distance_squared(p))
    }

    /// [`Self::farthest_from_axis`] for the points multiplied by `factor` (a power of two).
    pub fn farthest_from_axis_scaled(&self, axis: &ScrewAxis, factor: f64) -> (usize, f64) {
        farthest(self.points, |p| axis.distance_squared(&(p * factor)))
    }

    /// The binary exponent of the largest coordinate magnitude (`None` if all are zero).
    pub fn max_exponent(&self) -> Option<i32> {
        max_exponent(self.points.iter().flat_map(|p| [p.x, p.y, p.z]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn farthest_vertex_of_a_square() {
        let sq = [
            Point2::new(0.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 1.0),
            Point2::new(0.0, 1.0),
        ];
        let v = PlanarVertices::new(&sq).unwrap();
        let (i, d2) = v.farthest_from_point(&Point2::new(0.5, 0.5));
        assert_eq!(i, 1);
        assert!((d2 - 2.5).abs() < 1e-15);
    }

    #[test]
    fn rejects_empty_nonfinite_and_coincident() {
        assert_eq!(PlanarVertices::new(&[]).unwrap_err().kind(), "Empty");
        let bad = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, f64::INFINITY, 0.0),
        ];
        match SpatialVertices::new(&bad).unwrap_err() {
            GraspqError::NonFiniteAt { index, .. } => assert_eq!(index, vec![1, 1]),
            e => panic!("{e}"),
        }
        let same = [Point2::new(1.0, 1.0); 3];
        assert_eq!(PlanarVertices::new(&same).unwrap_err().kind(), "Degenerate");
    }
}
