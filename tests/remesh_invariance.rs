//! Translation and scale invariance (issue 11, item 3): the work happens in a frame centred on
//! the model's box, divided by its diagonal and snapped to a grid (`geom::frame`). A
//! power-of-two scale is exact all the way, so the output is the same bit for bit, scaled; any
//! other scale lands on the same grid points (barring a coordinate within a few ulps of a
//! half-step), so its run is the same too. A translation far from the origin rounds the input
//! itself (the model at 1e6 is not the same set of numbers), and refinement finer than G's
//! facets is chaotic in the last bits, so there the output is the same up to a small spread.
//!
//! The issue's bounds: vertex count within ±1 %, relative Hausdorff distance within ±5 %.

mod common;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::{remesh, verify_remeshed, Params, Remeshed};

fn moved(mesh: &PolygonMesh, f: impl Fn(DVec3) -> DVec3) -> PolygonMesh {
    PolygonMesh {
        positions: mesh.positions.iter().map(|&p| f(p)).collect(),
        ..mesh.clone()
    }
}

fn run(mesh: &PolygonMesh, params: &Params) -> Remeshed {
    remesh(mesh, params, &mut |_| true).expect("remeshable")
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_power_of_two_scale_gives_the_same_output_bit_for_bit() {
    let mesh = parse_obj(include_str!("data/bunny.obj")).unwrap().mesh;
    let params = Params {
        lambda: 0.1,
        max_radius: Some(1.0),
        ..Params::default()
    };
    let base = run(&mesh, &params);
    verify_remeshed(&mesh, &params, &base).unwrap();
    for s in [1.0 / 1024.0, 64.0] {
        let p = Params {
            max_radius: params.max_radius.map(|r| r * s),
            ..params.clone()
        };
        let out = run(&moved(&mesh, |x| x * s), &p);
        verify_remeshed(&moved(&mesh, |x| x * s), &p, &out).unwrap();
        assert_eq!(out.triangles, base.triangles, "scale {s}");
        let back: Vec<DVec3> = out.positions.iter().map(|&x| x / s).collect();
        assert_eq!(back, base.positions, "scale {s}");
    }
}

/// A model far from the origin (beyond 64 diagonals, where the frame is shifted): the output
/// is delivered rounded to the user's coordinate grid, the working positions are kept, and
/// `verify_remeshed` checks the guarantees on them and that the delivered positions are
/// exactly their rounding (so one ulp off anywhere is refused).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_model_far_from_the_origin_is_verified_on_its_working_positions() {
    let mesh = parse_obj(include_str!("data/bunny.obj")).unwrap().mesh;
    let far = moved(&mesh, |p| p + DVec3::new(3e6, -1234567.89, 42.0));
    let params = Params {
        lambda: 0.1,
        max_radius: Some(1.0),
        ..Params::default()
    };
    let out = run(&far, &params);
    assert!(out.report.converged, "{}", out.report.stop_reason);
    let work = out
        .working_positions
        .as_ref()
        .expect("kept: the way back rounds");
    assert_eq!(work.len(), out.positions.len());
    // The working frame is centred on the model's box and divided by its diagonal: the
    // working positions, on the snapped G, lie within half a diagonal of the centre on every
    // axis (plus the snap's half step).
    assert!(work.iter().all(|w| w.abs().max_element() <= 0.5 + 1e-9));
    verify_remeshed(&far, &params, &out).unwrap();
    // Delivered coordinates are the working ones rounded once: within half an ulp of the
    // coordinate (2^-53 relative), and near the model.
    for p in &out.positions {
        assert!((p.x - 3e6).abs() < 20.0 && (p.y + 1234567.89).abs() < 20.0);
    }
    let mut nudged = out.clone();
    nudged.positions[7].y = f64::from_bits(nudged.positions[7].y.to_bits() + 1);
    let e = verify_remeshed(&far, &params, &nudged).unwrap_err();
    assert!(e.contains("output vertex 7"), "{e}");
    let mut dropped = out.clone();
    dropped.working_positions = None;
    assert!(verify_remeshed(&far, &params, &dropped).is_err());
    // The same model at the origin gives the same vertex count to 1 %.
    let near = run(&mesh, &params);
    let (n, n0) = (
        out.report.output_vertices as f64,
        near.report.output_vertices as f64,
    );
    assert!((n / n0 - 1.0).abs() <= 0.01, "{n} vertices against {n0}");
}

/// A bumpy sphere of 482 vertices remeshed finer than its facets (about 1,800 vertices), where
/// refinement is chaotic in the last bits of the input (nearly coplanar samples on one facet).
fn small_sphere() -> (PolygonMesh, Params) {
    let mesh = parse_obj(include_str!("data/bumpy_sphere_482.obj"))
        .unwrap()
        .mesh;
    let diagonal =
        delaunay_remesh::geom::Aabb::from_points(mesh.positions.iter().copied()).diagonal();
    let params = Params {
        max_radius: Some(0.02 * diagonal),
        ..Params::default()
    };
    (mesh, params)
}

/// The same model scaled by 1e-3, 1e3 and 0.3 and moved by (1e6, 1e6, 0) and (1234567.89,
/// −0.3, 42): vertex count within ±1 % and relative Hausdorff distance within ±5 % of the
/// original's, each run converged with its topology and verified.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn moved_and_scaled_copies_keep_count_and_fidelity_within_the_issue_bounds() {
    let (mesh, params) = small_sphere();
    check_moves(&mesh, &params, 0.01, 0.05);
}

/// Scales that are not powers of two land on the same grid points of the working frame, so the
/// run is the same: the same triangles, and positions equal up to the rounding of the way back.
/// (Without the snap, the scale by 1e3 gave 1,787 vertices against 1,789.)
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn other_scales_give_the_same_run() {
    let (mesh, params) = small_sphere();
    let base = run(&mesh, &params);
    for s in [1e-3, 1e3, 0.3] {
        let p = Params {
            max_radius: params.max_radius.map(|r| r * s),
            ..params.clone()
        };
        let out = run(&moved(&mesh, |x| x * s), &p);
        assert_eq!(out.triangles, base.triangles, "scale {s}");
        assert_eq!(out.working_positions, base.working_positions, "scale {s}");
        for (a, b) in out.positions.iter().zip(&base.positions) {
            assert!(
                (*a / s - *b).abs().max_element() <= 1e-14,
                "scale {s}: {a} against {b}"
            );
        }
    }
}

/// The frame is exactly translation invariant: a copy moved by `t` holds `fl(x + t)`, and the
/// run on it is the run, in place, on that rounding moved back (`fl(x + t) - t`, exact), bit for
/// bit: the same triangles and working positions. What differs from the model as given is
/// only the rounding of the input itself. (Centred on the box's midpoint, which rounds at the
/// ulp of 1e6 but not in place, the move by (1234567.89, −0.3, 42) gave another run: 64
/// working coordinates off the model's grid points against 31 for its rounding in place.)
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_moved_copy_gives_the_run_of_its_rounding_in_place() {
    let (mesh, params) = small_sphere();
    for t in [
        DVec3::new(1e6, 1e6, 0.0),
        DVec3::new(1234567.89, -0.3, 42.0),
    ] {
        let far = moved(&mesh, |p| p + t);
        let back = moved(&far, |p| p - t);
        let (a, b) = (run(&far, &params), run(&back, &params));
        verify_remeshed(&far, &params, &a).unwrap();
        verify_remeshed(&back, &params, &b).unwrap();
        assert_eq!(a.triangles, b.triangles, "moved by {t}");
        assert_eq!(a.working_positions, b.working_positions, "moved by {t}");
        assert_eq!(
            a.report.quality.hausdorff_relative,
            b.report.quality.hausdorff_relative
        );
    }
}

/// A creased model (a capped cylinder: two 90° rims) under a distance bound: the bound is what
/// sets the Hausdorff distance (each run's is within it, and within ±5 % of the original's),
/// and the count stays within ±1 %. Without a distance bound, on a creased model the maximum
/// sits at one of G's sharp corners, which the refinement does not control, and inputs that
/// all give one file when moved by (1e6, 1e6, 0) spread by up to 36 % (a generated bracket
/// under a size cap; fandisk at λ 0.02: 25 %; `examples/remesh_invariance --cells`), so no run
/// on that file can be within ±5 % of each (README, "Where the model sits does not matter").
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_creased_model_under_a_distance_bound_keeps_count_and_fidelity() {
    let obj = common::cylinder_obj(48, 4, 1.0, [0.37, -0.21, 0.55]);
    let mesh = parse_obj(&obj).unwrap().mesh;
    let params = Params {
        max_distance_relative: Some(2e-3),
        ..Params::default()
    };
    check_moves(&mesh, &params, 0.01, 0.05);
}

/// Remeshes `mesh` scaled and moved (scaling `maxRadius` with it) and checks each run against
/// the original within `count` and `hausdorff` (relative).
fn check_moves(mesh: &PolygonMesh, params: &Params, count: f64, hausdorff: f64) {
    let base = run(mesh, params);
    verify_remeshed(mesh, params, &base).unwrap();
    let (n0, h0) = (
        base.report.output_vertices as f64,
        base.report.quality.hausdorff_relative.unwrap(),
    );
    let cases = [
        ("scaled by 1e-3", 1e-3, DVec3::ZERO),
        ("scaled by 1e3", 1e3, DVec3::ZERO),
        ("scaled by 0.3", 0.3, DVec3::ZERO),
        ("moved by (1e6, 1e6, 0)", 1.0, DVec3::new(1e6, 1e6, 0.0)),
        (
            "moved by (1234567.89, -0.3, 42)",
            1.0,
            DVec3::new(1234567.89, -0.3, 42.0),
        ),
    ];
    for (what, s, t) in cases {
        let m = moved(mesh, |p| p * s + t);
        let p = Params {
            max_radius: params.max_radius.map(|r| r * s),
            ..params.clone()
        };
        let out = run(&m, &p);
        let r = &out.report;
        let n = r.output_vertices as f64;
        let h = r.quality.hausdorff_relative.unwrap();
        if let Some(d) = params.max_distance_relative {
            assert!(h <= d, "{what}: Hausdorff {h} beyond the bound {d}");
        }
        assert!(
            r.converged && r.topology.preserved,
            "{what}: {}",
            r.stop_reason
        );
        assert!(
            (n / n0 - 1.0).abs() <= count,
            "{what}: {n} vertices against {n0}"
        );
        assert!(
            (h / h0 - 1.0).abs() <= hausdorff,
            "{what}: Hausdorff {h} against {h0}"
        );
        verify_remeshed(&m, &p, &out).unwrap();
    }
}

/// Native only: six runs at the paper's λ take several seconds. The output (about 5,500
/// vertices) is finer than G's facets (1,839 vertices), where the runs of a translated copy
/// differ in their last bits: the count stays within ±1 %; the Hausdorff distance, a maximum
/// over a few triangles, is checked to ±5 % too (measured: equal, see the note of issue 11).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn moved_and_scaled_models_give_the_same_density_and_fidelity() {
    let mesh = parse_obj(include_str!("data/bunny.obj")).unwrap().mesh;
    check_moves(&mesh, &Params::default(), 0.01, 0.05);
}
