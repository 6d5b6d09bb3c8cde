//! What `verify` checks of a run's distance bound and of its ball centres' fans
//! (`refine::verify`, `api::verify_remeshed`), on a capped cylinder made at test time (two
//! curved creases between a curved side and flat caps) with feature protection:
//! - **Units.** The report's `maxDistance` and `maxDeviation` are the user's lengths; the
//!   checks run in the working frame (centred, unit diagonal). A copy moved far from the
//!   origin and shrunk (diagonal 0.03) verifies with a relative and an absolute bound, and a
//!   copy grown 100× is refused when its report claims a bound half its largest deviation
//!   (both went wrong before: the bound was read in the user's units against the working
//!   frame's deviations, `diagonal` times too tight or too loose).
//! - **The claims.** The reported bound must be the parameters' (a target search's at most
//!   theirs), the largest deviation the output's, ball facets included; `brokenFans` the
//!   count recomputed from the rebuilt table, 0 when converged.
//! - **Ball facets.** A facet with a ball corner is held to the bound while its surface power
//!   ball is larger than its balls, as the refinement holds it: a claimed bound just below
//!   their largest deviation is refused by such a facet; and no more: a gear whose facets
//!   within their balls reach 1.9× the bound verifies.

mod common;

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::{remesh, verify_remeshed};

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The shared capped cylinder (`common::cylinder_obj`) as a mesh.
fn cylinder(n: usize, rings: usize, scale: f64, offset: [f64; 3]) -> PolygonMesh {
    parse_obj(&common::cylinder_obj(n, rings, scale, offset))
        .expect("parses")
        .mesh
}

fn run(mesh: &PolygonMesh, params: &Params) -> Remeshed {
    let out = remesh(mesh, params, &mut |_| true).expect("remeshes");
    verify_remeshed(mesh, params, &out)
        .unwrap_or_else(|e| panic!("{e}\nreport: {:#?}", out.report.density));
    out
}

/// The cylinder's bounding-box diagonal at scale 1.
fn unit_diagonal() -> f64 {
    (2.0f64 * 2.0 + 2.0 * 2.0 + 1.2 * 1.2).sqrt()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_small_model_far_from_the_origin_verifies_against_its_own_bound() {
    let (scale, offset) = (0.01, [1000.0, -2000.0, 500.0]);
    let mesh = cylinder(48, 4, scale, offset);
    let diagonal = unit_diagonal() * scale;
    for params in [
        Params {
            features: true,
            max_distance_relative: Some(1e-3),
            ..Params::default()
        },
        Params {
            features: true,
            max_distance: Some(1e-3 * diagonal),
            ..Params::default()
        },
    ] {
        let out = run(&mesh, &params);
        let r = &out.report;
        assert!(r.converged, "{}", r.stop_reason);
        let bound = r.density.max_distance.expect("a bound");
        assert!((bound / (1e-3 * diagonal) - 1.0).abs() < 1e-9, "{bound}");
        // Its triangles come near the bound, far above the bound read in the working frame's
        // units (`bound / diagonal`'s image, 0.03 × `bound` here): the old check refused them.
        let deviation = r.density.max_deviation.expect("measured");
        assert!(deviation > 0.5 * bound, "{deviation} for {bound}");
        // A report that claims another bound, or another deviation, is refused.
        let mut lie = out.clone();
        lie.report.density.max_distance = Some(0.5 * bound);
        let e = verify_remeshed(&mesh, &params, &lie).unwrap_err();
        assert!(e.contains("distance bound"), "{e}");
        let mut lie = out.clone();
        lie.report.density.max_deviation = Some(0.9 * deviation);
        let e = verify_remeshed(&mesh, &params, &lie).unwrap_err();
        assert!(e.contains("largest deviation"), "{e}");
        lie.report.density.max_deviation = None;
        let e = verify_remeshed(&mesh, &params, &lie).unwrap_err();
        assert!(e.contains("largest deviation"), "{e}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_large_model_is_refused_a_bound_below_its_deviation() {
    // A target search may report any bound within the parameters' (none here): a claim of
    // half the largest deviation keeps the balls and passes the claim checks, and must fail
    // on the triangles themselves. Read in the user's units (300× the working frame's) it
    // passed.
    let (scale, offset) = (100.0, [1e4, 0.0, -1e4]);
    let mesh = cylinder(48, 4, scale, offset);
    let params = Params {
        features: true,
        target_vertices: Some(2000),
        ..Params::default()
    };
    let out = run(&mesh, &params);
    assert!(out.report.converged, "{}", out.report.stop_reason);
    let deviation = out.report.density.max_deviation.expect("measured");
    assert!(deviation > 1e-5 * unit_diagonal() * scale, "{deviation}");
    let mut lie = out.clone();
    lie.report.density.max_distance = Some(0.5 * deviation);
    let e = verify_remeshed(&mesh, &params, &lie).unwrap_err();
    assert!(e.contains("above the bound"), "{e}");
}

// Native only: it reads a margin of 0.1 % between two measured maxima of one run.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn a_ball_facet_with_a_larger_power_ball_is_held_to_the_bound() {
    // Claimed bounds stepping down from a run's are refused first by its largest deviation.
    // In some runs that is a facet held at a ball (its power ball larger than its balls), in
    // others a facet away from the balls, and which depends on the target search's path
    // (2,900 and 3,000 vertices asked have each been either as the search changed). So the
    // test takes the first of a few runs whose first refusal is not away from the balls, and
    // asks that it is a ball facet's: if verify did not hold ball facets to the bound, no run
    // would give one.
    let mesh = cylinder(48, 4, 1.0, [0.0; 3]);
    let mut seen = Vec::new();
    for n in [2900, 3000, 3100, 3300, 2700] {
        let params = Params {
            features: true,
            target_vertices: Some(n),
            ..Params::default()
        };
        let out = run(&mesh, &params);
        assert!(out.report.converged, "{}", out.report.stop_reason);
        let bound = out.report.density.max_distance.expect("a bound");
        // From just below the largest deviation measured (exempt facets count in it).
        let top = bound.min(out.report.density.max_deviation.expect("measured"));
        let mut first = None;
        for i in 0..40 {
            let mut lie = out.clone();
            lie.report.density.max_distance = Some(top * (1.0 - 1e-9 - 5e-4 * i as f64));
            if let Err(e) = verify_remeshed(&mesh, &params, &lie) {
                first = Some(e);
                break;
            }
        }
        let e = first.expect("a bound 2 % below the run's is refused");
        assert!(e.contains("above the bound"), "{e}");
        if e.contains("a ball corner") {
            return;
        }
        seen.push(e);
    }
    panic!("no run's first refusal is at a ball facet: {seen:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn broken_fans_are_the_outputs_own() {
    let mesh = cylinder(48, 4, 1.0, [0.0; 3]);
    let params = Params {
        features: true,
        ..Params::default()
    };
    let out = run(&mesh, &params);
    assert!(out.report.converged, "{}", out.report.stop_reason);
    assert_eq!(out.report.features.as_ref().unwrap().broken_fans, 0);
    let mut lie = out.clone();
    lie.report.features.as_mut().unwrap().broken_fans = 1;
    let e = verify_remeshed(&mesh, &params, &lie).unwrap_err();
    assert!(e.contains("broken fans"), "{e}");
    // A run stopped before any sample but the balls (a filleted box from
    // `examples/gen_creased.py block --seed 7 --segments 4`): its fans at the ball centres
    // are broken, and the report counts them as the rebuilt table does.
    let block = parse_obj(include_str!("data/block_s7_segments4.obj"))
        .expect("parses")
        .mesh;
    let early = Params {
        max_vertices: 8,
        ..params.clone()
    };
    let out = remesh(&block, &early, &mut |_| true).expect("remeshes");
    let r = &out.report;
    assert!(
        !r.converged && r.samples == r.output_vertices,
        "{}",
        r.stop_reason
    );
    let broken = r.features.as_ref().unwrap().broken_fans;
    assert!(broken > 0, "{broken}");
    verify_remeshed(&block, &early, &out).unwrap_or_else(|e| panic!("{e}"));
    for claimed in [0, broken - 1, broken + 1] {
        let mut lie = out.clone();
        lie.report.features.as_mut().unwrap().broken_fans = claimed;
        let e = verify_remeshed(&block, &early, &lie).unwrap_err();
        assert!(e.contains("broken fans"), "{e}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ball_facets_within_their_balls_are_not_held_to_the_bound() {
    // A gear (`examples/gen_creased.py gear --seed 7`): facets at its balls whose surface
    // power ball is within their balls deviate up to 1.9× the bound (18 Dec 2026), which the
    // refinement does not ask of them; the run verifies, and the report's largest deviation,
    // which measures them, is above the bound.
    let gear = parse_obj(include_str!("data/gear_s7.obj"))
        .expect("parses")
        .mesh;
    let params = Params {
        features: true,
        max_distance_relative: Some(1e-4),
        ..Params::default()
    };
    let out = run(&gear, &params);
    let d = &out.report.density;
    assert!(out.report.converged, "{}", out.report.stop_reason);
    let (bound, deviation) = (d.max_distance.unwrap(), d.max_deviation.unwrap());
    assert!(deviation > 1.2 * bound, "{deviation} for {bound}");
}
