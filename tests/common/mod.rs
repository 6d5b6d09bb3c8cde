//! Shared helpers for the remesher's integration tests (native and wasm).
#![allow(dead_code)]

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::obj::parse_obj;
use delaunay_remesh::refine::verify::verify;
use delaunay_remesh::refine::{remesh_surface, Params, Remeshed};
use delaunay_remesh::surface::SurfaceOracle;
use delaunay_remesh::surface::{validate, ValidateOptions};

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

/// Distance from `p` to the triangle `abc` (Ericson, Real-Time Collision Detection, 5.1.5).
pub fn point_triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return (p - a).length();
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return (p - b).length();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + v * ab)).length();
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return (p - c).length();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + w * ac)).length();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + w * (c - b))).length();
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (p - (a + ab * v + ac * w)).length()
}
