//! Shared helpers for the remesher's integration tests (native and wasm).
#![allow(dead_code)]

use delaunay_remesh::geom::construct::point_triangle_distance;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{validate, ValidateOptions};
use delaunay_remesh::refine::verify::verify;
use delaunay_remesh::refine::{remesh_surface, Params, Remeshed};
use delaunay_remesh::surface::SurfaceOracle;

/// Parses and validates an OBJ text into the oracle the remesher works on.
pub fn oracle(obj: &str) -> SurfaceOracle {
    let mesh = parse_obj(obj).expect("fixture parses").mesh;
    let v = validate(&mesh, None, &ValidateOptions { weld: true }).expect("fixture is valid");
    SurfaceOracle::new(v.surface)
}

/// Remeshes and checks every invariant the user relies on; returns the result.
pub fn remesh_checked(oracle: &SurfaceOracle, params: &Params) -> Remeshed {
    let out = remesh_surface(oracle, params, &mut |_| true).expect("valid parameters");
    verify(oracle, params, &out).unwrap_or_else(|e| panic!("{e}\nreport: {:#?}", out.report));
    let diag = oracle.surface().bbox.diagonal();
    let worst = out
        .positions
        .iter()
        .map(|&p| distance_to_surface(oracle, p))
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9 * diag, "an output vertex is {worst} off G");
    out
}

/// Brute-force distance from `p` to the surface.
pub fn distance_to_surface(oracle: &SurfaceOracle, p: DVec3) -> f64 {
    let s = oracle.surface();
    (0..s.triangles.len())
        .map(|t| {
            let [a, b, c] = s.corners(t);
            point_triangle_distance(p, a, b, c)
        })
        .fold(f64::INFINITY, f64::min)
}
