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

/// A closed cylinder of radius `scale` and height `1.2 scale` around `offset`, as OBJ text:
/// `n` segments around, `rings` rows of quads (two triangles each) on the side, a fan on each
/// cap (two curved creases between a curved side and flat caps, for the feature tests).
pub fn cylinder_obj(n: usize, rings: usize, scale: f64, offset: [f64; 3]) -> String {
    let mut s = String::new();
    let v = |s: &mut String, x: f64, y: f64, z: f64| {
        *s += &format!(
            "v {} {} {}\n",
            x * scale + offset[0],
            y * scale + offset[1],
            z * scale + offset[2]
        );
    };
    for k in 0..=rings {
        let z = 1.2 * k as f64 / rings as f64;
        for i in 0..n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            v(&mut s, a.cos(), a.sin(), z);
        }
    }
    v(&mut s, 0.0, 0.0, 0.0);
    v(&mut s, 0.0, 0.0, 1.2);
    let id = |k: usize, i: usize| k * n + i % n + 1;
    for k in 0..rings {
        for i in 0..n {
            let (a, b, c, d) = (id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k + 1, i));
            s += &format!("f {a} {b} {c}\nf {a} {c} {d}\n");
        }
    }
    let (bottom, top) = ((rings + 1) * n + 1, (rings + 1) * n + 2);
    for i in 0..n {
        s += &format!("f {bottom} {} {}\n", id(0, i + 1), id(0, i));
        s += &format!("f {top} {} {}\n", id(rings, i), id(rings, i + 1));
    }
    s
}
