//! `verify` runs on every output and catches a report that does not tell the truth: each
//! tampering below makes a correct result lie in one way, and `verify` must refuse it.

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::quality::topology;
use delaunay_remesh::refine::report::LeftBadSample;
use delaunay_remesh::refine::verify::verify;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::surface::SurfaceOracle;

fn refused(g: &SurfaceOracle, p: &Params, out: &Remeshed, what: &str) -> String {
    match verify(g, p, out) {
        Ok(()) => panic!("verify accepted a report that lies: {what}"),
        Err(e) => e,
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn verify_refuses_reports_that_lie() {
    let g = oracle(include_str!("data/bunny.obj"));
    let p = Params {
        lambda: 0.1,
        ..Params::default()
    };
    let good = remesh_checked(&g, &p);
    assert!(good.report.converged && good.report.topology.preserved);

    let mut out = good.clone();
    out.report.topology.preserved = !out.report.topology.preserved;
    refused(&g, &p, &out, "preserved flipped");

    let mut out = good.clone();
    out.report.quality.min_angle_deg += 1.0;
    refused(&g, &p, &out, "a better min angle");

    let mut out = good.clone();
    out.report.converged = false;
    out.report.stop_reason = "bad elements left (see skipped)".into();
    let e = refused(&g, &p, &out, "not converged without a failing sample");
    assert!(e.contains("no failing sample"), "{e}");

    let mut out = good.clone();
    out.report.skipped.left_bad_samples.push(LeftBadSample {
        test: "Disk".into(),
        position: [0.0; 3],
    });
    refused(&g, &p, &out, "converged with a failing sample");

    // A hole: the counts and the topology are reported right, the topology is not preserved,
    // and no topology test is named as failing.
    let mut out = good.clone();
    out.triangles.pop();
    out.report.output_triangles -= 1;
    out.report.quality = delaunay_remesh::quality::quality(&out.positions, &out.triangles);
    out.report.topology.output = topology(out.positions.len(), &out.triangles);
    out.report.topology.preserved = false;
    out.report.converged = false;
    out.report.stop_reason = "max vertices reached".into();
    let e = refused(&g, &p, &out, "a hole without a failing topology test");
    assert!(e.contains("topology"), "{e}");
    // Named as failing, the same output passes the report checks and fails the comparison
    // with the restricted triangulation from scratch.
    out.report.skipped.left_bad_samples.push(LeftBadSample {
        test: "Disk".into(),
        position: [0.0; 3],
    });
    out.report.skipped.left_bad_by_test = vec![("Disk".into(), 1)];
    out.report.skipped.left_bad = 1;
    let e = refused(&g, &p, &out, "a triangle missing from T");
    assert!(e.contains("from scratch"), "{e}");
}

/// Output vertices lie on G in every output, whatever phase the run stopped after and whether
/// it converged: verify checked it only in GeomRecov's bounds, so a vertex moved off G in an
/// output of `--phase topology` (or of a run stopped by a bound) passed.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn verify_finds_an_output_vertex_off_g_in_every_phase() {
    use delaunay_remesh::refine::Phase;
    let g = oracle(include_str!("data/bunny.obj"));
    let diagonal = g.surface().bbox.diagonal();
    for (stop_after, max_vertices) in [(Phase::Topology, None), (Phase::Geometry, Some(150))] {
        let p = Params {
            lambda: 0.1,
            stop_after,
            max_vertices: max_vertices.unwrap_or(Params::default().max_vertices),
            ..Params::default()
        };
        let good = remesh_checked(&g, &p);
        assert_eq!(
            good.report.converged,
            max_vertices.is_none(),
            "{stop_after:?}"
        );
        let mut out = good.clone();
        // Off G by 1e-6 of the diagonal along x: too little to change T or the topology.
        out.positions[7].x += 1e-6 * diagonal;
        out.report.quality = delaunay_remesh::quality::quality(&out.positions, &out.triangles);
        let e = refused(&g, &p, &out, "a vertex off G");
        assert!(
            e.contains("output vertex 7") && e.contains("not on G"),
            "{stop_after:?}: {e}"
        );
    }
}

/// A protected run on two nested cubes (axis-aligned, its samples on symmetric positions, so
/// cells pass exactly through G's edges) converges and passes `verify`. The cell clip used
/// to take its bisector planes in the order of the neighbours' ids: `verify`'s rebuilt
/// triangulation numbers the same weighted points otherwise, its floating-point clip of the
/// cell of a sample on the inner cube's face found a second, empty-edged piece of that face
/// which the refiner's order did not, and a converged output failed the per-patch check.
/// Now the planes come in the order of their positions, the same in any triangulation.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_protected_run_on_nested_cubes_passes_verify() {
    let obj =
        delaunay_remesh::input::obj::parse_obj(include_str!("data/bad/nested_cubes.obj")).unwrap();
    let p = Params {
        features: true,
        ..Params::default()
    };
    let out = delaunay_remesh::remesh(&obj.mesh, &p, &mut |_| true).unwrap();
    assert!(out.report.converged && out.report.topology.preserved);
    delaunay_remesh::verify_remeshed(&obj.mesh, &p, &out).unwrap();
}

/// A Voronoi vertex exactly on G: this tetrahedron at x = 1e15 (a fuzz find) is sampled
/// symmetrically, and the restricted triangulation rebuilt from scratch has one facet more than
/// the run's, whose dual meets G only at its end, a Voronoi vertex on a face of G (the run
/// kept the facet's old dual, which passed through the same point and missed by a rounding).
/// `verify` tolerates exactly that difference (still refusing a missing triangle, above), so
/// the output of this unconverged run verifies.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_dual_meeting_g_at_a_voronoi_vertex_is_a_rounding_not_a_wrong_output() {
    let obj = delaunay_remesh::input::obj::parse_obj(include_str!("data/tet_at_1e15.obj")).unwrap();
    let p = Params {
        lambda: 0.1,
        max_vertices: 300,
        ..Params::default()
    };
    let out = delaunay_remesh::remesh(&obj.mesh, &p, &mut |_| true).unwrap();
    assert!(!out.report.converged);
    delaunay_remesh::verify_remeshed(&obj.mesh, &p, &out).unwrap();
}

/// Nested cubes with a corner moved (two fuzz finds): a cell clipped among the triangles that
/// met it at its last clip lost a degenerate piece of a patch (the cells pass through G's
/// edges), so it passed VCell per patch with two pieces, and the converged output failed
/// verify's per-patch check. The delivered state's listed cells are now clipped against the
/// BVH's candidates too (`refine::driver::settle_cells`), and both verify.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_cell_clipped_among_its_old_list_is_settled_against_the_bvh() {
    for text in [
        include_str!("data/nested_cubes_moved_corner.obj"),
        include_str!("data/nested_cubes_moved_corners.obj"),
    ] {
        let obj = delaunay_remesh::input::obj::parse_obj(text).unwrap();
        let p = Params {
            lambda: 0.02,
            max_vertices: 300,
            features: true,
            ..Params::default()
        };
        let out = delaunay_remesh::remesh(&obj.mesh, &p, &mut |_| true).unwrap();
        assert!(out.report.converged, "{}", out.report.stop_reason);
        delaunay_remesh::verify_remeshed(&obj.mesh, &p, &out).unwrap();
    }
}
