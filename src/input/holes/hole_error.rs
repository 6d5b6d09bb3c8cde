//! The typed errors of hole filling, with stable codes and the place of the hole.

use std::fmt;

/// Why a hole cannot be filled. Positions are the centroid of the hole's boundary vertices
/// (or the offending vertex), in the input's coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum HoleError {
    /// A boundary loop passes through a vertex twice (two holes touching at a vertex, or a
    /// hole pinched at one): the loop is not a simple polygon and its vertex is non-manifold.
    NotSimple {
        /// 1-based input vertex visited twice.
        vertex: usize,
        /// Its position.
        position: [f64; 3],
    },
    /// A hole with more boundary edges than the limit.
    TooLarge {
        /// Its boundary edges.
        edges: usize,
        /// The limit (`maxHoleEdges`, at most 1000).
        limit: usize,
        /// Where.
        position: [f64; 3],
    },
    /// No triangulation of the hole avoids zero-area triangles and edges the mesh already has.
    NoPatch {
        /// Its boundary edges.
        edges: usize,
        /// Where.
        position: [f64; 3],
    },
    /// Filling the hole would close a component into a sheet that encloses no volume (a flat
    /// disc, a single triangle).
    EnclosesNothing {
        /// Its boundary edges.
        edges: usize,
        /// Where.
        position: [f64; 3],
    },
}

impl HoleError {
    /// The stable machine-readable name of the error.
    pub fn code(&self) -> &'static str {
        match self {
            HoleError::NotSimple { .. } => "HoleNotSimple",
            HoleError::TooLarge { .. } => "HoleTooLarge",
            HoleError::NoPatch { .. } => "HoleNoPatch",
            HoleError::EnclosesNothing { .. } => "HoleEnclosesNothing",
        }
    }
}

/// `(x, y, z)` with 6 significant digits.
struct At([f64; 3]);

impl fmt::Display for At {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y, z] = self.0;
        write!(f, "({x:.6}, {y:.6}, {z:.6})")
    }
}

impl fmt::Display for HoleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            HoleError::NotSimple { vertex, position } => write!(
                f,
                "cannot fill holes: the boundary passes twice through vertex {vertex} at {}, \
                 so the hole there is not a simple loop",
                At(position)
            ),
            HoleError::TooLarge {
                edges,
                limit,
                position,
            } => write!(
                f,
                "cannot fill the hole of {edges} boundary edges at {}: holes of more than \
                 {limit} edges are not filled",
                At(position)
            ),
            HoleError::NoPatch { edges, position } => write!(
                f,
                "cannot fill the hole of {edges} boundary edges at {}: every triangulation \
                 of it has a zero-area triangle or repeats an edge of the mesh",
                At(position)
            ),
            HoleError::EnclosesNothing { edges, position } => write!(
                f,
                "cannot fill the hole of {edges} boundary edges at {}: its component would \
                 close into a flat sheet that encloses no volume",
                At(position)
            ),
        }
    }
}

impl std::error::Error for HoleError {}
