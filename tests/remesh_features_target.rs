//! Feature protection with the density controls of issue 12 (`refine::deviation`, "Protected
//! features"; `refine::target`): on a capped cylinder made at test time (two curved creases
//! between a curved side and flat caps), `features` with a target vertex count converges
//! within ±5 % of it and with a distance bound converges, away from the features the smallest
//! angle keeps the radius-edge bound, and the output is within 1.5× the final distance bound
//! of G both ways, measured by brute force (points of the output to G, and G's vertices —
//! the creases' among them — and edge midpoints to the output): the balls are sized so that
//! their own triangles keep to the bound. Before, the far-point probes asked for points next
//! to and inside the balls and the target search ran away (30k samples unconverged for 2,000).
//! Every output goes through `refine::verify` (`common::remesh_checked`: the protecting balls
//! recomputed from G, the restricted regular triangulation rebuilt from scratch).
//! Runs natively and in Chromium.

mod common;

use common::{distance_to_surface, oracle, remesh_checked};
use delaunay_remesh::geom::construct::point_triangle_distance;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::surface::SurfaceOracle;

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The two-sided distance between the output and G, by brute force: the output's centroids
/// and edge midpoints to G, G's vertices and edge midpoints to the output.
fn two_sided_distance(g: &SurfaceOracle, out: &Remeshed) -> f64 {
    let corners = |t: &[u32; 3]| t.map(|v| out.positions[v as usize]);
    let mut worst = 0.0f64;
    for t in &out.triangles {
        let [a, b, c] = corners(t);
        for p in [
            (a + b + c) / 3.0,
            (a + b) * 0.5,
            (b + c) * 0.5,
            (c + a) * 0.5,
        ] {
            worst = worst.max(distance_to_surface(g, p));
        }
    }
    let s = g.surface();
    let to_output = |p: DVec3| {
        out.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = corners(t);
                point_triangle_distance(p, a, b, c)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mids = s
        .edges
        .iter()
        .map(|&[a, b]| (s.positions[a as usize] + s.positions[b as usize]) * 0.5);
    for p in s.positions.iter().copied().chain(mids) {
        worst = worst.max(to_output(p));
    }
    worst
}

/// What every protected run here must give: converged with the topology kept, both creases,
/// the radius-edge bound's angle away from the features, and within 1.5× its final distance
/// bound of G.
fn check(g: &SurfaceOracle, params: &Params, out: &Remeshed) {
    let r = &out.report;
    assert!(r.converged, "{}: {:?}", r.stop_reason, r.density);
    assert!(r.topology.preserved);
    let f = r.features.as_ref().expect("feature figures");
    assert_eq!(f.figures.polylines, 2);
    // ρ ≤ 1 + 8λ bounds the smallest angle by asin(1 / 2ρ).
    let bound = (0.5 / params.radius_edge_bound()).asin().to_degrees();
    let away = f.figures.min_angle_away_deg.expect("triangles away");
    assert!(away >= bound - 1e-9, "{away}° away from the features");
    let delta = r.density.max_distance.expect("a distance bound");
    let d = two_sided_distance(g, out);
    assert!(d <= 1.5 * delta, "{d} from G for the bound {delta}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_target_count_with_features_converges_near_it_and_keeps_the_bound() {
    let g = oracle(&common::cylinder_obj(48, 4, 1.0, [0.0; 3]));
    let n = 2000;
    let params = Params {
        features: true,
        target_vertices: Some(n),
        ..Params::default()
    };
    let out = remesh_checked(&g, &params);
    let count = out.report.output_vertices;
    assert!(
        (count as f64 / n as f64 - 1.0).abs() <= 0.05,
        "{count} vertices for {n}: {:?}",
        out.report.density.target_runs
    );
    check(&g, &params, &out);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_distance_bound_with_features_converges_and_keeps_it() {
    let g = oracle(&common::cylinder_obj(48, 4, 1.0, [0.0; 3]));
    let params = Params {
        features: true,
        max_distance: Some(0.002),
        ..Params::default()
    };
    let out = remesh_checked(&g, &params);
    check(&g, &params, &out);
    // The balls follow the bound: a looser one makes fewer, larger balls.
    let loose = Params {
        max_distance: Some(0.008),
        ..params.clone()
    };
    let coarse = remesh_checked(&g, &loose);
    check(&g, &loose, &coarse);
    let balls = |o: &Remeshed| o.report.features.as_ref().unwrap().protecting_balls;
    assert!(
        balls(&coarse) < balls(&out),
        "{} {}",
        balls(&coarse),
        balls(&out)
    );
}
