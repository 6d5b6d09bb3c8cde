//! A dense run: the bunny with a size cap of 1/175 of its diagonal (about 18,400 samples, far
//! finer than the model's 4,968 facets). Before the duals of nearly flat tetrahedra were solved
//! in the facet's frame, this run did not converge (85 points refused as too close, a triangle
//! with radius-edge ratio 1.18 above 1 + 8λ). Native only: it takes several seconds.

#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::Params;

#[test]
fn bunny_at_a_cap_of_a_175th_of_the_diagonal_converges_with_its_topology() {
    let g = oracle(include_str!("data/bunny.obj"));
    let p = Params {
        max_radius: Some(g.surface().bbox.diagonal() / 175.0),
        ..Params::default()
    };
    let out = remesh_checked(&g, &p);
    let r = &out.report;
    assert!(r.converged, "{}: {:?}", r.stop_reason, r.skipped);
    assert!(r.topology.preserved);
    assert_eq!(r.skipped.too_close, 0);
    assert!(r.samples > 15_000, "{} samples", r.samples);
    assert!(r.quality.min_angle_deg > 25.0);
}
