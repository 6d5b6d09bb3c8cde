//! The output checker of feature protection (`features::output`): finer triangulations of a
//! box, a 20° prism, an open box, a sheet with a hole and fandisk (creases are mesh edges)
//! keep their features; every kind of mutation of them fails with its own code, naming the
//! element; the report's figures match a brute-force classification; the patch labelling
//! matches a brute-force flood fill on random meshes. Runs natively and in Chromium.

use delaunay_remesh::features::output::check_and_measure;
use delaunay_remesh::features::{
    self, check_output, kind, patch_labels, FeatureEdge, FeatureFigures, FeatureOptions, Features,
    Ground, OutputCheck, OutputFailure, OutputFailureKind,
};
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::topology::Topology;
use std::collections::BTreeMap;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// A triangle mesh.
#[derive(Clone)]
struct Mesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

impl Mesh {
    fn new() -> Mesh {
        Mesh {
            positions: Vec::new(),
            triangles: Vec::new(),
        }
    }

    fn quad(&mut self, [a, b, c, d]: [u32; 4]) {
        self.triangles.push([a, b, c]);
        self.triangles.push([a, c, d]);
    }

    fn features(&self) -> Features {
        features::detect(
            &self.positions,
            &self.triangles,
            &[],
            &FeatureOptions::default(),
        )
        .expect("detects")
    }
}

/// Checks `out` against `g` and its detected features.
fn check(g: &Mesh, out: &Mesh) -> Result<OutputCheck, OutputFailure> {
    let f = g.features();
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &f,
    };
    check_output(&ground, &out.positions, &out.triangles)
}

fn passes(g: &Mesh, out: &Mesh) -> OutputCheck {
    check(g, out).unwrap_or_else(|e| panic!("{e}"))
}

fn fails(g: &Mesh, out: &Mesh, kind: OutputFailureKind) -> OutputFailure {
    match check(g, out) {
        Ok(c) => panic!("expected {kind:?}, passed: {c:?}"),
        Err(e) => {
            assert_eq!(e.kind, kind, "{e}");
            assert_eq!(e.code(), format!("{kind:?}"));
            e
        }
    }
}

/// Each triangle cut into `k²` (linear subdivision: G's edges stay paths of edges, creases
/// mesh edges). A point is named by its barycentric weights on the vertices of G, so the
/// triangles sharing an edge share its points bit for bit.
fn subdivide(m: &Mesh, k: u32) -> Mesh {
    let mut out = Mesh::new();
    let mut ids: BTreeMap<Vec<(u32, u32)>, u32> = BTreeMap::new();
    for t in &m.triangles {
        let mut id = |i: u32, j: u32| {
            let mut key: Vec<(u32, u32)> = [(t[0], k - i - j), (t[1], i), (t[2], j)]
                .into_iter()
                .filter(|x| x.1 > 0)
                .collect();
            key.sort_unstable();
            *ids.entry(key.clone()).or_insert_with(|| {
                let p = key.iter().fold(DVec3::ZERO, |p, &(v, w)| {
                    p + m.positions[v as usize] * (w as f64 / k as f64)
                });
                out.positions.push(p);
                out.positions.len() as u32 - 1
            })
        };
        for j in 0..k {
            for i in 0..k - j {
                let (a, b, c) = (id(i, j), id(i + 1, j), id(i, j + 1));
                out.triangles.push([a, b, c]);
                if i + j + 1 < k {
                    let d = id(i + 1, j + 1);
                    out.triangles.push([b, d, c]);
                }
            }
        }
    }
    out
}

/// A box `[0,a]×[0,b]×[0,c]`, `n` quads along each edge of each face, without its top when
/// `open`.
fn boxed(size: DVec3, n: u32, open: bool) -> Mesh {
    let mut m = Mesh::new();
    let mut ids = BTreeMap::new();
    let mut vertex = |m: &mut Mesh, g: [u32; 3]| {
        *ids.entry(g).or_insert_with(|| {
            m.positions.push(DVec3::new(
                size.x * g[0] as f64 / n as f64,
                size.y * g[1] as f64 / n as f64,
                size.z * g[2] as f64 / n as f64,
            ));
            m.positions.len() as u32 - 1
        })
    };
    let faces: [(usize, u32, usize, usize); 6] = [
        (2, 0, 1, 0),
        (2, n, 0, 1),
        (1, 0, 0, 2),
        (1, n, 2, 0),
        (0, 0, 2, 1),
        (0, n, 1, 2),
    ];
    for (axis, value, u, v) in faces {
        if open && axis == 2 && value == n {
            continue;
        }
        for j in 0..n {
            for i in 0..n {
                let mut corner = |di: u32, dj: u32| {
                    let mut g = [0u32; 3];
                    g[axis] = value;
                    g[u] = i + di;
                    g[v] = j + dj;
                    vertex(&mut m, g)
                };
                let q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
                m.quad(q);
            }
        }
    }
    m
}

/// A prism of height 1 over a triangle with a `apex`° angle at the origin (sides of length 1
/// from it): 5 faces, 2 of them triangles.
fn prism(apex: f64) -> Mesh {
    let h = (apex / 2.0).to_radians();
    let base = [
        DVec3::ZERO,
        DVec3::new(h.cos(), -h.sin(), 0.0),
        DVec3::new(h.cos(), h.sin(), 0.0),
    ];
    let mut m = Mesh::new();
    for z in [0.0, 1.0] {
        for p in base {
            m.positions.push(DVec3::new(p.x, p.y, z));
        }
    }
    m.triangles.push([0, 2, 1]);
    m.triangles.push([3, 4, 5]);
    for i in 0..3u32 {
        let j = (i + 1) % 3;
        m.quad([i, j, 3 + j, 3 + i]);
    }
    m
}

/// A unit square sheet in `z = 0`, `n × n` quads, without those for which `hole(i, j)`.
fn sheet(n: u32, hole: impl Fn(u32, u32) -> bool) -> Mesh {
    let mut m = Mesh::new();
    for j in 0..=n {
        for i in 0..=n {
            m.positions
                .push(DVec3::new(i as f64 / n as f64, j as f64 / n as f64, 0.0));
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            if !hole(i, j) {
                m.quad([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    m
}

fn fandisk() -> Mesh {
    let obj = parse_obj(include_str!("data/fandisk.obj")).expect("parses");
    let m = &obj.mesh;
    let mut triangles = Vec::new();
    let mut at = 0usize;
    for &size in &m.face_sizes {
        let f = &m.face_indices[at..at + size as usize];
        for k in 1..f.len() - 1 {
            triangles.push([f[0], f[k], f[k + 1]]);
        }
        at += size as usize;
    }
    Mesh {
        positions: m.positions.clone(),
        triangles,
    }
}

/// The vertex of `m` at `p`.
fn vertex_at(m: &Mesh, p: DVec3) -> u32 {
    m.positions
        .iter()
        .position(|&q| q == p)
        .expect("a vertex there") as u32
}

/// The two triangles of the edge `ab` (the one running a → b first).
fn triangles_of_edge(m: &Mesh, a: u32, b: u32) -> [usize; 2] {
    let runs = |t: &[u32; 3], x: u32, y: u32| (0..3).any(|k| t[k] == x && t[(k + 1) % 3] == y);
    let find = |x, y| m.triangles.iter().position(|t| runs(t, x, y)).unwrap();
    [find(a, b), find(b, a)]
}

fn third(t: [u32; 3], a: u32, b: u32) -> u32 {
    *t.iter().find(|&&v| v != a && v != b).unwrap()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_finer_box_keeps_its_corners_edges_and_faces() {
    let size = DVec3::new(1.0, 2.0, 0.5);
    let g = boxed(size, 1, false);
    let c = passes(&g, &boxed(size, 8, false));
    assert_eq!((c.corners, c.polylines, c.patches), (8, 12, 6));
    // 12 edges of 8 output edges each; the vertices on them: 8 corners and 7 per edge.
    assert_eq!(c.chain_edges, 96);
    assert_eq!(c.feature_vertices, 8 + 12 * 7);
    assert_eq!(c.max_chord_deviation, 0.0);
    // The linear subdivision of the same box passes too, and so does G itself.
    passes(&g, &subdivide(&g, 5));
    passes(&g, &g);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_finer_twenty_degree_prism_keeps_its_features() {
    let g = prism(20.0);
    let f = g.features();
    assert_eq!((f.corners.len(), f.polylines.len()), (6, 9));
    let c = passes(&g, &subdivide(&g, 6));
    assert_eq!((c.corners, c.polylines, c.patches), (6, 9, 5));
    assert_eq!(c.chain_edges, 9 * 6);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn an_open_box_keeps_its_boundary_loop() {
    let size = DVec3::new(1.0, 1.0, 1.0);
    let g = boxed(size, 1, true);
    let f = g.features();
    assert_eq!(f.boundary_loops, 1);
    let out = boxed(size, 6, true);
    let c = passes(&g, &out);
    assert_eq!((c.corners, c.polylines, c.patches), (8, 12, 5));
    // Closing the top is refused: the lid is not on G.
    let closed = boxed(size, 6, false);
    let e = fails(&g, &closed, OutputFailureKind::VertexOffSurface);
    assert_eq!(e.position.unwrap().z, 1.0, "{e}");
    // Opening the closed box is refused: the rim of the removed face is G's crease, not its
    // boundary, and the face is missing.
    let gc = boxed(size, 1, false);
    let e = fails(&gc, &out, OutputFailureKind::PatchMissing);
    assert!(e.patch.is_some() && e.position.unwrap().z == 1.0, "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_sheet_with_a_hole_keeps_both_loops() {
    let hole = |i: u32, j: u32| (1..3).contains(&i) && (1..3).contains(&j);
    let g = sheet(4, hole);
    let f = g.features();
    assert_eq!(
        (f.corners.len(), f.polylines.len(), f.boundary_loops),
        (0, 2, 2)
    );
    let c = passes(&g, &subdivide(&g, 3));
    assert_eq!((c.corners, c.polylines, c.patches), (0, 2, 1));
    // Without its outer ring of quads, the output has no vertex on the outer loop.
    let inner = sheet(12, |i, j| {
        i == 0 || j == 0 || i == 11 || j == 11 || (3..9).contains(&i) && (3..9).contains(&j)
    });
    let e = fails(&g, &inner, OutputFailureKind::PolylineMissing);
    assert!(e.polyline.is_some(), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn fandisk_keeps_its_features_against_itself() {
    let g = fandisk();
    let f = g.features();
    let c = passes(&g, &g);
    assert_eq!(
        (c.corners, c.polylines),
        (f.corners.len(), f.polylines.len())
    );
    assert!(c.patches > 10 && c.corners > 10, "{c:?}");
    // Every feature edge of G is a chain edge of the output, and no other.
    assert_eq!(c.chain_edges, f.edges.len());
    assert_eq!(c.max_chord_deviation, 0.0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn an_edge_flipped_across_a_crease_breaks_its_chain() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    // The crease along x at y = z = 0, between (0.25, 0, 0) and (0.5, 0, 0).
    let (a, b) = (
        vertex_at(&out, DVec3::new(0.25, 0.0, 0.0)),
        vertex_at(&out, DVec3::new(0.5, 0.0, 0.0)),
    );
    let [t1, t2] = triangles_of_edge(&out, a, b);
    let (c, d) = (
        third(out.triangles[t1], a, b),
        third(out.triangles[t2], a, b),
    );
    out.triangles[t1] = [a, d, c];
    out.triangles[t2] = [b, c, d];
    let e = fails(&g, &out, OutputFailureKind::PolylineBroken);
    let f = g.features();
    let line = &f.polylines[e.polyline.unwrap() as usize];
    let ends = [line.vertices[0], *line.vertices.last().unwrap()].map(|v| g.positions[v as usize]);
    assert!(ends.iter().all(|p| p.y == 0.0 && p.z == 0.0), "{e}");
    assert_eq!(e.position, Some(DVec3::new(0.25, 0.0, 0.0)), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_corner_moved_off_is_missing() {
    let g = prism(20.0);
    let mut out = subdivide(&g, 4);
    let v = vertex_at(&out, DVec3::new(0.0, 0.0, 1.0));
    out.positions[v as usize] += DVec3::new(0.01, 0.0, 0.0);
    let e = fails(&g, &out, OutputFailureKind::CornerMissing);
    let f = g.features();
    let corner = f.corners[e.corner.unwrap() as usize];
    assert_eq!(g.positions[corner as usize], DVec3::new(0.0, 0.0, 1.0));
    assert_eq!(e.vertex, Some(v), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_crease_vertex_removed_breaks_the_chain() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    let w = vertex_at(&out, DVec3::new(0.5, 0.0, 0.0));
    // Its link, in order, from its triangles `w p q` (edges p → q).
    let around: Vec<usize> = (0..out.triangles.len())
        .filter(|&t| out.triangles[t].contains(&w))
        .collect();
    let next: BTreeMap<u32, u32> = around
        .iter()
        .map(|&t| {
            let mut tri = out.triangles[t];
            while tri[0] != w {
                tri.rotate_left(1);
            }
            (tri[1], tri[2])
        })
        .collect();
    // Fan the hole from a link vertex off the crease (on the face z = 0, y > 0).
    let x = *next
        .keys()
        .find(|&&v| out.positions[v as usize].y > 0.0)
        .unwrap();
    let mut fan = Vec::new();
    let mut p = x;
    loop {
        let q = next[&p];
        if p != x && q != x {
            fan.push([x, p, q]);
        }
        p = q;
        if p == x {
            break;
        }
    }
    let mut kept: Vec<[u32; 3]> = (0..out.triangles.len())
        .filter(|t| !around.contains(t))
        .map(|t| out.triangles[t])
        .collect();
    kept.extend(fan);
    out.triangles = kept;
    let e = fails(&g, &out, OutputFailureKind::PolylineBroken);
    assert_eq!(e.position, Some(DVec3::new(0.25, 0.0, 0.0)), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_triangle_spanning_two_patches_straddles() {
    let g = prism(20.0);
    let mut out = subdivide(&g, 4);
    // A triangle from a point inside the bottom face to two points inside a side face.
    let inside = |m: &Mesh, z: f64| {
        (0..m.positions.len() as u32)
            .find(|&v| {
                let p = m.positions[v as usize];
                p.z == z
                    && p.y.abs() < 0.9 * p.x * 10f64.to_radians().tan()
                    && p.x < 0.9
                    && p.x > 0.1
            })
            .unwrap()
    };
    let a = inside(&out, 0.0);
    let side: Vec<u32> = (0..out.positions.len() as u32)
        .filter(|&v| {
            let p = out.positions[v as usize];
            p.z > 0.1 && p.z < 0.9 && p.x > 0.1 && p.x < 0.9 && p.y > 0.0
        })
        .take(2)
        .collect();
    out.triangles.push([a, side[0], side[1]]);
    let e = fails(&g, &out, OutputFailureKind::TriangleStraddles);
    assert_eq!(e.triangle, Some(out.triangles.len() as u32 - 1), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn an_output_patch_across_a_crease_is_mixed() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    // The chain goes a → m → b; two triangles on an extra edge a b join the faces y = 0 and
    // z = 0 across the crease, each on one face.
    let p = |x, y, z| vertex_at(&out, DVec3::new(x, y, z));
    let (a, b) = (p(0.25, 0.0, 0.0), p(0.75, 0.0, 0.0));
    let (x, y) = (p(0.5, 0.5, 0.0), p(0.5, 0.0, 0.5));
    out.triangles.push([a, b, x]);
    out.triangles.push([b, a, y]);
    let e = fails(&g, &out, OutputFailureKind::PatchMixed);
    assert!(
        e.triangle.unwrap() as usize >= out.triangles.len() - 2,
        "{e}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_stray_piece_splits_its_patch() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    let n = out.positions.len() as u32;
    out.positions.extend([
        DVec3::new(0.3, 0.3, 1.0),
        DVec3::new(0.4, 0.3, 1.0),
        DVec3::new(0.3, 0.4, 1.0),
    ]);
    out.triangles.push([n, n + 1, n + 2]);
    let e = fails(&g, &out, OutputFailureKind::PatchSplit);
    assert_eq!(e.triangle, Some(out.triangles.len() as u32 - 1), "{e}");
    assert!(e.patch.is_some());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_handle_on_a_face_changes_its_topology() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 6, false);
    // Two square holes in the top face, joined by a flat tube (its vertices on the face).
    let p = |i: u32, j: u32| vertex_at(&out, DVec3::new(i as f64 / 6.0, j as f64 / 6.0, 1.0));
    let square = |i, j| [p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)];
    let (q1, q2) = (square(1, 1), square(4, 4));
    let inside = |t: &[u32; 3], q: &[u32; 4]| t.iter().all(|v| q.contains(v));
    out.triangles.retain(|t| !inside(t, &q1) && !inside(t, &q2));
    for k in 0..4 {
        let (a, b) = (q1[k], q1[(k + 1) % 4]);
        let (c, d) = (q2[(8 - k - 1) % 4], q2[(8 - k) % 4]);
        out.quad([a, b, c, d]);
    }
    let e = fails(&g, &out, OutputFailureKind::PatchTopology);
    // The counts before the failure: G's, and the chains, all found.
    assert_eq!(
        (e.counts.corners, e.counts.polylines, e.counts.patches),
        (8, 12, 6)
    );
    assert_eq!(e.counts.chain_edges, 12 * 6);
    assert!(e.message.contains("Euler characteristic 1"), "{e}");
    assert!(e.message.contains(" -1 and 1"), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_split_crease_edge_opens_a_boundary() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    // A T-junction: the vertex m in the middle of a crease edge ab splits one triangle only.
    let (a, b) = (
        vertex_at(&out, DVec3::new(0.25, 0.0, 0.0)),
        vertex_at(&out, DVec3::new(0.5, 0.0, 0.0)),
    );
    let [t1, _] = triangles_of_edge(&out, a, b);
    let c = third(out.triangles[t1], a, b);
    let m = out.positions.len() as u32;
    out.positions.push(DVec3::new(0.375, 0.0, 0.0));
    out.triangles[t1] = [a, m, c];
    out.triangles.push([m, b, c]);
    fails(&g, &out, OutputFailureKind::BoundaryMismatch);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_crease_vertex_passed_by_is_off_the_chain() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    // A stray triangle with a vertex on the crease inside a chain edge.
    let n = out.positions.len() as u32;
    out.positions.extend([
        DVec3::new(0.375, 0.0, 0.0),
        DVec3::new(0.4, 0.1, 0.0),
        DVec3::new(0.35, 0.1, 0.0),
    ]);
    out.triangles.push([n, n + 1, n + 2]);
    let e = fails(&g, &out, OutputFailureKind::VertexOffChain);
    assert_eq!(e.vertex, Some(n), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_vertex_off_g_and_a_bad_triangle_are_named() {
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let mut out = boxed(size, 4, false);
    let v = vertex_at(&out, DVec3::new(0.5, 0.5, 1.0));
    out.positions[v as usize].z += 1e-3;
    let e = fails(&g, &out, OutputFailureKind::VertexOffSurface);
    assert_eq!(e.vertex, Some(v), "{e}");
    // Within the tolerance (1e-9 of the diagonal) the vertex is still on G.
    out.positions[v as usize].z = 1.0 + 1e-10;
    passes(&g, &out);
    out.triangles.push([0, 0, 1]);
    let e = fails(&g, &out, OutputFailureKind::BadOutputTriangle);
    assert_eq!(e.triangle, Some(out.triangles.len() as u32 - 1));
    let k = out.triangles.len() - 1;
    out.triangles[k] = [0, 1, out.positions.len() as u32];
    fails(&g, &out, OutputFailureKind::BadOutputTriangle);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_figures_split_angles_at_and_away_from_features() {
    let g = prism(20.0);
    let out = subdivide(&g, 5);
    let f = g.features();
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &f,
    };
    let (check, figures) = check_and_measure(&ground, 60.0, &out.positions, &out.triangles);
    check.expect("passes");
    let figures = figures.expect("figures");
    assert_eq!(
        figures,
        FeatureFigures::measure(&ground, 60.0, &out.positions, &out.triangles)
    );
    // Brute force: a vertex is on a feature when it is on an edge of the prism, i.e. on two
    // of its faces' planes (z = 0, z = 1, and the three sides).
    let h = 10f64.to_radians();
    let on_planes = |p: DVec3| {
        let planes = [
            p.z.abs(),
            (p.z - 1.0).abs(),
            (p.x * h.sin() + p.y * h.cos()).abs(),
            (p.x * h.sin() - p.y * h.cos()).abs(),
            (p.x - h.cos()).abs(),
        ];
        planes.iter().filter(|&&d| d < 1e-12).count()
    };
    let on = |v: u32| on_planes(out.positions[v as usize]) >= 2;
    let min_angle = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|v| out.positions[v as usize]);
        let ang = |p: DVec3, q: DVec3, r: DVec3| (q - p).angle_between(r - p).to_degrees();
        ang(a, b, c).min(ang(b, c, a)).min(ang(c, a, b))
    };
    let (at, away): (Vec<_>, Vec<_>) = out.triangles.iter().partition(|t| t.iter().any(|&v| on(v)));
    assert_eq!(figures.triangles_at_features, at.len());
    assert_eq!(figures.triangles_away, away.len());
    let fold = |ts: &[&[u32; 3]]| {
        ts.iter()
            .map(|t| min_angle(t))
            .fold(f64::INFINITY, f64::min)
    };
    let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
    assert!(close(figures.min_angle_at_features_deg.unwrap(), fold(&at)));
    assert!(close(figures.min_angle_away_deg.unwrap(), fold(&away)));
    // The side of 2 sin 10° by 1 is cut into right triangles of its shape, at features and
    // away: both smallest angles are its atan(2 sin 10°) = 19.1°.
    let side = (2.0 * 10f64.to_radians().sin()).atan().to_degrees();
    assert!(close(figures.min_angle_at_features_deg.unwrap(), side));
    assert!(close(figures.min_angle_away_deg.unwrap(), side));
    assert_eq!(
        (
            figures.polylines,
            figures.corners,
            figures.patches,
            figures.feature_edges
        ),
        (9, 6, 5, 9)
    );
    assert_eq!(
        figures.feature_vertices,
        (0..out.positions.len() as u32).filter(|&v| on(v)).count()
    );
}

/// A small deterministic generator (xorshift).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn patch_labels_match_a_brute_force_flood_fill() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for round in 0..60 {
        // A random soup of triangles on few vertices (non-manifold edges happen), and a random
        // share of its edges as features.
        let n = 4 + rng.below(12) as u32;
        let count = 1 + rng.below(40) as usize;
        let mut triangles = Vec::new();
        while triangles.len() < count {
            let t = [0, 1, 2].map(|_| rng.below(n as u64) as u32);
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                triangles.push(t);
            }
        }
        let topology = Topology::of(&triangles, n as usize);
        let share = rng.below(4);
        let edges: Vec<FeatureEdge> = topology
            .edges
            .iter()
            .filter(|_| rng.below(4) < share)
            .map(|&ends| FeatureEdge {
                ends,
                kinds: kind::USER,
            })
            .collect();
        let f = Features {
            edges,
            ..Features::default()
        };
        let (labels, patches) = patch_labels(&triangles, &topology, &f);
        // Brute force: flood fill over every pair of triangles sharing a non-feature edge.
        let key = |a: u32, b: u32| [a.min(b), a.max(b)];
        let edges_of = |t: &[u32; 3]| [key(t[0], t[1]), key(t[1], t[2]), key(t[2], t[0])];
        let feature = |e: &[u32; 2]| f.edges.iter().any(|x| &x.ends == e);
        let linked = |s: usize, t: usize| {
            edges_of(&triangles[s])
                .iter()
                .any(|e| !feature(e) && edges_of(&triangles[t]).contains(e))
        };
        let mut brute = vec![u32::MAX; triangles.len()];
        let mut next = 0;
        for s in 0..triangles.len() {
            if brute[s] != u32::MAX {
                continue;
            }
            brute[s] = next;
            let mut stack = vec![s];
            while let Some(x) = stack.pop() {
                let reached: Vec<usize> = (0..triangles.len())
                    .filter(|&y| brute[y] == u32::MAX && linked(x, y))
                    .collect();
                for y in reached {
                    brute[y] = next;
                    stack.push(y);
                }
            }
            next += 1;
        }
        assert_eq!(labels, brute, "round {round}: {triangles:?}");
        assert_eq!(patches, next as usize);
    }
}

/// A result whose output is `m` itself, with the feature figures of `m` on `g`.
fn as_result(g: &Mesh, m: &Mesh) -> delaunay_remesh::refine::Remeshed {
    let f = g.features();
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &f,
    };
    let report = delaunay_remesh::refine::report::Report {
        features: Some(delaunay_remesh::refine::report::FeatureReport {
            figures: FeatureFigures::measure(&ground, 60.0, &m.positions, &m.triangles),
            ..Default::default()
        }),
        ..Default::default()
    };
    delaunay_remesh::refine::Remeshed {
        positions: m.positions.clone(),
        triangles: m.triangles.clone(),
        report,
        working_positions: None,
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn verify_checks_features_only_when_the_run_had_them() {
    use delaunay_remesh::input::PolygonMesh;
    use delaunay_remesh::refine::verify::verify_features;
    use delaunay_remesh::refine::Params;
    // The feature check: a finer box passes; the report's figures must be the output's.
    let size = DVec3::ONE;
    let g = boxed(size, 1, false);
    let s = delaunay_remesh::surface::Surface::from_oriented_triangles(
        g.positions.clone(),
        g.triangles.clone(),
        (0..g.triangles.len() as u32).collect(),
        g.triangles.len(),
    );
    let f = g.features();
    let out = as_result(&g, &boxed(size, 4, false));
    verify_features(&s, &f, &out).expect("a finer box keeps the features");
    let mut lying = out.clone();
    lying
        .report
        .features
        .as_mut()
        .unwrap()
        .figures
        .min_angle_away_deg = Some(50.0);
    let e = verify_features(&s, &f, &lying).unwrap_err();
    assert!(e.contains("feature figures"), "{e}");
    let mut lying = out.clone();
    lying.report.features.as_mut().unwrap().figures.corners = 7;
    assert!(verify_features(&s, &f, &lying).is_err());
    let mut flipped = boxed(size, 4, false);
    flipped
        .triangles
        .retain(|t| !t.iter().all(|&v| flipped.positions[v as usize].z == 1.0));
    let e = verify_features(&s, &f, &as_result(&g, &flipped)).unwrap_err();
    assert!(e.contains("PatchMissing"), "{e}");

    // Through the remesher: a run without features is verified as before; the same result
    // claiming features on is checked against them (the remesher does not protect them yet,
    // so at least one crease is not a chain: refused either way, with a named failure).
    let positions = (0..8)
        .map(|i| DVec3::new((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2) as f64))
        .collect();
    let face_indices = vec![
        0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 1, 3, 7, 5, 0, 4, 6, 2,
    ];
    let mesh = PolygonMesh {
        positions,
        face_indices,
        face_sizes: vec![4; 6],
    };
    let params = Params {
        lambda: 0.2,
        max_vertices: 5000,
        ..Params::default()
    };
    let run = delaunay_remesh::remesh(&mesh, &params, &mut |_| true).expect("remeshes");
    assert!(run.report.features.is_none());
    delaunay_remesh::verify_remeshed(&mesh, &params, &run).expect("verifies");
    let json = serde_json::to_string(&run.report).unwrap();
    assert!(!json.contains("\"features\""), "{json}");
    let mut claimed = run.clone();
    claimed.report.features = Some(delaunay_remesh::refine::report::FeatureReport {
        figures: FeatureFigures {
            feature_angle: 60.0,
            ..FeatureFigures::default()
        },
        ..Default::default()
    });
    let e = delaunay_remesh::verify_remeshed(&mesh, &params, &claimed).unwrap_err();
    assert!(e.contains("does not keep G's features"), "{e}");
}

/// A closed cylinder of radius 1 and height 1: `k` sides starting at angle `phase · 2π/k`,
/// `rows` rows, a centre vertex on each cap.
fn cylinder(k: u32, rows: u32, phase: f64) -> Mesh {
    let mut m = Mesh::new();
    for row in 0..=rows {
        for i in 0..k {
            let a = std::f64::consts::TAU * (i as f64 + phase) / k as f64;
            m.positions
                .push(DVec3::new(a.cos(), a.sin(), row as f64 / rows as f64));
        }
    }
    m.positions.push(DVec3::ZERO);
    m.positions.push(DVec3::new(0.0, 0.0, 1.0));
    let (bottom, top) = (k * (rows + 1), k * (rows + 1) + 1);
    for row in 0..rows {
        for i in 0..k {
            let j = (i + 1) % k;
            m.quad([
                row * k + i,
                row * k + j,
                (row + 1) * k + j,
                (row + 1) * k + i,
            ]);
        }
    }
    for i in 0..k {
        let j = (i + 1) % k;
        m.triangles.push([bottom, j, i]);
        m.triangles.push([top, rows * k + i, rows * k + j]);
    }
    m
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn chains_may_skip_polyline_vertices_and_report_their_chord_deviation() {
    // G: 24 sides; its two circles are closed loops without corners. The outputs keep every
    // other vertex of them, starting at G's first vertex or not (then the loop's chain starts
    // past it and its closing edge wraps around it).
    let g = cylinder(24, 1, 0.0);
    let f = g.features();
    assert_eq!((f.corners.len(), f.polylines.len()), (0, 2));
    assert!(f.polylines.iter().all(|p| p.closed));
    // The chord over 30° passes 1 − cos 15° inside the skipped vertex; the diagonal is √9.
    let expected = (1.0 - 15f64.to_radians().cos()) / 3.0;
    for phase in [0.0, 0.5] {
        let c = passes(&g, &cylinder(12, 3, phase));
        assert_eq!((c.polylines, c.patches, c.chain_edges), (2, 3, 24));
        assert!(
            (c.max_chord_deviation - expected).abs() < 1e-12,
            "{} against {expected}",
            c.max_chord_deviation
        );
    }
    // G's first vertex on each circle pushed out to radius 1.1: the chord over it is the
    // closing edge of each loop's chain (which starts at 15°), and the farthest.
    let mut bulged = g.clone();
    bulged.positions[0].x = 1.1;
    bulged.positions[24].x = 1.1;
    let c = passes(&bulged, &cylinder(12, 3, 0.5));
    let expected = (1.1 - 15f64.to_radians().cos()) / 9.41f64.sqrt();
    assert!((c.max_chord_deviation - expected).abs() < 1e-12, "{c:?}");
    // With all 24 vertices the chords are G's edges.
    assert!(passes(&g, &cylinder(24, 2, 0.0)).max_chord_deviation < 1e-15);
    // Caps fanned from a vertex of their circle (the centres left unused): every vertex of a
    // cap is on the circle, on both the cap's and the side's closure; the cap's triangles are
    // the cap's, the nearest to their centroid.
    let mut fanned = cylinder(12, 2, 0.0);
    let (k, rows) = (12u32, 2u32);
    fanned
        .triangles
        .retain(|t| t.iter().all(|&v| v < k * (rows + 1)));
    for i in 1..k - 1 {
        fanned.triangles.push([0, i + 1, i]);
        let top = rows * k;
        fanned.triangles.push([top, top + i, top + i + 1]);
    }
    let c = passes(&g, &fanned);
    assert_eq!((c.patches, c.chain_edges), (3, 24));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn feature_vertices_match_a_brute_force_distance_test() {
    // Points on fandisk's feature edges, triangles and vertices, moved off by half or twice
    // the tolerance; on a feature when within the tolerance of a feature edge by brute force.
    let g = fandisk();
    let f = g.features();
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &f,
    };
    let lo = g.positions.iter().fold(DVec3::INFINITY, |a, &p| a.min(p));
    let hi = g
        .positions
        .iter()
        .fold(DVec3::NEG_INFINITY, |a, &p| a.max(p));
    let tol = 1e-9 * (hi - lo).length();
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut unit = || (rng.next() >> 11) as f64 / (1u64 << 53) as f64;
    let mut points = Vec::new();
    for i in 0..1500 {
        let p = match i % 3 {
            0 => {
                let e = f.edges[(unit() * f.edges.len() as f64) as usize % f.edges.len()];
                let [a, b] = e.ends.map(|v| g.positions[v as usize]);
                a + (b - a) * unit()
            }
            1 => {
                let t =
                    g.triangles[(unit() * g.triangles.len() as f64) as usize % g.triangles.len()];
                let [a, b, c] = t.map(|v| g.positions[v as usize]);
                let (u, v) = (unit(), unit());
                let (u, v) = if u + v > 1.0 {
                    (1.0 - u, 1.0 - v)
                } else {
                    (u, v)
                };
                a + (b - a) * u + (c - a) * v
            }
            _ => g.positions[(unit() * g.positions.len() as f64) as usize % g.positions.len()],
        };
        let dir = DVec3::new(unit() - 0.5, unit() - 0.5, unit() - 0.5).normalize_or_zero();
        let off = [0.0, 0.5, 2.0][(i / 3) % 3] * tol;
        points.push(p + dir * off);
    }
    let on = |q: DVec3| {
        f.edges.iter().any(|e| {
            let [a, b] = e.ends.map(|v| g.positions[v as usize]);
            let t = ((q - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
            (q - (a + (b - a) * t)).length() <= tol
        })
    };
    let brute = points.iter().filter(|&&q| on(q)).count();
    // Every point is a vertex of some triangle (the checker looks at used vertices only).
    let n = points.len() as u32;
    let triangles: Vec<[u32; 3]> = (0..n).map(|i| [i, (i + 1) % n, (i + 2) % n]).collect();
    let figures = FeatureFigures::measure(&ground, 60.0, &points, &triangles);
    assert_eq!(figures.feature_vertices, brute);
    assert!(brute > 300 && brute < 1200, "{brute}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_smooth_model_has_one_patch_and_a_converged_remesh_keeps_it() {
    // Without features the check is G's topology patch by patch: one patch, the sphere.
    let obj = parse_obj(include_str!("data/coarse_bumpy_sphere.obj")).expect("parses");
    let g = Mesh {
        positions: obj.mesh.positions.clone(),
        triangles: obj
            .mesh
            .face_indices
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]])
            .collect(),
    };
    assert!(obj.mesh.face_sizes.iter().all(|&s| s == 3));
    let f = g.features();
    assert!(f.edges.is_empty());
    let params = delaunay_remesh::refine::Params {
        lambda: 0.1,
        ..Default::default()
    };
    let mut run = delaunay_remesh::remesh(&obj.mesh, &params, &mut |_| true).expect("remeshes");
    assert!(run.report.converged && run.report.topology.preserved);
    let out = Mesh {
        positions: run.positions.clone(),
        triangles: run.triangles.clone(),
    };
    let c = passes(&g, &out);
    assert_eq!(
        (c.corners, c.polylines, c.patches, c.chain_edges),
        (0, 0, 1, 0)
    );
    // Claimed as a run with features, it passes `verify` with its figures, not with others.
    let ground = Ground {
        positions: &g.positions,
        triangles: &g.triangles,
        features: &f,
    };
    let figures = FeatureFigures::measure(&ground, 60.0, &out.positions, &out.triangles);
    assert_eq!(figures.triangles_at_features, 0);
    assert_eq!(figures.min_angle_at_features_deg, None);
    assert_eq!(
        figures.min_angle_away_deg,
        Some(run.report.quality.min_angle_deg)
    );
    run.report.features = Some(delaunay_remesh::refine::report::FeatureReport {
        figures,
        ..Default::default()
    });
    delaunay_remesh::verify_remeshed(&obj.mesh, &params, &run).expect("verifies");
    run.report.features.as_mut().unwrap().figures.patches = 2;
    let e = delaunay_remesh::verify_remeshed(&obj.mesh, &params, &run).unwrap_err();
    assert!(e.contains("feature figures"), "{e}");
}
