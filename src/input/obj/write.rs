//! OBJ writing: `v` lines with exactly round-tripping numbers, then `f` lines (1-based).

use crate::geom::DVec3;
use crate::input::polygons::faces;
use std::fmt::Write;

/// OBJ text for a polygon mesh in the flat layout of `PolygonMesh` (0-based indices in,
/// 1-based out). Coordinates are printed in Rust's shortest round-trip form, so reading the
/// text back gives bit-identical positions. Faces are written up to the first one that does
/// not fit in `face_indices` ([`crate::input::polygons::faces`]).
pub fn write_obj(positions: &[DVec3], face_indices: &[u32], face_sizes: &[u32]) -> String {
    let mut out = String::with_capacity(positions.len() * 40 + face_indices.len() * 8);
    write_positions(&mut out, positions);
    for face in faces(face_indices, face_sizes) {
        write_face(&mut out, face);
    }
    out
}

/// OBJ text for a triangle mesh (0-based indices in, 1-based out).
pub fn write_obj_triangles(positions: &[DVec3], triangles: &[[u32; 3]]) -> String {
    let mut out = String::with_capacity(positions.len() * 40 + triangles.len() * 24);
    write_positions(&mut out, positions);
    for tri in triangles {
        write_face(&mut out, tri);
    }
    out
}

fn write_positions(out: &mut String, positions: &[DVec3]) {
    out.push_str("# written by delaunay-remesh\n");
    for p in positions {
        // `{:?}` is the shortest representation that parses back to the same f64.
        let _ = writeln!(out, "v {:?} {:?} {:?}", p.x, p.y, p.z);
    }
}

fn write_face(out: &mut String, face: &[u32]) {
    out.push('f');
    for &v in face {
        let _ = write!(out, " {}", v as u64 + 1);
    }
    out.push('\n');
}
