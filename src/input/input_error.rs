//! The typed errors of input validation, with stable codes and messages that say where.
//!
//! Vertex and face numbers in messages and fields are 1-based, as in an OBJ file, and refer to
//! the input as given (before welding). When the OBJ line of a face is known it is named too.
//! A problem that occurs many times is reported once, at its first occurrence, with `count`
//! saying how often it occurs.

use std::fmt;

/// A face of the input: its 1-based number and, when known, its OBJ line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FacePlace {
    /// 1-based face number.
    pub face: usize,
    /// 1-based line of the face in the OBJ file, when the mesh came from one.
    pub line: Option<u32>,
}

impl fmt::Display for FacePlace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "face {}", self.face)?;
        if let Some(line) = self.line {
            write!(f, " (line {line})")?;
        }
        Ok(())
    }
}

/// Why a polygon mesh is not a closed 2-manifold the remesher can take.
#[derive(Clone, Debug, PartialEq)]
pub enum InputError {
    /// No vertices or no faces.
    Empty {
        /// Number of vertices.
        vertices: usize,
        /// Number of faces.
        faces: usize,
    },
    /// The face sizes do not add up to the number of face indices (flat buffers from code).
    FaceLayout {
        /// Sum of the face sizes.
        sizes_total: u64,
        /// Length of the face index buffer.
        indices: usize,
    },
    /// A vertex coordinate is NaN or infinite.
    NonFiniteCoordinate {
        /// 1-based vertex number.
        vertex: usize,
        /// Number of such vertices.
        count: usize,
    },
    /// A face refers to a vertex that does not exist.
    IndexOutOfRange {
        /// The face.
        at: FacePlace,
        /// The 1-based vertex number it refers to.
        index: u64,
        /// Number of vertices there are.
        vertex_count: usize,
        /// Number of such faces.
        count: usize,
    },
    /// A face with fewer than 3 distinct vertices (after welding, consecutive repeats removed).
    TooFewVertices {
        /// The face.
        at: FacePlace,
        /// Its number of distinct vertices.
        distinct: usize,
        /// Number of such faces.
        count: usize,
    },
    /// A face whose area is zero (see `surface::check` for the tolerance).
    ZeroAreaFace {
        /// The face.
        at: FacePlace,
        /// Number of such faces.
        count: usize,
    },
    /// An edge shared by more than two faces.
    NonManifoldEdge {
        /// Its two 1-based vertex numbers.
        vertices: [usize; 2],
        /// How many faces share it.
        faces: usize,
        /// One of them.
        at: FacePlace,
        /// Number of such edges.
        count: usize,
    },
    /// A vertex whose faces form more than one fan.
    NonManifoldVertex {
        /// 1-based vertex number.
        vertex: usize,
        /// How many fans.
        fans: usize,
        /// Number of such vertices.
        count: usize,
    },
    /// The surface is open.
    BoundaryEdges {
        /// Number of boundary edges (used by one face).
        edges: usize,
        /// Number of boundary loops they form.
        loops: usize,
        /// One boundary edge, as 1-based vertex numbers.
        vertices: [usize; 2],
        /// The face it belongs to.
        at: FacePlace,
    },
    /// A component that cannot be oriented consistently (it contains a Möbius strip).
    NonOrientable {
        /// 1-based component number (components numbered by their first face).
        component: usize,
        /// A face where the contradiction was found.
        at: FacePlace,
        /// Number of non-orientable pieces.
        count: usize,
    },
    /// A hole that `fill_holes` cannot close (see `input::holes`).
    Hole(crate::input::holes::HoleError),
}

impl InputError {
    /// The stable machine-readable name of the error (part of the JavaScript API).
    pub fn code(&self) -> &'static str {
        match self {
            InputError::Empty { .. } => "Empty",
            InputError::FaceLayout { .. } => "FaceLayout",
            InputError::NonFiniteCoordinate { .. } => "NonFiniteCoordinate",
            InputError::IndexOutOfRange { .. } => "IndexOutOfRange",
            InputError::TooFewVertices { .. } => "TooFewVertices",
            InputError::ZeroAreaFace { .. } => "ZeroAreaFace",
            InputError::NonManifoldEdge { .. } => "NonManifoldEdge",
            InputError::NonManifoldVertex { .. } => "NonManifoldVertex",
            InputError::BoundaryEdges { .. } => "BoundaryEdges",
            InputError::NonOrientable { .. } => "NonOrientable",
            InputError::Hole(e) => e.code(),
        }
    }
}

/// `" (and 3 more faces)"` when `count > 1`; `what` is the singular noun.
fn more(count: usize, what: &str) -> String {
    let plural = match what {
        "vertex" => "vertices",
        "face" => "faces",
        "edge" => "edges",
        _ => "components",
    };
    match count {
        0 | 1 => String::new(),
        2 => format!(" (and 1 more {what})"),
        n => format!(" (and {} more {plural})", n - 1),
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::Empty { vertices, faces } => {
                write!(f, "empty mesh: {vertices} vertices and {faces} faces")
            }
            InputError::FaceLayout {
                sizes_total,
                indices,
            } => write!(
                f,
                "the face sizes add up to {sizes_total} but there are {indices} face indices"
            ),
            InputError::NonFiniteCoordinate { vertex, count } => write!(
                f,
                "vertex {vertex} has a non-finite coordinate{}",
                more(*count, "vertex")
            ),
            InputError::IndexOutOfRange {
                at,
                index,
                vertex_count,
                count,
            } => write!(
                f,
                "{at} refers to vertex {index}, but there are only {vertex_count} vertices{}",
                more(*count, "face")
            ),
            InputError::TooFewVertices {
                at,
                distinct,
                count,
            } => write!(
                f,
                "{at} has {distinct} distinct vertices, fewer than 3{}",
                more(*count, "face")
            ),
            InputError::ZeroAreaFace { at, count } => {
                write!(f, "{at} has zero area{}", more(*count, "face"))
            }
            InputError::NonManifoldEdge {
                vertices: [a, b],
                faces,
                at,
                count,
            } => write!(
                f,
                "non-manifold edge: the edge between vertices {a} and {b} is shared by \
                 {faces} faces, among them {at}{}",
                more(*count, "edge")
            ),
            InputError::NonManifoldVertex {
                vertex,
                fans,
                count,
            } => write!(
                f,
                "non-manifold vertex: the faces around vertex {vertex} form {fans} separate \
                 fans{}",
                more(*count, "vertex")
            ),
            InputError::BoundaryEdges {
                edges,
                loops,
                vertices: [a, b],
                at,
            } => write!(
                f,
                "open surface: {edges} boundary edges in {loops} loops, for example the edge \
                 between vertices {a} and {b} of {at}; the remesher needs a closed surface \
                 (--fill-holes, fillHoles in JavaScript, closes holes)"
            ),
            InputError::NonOrientable {
                component,
                at,
                count,
            } => write!(
                f,
                "component {component} is not orientable: the orientation contradicts itself \
                 at {at}{}",
                more(*count, "component")
            ),
            InputError::Hole(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for InputError {}

impl From<crate::input::holes::HoleError> for InputError {
    fn from(e: crate::input::holes::HoleError) -> InputError {
        InputError::Hole(e)
    }
}
