//! Feature detection on the input surface G: sharp edges, boundary and non-manifold edges and
//! the user's feature edges, chained into polylines between corners (issue 14, the first
//! foundation of feature protection, used by `refine::protection`).
//!
//! The paper (Dey–Li–Ray 2005) assumes G approximates a smooth surface. A piecewise smooth
//! surface is protected instead by sampling its *feature graph* first (Cheng–Dey–Ramos,
//! *Delaunay refinement for piecewise smooth complexes*, SODA 2007; Dey–Levine, DelPSC,
//! 2009; CGAL Mesh_3's `detect_features`). This module finds that graph:
//!
//! * **Sharp edges** (`detect`): an edge of exactly two triangles whose normals make an angle
//!   `θ ≥ featureAngle` (degrees, default [`DEFAULT_FEATURE_ANGLE`] = 60°, CGAL's default;
//!   `θ = 0` for a flat pair, 180° for a pair folded onto itself). The angle is taken between
//!   the two half-planes at the edge, `θ = 180° − φ` with `φ` the angle between
//!   `e × (w₁ − u)` and `e × (w₂ − u)` (`u` the lexicographically smaller end, `e = v − u`,
//!   `w₁, w₂` the opposite corners), so it depends neither on the faces' orientation (a
//!   non-orientable or inconsistently oriented input gives the same edges) nor on the order
//!   of the vertices. An edge with a zero-area triangle has no angle and is not sharp.
//! * **Ties.** Edges meant to lie at the threshold (a cube's 90°, a regular hexagonal prism's
//!   60°) land a few ulps to either side once their coordinates are rounded. Exact arithmetic
//!   would split them arbitrarily; so an edge within [`ANGLE_TIE_DEGREES`] (1e-6°) of the
//!   threshold counts as sharp (`θ ≥ featureAngle − 1e-6°`, CGAL's `≤ cos` tie rule with a
//!   margin). The comparison needs no trigonometry per edge (`s cos β ≤ c sin β` for the
//!   sine `s` and cosine `c` of `φ`, scaled, and `β = 180° − featureAngle + 1e-6°`), only
//!   `+ − × √`, which IEEE 754 rounds identically natively and in wasm.
//! * **Boundary edges** (one triangle) and **non-manifold edges** (three or more) are always
//!   features: every boundary loop of an open G is a feature polyline (or several, split at
//!   corners).
//! * **User edges**: pairs of vertices (JS `featureEdges`, OBJ `l` lines, each consecutive
//!   pair), mapped through welding; each must be an edge of G, else a typed
//!   [`FeatureError`] naming the edge and its OBJ line.
//!
//! **Chaining** (`chain`): *corners* are the vertices where a number of feature edges other
//! than two meet (ends of open chains, junctions of three or more). Polylines run from corner
//! to corner (both ends listed; they may be the same corner); the feature edges left are
//! closed loops without corners, listed from their smallest vertex id with `closed: true`
//! (the last vertex joins the first). Everything is ordered by vertex ids, so the result does
//! not depend on face order.
//!
//! **Patches** (`patch_labels`): the components of G's triangles across edges that are not
//! features, the smooth pieces protection keeps apart and the output must keep one by one.
//! **Output** (`output`): the independent checker that an output mesh keeps corners, polylines
//! (as chains of output edges), patches and their topology, and the report's feature figures.
//!
//! `inspect` runs detection beside `input::inspect` (one pass of the checks) for `remesh info`
//! and the JS `inspect`.

mod chain;
mod detect;
mod error;
mod inspect;
pub mod output;
mod patches;
pub mod protect;

pub use chain::chain;
pub use detect::{detect, detect_on, is_sharp, user_edges_on, SharpTest};
pub use error::{FeatureError, FeatureErrorKind};
pub use inspect::{inspect, inspect_protected, FeatureSummary, INFO_BALLS};
pub use output::{
    check_output, FeatureFigures, Ground, OutputCheck, OutputFailure, OutputFailureKind,
};
pub use patches::patch_labels;
pub use protect::{
    check_protection, protect, Ball, Home, Place, ProtectParams, Protection, ProtectionViolation,
    ViolationKind,
};

/// Default `featureAngle` in degrees (CGAL's `detect_features` default).
pub const DEFAULT_FEATURE_ANGLE: f64 = 60.0;
/// Angles within this many degrees of `featureAngle` count as reaching it (see the docs).
pub const ANGLE_TIE_DEGREES: f64 = 1e-6;

/// Bits of [`FeatureEdge::kinds`].
pub mod kind {
    /// Two triangles meet at an angle of at least `featureAngle`.
    pub const SHARP: u8 = 1;
    /// One triangle: on a boundary loop.
    pub const BOUNDARY: u8 = 2;
    /// Three or more triangles.
    pub const NON_MANIFOLD: u8 = 4;
    /// Given by the user (JS `featureEdges`, OBJ `l`).
    pub const USER: u8 = 8;
}

/// A feature edge: its ends (`lo < hi`, vertex ids of the surface) and why it is one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FeatureEdge {
    /// The two ends, smaller id first.
    pub ends: [u32; 2],
    /// Bits of [`kind`]; several may be set (a user edge that is also sharp).
    pub kinds: u8,
}

/// A chain of feature edges: corner to corner, or a closed loop without corners.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Polyline {
    /// Vertex ids in order; an open polyline starts and ends at corners (possibly the same);
    /// a closed one lists each vertex once.
    pub vertices: Vec<u32>,
    /// True for a loop without corners (the last vertex joins the first).
    pub closed: bool,
}

impl Polyline {
    /// Number of edges.
    pub fn edge_count(&self) -> usize {
        match self.closed {
            true => self.vertices.len(),
            false => self.vertices.len() - 1,
        }
    }
}

/// A user-given feature edge, in the ids of the mesh as given (before welding).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UserEdge {
    /// The two vertex ids (0-based).
    pub ends: [u32; 2],
    /// The OBJ line it came from, if any.
    pub line: Option<u32>,
}

impl UserEdge {
    /// The edges of OBJ `l` lines, each consecutive pair with the statement's line.
    pub fn from_obj_lines(lines: &[crate::input::obj::ObjLine]) -> Vec<UserEdge> {
        lines
            .iter()
            .flat_map(|l| {
                l.edges().map(|ends| UserEdge {
                    ends,
                    line: Some(l.line),
                })
            })
            .collect()
    }

    /// Edges from flat vertex pairs (`[a0, b0, a1, b1, ...]`; an odd last id is left out, the
    /// callers check the length).
    pub fn from_pairs(flat: &[u32]) -> Vec<UserEdge> {
        flat.chunks_exact(2)
            .map(|p| UserEdge {
                ends: [p[0], p[1]],
                line: None,
            })
            .collect()
    }
}

/// Options of detection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeatureOptions {
    /// Normal angle in degrees from which an edge is sharp, in `[0, 180]`.
    pub angle: f64,
}

impl Default for FeatureOptions {
    fn default() -> Self {
        FeatureOptions {
            angle: DEFAULT_FEATURE_ANGLE,
        }
    }
}

impl FeatureOptions {
    /// `InvalidFeatureAngle` unless the angle is a number in `[0, 180]`.
    pub fn validate(&self) -> Result<(), FeatureError> {
        if (0.0..=180.0).contains(&self.angle) {
            return Ok(());
        }
        Err(FeatureError {
            kind: FeatureErrorKind::InvalidFeatureAngle,
            edge: None,
            line: None,
            message: format!(
                "featureAngle must be a number of degrees in [0, 180], got {}",
                self.angle
            ),
        })
    }
}

/// The feature graph of a surface (see the module docs).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Features {
    /// Feature edges, sorted by their ends.
    pub edges: Vec<FeatureEdge>,
    /// The chains of feature edges; every feature edge is in exactly one.
    pub polylines: Vec<Polyline>,
    /// Vertices where a number of feature edges other than two meet, sorted.
    pub corners: Vec<u32>,
    /// Boundary loops of the surface (connected components of its boundary edges).
    pub boundary_loops: usize,
}

impl Features {
    /// Feature edges with `bit` (a [`kind`]) set.
    pub fn count(&self, bit: u8) -> usize {
        self.edges.iter().filter(|e| e.kinds & bit != 0).count()
    }
}
