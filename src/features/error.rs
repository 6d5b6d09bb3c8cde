//! Typed errors of feature detection: a stable code, the user edge and its OBJ line.

use std::fmt;

/// What is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FeatureErrorKind {
    /// `featureAngle` is not a number of degrees in `[0, 180]`.
    InvalidFeatureAngle,
    /// A user feature edge names a vertex beyond the vertex count.
    FeatureEdgeIndex,
    /// A user feature edge's two ends are the same vertex (after welding).
    FeatureEdgeCollapsed,
    /// A user feature edge is not an edge of the triangulated surface.
    FeatureEdgeNotOnSurface,
    /// `features::detect` was given a triangle naming a vertex beyond the count or repeating
    /// one (the crate's own callers pass validated triangles).
    FeatureTriangle,
    /// Protection parameters out of range (`features::protect`).
    InvalidProtectParams,
    /// No protecting ball fits somewhere on a feature polyline (zero-length feature edges,
    /// a feature touching itself).
    ProtectionFailed,
    /// Protection would need more balls than allowed (`ProtectParams::max_balls`).
    ProtectionTooDense,
}

/// A feature detection error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FeatureError {
    /// What is wrong.
    pub kind: FeatureErrorKind,
    /// The 1-based number of the user edge, when about one.
    pub edge: Option<usize>,
    /// The OBJ line of that edge, when known.
    pub line: Option<u32>,
    /// What and where.
    pub message: String,
}

impl FeatureError {
    /// The stable code, e.g. `"FeatureEdgeNotOnSurface"`.
    pub fn code(&self) -> &'static str {
        match self.kind {
            FeatureErrorKind::InvalidFeatureAngle => "InvalidFeatureAngle",
            FeatureErrorKind::FeatureEdgeIndex => "FeatureEdgeIndex",
            FeatureErrorKind::FeatureEdgeCollapsed => "FeatureEdgeCollapsed",
            FeatureErrorKind::FeatureEdgeNotOnSurface => "FeatureEdgeNotOnSurface",
            FeatureErrorKind::FeatureTriangle => "FeatureTriangle",
            FeatureErrorKind::InvalidProtectParams => "InvalidProtectParams",
            FeatureErrorKind::ProtectionFailed => "ProtectionFailed",
            FeatureErrorKind::ProtectionTooDense => "ProtectionTooDense",
        }
    }
}

impl fmt::Display for FeatureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for FeatureError {}
