//! Open surfaces remeshed as they are (issue 14, item 4): with feature protection an open G
//! keeps its boundary loops (no hole filling). On an open box (a cube with its top face
//! missing) and a bumped sheet with a square hole, both made at test time: the run converges,
//! the topology is kept per component (Euler characteristic and boundary loops), the output's
//! boundary edges are the chain of ball centres along G's boundary and its creases are kept
//! (`features::check_output`, which fails with `BoundaryMismatch` otherwise), every output
//! vertex lies on G, and no ball centre has a broken fan. Without features the same inputs are
//! refused with `BoundaryEdges`, whose message names both ways out. Runs natively and in
//! Chromium.

use delaunay_remesh::features::{self, check_output, FeatureOptions, Ground};
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::remesh;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// A triangle mesh being built, welding vertices by exact position.
struct Builder {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

impl Builder {
    fn new() -> Builder {
        Builder {
            positions: Vec::new(),
            triangles: Vec::new(),
        }
    }

    fn vertex(&mut self, p: DVec3) -> u32 {
        match self.positions.iter().position(|&q| q == p) {
            Some(i) => i as u32,
            None => {
                self.positions.push(p);
                (self.positions.len() - 1) as u32
            }
        }
    }

    /// The quad with corners `at(i, j)`, `at(i+1, j)`, `at(i+1, j+1)`, `at(i, j+1)` as two
    /// triangles (counter-clockwise from outside).
    fn quad(&mut self, at: impl Fn(u32, u32) -> DVec3, i: u32, j: u32) {
        let p = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)].map(|p| self.vertex(p));
        self.triangles.push([p[0], p[1], p[2]]);
        self.triangles.push([p[0], p[2], p[3]]);
    }

    fn mesh(&self) -> PolygonMesh {
        PolygonMesh {
            positions: self.positions.clone(),
            face_indices: self.triangles.iter().flatten().copied().collect(),
            face_sizes: vec![3; self.triangles.len()],
        }
    }
}

/// The unit cube without its top face (z = 1), `n`×`n` cells per face: one boundary loop of
/// four edges with four corners, χ = 1.
fn open_box(n: u32) -> Builder {
    let mut b = Builder::new();
    let v = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    // Faces as (origin, u, v) with u × v outward.
    let faces = [
        (v(0., 0., 0.), v(0., 1., 0.), v(1., 0., 0.)), // z = 0
        (v(0., 0., 0.), v(1., 0., 0.), v(0., 0., 1.)), // y = 0
        (v(0., 1., 0.), v(0., 0., 1.), v(1., 0., 0.)), // y = 1
        (v(0., 0., 0.), v(0., 0., 1.), v(0., 1., 0.)), // x = 0
        (v(1., 0., 0.), v(0., 1., 0.), v(0., 0., 1.)), // x = 1
    ];
    for (o, du, dv) in faces {
        let at = |i: u32, j: u32| o + du * (i as f64 / n as f64) + dv * (j as f64 / n as f64);
        for i in 0..n {
            for j in 0..n {
                b.quad(at, i, j);
            }
        }
    }
    b
}

/// The unit square bumped to `z = 0.15 sin(πx) sin(πy)` on an `m`×`m` grid (`m` even, ≥ 6),
/// without its two middle rows and columns of cells: an annulus, two boundary loops, χ = 0.
fn sheet_with_hole(m: u32) -> Builder {
    let mut b = Builder::new();
    let pi = std::f64::consts::PI;
    let at = |i: u32, j: u32| {
        let (x, y) = (i as f64 / m as f64, j as f64 / m as f64);
        let z = 0.15 * (pi * x).sin() * (pi * y).sin();
        // The sine is not exactly 0 at x = 1: keep the outer boundary in the plane z = 0.
        DVec3::new(x, y, if i % m == 0 || j % m == 0 { 0.0 } else { z })
    };
    let hole = m / 2 - 1..m / 2 + 1;
    for i in 0..m {
        for j in 0..m {
            if !(hole.contains(&i) && hole.contains(&j)) {
                b.quad(at, i, j);
            }
        }
    }
    b
}

fn with_features() -> Params {
    Params {
        features: true,
        ..Params::default()
    }
}

/// The distance from `p` to triangle `abc` (closest point by projection, else the edges).
fn distance_to_triangle(p: DVec3, [a, b, c]: [DVec3; 3]) -> f64 {
    let n = (b - a).cross(c - a).normalize();
    let q = p - n * n.dot(p - a);
    let inside = [(a, b), (b, c), (c, a)]
        .iter()
        .all(|&(u, w)| (w - u).cross(q - u).dot(n) >= -1e-15);
    let segment = |u: DVec3, w: DVec3| {
        let t = ((p - u).dot(w - u) / (w - u).length_squared()).clamp(0.0, 1.0);
        (u + (w - u) * t - p).length()
    };
    match inside {
        true => (p - q).length(),
        false => segment(a, b).min(segment(b, c)).min(segment(c, a)),
    }
}

/// Remeshes `g` with features and checks what an open G's output must keep.
fn check_open(g: &Builder, loops: usize) -> Remeshed {
    let out = remesh(&g.mesh(), &with_features(), &mut |_| true).expect("remeshes");
    // The invariant checker from scratch: the balls recomputed, the regular triangulation
    // rebuilt, an open output of an open G, its features and bounds.
    delaunay_remesh::verify_remeshed(&g.mesh(), &with_features(), &out)
        .unwrap_or_else(|e| panic!("verify: {e}"));
    let r = &out.report;
    assert!(r.converged, "{}", r.stop_reason);
    let (input, output) = (&r.topology.input, &r.topology.output);
    assert!(!input.closed && !output.closed);
    assert!(output.manifold && output.oriented);
    assert!(r.topology.preserved, "{input:?} against {output:?}");
    assert_eq!(input.per_component, output.per_component);
    let boundary_loops: usize = output.per_component.iter().map(|c| c.boundary_loops).sum();
    assert_eq!(boundary_loops, loops);
    let f = r.features.as_ref().expect("feature report");
    assert_eq!(f.figures.boundary_loops, loops);
    assert_eq!(f.broken_fans, 0);
    // Every output vertex on G (the frame's rounding is far below 1e-9).
    for (i, &p) in out.positions.iter().enumerate() {
        let d = g
            .triangles
            .iter()
            .map(|t| distance_to_triangle(p, t.map(|v| g.positions[v as usize])))
            .fold(f64::INFINITY, f64::min);
        assert!(d <= 1e-9, "output vertex {i} at {p} is {d} from G");
    }
    // The boundary and the creases: chains of output edges on G's polylines.
    let detected = features::detect(
        &g.positions,
        &g.triangles,
        &[],
        &FeatureOptions {
            angle: with_features().feature_angle,
        },
    )
    .expect("detects");
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &detected,
    };
    if let Err(e) = check_output(&ground, &out.positions, &out.triangles) {
        panic!("{e}");
    }
    out
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn an_open_box_keeps_its_rim() {
    let out = check_open(&open_box(4), 1);
    let f = out.report.features.as_ref().unwrap();
    // The bottom's 4 edges, the 4 vertical creases and the rim's 4 edges, between 8 corners.
    assert_eq!((f.figures.polylines, f.figures.corners), (12, 8));
    assert!(out.report.quality.hausdorff_relative.is_some());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_sheet_with_a_hole_keeps_both_loops() {
    let out = check_open(&sheet_with_hole(10), 2);
    assert_eq!(out.report.topology.output.euler, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn without_features_an_open_surface_is_refused() {
    for g in [open_box(2), sheet_with_hole(6)] {
        let e = remesh(&g.mesh(), &Params::default(), &mut |_| true).unwrap_err();
        assert_eq!(e.code(), "BoundaryEdges");
        let message = e.to_string();
        assert!(
            message.contains("--fill-holes") && message.contains("--features"),
            "{message}"
        );
    }
}
