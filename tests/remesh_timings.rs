//! The report's `timings`: every step of the whole run, input to output, as disjoint spans
//! inside `total` (no timed assertion: only what the figures mean).

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::refine::report::Report;
use delaunay_remesh::{remesh, verify_remeshed, Params};

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The invariants of `report.timings` that hold whatever the machine.
fn check_timings(r: &Report) {
    let t = &r.timings;
    for (name, secs) in t.steps() {
        assert!(secs.is_finite() && secs >= 0.0, "{name}: {secs}");
    }
    // The library gets a parsed mesh and writes nothing: the CLI fills these two.
    assert_eq!((t.read, t.write), (0.0, 0.0));
    let s = &r.phase_seconds;
    assert_eq!(t.total, s.total);
    assert!((t.refinement - (s.manifold + s.topology + s.geometry)).abs() <= 1e-9);
    // Disjoint spans of one clock inside the whole: their sum cannot exceed it.
    let sum: f64 = t.steps().iter().map(|x| x.1).sum();
    assert!(sum <= t.total * (1.0 + 1e-9) + 1e-9, "{sum} > {}", t.total);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn every_step_is_a_disjoint_part_of_the_total() {
    let mesh = parse_obj(include_str!("data/spot.obj")).unwrap().mesh;
    let params = Params {
        lambda: 0.1,
        ..Params::default()
    };
    let out = remesh(&mesh, &params, &mut |_| true).unwrap();
    verify_remeshed(&mesh, &params, &out).unwrap_or_else(|e| panic!("{e}"));
    assert!(out.report.converged);
    check_timings(&out.report);
    // One run: no other runs; no distance bound: no deviation measured.
    assert_eq!(out.report.timings.other_runs, 0.0);
    assert_eq!(out.report.timings.fill_holes, 0.0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_target_search_counts_its_other_runs_apart() {
    let mesh = parse_obj(include_str!("data/quad_torus.obj")).unwrap().mesh;
    let params = Params {
        lambda: 0.1,
        target_vertices: Some(900),
        ..Params::default()
    };
    let out = remesh(&mesh, &params, &mut |_| true).unwrap();
    verify_remeshed(&mesh, &params, &out).unwrap_or_else(|e| panic!("{e}"));
    check_timings(&out.report);
    let runs = out.report.density.target_runs.len();
    assert!(runs >= 1);
    if runs == 1 {
        assert_eq!(out.report.timings.other_runs, 0.0);
    }
}
