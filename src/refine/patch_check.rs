//! The per-patch topological ball property of a protected output, checked from scratch
//! (`refine::verify` on a converged protected run; the tests call it directly too): the
//! property `refine::topology` refines for (Cheng–Dey–Ramos 2007, DelPSC 2009), evaluated
//! on a regular triangulation rebuilt from the output's weighted vertices.
//!
//! For every vertex `p` of the triangulation:
//! - every patch `σ` of G that the power cell `V_p` meets, meets it in a 2-ball
//!   (`W_σ = V_p ∩ σ` connected with `χ = 1`, `surface::patch_pieces`);
//! - every feature polyline meets `V_p` in at most one piece (a 1-ball);
//! - no power facet of `V_p` meets a patch in a closed cycle. The facets are clipped only
//!   where such a cycle is possible (the argument of `refine::topology`'s module docs): where
//!   some `W_σ` neither reaches `σ`'s boundary nor holds the dual point of a restricted facet
//!   through `p` whose dual meets `σ`.

use super::state::{clip_cell_of, clip_facet_of, CellScratch, FacetBuffers};
use crate::delaunay::{Delaunay, VertexId, INFINITE};
use crate::surface::{ClipScratch, PatchTable, SurfaceOracle};
use std::sync::Arc;

/// Checks the per-patch topological ball property at every vertex of `dt` (module docs).
/// `restricted` lists the restricted facets of `dt` (vertex ids, any order) with the
/// triangle of G their dual meets. `Err` names the first vertex and the condition that
/// fails there.
pub fn check_patch_topology(
    oracle: &SurfaceOracle,
    dt: &Delaunay,
    table: &Arc<PatchTable>,
    restricted: &[([VertexId; 3], u32)],
) -> Result<(), String> {
    // Per vertex, the patches of the duals of its restricted facets.
    let mut anchors: Vec<(VertexId, u32)> = restricted
        .iter()
        .flat_map(|&(vs, t)| vs.map(|v| (v, table.triangle_patch[t as usize])))
        .collect();
    anchors.sort_unstable();
    anchors.dedup();
    let mut cells = CellScratch::with_patches(Some(table.clone()));
    let mut facet_scratch = ClipScratch {
        patch_table: Some(table.clone()),
        ..ClipScratch::default()
    };
    let (mut ring, mut points, mut star) = (Vec::new(), Vec::new(), Vec::new());
    let mut star_scratch = crate::delaunay::StarScratch::reused();
    for p in 1..=dt.num_vertices() as VertexId {
        if dt.is_hidden(p) {
            continue;
        }
        let x = dt.position(p);
        let (cell, _) = clip_cell_of(dt, oracle, p, None, &mut cells, &mut |t| dt.dual_center(t));
        if let Some(bad) = cell.patches.iter().find(|w| !w.is_disk()) {
            return Err(format!(
                "vertex {p} at {x}: its power cell meets patch {} of G in {} component(s) \
                 with Euler characteristic {}, not a 2-ball",
                bad.patch, bad.components, bad.euler
            ));
        }
        if cell.polyline_pieces.0 > 1 {
            return Err(format!(
                "vertex {p} at {x}: its power cell meets feature polyline {} in {} pieces, \
                 not a 1-ball",
                cell.polyline_pieces.1, cell.polyline_pieces.0
            ));
        }
        let anchored = |patch: u32| anchors.binary_search(&(p, patch)).is_ok();
        if cell
            .patches
            .iter()
            .all(|w| w.reaches_cut || anchored(w.patch))
        {
            continue;
        }
        dt.star_into(p, &mut star_scratch, &mut star);
        let mut edges: Vec<(u32, VertexId)> = Vec::new();
        for &t in &star {
            for v in dt.tet_vertices(t) {
                if v != p && v != INFINITE && !edges.iter().any(|&(_, u)| u == v) {
                    edges.push((t, v));
                }
            }
        }
        for (t, v) in edges {
            let buffers = FacetBuffers {
                ring: &mut ring,
                points: &mut points,
                scratch: &mut facet_scratch,
            };
            let clip = clip_facet_of(dt, oracle, [t, p, v], buffers, &mut |r| dt.dual_center(r));
            if clip.patch_cycles > 0 {
                return Err(format!(
                    "vertex {p} at {x}: the power facet of edge ({p}, {v}) meets a patch of G \
                     in a closed cycle, not a 1-ball"
                ));
            }
        }
    }
    Ok(())
}
