//! Invariant checks of a result, independent of the incremental bookkeeping that produced it —
//! the remesher's `sanity_check()`, called by the tests on every output, converged or not.
//!
//! **Every run** — the report tells the truth about its output:
//! - its counts, output topology (per component too), `preserved` flag and shape figures
//!   (angles, radius-edge ratio, share below 30°) are those of the output;
//! - a run that did not converge names samples where a test fails or the bound that stopped it;
//!   a converged one names none;
//! - a topology that is not preserved comes with a failing or unrun topology test;
//! - every output vertex lies on G (within `1e-9` of the diagonal), in every phase;
//! - when every sample is a vertex of T, T is the restricted Delaunay triangulation of its
//!   vertices recomputed from scratch (a fresh tetrahedralization, every facet's dual
//!   intersected with G; the duals are canonical, so the two agree exactly, except at a
//!   facet whose dual meets G only within rounding of a Voronoi vertex, which the run may
//!   round out: see `compare_with_scratch`).
//!
//! **A run with features on** (`report.features` set) — the report's feature figures are the
//! output's, and a converged output keeps G's features (`features::check_output`: every corner
//! an output vertex, every polyline a chain of output edges on it, each output triangle on one
//! patch, each patch's topology; [`verify_features`]); an unconverged one carries no such
//! guarantee. G's features include the user feature edges of the params
//! (`Params::feature_edges`): the report's `features.userEdges` must be their count, so an
//! output verified without the edges it was made with (or with others) is refused, saying so.
//! A run without features skips this,
//! so the default path checks what it did before.
//!
//! **A protected run** (`Params::features`, `refine::protection`) — its protecting balls are
//! recomputed from G, the params and the report's shrink levels alone
//! (`protection::protect_surface_shrunk` with G's sizing field at the reported
//! `density.sizeScale` and `features.shrinkLevels`, deterministic; the levels must name
//! increasing polylines of the protected graph with levels in `1..=MAX_SHRINK_LEVEL`, and the
//! report's `features.unprotectedEdges` must be the recomputed count of sharp edges left out
//! below the floor, whose graph is then the one the output must keep): every ball centre must be an output
//! vertex (positions compared exactly), which gets the ball's weight `r²`, the others 0, and
//! the report's `features.protectingBalls` must be the protection's count. The rebuild from
//! scratch is then the *regular* triangulation of these weighted vertices
//! (`Delaunay::from_weighted_points`; none may be hidden) and its restricted facets those whose
//! power-diagram edge meets G (the same `DualTable` code, which reads the weights from the
//! triangulation): T must be exactly that. When converged, the duals meet G once, T is a closed
//! oriented manifold with G's topology, and GeomRecov's bounds hold as `refine::geometry`
//! states them for the balls, no more (see `check_geometry`): a triangle with a ball centre for
//! a corner is sized by its surface power ball (at most `maxRadius` and `12λ·s·H` at each
//! corner), exempt from the radius-edge ratio and the pole ratio, and held to the distance
//! bound only while its power ball is larger than its balls (`refine::deviation`, "Protected
//! features": the smaller ones are the balls' resolution, bounded by sizing the balls, which
//! is not a guarantee of the refinement and not checked here); the
//! others keep every bound, the radius-edge ratio as `features.maxRadiusEdgeAway` (recomputed),
//! the size `12λ·s·H` and the distance bound checked per triangle from scratch (the report's
//! `maxSizeRatio`, `maxPoleRatio` and `maxDeviation` measure the exempt triangles too, so
//! they are not bounds there). With balls, a converged run (TopoRecov on) must also have the
//! per-patch topological ball property that `refine::topology` refines for, checked on the
//! rebuilt regular triangulation (`refine::patch_check`: every power cell meets every patch
//! in a 2-ball and every polyline in at most one piece, no power facet meets a patch in a
//! cycle).
//!
//! **The distance bound** (`Params::max_distance`, `max_distance_relative`, or a target
//! search's) — in the units of G as verified: the working frame, into which
//! `api::verify_remeshed` maps the report's user lengths. The report's `density.maxDistance`
//! must be the parameters' bound of G's diagonal (a target search's: at most that), and, when
//! every sample is an output vertex, `density.maxDeviation` the largest deviation of an
//! output triangle whose dual meets G once, recomputed from the rebuilt duals as the run
//! measures it (`refine::deviation`: from the weighted circumcentre at a facet with a ball
//! corner; such facets count, so with balls it may exceed the bound, see above), converged
//! or not. With balls, likewise `features.brokenFans` (the ball centres whose facets are not
//! fans per patch, `protection::fans_ok`'s condition recomputed on the rebuilt table), which
//! must be 0 when converged (Disk refines for it at ball centres).
//!
//! **A converged run** — the guarantees of the paper: every dual meets G exactly once and
//! transversally; T is a consistently oriented 2-manifold, closed when G is (an open G, accepted
//! with feature protection, keeps its boundary loops), with G's topology (per
//! component) once TopoRecov ran; and after GeomRecov every triangle has radius-edge ratio at
//! most `1 + 8λ`, circumradius at most `maxRadius`, and `r(t) ≤ 12λ h_q` at each vertex `q`
//! with `h_q` from poles recomputed from scratch — except where the resolution floor exempts
//! the triangle (`r(t) ≤ resolution_floor ·` G's local edge length at a triangle of G at `q`,
//! `refine::sizing::resolution_scale`).

use super::deviation::{
    deviation, deviation_power, deviation_power_within, deviation_within, hint,
};
use super::protection::{protect_surface_shrunk, RunProtection, MAX_SHRINK_LEVEL};
use super::queues::Test;
use super::sizing::SizingField;
use super::{Params, Phase, Remeshed};
use crate::delaunay::{Delaunay, VertexId};
use crate::features::output::check_and_measure;
use crate::features::output::triangle_distance;
use crate::features::{FeatureOptions, Features, Ground};
use crate::geom::construct::tri_circumradius;
use crate::geom::power::WeightedPoint;
use crate::geom::{Aabb, DVec3};
use crate::quality::{quality, topology};
use crate::restricted::poles::{poles, PoleScratch};
use crate::restricted::DualTable;
use crate::surface::{Surface, SurfaceOracle};
use std::collections::HashMap;

/// The restricted triangles of the Delaunay tetrahedralization of `points` (indices into
/// `points`), each with the number of crossings and whether its dual touches G, computed from
/// scratch.
pub fn restricted_from_scratch(
    oracle: &SurfaceOracle,
    points: &[DVec3],
) -> Result<Vec<([u32; 3], u8, bool)>, String> {
    Ok(Scratch::build(oracle, points, None)?.restricted)
}

/// The tetrahedralization of the output vertices and its restricted triangles, built from
/// scratch.
struct Scratch {
    dt: Delaunay,
    /// Vertex id of each point.
    ids: Vec<VertexId>,
    /// Restricted triangles by point index, sorted, with crossings and touch.
    restricted: Vec<([u32; 3], u8, bool)>,
    /// Per entry of `restricted`, the point where its dual meets G (the first crossing).
    dual_points: Vec<DVec3>,
    /// Per entry of `restricted`, the triangle of G holding that point.
    dual_hosts: Vec<u32>,
    /// The restricted facets by vertex id, with the triangle of G their dual meets (for
    /// `patch_check`).
    dual_triangles: Vec<([VertexId; 3], u32)>,
}

impl Scratch {
    /// The Delaunay tetrahedralization of `points`, or with `weights` (one per point) their
    /// regular triangulation, and its restricted triangles by the (power) duals.
    fn build(
        oracle: &SurfaceOracle,
        points: &[DVec3],
        weights: Option<&[f64]>,
    ) -> Result<Scratch, String> {
        let (dt, ids) = match weights {
            None => Delaunay::from_points(points),
            Some(w) => {
                let weighted: Vec<WeightedPoint> = points
                    .iter()
                    .zip(w)
                    .map(|(&p, &w)| WeightedPoint::new(p, w))
                    .collect();
                Delaunay::from_weighted_points(&weighted)
            }
        };
        let mut index = vec![u32::MAX; dt.num_vertices() + 1];
        let mut vertex = Vec::with_capacity(points.len());
        for (i, id) in ids.iter().enumerate() {
            let id = *id.as_ref().map_err(|e| format!("output vertex {i}: {e}"))?;
            if dt.is_hidden(id) {
                return Err(format!(
                    "output vertex {i} at {} is hidden in the regular triangulation of the \
                     output's weighted vertices",
                    points[i]
                ));
            }
            index[id as usize] = i as u32;
            vertex.push(id);
        }
        let tets: Vec<_> = dt.tets().collect();
        let mut table = DualTable::new();
        table.add_created(&dt, oracle, &tets);
        let dual_triangles = table.iter().map(|f| (f.vertices, f.triangle)).collect();
        let mut restricted: Vec<_> = table
            .iter()
            .map(|f| {
                let mut t = f.vertices.map(|v| index[v as usize]);
                t.sort_unstable();
                ((t, f.crossings, f.touch), (f.point, f.triangle))
            })
            .collect();
        restricted.sort_unstable_by_key(|a| a.0);
        let (restricted, duals): (_, Vec<_>) = restricted.into_iter().unzip();
        let (dual_points, dual_hosts) = duals.into_iter().unzip();
        Ok(Scratch {
            dt,
            ids: vertex,
            restricted,
            dual_points,
            dual_hosts,
            dual_triangles,
        })
    }

    /// The weight of output vertex `v` in the rebuilt triangulation.
    fn weight(&self, v: usize) -> f64 {
        self.dt.weight(self.ids[v])
    }

    /// Whether the dual of entry `k` of `restricted` meets G once, at a point within `tol` of
    /// one of the dual's ends: a point whose power distance to some fourth of `points` is within
    /// `tol` of its distance to the facet's corners (brute force; for the few facets
    /// `compare_with_scratch` must explain).
    fn meets_only_at_an_end(&self, points: &[DVec3], k: usize, tol: f64) -> bool {
        let (corners, crossings, touch) = self.restricted[k];
        if crossings + touch as u8 != 1 {
            return false;
        }
        let x = self.dual_points[k];
        let power = |v: usize| ((x - points[v]).length_squared() - self.weight(v)).max(0.0);
        let radius = power(corners[0] as usize).sqrt();
        (0..points.len())
            .filter(|v| !corners.contains(&(*v as u32)))
            .any(|v| (power(v).sqrt() - radius).abs() <= tol)
    }

    /// The entry of `restricted` of output triangle `t`.
    fn entry(&self, t: &[u32; 3]) -> Result<usize, String> {
        let mut key = *t;
        key.sort_unstable();
        self.restricted
            .binary_search_by(|x| x.0.cmp(&key))
            .map_err(|_| format!("output triangle {t:?} is not restricted"))
    }
}

/// The weights of a protected run's output vertices (`refine::protection`): the protection
/// recomputed from G and `params` at the run's protection settings (the reported size scale,
/// or a target search's `target::protection_params`) exactly as the run computed it
/// (`protect_surface` with the sizing field of G, deterministic), each ball's weight `r²` on
/// the output vertex at its centre (positions compared exactly), 0 on the others, with the
/// ball of each output vertex (`u32::MAX` for none). `Err` when a ball centre is no output
/// vertex or the report's ball count is not the protection's.
#[allow(clippy::type_complexity)]
fn protection_weights(
    oracle: &SurfaceOracle,
    params: &Params,
    out: &Remeshed,
) -> Result<(Vec<f64>, Vec<u32>, RunProtection), String> {
    let s = oracle.surface();
    let sizing = SizingField::from_surface(s);
    // The settings the run protected G with: a target search computes its balls once, at
    // the settings of its distance steps (`target::protection_params`), whatever size scale
    // it ends at.
    let run_params = match params.target_vertices {
        Some(n) => super::target::protection_params(oracle, params, &sizing, n),
        None => Params {
            size_scale: out.report.density.size_scale,
            ..params.clone()
        },
    };
    let shrink = shrink_levels(out)?;
    let p = protect_surface_shrunk(s, &run_params, &sizing, &shrink)
        .map_err(|e| format!("the protection of G fails: {}", e.message))?;
    let feature_report = out.report.features.as_ref();
    if shrink.len() > p.features.polylines.len() {
        return Err(format!(
            "the report shrinks polyline {}, G's protected feature graph has {}",
            shrink.len() - 1,
            p.features.polylines.len()
        ));
    }
    let unprotected = feature_report.map(|f| f.unprotected_edges);
    if unprotected != Some(p.unprotected_edges) {
        return Err(format!(
            "the report leaves {unprotected:?} sharp edges unprotected, G's protection {}",
            p.unprotected_edges
        ));
    }
    let key = |x: DVec3| [x.x, x.y, x.z].map(f64::to_bits);
    let at: HashMap<[u64; 3], usize> = out
        .positions
        .iter()
        .enumerate()
        .map(|(i, &x)| (key(x), i))
        .collect();
    let mut weights = vec![0.0; out.positions.len()];
    let mut ball_at = vec![u32::MAX; out.positions.len()];
    for (k, b) in p.protection.balls.iter().enumerate() {
        let Some(&v) = at.get(&key(b.centre)) else {
            return Err(format!(
                "the centre {} of protecting ball {k} (radius {}) is no output vertex",
                b.centre, b.radius
            ));
        };
        weights[v] = b.radius * b.radius;
        ball_at[v] = k as u32;
    }
    let reported = out.report.features.as_ref().map(|f| f.protecting_balls);
    if reported != Some(p.protection.balls.len()) {
        return Err(format!(
            "the report counts {reported:?} protecting balls, G's protection has {}",
            p.protection.balls.len()
        ));
    }
    Ok((weights, ball_at, p))
}

/// The shrink levels of a protected run's report (`features.shrinkLevels`) as one level per
/// polyline; `Err` unless the polylines are increasing and the levels in
/// `1..=MAX_SHRINK_LEVEL`.
fn shrink_levels(out: &Remeshed) -> Result<Vec<u8>, String> {
    let pairs = out
        .report
        .features
        .as_ref()
        .map_or(&[][..], |f| &f.shrink_levels[..]);
    let mut levels = Vec::new();
    for &[p, level] in pairs {
        if p < levels.len() || !(1..=MAX_SHRINK_LEVEL as usize).contains(&level) {
            return Err(format!(
                "the report's shrink levels {pairs:?} are not increasing polylines with levels \
                 in 1..={MAX_SHRINK_LEVEL}"
            ));
        }
        levels.resize(p + 1, 0);
        levels[p] = level as u8;
    }
    Ok(levels)
}

/// A stop reason that names the bound that ended the run (or the rounding of its delivery).
fn is_bound(stop_reason: &str) -> bool {
    matches!(
        stop_reason,
        "max vertices reached" | "cancelled" | "time limit"
    ) || stop_reason == super::report::ROUNDED_OUTPUT
}

/// Checks a run (see the module docs); `Err` says the first check that fails.
pub fn verify(oracle: &SurfaceOracle, params: &Params, out: &Remeshed) -> Result<(), String> {
    check_report(oracle, params, out)?;
    check_on_g(oracle, out)?;
    // G's features at the reported angle, with the user edges of `params`: a run given user
    // edges is verified with the same edges, or told it is not.
    let features = match &out.report.features {
        Some(reported) => {
            let s = oracle.surface();
            let options = FeatureOptions {
                angle: reported.figures.feature_angle,
            };
            let features = crate::features::detect(
                &s.positions,
                &s.triangles,
                &params.feature_edges,
                &options,
            )
            .map_err(|e| format!("features on G: {e}"))?;
            let given = features.count(crate::features::kind::USER);
            if given != reported.figures.user_edges {
                return Err(format!(
                    "the run protected {} user feature edges, these parameters give {given}: \
                     verify with the feature edges the run was given",
                    reported.figures.user_edges
                ));
            }
            Some(features)
        }
        None => None,
    };
    // With features, the output's weighted vertices: the protecting balls recomputed from G.
    let (weights, ball_at, protected) = match params.features {
        true => {
            let (w, b, p) = protection_weights(oracle, params, out)?;
            (Some(w), b, Some(p))
        }
        false => (None, Vec::new(), None),
    };
    if let Some(features) = features {
        // A protected run keeps the graph its protection recomputed from G (without the sharp
        // polylines below the floor, `refine::protection`); otherwise G's at the angle.
        let features = protected.as_ref().map_or(&features, |p| &p.features);
        check_features(oracle.surface(), features, out, out.report.converged)?;
    }
    let report = &out.report;
    let scratch = if report.samples == out.positions.len() && !out.positions.is_empty() {
        let s = Scratch::build(oracle, &out.positions, weights.as_deref())?;
        compare_with_scratch(out, &s, oracle.surface().bbox.diagonal())?;
        Some(s)
    } else {
        None
    };
    // The report's figures that need the restricted triangulation: the largest deviation
    // (a distance bound) and the broken fans (balls), converged or not.
    let density = &report.density;
    let deviations = match (&scratch, density.max_deviation, density.max_distance) {
        (Some(s), Some(claimed), Some(bound)) => {
            let (devs, measured) = deviations(oracle, out, s, bound);
            if !(claimed == measured || (claimed - measured).abs() <= 1e-12 * measured) {
                return Err(format!(
                    "the report's largest deviation {claimed} is not the output's {measured}"
                ));
            }
            Some(devs)
        }
        _ => None,
    };
    if let (Some(s), Some(p)) = (&scratch, &protected) {
        let broken = broken_fans(p, s, &ball_at);
        let reported = report.features.as_ref().map(|f| f.broken_fans);
        if reported != Some(broken) {
            return Err(format!(
                "the report counts {reported:?} broken fans at the ball centres, the output \
                 has {broken}"
            ));
        }
        if report.converged && broken > 0 {
            return Err(format!(
                "converged, but the facets at {broken} ball centres are not fans per patch"
            ));
        }
    }
    if !report.converged {
        return Ok(());
    }
    let Some(scratch) = scratch else {
        return Err(format!(
            "converged, but only {} of {} samples are output vertices",
            out.positions.len(),
            report.samples
        ));
    };
    if let Some(bad) = scratch.restricted.iter().find(|x| x.1 != 1 || x.2) {
        return Err(format!(
            "the dual of output triangle {:?} meets G {} times (touch: {})",
            bad.0, bad.1, bad.2
        ));
    }
    let topo = &report.topology.output;
    // An open G (accepted with feature protection only) gives an open output: its boundary
    // loops are compared per component with G's by the preserved flag below.
    let must_close = report.topology.input.closed;
    if !((topo.closed || !must_close) && topo.manifold && topo.oriented) {
        return Err(format!(
            "converged, but the output is not a {}oriented manifold: {topo:?}",
            if must_close { "closed " } else { "" }
        ));
    }
    if params.stop_after >= Phase::Topology && !report.topology.preserved {
        return Err(format!(
            "converged, but the output topology {:?} differs from the input's {:?}",
            topo.per_component, report.topology.input.per_component
        ));
    }
    // With protecting balls, the per-patch topological ball property (`refine::topology`).
    if let Some(p) = protected.filter(|p| !p.protection.balls.is_empty()) {
        if params.stop_after >= Phase::Topology {
            let table = std::sync::Arc::new(super::topology::patch_table(oracle.surface(), &p));
            super::patch_check::check_patch_topology(
                oracle,
                &scratch.dt,
                &table,
                &scratch.dual_triangles,
            )
            .map_err(|e| format!("converged, but the per-patch topology fails: {e}"))?;
        }
    }
    if params.stop_after == Phase::Geometry {
        check_geometry(oracle, params, out, &scratch, deviations.as_deref())?;
    }
    Ok(())
}

/// The triangles of G that hold `p`, up to rounding: within `1e-9` of the diagonal
/// (`features::output::triangle_distance`, which stays exact at G's thin triangles).
fn holders(oracle: &SurfaceOracle, p: DVec3) -> Vec<usize> {
    let s = oracle.surface();
    let tol = 1e-9 * s.bbox.diagonal();
    let mut found = Vec::new();
    let bvh = oracle.bvh();
    let query = Aabb::EMPTY.include(p).expand(tol);
    bvh.for_each_in_box(
        &query,
        |_| true,
        |i| {
            let t = bvh.order[i] as usize;
            let [a, b, c] = s.corners(t);
            if triangle_distance(p, a, b, c) <= tol {
                found.push(t);
            }
        },
    );
    found
}

/// Every output vertex lies on G (the paper's output is a sample of G), whatever the phase the
/// run stopped after and whether it converged: a run cut short by a bound still outputs samples.
fn check_on_g(oracle: &SurfaceOracle, out: &Remeshed) -> Result<(), String> {
    match out
        .positions
        .iter()
        .position(|&p| holders(oracle, p).is_empty())
    {
        Some(v) => Err(format!(
            "output vertex {v} at {} (working frame: centred on G's box, in units of its \
             diagonal) is not on G within 1e-9 of the diagonal",
            out.positions[v]
        )),
        None => Ok(()),
    }
}

/// The feature check of a run with features on (`report.features` set; [`verify`] calls it
/// with G's features detected at the reported `featureAngle`, a caller with user feature
/// edges passes its own): the output keeps `features` (`features::check_output`: corners,
/// chains along every polyline, one output patch per patch of G with its Euler characteristic
/// and boundary loops, G's boundary) and the report's figures are the output's (counts
/// exactly; angles within `1e-9` relative, as they may be measured in the other frame).
pub fn verify_features(
    surface: &Surface,
    features: &Features,
    out: &Remeshed,
) -> Result<(), String> {
    check_features(surface, features, out, true)
}

/// [`verify_features`]; with `require_kept` false (a run that did not converge, whose output
/// carries no guarantee) only the report's figures are held to the output.
fn check_features(
    surface: &Surface,
    features: &Features,
    out: &Remeshed,
    require_kept: bool,
) -> Result<(), String> {
    let ground = Ground {
        positions: &surface.positions,
        triangles: &surface.triangles,
        features,
    };
    let reported = out
        .report
        .features
        .as_ref()
        .map(|f| f.figures.clone())
        .unwrap_or_default();
    let (check, figures) = check_and_measure(
        &ground,
        reported.feature_angle,
        &out.positions,
        &out.triangles,
    );
    if require_kept {
        check.map_err(|e| format!("the output does not keep G's features: {e}"))?;
    }
    let Some(mut figures) = figures else {
        return Err("the output has a bad triangle".into());
    };
    let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) => a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs()),
        (a, b) => a == b,
    };
    if !close(
        figures.min_angle_at_features_deg,
        reported.min_angle_at_features_deg,
    ) || !close(figures.min_angle_away_deg, reported.min_angle_away_deg)
    {
        return Err(format!(
            "the report's feature figures {reported:?} are not the output's {figures:?}"
        ));
    }
    (
        figures.min_angle_at_features_deg,
        figures.min_angle_away_deg,
    ) = (
        reported.min_angle_at_features_deg,
        reported.min_angle_away_deg,
    );
    if figures != reported {
        return Err(format!(
            "the report's feature figures {reported:?} are not the output's {figures:?}"
        ));
    }
    Ok(())
}

/// The report's figures against the output, and its account of what failed.
fn check_report(oracle: &SurfaceOracle, params: &Params, out: &Remeshed) -> Result<(), String> {
    let r = &out.report;
    let s = oracle.surface();
    if r.output_vertices != out.positions.len() || r.output_triangles != out.triangles.len() {
        return Err(format!(
            "the report says {} vertices and {} triangles, the output has {} and {}",
            r.output_vertices,
            r.output_triangles,
            out.positions.len(),
            out.triangles.len()
        ));
    }
    if r.samples < out.positions.len() {
        return Err(format!(
            "{} samples but {} output vertices",
            r.samples,
            out.positions.len()
        ));
    }
    let topo = topology(out.positions.len(), &out.triangles);
    if topo != r.topology.output {
        return Err(format!(
            "the report's output topology {:?} is not the output's {topo:?}",
            r.topology.output
        ));
    }
    let input = topology(s.positions.len(), &s.triangles);
    if input != r.topology.input {
        return Err(format!(
            "the report's input topology {:?} is not G's {input:?}",
            r.topology.input
        ));
    }
    if r.topology.preserved != topo.same_surface_as(&input) {
        return Err(format!(
            "the report says preserved = {}, the output says {}",
            r.topology.preserved, !r.topology.preserved
        ));
    }
    let q = quality(&out.positions, &out.triangles);
    let close = |a: f64, b: f64| a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    let rq = &r.quality;
    if rq.triangles != q.triangles
        || !close(rq.min_angle_deg, q.min_angle_deg)
        || !close(rq.max_angle_deg, q.max_angle_deg)
        || !close(rq.max_radius_edge, q.max_radius_edge)
        || !close(rq.below30_fraction, q.below30_fraction)
    {
        return Err(format!(
            "the report's quality {rq:?} is not the output's {q:?}"
        ));
    }
    let failing = &r.skipped.left_bad_samples;
    if r.converged {
        if !failing.is_empty() || r.skipped.left_bad > 0 {
            return Err(format!(
                "converged, but {} samples are left bad",
                failing.len()
            ));
        }
        let phase_tests = match params.stop_after {
            Phase::Manifold => 2,
            Phase::Topology => 4,
            Phase::Geometry => 5,
        };
        if let Some(t) = Test::ALL[..phase_tests]
            .iter()
            .find(|t| r.skipped.tests_not_run.iter().any(|n| n == t.name()))
        {
            return Err(format!("converged, but test {} never ran", t.name()));
        }
    } else if failing.is_empty() && !is_bound(&r.stop_reason) {
        return Err(format!(
            "not converged ({}), but no failing sample and no bound is named",
            r.stop_reason
        ));
    }
    let topology_tests = [Test::VEdge, Test::Disk, Test::FCycle, Test::VCell].map(Test::name);
    let named = failing
        .iter()
        .map(|f| f.test.as_str())
        .chain(r.skipped.tests_not_run.iter().map(String::as_str))
        .any(|t| topology_tests.contains(&t));
    if !r.topology.preserved && !named {
        return Err(format!(
            "the topology is not preserved ({:?} against {:?}), but no topology test fails or \
             is unrun",
            topo.per_component, input.per_component
        ));
    }
    let count = r
        .skipped
        .left_bad_by_test
        .iter()
        .map(|x| x.1)
        .sum::<usize>();
    if count != failing.len() {
        return Err(format!(
            "leftBadByTest counts {count} failures, leftBadSamples lists {}",
            failing.len()
        ));
    }
    check_distance_bound(params, s.bbox.diagonal(), &r.density)
}

/// The report's distance bound is the run's, in the units of G as verified (the working
/// frame: `verify_remeshed` maps the report's lengths into it): the parameters' bound
/// (`Params::distance_bound` of G's diagonal, `maxDistanceRelative` included), or with a
/// target vertex count one the search chose, within the parameters' bound; and the largest
/// deviation is reported exactly when a bound is.
fn check_distance_bound(
    params: &Params,
    diagonal: f64,
    d: &super::report::DensityReport,
) -> Result<(), String> {
    let own = params.distance_bound(diagonal);
    // The report's lengths went to the user's units and back: a rounding or two.
    let close = |a: f64, b: f64| a == b || (a - b).abs() <= 1e-12 * a.abs().max(b.abs());
    let claimed = d.max_distance;
    let ok = match (params.target_vertices, claimed, own) {
        (None, Some(c), Some(o)) => close(c, o),
        (None, c, o) => c == o,
        (Some(_), Some(c), Some(o)) => c <= o || close(c, o),
        (Some(_), c, None) => c.is_some(),
        (Some(_), None, Some(_)) => false,
    };
    if !ok {
        return Err(format!(
            "the report's distance bound {claimed:?} is not the run's (the parameters give \
             {own:?}{})",
            match params.target_vertices {
                Some(_) => ", a target search at most that",
                None => "",
            }
        ));
    }
    if d.max_deviation.is_some() != claimed.is_some() {
        return Err(format!(
            "the report's largest deviation {:?} goes with no distance bound {claimed:?}",
            d.max_deviation
        ));
    }
    Ok(())
}

/// T against the restricted triangulation of its vertices recomputed from scratch.
///
/// One difference is rounding, not a wrong T: a facet the rebuild finds restricted and T lacks,
/// whose dual meets G once, within `1e-9` of the diagonal of one of its ends (a Voronoi vertex:
/// the point is that close to equidistant from a fourth vertex). A Voronoi vertex on G is a
/// degenerate contact (symmetric samples on a plane of G make it exact), and the run may have
/// kept the facet's old dual, which passed through the same point and missed G by a rounding
/// (`restricted::duals`, "Cavity-boundary facets that missed G are not asked again"). Such
/// facets are tolerated; every other difference is an error.
fn compare_with_scratch(out: &Remeshed, scratch: &Scratch, diagonal: f64) -> Result<(), String> {
    let mut ours: Vec<[u32; 3]> = out
        .triangles
        .iter()
        .map(|t| {
            let mut t = *t;
            t.sort_unstable();
            t
        })
        .collect();
    ours.sort_unstable();
    // The rebuild's restricted facets, less those T may lack by a rounding (see above).
    let theirs: Vec<[u32; 3]> = scratch
        .restricted
        .iter()
        .enumerate()
        .filter(|(k, x)| {
            ours.binary_search(&x.0).is_ok()
                || !scratch.meets_only_at_an_end(&out.positions, *k, 1e-9 * diagonal)
        })
        .map(|(_, x)| x.0)
        .collect();
    if ours != theirs {
        let only_ours = ours.iter().filter(|t| theirs.binary_search(t).is_err());
        let only_theirs = theirs.iter().filter(|t| ours.binary_search(t).is_err());
        return Err(format!(
            "the incremental restricted triangulation ({} triangles) differs from the one \
             computed from scratch ({} triangles): {} only incremental, {} only from scratch",
            ours.len(),
            theirs.len(),
            only_ours.count(),
            only_theirs.count()
        ));
    }
    Ok(())
}

/// GeomRecov's bounds on every triangle, the pole ratio from poles recomputed from scratch.
///
/// With feature protection (the rebuilt triangulation has weights) a triangle with a ball
/// centre for a corner is held to what `refine::geometry` asks of it, no more: its size, the
/// radius of its surface power ball (the square root of the dual point's power to its
/// corners), is at most `maxRadius` and `12λ·s·H` at each corner; it is exempt from the
/// radius-edge ratio and the pole ratio, and held to the distance bound only while its power
/// ball is larger than its balls (`refine::geometry`). Every other triangle keeps all
/// bounds, its radius-edge ratio read from `report.features.maxRadiusEdgeAway` (recomputed
/// here), and the size and distance bounds are checked per triangle from scratch instead of
/// by the report's figures (which measure every triangle, the exempt ones too).
fn check_geometry(
    oracle: &SurfaceOracle,
    params: &Params,
    out: &Remeshed,
    scratch: &Scratch,
    deviations: Option<&[f64]>,
) -> Result<(), String> {
    let q = &out.report.quality;
    let protected = scratch.dt.is_regular();
    let weighted = |t: &[u32; 3]| t.iter().any(|&v| scratch.weight(v as usize) != 0.0);
    if protected {
        let away = out.report.features.as_ref().map(|f| f.max_radius_edge_away);
        let measured = out
            .triangles
            .iter()
            .filter(|t| !weighted(t))
            .map(|t| {
                let [a, b, c] = t.map(|v| out.positions[v as usize]);
                let shortest = (b - a).length().min((c - b).length()).min((a - c).length());
                tri_circumradius(a, b, c) / shortest
            })
            .fold(0.0f64, f64::max);
        if away != Some(measured) {
            return Err(format!(
                "the report's radius-edge ratio away from the balls {away:?} is not the \
                 output's {measured}"
            ));
        }
        if measured > params.radius_edge_bound() * (1.0 + 1e-9) {
            return Err(format!(
                "radius-edge ratio {measured} away from the balls exceeds 1 + 8λ = {}",
                params.radius_edge_bound()
            ));
        }
    } else if q.max_radius_edge > params.radius_edge_bound() * (1.0 + 1e-9) {
        return Err(format!(
            "radius-edge ratio {} exceeds 1 + 8λ = {}",
            q.max_radius_edge,
            params.radius_edge_bound()
        ));
    }
    // With a target vertex count the run chose its own size scale s (reported).
    let d = &out.report.density;
    let density_bound = match params.target_vertices {
        Some(_) => 12.0 * params.lambda * d.size_scale,
        None => params.pole_ratio_bound(),
    };
    if !protected && q.max_pole_ratio > density_bound * (1.0 + 1e-9) {
        return Err(format!(
            "the report's r/h_q {} exceeds 12λ·s = {density_bound}",
            q.max_pole_ratio
        ));
    }
    let s = oracle.surface();
    let holders = |p: DVec3| holders(oracle, p);
    let scale = super::sizing::resolution_scale(s);
    let mean_edge = |t: usize| scale[t];
    // Protected runs: the sizing field, and `H` at each output vertex (the largest over the
    // triangles of G holding it: the refinement read it in one of them).
    let sizing = protected.then(|| SizingField::from_surface(s));
    let mut size_at = vec![f64::NAN; out.positions.len()];
    // The largest circumradius at each vertex among triangles the resolution floor does not
    // exempt there (exempt when below the floor of some triangle of G at the vertex: the
    // refinement read the floor from one of them).
    let n = out.positions.len();
    let mut floor = vec![f64::NAN; n];
    let mut largest = vec![0.0f64; n];
    let mut exempted = 0usize;
    for (k, t) in out.triangles.iter().enumerate() {
        let [a, b, c] = t.map(|v| out.positions[v as usize]);
        let at_ball = protected && weighted(t);
        let radius = match at_ball {
            false => tri_circumradius(a, b, c),
            true => power_radius(out, scratch, t)?,
        };
        if let Some(m) = params.max_radius {
            if radius > m * (1.0 + 1e-9) {
                return Err(format!(
                    "triangle {k} has circumradius {radius} above maxRadius {m}"
                ));
            }
        }
        if let Some(sizing) = &sizing {
            for &v in t {
                let v = v as usize;
                if size_at[v].is_nan() {
                    let p = out.positions[v];
                    let h = holders(p);
                    if h.is_empty() {
                        return Err(format!("output vertex {v} at {p} is not on G"));
                    }
                    size_at[v] = h
                        .into_iter()
                        .map(|h| sizing.at(s, h as u32, p))
                        .fold(0.0, f64::max);
                }
                if radius > density_bound * size_at[v] * (1.0 + 1e-9) {
                    return Err(format!(
                        "triangle {k} of size {radius} exceeds 12λ·s·H = {} at its vertex {v}",
                        density_bound * size_at[v]
                    ));
                }
            }
        }
        // The distance bound, on a triangle with a ball corner only while its surface power
        // ball is larger than its balls (`refine::geometry`; the same comparison on the same
        // bits: the duals and weights are canonical).
        // `devs` holds the deviation where it may exceed the bound, else an upper bound of it
        // within the bound.
        if let (Some(bound), Some(devs)) = (d.max_distance, deviations) {
            let held = !at_ball || radius > largest_ball(scratch, t);
            let dev = devs[scratch.entry(t)?];
            if held && dev > bound * (1.0 + 1e-9) {
                let which = match at_ball {
                    true => " (a ball corner, its surface power ball larger than its balls)",
                    false => "",
                };
                return Err(format!(
                    "triangle {k}{which} deviates {dev} from G, above the bound {bound}"
                ));
            }
        }
        if at_ball {
            continue;
        }
        let mut exempt = false;
        for &v in t {
            let v = v as usize;
            if floor[v].is_nan() {
                let p = out.positions[v];
                let h = holders(p);
                if h.is_empty() {
                    return Err(format!("output vertex {v} at {p} is not on G"));
                }
                floor[v] =
                    h.into_iter().map(mean_edge).fold(0.0, f64::max) * params.resolution_floor;
            }
            if radius <= floor[v] {
                exempt = true;
            } else {
                largest[v] = largest[v].max(radius);
            }
        }
        exempted += usize::from(exempt);
    }
    if q.exempted_by_resolution_floor > exempted && !protected {
        return Err(format!(
            "the report exempts {} triangles by the resolution floor, at most {exempted} are",
            q.exempted_by_resolution_floor
        ));
    }
    let bound = density_bound * (1.0 + 1e-9);
    let mut scratch_poles = PoleScratch::default();
    for (v, &radius) in largest.iter().enumerate() {
        if radius == 0.0 {
            continue;
        }
        let p = out.positions[v];
        let id = scratch.ids[v];
        // h_q with each candidate normal of G at q (the refinement used one of them).
        let h = holders(p)
            .into_iter()
            .map(|t| {
                poles(
                    &scratch.dt,
                    oracle,
                    id,
                    s.triangle_normal(t),
                    &mut scratch_poles,
                )
                .h()
            })
            .fold(0.0, f64::max);
        if radius > bound * h {
            return Err(format!(
                "output vertex {v} at {p}: a triangle of circumradius {radius} has r/h_q = {} \
                 above 12λ·s = {} (h_q = {h})",
                radius / h,
                density_bound
            ));
        }
    }
    if protected {
        return Ok(());
    }
    if d.max_size_ratio > density_bound * (1.0 + 1e-9) {
        return Err(format!(
            "r/H {} exceeds 12λ·s = {density_bound} (sizing field)",
            d.max_size_ratio
        ));
    }
    if let (Some(bound), Some(dev)) = (d.max_distance, d.max_deviation) {
        if dev > bound * (1.0 + 1e-9) {
            return Err(format!("deviation {dev} from G exceeds the bound {bound}"));
        }
    }
    Ok(())
}

/// The point where the dual of output triangle `t` meets G, from the rebuilt table.
fn dual_point(scratch: &Scratch, t: &[u32; 3]) -> Result<DVec3, String> {
    Ok(scratch.dual_points[scratch.entry(t)?])
}

/// The radius of the largest protecting ball among the corners of output triangle `t`.
fn largest_ball(scratch: &Scratch, t: &[u32; 3]) -> f64 {
    t.iter()
        .map(|&v| scratch.weight(v as usize))
        .fold(0.0, f64::max)
        .sqrt()
}

/// Per entry of `scratch.restricted`, its deviation from G (`refine::deviation`) as the run
/// measures `density.maxDeviation` — from its circumcentre ([`deviation`]), or from its
/// weighted circumcentre with a ball corner ([`deviation_power`]) — or an upper bound of it
/// within `bound` (the faster question the refinement asks, [`deviation_within`]); NaN where
/// its dual does not meet G exactly once and transversally (not measured by the run either).
/// With the largest deviation, exactly: the entries are measured in decreasing order of their
/// upper bounds until the next bound is not above the largest found (as
/// `deviation::max_deviation` does; measuring every triangle cost fandisk at 30k 0.6 s, a
/// fifth of its verify).
fn deviations(
    oracle: &SurfaceOracle,
    out: &Remeshed,
    scratch: &Scratch,
    bound: f64,
) -> (Vec<f64>, f64) {
    let corners = |t: [u32; 3]| t.map(|v| out.positions[v as usize]);
    let at_ball = |t: [u32; 3]| t.iter().any(|&v| scratch.weight(v as usize) != 0.0);
    let exact = |i: usize| {
        let (t, c) = (scratch.restricted[i].0, scratch.dual_points[i]);
        match at_ball(t) {
            false => deviation(oracle, corners(t), c),
            true => deviation_power(oracle, corners(t), c),
        }
    };
    // (value, exact) per entry.
    let values: Vec<(f64, bool)> = (0..scratch.restricted.len())
        .map(|i| {
            let (t, crossings, touch) = scratch.restricted[i];
            if crossings != 1 || touch {
                return (f64::NAN, true);
            }
            let (c, host) = (scratch.dual_points[i], scratch.dual_hosts[i]);
            let upper = match at_ball(t) {
                false => deviation_within(oracle, corners(t), c, hint(host), bound),
                true => deviation_power_within(oracle, corners(t), c, hint(host), bound),
            };
            match upper {
                Some(u) => (u, false),
                None => (exact(i), true),
            }
        })
        .collect();
    let mut order: Vec<usize> = (0..values.len())
        .filter(|&i| !values[i].0.is_nan())
        .collect();
    order.sort_unstable_by(|&a, &b| values[b].0.total_cmp(&values[a].0));
    let mut worst = 0.0f64;
    for i in order {
        let (v, is_exact) = values[i];
        if v <= worst {
            break;
        }
        worst = worst.max(if is_exact { v } else { exact(i) });
    }
    (values.into_iter().map(|v| v.0).collect(), worst)
}

/// The ball centres among the output vertices (`ball_at`, from [`protection_weights`]) whose
/// restricted facets are not fans per patch, recomputed from the rebuilt table: the report's
/// `features.brokenFans`, the per-patch half of Disk at a ball centre (`protection::fans_ok`,
/// its definition again here, not its code): on every patch the ball borders (a facet's patch
/// is that of the triangle of G its dual meets) the edges opposite the centre form disjoint
/// simple paths and cycles, every path ending at two ball centres, no more of them than the
/// patch has sectors at the centre in G, and none when it has none.
fn broken_fans(p: &RunProtection, scratch: &Scratch, ball_at: &[u32]) -> usize {
    let is_ball = |v: u32| scratch.weight(v as usize) != 0.0;
    // (centre, patch, link edge) of every restricted facet at a ball centre.
    let mut links: Vec<(u32, u32, [u32; 2])> = Vec::new();
    for (&(t, _, _), &host) in scratch.restricted.iter().zip(&scratch.dual_hosts) {
        let patch = p.triangle_patch[host as usize];
        for k in 0..3 {
            if ball_at[t[k] as usize] != u32::MAX {
                links.push((t[k], patch, [t[(k + 1) % 3], t[(k + 2) % 3]]));
            }
        }
    }
    links.sort_unstable();
    let mut broken = 0;
    let mut corners: Vec<u32> = Vec::new();
    for (v, &ball) in ball_at.iter().enumerate() {
        if ball == u32::MAX {
            continue;
        }
        let v = v as u32;
        let ball = ball as usize;
        let ok =
            p.ball_patches[ball]
                .iter()
                .zip(&p.ball_sectors[ball])
                .all(|(&patch, &sectors)| {
                    let start = links.partition_point(|l| (l.0, l.1) < (v, patch));
                    let end = links.partition_point(|l| (l.0, l.1) <= (v, patch));
                    let edges = &links[start..end];
                    if edges.is_empty() {
                        return sectors == 0;
                    }
                    corners.clear();
                    corners.extend(edges.iter().flat_map(|l| l.2));
                    corners.sort_unstable();
                    corners.dedup();
                    let slot = |u: u32| corners.binary_search(&u).expect("a corner");
                    let mut degree = vec![0u32; corners.len()];
                    let mut class: Vec<usize> = (0..corners.len()).collect();
                    fn root(class: &mut [usize], mut i: usize) -> usize {
                        while class[i] != i {
                            class[i] = class[class[i]];
                            i = class[i];
                        }
                        i
                    }
                    for l in edges {
                        let (a, b) = (slot(l.2[0]), slot(l.2[1]));
                        degree[a] += 1;
                        degree[b] += 1;
                        let (ra, rb) = (root(&mut class, a), root(&mut class, b));
                        class[ra] = rb;
                    }
                    let simple = corners
                        .iter()
                        .zip(&degree)
                        .all(|(&u, &d)| d == 2 || (d == 1 && is_ball(u)));
                    let components = (0..corners.len())
                        .filter(|&i| root(&mut class, i) == i)
                        .count();
                    simple && components <= sectors as usize
                });
        broken += usize::from(!ok);
    }
    broken
}

/// The radius of the surface power ball of output triangle `t` (`refine::geometry`): the
/// square root of its dual point's power to a corner, `|c − v|` at a weight-0 corner `v`.
fn power_radius(out: &Remeshed, scratch: &Scratch, t: &[u32; 3]) -> Result<f64, String> {
    let c = dual_point(scratch, t)?;
    Ok(
        match t.iter().find(|&&v| scratch.weight(v as usize) == 0.0) {
            Some(&v) => (c - out.positions[v as usize]).length(),
            None => {
                let v = t[0] as usize;
                WeightedPoint::new(out.positions[v], scratch.weight(v))
                    .power(c)
                    .max(0.0)
                    .sqrt()
            }
        },
    )
}
