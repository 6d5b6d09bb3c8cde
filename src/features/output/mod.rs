//! The output side of feature protection (issue 14, item 3): an independent checker that an
//! output mesh T keeps the feature graph of the input G, and the figures a report gives of it.
//! It reads only G (positions, triangles, its [`Features`]) and T (positions, triangles), so it
//! applies to any output, ours or another tool's.
//!
//! # What is checked, in this order ([`check_output`]; the first failure is returned)
//! Let `F` be G's feature graph (polylines between corners, closed loops, see `features`),
//! `D` the diagonal of G's bounding box and `ε = OUTPUT_TOLERANCE · D`. The output's vertices
//! are those its triangles use (an unused position is on nothing and at no corner).
//! 1. **Corners**: every corner `c` of G has an output vertex within `ε` of it.
//! 2. **Chains**: every polyline `P` of length `L`, parametrised by arc length `s ∈ [0, L]`,
//!    appears in T as a *chain*: output vertices `w₀, …, w_m` within `ε` of `P` at
//!    parameters `0 = s₀ < s₁ < … < s_m = L` (each step longer than `ε`), every `w_i w_{i+1}`
//!    an edge of T; `w₀` and `w_m` are the output vertices at its end corners (a closed loop
//!    starts at its output vertex of least `s` and its last edge returns to it). The chain
//!    is found by walking from `w₀`, each time to the output neighbour on `P` with the least
//!    parameter ahead. Every output vertex within `ε` of `P` must be on its chain, so a chain
//!    edge skips no output vertex on `P`: the chain is T restricted to `P`. A chain edge is a
//!    chord of the arc of `P` between its ends, not that arc (`P` bends at its own vertices);
//!    the largest distance from a vertex of `P` inside such an arc to its chord is reported
//!    ([`OutputCheck::max_chord_deviation`], relative to `D`) rather than bounded.
//! 3. **Patches**: every output vertex is within `ε` of G, and its *patch set* is the set of
//!    patches of G ([`super::patch_labels`]) with a triangle within `ε` of it (one patch
//!    inside a patch, all the patches around a feature point on `F`). A triangle of T *belongs*
//!    to the patches common to its three vertices' sets; none means it straddles a feature.
//!    T is cut along its chain edges into *output patches* (components across the other
//!    edges); the patches common to all triangles of an output patch must not be empty (else
//!    it reaches across a feature from one patch to another). Where several remain (every
//!    vertex of the output patch on `F`) the one with a triangle nearest to the centroid of
//!    its first triangle is taken (a floating-point tie-break, the only place where distances
//!    decide more than "within `ε`"). Output patches and patches of G must then correspond
//!    one to one.
//! 4. **Boundary**: an output edge with one triangle is a chain edge of a polyline of
//!    boundary edges of G, and every chain edge of such a polyline has one triangle: the
//!    output's boundary is G's, no hole filled, none opened.
//! 5. **Topology per patch**: the triangles of each patch of G and those of its output patch
//!    have the same Euler characteristic `V − E + F` and the same number of boundary loops
//!    (components of the graph of edges with one triangle, as in `input::topology`). With the
//!    one-to-one correspondence this is the per-patch topology DelPSC's generalized
//!    topological ball property gives (Dey–Levine 2009, Theorem 1: the restricted complex is
//!    homeomorphic to G with each patch mapped to a patch and each curve to a curve).
//!
//! **Why a tolerance.** The vertices of a protected output on `F` are the centres of protecting
//! balls, points constructed on G's segments (`a + t(b − a)` rounded), and every output vertex
//! is a constructed point on a triangle of G; both are off by a few ulps of their coordinates,
//! so "on `P`" or "on a triangle" holds only up to rounding. `ε = 10⁻⁹ D` is far above that
//! (about `10⁻¹⁶ D` per coordinate in the working frame, where `D = 1`), the same margin as
//! `refine::verify`'s "on G", and far below any feature a mesh keeps: two parts of `F` closer
//! than `ε` without sharing a vertex already make protection fail (`ProtectionFailed`). Every
//! "within `ε`" is a floating-point distance against `ε`; apart from the tie-break of check 3
//! every other decision is combinatorial (parameters along a polyline are compared with a
//! margin of `ε`, chains and patches are graph searches).
//!
//! **Figures** ([`FeatureFigures`]): the feature counts of G and the smallest angle of T's
//! triangles away from features and at them, separately (angles at a sharp corner of G cannot
//! be bounded: a corner of angle `θ` gets triangles of angle at most `θ`). A triangle is *at* a
//! feature when one of its vertices is within `ε` of `F` (corners included); otherwise it is
//! *away*.

mod chains;
mod cut;
mod figures;
mod locate;

pub use figures::FeatureFigures;
pub use locate::triangle_distance;

use super::Features;
use crate::geom::DVec3;
use std::fmt;

/// The tolerance of "on G", "on a polyline", "at a corner", relative to the diagonal of G's
/// bounding box (see the module docs for why one is needed).
pub const OUTPUT_TOLERANCE: f64 = 1e-9;

/// The input G and its feature graph, as the checker reads them.
#[derive(Clone, Copy, Debug)]
pub struct Ground<'a> {
    /// G's vertex positions.
    pub positions: &'a [DVec3],
    /// G's triangles (vertex ids into `positions`, no repeated id).
    pub triangles: &'a [[u32; 3]],
    /// G's features (`features::detect` on these triangles).
    pub features: &'a Features,
}

/// What a passing check counted.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OutputCheck {
    /// Corners of G, each an output vertex.
    pub corners: usize,
    /// Polylines of G, each a chain of output edges.
    pub polylines: usize,
    /// Output edges on chains.
    pub chain_edges: usize,
    /// Output vertices on `F` (on some chain).
    pub feature_vertices: usize,
    /// Patches of G, each matched by one output patch.
    pub patches: usize,
    /// Largest distance from a vertex of a polyline inside a chain edge's arc to that edge,
    /// relative to G's diagonal (0 when every chain edge is an edge of G).
    pub max_chord_deviation: f64,
}

/// What fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputFailureKind {
    /// An output triangle names a vertex beyond the count or repeats one.
    BadOutputTriangle,
    /// A corner of G has no output vertex within the tolerance.
    CornerMissing,
    /// A closed loop of G has no output vertex on it.
    PolylineMissing,
    /// A chain stops: no output edge goes on along the polyline from its last vertex.
    PolylineBroken,
    /// An output vertex on a polyline is not on its chain.
    VertexOffChain,
    /// An output vertex is not on G.
    VertexOffSurface,
    /// An output triangle's vertices have no patch of G in common.
    TriangleStraddles,
    /// The triangles of an output patch (T cut along its chains) have no patch in common.
    PatchMixed,
    /// Two output patches lie on one patch of G.
    PatchSplit,
    /// A patch of G has no output patch.
    PatchMissing,
    /// An output boundary edge is not on a boundary polyline of G, or a chain edge of one is
    /// not an output boundary edge.
    BoundaryMismatch,
    /// A patch's Euler characteristic or boundary loops differ between G and T.
    PatchTopology,
}

impl OutputFailureKind {
    /// The stable code, e.g. `"PolylineBroken"`.
    pub fn code(self) -> &'static str {
        match self {
            OutputFailureKind::BadOutputTriangle => "BadOutputTriangle",
            OutputFailureKind::CornerMissing => "CornerMissing",
            OutputFailureKind::PolylineMissing => "PolylineMissing",
            OutputFailureKind::PolylineBroken => "PolylineBroken",
            OutputFailureKind::VertexOffChain => "VertexOffChain",
            OutputFailureKind::VertexOffSurface => "VertexOffSurface",
            OutputFailureKind::TriangleStraddles => "TriangleStraddles",
            OutputFailureKind::PatchMixed => "PatchMixed",
            OutputFailureKind::PatchSplit => "PatchSplit",
            OutputFailureKind::PatchMissing => "PatchMissing",
            OutputFailureKind::BoundaryMismatch => "BoundaryMismatch",
            OutputFailureKind::PatchTopology => "PatchTopology",
        }
    }
}

/// The first check that fails: what, which element, where.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputFailure {
    /// What fails.
    pub kind: OutputFailureKind,
    /// The polyline of G (index into `features.polylines`), when about one.
    pub polyline: Option<u32>,
    /// The corner of G (index into `features.corners`), when about one.
    pub corner: Option<u32>,
    /// The output triangle, when about one.
    pub triangle: Option<u32>,
    /// The output vertex, when about one.
    pub vertex: Option<u32>,
    /// The patch of G, when about one.
    pub patch: Option<u32>,
    /// Where.
    pub position: Option<DVec3>,
    /// What and where, in words.
    pub message: String,
    /// What was counted before the failure: G's corners, polylines and (once located)
    /// patches always, the chains' counts when they were all found.
    pub counts: Box<OutputCheck>,
}

impl OutputFailure {
    fn new(kind: OutputFailureKind, message: String) -> OutputFailure {
        OutputFailure {
            kind,
            polyline: None,
            corner: None,
            triangle: None,
            vertex: None,
            patch: None,
            position: None,
            message,
            counts: Box::default(),
        }
    }

    /// The stable code of the failure.
    pub fn code(&self) -> &'static str {
        self.kind.code()
    }
}

impl fmt::Display for OutputFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.code(), self.message)
    }
}

impl std::error::Error for OutputFailure {}

/// Checks that the output `positions`, `triangles` keeps G's features (see the module docs);
/// the counts, or the first failure.
pub fn check_output(
    ground: &Ground,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Result<OutputCheck, OutputFailure> {
    if let Some(f) = bad_triangle(ground, positions, triangles) {
        return Err(f);
    }
    let located = locate::Located::new(ground, positions, triangles);
    check_located(ground, &located, positions, triangles)
}

/// [`check_output`] and the [`FeatureFigures`] of the same output (one location of its
/// vertices), for features detected at `feature_angle` degrees; no figures when an output
/// triangle is bad (`BadOutputTriangle`).
pub fn check_and_measure(
    ground: &Ground,
    feature_angle: f64,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> (Result<OutputCheck, OutputFailure>, Option<FeatureFigures>) {
    if let Some(f) = bad_triangle(ground, positions, triangles) {
        return (Err(f), None);
    }
    let located = locate::Located::new(ground, positions, triangles);
    let figures = FeatureFigures::of(ground, feature_angle, &located, positions, triangles);
    let check = check_located(ground, &located, positions, triangles);
    (check, Some(figures))
}

/// The counts every result carries: those of G.
fn ground_counts(ground: &Ground) -> OutputCheck {
    OutputCheck {
        corners: ground.features.corners.len(),
        polylines: ground.features.polylines.len(),
        ..OutputCheck::default()
    }
}

/// `BadOutputTriangle` for the first triangle naming a vertex beyond the count or repeating
/// one.
fn bad_triangle(
    ground: &Ground,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Option<OutputFailure> {
    let t = triangles.iter().position(|t| {
        t.iter().any(|&v| v as usize >= positions.len())
            || t[0] == t[1]
            || t[1] == t[2]
            || t[0] == t[2]
    })?;
    let message = format!(
        "output triangle {t} {:?} names a vertex beyond the {} vertices or repeats one",
        triangles[t],
        positions.len()
    );
    let mut f = OutputFailure::new(OutputFailureKind::BadOutputTriangle, message);
    f.triangle = Some(t as u32);
    f.counts = Box::new(ground_counts(ground));
    Some(f)
}

/// Checks 1–5 on located output vertices.
fn check_located(
    ground: &Ground,
    located: &locate::Located,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Result<OutputCheck, OutputFailure> {
    let mut counts = ground_counts(ground);
    counts.patches = located.patch_count;
    let with = |mut f: OutputFailure, counts: &OutputCheck| {
        f.counts = Box::new(counts.clone());
        f
    };
    located.check_corners().map_err(|f| with(f, &counts))?;
    let chains = chains::Chains::find(ground, located, positions, triangles)
        .map_err(|f| with(f, &counts))?;
    counts.chain_edges = chains.edges.len();
    counts.feature_vertices = located.feature_vertex_count();
    counts.max_chord_deviation = chains.max_chord_deviation;
    cut::check_patches(ground, located, &chains, positions, triangles)
        .map_err(|f| with(f, &counts))?;
    Ok(counts)
}
