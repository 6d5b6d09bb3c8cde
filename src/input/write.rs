//! Writing a mesh in the format asked for: OBJ (text), binary STL, binary little-endian PLY
//! and OFF (text).
//!
//! Positions round-trip exactly through OBJ, OFF (shortest round-trip decimal, Rust's `{:?}`)
//! and PLY (`double` properties). STL stores `f32` corners, so it keeps positions to float
//! precision only, and it has triangles only: a polygon is triangulated as validation does
//! (`input::triangulate`). Its 80-byte header never starts with `solid`, so that no reader
//! takes it for ASCII.

use super::format::Format;
use super::obj::write_obj;
use super::polygons::faces;
use super::triangulate::{newell_normal, triangulate_polygon};
use crate::geom::DVec3;
use std::fmt::Write;

/// The bytes of `positions` and the flat polygons `face_indices` / `face_sizes` in `format`;
/// an error message for a format that cannot be written (glTF, GLB). Faces are written up to
/// the first one that does not fit in `face_indices` ([`super::polygons::faces`]).
pub fn write_mesh(
    format: Format,
    positions: &[DVec3],
    face_indices: &[u32],
    face_sizes: &[u32],
) -> Result<Vec<u8>, String> {
    let faces = || faces(face_indices, face_sizes);
    Ok(match format {
        Format::Obj => write_obj(positions, face_indices, face_sizes).into_bytes(),
        Format::Off => write_off(positions, faces()).into_bytes(),
        Format::Ply => write_ply(positions, faces()),
        Format::Stl => write_stl(positions, faces()),
        Format::Gltf | Format::Glb => {
            return Err(format!(
                "cannot write {}: output formats are OBJ, STL, PLY and OFF",
                format.name()
            ))
        }
    })
}

fn write_off<'a>(positions: &[DVec3], faces: impl Iterator<Item = &'a [u32]> + Clone) -> String {
    let mut out = String::with_capacity(positions.len() * 40);
    let _ = writeln!(out, "OFF\n# written by delaunay-remesh");
    let _ = writeln!(out, "{} {} 0", positions.len(), faces.clone().count());
    for p in positions {
        let _ = writeln!(out, "{:?} {:?} {:?}", p.x, p.y, p.z);
    }
    for face in faces {
        let _ = write!(out, "{}", face.len());
        for v in face {
            let _ = write!(out, " {v}");
        }
        out.push('\n');
    }
    out
}

fn write_ply<'a>(positions: &[DVec3], faces: impl Iterator<Item = &'a [u32]> + Clone) -> Vec<u8> {
    let count = faces.clone().count();
    let wide = faces.clone().any(|f| f.len() > 255);
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\ncomment written by delaunay-remesh\n\
         element vertex {}\nproperty double x\nproperty double y\nproperty double z\n\
         element face {count}\nproperty list {} uint vertex_indices\nend_header\n",
        positions.len(),
        if wide { "uint" } else { "uchar" }
    )
    .into_bytes();
    out.reserve(positions.len() * 24 + count * 13);
    for p in positions {
        for c in p.to_array() {
            out.extend_from_slice(&c.to_le_bytes());
        }
    }
    for face in faces {
        if wide {
            out.extend_from_slice(&(face.len() as u32).to_le_bytes());
        } else {
            out.push(face.len() as u8);
        }
        for v in face {
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
    out
}

fn write_stl<'a>(positions: &[DVec3], faces: impl Iterator<Item = &'a [u32]>) -> Vec<u8> {
    let mut triangles = Vec::new();
    for face in faces {
        if face.iter().all(|&v| (v as usize) < positions.len()) {
            triangulate_polygon(positions, face, &mut triangles);
        }
    }
    let mut out = Vec::with_capacity(84 + 50 * triangles.len());
    let mut header =
        *b"binary STL written by delaunay-remesh                                           ";
    header[79] = b' ';
    out.extend_from_slice(&header);
    out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in &triangles {
        let normal = newell_normal(positions, t).normalize_or_zero();
        for c in normal.to_array() {
            out.extend_from_slice(&(c as f32).to_le_bytes());
        }
        for &v in t {
            for c in positions[v as usize].to_array() {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}
