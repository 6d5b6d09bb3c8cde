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
    /// A face whose area is zero (see `input::check` for the tolerance).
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
    /// A coordinate too large or too small, or a model too small, for the remesher's arithmetic:
    /// circumcentres and squared distances of coordinates beyond [`COORDINATE_LIMIT`] overflow
    /// `f64`; a model under [`EXTENT_LIMIT`] across, or a nonzero coordinate under
    /// [`TINY_RELATIVE`] of the model's diagonal, drives the products inside the exact
    /// predicates into the subnormal range, where they are no longer exact.
    CoordinateRange {
        /// 1-based vertex number of the first offending vertex (for a model too small: vertex 1).
        vertex: usize,
        /// The offending magnitude: a coordinate, or the model's bounding-box diagonal.
        value: f64,
        /// Which limit is broken.
        kind: RangeKind,
        /// Number of vertices breaking it (1 for a model too small).
        count: usize,
    },
    /// A closed component that bounds no volume: all its vertices lie in one plane (the
    /// "pillow" `f 1 2 3` / `f 1 3 2`), or within `1e-8` of the model's diagonal of one. Its Delaunay tetrahedralization would be flat, so no
    /// Voronoi edge could cross it; see `input::check`.
    DegenerateComponent {
        /// 1-based component number (components numbered by their first face).
        component: usize,
        /// A face of it.
        at: FacePlace,
        /// 0 when exactly flat, else the width of a slab around a plane holding it all,
        /// below `1e-8` of the model's diagonal (see `input::check`).
        width: f64,
        /// Number of such components.
        count: usize,
    },
    /// A closed component thinner than the run's size floor (`Params::size_floor` of the
    /// model's diagonal): resolving it needs elements below the floor, which the refinement
    /// leaves bad, so the run could not converge. Checked by `api::remesh` with its
    /// parameters (not by `validate`); see `input::check::thin_component`.
    ThinComponent {
        /// 1-based component number (components numbered by their first face).
        component: usize,
        /// A face of it.
        at: FacePlace,
        /// The width of a slab around a plane holding it all, relative to the diagonal.
        width: f64,
        /// The size floor it is below (relative to the diagonal).
        size_floor: f64,
        /// Number of such components.
        count: usize,
    },
    /// Every face collapsed when welding merged its corners (faces whose corners all sit at
    /// one or two points), so nothing is left to remesh.
    AllFacesCollapsed {
        /// Number of faces dropped.
        faces: usize,
    },
    /// Two faces of the input meet away from their shared vertices and edges (the surface
    /// crosses or touches itself), or a polygon's triangulation folds onto itself (`at` and
    /// `other` the same face). Found with exact predicates; see `input::crossing`.
    SelfIntersection {
        /// The first face of the first crossing pair (by face number).
        at: FacePlace,
        /// The face it meets (the same face when a polygon folds onto itself).
        other: FacePlace,
        /// Number of crossing pairs of faces found.
        count: usize,
        /// True when the search stopped at its work budget, so `count` is a lower bound.
        at_least: bool,
    },
    /// The self-intersection check would have had to test too many pairs of faces whose
    /// bounding boxes overlap (very long thin faces lying across each other), so it stopped
    /// rather than take quadratic time.
    TooManyOverlaps {
        /// Pairs of overlapping face boxes examined before stopping.
        pairs: u64,
        /// Number of triangles.
        triangles: usize,
    },
    /// A hole that `fill_holes` cannot close (see `input::holes`).
    Hole(crate::input::holes::HoleError),
    /// The input passes as given but not in the working frame, whose coordinates are snapped
    /// to `2^-32` of the diagonal (`geom::frame`): detail finer than that merges (a vertex
    /// `1e-12` off an edge folds its polygon). The code is the inner error's.
    Snapped(Box<InputError>),
}

/// Which limit of [`InputError::CoordinateRange`] an input breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RangeKind {
    /// A coordinate beyond [`COORDINATE_LIMIT`].
    TooLarge,
    /// A nonzero coordinate smaller than [`TINY_RELATIVE`] of the model's diagonal.
    TooSmall,
    /// A model under [`EXTENT_LIMIT`] across.
    ModelTooSmall,
}

/// Largest accepted absolute coordinate (see [`InputError::CoordinateRange`]).
pub const COORDINATE_LIMIT: f64 = 1e40;
/// Smallest accepted nonzero coordinate, relative to the model's diagonal (a coordinate of
/// `1e-300` in a unit model made the Delaunay structure inconsistent; rounding noise such as
/// `1e-17` is far above this).
pub const TINY_RELATIVE: f64 = 1e-30;
/// Smallest accepted bounding-box diagonal (see [`InputError::CoordinateRange`]).
pub const EXTENT_LIMIT: f64 = 1e-40;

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
            InputError::CoordinateRange { .. } => "CoordinateRange",
            InputError::DegenerateComponent { .. } => "DegenerateComponent",
            InputError::ThinComponent { .. } => "ThinComponent",
            InputError::SelfIntersection { .. } => "SelfIntersection",
            InputError::AllFacesCollapsed { .. } => "AllFacesCollapsed",
            InputError::TooManyOverlaps { .. } => "TooManyOverlaps",
            InputError::Hole(e) => e.code(),
            InputError::Snapped(e) => e.code(),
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
                 (hole filling, --fill-holes / fillHoles, {FILL_HINT}) or feature protection, \
                 which keeps the boundary (--features / features: 'auto')"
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
            InputError::CoordinateRange {
                vertex,
                value,
                kind,
                count,
            } => match kind {
                RangeKind::TooLarge => write!(
                    f,
                    "vertex {vertex} has a coordinate of magnitude {value:e}, beyond the \
                     supported ±{COORDINATE_LIMIT:e}{}; rescale the model",
                    more(*count, "vertex")
                ),
                RangeKind::TooSmall => write!(
                    f,
                    "vertex {vertex} has a nonzero coordinate of magnitude {value:e}, below \
                     {TINY_RELATIVE:e} of the model's size{}; round it to 0",
                    more(*count, "vertex")
                ),
                RangeKind::ModelTooSmall => write!(
                    f,
                    "the model is {value:e} across, below the supported {EXTENT_LIMIT:e}; \
                     rescale it"
                ),
            },
            InputError::DegenerateComponent {
                component,
                at,
                width,
                count,
            } => {
                if *width == 0.0 {
                    write!(
                        f,
                        "component {component}, with {at}, is flat: all its vertices lie in \
                         one plane, so it bounds no volume"
                    )?;
                } else {
                    write!(
                        f,
                        "component {component}, with {at}, is too thin to remesh: it lies \
                         within {width:e} of a plane, below 1e-8 of the model's size"
                    )?;
                }
                f.write_str(&more(*count, "component"))
            }
            InputError::ThinComponent {
                component,
                at,
                width,
                size_floor,
                count,
            } => {
                write!(
                    f,
                    "component {component}, with {at}, is too thin for the size floor: it lies \
                     in a slab {width:.3e} of the model's diagonal thick, below the size floor \
                     {size_floor:e}, so the refinement cannot resolve it; remesh it with a size \
                     floor below its thickness (--size-floor / sizeFloor)"
                )?;
                f.write_str(&more(*count, "component"))
            }
            InputError::AllFacesCollapsed { faces } => write!(
                f,
                "nothing to remesh: welding coincident vertices collapsed all {faces} faces \
                 (their corners coincide)"
            ),
            InputError::SelfIntersection {
                at,
                other,
                count,
                at_least,
            } => {
                if at == other {
                    write!(
                        f,
                        "{at} folds onto itself: its triangulation crosses itself"
                    )?;
                } else {
                    write!(f, "the surface intersects itself: {at} meets {other}")?;
                }
                let more = count.saturating_sub(1);
                let plus = if *at_least { "at least " } else { "" };
                match more {
                    0 => Ok(()),
                    1 => write!(f, " (and {plus}1 more pair of faces)"),
                    n => write!(f, " (and {plus}{n} more pairs of faces)"),
                }
            }
            InputError::TooManyOverlaps { pairs, triangles } => write!(
                f,
                "the self-intersection check stopped after {pairs} pairs of faces with \
                 overlapping bounding boxes among {triangles} triangles (long thin faces lying \
                 across each other); split the long faces"
            ),
            InputError::Hole(e) => e.fmt(f),
            InputError::Snapped(e) => write!(
                f,
                "{e}, once the coordinates are snapped to the working grid (2^-32 of the \
                 diagonal; the mesh has detail finer than that)"
            ),
        }
    }
}

/// What the `BoundaryEdges` message says of hole filling when it is not known whether
/// hole filling takes the mesh.
const FILL_HINT: &str =
    "can close simple holes of up to 1000 edges in a mesh with no other problem";

impl InputError {
    /// The message, saying for `BoundaryEdges` whether hole filling closes these holes
    /// (`fillable`, as `inspect` decides it) rather than what it can take in general.
    pub fn message_knowing_fillable(&self, fillable: bool) -> String {
        let text = self.to_string();
        match self {
            InputError::BoundaryEdges { .. } => text.replace(
                FILL_HINT,
                if fillable {
                    "closes these holes"
                } else {
                    "cannot close these holes as the mesh is"
                },
            ),
            _ => text,
        }
    }
}

impl std::error::Error for InputError {}

impl From<crate::input::holes::HoleError> for InputError {
    fn from(e: crate::input::holes::HoleError) -> InputError {
        InputError::Hole(e)
    }
}
