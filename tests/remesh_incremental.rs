//! The incremental bookkeeping of the refinement against recomputation from scratch: the cell
//! clips taken from cached candidate sets (cells only shrink) equal fresh BVH clips.

mod common;

use common::oracle;
use delaunay_remesh::geom::Aabb;
use delaunay_remesh::refine::{driver, Params, Report};
use delaunay_remesh::surface::ClipScratch;

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cached_cell_candidates_give_the_same_clip_as_the_bvh() {
    let g = oracle(include_str!("data/bunny.obj"));
    let params = Params {
        lambda: 0.05,
        ..Params::default()
    };
    let mut report = Report::default();
    let mut r = driver::run(&g, &params, &mut |_| true, &mut report);
    assert!(report.converged);
    let mut scratch = ClipScratch::default();
    let (mut tets, mut nbrs) = (Vec::new(), Vec::new());
    let n = r.dt.num_vertices() as u32;
    let mut compared = 0;
    for q in 1..=n {
        if r.meeting[q as usize].is_none() {
            continue;
        }
        r.cells[q as usize] = None;
        let cached = r.cell(q);
        r.dt.incident_tets(q, &mut tets);
        r.dt.vertex_neighbors(q, &mut nbrs);
        let pts: Vec<_> = nbrs.iter().map(|&v| r.dt.position(v)).collect();
        let cell_box = if tets.iter().any(|&t| r.dt.is_infinite(t)) {
            g.bounds()
        } else {
            Aabb::from_points(tets.iter().map(|&t| r.dt.circumcenter(t))).intersection(g.bounds())
        };
        let fresh = g.clip_cell(r.dt.position(q), &pts, cell_box, &mut scratch);
        assert_eq!(
            (
                cached.vertices,
                cached.edges,
                cached.triangles,
                cached.components
            ),
            (
                fresh.vertices,
                fresh.edges,
                fresh.triangles,
                fresh.components
            ),
            "sample {q}"
        );
        assert!((cached.furthest_dist - fresh.furthest_dist).abs() <= 1e-12);
        compared += 1;
    }
    assert!(
        compared > n / 2,
        "only {compared} of {n} samples had cached candidates"
    );
}
