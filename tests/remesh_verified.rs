//! A dense run passes `refine::verify` (through `common::remesh_checked`): most insertions come
//! from the size cap in GeomRecov, where the cell clips (FCycle, VCell) are served after the
//! geometry criteria (`refine::queues`). The guarantee rests on the final state, which is
//! checked from scratch, not on the order the tests ran in. Native only (a dense run).
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::Params;

#[test]
fn dense_capped_output_passes_verify_from_scratch() {
    let g = oracle(include_str!("data/bunny.obj"));
    let diag = g.surface().bbox.diagonal();
    let params = Params {
        max_radius: Some(diag / 60.0),
        ..Params::default()
    };
    let out = remesh_checked(&g, &params);
    let r = &out.report;
    assert!(r.converged && r.topology.preserved, "{}", r.stop_reason);
    assert!(
        r.insertions.max_radius > 0 && r.output_vertices > 3_000,
        "{r:?}"
    );
}
