//! The outline of a triangle mesh in an orthographic view, small enough for any mesh: the
//! *silhouette* edges (shared by a triangle facing the viewer and one facing away; edge-on
//! triangles count as facing away) and the *creases* (both triangles facing the viewer, their
//! normals more than a feature angle apart). Vertices are welded by position, edges chained into
//! polylines, the polylines quantised to a tenth of a pixel and simplified (Ramer–Douglas–Peucker,
//! a quarter pixel): the picture's size follows its resolution, not the triangle count.
use super::project::{ScreenMap, View};
use crate::mesh::Mesh;
use std::collections::HashMap;

/// Simplification tolerance in px.
const TOLERANCE_PX: f64 = 0.25;

/// Polylines in px.
pub type Polylines = Vec<Vec<(f64, f64)>>;

/// The outline of `mesh` in `view`, mapped to px by `map`: `(silhouette, creases)`, each a list
/// of polylines. `crease_angle` is in radians (`≥ π` draws no creases).
pub fn mesh_outline(
    mesh: &Mesh,
    view: &View,
    map: &ScreenMap,
    crease_angle: f64,
) -> (Polylines, Polylines) {
    let (_, _, toward) = view.axes();
    let weld = weld(mesh);
    let normals = mesh.face_normals();
    let front: Vec<bool> = normals.iter().map(|n| n.dot(&toward) > 1e-9).collect();
    let cos_crease = crease_angle.cos();
    // edge (a < b) → the faces that share it
    let mut edges: HashMap<(u32, u32), [u32; 2]> = HashMap::with_capacity(mesh.faces().len() * 2);
    for (f, tri) in mesh.faces().iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (weld[tri[k] as usize], weld[tri[(k + 1) % 3] as usize]);
            let key = (a.min(b), a.max(b));
            edges
                .entry(key)
                .and_modify(|e| e[1] = f as u32)
                .or_insert([f as u32, u32::MAX]);
        }
    }
    let mut silhouette = Vec::new();
    let mut creases = Vec::new();
    for (&(a, b), &[f, g]) in &edges {
        if g == u32::MAX {
            silhouette.push((a, b)); // an open border (not expected of a closed mesh)
            continue;
        }
        let (ff, fg) = (front[f as usize], front[g as usize]);
        if ff != fg {
            silhouette.push((a, b));
        } else if ff
            && crease_angle < std::f64::consts::PI
            && normals[f as usize].dot(&normals[g as usize]) < cos_crease
        {
            creases.push((a, b));
        }
    }
    let px = |i: u32| map.px(view.project(&mesh.vertices()[i as usize]));
    (chains(&silhouette, &px), chains(&creases, &px))
}

/// A canonical index per vertex: exactly coincident positions share one.
fn weld(mesh: &Mesh) -> Vec<u32> {
    let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(mesh.vertices().len());
    mesh.vertices()
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
            *seen.entry(key).or_insert(i as u32)
        })
        .collect()
}

/// Joins edges into polylines (walking from vertices of odd degree first), maps them to px and
/// simplifies them; duplicate polylines (identical after quantisation) are dropped.
fn chains(edges: &[(u32, u32)], px: &dyn Fn(u32) -> (f64, f64)) -> Polylines {
    let mut adj: HashMap<u32, Vec<(u32, usize)>> = HashMap::new();
    for (k, &(a, b)) in edges.iter().enumerate() {
        adj.entry(a).or_default().push((b, k));
        adj.entry(b).or_default().push((a, k));
    }
    let mut used = vec![false; edges.len()];
    let mut starts: Vec<u32> = adj
        .iter()
        .filter(|(_, v)| v.len() % 2 == 1)
        .map(|(k, _)| *k)
        .collect();
    starts.sort_unstable();
    let mut rest: Vec<u32> = adj.keys().copied().collect();
    rest.sort_unstable();
    starts.extend(rest);
    let mut out = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for s in starts {
        loop {
            let mut cur = s;
            let mut line = vec![cur];
            while let Some(&(next, k)) = adj[&cur].iter().find(|(_, k)| !used[*k]) {
                used[k] = true;
                line.push(next);
                cur = next;
            }
            if line.len() < 2 {
                break;
            }
            let pts: Vec<(f64, f64)> = line
                .iter()
                .map(|&i| {
                    let (x, y) = px(i);
                    ((x * 10.0).round() / 10.0, (y * 10.0).round() / 10.0)
                })
                .collect();
            let simple = simplify(&pts, TOLERANCE_PX);
            if simple.len() >= 2 {
                let key: Vec<(i64, i64)> = simple
                    .iter()
                    .map(|p| ((p.0 * 10.0) as i64, (p.1 * 10.0) as i64))
                    .collect();
                if seen.insert(key) {
                    out.push(simple);
                }
            }
        }
    }
    out
}

/// Ramer–Douglas–Peucker: the points of `p` needed to stay within `tol` of the polyline
/// (consecutive duplicates dropped; a closed polyline keeps its end points).
pub fn simplify(p: &[(f64, f64)], tol: f64) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = Vec::with_capacity(p.len());
    for &q in p {
        if pts.last() != Some(&q) {
            pts.push(q);
        }
    }
    if pts.len() <= 2 {
        return pts;
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    // a closed polyline: split at the point farthest from the start
    let mut stack = vec![(0usize, pts.len() - 1)];
    if pts[0] == pts[pts.len() - 1] {
        let far = (1..pts.len() - 1)
            .max_by(|&a, &b| dist2(pts[0], pts[a]).total_cmp(&dist2(pts[0], pts[b])))
            .unwrap_or(1);
        keep[far] = true;
        stack = vec![(0, far), (far, pts.len() - 1)];
    }
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (mut worst, mut at) = (-1.0, a);
        for k in a + 1..b {
            let d = seg_dist(pts[k], pts[a], pts[b]);
            if d > worst {
                worst = d;
                at = k;
            }
        }
        if worst > tol {
            keep[at] = true;
            stack.push((a, at));
            stack.push((at, b));
        }
    }
    pts.iter()
        .zip(&keep)
        .filter(|(_, k)| **k)
        .map(|(p, _)| *p)
        .collect()
}

fn dist2(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)
}

/// Distance of `p` from the segment `ab`.
fn seg_dist(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist2(p, (a.0 + t * dx, a.1 + t * dy)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{Cuboid, Surface};
    use nalgebra::{Point3, Vector3};

    fn unit_map() -> ScreenMap {
        ScreenMap {
            scale: 100.0,
            x0: -1.0,
            y1: 1.0,
            left: 0.0,
            top: 0.0,
        }
    }

    #[test]
    fn a_box_seen_from_the_front_is_its_rectangle() {
        let b = Cuboid::new(Point3::origin(), Vector3::new(0.5, 0.25, 0.75)).unwrap();
        let mesh = b.to_mesh(4).unwrap();
        let (sil, creases) = mesh_outline(&mesh, &View::Front, &unit_map(), 0.7);
        assert!(creases.is_empty());
        let mut pts: Vec<(f64, f64)> = sil.iter().flatten().copied().collect();
        pts.sort_by(|a, b| a.partial_cmp(b).unwrap());
        pts.dedup();
        // x ∈ [−0.5, 0.5] → px 50..150; z ∈ [−0.75, 0.75] → py 175..25
        let xs: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = pts.iter().map(|p| p.1).collect();
        assert_eq!(xs.iter().cloned().fold(f64::INFINITY, f64::min), 50.0);
        assert_eq!(xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max), 150.0);
        assert_eq!(ys.iter().cloned().fold(f64::INFINITY, f64::min), 25.0);
        assert_eq!(ys.iter().cloned().fold(f64::NEG_INFINITY, f64::max), 175.0);
        // every outline point on the rectangle's border
        for p in &pts {
            let on = p.0 == 50.0 || p.0 == 150.0 || p.1 == 25.0 || p.1 == 175.0;
            assert!(on, "{p:?}");
        }
    }

    #[test]
    fn a_rotated_box_shows_its_visible_edges_as_creases() {
        let r = nalgebra::Rotation3::from_euler_angles(0.3, 0.4, 0.5);
        let b = Cuboid::new(Point3::origin(), Vector3::new(0.5, 0.25, 0.75))
            .unwrap()
            .rotated(r);
        let mesh = b.to_mesh(4).unwrap();
        let (sil, creases) = mesh_outline(&mesh, &View::Front, &unit_map(), 0.7);
        // generic view of a box: a hexagonal outline, three visible creases from one corner
        let segments = |l: &Vec<Vec<(f64, f64)>>| -> usize { l.iter().map(|p| p.len() - 1).sum() };
        assert_eq!(segments(&sil), 6, "{sil:?}");
        assert_eq!(segments(&creases), 3, "{creases:?}");
    }

    #[test]
    fn simplify_drops_collinear_points() {
        let line: Vec<(f64, f64)> = (0..=10).map(|i| (i as f64, 0.0)).collect();
        assert_eq!(simplify(&line, 0.25), vec![(0.0, 0.0), (10.0, 0.0)]);
        let bent = [(0.0, 0.0), (5.0, 0.1), (10.0, 0.0), (10.0, 10.0)];
        assert_eq!(
            simplify(&bent, 0.25),
            vec![(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)]
        );
    }
}
