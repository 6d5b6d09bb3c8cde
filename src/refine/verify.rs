//! Invariant checks of a result, independent of the incremental bookkeeping that produced it —
//! the remesher's `sanity_check()`, called by the tests on every output, converged or not.
//!
//! **Every run** — the report tells the truth about its output:
//! - its counts, output topology (per component too), `preserved` flag and shape figures
//!   (angles, radius-edge ratio, share below 30°) are those of the output;
//! - a run that did not converge names samples where a test fails or the bound that stopped it;
//!   a converged one names none;
//! - a topology that is not preserved comes with a failing or unrun topology test;
//! - when every sample is a vertex of T, T is the restricted Delaunay triangulation of its
//!   vertices recomputed from scratch (a fresh tetrahedralization, every facet's dual
//!   intersected with G; the duals are canonical, so the two agree exactly).
//!
//! **A run with features on** (`report.features` set) — the output keeps G's features
//! (`features::check_output`: every corner an output vertex, every polyline a chain of output
//! edges on it, each output triangle on one patch, each patch's topology), and the report's
//! feature figures are the output's ([`verify_features`]). A run without features skips this,
//! so the default path checks what it did before.
//!
//! **A converged run** — the guarantees of the paper: every dual meets G exactly once and
//! transversally; T is a closed, consistently oriented 2-manifold with G's topology (per
//! component) once TopoRecov ran; and after GeomRecov every triangle has radius-edge ratio at
//! most `1 + 8λ`, circumradius at most `maxRadius`, and `r(t) ≤ 12λ h_q` at each vertex `q`
//! with `h_q` from poles recomputed from scratch — except where the resolution floor exempts
//! the triangle (`r(t) ≤ resolution_floor ·` G's local edge length at a triangle of G at `q`,
//! `refine::sizing::resolution_scale`).

use super::queues::Test;
use super::{Params, Phase, Remeshed};
use crate::delaunay::{Delaunay, VertexId};
use crate::features::output::check_and_measure;
use crate::features::{FeatureOptions, Features, Ground};
use crate::geom::construct::{point_triangle_distance, tri_circumradius};
use crate::geom::{Aabb, DVec3};
use crate::quality::{quality, topology};
use crate::restricted::poles::{poles, PoleScratch};
use crate::restricted::DualTable;
use crate::surface::{Surface, SurfaceOracle};

/// The restricted triangles of the Delaunay tetrahedralization of `points` (indices into
/// `points`), each with the number of crossings and whether its dual touches G, computed from
/// scratch.
pub fn restricted_from_scratch(
    oracle: &SurfaceOracle,
    points: &[DVec3],
) -> Result<Vec<([u32; 3], u8, bool)>, String> {
    Ok(Scratch::build(oracle, points)?.restricted)
}

/// The tetrahedralization of the output vertices and its restricted triangles, built from
/// scratch.
struct Scratch {
    dt: Delaunay,
    /// Vertex id of each point.
    ids: Vec<VertexId>,
    /// Restricted triangles by point index, sorted, with crossings and touch.
    restricted: Vec<([u32; 3], u8, bool)>,
}

impl Scratch {
    fn build(oracle: &SurfaceOracle, points: &[DVec3]) -> Result<Scratch, String> {
        let (dt, ids) = Delaunay::from_points(points);
        let mut index = vec![u32::MAX; dt.num_vertices() + 1];
        let mut vertex = Vec::with_capacity(points.len());
        for (i, id) in ids.iter().enumerate() {
            let id = *id.as_ref().map_err(|e| format!("output vertex {i}: {e}"))?;
            index[id as usize] = i as u32;
            vertex.push(id);
        }
        let tets: Vec<_> = dt.tets().collect();
        let mut table = DualTable::new();
        table.add_created(&dt, oracle, &tets);
        let mut restricted: Vec<_> = table
            .iter()
            .map(|f| {
                let mut t = f.vertices.map(|v| index[v as usize]);
                t.sort_unstable();
                (t, f.crossings, f.touch)
            })
            .collect();
        restricted.sort_unstable();
        Ok(Scratch {
            dt,
            ids: vertex,
            restricted,
        })
    }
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
    if params.features {
        // The from-scratch rebuild is unweighted: it cannot see the protecting balls.
        return Err("verification of feature-protected outputs is not implemented yet".into());
    }
    check_report(oracle, params, out)?;
    if let Some(features) = &out.report.features {
        let s = oracle.surface();
        let options = FeatureOptions {
            angle: features.figures.feature_angle,
        };
        let features = crate::features::detect(&s.positions, &s.triangles, &[], &options)
            .map_err(|e| format!("features on G: {e}"))?;
        verify_features(s, &features, out)?;
    }
    let report = &out.report;
    let scratch = if report.samples == out.positions.len() && !out.positions.is_empty() {
        let s = Scratch::build(oracle, &out.positions)?;
        compare_with_scratch(out, &s)?;
        Some(s)
    } else {
        None
    };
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
    if !(topo.closed && topo.manifold && topo.oriented) {
        return Err(format!(
            "converged, but the output is not a closed oriented manifold: {topo:?}"
        ));
    }
    if params.stop_after >= Phase::Topology && !report.topology.preserved {
        return Err(format!(
            "converged, but the output topology {:?} differs from the input's {:?}",
            topo.per_component, report.topology.input.per_component
        ));
    }
    if params.stop_after == Phase::Geometry {
        check_geometry(oracle, params, out, &scratch)?;
    }
    Ok(())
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
    check.map_err(|e| format!("the output does not keep G's features: {e}"))?;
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
    Ok(())
}

/// T against the restricted triangulation of its vertices recomputed from scratch.
fn compare_with_scratch(out: &Remeshed, scratch: &Scratch) -> Result<(), String> {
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
    let theirs: Vec<[u32; 3]> = scratch.restricted.iter().map(|x| x.0).collect();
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
fn check_geometry(
    oracle: &SurfaceOracle,
    params: &Params,
    out: &Remeshed,
    scratch: &Scratch,
) -> Result<(), String> {
    let q = &out.report.quality;
    if q.max_radius_edge > params.radius_edge_bound() * (1.0 + 1e-9) {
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
    if q.max_pole_ratio > density_bound * (1.0 + 1e-9) {
        return Err(format!(
            "the report's r/h_q {} exceeds 12λ·s = {density_bound}",
            q.max_pole_ratio
        ));
    }
    let s = oracle.surface();
    let tol = 1e-9 * s.bbox.diagonal();
    // Per output vertex: the triangles of G containing it (up to rounding).
    let holders = |p: DVec3| {
        let mut found = Vec::new();
        let bvh = oracle.bvh();
        let query = Aabb::EMPTY.include(p).expand(tol);
        bvh.for_each_in_box(
            &query,
            |_| true,
            |i| {
                let t = bvh.order[i] as usize;
                let [a, b, c] = s.corners(t);
                if point_triangle_distance(p, a, b, c) <= tol {
                    found.push(t);
                }
            },
        );
        found
    };
    let scale = super::sizing::resolution_scale(s);
    let mean_edge = |t: usize| scale[t];
    // The largest circumradius at each vertex among triangles the resolution floor does not
    // exempt there (exempt when below the floor of some triangle of G at the vertex: the
    // refinement read the floor from one of them).
    let n = out.positions.len();
    let mut floor = vec![f64::NAN; n];
    let mut largest = vec![0.0f64; n];
    let mut exempted = 0usize;
    for (k, t) in out.triangles.iter().enumerate() {
        let [a, b, c] = t.map(|v| out.positions[v as usize]);
        let radius = tri_circumradius(a, b, c);
        if let Some(m) = params.max_radius {
            if radius > m * (1.0 + 1e-9) {
                return Err(format!(
                    "triangle {k} has circumradius {radius} above maxRadius {m}"
                ));
            }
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
    if q.exempted_by_resolution_floor > exempted {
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
