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
//! left as it is (`Refusal::InsideBall`, counted in `skipped.insideBall`): the refinement of
//! the balls themselves (DelPSC's ball shrinking) is not done. A point that does not come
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
    /// Per ball, whether its centre is on the boundary of an open G (on a boundary edge, or a
    /// corner with one): its umbrella is a half-disk there, not a disk (`topology::disk`).
    pub ball_on_boundary: Vec<bool>,
}

/// Detects G's features at `params.feature_angle` and protects them with balls sized by
/// `sizing` (module docs). Errors as [`features::protect()`] (`ProtectionFailed`,
/// `ProtectionTooDense`).
pub fn protect_surface(
    surface: &Surface,
    params: &Params,
    sizing: &SizingField,
) -> Result<RunProtection, FeatureError> {
    let options = FeatureOptions {
        angle: params.feature_angle,
    };
    let features = features::detect(&surface.positions, &surface.triangles, &[], &options)?;
    let h = &sizing.vertex;
    // 12λ·min(s, 1): a target search's loose first scales (`refine::target`, where a
    // distance bound sets the density) must not make the balls coarser than a default run's.
    let scale = 12.0 * params.lambda * params.size_scale.min(1.0);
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
    let protect_params = ProtectParams {
        max_radius: params.max_radius.unwrap_or(f64::INFINITY),
        max_balls: crate::features::INFO_BALLS + 4 * features.edges.len(),
        ..ProtectParams::default()
    };
    let protection = features::protect(
        &surface.positions,
        &surface.triangles,
        &features,
        &protect_params,
        Some(&size),
    )?;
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
    let ball_patches = protection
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
        ball_on_boundary,
    })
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
/// patch (a facet's patch is that of the triangle of G its dual meets) form one fan — their
/// link edges a single path — whose two ends are ball centres (the feature edges to the
/// neighbouring balls bound it), or one whole disk where the patch lies on both sides of the
/// feature (a crease fading out inside a patch). True at a sample that is no ball: per-patch
/// VEdge puts all its facets in its own patch, and Disk makes them a disk.
pub fn fans_ok(
    p: &RunProtection,
    r: &Refiner,
    q: VertexId,
    facets: &[crate::restricted::DualHit],
) -> bool {
    let Some(&ball) = r.ball_of.get(q as usize).filter(|&&b| b != u32::MAX) else {
        return true;
    };
    let mut corners: Vec<VertexId> = Vec::new();
    p.ball_patches[ball as usize].iter().all(|&patch| {
        corners.clear();
        for f in facets {
            if p.triangle_patch[f.triangle as usize] == patch {
                corners.extend(f.vertices.iter().filter(|&&v| v != q));
            }
        }
        corners.sort_unstable();
        // Each facet gives two corners; a path of e edges has e + 1 vertices, its two ends
        // used once and the others twice; a cycle has e vertices, each used twice.
        let edges = corners.len() / 2;
        let (mut distinct, mut ends) = (0, Vec::new());
        for run in corners.chunk_by(|a, b| a == b) {
            distinct += 1;
            match run.len() {
                1 => ends.push(run[0]),
                2 => {}
                _ => return false,
            }
        }
        let fan =
            distinct == edges + 1 && ends.len() == 2 && ends.iter().all(|&u| r.dt.weight(u) != 0.0);
        edges > 0 && (fan || (distinct == edges && ends.is_empty()))
    })
}
