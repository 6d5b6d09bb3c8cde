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
    let mut c = Checker::new(table, restricted);
    for p in 1..=dt.num_vertices() as VertexId {
        if !dt.is_hidden(p) {
            c.at(oracle, dt, p)?;
        }
    }
    Ok(())
}

/// [`check_patch_topology`] at the vertex `p` of `dt` alone.
pub fn check_patch_topology_at(
    oracle: &SurfaceOracle,
    dt: &Delaunay,
    table: &Arc<PatchTable>,
    restricted: &[([VertexId; 3], u32)],
    p: VertexId,
) -> Result<(), String> {
    Checker::new(table, restricted).at(oracle, dt, p)
}

/// The buffers of the checks, and per vertex the patches of its restricted facets' duals.
struct Checker {
    anchors: Vec<(VertexId, u32)>,
    cells: CellScratch,
    facet_scratch: ClipScratch,
    ring: Vec<crate::delaunay::TetId>,
    points: Vec<crate::geom::DVec3>,
    star: Vec<crate::delaunay::TetId>,
    star_scratch: crate::delaunay::StarScratch,
}

impl Checker {
    fn new(table: &Arc<PatchTable>, restricted: &[([VertexId; 3], u32)]) -> Checker {
        let mut anchors: Vec<(VertexId, u32)> = restricted
            .iter()
            .flat_map(|&(vs, t)| vs.map(|v| (v, table.triangle_patch[t as usize])))
            .collect();
        anchors.sort_unstable();
        anchors.dedup();
        let facet_scratch = ClipScratch {
            patch_table: Some(table.clone()),
            ..ClipScratch::default()
        };
        Checker {
            anchors,
            cells: CellScratch::with_patches(Some(table.clone())),
            facet_scratch,
            ring: Vec::new(),
            points: Vec::new(),
            star: Vec::new(),
            star_scratch: crate::delaunay::StarScratch::reused(),
        }
    }

    fn at(&mut self, oracle: &SurfaceOracle, dt: &Delaunay, p: VertexId) -> Result<(), String> {
        let x = dt.position(p);
        let (cell, _) = clip_cell_of(dt, oracle, p, None, &mut self.cells, &mut |t| {
            dt.dual_center(t)
        });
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
        let anchors = &self.anchors;
        let anchored = |patch: u32| anchors.binary_search(&(p, patch)).is_ok();
        if cell
            .patches
            .iter()
            .all(|w| w.reaches_cut || anchored(w.patch))
        {
            return Ok(());
        }
        dt.star_into(p, &mut self.star_scratch, &mut self.star);
        let mut edges: Vec<(u32, VertexId)> = Vec::new();
        for &t in &self.star {
            for v in dt.tet_vertices(t) {
                if v != p && v != INFINITE && !edges.iter().any(|&(_, u)| u == v) {
                    edges.push((t, v));
                }
            }
        }
        for (t, v) in edges {
            let buffers = FacetBuffers {
                ring: &mut self.ring,
                points: &mut self.points,
                scratch: &mut self.facet_scratch,
            };
            let clip = clip_facet_of(dt, oracle, [t, p, v], buffers, &mut |r| dt.dual_center(r));
            if clip.patch_cycles > 0 {
                return Err(format!(
                    "vertex {p} at {x}: the power facet of edge ({p}, {v}) meets a patch of G \
                     in a closed cycle, not a 1-ball"
                ));
            }
        }
        Ok(())
    }
}
