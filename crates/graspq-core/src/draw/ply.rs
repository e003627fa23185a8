//! The grasp as a coloured triangle soup in ASCII PLY, which MeshLab, Blender, ParaView, Open3D
//! and most 3-D viewers open: the bodies, then per contact a marker (an icosahedron centred on
//! the contact) and its friction cone (apex at the contact, axis the outward normal, half-angle
//! `atan μ` as in ZQ eq. 2; a thin needle for a frictionless contact), with vertex colours.
//!
//! The header's comments give the layout: `comment body B "label": vertices a..b faces c..d` and
//! `comment contact I "C1" PCwF mu=0.5: marker vertices a..b, cone vertices b..c, faces …,
//! at x y z` (half-open ranges).
use super::colour::{palette, tint};
use super::scene::{Body, DrawContact, check_length, check_scene, scene_bounds};
use crate::Result;
use nalgebra::{Point3, Vector3};
use std::fmt::Write as _;

/// Options of [`ply`].
#[derive(Debug, Clone, PartialEq)]
pub struct PlyOptions {
    /// Height of the cones in object units (default: 12 % of the scene's diagonal).
    pub cone_length: Option<f64>,
    /// Radius of the contact markers (default: 1.5 % of the scene's diagonal).
    pub marker_radius: Option<f64>,
    /// Segments around each cone (at least 3).
    pub cone_segments: usize,
}

impl Default for PlyOptions {
    fn default() -> Self {
        PlyOptions {
            cone_length: None,
            marker_radius: None,
            cone_segments: 24,
        }
    }
}

struct Soup {
    vertices: Vec<(Point3<f64>, [u8; 3])>,
    faces: Vec<[usize; 3]>,
}

/// The scene as an ASCII PLY document (see the module docs). Errors as [`super::views_svg`]:
/// nothing to draw, a non-positive length, fewer than 3 cone segments.
pub fn ply(bodies: &[Body<'_>], contacts: &[DrawContact], opts: &PlyOptions) -> Result<String> {
    check_scene(bodies, contacts)?;
    check_length("cone_length", opts.cone_length)?;
    check_length("marker_radius", opts.marker_radius)?;
    if opts.cone_segments < 3 || opts.cone_segments > 4096 {
        return Err(crate::GraspqError::OutOfRange {
            item: "cone_segments".into(),
            index: 0,
            requirement: "in [3, 4096]".into(),
            value: opts.cone_segments as f64,
        });
    }
    let (_, _, diag) = scene_bounds(bodies, contacts);
    let len = opts.cone_length.unwrap_or(0.12 * diag);
    let marker = opts.marker_radius.unwrap_or(0.015 * diag);
    let mut soup = Soup {
        vertices: Vec::new(),
        faces: Vec::new(),
    };
    let mut comments = Vec::new();
    for (b, body) in bodies.iter().enumerate() {
        let (v0, f0) = (soup.vertices.len(), soup.faces.len());
        let col = tint(palette(b + 7), 0.45);
        soup.vertices
            .extend(body.mesh.vertices().iter().map(|p| (*p, col)));
        soup.faces
            .extend(body.mesh.faces().iter().map(|f| f.map(|i| v0 + i as usize)));
        comments.push(format!(
            "body {b} \"{}\": vertices {v0}..{} faces {f0}..{}",
            ascii(body.label),
            soup.vertices.len(),
            soup.faces.len()
        ));
    }
    for (i, c) in contacts.iter().enumerate() {
        let (v0, f0) = (soup.vertices.len(), soup.faces.len());
        icosahedron(&mut soup, &c.point, marker, palette(i));
        let v1 = soup.vertices.len();
        cone(
            &mut soup,
            c,
            len,
            opts.cone_segments,
            tint(palette(i), 0.35),
        );
        comments.push(format!(
            "contact {i} \"{}\" {}: marker vertices {v0}..{v1}, cone vertices {v1}..{}, faces {f0}..{}, at {} {} {}",
            ascii(&c.label),
            ascii(&c.model_caption().replace('μ', "mu")),
            soup.vertices.len(),
            soup.faces.len(),
            c.point.x,
            c.point.y,
            c.point.z
        ));
    }
    let mut s = String::with_capacity(40 * soup.vertices.len() + 16 * soup.faces.len() + 512);
    s.push_str("ply\nformat ascii 1.0\n");
    s.push_str(
        "comment graspq grasp scene: bodies, then per contact a marker and its friction cone\n",
    );
    for c in &comments {
        let _ = writeln!(s, "comment {c}");
    }
    let _ = writeln!(s, "element vertex {}", soup.vertices.len());
    for p in ["x", "y", "z"] {
        let _ = writeln!(s, "property float {p}");
    }
    for p in ["red", "green", "blue"] {
        let _ = writeln!(s, "property uchar {p}");
    }
    let _ = writeln!(s, "element face {}", soup.faces.len());
    s.push_str("property list uchar int vertex_indices\nend_header\n");
    for (p, c) in &soup.vertices {
        let _ = writeln!(
            s,
            "{} {} {} {} {} {}",
            p.x as f32, p.y as f32, p.z as f32, c[0], c[1], c[2]
        );
    }
    for f in &soup.faces {
        let _ = writeln!(s, "3 {} {} {}", f[0], f[1], f[2]);
    }
    Ok(s)
}

/// Printable ASCII only (PLY headers are ASCII), quotes and line breaks replaced.
fn ascii(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_graphic() && c != '"' || c == ' ' {
                c
            } else {
                '?'
            }
        })
        .collect()
}

/// A regular icosahedron of circumradius `r` about `centre`, outward oriented.
fn icosahedron(soup: &mut Soup, centre: &Point3<f64>, r: f64, col: [u8; 3]) {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let raw = [
        (-1.0, g, 0.0),
        (1.0, g, 0.0),
        (-1.0, -g, 0.0),
        (1.0, -g, 0.0),
        (0.0, -1.0, g),
        (0.0, 1.0, g),
        (0.0, -1.0, -g),
        (0.0, 1.0, -g),
        (g, 0.0, -1.0),
        (g, 0.0, 1.0),
        (-g, 0.0, -1.0),
        (-g, 0.0, 1.0),
    ];
    const FACES: [[usize; 3]; 20] = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let v0 = soup.vertices.len();
    let norm = (1.0 + g * g).sqrt();
    let dirs: Vec<Vector3<f64>> = raw
        .iter()
        .map(|&(x, y, z)| Vector3::new(x, y, z) / norm)
        .collect();
    soup.vertices
        .extend(dirs.iter().map(|d| (centre + d * r, col)));
    for f in FACES {
        let (a, b, c) = (dirs[f[0]], dirs[f[1]], dirs[f[2]]);
        let outward = (b - a).cross(&(c - a)).dot(&(a + b + c)) > 0.0;
        let f = if outward { f } else { [f[0], f[2], f[1]] };
        soup.faces.push(f.map(|i| v0 + i));
    }
}

/// The cone of [`DrawContact::cone`]: apex, `k` base points, base centre; sides and base cap.
fn cone(soup: &mut Soup, c: &DrawContact, len: f64, k: usize, col: [u8; 3]) {
    let (base, rho, e1, e2) = c.cone(len);
    let apex = soup.vertices.len();
    soup.vertices.push((c.point, col));
    for j in 0..k {
        let t = std::f64::consts::TAU * j as f64 / k as f64;
        soup.vertices
            .push((base + (e1 * t.cos() + e2 * t.sin()) * rho, col));
    }
    let centre = soup.vertices.len();
    soup.vertices.push((base, col));
    for j in 0..k {
        let (a, b) = (apex + 1 + j, apex + 1 + (j + 1) % k);
        soup.faces.push([apex, a, b]);
        soup.faces.push([centre, b, a]);
    }
}
