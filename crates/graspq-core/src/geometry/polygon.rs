//! Simple planar polygons, validated: the objects of LBR section V (fixtures of polygons).
//!
//! A [`Polygon`] keeps its vertices in the caller's order, so edge `i` always runs from input
//! vertex `i` to input vertex `i + 1` (mod `n`), whichever way the caller went round. Internally
//! everything that depends on orientation (inward normals, the counter-clockwise vertex list) is
//! normalised to counter-clockwise, so a clockwise input gives the same fixtures with the same edge
//! indices.
//!
//! Validation (docs/design.md, "Bad input"): at least three vertices, all finite, no two coinciding,
//! not all collinear, and no two edges crossing or touching other than adjacent edges at their
//! shared vertex (the polygon is *simple*). Collinear consecutive edges (a vertex with a straight
//! angle) are allowed.
//!
//! **Units.** Every test and every derived quantity (edge directions and lengths, convexity,
//! hull, geometric centre, area) is computed in the polygon's [`LocalFrame2`]: coordinates
//! relative to its bounding-box centre, in a power-of-two unit near its size. There all
//! tolerances are relative by construction and nothing cancels or overflows, so a polygon
//! shifted by 1e6 or scaled by 1e±200 is validated exactly as the original (a shoelace area of
//! raw coordinates lost the shape to cancellation, and the area of a huge polygon overflowed, so
//! both were called collinear).
use crate::error::{GraspqError, Result};
use crate::geometry::scale::{LocalFrame2, ldexp};
use nalgebra::{Point2, Vector2};

/// One edge of a [`Polygon`], in the caller's indexing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolygonEdge {
    /// The edge index: the edge runs from input vertex `index` to `index + 1` (mod `n`).
    pub index: usize,
    /// Input vertex `index`.
    pub start: Point2<f64>,
    /// Input vertex `index + 1` (mod `n`).
    pub end: Point2<f64>,
    /// Unit vector from `start` to `end`.
    pub direction: Vector2<f64>,
    /// Length of the edge.
    pub length: f64,
    /// Unit normal pointing into the polygon (LBR's `n_i`, the direction a frictionless finger
    /// on this edge pushes).
    pub inward_normal: Vector2<f64>,
}

impl PolygonEdge {
    /// The point at arc length `t` from `start` along the edge (or its extension).
    pub fn point_at(&self, t: f64) -> Point2<f64> {
        self.start + self.direction * t
    }
}

/// A validated simple polygon (either orientation on input).
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    vertices: Vec<Point2<f64>>,
    /// The vertices in `frame` (bounding box centred, size of order one).
    local: Vec<Point2<f64>>,
    frame: LocalFrame2,
    input_ccw: bool,
    /// Bounding-box diagonal in `frame`'s unit.
    local_scale: f64,
}

fn cross(a: Vector2<f64>, b: Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Signed area of the closed vertex loop (shoelace formula, about vertex 0 so that a distant
/// origin does not cancel the shape away): positive when counter-clockwise.
pub fn signed_area(v: &[Point2<f64>]) -> f64 {
    let n = v.len();
    if n == 0 {
        return 0.0;
    }
    (1..n.saturating_sub(1))
        .map(|i| cross(v[i] - v[0], v[i + 1] - v[0]))
        .sum::<f64>()
        / 2.0
}

/// Whether the closed segments `[a, b]` and `[c, d]` share a point (tolerance `tol`), and one such
/// point.
fn segments_meet(
    a: Point2<f64>,
    b: Point2<f64>,
    c: Point2<f64>,
    d: Point2<f64>,
    tol: f64,
) -> Option<Point2<f64>> {
    let dist = |p: Point2<f64>, s: Point2<f64>, e: Point2<f64>| -> f64 {
        let se = e - s;
        let t = ((p - s).dot(&se) / se.norm_squared()).clamp(0.0, 1.0);
        (p - (s + se * t)).norm()
    };
    let (r, s) = (b - a, d - c);
    let den = cross(r, s);
    if den.abs() > tol * (r.norm() + s.norm()) {
        let t = cross(c - a, s) / den;
        let u = cross(c - a, r) / den;
        let (ta, tc) = (tol / r.norm(), tol / s.norm());
        if t >= -ta && t <= 1.0 + ta && u >= -tc && u <= 1.0 + tc {
            return Some(a + r * t.clamp(0.0, 1.0));
        }
    }
    // Near-parallel or endpoint contact: an endpoint of one within `tol` of the other.
    for (p, s0, e0) in [(a, c, d), (b, c, d), (c, a, b), (d, a, b)] {
        if dist(p, s0, e0) <= tol {
            return Some(p);
        }
    }
    None
}

impl Polygon {
    /// Validates `vertices` as a simple polygon (see the module documentation for the rules).
    ///
    /// Errors: `Degenerate` for fewer than three vertices, two coinciding vertices, all vertices
    /// collinear, or two edges that cross or touch (naming the edges and the point); `NonFinite`
    /// (`vertices[i, j]`) for NaN or infinite coordinates.
    pub fn new(vertices: &[Point2<f64>]) -> Result<Self> {
        let n = vertices.len();
        for (i, p) in vertices.iter().enumerate() {
            for (j, &x) in [p.x, p.y].iter().enumerate() {
                if !x.is_finite() {
                    return Err(GraspqError::NonFiniteAt {
                        item: "vertices".into(),
                        index: vec![i, j],
                        value: x,
                    });
                }
            }
        }
        if n < 3 {
            return Err(GraspqError::Degenerate {
                item: "vertices".into(),
                reason: format!("a polygon needs at least 3 vertices, got {n}"),
            });
        }
        let coincide = |i: usize, j: usize| GraspqError::Degenerate {
            item: "vertices".into(),
            reason: format!(
                "vertices {i} and {j} coincide at ({}, {}): repeated vertex",
                vertices[i].x, vertices[i].y
            ),
        };
        let frame = LocalFrame2::of_points(vertices).ok_or_else(|| coincide(0, 1))?;
        let local: Vec<Point2<f64>> = vertices.iter().map(|p| frame.to_local(p)).collect();
        let (mut lo, mut hi) = (local[0], local[0]);
        for p in &local {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let scale = (hi - lo).norm();
        let tol = 1e-12 * scale;
        for i in 0..n {
            for j in i + 1..n {
                if (local[i] - local[j]).norm() <= tol {
                    return Err(coincide(i, j));
                }
            }
        }
        // All on one line (checked before simplicity, which such a loop also fails).
        let far = local
            .iter()
            .max_by(|a, b| {
                (*a - local[0])
                    .norm_squared()
                    .total_cmp(&(*b - local[0]).norm_squared())
            })
            .map(|p| p - local[0])
            .unwrap_or_else(Vector2::zeros);
        let line = far / far.norm().max(f64::MIN_POSITIVE);
        let collinear = || GraspqError::Degenerate {
            item: "vertices".into(),
            reason: format!("all {n} vertices are collinear: the polygon has no area"),
        };
        if local
            .iter()
            .all(|p| cross(line, p - local[0]).abs() <= 1e-12 * scale)
        {
            return Err(collinear());
        }
        // Simplicity: adjacent edges must not fold back; non-adjacent edges must not meet.
        for i in 0..n {
            let (a, b) = (local[i], local[(i + 1) % n]);
            let c = local[(i + 2) % n];
            let (u, w) = (b - a, c - b);
            if cross(u, w).abs() <= 1e-12 * u.norm() * w.norm() && u.dot(&w) < 0.0 {
                return Err(GraspqError::Degenerate {
                    item: "vertices".into(),
                    reason: format!(
                        "edges {i} and {} fold back onto each other at vertex {}: the polygon is not simple",
                        (i + 1) % n,
                        (i + 1) % n
                    ),
                });
            }
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue; // adjacent through vertex 0
                }
                let (c, d) = (local[j], local[(j + 1) % n]);
                if let Some(p) = segments_meet(a, b, c, d, tol) {
                    let p = frame.to_global(&p);
                    return Err(GraspqError::Degenerate {
                        item: "vertices".into(),
                        reason: format!(
                            "edges {i} and {j} intersect at ({:.6}, {:.6}): the polygon is not simple",
                            p.x, p.y
                        ),
                    });
                }
            }
        }
        let area = signed_area(&local);
        if area.abs() <= 1e-12 * scale * scale {
            return Err(collinear());
        }
        Ok(Self {
            vertices: vertices.to_vec(),
            local,
            frame,
            input_ccw: area > 0.0,
            local_scale: scale,
        })
    }

    /// Builds from `[x, y]` rows (see [`Polygon::new`]).
    pub fn from_rows(rows: &[[f64; 2]]) -> Result<Self> {
        let v: Vec<Point2<f64>> = rows.iter().map(|r| Point2::new(r[0], r[1])).collect();
        Self::new(&v)
    }

    /// Number of vertices (= number of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always `false` (a polygon has at least three vertices); for clippy's `len` convention.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The vertices in the caller's order.
    pub fn vertices(&self) -> &[Point2<f64>] {
        &self.vertices
    }

    /// Whether the caller listed the vertices counter-clockwise.
    pub fn input_is_ccw(&self) -> bool {
        self.input_ccw
    }

    /// The vertices normalised to counter-clockwise order, starting at input vertex 0.
    pub fn ccw_vertices(&self) -> Vec<Point2<f64>> {
        if self.input_ccw {
            self.vertices.clone()
        } else {
            let mut v = vec![self.vertices[0]];
            v.extend(self.vertices[1..].iter().rev());
            v
        }
    }

    /// Area (positive).
    pub fn area(&self) -> f64 {
        ldexp(signed_area(&self.local).abs(), 2 * self.frame.exponent)
    }

    /// Diagonal of the bounding box: the length scale used for tolerances.
    pub fn scale(&self) -> f64 {
        self.frame.length(self.local_scale)
    }

    /// The local frame in which the polygon is validated and measured (module docs).
    pub fn local_frame(&self) -> LocalFrame2 {
        self.frame
    }

    /// The same polygon in its local frame (vertices `local_frame().to_local(v)`, same edge
    /// indices and orientation), whose own local frame is the identity: the form in which the
    /// fixture solvers work.
    pub fn normalised(&self) -> Polygon {
        Polygon {
            vertices: self.local.clone(),
            local: self.local.clone(),
            frame: LocalFrame2 {
                origin: Vector2::zeros(),
                exponent: 0,
            },
            input_ccw: self.input_ccw,
            local_scale: self.local_scale,
        }
    }

    /// Edge `i` (from input vertex `i` to `i + 1`), with its inward unit normal.
    ///
    /// # Panics
    /// If `i >= len()` (a programming error, not user input).
    pub fn edge(&self, i: usize) -> PolygonEdge {
        let n = self.vertices.len();
        assert!(i < n, "edge index {i} out of range for a {n}-gon");
        let j = (i + 1) % n;
        // Direction and length from the local coordinates: no overflow, no unit.
        let d = self.local[j] - self.local[i];
        let local_length = d.norm();
        let direction = d / local_length;
        let left = Vector2::new(-direction.y, direction.x);
        let inward_normal = if self.input_ccw { left } else { -left };
        PolygonEdge {
            index: i,
            start: self.vertices[i],
            end: self.vertices[j],
            direction,
            length: self.frame.length(local_length),
            inward_normal,
        }
    }

    /// All edges in input order.
    pub fn edges(&self) -> Vec<PolygonEdge> {
        (0..self.len()).map(|i| self.edge(i)).collect()
    }

    /// Whether every interior angle is at most 180°.
    pub fn is_convex(&self) -> bool {
        let v = &self.local;
        let n = v.len();
        let sign = if self.input_ccw { 1.0 } else { -1.0 };
        (0..n).all(|i| {
            let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
            sign * cross(b - a, c - b) >= -1e-12 * self.local_scale * self.local_scale
        })
    }

    /// Indices of the vertices of the convex hull, counter-clockwise, strictly convex (Andrew's
    /// monotone chain on the local coordinates).
    pub fn hull_indices(&self) -> Vec<usize> {
        let v = &self.local;
        let mut p: Vec<usize> = (0..v.len()).collect();
        p.sort_by(|&a, &b| v[a].x.total_cmp(&v[b].x).then(v[a].y.total_cmp(&v[b].y)));
        let tol = 1e-14 * self.local_scale * self.local_scale;
        let mut h: Vec<usize> = Vec::with_capacity(2 * p.len());
        for pass in 0..2 {
            let start = h.len();
            let iter: Box<dyn Iterator<Item = &usize>> = if pass == 0 {
                Box::new(p.iter())
            } else {
                Box::new(p.iter().rev())
            };
            for &q in iter {
                while h.len() >= start + 2 {
                    let (a, b) = (v[h[h.len() - 2]], v[h[h.len() - 1]]);
                    if cross(b - a, v[q] - b) <= tol {
                        h.pop();
                    } else {
                        break;
                    }
                }
                h.push(q);
            }
            h.pop();
        }
        h
    }

    /// The vertices of the convex hull, counter-clockwise, strictly convex. The farthest point
    /// of the polygon from any point is one of these (distance to a point is convex), so they
    /// suffice for `ρ_max` (LBR eq. 8).
    pub fn hull(&self) -> Vec<Point2<f64>> {
        self.hull_indices()
            .into_iter()
            .map(|i| self.vertices[i])
            .collect()
    }

    /// The smallest enclosing disc's centre and radius (LBR footnote 4: the object's *geometric
    /// centre*), computed exactly from the hull by trying all 2- and 3-point discs (hulls here are
    /// small; `O(m⁴)` in the hull size `m`), in the local frame.
    pub fn geometric_center(&self) -> (Point2<f64>, f64) {
        let h: Vec<Point2<f64>> = self
            .hull_indices()
            .into_iter()
            .map(|i| self.local[i])
            .collect();
        let tol = 1e-12 * self.local_scale;
        let covers = |c: Point2<f64>, r: f64| h.iter().all(|q| (q - c).norm() <= r + tol);
        let mut best = (h[0], f64::INFINITY);
        let m = h.len();
        for i in 0..m {
            for j in i + 1..m {
                let c = nalgebra::center(&h[i], &h[j]);
                let r = (h[i] - c).norm();
                if r < best.1 && covers(c, r) {
                    best = (c, r);
                }
                for k in j + 1..m {
                    if let Some(c) = circumcenter(h[i], h[j], h[k]) {
                        let r = (h[i] - c).norm();
                        if r < best.1 && covers(c, r) {
                            best = (c, r);
                        }
                    }
                }
            }
        }
        (self.frame.to_global(&best.0), self.frame.length(best.1))
    }
}

/// Circumcentre of a triangle, `None` when the points are collinear (or so nearly that the
/// centre is not a finite number).
pub fn circumcenter(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> Option<Point2<f64>> {
    let (u, v) = (b - a, c - a);
    let d = 2.0 * cross(u, v);
    if d == 0.0 {
        return None;
    }
    let (uu, vv) = (u.norm_squared(), v.norm_squared());
    let x = (v.y * uu - u.y * vv) / d;
    let y = (u.x * vv - v.x * uu) / d;
    let p = a + Vector2::new(x, y);
    (p.x.is_finite() && p.y.is_finite()).then_some(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(r: &[[f64; 2]]) -> Vec<Point2<f64>> {
        r.iter().map(|p| Point2::new(p[0], p[1])).collect()
    }

    #[test]
    fn clockwise_input_keeps_edge_indices_and_points_normals_inward() {
        let ccw = Polygon::new(&pts(&[[0., 0.], [2., 0.], [2., 1.], [0., 1.]])).unwrap();
        let cw = Polygon::new(&pts(&[[0., 0.], [0., 1.], [2., 1.], [2., 0.]])).unwrap();
        assert!(ccw.input_is_ccw() && !cw.input_is_ccw());
        assert_eq!(ccw.edge(0).inward_normal, Vector2::new(0.0, 1.0));
        // cw edge 0 runs (0,0)->(0,1): the interior is to its right, +x.
        assert_eq!(cw.edge(0).inward_normal, Vector2::new(1.0, 0.0));
        assert_eq!(cw.ccw_vertices()[1], Point2::new(2.0, 0.0));
        assert!((cw.area() - 2.0).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_polygons() {
        let e = |r: &[[f64; 2]]| Polygon::new(&pts(r)).unwrap_err().to_string();
        assert!(e(&[[0., 0.], [1., 0.]]).contains("at least 3 vertices"));
        assert!(e(&[[0., 0.], [1., 0.], [1., 0.], [0., 1.]]).contains("coincide"));
        assert!(e(&[[0., 0.], [1., 0.], [2., 0.]]).contains("collinear"));
        assert!(e(&[[0., 0.], [1., 1.], [1., 0.], [0., 1.]]).contains("not simple"));
        assert!(e(&[[0., 0.], [f64::NAN, 0.], [0., 1.]]).contains("vertices[1, 0] is not finite"));
        // A spike folding back on itself.
        assert!(e(&[[0., 0.], [2., 0.], [1., 0.], [1., 1.]]).contains("not simple"));
    }

    #[test]
    fn hull_and_geometric_center() {
        let p = Polygon::new(&pts(&[[0., 0.], [2., 0.], [1., 0.2], [2., 2.], [0., 2.]])).unwrap();
        assert!(!p.is_convex());
        assert_eq!(p.hull().len(), 4);
        let (c, r) = p.geometric_center();
        assert!((c - Point2::new(1.0, 1.0)).norm() < 1e-12);
        assert!((r - 2f64.sqrt()).abs() < 1e-12);
    }
}
