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
//!
//! # Per patch, with feature protection
//! Once protecting balls are in the triangulation (`refine::protection`), FCycle and VCell
//! test the *topological ball property per patch* of Cheng–Dey–Ramos (SODA 2007) and DelPSC
//! (Dey–Levine 2009) instead of the paper's tests on G as a whole (the refiner's clips cut
//! `W` and `F ∩ G` into patches, `surface::patch_pieces`; the labelling is
//! `features::patch_labels`):
//!
//! - **VCell per patch**: for every patch `σ` that `V_q` meets, `W_σ = V_q ∩ σ` is a 2-ball
//!   (connected, `χ = 1`); else the point of `W_σ` furthest from `q` is inserted (Lemma 14
//!   on the patch; a point inside `q`'s ball — `q` a ball centre — is replaced or refused by
//!   the driver as for every test). And every feature polyline `γ` meets `V_q` in at most one
//!   piece (a 1-ball): a point of `γ` lies in a ball, so `γ ∩ V_q` is decided by the balls
//!   alone (a weight-0 cell never holds one), no insertion of a weight-0 point can change it,
//!   and a failure is left bad with no point (the balls would have to be refined, DelPSC's
//!   ball shrinking).
//! - **FCycle per patch**: no facet `F` of `V_q` meets a patch `σ` in a closed cycle; else the
//!   crossing of G's edges with `F` furthest from `q` on such a cycle is inserted (Lemma 12 on
//!   the patch). The facets are clipped only when a cycle is possible: a cycle of `F ∩ σ`
//!   is a whole boundary component of `W_σ` that meets no power edge and not `σ`'s boundary
//!   (a polyline, where `σ` ends). So when every `W_σ` is a 2-ball (one boundary) that
//!   reaches `σ`'s boundary or holds the dual point of a restricted facet through `q` of
//!   patch `σ`, no facet holds a cycle. A facet meeting `σ` in two or more intervals is left
//!   to Disk, as in the paper (Lemma 10): their ends are power edges, so an edge of the
//!   restricted triangulation has more than two triangles of `σ` and the per-patch fans of
//!   `protection::fans_ok` (or `is_disk` at a weight-0 sample) fail.
//!
//! At a weight-0 sample `V_q` holds no point of a polyline, so each component of `W` lies in
//! one patch; when `W` is one disk the per-patch tests are the paper's. Without balls (no
//! features, or `--features` on a smooth model) the paper's tests run unchanged.

use super::state::{Outcome, Refiner};
use crate::delaunay::{VertexId, INFINITE};
use crate::restricted::umbrella::{is_disk, is_half_disk};
use crate::restricted::DualHit;
use crate::surface::{FacetClip, PatchTable};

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

/// FCycle at `q` (per patch with a patch table, module docs).
pub fn fcycle(r: &mut Refiner, q: VertexId) -> Outcome {
    if let Some(table) = r.patch_table().cloned() {
        return fcycle_per_patch(r, q, &table);
    }
    let cell = r.cell(q);
    // A connected W with Euler characteristic 1 is a disk (2 - 2g - b = 1 forces g = 0, b = 1).
    if cell.empty || (cell.components == 1 && cell.euler() == 1) {
        return Outcome::Pass;
    }
    first_facet_cycle(r, q, |clip| {
        (clip.cycles > 0).then_some(clip.furthest_on_cycle)
    })
}

/// FCycle's search over the facets of `V_q`: the first facet (in the order of `q`'s star)
/// where `cycle` finds a cycle — it returns the cycle's furthest point of G, if any — is
/// answered by that point or else the facet's furthest point of G; `Pass` if none has one.
fn first_facet_cycle(
    r: &mut Refiner,
    q: VertexId,
    cycle: impl Fn(&FacetClip) -> Option<Option<(crate::geom::DVec3, u32)>>,
) -> Outcome {
    let site = r.position(q);
    for (t, p) in star_edges(r, q) {
        let clip = r.facet(t, q, p);
        if let Some(on_cycle) = cycle(&clip) {
            return match on_cycle.or(clip.furthest) {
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

/// VCell at `q` (per patch with a patch table, module docs).
pub fn vcell(r: &mut Refiner, q: VertexId) -> Outcome {
    if let Some(table) = r.patch_table().cloned() {
        return vcell_per_patch(r, q, &table);
    }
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

/// The Delaunay edges `(q, p)` of `q`, each with one tetrahedron holding it (in the order of
/// `q`'s star).
fn star_edges(r: &mut Refiner, q: VertexId) -> Vec<(u32, VertexId)> {
    let mut edges: Vec<(u32, VertexId)> = Vec::new();
    r.star(q);
    for &t in &r.tets {
        for p in r.dt.tet_vertices(t) {
            if p != q && p != INFINITE && !edges.iter().any(|&(_, x)| x == p) {
                edges.push((t, p));
            }
        }
    }
    edges
}

/// FCycle per patch (module docs): the facets of `V_q` are clipped unless every `W_σ` is a
/// 2-ball that reaches `σ`'s boundary or holds the dual point of a restricted facet of `σ`
/// through `q`.
fn fcycle_per_patch(r: &mut Refiner, q: VertexId, table: &PatchTable) -> Outcome {
    let cell = r.cell(q);
    if cell.empty {
        return Outcome::Pass;
    }
    // A weight-0 sample's W lies in its own patch when it is one disk: the paper's skip
    // (Disk passed, so its umbrella is a non-empty disk, of its patch by per-patch VEdge).
    if let [only] = cell.patches.as_slice() {
        if only.is_disk() && r.dt.weight(q) == 0.0 {
            return Outcome::Pass;
        }
    }
    if cell.patches.iter().all(|p| p.is_disk()) {
        let mut facets = Vec::new();
        if cell.patches.iter().any(|p| !p.reaches_cut) {
            r.umbrella(q, &mut facets);
        }
        let anchored = |patch: u32| {
            facets
                .iter()
                .any(|f| table.triangle_patch[f.triangle as usize] == patch)
        };
        if cell
            .patches
            .iter()
            .all(|p| p.reaches_cut || anchored(p.patch))
        {
            return Outcome::Pass;
        }
    }
    first_facet_cycle(r, q, |clip| {
        (clip.patch_cycles > 0).then_some(clip.furthest_on_patch_cycle)
    })
}

/// VCell per patch (module docs): a feature polyline cut into two or more pieces by `V_q` is
/// left bad with no point; else the first patch `σ` whose `W_σ` is not a 2-ball gets the
/// point of `W_σ` furthest from `q`.
fn vcell_per_patch(r: &mut Refiner, q: VertexId, table: &PatchTable) -> Outcome {
    let cell = r.cell(q);
    if cell.patches.is_empty() {
        return furthest_of_cell(r, q);
    }
    if cell.polyline_pieces.0 > 1 {
        return Outcome::NoPoint;
    }
    let Some(bad) = cell.patches.iter().find(|p| !p.is_disk()) else {
        return Outcome::Pass;
    };
    // W_σ alone: the cell clipped among the triangles of σ that met it.
    let candidates: Vec<u32> = r.meeting[q as usize]
        .iter()
        .flatten()
        .copied()
        .filter(|&t| table.triangle_patch[t as usize] == bad.patch)
        .collect();
    let dt = &r.dt;
    let mut scratch = super::state::CellScratch::default();
    let (piece, _) =
        super::state::clip_cell_of(dt, r.oracle, q, Some(candidates), &mut scratch, &mut |t| {
            dt.dual_center(t)
        });
    match piece.furthest {
        Some((point, triangle)) => Outcome::Insert {
            point,
            triangle,
            size: piece.furthest_dist,
        },
        None => Outcome::NoPoint,
    }
}

/// The patch table of a protection (`surface::patch_pieces`): the patches of G's triangles
/// (`features::patch_labels`, as `RunProtection::triangle_patch`) and its feature polylines.
pub fn patch_table(
    surface: &crate::surface::Surface,
    p: &super::protection::RunProtection,
) -> PatchTable {
    let polylines: Vec<(&[u32], bool)> = p
        .features
        .polylines
        .iter()
        .map(|l| (l.vertices.as_slice(), l.closed))
        .collect();
    PatchTable::new(surface, p.triangle_patch.clone(), &polylines)
}
