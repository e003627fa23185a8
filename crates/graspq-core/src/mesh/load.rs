//! Loading meshes from Wavefront OBJ (tobj; polygons fan-triangulated, all objects merged) and
//! STL, ASCII or binary (stl_io; identical vertices merged).
use super::triangle_mesh::Mesh;
use crate::{GraspqError, Result};
use nalgebra::Point3;
use std::path::Path;

fn parse_error(item: &str, what: impl std::fmt::Display) -> GraspqError {
    GraspqError::Parse {
        item: item.to_string(),
        reason: what.to_string(),
    }
}

/// The error of a file whose extension names a format graspq does not read.
fn unsupported(item: &str, ext: &str) -> GraspqError {
    parse_error(
        item,
        format!(
            "unsupported format \".{ext}\": graspq reads .obj (Wavefront) and .stl (ASCII or \
             binary); convert the mesh first (e.g. trimesh.load(path).export(\"mesh.stl\"))"
        ),
    )
}

fn read(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|e| GraspqError::io(path, "read", &e))
}

impl Mesh {
    /// Loads an `.obj` or `.stl` file (chosen by extension, case-insensitive). A file without
    /// an extension is sniffed: one starting with `solid` or of binary STL size is read as STL,
    /// anything else as OBJ. Any other extension (`.ply`, `.off`, ...) is `Parse` naming the
    /// extension and the supported formats, unless its bytes are STL. The result is validated as
    /// by [`Mesh::new`]. Errors: `Io` when the file cannot be read (Python: `FileNotFoundError`,
    /// `PermissionError`, ...), `Parse` when it is not a mesh, then the errors of [`Mesh::new`].
    pub fn load(path: impl AsRef<Path>) -> Result<Mesh> {
        let path = path.as_ref();
        let ext = path.extension().map(|e| e.to_string_lossy().to_string());
        let bytes = read(path)?;
        let item = path.display().to_string();
        let stl_bytes = bytes.starts_with(b"solid") || is_binary_stl_size(&bytes);
        match ext.as_deref().map(str::to_ascii_lowercase).as_deref() {
            Some("obj") => Mesh::parse_obj(&bytes, &item),
            Some("stl") => Mesh::parse_stl(&bytes, &item),
            _ if stl_bytes => Mesh::parse_stl(&bytes, &item),
            None => Mesh::parse_obj(&bytes, &item),
            Some(_) => Err(unsupported(&item, ext.as_deref().unwrap_or_default())),
        }
    }

    /// Loads a Wavefront OBJ file: every object's faces, triangulated, over the file's
    /// positions (OBJ coordinates are read as `f32` by tobj, then widened).
    pub fn load_obj(path: impl AsRef<Path>) -> Result<Mesh> {
        let path = path.as_ref();
        Mesh::parse_obj(&read(path)?, &path.display().to_string())
    }

    /// Loads an STL file, ASCII or binary (STL coordinates are `f32`).
    pub fn load_stl(path: impl AsRef<Path>) -> Result<Mesh> {
        let path = path.as_ref();
        Mesh::parse_stl(&read(path)?, &path.display().to_string())
    }

    /// Parses the text of an OBJ file (`item` names it in errors, e.g. its path). Material
    /// libraries are not read.
    pub fn parse_obj(bytes: &[u8], item: &str) -> Result<Mesh> {
        let opts = tobj::LoadOptions {
            triangulate: true,
            single_index: false,
            ignore_points: true,
            ignore_lines: true,
        };
        let mut reader = std::io::BufReader::new(bytes);
        let (models, _materials) =
            tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
                .map_err(|e| parse_error(item, e))?;
        let mut vertices = Vec::new();
        let mut faces = Vec::new();
        for m in &models {
            let base = vertices.len();
            vertices.extend(
                m.mesh
                    .positions
                    .chunks_exact(3)
                    .map(|c| Point3::new(c[0] as f64, c[1] as f64, c[2] as f64)),
            );
            faces.extend(m.mesh.indices.chunks_exact(3).map(|c| {
                [
                    base + c[0] as usize,
                    base + c[1] as usize,
                    base + c[2] as usize,
                ]
            }));
        }
        Mesh::new(vertices, faces)
    }

    /// Parses an STL file, ASCII or binary (`item` names it in errors). A binary file must be
    /// exactly as long as its header's triangle count says (checked before anything is
    /// allocated for the triangles).
    pub fn parse_stl(bytes: &[u8], item: &str) -> Result<Mesh> {
        let ascii = bytes.starts_with(b"solid") && !is_binary_stl_size(bytes);
        if !ascii && !is_binary_stl_size(bytes) {
            let reason = if bytes.len() < 84 {
                format!(
                    "a binary STL has at least 84 bytes, this has {}",
                    bytes.len()
                )
            } else {
                let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
                format!(
                    "a binary STL of {n} triangles has {} bytes, this has {}",
                    84 + 50 * n,
                    bytes.len()
                )
            };
            return Err(parse_error(item, reason));
        }
        let mut reader = std::io::Cursor::new(bytes);
        let stl = stl_io::read_stl(&mut reader).map_err(|e| parse_error(item, e))?;
        let vertices = stl
            .vertices
            .iter()
            .map(|v| Point3::new(v[0] as f64, v[1] as f64, v[2] as f64))
            .collect();
        let faces = stl.faces.iter().map(|f| f.vertices).collect();
        Mesh::new(vertices, faces)
    }
}

fn is_binary_stl_size(bytes: &[u8]) -> bool {
    bytes.len() >= 84 && {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        bytes.len() as u64 == 84 + 50 * n
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_unknown_extension_is_an_unsupported_format_not_an_empty_mesh() {
        let dir = std::env::temp_dir().join(format!("graspq-load-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ply = dir.join("x.PLY");
        std::fs::write(
            &ply,
            "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n",
        )
        .unwrap();
        let e = Mesh::load(&ply).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(
            e.to_string(),
            format!(
                "cannot parse {}: unsupported format \".PLY\": graspq reads .obj (Wavefront) and \
                 .stl (ASCII or binary); convert the mesh first (e.g. \
                 trimesh.load(path).export(\"mesh.stl\"))",
                ply.display()
            )
        );
        assert_eq!(e.kind(), "Parse");
    }
}
