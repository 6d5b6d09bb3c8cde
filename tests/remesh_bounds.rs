//! Bounded and honest: budgets, cancellation, size cap, bad parameters.

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::verify::verify;
use delaunay_remesh::refine::{remesh_surface, Params, Phase};

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn vertex_budget_stops_the_run_and_says_so() {
    let g = oracle(include_str!("data/bunny.obj"));
    let p = Params {
        max_vertices: 300,
        ..Params::default()
    };
    let out = remesh_surface(&g, &p, &mut |_| true).unwrap();
    assert!(!out.report.converged);
    assert_eq!(out.report.stop_reason, "max vertices reached");
    assert!(out.report.samples <= 300);
    assert!(
        out.report.output_triangles > 0,
        "a stopped run still returns its mesh"
    );
    // The report tells the truth about the unfinished mesh, and says what was not run.
    verify(&g, &p, &out).unwrap();
    let s = &out.report.skipped;
    assert_eq!(
        s.left_bad_by_test.iter().map(|x| x.1).sum::<usize>(),
        s.left_bad_samples.len()
    );
    if out.report.last_phase == "manifold" {
        assert_eq!(s.tests_not_run, ["FCycle", "VCell", "GeomRecov"]);
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn progress_is_reported_and_can_cancel() {
    let g = oracle(include_str!("data/bunny.obj"));
    let mut calls = Vec::new();
    let out = remesh_surface(&g, &Params::default(), &mut |p| {
        calls.push(*p);
        p.inserted < 200
    })
    .unwrap();
    assert!(!out.report.converged);
    assert_eq!(out.report.stop_reason, "cancelled");
    assert!(calls.len() >= 3);
    assert!(calls.windows(2).all(|w| w[0].vertices <= w[1].vertices));
    assert!(calls.iter().any(|p| p.phase == Phase::Manifold));
    verify(&g, &Params::default(), &out).unwrap();
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn size_cap_bounds_every_circumradius() {
    let g = oracle(include_str!("data/spot.obj"));
    let cap = g.surface().bbox.diagonal() * 0.03;
    let p = Params {
        lambda: 0.1,
        max_radius: Some(cap),
        ..Params::default()
    };
    let out = remesh_checked(&g, &p);
    assert!(out.report.converged);
    assert!(out.report.insertions.max_radius > 0);
    for t in &out.triangles {
        let [a, b, c] = t.map(|v| out.positions[v as usize]);
        let r = delaunay_remesh::geom::construct::tri_circumradius(a, b, c);
        assert!(r <= cap * (1.0 + 1e-9), "circumradius {r} above cap {cap}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_parameters_are_typed_errors() {
    let g = oracle(include_str!("data/spot.obj"));
    for (p, code) in [
        (
            Params {
                lambda: 0.0,
                ..Params::default()
            },
            "InvalidLambda",
        ),
        (
            Params {
                lambda: f64::NAN,
                ..Params::default()
            },
            "InvalidLambda",
        ),
        (
            Params {
                max_vertices: 2,
                ..Params::default()
            },
            "InvalidMaxVertices",
        ),
        (
            Params {
                max_radius: Some(-1.0),
                ..Params::default()
            },
            "InvalidMaxRadius",
        ),
    ] {
        let e = remesh_surface(&g, &p, &mut |_| true).unwrap_err();
        assert_eq!(e.code, code);
        assert!(!e.message.is_empty());
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn time_limit_stops_the_run_and_returns_the_mesh_so_far() {
    let g = oracle(include_str!("data/bunny.obj"));
    let p = Params {
        lambda: 0.005,
        max_seconds: Some(0.05),
        ..Params::default()
    };
    let out = remesh_surface(&g, &p, &mut |_| true).unwrap();
    assert!(!out.report.converged);
    assert_eq!(out.report.stop_reason, "time limit");
    assert!(out.report.output_triangles > 0);
    let bad = Params {
        max_seconds: Some(f64::NAN),
        ..Params::default()
    };
    assert_eq!(
        remesh_surface(&g, &bad, &mut |_| true).unwrap_err().code,
        "InvalidMaxSeconds"
    );
}
