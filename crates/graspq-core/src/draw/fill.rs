//! The area a mesh covers in a view, to the pixel: its triangles facing the viewer (which cover
//! the projection of a closed surface) rasterised at pixel centres, written as one SVG path of
//! row spans. Holes (a mug's handle) stay open, unlike a convex hull, and the path's size
//! follows the picture's resolution, not the triangle count.
use super::project::{ScreenMap, View};
use crate::mesh::Mesh;
use std::fmt::Write as _;

/// The SVG path data of the area `mesh` covers in `view` within the `width × height` px panel
/// of `map` (pixel rows of spans `M x y h w v 1 h −w z`), empty if it covers none.
pub fn mesh_fill(mesh: &Mesh, view: &View, map: &ScreenMap, width: usize, height: usize) -> String {
    let (_, _, toward) = view.axes();
    let mut mask = vec![false; width * height];
    let px: Vec<(f64, f64)> = mesh
        .vertices()
        .iter()
        .map(|p| {
            let (x, y) = map.px(view.project(p));
            (x - map.left, y - map.top)
        })
        .collect();
    for (tri, n) in mesh.faces().iter().zip(mesh.face_normals()) {
        if n.dot(&toward) <= 1e-9 {
            continue;
        }
        let [a, b, c] = tri.map(|i| px[i as usize]);
        raster(&mut mask, width, height, a, b, c);
    }
    let mut d = String::new();
    for y in 0..height {
        let row = &mask[y * width..(y + 1) * width];
        let mut x = 0;
        while x < width {
            if !row[x] {
                x += 1;
                continue;
            }
            let start = x;
            while x < width && row[x] {
                x += 1;
            }
            let _ = write!(
                d,
                "M{:.1} {:.1}h{}v1h-{}z",
                map.left + start as f64,
                map.top + y as f64,
                x - start,
                x - start
            );
        }
    }
    d
}

/// Marks the pixels whose centres lie in the triangle `abc` (either orientation; edges count,
/// with a tolerance of a thousandth of a pixel so that neighbouring triangles leave no gap).
fn raster(
    mask: &mut [bool],
    width: usize,
    height: usize,
    a: (f64, f64),
    b: (f64, f64),
    c: (f64, f64),
) {
    let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let s = area.signum();
    let clamp = |v: f64, hi: usize| v.max(0.0).min(hi as f64) as usize;
    let x0 = clamp((a.0.min(b.0).min(c.0) - 0.5).floor(), width);
    let x1 = clamp((a.0.max(b.0).max(c.0) + 0.5).ceil(), width);
    let y0 = clamp((a.1.min(b.1).min(c.1) - 0.5).floor(), height);
    let y1 = clamp((a.1.max(b.1).max(c.1) + 0.5).ceil(), height);
    let edge = |p: (f64, f64), q: (f64, f64), x: f64, y: f64| {
        s * ((q.0 - p.0) * (y - p.1) - (q.1 - p.1) * (x - p.0))
            / (q.0 - p.0).hypot(q.1 - p.1).max(1e-300)
    };
    for y in y0..y1 {
        let cy = y as f64 + 0.5;
        for x in x0..x1 {
            let cx = x as f64 + 0.5;
            if edge(a, b, cx, cy) >= -1e-3
                && edge(b, c, cx, cy) >= -1e-3
                && edge(c, a, cx, cy) >= -1e-3
            {
                mask[y * width + x] = true;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{Cuboid, Surface};
    use nalgebra::{Point3, Vector3};

    #[test]
    fn a_box_covers_its_rectangle() {
        let b = Cuboid::new(Point3::origin(), Vector3::new(0.5, 0.25, 0.75)).unwrap();
        let mesh = b.to_mesh(3).unwrap();
        let map = ScreenMap {
            scale: 100.0,
            x0: -1.0,
            y1: 1.0,
            left: 10.0,
            top: 20.0,
        };
        let d = mesh_fill(&mesh, &View::Front, &map, 200, 200);
        // rows 25..175 (z from 0.75 down to −0.75), each one span x 50..150
        let spans: Vec<&str> = d.split('M').filter(|s| !s.is_empty()).collect();
        assert_eq!(spans.len(), 150);
        assert_eq!(spans[0], "60.0 45.0h100v1h-100z");
        assert_eq!(spans[149], "60.0 194.0h100v1h-100z");
    }
}
