//! Delaunay refinement of a polygonal surface: MfldRecov, TopoRecov and GeomRecov of Dey, Li
//! and Ray, *Polygonal Surface Remeshing with Delaunay Refinement* (IMR 2005), sections 2–3.
//!
//! # Algorithm
//! A sample Q of points on G grows by insertion into `Del Q` ([`crate::delaunay`]). After each
//! insertion only the changed places are re-examined ([`queues`]): the facets of the new
//! tetrahedra get their duals intersected with G ([`crate::restricted::duals`]), and the new
//! sample and the samples on the cavity boundary are queued for the tests, which run highest
//! class first — VEdge, Disk ([`mod@topology`], MfldRecov), then FCycle and VCell (TopoRecov), then
//! the radius-edge and pole-ratio criteria ([`geometry`], GeomRecov). In GeomRecov the
//! cell-clipping tests FCycle and VCell are served after the geometry criteria, so a cell is
//! clipped about once, in its final state, among candidate triangles found for all cells at
//! once by one pass over G's triangles ([`rvd`]); a phase still ends only when all its queues are
//! empty, so the final state passes every test ([`queues`], ARCHITECTURE.md "Refinement
//! performance"). The output T is the set of restricted triangles ([`output`]).
//!
//! # Quality guarantees
//! When the run converges (`report.converged`): T is the restricted Delaunay triangulation of Q,
//! every triangle's dual Voronoi edge meets G exactly once, every triangle has radius-edge
//! ratio at most `1 + 8λ` and `r(t) ≤ 12λ h_q` at each of its vertices — except the triangles
//! the resolution floor exempts ([`geometry`]; counted in `quality.exempted_by_resolution_floor`)
//! — and (Theorem 1 of the paper, via the topological ball property) T is homeomorphic to G.
//! The report says whether the output's components have the input's Euler characteristics
//! (compared per component, as multisets).
//!
//! When it does not converge, the report names every sample where a test still fails, by test
//! (`skipped.left_bad_samples`; the samples still queued when a bound stopped the run are tested
//! first), and the tests that never ran. [`verify`] checks all of this on every output.
//!
//! # General limitations
//! The paper proves termination only when G is `(δ, μ)`-flat with respect to a smooth surface
//! (section 6). Real models have creases and corners; there refinement may go on forever, so
//! every run is bounded: by `Params::max_vertices`, and by a size floor below which a bad element
//! is left as it is. A run that hits a bound is *not an error*: it returns its mesh with
//! `converged: false` and says which test kept failing and where.
//!
//! # Stability
//! All Delaunay decisions use exact predicates with symbolic perturbation; the same input and
//! parameters give the same output on every platform.

pub mod deviation;
pub mod distance;
pub mod driver;
pub mod geometry;
pub mod initial;
pub mod output;
pub mod params;
pub mod patch_check;
pub mod protection;
pub mod queues;
pub mod report;
pub mod rvd;
pub mod sizing;
pub mod state;
pub mod target;
pub mod topology;
pub mod verify;

pub use params::{ParamError, Params, Phase};
pub use report::Report;

use crate::clock;
use crate::geom::DVec3;
use crate::quality::{quality, topology};
use crate::restricted::poles::PoleScratch;
use crate::surface::SurfaceOracle;
use report::timed;
use serde::Serialize;

/// Progress of a run, passed to the caller's callback.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Progress {
    /// The phase running.
    pub phase: Phase,
    /// Samples so far.
    pub vertices: usize,
    /// Refinement insertions so far (not counting the initial sample).
    pub inserted: usize,
}

/// The output mesh T and the report.
#[derive(Clone, Debug)]
pub struct Remeshed {
    /// Output vertices (all on G).
    pub positions: Vec<DVec3>,
    /// Output triangles, oriented like G (outward).
    pub triangles: Vec<[u32; 3]>,
    /// What happened.
    pub report: Report,
    /// The output vertices in the working frame (`geom::frame`), kept when the way back to
    /// the user's coordinates rounded them (a model far from the origin): the refinement's
    /// guarantees hold for these, and `positions` are their rounding (see
    /// [`crate::api::remesh`]). `None` when `positions` map back to them exactly.
    pub working_positions: Option<Vec<DVec3>>,
}

/// Remeshes the validated surface in `oracle` (see the module docs). `on_progress` is called
/// regularly; returning `false` stops the run, which then returns what it has with
/// `converged: false`. With `params.target_vertices` the size scale is chosen by whole runs
/// ([`target`]); otherwise one run at `params.size_scale`.
pub fn remesh_surface(
    oracle: &SurfaceOracle,
    params: &Params,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Remeshed, ParamError> {
    params.validate()?;
    let start = clock::now();
    let sizing = std::sync::Arc::new(sizing::SizingField::from_surface(oracle.surface()));
    let sizing_seconds = clock::now() - start;
    // The protection is computed once, here, so that its failure is a typed error; every run
    // with the same settings takes it (`protection::Prepared`).
    let protected = match params.target_vertices {
        Some(n) => &target::protection_params(oracle, params, &sizing, n),
        None => params,
    };
    let prepared = match params.features {
        true => match protection::Prepared::new(oracle.surface(), protected, &sizing) {
            Ok(p) => Some(p),
            Err(e) => {
                return Err(ParamError {
                    code: e.code(),
                    message: e.message,
                })
            }
        },
        false => None,
    };
    let prepared = prepared.as_ref();
    let mut out = match params.target_vertices {
        Some(n) => target::remesh_to_target(oracle, params, &sizing, prepared, n, on_progress),
        None => run_once(oracle, params, &sizing, prepared, on_progress),
    };
    if out.report.stop_reason.starts_with("internal error") {
        // A hidden vertex (`refine::protection`): typed, never a panic.
        return Err(ParamError {
            code: "HiddenVertex",
            message: out.report.stop_reason,
        });
    }
    let runs = clock::now() - start - sizing_seconds;
    if out.report.density.target_runs.len() > 1 {
        out.report.timings.other_runs = (runs - out.report.phase_seconds.total).max(0.0);
    }
    out.report.timings.sizing = sizing_seconds;
    out.report.phase_seconds.setup += sizing_seconds;
    out.report.phase_seconds.total = clock::now() - start;
    Ok(out)
}

/// One whole run at `params.size_scale` with the sizing field `sizing` (and the protection
/// `prepared`, taken when it is the run's: [`protection::Prepared`]).
pub fn run_once(
    oracle: &SurfaceOracle,
    params: &Params,
    sizing: &std::sync::Arc<sizing::SizingField>,
    prepared: Option<&protection::Prepared>,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Remeshed {
    finish_run(
        start_run(oracle, params, sizing, prepared, on_progress),
        params,
        sizing,
    )
}

/// A run's refinement state and report before its output is extracted: what a target
/// search continues under tighter settings ([`driver::refine_further`], [`target`]).
pub struct Unfinished<'a> {
    /// The refinement state.
    pub refiner: state::Refiner<'a>,
    /// The report so far (insertions, phase seconds, convergence).
    pub report: Report,
    /// `clock::now()` when the run started.
    pub start: f64,
}

/// The refinement of [`run_once`], without the output.
pub fn start_run<'a>(
    oracle: &'a SurfaceOracle,
    params: &Params,
    sizing: &std::sync::Arc<sizing::SizingField>,
    prepared: Option<&protection::Prepared>,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Unfinished<'a> {
    let start = clock::now();
    let surface = oracle.surface();
    let mut report = Report {
        lambda: params.lambda,
        input_vertices: surface.positions.len(),
        input_triangles: surface.triangles.len(),
        ..Report::default()
    };
    let refiner =
        driver::run_with_sizing(oracle, params, sizing, prepared, on_progress, &mut report);
    Unfinished {
        refiner,
        report,
        start,
    }
}

/// The output of a run ([`start_run`], maybe continued by [`driver::refine_further`]) and its
/// report, measured at the settings `params` it ended with.
pub fn finish_run(
    run: Unfinished,
    params: &Params,
    sizing: &std::sync::Arc<sizing::SizingField>,
) -> Remeshed {
    let Unfinished {
        refiner: mut r,
        mut report,
        start,
    } = run;
    driver::settle_cells(&mut r, params, &mut report);
    let oracle = r.oracle;
    let surface = oracle.surface();
    let out_start = clock::now();
    // The cell caches serve the refinement only: free them before the output phase builds
    // its own arrays, so that the run's peak memory is the refinement's.
    (r.cells, r.meeting, r.candidates, r.queues) =
        (Vec::new(), Vec::new(), Vec::new(), Default::default());
    let ps = &report.phase_seconds;
    report.timings.refinement = ps.manifold + ps.topology + ps.geometry;
    report.timings.initial_sample = (out_start - start - report.timings.refinement).max(0.0);
    let mut timings = std::mem::take(&mut report.timings);
    let (positions, triangles, samples) = output::extract(&r, &mut timings);
    let vertex_triangle: Vec<u32> = samples
        .iter()
        .map(|&q| r.sample_triangle[q as usize])
        .collect();
    report.samples = r.dt.num_vertices();
    report.output_vertices = positions.len();
    report.output_triangles = triangles.len();
    report.insertions = r.insertions.clone();
    report.skipped = r.skipped.clone();
    report.quality = timed(&mut timings.quality, || quality(&positions, &triangles));
    report.features = r
        .protection
        .as_ref()
        .map(|p| protection::feature_report(p, params, &r, &positions, &triangles, &samples));
    report.density = report::DensityReport {
        control: params.control().into(),
        size_scale: params.size_scale,
        size_bound: params.pole_ratio_bound(),
        max_size_ratio: timed(&mut timings.size_ratio, || {
            max_size_ratio(&r, sizing, &positions, &triangles, &samples)
        }),
        max_distance: r.distance_bound,
        max_deviation: timed(&mut timings.deviation, || {
            r.distance_bound.map(|_| deviation::max_deviation(&r))
        }),
        target_vertices: params.target_vertices,
        target_runs: Vec::new(),
        target_continued: Vec::new(),
        target_fallback: false,
    };
    if report.last_phase == Phase::Geometry.name() {
        (
            report.quality.max_pole_ratio,
            report.quality.exempted_by_resolution_floor,
        ) = timed(&mut timings.pole_ratio, || {
            max_pole_ratio(r, params, &positions, &triangles, &samples)
        });
    }
    (report.topology.input, report.topology.output) = timed(&mut timings.topology, || {
        (
            topology(surface.positions.len(), &surface.triangles),
            topology(positions.len(), &triangles),
        )
    });
    let out_topo = &report.topology.output;
    // An open output is measured when G is open too (feature protection keeps its boundary).
    let open_input = !report.topology.input.closed;
    if (out_topo.closed || open_input) && out_topo.manifold && out_topo.oriented {
        report.quality.hausdorff_relative = timed(&mut timings.hausdorff, || {
            distance::hausdorff_relative(oracle, &positions, &triangles, &vertex_triangle)
        });
    }
    report.timings = timings;
    report.topology.preserved = report
        .topology
        .output
        .same_surface_as(&report.topology.input);
    report.phase_seconds.output = clock::now() - out_start;
    report.phase_seconds.total = clock::now() - start;
    Remeshed {
        positions,
        triangles,
        report,
        working_positions: None,
    }
}

/// `max r(t) / H(q)` over output triangles and their vertices `q` (the sizing criterion's
/// figure, at most `12λ·s` when converged).
fn max_size_ratio(
    r: &state::Refiner,
    sizing: &sizing::SizingField,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    samples: &[u32],
) -> f64 {
    let surface = r.oracle.surface();
    let mut worst = 0.0f64;
    for t in triangles {
        let [a, b, c] = t.map(|v| positions[v as usize]);
        let radius = crate::geom::construct::tri_circumradius(a, b, c);
        for &v in t {
            let q = samples[v as usize];
            let h = sizing.at(surface, r.sample_triangle[q as usize], r.position(q));
            worst = worst.max(radius / h);
        }
    }
    worst
}

/// `max r(t) / h_q` over output triangles and their vertices `q`, except the pairs that the
/// resolution floor exempts (`r(t) ≤ resolution_floor · ` G's local edge length at `q`,
/// see [`geometry`]), and the number of triangles exempted at one of their vertices.
///
/// The exact poles cost a star walk and a segment query per Voronoi vertex, so they are computed
/// only where they can still raise the maximum: every pair `(t, q)` first gets the upper bound
/// `r(t) / h⁻_q`, with `h⁻_q ≤ h_q` the lower bound of the geometry test (the nearer of the
/// largest ends of the umbrella's duals on either side: Voronoi vertices of `q`'s cell, see
/// `restricted::duals::DualHit::outer_end`); pairs are visited by decreasing bound and the scan
/// stops at the first bound not above the maximum found so far. Same value as computing every
/// pair exactly.
fn max_pole_ratio(
    mut r: state::Refiner,
    params: &Params,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    samples: &[u32],
) -> (f64, usize) {
    // Per output vertex: the largest ends of the duals of its umbrella on either side, gathered
    // in one pass over the dual table (the umbrella of q is the table's facets through q).
    let mut ends = vec![(0.0f64, 0.0f64); r.dt.num_vertices() + 1];
    // Only facets without a ball: a ball facet's ends are measured from a ball's centre and
    // overstate a weight-0 vertex's poles (see `geometry`).
    for f in r.duals.iter() {
        if f.vertices.iter().any(|&v| r.dt.weight(v) != 0.0) {
            continue;
        }
        for v in f.vertices {
            let e = &mut ends[v as usize];
            *e = (e.0.max(f.outer_end), e.1.max(f.inner_end));
        }
    }
    // Per output vertex: that lower bound of `h_q`, and G's local edge length (the floor).
    let lower: Vec<(f64, f64)> = samples
        .iter()
        .map(|&q| {
            let (outer, inner) = ends[q as usize];
            (outer.min(inner), r.input_edge(q))
        })
        .collect();
    drop(ends);
    let lower = &lower;
    // The pairs `(bound, r(t), v)` that are not exempted, and the exempted triangles' count.
    let pairs = || {
        triangles.iter().flat_map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let radius = crate::geom::construct::tri_circumradius(a, b, c);
            let exempt = t.map(|v| radius <= params.resolution_floor * lower[v as usize].1);
            // A zero lower bound (no dual end known) gives an infinite bound: computed exactly.
            (0..3)
                .filter(move |&k| !exempt[k])
                .map(move |k| (radius / lower[t[k] as usize].0, radius, t[k]))
                .chain(exempt.contains(&true).then_some((f64::NAN, 0.0, u32::MAX)))
        })
    };
    // Two passes instead of sorting every pair (24 bytes per pair, three per triangle): the
    // exact ratio of the pair with the largest bound is a first maximum; only the pairs whose
    // bound is above it can raise it.
    let (mut first, mut exempted) = ((0.0f64, 0.0, u32::MAX), 0);
    for pair in pairs() {
        if pair.2 == u32::MAX {
            exempted += 1;
        } else if pair.0 > first.0 || first.2 == u32::MAX {
            first = pair;
        }
    }
    let mut scratch = PoleScratch::default();
    let mut worst = 0.0f64;
    if first.2 != u32::MAX {
        let h = geometry::pole_distance(&mut r, samples[first.2 as usize], &mut scratch);
        worst = first.1 / h;
    }
    let mut above: Vec<(f64, f64, u32)> =
        pairs().filter(|p| p.2 != u32::MAX && p.0 > worst).collect();
    above.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
    for (bound, radius, v) in above {
        if bound <= worst {
            break;
        }
        let h = geometry::pole_distance(&mut r, samples[v as usize], &mut scratch);
        worst = worst.max(radius / h);
    }
    (worst, exempted)
}
