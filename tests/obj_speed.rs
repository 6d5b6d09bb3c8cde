//! Reading and validating a 100k-triangle OBJ stays fast (linear, no quadratic step).
//! Native only: it measures wall time, which wasm32-unknown-unknown has no clock for.
#![cfg(not(target_arch = "wasm32"))]

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::{parse_obj, write_obj_triangles};
use delaunay_remesh::input::{validate, ValidateOptions};
use std::time::Instant;

/// A torus grid of `n × m` quads, each split into two triangles.
fn torus(n: u32, m: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut positions = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                i as f64 / n as f64 * std::f64::consts::TAU,
                j as f64 / m as f64 * std::f64::consts::TAU,
            );
            let r = 1.0 + 0.4 * v.cos();
            positions.push(DVec3::new(r * u.cos(), r * u.sin(), 0.4 * v.sin()));
        }
    }
    let id = |i: u32, j: u32| (i % n) * m + (j % m);
    let mut triangles = Vec::new();
    for i in 0..n {
        for j in 0..m {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    (positions, triangles)
}

#[test]
fn a_100k_triangle_torus_parses_and_validates_quickly() {
    let (positions, triangles) = torus(250, 200);
    let text = write_obj_triangles(&positions, &triangles);
    let start = Instant::now();
    let obj = parse_obj(&text).unwrap();
    let parsed = start.elapsed();
    let v = validate(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions::default(),
    )
    .unwrap();
    let total = start.elapsed();
    eprintln!(
        "{} bytes: parse {parsed:?}, parse + validate {total:?}",
        text.len()
    );
    assert_eq!(v.surface.triangles.len(), 100_000);
    assert_eq!(v.surface.euler_characteristic(), 0);
    // Measured about 0.025 s and 0.1 s here (dev profile); the bound leaves room for a busy
    // machine but not for a quadratic step.
    assert!(
        parsed.as_secs_f64() < 1.0 && total.as_secs_f64() < 3.0,
        "{parsed:?} {total:?}"
    );
}
