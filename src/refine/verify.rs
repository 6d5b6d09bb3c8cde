//! Invariant checks of a result, independent of the incremental bookkeeping that produced it —
//! the remesher's `sanity_check()`, called by the tests.
//!
//! The restricted Delaunay triangulation of the output vertices is recomputed from scratch (a
//! fresh tetrahedralization, every facet's dual intersected with G) and compared with T as a set
//! of triangles; for a converged run every dual must meet G exactly once and transversally, T
//! must be a closed, consistently oriented 2-manifold with G's components and Euler
//! characteristic, and every triangle must meet the radius-edge bound.

use super::{Params, Phase, Remeshed};
use crate::delaunay::Delaunay;
use crate::quality::topology;
use crate::restricted::DualTable;
use crate::surface::SurfaceOracle;

/// The restricted triangles of the Delaunay tetrahedralization of `points` (indices into
/// `points`), each with the number of crossings and whether its dual touches G, computed from
/// scratch.
pub fn restricted_from_scratch(
    oracle: &SurfaceOracle,
    points: &[crate::geom::DVec3],
) -> Result<Vec<([u32; 3], u8, bool)>, String> {
    let (dt, ids) = Delaunay::from_points(points);
    let mut index = vec![u32::MAX; dt.num_vertices() + 1];
    for (i, id) in ids.iter().enumerate() {
        let id = id.as_ref().map_err(|e| format!("output vertex {i}: {e}"))?;
        index[*id as usize] = i as u32;
    }
    let tets: Vec<_> = dt.tets().collect();
    let mut table = DualTable::new();
    table.add_created(&dt, oracle, &tets);
    let mut out: Vec<_> = table
        .iter()
        .map(|f| {
            let mut t = f.vertices.map(|v| index[v as usize]);
            t.sort_unstable();
            (t, f.crossings, f.touch)
        })
        .collect();
    out.sort_unstable();
    Ok(out)
}

/// Checks the guarantees of a run (see the module docs); `Err` says the first one that fails.
pub fn verify(oracle: &SurfaceOracle, params: &Params, out: &Remeshed) -> Result<(), String> {
    let report = &out.report;
    let topo = topology(out.positions.len(), &out.triangles);
    if !report.converged {
        return Ok(());
    }
    let input = topology(
        oracle.surface().positions.len(),
        &oracle.surface().triangles,
    );
    if !(topo.closed && topo.manifold && topo.oriented) {
        return Err(format!(
            "output is not a closed oriented manifold: {topo:?}"
        ));
    }
    if params.stop_after >= Phase::Topology && !topo.same_surface_as(&input) {
        return Err(format!(
            "output topology {topo:?} differs from input {input:?}"
        ));
    }
    let scratch = restricted_from_scratch(oracle, &out.positions)?;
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
    let theirs: Vec<[u32; 3]> = scratch.iter().map(|x| x.0).collect();
    if ours != theirs {
        return Err(format!(
            "incremental restricted triangulation ({} triangles) differs from the one computed \
             from scratch ({} triangles)",
            ours.len(),
            theirs.len()
        ));
    }
    if let Some(bad) = scratch.iter().find(|x| x.1 != 1 || x.2) {
        return Err(format!(
            "the dual of output triangle {:?} meets G {} times (touch: {})",
            bad.0, bad.1, bad.2
        ));
    }
    if params.stop_after == Phase::Geometry {
        let q = &report.quality;
        if q.max_radius_edge > params.radius_edge_bound() * (1.0 + 1e-9) {
            return Err(format!(
                "radius-edge ratio {} exceeds 1 + 8λ = {}",
                q.max_radius_edge,
                params.radius_edge_bound()
            ));
        }
        // With a target vertex count the run chose its own size scale (reported).
        let d = &report.density;
        let bound = match params.target_vertices {
            Some(_) => 12.0 * params.lambda * d.size_scale,
            None => params.pole_ratio_bound(),
        };
        if q.max_pole_ratio > bound * (1.0 + 1e-9) {
            return Err(format!(
                "r/h_q {} exceeds 12λ·s = {bound}",
                q.max_pole_ratio
            ));
        }
        if d.max_size_ratio > bound * (1.0 + 1e-9) {
            return Err(format!(
                "r/H {} exceeds 12λ·s = {bound} (sizing field)",
                d.max_size_ratio
            ));
        }
        if let (Some(bound), Some(dev)) = (d.max_distance, d.max_deviation) {
            if dev > bound * (1.0 + 1e-9) {
                return Err(format!("deviation {dev} from G exceeds the bound {bound}"));
            }
        }
    }
    Ok(())
}
