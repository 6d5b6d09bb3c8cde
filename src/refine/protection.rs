//! Feature protection inside the refinement (issue 14, item 2): the protecting balls of
//! [`crate::features::protect`](mod@crate::features::protect) inserted as weighted points before the initial sample, so that
//! the refinement runs in the regular triangulation and its power diagram (Cheng–Dey–Ramos,
//! *Delaunay refinement for piecewise smooth complexes*, SODA 2007; Dey–Levine, DelPSC, 2009).
//!
//! # What changes with weights
//! Nothing is forked: every figure the refiner computes from the Voronoi diagram is computed
//! from the power diagram once the triangulation is regular, through the same code with the
//! weight threaded in (weight 0 is the unweighted case, bit for bit):
//! * diagram vertices are orthocentres (`Delaunay::dual_center`);
//! * the dual of a facet is its power-diagram edge, on the line through the facet's weighted
//!   circumcentre perpendicular to it (`restricted::duals::FacetFrame`); a hull facet's ray
//!   has the same direction as before; restricted facets are those whose power edge meets G;
//! * cells and facets are clipped by power bisectors (`surface::halfspace::HalfSpace::
//!   power_bisector`, read from `ClipScratch::weights`).
//!
//! # Points inserted by the refinement lie outside every ball
//! Every point a test asks for lies in the closed power cell of the sample `q` it is tested
//! at (a dual point of a facet through `q`, a point of a power facet of an edge through `q`,
//! or a point of `G ∩ V_q`), so its power to `q` is its least power to any sample. If `q` has
//! weight 0 that power is `|x − q|² > 0`: `x` is outside every ball, and a weight-0 point
//! outside every ball is never hidden (checked: a hidden point is refused, below). If `q` is
//! a ball centre, `x` may lie inside `q`'s ball; then the driver inserts instead the dual
//! point of the umbrella facet of `q` with a weight-0 corner whose surface power ball is
//! largest (outside every ball by the same argument), and when there is none the element is
//! left as it is (`Refusal::InsideBall`, counted in `skipped.insideBall`) and its sample left
//! bad, which shrinks its ball in the next round (below, "Shrinking"). A point that does not come
//! from `q`'s cell (an input vertex asked for by the distance test) may still fall in a ball:
//! the insertion reports it hidden, nothing else changed, and it is refused the same way. An
//! old vertex hidden by an insertion, or a ball hidden by another, breaks the protection
//! conditions: an internal error, reported with the stable code `HiddenVertex` by
//! [`super::remesh_surface`], never a panic.
//!
//! # The size of the balls
//! `σ(c) = 12λ·min(s, 1)·H(c)` (the circumradius bound of GeomRecov at the centre, `H` of
//! [`super::sizing`] read along the edge of G the centre lies on), capped by `Params::max_radius`:
//! consecutive centres are `1.5 r` apart, so the output edges along a feature are about as
//! long as the edges of the triangles next to it. Under a distance bound, or with a target
//! vertex count, the radius is also at most what keeps the balls' own triangles within the
//! bound where G bends (`refine::deviation`, "Protected features").
//!
//! The balls are a function of G, `H` and those settings, so `remesh_surface` computes them
//! once ([`Prepared`], with a target search's own settings) and every run with the same
//! settings takes them; a run inserts them in BRIO order with its dual table off and computes
//! the table once after them and the initial sample (`Refiner::defer_duals`): while the sample
//! is mostly ball centres on G's feature curves, the power cells are long and every dual
//! crosses G many times (ARCHITECTURE.md, "Where a protected target search's time went").
//!
//! # The floor
//! The refinement inserts nothing closer than its size floor `f = Params::size_floor · diag(G)`
//! to the sample it tests (`skipped.belowSizeFloor`), so it cannot resolve the power cells
//! around a ball much smaller than `f`: every test there asks for a point below the floor and
//! the ball centres are left bad. This is what kept the open Stanford bunny from converging at
//! the default 60°: two *fins* of the scan (loops of three sharp edges, two of them
//! 3·10⁻⁵ of the diagonal apart along their length, a fold of the scanned surface) need balls
//! of radius down to 9·10⁻⁶ (`φ` times the distance between the two edges), 318 on one of them;
//! 315 ball centres were left bad and the fin's boundary split (one more boundary loop). So
//! [`protect_surface`] leaves out every polyline made only of sharp edges (not boundary,
//! non-manifold or user edges, which must be kept) with a ball of radius below `f`, and
//! protects the graph without them again (the balls of the others may grow where they were
//! bounded by the ones left out), for at most [`MAX_FLOOR_ROUNDS`] protections; those edges
//! are then ordinary surface (the patches on either side merge), and the report counts them
//! (`features.unprotectedEdges`). Everything the run and `verify` check about the features
//! (the output checker, the patches, the figures) reads the graph without them. Polylines that
//! must be kept keep their balls, however small (the bunny's boundary loops have balls below
//! `f` and converge).
//!
//! # Shrinking
//! DelPSC refines a protecting ball whose neighbourhood cannot be made right (Dey–Levine 2009,
//! section 3.3; Cheng–Dey–Ramos 2007): the ball is split into smaller ones that cover its
//! piece of the curve again. Here that is done by whole runs: when a run ends with samples
//! left bad (nothing else stopped it), every polyline through a ball centre left bad (a corner
//! ball: every polyline ending there) gets one *shrink level* more, and the run is made again
//! from scratch with the protection of [`protect_surface_shrunk`]: the radius bound of every
//! ball on a polyline at level `k` is divided by `2^k` (a corner's by its polylines' largest
//! level) and its pieces marched again, so consecutive balls still overlap and cover the
//! curve and the others stay disjoint (`features::protect::protect_shrunk`). A polyline does
//! not shrink below the floor (a level that would put one of its balls below `f` is not taken)
//! nor past [`MAX_SHRINK_LEVEL`]; there are at most [`MAX_SHRINK_ROUNDS`] runs; a round stands
//! only if it leaves fewer samples bad than the run before (else that run and its report are
//! kept and the rounds stop), so the result is never worse than without shrinking and costs
//! at most one wasted run when shrinking does not help. The balls are then a function of G,
//! the params and the levels: the report carries the levels (`features.shrinkLevels`, `[polyline,
//! level]` of the graph without the unprotected edges) and the number of runs
//! (`features.shrinkRounds`), and `verify` recomputes the balls from them.
//!
//! # Fans per sector
//! Disk at a ball centre is per patch ([`fans_ok`]): the restricted facets of a patch around
//! the centre must be as many fans (paths of link edges ending at ball centres) as the patch
//! has *sectors* there in G — the wedges between consecutive feature edges around a corner
//! vertex, the sides of a crease edge — or fewer where fans join (a patch on both sides of a
//! crease gives one cycle). Counting one fan per patch refused for ever the corners of scans
//! where a patch comes back between two other ones (the small bunny at 30°: four sharp edges
//! at a vertex, patches `0, 1, 2, 1` around it; no ball size changes that).
//!
//! Measured (18 Dec 2026; `remesh IN -o OUT --features [--feature-angle A] [--lambda L]`,
//! release): the Stanford bunny at 60° converges with its topology kept (−3, 5 boundary
//! loops) and `--verify` ok, its two fins out (6 edges), 35 369 vertices; at 30° too (16 edges
//! out; before: 598 samples left bad, topology broken). The small bunny and spot at 20° and
//! 30°, fandisk, the generated gear, bracket, tee and block (seeds 3, 5, 7, 93, 41) at 20°,
//! 30°, 40°, 60° and λ 0.02, 0.06 all converge in one run: no model of that suite needs
//! shrinking any more (it was tried on the bunny's corners before the sector count, and
//! could not help: the configuration is the same at every size), so the rounds are there for
//! what the protection's clearance `D` does not see (a ball too large for the curvature of
//! its patches), unmeasured. `features: 'none'` and smooth models with `--features` and no
//! sharp edge are bit-identical to before; fandisk's outputs (default λ and
//! `--target-vertices 30000`) too, with 443 points refused inside balls at 30k before and
//! after (the distance test's input vertices on curved creases, which leave nothing bad).

use super::params::Params;
use super::report::FeatureReport;
use super::sizing::SizingField;
use super::state::Refiner;
use crate::delaunay::VertexId;
use crate::features::{self, FeatureError, FeatureOptions, Features, Home, Place, ProtectParams};
use crate::geom::DVec3;
use crate::surface::Surface;

/// The protection of one run: the feature graph and its balls, each with a triangle of G
/// containing its centre.
#[derive(Clone, Debug)]
pub struct RunProtection {
    /// The feature graph of G.
    pub features: Features,
    /// The protecting balls.
    pub protection: features::Protection,
    /// Per ball, a triangle of G containing its centre (one next to its edge, or at its
    /// corner).
    pub ball_triangle: Vec<u32>,
    /// The patch of each triangle of G (`features::protect::patches`).
    pub triangle_patch: Vec<u32>,
    /// Per ball, the patches it borders, sorted: those next to its polyline, or around its
    /// corner.
    pub ball_patches: Vec<Vec<u32>>,
    /// Per ball and per entry of `ball_patches`, the *sectors* of that patch at the centre
    /// in G: the triangles of the edge it lies on, or the classes of the triangles around
    /// the vertex it is on joined across edges that are not features ([`fans_ok`]).
    pub ball_sectors: Vec<Vec<u32>>,
    /// Per ball, whether its centre is on the boundary of an open G (on a boundary edge, or a
    /// corner with one): its umbrella is a half-disk there, not a disk (`topology::disk`).
    pub ball_on_boundary: Vec<bool>,
    /// Sharp feature edges of G left unprotected: their polylines need balls below the floor
    /// (module docs, "The floor"); `features` is the graph without them.
    pub unprotected_edges: usize,
    /// The shrink level of each polyline of `features` (module docs, "Shrinking"); empty
    /// when none is shrunk.
    pub shrink: Vec<u8>,
    /// Whole runs made with this protection's shrinking: 1 plus one per round.
    pub rounds: usize,
}

/// Most whole runs a protected run makes, shrinking between them (module docs,
/// "Shrinking").
pub const MAX_SHRINK_ROUNDS: usize = 4;
/// Most halvings of one polyline's balls.
pub const MAX_SHRINK_LEVEL: u8 = 8;

/// Most protections [`protect_surface`] computes to leave out the sharp polylines below the
/// floor (each round leaves out all it finds; the balls of the others may then grow).
pub const MAX_FLOOR_ROUNDS: usize = 8;

/// Detects G's features at `params.feature_angle`, with the user's `params.feature_edges`
/// (ids of `surface`), and protects them with balls sized by
/// `sizing` (module docs). Errors as [`features::protect()`] (`ProtectionFailed`,
/// `ProtectionTooDense`).
pub fn protect_surface(
    surface: &Surface,
    params: &Params,
    sizing: &SizingField,
) -> Result<RunProtection, FeatureError> {
    protect_surface_shrunk(surface, params, sizing, &[])
}

/// A protection computed once per call of `remesh_surface` and handed to every run that
/// needs the same one (a target search's steps that start from scratch): the balls are a
/// function of G, the sizing field and the settings its key holds (`Prepared::key`), and computing
/// them again cost as much as a fifth of a run (a gear with 4 k balls: 2 G instructions).
pub struct Prepared {
    key: [f64; 6],
    edges: Vec<crate::features::UserEdge>,
    /// The protection, unshrunk.
    pub run: RunProtection,
}

impl Prepared {
    /// [`protect_surface`] for `params`, kept with its settings.
    pub fn new(
        surface: &Surface,
        params: &Params,
        sizing: &SizingField,
    ) -> Result<Prepared, FeatureError> {
        Ok(Prepared {
            key: Self::key(surface, params),
            edges: params.feature_edges.clone(),
            run: protect_surface(surface, params, sizing)?,
        })
    }

    /// What [`protect_surface_shrunk`] reads of `params` besides the feature edges: the
    /// feature angle, `12λ·min(s, 1)`, the size floor, the radius cap and the balls' distance
    /// bound.
    fn key(surface: &Surface, params: &Params) -> [f64; 6] {
        [
            params.feature_angle,
            params.lambda,
            ball_scale(params),
            params.size_floor,
            params.max_radius.unwrap_or(f64::INFINITY),
            super::deviation::ball_distance(surface, params).unwrap_or(f64::INFINITY),
        ]
    }

    /// The protection for a run with `params` and no shrinking, when it is this one.
    pub fn get(&self, surface: &Surface, params: &Params) -> Option<&RunProtection> {
        let key = Self::key(surface, params);
        let same = key
            .iter()
            .zip(&self.key)
            .all(|(a, b)| a.to_bits() == b.to_bits());
        (same && params.feature_edges == self.edges).then_some(&self.run)
    }
}

/// `min(s, 1)` of the balls' `12λ·min(s, 1)·H`: `s` the run's size scale, or the one a target
/// search sizes every step's balls at (`Params::ball_scale`).
fn ball_scale(params: &Params) -> f64 {
    params.ball_scale.unwrap_or(params.size_scale).min(1.0)
}

/// The smallest protecting ball of a run: its size floor (`Params::size_floor` times G's
/// diagonal), below which the refinement inserts nothing (module docs, "The floor").
pub fn ball_floor(surface: &Surface, params: &Params) -> f64 {
    params.size_floor * surface.bbox.diagonal()
}

/// [`protect_surface`] with the shrink levels `shrink` (per polyline of the graph left after
/// the floor; module docs, "Shrinking"), deterministic in G, `params` and `shrink`. Errors as
/// [`protect_surface`], and `ProtectionFailed` when a shrunk polyline has no ball above the
/// floor.
pub fn protect_surface_shrunk(
    surface: &Surface,
    params: &Params,
    sizing: &SizingField,
    shrink: &[u8],
) -> Result<RunProtection, FeatureError> {
    let options = FeatureOptions {
        angle: params.feature_angle,
    };
    let user = &params.feature_edges;
    let mut features = features::detect(&surface.positions, &surface.triangles, user, &options)?;
    let h = &sizing.vertex;
    // 12λ·min(s, 1): a target search's loose first scales (`refine::target`, where a
    // distance bound sets the density) must not make the balls coarser than a default run's.
    let scale = 12.0 * params.lambda * ball_scale(params);
    // Under a distance bound the balls' own triangles must keep to it too
    // (`refine::deviation`, "Protected features").
    let within = super::deviation::ball_distance(surface, params).map(|d| {
        let floor = params.size_floor * surface.bbox.diagonal();
        super::deviation::ball_radius_bounds(surface, &features, d, floor)
    });
    let size = |p: Place| {
        let [a, b] = p.edge.map(|v| h[v as usize]);
        let sized = scale * (a + (b - a) * p.t);
        match &within {
            Some(w) => {
                let [a, b] = p.edge.map(|v| w[v as usize]);
                match a.is_finite() && b.is_finite() {
                    true => sized.min(a + (b - a) * p.t),
                    false => sized.min(a).min(b),
                }
            }
            None => sized,
        }
    };
    let protect_params = |features: &Features| ProtectParams {
        max_radius: params.max_radius.unwrap_or(f64::INFINITY),
        max_balls: crate::features::INFO_BALLS + 4 * features.edges.len(),
        ..ProtectParams::default()
    };
    let run = |features: &Features, shrink: &[u8]| {
        features::protect::protect_shrunk(
            &surface.positions,
            &surface.triangles,
            features,
            &protect_params(features),
            Some(&size),
            shrink,
        )
    };
    // The floor: the sharp polylines with a ball below it (or none at all) are left out,
    // and the rest protected again, for at most `MAX_FLOOR_ROUNDS` rounds.
    let floor = ball_floor(surface, params);
    let mut unprotected_edges = 0;
    let mut round = 0;
    let mut protection = loop {
        round += 1;
        let (protection, below) = match run(&features, &[]) {
            Ok(p) => {
                let below: Vec<usize> = (0..features.polylines.len())
                    .filter(|&i| {
                        only_sharp(&features, i)
                            && p.chains[i].iter().any(|&b| p.balls[b].radius < floor)
                    })
                    .collect();
                (Some(p), below)
            }
            Err(f) => match f.polyline {
                Some(i) if only_sharp(&features, i) && round < MAX_FLOOR_ROUNDS => (None, vec![i]),
                _ => return Err(f.error),
            },
        };
        match protection {
            Some(p) if below.is_empty() || round >= MAX_FLOOR_ROUNDS => break p,
            _ => {
                unprotected_edges += below
                    .iter()
                    .map(|&i| features.polylines[i].edge_count())
                    .sum::<usize>();
                features = without_polylines(&features, &below);
            }
        }
    };
    if shrink.iter().any(|&l| l > 0) {
        protection = run(&features, shrink).map_err(|f| f.error)?;
    }
    // Each ball's triangle: one of the edge of G its centre lies on, or one at its corner.
    let mut at_vertex = vec![u32::MAX; surface.positions.len()];
    for (t, tri) in surface.triangles.iter().enumerate() {
        for &v in tri {
            at_vertex[v as usize] = at_vertex[v as usize].min(t as u32);
        }
    }
    let edge_triangle: std::collections::HashMap<[u32; 2], [u32; 2]> = surface
        .edges
        .iter()
        .copied()
        .zip(surface.edge_triangles.iter().copied())
        .collect();
    let ball_triangle = protection
        .balls
        .iter()
        .map(|b| match b.home {
            Home::Corner { vertex } => at_vertex[vertex as usize],
            Home::Polyline {
                polyline, segment, ..
            } => {
                let v = &features.polylines[polyline].vertices;
                let (a, b) = (v[segment], v[(segment + 1) % v.len()]);
                let key = [a.min(b), a.max(b)];
                edge_triangle
                    .get(&key)
                    .map_or(at_vertex[a as usize], |t| t[0])
            }
        })
        .collect();
    let (triangle_patch, poly_patches) =
        features::protect::patches(&surface.positions, &surface.triangles, &features);
    // The patches around each corner ball's vertex, from one pass over G's triangles (a scan
    // per corner was quadratic: 4k corners on a 450k-triangle gyroid took seconds).
    let mut around: std::collections::HashMap<u32, Vec<u32>> = protection
        .balls
        .iter()
        .filter_map(|b| match b.home {
            Home::Corner { vertex } => Some((vertex, Vec::new())),
            _ => None,
        })
        .collect();
    for (t, &patch) in surface.triangles.iter().zip(&triangle_patch) {
        for v in t {
            if let Some(list) = around.get_mut(v) {
                list.push(patch);
            }
        }
    }
    let ball_patches: Vec<Vec<u32>> = protection
        .balls
        .iter()
        .map(|b| match b.home {
            Home::Polyline { polyline, .. } => poly_patches[polyline].clone(),
            Home::Corner { vertex } => {
                let mut list = around.get(&vertex).cloned().unwrap_or_default();
                list.sort_unstable();
                list.dedup();
                list
            }
        })
        .collect();
    let ball_sectors = sectors(
        surface,
        &features,
        &protection,
        &triangle_patch,
        &ball_patches,
    );
    let mut boundary_vertex = vec![false; surface.positions.len()];
    for (e, t) in surface.edges.iter().zip(&surface.edge_triangles) {
        if t[1] == u32::MAX {
            for v in e {
                boundary_vertex[*v as usize] = true;
            }
        }
    }
    let ball_on_boundary = protection
        .balls
        .iter()
        .map(|b| match b.home {
            Home::Corner { vertex } => boundary_vertex[vertex as usize],
            Home::Polyline {
                polyline, segment, ..
            } => {
                let v = &features.polylines[polyline].vertices;
                let (a, b) = (v[segment], v[(segment + 1) % v.len()]);
                edge_triangle
                    .get(&[a.min(b), a.max(b)])
                    .is_some_and(|t| t[1] == u32::MAX)
            }
        })
        .collect();
    Ok(RunProtection {
        features,
        protection,
        ball_triangle,
        triangle_patch,
        ball_patches,
        ball_sectors,
        ball_on_boundary,
        unprotected_edges,
        shrink: shrink.to_vec(),
        rounds: 1,
    })
}

/// The shrink levels of the next round after the run `r` (module docs, "Shrinking"): when it
/// ended with samples left bad (and nothing else stopped it), every polyline through a ball
/// centre left bad gets one level more, unless that would put one of its balls below the
/// floor or past [`MAX_SHRINK_LEVEL`]; `None` when no polyline can shrink (the run's report
/// stands, unconverged).
pub fn shrink_next(
    r: &Refiner,
    params: &Params,
    sizing: &SizingField,
    report: &super::report::Report,
) -> Option<Vec<u8>> {
    let p = r.protection.as_ref()?;
    if report.converged || report.stop_reason != LEFT_BAD {
        return None;
    }
    let lines = &p.features.polylines;
    let mut grow = vec![false; lines.len()];
    for &v in &r.ball_vertices {
        if r.left_bad.get(v as usize).map_or(true, |&bits| bits == 0) {
            continue;
        }
        match p.protection.balls[r.ball_of[v as usize] as usize].home {
            Home::Polyline { polyline, .. } => grow[polyline] = true,
            Home::Corner { vertex } => {
                for (i, line) in lines.iter().enumerate() {
                    let v = &line.vertices;
                    grow[i] |= !line.closed && (v[0] == vertex || v[v.len() - 1] == vertex);
                }
            }
        }
    }
    let mut levels = p.shrink.clone();
    levels.resize(lines.len(), 0);
    let old = levels.clone();
    for (i, g) in grow.iter().enumerate() {
        if *g && levels[i] < MAX_SHRINK_LEVEL {
            levels[i] += 1;
        }
    }
    // A polyline whose shrunk balls fall below the floor keeps its level.
    let surface = r.oracle.surface();
    let floor = ball_floor(surface, params);
    let shrunk = protect_surface_shrunk(surface, params, sizing, &levels).ok();
    for (i, level) in levels.iter_mut().enumerate() {
        let below = shrunk.as_ref().map_or(true, |s| {
            s.protection.chains[i]
                .iter()
                .any(|&b| s.protection.balls[b].radius < floor)
        });
        if *level > old[i] && below {
            *level = old[i];
        }
    }
    if levels == old {
        return None;
    }
    while levels.last() == Some(&0) {
        levels.pop();
    }
    Some(levels)
}

/// The stop reason of a run that ended with samples left bad (`driver::conclude`).
pub const LEFT_BAD: &str = "bad elements left (see skipped)";

/// The sectors of every ball ([`RunProtection::ball_sectors`]).
fn sectors(
    surface: &Surface,
    features: &Features,
    protection: &features::Protection,
    triangle_patch: &[u32],
    ball_patches: &[Vec<u32>],
) -> Vec<Vec<u32>> {
    // The vertex or the edge of G each centre is on.
    let on = |b: &features::Ball| match b.home {
        Home::Corner { vertex } => [vertex, vertex],
        Home::Polyline {
            polyline,
            segment,
            u,
        } => {
            let v = &features.polylines[polyline].vertices;
            let (a, c) = (v[segment], v[(segment + 1) % v.len()]);
            match u {
                u if u <= 0.0 => [a, a],
                u if u >= 1.0 => [c, c],
                _ => [a.min(c), a.max(c)],
            }
        }
    };
    let places: Vec<[u32; 2]> = protection.balls.iter().map(on).collect();
    let mut wanted: Vec<u32> = places
        .iter()
        .filter(|e| e[0] == e[1])
        .map(|e| e[0])
        .collect();
    wanted.sort_unstable();
    wanted.dedup();
    let mut ring: Vec<Vec<u32>> = vec![Vec::new(); wanted.len()];
    let mut of_edge: std::collections::HashMap<[u32; 2], Vec<u32>> = places
        .iter()
        .filter(|e| e[0] != e[1])
        .map(|&e| (e, Vec::new()))
        .collect();
    for (t, tri) in surface.triangles.iter().enumerate() {
        for k in 0..3 {
            if let Ok(i) = wanted.binary_search(&tri[k]) {
                ring[i].push(t as u32);
            }
            let (a, c) = (tri[k], tri[(k + 1) % 3]);
            if let Some(list) = of_edge.get_mut(&[a.min(c), a.max(c)]) {
                list.push(t as u32);
            }
        }
    }
    let is_feature = |a: u32, c: u32| {
        let key = [a.min(c), a.max(c)];
        features
            .edges
            .binary_search_by_key(&key, |e| e.ends)
            .is_ok()
    };
    places
        .iter()
        .zip(ball_patches)
        .map(|(&[a, c], patches)| {
            // One representative triangle per sector.
            let reps: Vec<u32> = match a == c {
                false => of_edge[&[a, c]].clone(),
                true => {
                    let tris = &ring[wanted.binary_search(&a).unwrap_or(0)];
                    let mut class: Vec<usize> = (0..tris.len()).collect();
                    let root = |class: &[usize], mut i: usize| {
                        while class[i] != i {
                            i = class[i];
                        }
                        i
                    };
                    for i in 0..tris.len() {
                        for j in i + 1..tris.len() {
                            let [ti, tj] =
                                [tris[i], tris[j]].map(|t| surface.triangles[t as usize]);
                            let shared = ti.iter().find(|&&w| w != a && tj.contains(&w));
                            if let Some(&w) = shared {
                                if !is_feature(a, w) {
                                    let (ri, rj) = (root(&class, i), root(&class, j));
                                    class[ri] = rj;
                                }
                            }
                        }
                    }
                    (0..tris.len())
                        .filter(|&i| root(&class, i) == i)
                        .map(|i| tris[i])
                        .collect()
                }
            };
            patches
                .iter()
                .map(|&patch| {
                    reps.iter()
                        .filter(|&&t| triangle_patch[t as usize] == patch)
                        .count() as u32
                })
                .collect()
        })
        .collect()
}

/// Whether every edge of polyline `p` is sharp and nothing else (not a boundary, non-manifold
/// or user edge, which must be kept).
fn only_sharp(features: &Features, p: usize) -> bool {
    let line = &features.polylines[p];
    let v = &line.vertices;
    (0..line.edge_count()).all(|k| {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        let key = [a.min(b), a.max(b)];
        features
            .edges
            .binary_search_by_key(&key, |e| e.ends)
            .is_ok_and(|i| features.edges[i].kinds == features::kind::SHARP)
    })
}

/// `features` without the edges of the polylines `gone`, chained again (`features::chain`).
fn without_polylines(features: &Features, gone: &[usize]) -> Features {
    let mut gone: Vec<[u32; 2]> = gone
        .iter()
        .flat_map(|&p| {
            let v = &features.polylines[p].vertices;
            (0..features.polylines[p].edge_count()).map(move |k| {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                [a.min(b), a.max(b)]
            })
        })
        .collect();
    gone.sort_unstable();
    let edges: Vec<_> = features
        .edges
        .iter()
        .filter(|e| gone.binary_search(&e.ends).is_err())
        .copied()
        .collect();
    let (polylines, corners) = features::chain(&edges);
    Features {
        edges,
        polylines,
        corners,
        boundary_loops: features.boundary_loops,
    }
}

/// True when `x` lies in the closed ball of some centre in `centres` (radius² `weights`): a
/// weight-0 point there could be hidden, so the initial sample skips it.
pub fn inside_some_ball(x: DVec3, centres: &[DVec3], weights: &[f64]) -> bool {
    centres
        .iter()
        .zip(weights)
        .any(|(&c, &w)| (x - c).length_squared() <= w)
}

/// The report's feature figures of an output (`positions`, `triangles`, whose vertex `i` is
/// sample `samples[i]`).
pub fn feature_report(
    p: &RunProtection,
    params: &Params,
    r: &Refiner,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    samples: &[VertexId],
) -> FeatureReport {
    let on_feature: Vec<bool> = samples.iter().map(|&q| r.dt.weight(q) != 0.0).collect();
    let mut ratio = 0.0f64;
    for t in triangles {
        if t.iter().any(|&v| on_feature[v as usize]) {
            continue;
        }
        let [a, b, c] = t.map(|v| positions[v as usize]);
        let shortest = (b - a).length().min((c - b).length()).min((a - c).length());
        ratio = ratio.max(crate::geom::construct::tri_circumradius(a, b, c) / shortest);
    }
    let s = r.oracle.surface();
    let ground = features::Ground {
        positions: &s.positions,
        triangles: &s.triangles,
        features: &p.features,
    };
    FeatureReport {
        figures: features::FeatureFigures::measure(
            &ground,
            params.feature_angle,
            positions,
            triangles,
        ),
        broken_fans: broken_fans(p, r),
        protecting_balls: r.ball_vertices.len(),
        max_radius_edge_away: ratio,
        unprotected_edges: p.unprotected_edges,
        shrink_levels: p
            .shrink
            .iter()
            .enumerate()
            .filter(|(_, &l)| l > 0)
            .map(|(i, &l)| [i, l as usize])
            .collect(),
        shrink_rounds: p.rounds,
    }
}

/// The ball centres whose restricted facets are not [`fans_ok`].
fn broken_fans(p: &RunProtection, r: &Refiner) -> usize {
    // Each ball vertex's umbrella, from one pass over the table.
    let mut by_vertex: Vec<(VertexId, crate::restricted::DualHit)> = Vec::new();
    for f in r.duals.iter() {
        for &v in &f.vertices {
            if r.dt.weight(v) != 0.0 {
                by_vertex.push((v, *f));
            }
        }
    }
    by_vertex.sort_unstable_by_key(|e| (e.0, e.1.vertices));
    let mut umbrella = Vec::new();
    r.ball_vertices
        .iter()
        .filter(|&&v| {
            let start = by_vertex.partition_point(|e| e.0 < v);
            let end = by_vertex.partition_point(|e| e.0 <= v);
            umbrella.clear();
            umbrella.extend(by_vertex[start..end].iter().map(|e| e.1));
            !fans_ok(p, r, v, &umbrella)
        })
        .count()
}

/// The per-patch half of Disk at a ball centre `q` (DelPSC's topological ball property per
/// patch), given its umbrella `facets`: on every patch the ball borders, the facets of that
/// patch (a facet's patch is that of the triangle of G its dual meets) have link edges (the
/// edges opposite `q`) that form disjoint simple paths and cycles, every path ending at two
/// ball centres (the feature edges to the neighbouring balls bound it), no more of them than
/// the patch has sectors at the centre in G ([`RunProtection::ball_sectors`]: a patch meeting
/// a corner in two wedges has two fans there; two fans sharing their ends, where the patch
/// lies on both sides of the feature — a crease fading out — make one cycle), and none when
/// it has none. True at a sample that is no ball: per-patch VEdge puts all its facets in its
/// own patch, and Disk makes them a disk.
pub fn fans_ok(
    p: &RunProtection,
    r: &Refiner,
    q: VertexId,
    facets: &[crate::restricted::DualHit],
) -> bool {
    let Some(&ball) = r.ball_of.get(q as usize).filter(|&&b| b != u32::MAX) else {
        return true;
    };
    let ball = ball as usize;
    let mut links: Vec<[VertexId; 2]> = Vec::new();
    let mut corners: Vec<VertexId> = Vec::new();
    p.ball_patches[ball]
        .iter()
        .zip(&p.ball_sectors[ball])
        .all(|(&patch, &sectors)| {
            links.clear();
            for f in facets {
                if p.triangle_patch[f.triangle as usize] == patch {
                    let mut it = f.vertices.iter().copied().filter(|&v| v != q);
                    if let (Some(a), Some(b)) = (it.next(), it.next()) {
                        links.push([a, b]);
                    }
                }
            }
            if links.is_empty() {
                return sectors == 0;
            }
            corners.clear();
            corners.extend(links.iter().flatten());
            corners.sort_unstable();
            corners.dedup();
            // Degrees at most 2, and the ends (degree 1) ball centres.
            let mut degree = vec![0u8; corners.len()];
            let slot = |v: VertexId| corners.binary_search(&v).unwrap_or(0);
            for l in &links {
                for &v in l {
                    degree[slot(v)] += 1;
                }
            }
            let simple = corners
                .iter()
                .zip(&degree)
                .all(|(&v, &d)| d == 2 || (d == 1 && r.dt.weight(v) != 0.0));
            // Components: each path has one vertex more than edges, each cycle as many.
            let mut class: Vec<usize> = (0..corners.len()).collect();
            let root = |class: &[usize], mut i: usize| {
                while class[i] != i {
                    i = class[i];
                }
                i
            };
            for l in &links {
                let (a, b) = (root(&class, slot(l[0])), root(&class, slot(l[1])));
                class[a] = b;
            }
            let components = (0..corners.len()).filter(|&i| root(&class, i) == i).count();
            simple && components <= sectors as usize
        })
}
