//! The topology tests of MfldRecov and TopoRecov (Dey–Li–Ray sections 2.1 and 2.2): VEdge,
//! Disk, FCycle and VCell, each evaluated at one sample `q`.
//!
//! - **VEdge**: a Voronoi edge of `V_q` (the dual of a facet through `q`) meets G tangentially or
//!   at two or more points: insert the intersection furthest from `q` (Lemma 9 bounds its
//!   distance from below).
//! - **Disk**: the umbrella `Δt_q` is not a topological disk: insert the point of `G ∩ V_q`
//!   furthest from `q` (Lemmas 10, 11, 13).
//! - **FCycle**: a Voronoi facet `F ⊂ V_q` meets G in a closed cycle: insert the point of the
//!   cycle furthest from `q` (Lemma 12).
//! - **VCell**: `#v - #e + #g ≠ 1` for `W = G ∩ V_q`: insert the point of W furthest from `q`
//!   (Lemma 14).
//!
//! FCycle is only evaluated facet by facet when it can fail: a cycle of `F ∩ G` inside a facet
//! of `V_q` is a whole boundary component of `W` that meets no Voronoi edge. When the clip of
//! the cell reports that `W` is connected with Euler characteristic 1, W is a disk (for a
//! connected orientable surface `χ = 2 - 2g - b = 1` forces `g = 0`, `b = 1`); since Disk passed
//! at `q` before (its queue has priority), the umbrella is a non-empty disk, so W's single
//! boundary cycle meets Voronoi edges and no facet can hold a cycle: the per-facet clipping is
//! skipped. The order of the tests is unchanged.

use super::state::{Outcome, Refiner};
use crate::delaunay::{VertexId, INFINITE};
use crate::restricted::umbrella::{is_disk, is_half_disk};
use crate::restricted::DualHit;

/// VEdge at `q`, given its umbrella `facets` ([`Refiner::umbrella`]). With feature
/// protection, per patch (DelPSC): a restricted facet belongs to the patch its dual meets,
/// and fails when one of its vertices is not on that patch's closure
/// ([`Refiner::on_patch`]); its dual point is inserted as for a dual meeting G twice.
pub fn vedge(r: &Refiner, q: VertexId, facets: &[DualHit]) -> Outcome {
    let site = r.position(q);
    let bad = |f: &&DualHit| {
        !f.is_simple()
            || (r.protection.is_some() && {
                let patch = r
                    .protection
                    .as_ref()
                    .map_or(0, |p| p.triangle_patch[f.triangle as usize]);
                f.vertices.iter().any(|&v| !r.on_patch(v, patch))
            })
    };
    match facets.iter().find(bad) {
        Some(f) => Outcome::Insert {
            point: f.point,
            triangle: f.triangle,
            size: (f.point - site).length(),
        },
        None => Outcome::Pass,
    }
}

/// Disk at `q`, given its umbrella `facets` ([`Refiner::umbrella`]).
pub fn disk(
    r: &mut Refiner,
    q: VertexId,
    facets: &[DualHit],
    link: &mut Vec<(VertexId, VertexId)>,
) -> Outcome {
    // At a ball centre on the boundary of an open G the umbrella is a half-disk (its link a
    // path between the two neighbouring boundary balls, checked per patch by `fans_ok`).
    let on_boundary = |r: &Refiner| {
        r.protection.as_ref().is_some_and(|p| {
            r.ball_of
                .get(q as usize)
                .is_some_and(|&b| b != u32::MAX && p.ball_on_boundary[b as usize])
        })
    };
    let ok = match on_boundary(r) {
        true => is_half_disk(q, facets),
        false => is_disk(q, facets, link),
    };
    if !ok {
        return furthest_of_cell(r, q);
    }
    // Feature protection: per patch at a ball centre (`refine::protection::fans_ok`).
    match &r.protection {
        Some(p) if !super::protection::fans_ok(p, r, q, facets) => match outside_point(r, facets) {
            Some((point, triangle, size)) => Outcome::Insert {
                point,
                triangle,
                size,
            },
            None => Outcome::NoPoint,
        },
        _ => Outcome::Pass,
    }
}

/// The dual point of the umbrella facet with a weight-0 corner whose surface power ball is
/// largest, with its triangle and that radius: a point outside every ball
/// (`refine::protection`), the refinement's answer at a ball centre whose test asks for a
/// point inside its ball or whose per-patch fans are wrong.
pub fn outside_point(r: &Refiner, facets: &[DualHit]) -> Option<(crate::geom::DVec3, u32, f64)> {
    facets
        .iter()
        .filter_map(|f| {
            let v = *f.vertices.iter().find(|&&v| r.dt.weight(v) == 0.0)?;
            Some((f.point, f.triangle, (f.point - r.position(v)).length()))
        })
        .max_by(|a, b| a.2.total_cmp(&b.2))
}

/// FCycle at `q`.
pub fn fcycle(r: &mut Refiner, q: VertexId) -> Outcome {
    let cell = r.cell(q);
    // A connected W with Euler characteristic 1 is a disk (2 - 2g - b = 1 forces g = 0, b = 1).
    if cell.empty || (cell.components == 1 && cell.euler() == 1) {
        return Outcome::Pass;
    }
    // One tetrahedron per Delaunay edge (q, p).
    let mut edges: Vec<(u32, VertexId)> = Vec::new();
    r.star(q);
    for &t in &r.tets {
        for p in r.dt.tet_vertices(t) {
            if p != q && p != INFINITE && !edges.iter().any(|&(_, x)| x == p) {
                edges.push((t, p));
            }
        }
    }
    let site = r.position(q);
    for (t, p) in edges {
        let clip = r.facet(t, q, p);
        if clip.cycles > 0 {
            return match clip.furthest_on_cycle.or(clip.furthest) {
                Some((point, triangle)) => Outcome::Insert {
                    point,
                    triangle,
                    size: (point - site).length(),
                },
                None => Outcome::NoPoint,
            };
        }
    }
    Outcome::Pass
}

/// VCell at `q`.
pub fn vcell(r: &mut Refiner, q: VertexId) -> Outcome {
    let cell = r.cell(q);
    if cell.euler() == 1 {
        return Outcome::Pass;
    }
    furthest_of_cell(r, q)
}

fn furthest_of_cell(r: &mut Refiner, q: VertexId) -> Outcome {
    let cell = r.cell(q);
    match cell.furthest {
        Some((point, triangle)) => Outcome::Insert {
            point,
            triangle,
            size: cell.furthest_dist,
        },
        None => Outcome::NoPoint,
    }
}
