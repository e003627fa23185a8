//! Orthographic views: a view is a pair of orthonormal screen axes `(right, up)` in object
//! coordinates; the viewer looks along `−toward`, `toward = right × up`. The three standard views
//! are those of an engineering drawing (first two letters: the screen axes).
use nalgebra::{Point3, Vector3};

/// An orthographic view direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum View {
    /// Front: `x` to the right, `z` up, the viewer on the −y side.
    Front,
    /// Top: `x` to the right, `y` up, the viewer above (+z).
    Top,
    /// Side: `y` to the right, `z` up, the viewer on the +x side.
    Side,
    /// Any orthonormal screen axes (`right` is normalised, `up` made orthogonal to it).
    Custom {
        /// Screen x in object coordinates.
        right: Vector3<f64>,
        /// Screen y (up) in object coordinates.
        up: Vector3<f64>,
    },
}

impl View {
    /// The three standard views: front, top, side.
    pub const STANDARD: [View; 3] = [View::Front, View::Top, View::Side];

    /// `(right, up, toward)`: the screen axes and the unit vector toward the viewer.
    pub fn axes(&self) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let (r, u) = match *self {
            View::Front => (Vector3::x(), Vector3::z()),
            View::Top => (Vector3::x(), Vector3::y()),
            View::Side => (Vector3::y(), Vector3::z()),
            View::Custom { right, up } => {
                let r = right.try_normalize(1e-300).unwrap_or_else(Vector3::x);
                let u = up - r * r.dot(&up);
                let u = u
                    .try_normalize(1e-300)
                    .unwrap_or_else(|| crate::mesh::tangent_basis(&r).0);
                (r, u)
            }
        };
        (r, u, r.cross(&u))
    }

    /// The view's name and its screen axes, e.g. `"front (x →, z ↑)"`.
    pub fn caption(&self) -> String {
        let (r, u, _) = self.axes();
        let name = |v: Vector3<f64>| -> String {
            for (k, s) in ["x", "y", "z"].iter().enumerate() {
                if (v[k].abs() - 1.0).abs() < 1e-12 {
                    return if v[k] > 0.0 {
                        s.to_string()
                    } else {
                        format!("−{s}")
                    };
                }
            }
            format!("({:.2}, {:.2}, {:.2})", v.x, v.y, v.z)
        };
        let label = match self {
            View::Front => "front",
            View::Top => "top",
            View::Side => "side",
            View::Custom { .. } => "view",
        };
        format!("{label} ({} →, {} ↑)", name(r), name(u))
    }

    /// The screen coordinates `(right·p, up·p)` of `p` (y up, in object units).
    pub fn project(&self, p: &Point3<f64>) -> (f64, f64) {
        let (r, u, _) = self.axes();
        (r.dot(&p.coords), u.dot(&p.coords))
    }
}

/// Object units → px within one panel: `px = left + s (x − x0)`, `py = top + s (y1 − y)`
/// (screen y grows downward).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenMap {
    /// Pixels per object unit.
    pub scale: f64,
    /// Object x at the panel's left edge.
    pub x0: f64,
    /// Object y at the panel's top edge.
    pub y1: f64,
    /// The panel's left edge in px.
    pub left: f64,
    /// The panel's top edge in px.
    pub top: f64,
}

impl ScreenMap {
    /// Pixel coordinates of the view coordinates `(x, y)`.
    pub fn px(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            self.left + self.scale * (x - self.x0),
            self.top + self.scale * (self.y1 - y),
        )
    }
}

/// The convex hull of 2-D points, counter-clockwise (y up), without collinear points (Andrew's
/// monotone chain); fewer than 3 distinct points are returned as they are.
pub fn convex_hull_2d(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|q| q.0.is_finite() && q.1.is_finite())
        .collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_views_are_right_handed() {
        for v in View::STANDARD {
            let (r, u, t) = v.axes();
            assert!((r.cross(&u) - t).norm() < 1e-15 && r.dot(&u).abs() < 1e-15);
        }
        assert_eq!(View::Front.axes().2, -Vector3::y());
        assert_eq!(View::Front.caption(), "front (x →, z ↑)");
        assert_eq!(View::Side.project(&Point3::new(1.0, 2.0, 3.0)), (2.0, 3.0));
    }

    #[test]
    fn hull_of_a_square_with_inner_points() {
        let pts = [
            (0.0, 0.0),
            (1.0, 0.0),
            (0.5, 0.5),
            (1.0, 1.0),
            (0.0, 1.0),
            (0.5, 0.0),
        ];
        let h = convex_hull_2d(&pts);
        assert_eq!(h, vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
    }
}
