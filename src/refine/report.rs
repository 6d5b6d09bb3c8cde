//! The report of a run: what was inserted and why, how long each phase took, whether the
//! refinement converged, and the quality and topology of the output.
//!
//! Field names are serialised in camelCase; they are part of the CLI's `--json` output and of
//! the JavaScript API and stay stable.

use crate::quality::{Quality, Topology};
use serde::Serialize;

/// The stop reason of a run that converged in the working frame but whose output, mapped back
/// to the user's coordinates, breaks the radius-edge bound (see `api::remesh`).
pub const ROUNDED_OUTPUT: &str = "the output's coordinates, rounded at the input's position, \
     break the radius-edge bound: move the model nearer the origin";

/// Insertions per test of the paper.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Insertions {
    /// Initial samples (farthest-point sampling of G's vertices per component).
    pub initial: usize,
    /// VEdge: a Voronoi edge met G tangentially or at least twice.
    pub vedge: usize,
    /// Disk: an umbrella was not a topological disk.
    pub disk: usize,
    /// FCycle: a Voronoi facet met G in a closed cycle.
    pub fcycle: usize,
    /// VCell: `#v - #e + #g != 1` for `G ∩ V_q`.
    pub vcell: usize,
    /// GeomRecov (i): radius-edge ratio above `1 + 8λ`.
    pub radius_edge: usize,
    /// GeomRecov (ii): `r(t) / h_q` above `12λ`.
    pub pole_ratio: usize,
    /// The optional absolute size cap.
    pub max_radius: usize,
    /// `r(t) / H(q)` above `12λ·s`, with `H` the sizing field from G (`refine::sizing`).
    pub sizing: usize,
    /// The deviation from G above the distance bound (`refine::deviation`).
    pub max_distance: usize,
}

/// Bad elements that were left as they are.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Skipped {
    /// The element was below the size floor.
    pub below_size_floor: usize,
    /// The point to insert coincided (within a tiny tolerance) with an existing sample.
    pub too_close: usize,
    /// The test had no point to insert (an empty intersection where one was expected).
    pub no_point: usize,
    /// Feature protection: the point lay in the protecting ball of its sample
    /// (`refine::protection`). Not serialized when 0 (every run without features).
    #[serde(skip_serializing_if = "is_zero")]
    pub inside_ball: usize,
    /// Samples at which a test still fails at the end (their element was left bad and their
    /// cell did not change since).
    pub left_bad: usize,
    /// Those samples per test, by the paper's test name.
    pub left_bad_by_test: Vec<(String, usize)>,
    /// Where: the position of one such sample.
    pub example: Option<[f64; 3]>,
    /// Every sample where a test still fails at the end, once per failing test (so a sample
    /// failing two tests is listed twice). When a bound stopped the run, the samples still
    /// queued were tested before the report was written, so the list is complete.
    pub left_bad_samples: Vec<LeftBadSample>,
    /// The tests whose phase never started (the run stopped before it, or `stopAfter` skipped
    /// it): nothing is known about them.
    pub tests_not_run: Vec<String>,
}

/// A sample where a test still fails at the end.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct LeftBadSample {
    /// The paper's name of the test ("VEdge", "Disk", "FCycle", "VCell", "GeomRecov").
    pub test: String,
    /// Position of the sample.
    pub position: [f64; 3],
}

/// Seconds spent per phase.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct PhaseSeconds {
    /// Validation of the input, building the surface index and the sizing field.
    pub setup: f64,
    /// MfldRecov.
    pub manifold: f64,
    /// TopoRecov.
    pub topology: f64,
    /// GeomRecov.
    pub geometry: f64,
    /// Extracting and measuring the output.
    pub output: f64,
    /// Everything.
    pub total: f64,
}

/// Seconds per step of the whole run, input to output, finer than [`PhaseSeconds`]: every
/// step outside the refinement itself should stay a small share of `total` (issue 10).
/// The steps run in this order; `total` is their sum measured as one span.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Timings {
    /// Reading the input file (set by the CLI; 0 through the library, which gets a mesh).
    pub read: f64,
    /// Closing holes (`fillHoles`).
    pub fill_holes: f64,
    /// Coordinate range, working frame, welding, triangulation, orientation and the other
    /// checks of `input::validate`, except the self-crossing check.
    pub validate: f64,
    /// The self-intersection check of validation (`input::crossing`).
    pub self_crossing: f64,
    /// Building the BVH of G (`SurfaceOracle::new`).
    pub bvh: f64,
    /// The sizing field `H` (`refine::sizing`).
    pub sizing: f64,
    /// The initial sample and the refiner's setup.
    pub initial_sample: f64,
    /// MfldRecov, TopoRecov and GeomRecov (`phaseSeconds.{manifold,topology,geometry}`).
    pub refinement: f64,
    /// Extracting T from the restricted facets (`refine::output::extract`, before orienting).
    pub extract: f64,
    /// Orienting T consistently and outward (`refine::output::orient_outward`).
    pub orient: f64,
    /// Angles and radius-edge ratios (`quality::quality`), in the working frame and again on
    /// the delivered positions.
    pub quality: f64,
    /// `density.maxSizeRatio`.
    pub size_ratio: f64,
    /// `quality.maxPoleRatio` and the resolution-floor exemptions.
    pub pole_ratio: f64,
    /// `density.maxDeviation` (with a distance bound only).
    pub deviation: f64,
    /// Topology figures of input and output.
    pub topology: f64,
    /// The two-sided Hausdorff estimate (`refine::distance`).
    pub hausdorff: f64,
    /// Mapping the output back to the user's coordinates.
    pub deliver: f64,
    /// With `targetVertices`: the runs of the search that the returned state did not continue.
    pub other_runs: f64,
    /// Writing the output file (set by the CLI; 0 through the library).
    pub write: f64,
    /// Everything from the input mesh to the report (`phaseSeconds.total`; without `read`
    /// and `write`).
    pub total: f64,
}

impl Timings {
    /// The steps outside the refinement with their seconds, in run order (names as in JSON).
    pub fn steps(&self) -> [(&'static str, f64); 19] {
        [
            ("read", self.read),
            ("fillHoles", self.fill_holes),
            ("validate", self.validate),
            ("selfCrossing", self.self_crossing),
            ("bvh", self.bvh),
            ("sizing", self.sizing),
            ("initialSample", self.initial_sample),
            ("refinement", self.refinement),
            ("extract", self.extract),
            ("orient", self.orient),
            ("quality", self.quality),
            ("sizeRatio", self.size_ratio),
            ("poleRatio", self.pole_ratio),
            ("deviation", self.deviation),
            ("topology", self.topology),
            ("hausdorff", self.hausdorff),
            ("deliver", self.deliver),
            ("otherRuns", self.other_runs),
            ("write", self.write),
        ]
    }
}

/// Runs `f` and adds its seconds to `slot`.
pub fn timed<T>(slot: &mut f64, f: impl FnOnce() -> T) -> T {
    let start = crate::clock::now();
    let value = f();
    *slot += crate::clock::now() - start;
    value
}

/// Input and output topology side by side.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct TopologyReport {
    /// The input surface G.
    pub input: Topology,
    /// The output T.
    pub output: Topology,
    /// Output is a closed, oriented 2-manifold whose components have the Euler characteristics
    /// of the input's (`perComponent` of both agree as multisets). When false, the report names
    /// a failing or unrun topology test (`skipped.leftBadSamples`, `skipped.testsNotRun`).
    pub preserved: bool,
}

/// Everything a run reports.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Report {
    /// λ used.
    pub lambda: f64,
    /// Input vertices after welding.
    pub input_vertices: usize,
    /// Input triangles after triangulating polygons.
    pub input_triangles: usize,
    /// Exactly coincident input vertices that were welded.
    pub welded_vertices: usize,
    /// Input components that were re-oriented.
    pub reoriented_components: usize,
    /// Samples in the Delaunay tetrahedralization at the end.
    pub samples: usize,
    /// Output vertices.
    pub output_vertices: usize,
    /// Output triangles.
    pub output_triangles: usize,
    /// Insertions per test.
    pub insertions: Insertions,
    /// Elements left bad.
    pub skipped: Skipped,
    /// Seconds per phase.
    pub phase_seconds: PhaseSeconds,
    /// The last phase that ran ("manifold", "topology", "geometry").
    pub last_phase: String,
    /// True when every test of every phase that ran passes on the output.
    pub converged: bool,
    /// Why the run ended: "converged", "stopped after `<phase>`", "max vertices reached",
    /// "time limit", "cancelled", "bad elements left (see skipped)", or [`ROUNDED_OUTPUT`].
    pub stop_reason: String,
    /// Quality of the output triangles.
    pub quality: Quality,
    /// Topology of input and output.
    pub topology: TopologyReport,
    /// The holes closed before remeshing (with `fill_holes`; empty otherwise).
    pub holes_filled: Vec<crate::input::holes::HoleFilled>,
    /// Which control set the density, and what it measured.
    pub density: DensityReport,
    /// Seconds per step of the whole run, finer than `phaseSeconds`.
    pub timings: Timings,
    /// With feature protection (`Params::features`): G's feature counts, the output's smallest
    /// angles at features and away from them, and what the protection did; `None`, and absent
    /// from the JSON, when features are off. When set, `refine::verify` checks the output
    /// against G's features (`features::check_output`) and these figures against it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub features: Option<FeatureReport>,
}

/// The features of a protected run (`refine::protection`): the figures any output can be
/// measured by (`features::FeatureFigures`, flattened into this object in the JSON) and what
/// only the run knows.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FeatureReport {
    /// G's feature counts and the output's angles at and away from features, measured by
    /// `FeatureFigures::measure` (a triangle is at a feature when a vertex lies on one).
    #[serde(flatten)]
    pub figures: crate::features::FeatureFigures,
    /// Protecting balls inserted.
    pub protecting_balls: usize,
    /// Largest radius-edge ratio of a triangle with no ball centre for a vertex (the bound
    /// `1 + 8λ` holds for these when converged).
    pub max_radius_edge_away: f64,
    /// Output vertices at ball centres whose triangles do not form, on every patch the ball
    /// borders, as many fans as the patch has sectors at the centre, each ending at two other
    /// ball centres, or whole disks (a patch on both sides of the feature) (DelPSC's
    /// per-patch disk, `protection::fans_ok`, which Disk refines for at ball centres: 0 when
    /// converged). `refine::verify` recomputes it from the rebuilt table
    /// (`tests/verify_bounds.rs`: 9 on a run stopped before any sample but the balls).
    pub broken_fans: usize,
    /// Sharp feature edges left unprotected because their polylines need balls below the
    /// size floor (`refine::protection`, "The floor"): a scan's folds and slivers; the
    /// figures above and the check count the graph without them.
    pub unprotected_edges: usize,
    /// The shrink level of every shrunk polyline of that graph, `[polyline, level]` (its
    /// balls' radius bound divided by `2^level`; `refine::protection`, "Shrinking"): what
    /// `verify` needs to recompute the balls.
    pub shrink_levels: Vec<[usize; 2]>,
    /// Whole runs made: 1, plus one per round of shrinking.
    pub shrink_rounds: usize,
}

/// The density and fidelity controls of a run (`refine::sizing`, `deviation`, `target`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct DensityReport {
    /// The control that set the density: `"lambda"`, `"targetVertices"` or `"maxDistance"`.
    pub control: String,
    /// The size scale `s` used (1 unless a target vertex count chose it).
    pub size_scale: f64,
    /// The density bound `12λ·s` on `r(t)/h_q` and `r(t)/H(q)`.
    pub size_bound: f64,
    /// `max r(t) / H(q)` over output triangles and their vertices (at most `sizeBound` when
    /// converged).
    pub max_size_ratio: f64,
    /// The absolute distance bound, when one was given or a target vertex count chose one.
    pub max_distance: Option<f64>,
    /// The largest deviation of an output triangle from G (`refine::deviation`), measured when
    /// a distance bound was given, over the triangles whose dual meets G once and
    /// transversally (every triangle of a converged output). With feature protection it
    /// includes the triangles with a ball corner (measured from their weighted circumcentre),
    /// which the bound holds only while their surface power ball is larger than their balls
    /// (`refine::geometry`): it can exceed `max_distance` there (fandisk at 30k: 2.8×).
    pub max_deviation: Option<f64>,
    /// The target vertex count, when one was given.
    pub target_vertices: Option<usize>,
    /// Output vertex counts of the steps the target search made, in order: whole runs, or
    /// converged states refined further (the result is the converged one closest to the target).
    pub target_runs: Vec<usize>,
    /// Per entry of `targetRuns`: true when that step continued the state before it under a
    /// tighter bound (`refine::target`), false for a run from scratch.
    pub target_continued: Vec<bool>,
    /// With `targetVertices`: true when the distance bound could not be met above the size
    /// floor and the count came from the size scale of `H` (`refine::target`).
    pub target_fallback: bool,
}

/// For `skip_serializing_if`.
fn is_zero(n: &usize) -> bool {
    *n == 0
}
