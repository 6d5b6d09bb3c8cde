//! The driver: MfldRecov, then TopoRecov, then GeomRecov, each a loop that pops the most urgent
//! sample from the queues, runs its test and inserts what the test asks for — bounded by the
//! vertex budget, the size floor and the caller's progress callback.

use super::geometry::{geometry, Criterion};
use super::initial::initial_sample;
use super::params::{Params, Phase};
use super::queues::{Test, GEOMETRY, MANIFOLD, TOPOLOGY};
use super::report::{LeftBadSample, Report};
use super::state::{Outcome, Refiner, Refusal};
use super::topology::{disk, fcycle, vcell, vedge};
use super::Progress;
use crate::clock;
use crate::delaunay::VertexId;
use crate::restricted::poles::PoleScratch;
use crate::surface::SurfaceOracle;

/// How a phase loop ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// All active queues are empty.
    Done,
    /// The vertex budget is exhausted.
    Budget,
    /// The progress callback asked to stop.
    Cancelled,
    /// `Params::max_seconds` has passed.
    TimeLimit,
    /// An internal error (`Refiner::internal_error`): a vertex was hidden.
    Internal,
}

/// Runs the algorithm on `oracle`'s surface; fills `report` (insertions, skips, phase times,
/// stop reason) and returns the final state. Estimates the sizing field of
/// [`super::sizing`] first; [`run_with_sizing`] takes one already made.
pub fn run<'a>(
    oracle: &'a SurfaceOracle,
    params: &Params,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
    report: &mut Report,
) -> Refiner<'a> {
    let sizing = std::sync::Arc::new(super::sizing::SizingField::from_surface(oracle.surface()));
    run_with_sizing(oracle, params, &sizing, None, on_progress, report)
}

/// [`run`] with the sizing field `sizing` of G. With feature protection, a run that leaves
/// ball centres bad is made again with their polylines' balls shrunk, for at most
/// [`super::protection::MAX_SHRINK_ROUNDS`] runs (`refine::protection`, "Shrinking"). The
/// first round takes the protection `prepared` when it is the run's
/// ([`super::protection::Prepared::get`]), else computes it.
pub fn run_with_sizing<'a>(
    oracle: &'a SurfaceOracle,
    params: &Params,
    sizing: &std::sync::Arc<super::sizing::SizingField>,
    prepared: Option<&super::protection::Prepared>,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
    report: &mut Report,
) -> Refiner<'a> {
    let first = prepared.and_then(|p| p.get(oracle.surface(), params));
    let mut r = round(oracle, params, sizing, (&[], first), on_progress, report);
    let mut rounds = 1;
    // The last round stands unless the one before left fewer samples bad.
    while rounds < super::protection::MAX_SHRINK_ROUNDS {
        let Some(levels) = super::protection::shrink_next(&r, params, sizing, report) else {
            break;
        };
        let before = report.clone();
        rounds += 1;
        let next = round(oracle, params, sizing, (&levels, None), on_progress, report);
        // A round stopped otherwise (cancelled, a bound) does not replace a whole run.
        let whole = report.converged || report.stop_reason == super::protection::LEFT_BAD;
        if !whole || next.skipped.left_bad >= r.skipped.left_bad {
            *report = before;
            break;
        }
        r = next;
    }
    if let Some(p) = &mut r.protection {
        p.rounds = rounds;
    }
    r
}

/// One run of [`run_with_sizing`] with the shrink levels `shrink` of
/// [`super::protection::protect_surface_shrunk`] (the tests make shrunk runs with it; without
/// features the levels are not read).
pub fn run_round<'a>(
    oracle: &'a SurfaceOracle,
    params: &Params,
    sizing: &std::sync::Arc<super::sizing::SizingField>,
    shrink: &[u8],
    on_progress: &mut dyn FnMut(&Progress) -> bool,
    report: &mut Report,
) -> Refiner<'a> {
    round(oracle, params, sizing, (shrink, None), on_progress, report)
}

/// [`run_round`] with, beside the shrink levels, the protection when it is already computed
/// for them.
fn round<'a>(
    oracle: &'a SurfaceOracle,
    params: &Params,
    sizing: &std::sync::Arc<super::sizing::SizingField>,
    (shrink, ready): (&[u8], Option<&super::protection::RunProtection>),
    on_progress: &mut dyn FnMut(&Progress) -> bool,
    report: &mut Report,
) -> Refiner<'a> {
    let diag = oracle.surface().bbox.diagonal();
    let mut r = Refiner::new(oracle, params.size_floor * diag);
    r.sizing = Some(sizing.clone());
    r.distance_bound = params.distance_bound(diag);
    let surface = oracle.surface();
    if params.features {
        // The balls and the initial sample go in first, the dual table after them, once
        // (`Refiner::defer_duals`).
        r.defer_duals();
        protect(&mut r, params, sizing, shrink, ready);
    }
    let (centres, weights): (Vec<_>, Vec<_>) = r
        .ball_vertices
        .iter()
        .map(|&v| (r.dt.position(v), r.dt.weight(v)))
        .unzip();
    for v in initial_sample(surface) {
        let p = surface.positions[v as usize];
        if super::protection::inside_some_ball(p, &centres, &weights) {
            continue;
        }
        if r.insert(
            surface.positions[v as usize],
            oracle.vertex_triangle[v as usize],
            None,
        )
        .is_ok()
        {
            r.insertions.initial += 1;
        }
    }
    r.compute_duals();
    let deadline = params.max_seconds.map(|t| clock::now() + t);
    let mut end = End::Done;
    let mut last = Phase::Manifold;
    let mut inserted = 0usize;
    for (phase, order) in [
        (Phase::Manifold, MANIFOLD),
        (Phase::Topology, TOPOLOGY),
        (Phase::Geometry, GEOMETRY),
    ] {
        if phase > params.stop_after {
            break;
        }
        last = phase;
        let start = clock::now();
        let bounds = Bounds {
            on_progress: &mut *on_progress,
            deadline,
        };
        end = phase_loop(&mut r, params, phase, order, bounds, &mut inserted);
        let secs = clock::now() - start;
        match phase {
            Phase::Manifold => report.phase_seconds.manifold = secs,
            Phase::Topology => report.phase_seconds.topology = secs,
            Phase::Geometry => report.phase_seconds.geometry = secs,
        }
        if end != End::Done {
            evaluate_queued(&mut r, params, order);
            break;
        }
    }
    conclude(&mut r, end, last, report);
    r
}

/// Continues the converged state `r` under `params`, which may only be tighter than the
/// settings it converged at: a smaller distance bound or size scale, nothing else changed
/// (a target search, `refine::target`). Those settings change the geometry test alone, so
/// the converged state still passes every other test: the samples the tighter settings can
/// fail are queued for the geometry test again and GeomRecov runs until all its queues are
/// empty, as in [`run_with_sizing`] (every insertion queues the changed cells for every test).
/// With the same size scale (`same_scale`) only the distance bound fell, and a sample can
/// fail only where an upper bound of its deviations found by its last passing test
/// (`Refiner::deviation_upper`, kept until its cell changes) is above the new bound; otherwise
/// every sample is queued. The final state therefore passes every test at `params`; `report`
/// is updated like a whole run's.
pub fn refine_further(
    r: &mut Refiner,
    params: &Params,
    same_scale: bool,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
    report: &mut Report,
) {
    r.distance_bound = params.distance_bound(r.oracle.surface().bbox.diagonal());
    let bound = r.distance_bound.unwrap_or(f64::INFINITY);
    for v in 1..r.sample_triangle.len() {
        let [facets, far] = r.deviation_upper[v];
        // NaN (no passing test under a distance bound since the cell changed) compares false.
        let passes = same_scale && facets <= bound && far <= bound;
        if r.sample_triangle[v] != u32::MAX && !passes {
            r.queues.push(Test::Geometry, v as VertexId);
        }
    }
    let start = clock::now();
    let bounds = Bounds {
        on_progress: &mut *on_progress,
        deadline: params.max_seconds.map(|t| start + t),
    };
    let mut inserted = 0usize;
    let end = phase_loop(r, params, Phase::Geometry, GEOMETRY, bounds, &mut inserted);
    report.phase_seconds.geometry += clock::now() - start;
    if end != End::Done {
        evaluate_queued(r, params, GEOMETRY);
    }
    conclude(r, end, Phase::Geometry, report);
}

/// The end of a run: the tests not run, the samples left bad, convergence and the stop reason.
fn conclude(r: &mut Refiner, end: End, last: Phase, report: &mut Report) {
    report.last_phase = last.name().into();
    let run = match last {
        Phase::Manifold => 2,
        Phase::Topology => 4,
        Phase::Geometry => 5,
    };
    r.skipped.tests_not_run = Test::ALL[run..].iter().map(|t| t.name().into()).collect();
    summarize_left_bad(r);
    let skipped = r.skipped.left_bad;
    (report.converged, report.stop_reason) = match end {
        End::Budget => (false, "max vertices reached".into()),
        End::Cancelled => (false, "cancelled".into()),
        End::TimeLimit => (false, "time limit".into()),
        End::Internal => (
            false,
            r.internal_error
                .clone()
                .unwrap_or_else(|| "internal error".into()),
        ),
        End::Done if skipped > 0 => (false, "bad elements left (see skipped)".into()),
        End::Done if last < Phase::Geometry => (true, format!("stopped after {}", last.name())),
        End::Done => (true, "converged".into()),
    };
}

/// Feature protection, on a converged state about to be delivered: the cells last clipped
/// among a `meeting` list (not a flood's: that clip is the BVH's) are clipped among the
/// candidates beyond it, from one flood of G (when a quarter of the cells are to be checked)
/// through the power diagram (`refine::rvd`: supersets of the triangles meeting each cell, as
/// the BVH's), and where that finds other triangles FCycle and VCell run again there
/// (`Refiner::recheck_listed_cells`), with the refinement they ask for, until no cell differs.
/// So the per-patch tests the state passed are those of the clips `refine::verify` rebuilds.
/// Once per delivered state (each step of a target search paying a whole BVH clip per sample
/// cost +19–34 % on creased models at 20k; a BVH search beyond each list, 5–15 %; the flood,
/// 4.6–6.9 % less than that on fandisk and a CSG block).
pub fn settle_cells(r: &mut Refiner, params: &Params, report: &mut Report) {
    let (last, order) = match report.last_phase.as_str() {
        x if x == Phase::Topology.name() => (Phase::Topology, TOPOLOGY),
        x if x == Phase::Geometry.name() => (Phase::Geometry, GEOMETRY),
        _ => return,
    };
    if !r.dt.is_regular() || !report.converged {
        return;
    }
    let start = clock::now();
    while r.recheck_listed_cells() > 0 {
        let mut quiet = |_: &Progress| true;
        let bounds = Bounds {
            on_progress: &mut quiet,
            deadline: None,
        };
        let mut inserted = 0usize;
        let end = phase_loop(r, params, last, order, bounds, &mut inserted);
        if end != End::Done {
            evaluate_queued(r, params, order);
        }
        conclude(r, end, last, report);
        if end != End::Done {
            break;
        }
    }
    report.phase_seconds.geometry += clock::now() - start;
}

/// What can end a phase loop early besides the vertex budget.
struct Bounds<'a> {
    on_progress: &'a mut dyn FnMut(&Progress) -> bool,
    /// `clock::now()` at which `Params::max_seconds` runs out.
    deadline: Option<f64>,
}

/// Runs the tests in `order` until their queues are empty. A popped sample's umbrella tests
/// (VEdge, Disk, geometry) share one umbrella: after the popped test passes, the sample's
/// later umbrella tests in `order` that it is queued for run on the same umbrella (see
/// `queues`).
fn phase_loop(
    r: &mut Refiner,
    params: &Params,
    phase: Phase,
    order: &[Test],
    bounds: Bounds,
    inserted: &mut usize,
) -> End {
    let Bounds {
        on_progress,
        deadline,
    } = bounds;
    let past_deadline = || deadline.is_some_and(|d| clock::now() >= d);
    let mut facets = Vec::new();
    let mut link = Vec::new();
    let mut poles = PoleScratch::default();
    if !on_progress(&progress(r, phase, *inserted)) {
        return End::Cancelled;
    }
    let mut steps = 0usize;
    let mut batch = Vec::new();
    while let Some((first, q)) = r.queues.pop(order) {
        steps += 1;
        if steps % 32 == 0 && past_deadline() {
            r.queues.push_all(q);
            return End::TimeLimit;
        }
        let mut test = first;
        let (outcome, criterion) = if first.reads_umbrella() {
            r.umbrella(q, &mut facets);
            let mut later = order
                .iter()
                .skip_while(|&&t| t != first)
                .skip(1)
                .filter(|t| t.reads_umbrella());
            loop {
                let result = match test {
                    Test::VEdge => (vedge(r, q, &facets), None),
                    Test::Disk => (disk(r, q, &facets, &mut link), None),
                    _ => geometry(r, params, q, &facets, &mut poles),
                };
                if result.0 != Outcome::Pass {
                    break result;
                }
                match later.find(|&&t| r.queues.remove(t, q)) {
                    Some(&t) => test = t,
                    None => break result,
                }
            }
        } else {
            if r.cells[q as usize].is_none() && r.wants_cell_lists() {
                // The final batch of clips: the candidates of every cell from one pass over G.
                r.fill_cell_lists();
            }
            if super::state::PARALLEL && r.cells[q as usize].is_none() {
                prefetch_batch(r, q, test, &mut batch);
            }
            match test {
                Test::FCycle => (fcycle(r, q), None),
                _ => (vcell(r, q), None),
            }
        };
        let (point, triangle, size) = match outcome {
            Outcome::Pass => continue,
            Outcome::NoPoint => {
                r.skipped.no_point += 1;
                note_skip(r, q, test);
                continue;
            }
            Outcome::Insert {
                point,
                triangle,
                size,
            } => (point, triangle, size),
        };
        if r.dt.num_vertices() >= params.max_vertices {
            // Put the sample back so the state still says what was left to do.
            r.queues.push_all(q);
            return End::Budget;
        }
        let result = if size < r.floor {
            Err(Refusal::BelowFloor)
        } else if inside_ball(r, q, point) {
            // At a ball centre the test's point may lie in the ball: refine the umbrella's
            // facets instead, whose weight-0 corners keep their dual points outside every
            // ball (`refine::protection`).
            match outside_point(r, q, &mut facets) {
                Some((p, t, s)) if s >= r.floor => r.insert(p, t, Some(q)),
                _ => Err(Refusal::InsideBall),
            }
        } else {
            r.insert(point, triangle, Some(q))
        };
        match result {
            Ok(_) => {
                count(r, test, criterion);
                *inserted += 1;
                if *inserted % 64 == 0 && !on_progress(&progress(r, phase, *inserted)) {
                    return End::Cancelled;
                }
            }
            Err(Refusal::BelowFloor) => {
                r.skipped.below_size_floor += 1;
                note_skip(r, q, test);
            }
            Err(Refusal::TooClose) => {
                r.skipped.too_close += 1;
                note_skip(r, q, test);
            }
            Err(Refusal::InsideBall) => {
                // The key fact of `refine::protection`: a point of the power cell of a
                // weight-0 sample has positive power to every ball. Only the distance test's
                // input vertices (GeomRecov) come from elsewhere.
                debug_assert!(
                    r.dt.weight(q) != 0.0 || test == Test::Geometry,
                    "{test:?} at weight-0 sample {q} asked for a point in a ball"
                );
                r.skipped.inside_ball += 1;
                // An input vertex far from T that lies in a protecting ball (the distance
                // test's, on a curved crease) is the balls' resolution: the distance bound
                // does not apply inside them, as it does not to facets at a ball
                // (`refine::geometry`). Anything else is left bad.
                if criterion != Some(Criterion::MaxDistance) {
                    note_skip(r, q, test);
                }
            }
            Err(Refusal::Hidden) => return End::Internal,
        }
    }
    End::Done
}

/// Feature protection (`refine::protection`): the balls of G's features inserted as weighted
/// points, before anything else. A protection that fails here was refused by
/// [`super::remesh_surface`] already (it computes the same one first); a run started
/// otherwise goes on unprotected.
fn protect(
    r: &mut Refiner,
    params: &Params,
    sizing: &super::sizing::SizingField,
    shrink: &[u8],
    ready: Option<&super::protection::RunProtection>,
) {
    let surface = r.oracle.surface();
    let p = match ready {
        Some(p) => p.clone(),
        None => match super::protection::protect_surface_shrunk(surface, params, sizing, shrink) {
            Ok(p) => p,
            Err(_) => return,
        },
    };
    // In BRIO order: the centres lie on curves, and inserted along them each one met the
    // long, flat tetrahedra of the ones before (a gear's 4 k balls: 430 k instructions each).
    // The regular triangulation does not depend on the order; the ids do, and nothing reads
    // them but through `ball_of`.
    let centres: Vec<_> = p.protection.balls.iter().map(|b| b.centre).collect();
    for k in crate::delaunay::spatial_order(&centres) {
        let b = &p.protection.balls[k];
        match r.insert_ball(b.centre, b.radius * b.radius, p.ball_triangle[k]) {
            Ok(v) => {
                r.ball_vertices.push(v);
                if r.ball_of.len() <= v as usize {
                    r.ball_of.resize(v as usize + 1, u32::MAX);
                }
                r.ball_of[v as usize] = k as u32;
            }
            Err(_) if r.internal_error.is_some() => break,
            Err(_) => {}
        }
    }
    if !r.ball_vertices.is_empty() {
        // FCycle and VCell per patch (`refine::topology`).
        let table = super::topology::patch_table(r.oracle.surface(), &p);
        r.set_patch_table(std::sync::Arc::new(table));
    }
    r.protection = Some(p);
}

/// At a ball centre `q` whose test asked for a point inside its ball:
/// [`super::topology::outside_point`] of its umbrella.
fn outside_point(
    r: &mut Refiner,
    q: VertexId,
    facets: &mut Vec<crate::restricted::DualHit>,
) -> Option<(crate::geom::DVec3, u32, f64)> {
    r.umbrella(q, facets);
    super::topology::outside_point(r, facets)
}

/// True when `point`, asked for at sample `q`, lies in `q`'s closed protecting ball: its
/// power to `q` is its least power to any sample (it lies in `q`'s power cell, see
/// `refine::protection`), so it is outside every ball exactly when that power is positive.
/// Decided by the exact power comparison with the weight-0 point at `point` itself.
fn inside_ball(r: &Refiner, q: VertexId, point: crate::geom::DVec3) -> bool {
    if r.dt.weight(q) == 0.0 {
        // Power `|x − q|² > 0` to the nearest sample in power: outside every ball.
        return false;
    }
    use crate::geom::power::{power_compare, WeightedPoint};
    use crate::geom::predicates::Sign;
    // Sign of π_q(x) − π_x(x) = π_q(x): not positive means inside (or on) the ball.
    power_compare(
        r.dt.weighted_point(q),
        WeightedPoint::unweighted(point),
        point,
    ) != Sign::Positive
}

/// Most cells clipped in one parallel batch, and the fewest worth a batch.
const BATCH: usize = 4096;
const MIN_BATCH: usize = 32;

/// Before a cell test pops a sample whose clip is stale: clips it and the next samples queued
/// for the same test with stale clips on the thread pool (`Refiner::prefetch_cells`). In
/// GeomRecov the cell tests run last, so this is the final batch of about one clip per sample.
fn prefetch_batch(r: &mut Refiner, q: VertexId, test: Test, batch: &mut Vec<VertexId>) {
    batch.clear();
    batch.push(q);
    r.queues.queued(test, 4 * BATCH, batch);
    batch.retain(|&v| r.cells[v as usize].is_none());
    batch.sort_unstable();
    batch.dedup();
    batch.truncate(BATCH);
    if batch.len() >= MIN_BATCH {
        r.prefetch_cells(batch);
    }
}

fn progress(r: &Refiner, phase: Phase, inserted: usize) -> Progress {
    Progress {
        phase,
        vertices: r.dt.num_vertices(),
        inserted,
    }
}

fn count(r: &mut Refiner, test: Test, criterion: Option<Criterion>) {
    let ins = &mut r.insertions;
    match test {
        Test::VEdge => ins.vedge += 1,
        Test::Disk => ins.disk += 1,
        Test::FCycle => ins.fcycle += 1,
        Test::VCell => ins.vcell += 1,
        Test::Geometry => {
            if let Some(c) = criterion {
                c.count(ins)
            }
        }
    }
}

fn note_skip(r: &mut Refiner, q: crate::delaunay::VertexId, test: Test) {
    r.left_bad[q as usize] |= 1 << test as u8;
}

/// After a bound stopped a phase: runs the tests still queued (without inserting), so that the
/// report names every sample where a test fails, not only those met before the stop.
fn evaluate_queued(r: &mut Refiner, params: &Params, order: &[Test]) {
    let mut facets = Vec::new();
    let mut link = Vec::new();
    let mut poles = PoleScratch::default();
    while let Some((test, q)) = r.queues.pop(order) {
        if test.reads_umbrella() {
            r.umbrella(q, &mut facets);
        }
        let outcome = match test {
            Test::VEdge => vedge(r, q, &facets),
            Test::Disk => disk(r, q, &facets, &mut link),
            Test::FCycle => fcycle(r, q),
            Test::VCell => vcell(r, q),
            Test::Geometry => geometry(r, params, q, &facets, &mut poles).0,
        };
        if outcome != Outcome::Pass {
            note_skip(r, q, test);
        }
    }
}

fn summarize_left_bad(r: &mut Refiner) {
    (r.skipped.left_bad, r.skipped.example) = (0, None);
    r.skipped.left_bad_samples.clear();
    let mut by: Vec<(String, usize)> = Vec::new();
    for (v, &bits) in r.left_bad.iter().enumerate() {
        if bits == 0 {
            continue;
        }
        r.skipped.left_bad += 1;
        let position = r.dt.position(v as u32).to_array();
        if r.skipped.example.is_none() {
            r.skipped.example = Some(position);
        }
        for t in Test::ALL {
            if bits & (1 << t as u8) == 0 {
                continue;
            }
            r.skipped.left_bad_samples.push(LeftBadSample {
                test: t.name().into(),
                position,
            });
            match by.iter_mut().find(|(n, _)| n == t.name()) {
                Some((_, k)) => *k += 1,
                None => by.push((t.name().into(), 1)),
            }
        }
    }
    r.skipped.left_bad_by_test = by;
}
