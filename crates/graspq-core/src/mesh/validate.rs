//! Validation of vertex/face arrays: finite vertices, face indices in range, nondegenerate
//! triangles, and a closed, edge-manifold, consistently oriented surface (needed for inward
//! normals, the volume-weighted centre of mass and antipodal sampling).
use crate::{GraspqError, Result};
use nalgebra::Point3;

/// Relative area below which a triangle counts as degenerate: `area ≤ AREA_TOL · L²` with `L`
/// the bounding-box diagonal.
pub const AREA_TOL: f64 = 1e-12;

/// Checks vertices and faces, returning a canonical index for each vertex (exactly coincident
/// positions share one index: "welding", so files that duplicate seam vertices still close).
pub fn check_arrays(vertices: &[Point3<f64>], faces: &[[usize; 3]]) -> Result<Vec<u32>> {
    if vertices.len() < 3 {
        return Err(GraspqError::Empty {
            item: "vertices".into(),
            min: 3,
        });
    }
    if faces.is_empty() {
        return Err(GraspqError::Empty {
            item: "faces".into(),
            min: 4,
        });
    }
    if vertices.len() > u32::MAX as usize || faces.len() > (u32::MAX / 3) as usize {
        return Err(GraspqError::OutOfRange {
            item: "vertices".into(),
            index: 0,
            requirement: format!("fewer than {} entries", u32::MAX),
            value: vertices.len() as f64,
        });
    }
    for (i, v) in vertices.iter().enumerate() {
        for k in 0..3 {
            if !v[k].is_finite() {
                return Err(GraspqError::NonFiniteAt {
                    item: "vertices".into(),
                    index: vec![i, k],
                    value: v[k],
                });
            }
        }
    }
    let nv = vertices.len();
    for (i, f) in faces.iter().enumerate() {
        for (k, &idx) in f.iter().enumerate() {
            if idx >= nv {
                return Err(GraspqError::OutOfRange {
                    item: "faces".into(),
                    index: 3 * i + k,
                    requirement: format!("< {nv} (the number of vertices)"),
                    value: idx as f64,
                });
            }
        }
    }
    let weld = weld(vertices);
    let (lo, hi) = bounds(vertices);
    let diag2 = (hi - lo).norm_squared();
    for (i, f) in faces.iter().enumerate() {
        let (a, b, c) = (vertices[f[0]], vertices[f[1]], vertices[f[2]]);
        let area = 0.5 * (b - a).cross(&(c - a)).norm();
        let w = [weld[f[0]], weld[f[1]], weld[f[2]]];
        if w[0] == w[1] || w[1] == w[2] || w[0] == w[2] || area <= AREA_TOL * diag2 {
            return Err(GraspqError::Degenerate {
                item: "faces".into(),
                reason: format!(
                    "triangle {i} with vertices ({}, {}, {}) has area {area:e} \
                     (zero-area or repeated-vertex triangles are not allowed)",
                    f[0], f[1], f[2]
                ),
            });
        }
    }
    Ok(weld)
}

/// Axis-aligned bounds of a nonempty point set.
pub fn bounds(vertices: &[Point3<f64>]) -> (Point3<f64>, Point3<f64>) {
    let mut lo = vertices[0];
    let mut hi = vertices[0];
    for v in vertices {
        lo = lo.inf(v);
        hi = hi.sup(v);
    }
    (lo, hi)
}

/// Canonical index of each vertex: the smallest index with bit-identical coordinates.
fn weld(vertices: &[Point3<f64>]) -> Vec<u32> {
    let key = |i: usize| {
        let v = vertices[i];
        // +0.0 and −0.0 are the same position.
        [v.x + 0.0, v.y + 0.0, v.z + 0.0].map(f64::to_bits)
    };
    let mut order: Vec<u32> = (0..vertices.len() as u32).collect();
    order.sort_unstable_by_key(|&i| (key(i as usize), i));
    let mut canon = vec![0u32; vertices.len()];
    let mut j = 0;
    while j < order.len() {
        let first = order[j];
        let k0 = key(first as usize);
        let mut e = j;
        while e < order.len() && key(order[e] as usize) == k0 {
            canon[order[e] as usize] = first;
            e += 1;
        }
        j = e;
    }
    canon
}

/// Checks that the welded surface is closed (every edge used by exactly two triangles),
/// edge-manifold, and consistently oriented (the two triangles traverse their shared edge in
/// opposite directions).
pub fn check_closed(faces: &[[usize; 3]], weld: &[u32]) -> Result<()> {
    // (low, high, +1 if traversed low→high, face index)
    let mut edges: Vec<(u32, u32, bool, u32)> = Vec::with_capacity(3 * faces.len());
    for (i, f) in faces.iter().enumerate() {
        for k in 0..3 {
            let a = weld[f[k]];
            let b = weld[f[(k + 1) % 3]];
            edges.push((a.min(b), a.max(b), a < b, i as u32));
        }
    }
    edges.sort_unstable();
    let mut j = 0;
    while j < edges.len() {
        let (a, b, _, _) = edges[j];
        let mut e = j;
        while e < edges.len() && edges[e].0 == a && edges[e].1 == b {
            e += 1;
        }
        let count = e - j;
        if count == 1 {
            return Err(GraspqError::Degenerate {
                item: "mesh".into(),
                reason: format!(
                    "the mesh is open: edge ({a}, {b}) belongs only to triangle {} \
                     (a closed surface needs every edge shared by two triangles)",
                    edges[j].3
                ),
            });
        }
        if count > 2 {
            return Err(GraspqError::Degenerate {
                item: "mesh".into(),
                reason: format!(
                    "the mesh is not manifold: edge ({a}, {b}) belongs to {count} triangles \
                     (first {}, {}, {})",
                    edges[j].3,
                    edges[j + 1].3,
                    edges[j + 2].3
                ),
            });
        }
        if edges[j].2 == edges[j + 1].2 {
            return Err(GraspqError::Degenerate {
                item: "mesh".into(),
                reason: format!(
                    "the mesh is not consistently oriented: triangles {} and {} traverse \
                     edge ({a}, {b}) in the same direction",
                    edges[j].3,
                    edges[j + 1].3
                ),
            });
        }
        j = e;
    }
    Ok(())
}
