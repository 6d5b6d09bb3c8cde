//! The density and fidelity controls (issue 12): λ keeps refining below G's resolution (the
//! sizing field), the distance bound holds on the output measured by brute force, and a target
//! vertex count is met within ±5 % by whole converged runs, closer to G than λ's grading. Every output goes through
//! `refine::verify` (`common::remesh_checked`).

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::deviation::distance_to_g;
use delaunay_remesh::refine::{remesh_surface, Params, Remeshed};
use delaunay_remesh::surface::{Surface, SurfaceOracle};

/// Two-sided distance between G and the output by exact point–triangle distances: the
/// output's centroids, edge midpoints and interior points at barycentric (0.6, 0.2, 0.2)
/// permutations towards G, and G's vertices and centroids towards the output. Each probe asks
/// the BVH of the other surface for every triangle in a box of radius `reach` around it (a
/// probe further than `reach` from the other surface counts as `reach`, which fails the tests).
fn hausdorff(g: &SurfaceOracle, out: &Remeshed, reach: f64) -> f64 {
    let t = SurfaceOracle::new(Surface::from_oriented_triangles(
        out.positions.clone(),
        out.triangles.clone(),
        (0..out.triangles.len() as u32).collect(),
        out.triangles.len(),
    ));
    let mut worst = 0.0f64;
    for tri in &out.triangles {
        let [a, b, c] = tri.map(|v| out.positions[v as usize]);
        for p in [
            (a + b + c) / 3.0,
            (a + b) * 0.5,
            (b + c) * 0.5,
            (c + a) * 0.5,
            a * 0.6 + b * 0.2 + c * 0.2,
            a * 0.2 + b * 0.6 + c * 0.2,
            a * 0.2 + b * 0.2 + c * 0.6,
        ] {
            worst = worst.max(distance_to_g(g, p, reach));
        }
    }
    let s = g.surface();
    for (k, tri) in s.triangles.iter().enumerate() {
        let [a, b, c] = s.corners(k);
        worst = worst.max(distance_to_g(&t, (a + b + c) / 3.0, reach));
        worst = worst.max(distance_to_g(&t, s.positions[tri[0] as usize], reach));
    }
    worst
}

/// The longest edge of the output: no point of an output triangle is further from G (its
/// vertices lie on G).
fn longest_edge(out: &Remeshed) -> f64 {
    out.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| out.positions[v as usize]);
            (a - b).length().max((b - c).length()).max((c - a).length())
        })
        .fold(0.0, f64::max)
}

/// Native only (two verified runs, about 5 s on a loaded machine).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn halving_lambda_refines_and_brings_the_output_closer() {
    let g = oracle(include_str!("data/spot.obj"));
    let mut previous: Option<Remeshed> = None;
    for lambda in [0.1, 0.05] {
        let params = Params {
            lambda,
            ..Params::default()
        };
        let out = remesh_checked(&g, &params);
        let r = &out.report;
        assert!(r.converged && r.topology.preserved, "λ {lambda}: {r:#?}");
        // The sizing field bounds every triangle: r(t) ≤ 12λ H(q).
        assert!(r.density.max_size_ratio <= 12.0 * lambda * (1.0 + 1e-9));
        assert_eq!(r.density.control, "lambda");
        if let Some(p) = &previous {
            let (n0, n1) = (p.report.output_vertices, r.output_vertices);
            assert!(
                n1 as f64 >= 1.5 * n0 as f64,
                "λ {lambda}: {n1} vertices after {n0} at 2λ"
            );
            let (h0, h1) = (
                hausdorff(&g, p, longest_edge(p)),
                hausdorff(&g, &out, longest_edge(&out)),
            );
            assert!(h1 < h0, "λ {lambda}: Hausdorff {h1} after {h0} at 2λ");
        }
        previous = Some(out);
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_distance_bound_holds_on_the_output_measured_exactly() {
    let g = oracle(include_str!("data/bunny.obj"));
    let diag = g.surface().bbox.diagonal();
    let coarse = remesh_checked(
        &g,
        &Params {
            lambda: 0.08,
            ..Params::default()
        },
    );
    let bound = 0.004 * diag;
    let params = Params {
        lambda: 0.08,
        max_distance_relative: Some(0.004),
        ..Params::default()
    };
    let out = remesh_checked(&g, &params);
    let r = &out.report;
    assert!(r.converged && r.topology.preserved, "{r:#?}");
    assert_eq!(r.density.control, "maxDistance");
    assert_eq!(r.density.max_distance, Some(bound));
    assert!(r.density.max_deviation.unwrap() <= bound);
    assert!(r.insertions.max_distance > 0);
    let measured = hausdorff(&g, &out, 2.0 * bound);
    assert!(
        measured <= 1.5 * bound,
        "Hausdorff {measured} against the bound {bound}"
    );
    assert!(
        hausdorff(&g, &coarse, 2.0 * bound) > 1.5 * bound,
        "the bound is tighter than λ alone gives, so the test can fail"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_target_vertex_count_converges_within_five_percent_closer_to_g_than_lambda_grading() {
    let g = oracle(include_str!("data/spot.obj"));
    let n = 1000;
    let params = Params {
        target_vertices: Some(n),
        ..Params::default()
    };
    let out = remesh_checked(&g, &params);
    let r = &out.report;
    assert!(r.converged && r.topology.preserved, "target {n}: {r:#?}");
    let got = r.output_vertices as f64;
    assert!(
        (got / n as f64 - 1.0).abs() <= 0.05,
        "target {n}: {got} vertices (runs {:?})",
        r.density.target_runs
    );
    assert_eq!(r.density.control, "targetVertices");
    assert!(!r.density.target_runs.is_empty() && r.density.target_runs.len() <= 4);
    assert!(r.density.target_runs.contains(&r.output_vertices));
    // λ still bounds quality.
    assert!(r.quality.max_radius_edge <= params.radius_edge_bound() * (1.0 + 1e-9));
    // The search chose a distance bound, which holds, measured exactly.
    let bound = r
        .density
        .max_distance
        .expect("the target sets a distance bound");
    assert!(r.density.max_deviation.unwrap() <= bound);
    let measured = hausdorff(&g, &out, 2.0 * bound);
    assert!(
        measured <= 1.5 * bound,
        "Hausdorff {measured}, bound {bound}"
    );
    // The vertices go where G bends: closer to G than λ's grading by local feature size with
    // twice the vertices (λ 0.04 gives about 2,100 on spot).
    let graded = remesh_checked(
        &g,
        &Params {
            lambda: 0.04,
            ..Params::default()
        },
    );
    assert!(graded.report.output_vertices as f64 >= 1.8 * got);
    let reach = longest_edge(&graded);
    let graded_distance = hausdorff(&g, &graded, reach);
    assert!(
        measured < graded_distance,
        "target {n}: Hausdorff {measured}; λ 0.04 with {} vertices: {graded_distance}",
        graded.report.output_vertices
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bad_density_parameters_have_their_codes() {
    let g = oracle(include_str!("data/spot.obj"));
    let code = |p: Params| remesh_surface(&g, &p, &mut |_| true).unwrap_err().code;
    assert_eq!(
        code(Params {
            max_distance: Some(-1.0),
            ..Params::default()
        }),
        "InvalidMaxDistance"
    );
    assert_eq!(
        code(Params {
            max_distance_relative: Some(f64::INFINITY),
            ..Params::default()
        }),
        "InvalidMaxDistance"
    );
    assert_eq!(
        code(Params {
            target_vertices: Some(2),
            ..Params::default()
        }),
        "InvalidTargetVertices"
    );
    assert_eq!(
        code(Params {
            size_scale: 1000.0,
            ..Params::default()
        }),
        "InvalidSizeScale"
    );
}

/// Below G's resolution: the bunny at λ = 0.01 and 0.005 (20k and 79k vertices; minutes, so
/// ignored by default: `cargo test --release --test remesh_density -- --ignored`).
#[cfg(not(target_arch = "wasm32"))]
#[test]
#[ignore]
fn dense_runs_keep_refining_and_converge() {
    let g = oracle(include_str!("data/bunny.obj"));
    let mut previous = 0usize;
    for lambda in [0.01, 0.005] {
        let out = remesh_checked(
            &g,
            &Params {
                lambda,
                ..Params::default()
            },
        );
        let r = &out.report;
        assert!(r.converged && r.topology.preserved, "λ {lambda}: {r:#?}");
        assert!(
            r.output_vertices as f64 >= 1.5 * previous as f64,
            "λ {lambda}: {} vertices after {previous}",
            r.output_vertices
        );
        previous = r.output_vertices;
    }
}
