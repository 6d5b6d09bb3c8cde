//! Wavefront OBJ reading and writing, with errors that name the line.
//!
//! Only geometry matters here: `v` lines give positions and `f` lines give polygons of any
//! size, in the `v`, `v/vt`, `v//vn` and `v/vt/vn` forms, with 1-based or negative (relative)
//! indices as in the OBJ specification (Wavefront *Advanced Visualizer* manual, appendix B1).
//! `l` lines (polylines, `v` or `v/vt` corners, at least two) are kept with their line numbers:
//! they are the user's feature edges (`crate::features`), each consecutive pair one edge.
//! Every other statement (`vt`, `vn`, `o`, `g`, `s`, `usemtl`, `mtllib`, free-form
//! geometry, vendor extensions: any line whose first word starts with a letter) is skipped; a
//! line starting with anything else is an error. Comments (`#`), CRLF line ends, blank lines,
//! a leading byte order mark and `\` line continuation are understood.
//!
//! The reader checks syntax only; whether the polygons make a usable surface is decided by
//! `input::validate`, which names faces by the line numbers recorded here. A positive index
//! beyond the vertex count is therefore kept (validation reports it as `IndexOutOfRange` with
//! its line), while index 0 and relative indices before the first vertex cannot be stored
//! and are syntax errors.

mod parse;
mod write;

pub use parse::{parse_obj, parse_obj_bytes};
pub use write::{write_obj, write_obj_triangles};

use crate::input::PolygonMesh;
use std::fmt;

/// A mesh read from OBJ text, with the source line of every face.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjMesh {
    /// Positions and polygons (0-based indices).
    pub mesh: PolygonMesh,
    /// The 1-based line of each face, for error messages.
    pub face_lines: Vec<u32>,
    /// The `l` statements (polylines), in file order.
    pub lines: Vec<ObjLine>,
}

/// One `l` statement: a polyline through vertices (0-based ids; like face corners, a positive
/// index beyond the vertex count is kept for the feature checks to report).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ObjLine {
    /// The vertices in order, at least two.
    pub vertices: Vec<u32>,
    /// The 1-based line of the statement.
    pub line: u32,
}

impl ObjLine {
    /// The polyline's edges (consecutive vertex pairs).
    pub fn edges(&self) -> impl Iterator<Item = [u32; 2]> + '_ {
        self.vertices.windows(2).map(|w| [w[0], w[1]])
    }
}

/// A syntax error in OBJ text: the 1-based line and what is wrong there.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjError {
    /// 1-based line number (of the first physical line of a continued line).
    pub line: u32,
    /// What is wrong, e.g. `bad number "1.2.3" in vertex coordinates`.
    pub message: String,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for ObjError {}
