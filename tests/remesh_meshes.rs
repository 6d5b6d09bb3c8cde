//! The remesher on real closed meshes: the output is a closed oriented 2-manifold of the input's
//! topology, its vertices lie on G, it equals the restricted Delaunay triangulation recomputed
//! from scratch with every dual meeting G once, and it meets the paper's bounds when converged.

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::{Params, Phase};

fn params(lambda: f64) -> Params {
    Params {
        lambda,
        max_vertices: 40_000,
        ..Params::default()
    }
}

fn assert_converged_and_preserved(out: &delaunay_remesh::Remeshed) {
    let r = &out.report;
    assert!(r.converged, "did not converge: {r:#?}");
    assert!(
        r.topology.preserved,
        "topology not preserved: {:#?}",
        r.topology
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn spot_coarse_converges_with_bounds() {
    let g = oracle(include_str!("data/spot.obj"));
    let out = remesh_checked(&g, &params(0.08));
    assert_converged_and_preserved(&out);
    assert!(out.report.quality.max_radius_edge <= 1.0 + 8.0 * 0.08 + 1e-9);
    let h = out
        .report
        .quality
        .hausdorff_relative
        .expect("measured for a closed output");
    assert!(h > 0.0 && h < 0.2, "Hausdorff distance {h} of the diagonal");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bunny_at_the_papers_lambda() {
    let g = oracle(include_str!("data/bunny.obj"));
    let out = remesh_checked(&g, &params(0.02));
    assert_converged_and_preserved(&out);
    assert!(out.report.quality.min_angle_deg > 25.0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn quad_torus_keeps_its_handle() {
    let g = oracle(include_str!("data/quad_torus.obj"));
    let out = remesh_checked(&g, &params(0.05));
    assert_converged_and_preserved(&out);
    assert_eq!(out.report.topology.output.euler, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn two_spheres_stay_two_components() {
    let g = oracle(include_str!("data/two_spheres.obj"));
    let out = remesh_checked(&g, &params(0.06));
    assert_converged_and_preserved(&out);
    assert_eq!(out.report.topology.output.components, 2);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn spot_quadrangulated_polygons_are_handled() {
    let g = oracle(include_str!("data/spot_quadrangulated.obj"));
    let out = remesh_checked(&g, &params(0.08));
    assert_converged_and_preserved(&out);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn intermediate_phases_are_manifold_then_homeomorphic() {
    let g = oracle(include_str!("data/bunny.obj"));
    let manifold = remesh_checked(
        &g,
        &Params {
            stop_after: Phase::Manifold,
            ..params(0.02)
        },
    );
    assert!(manifold.report.converged);
    assert!(manifold.report.topology.output.manifold);
    let topo = remesh_checked(
        &g,
        &Params {
            stop_after: Phase::Topology,
            ..params(0.02)
        },
    );
    assert_converged_and_preserved(&topo);
    let full = remesh_checked(&g, &params(0.06));
    // Geometry refines further: more vertices than topology alone needs.
    assert!(full.report.output_vertices > topo.report.output_vertices);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn smaller_lambda_means_denser_output() {
    let g = oracle(include_str!("data/bunny.obj"));
    let coarse = remesh_checked(&g, &params(0.12));
    let fine = remesh_checked(&g, &params(0.04));
    assert!(fine.report.output_vertices > 2 * coarse.report.output_vertices);
    let h = |r: &delaunay_remesh::Remeshed| r.report.quality.hausdorff_relative.unwrap();
    assert!(h(&fine) < h(&coarse), "{} !< {}", h(&fine), h(&coarse));
}
