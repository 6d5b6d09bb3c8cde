//! User feature edges in the remesh (`Params::feature_edges`; JS `featureEdges`, the OBJ's
//! `l` lines with `--features`, issue 14): a polyline across a flat face of a box (no
//! dihedral angle, so detection alone never finds it) comes out as a chain of output edges
//! lying on it when it is given, and not when it is not; the ids are those of the mesh as
//! given (a welded copy of a vertex names it too); `verify_remeshed` checks the output against
//! the same edges and says so when it is given other ones; a pair that is no edge of the
//! surface gets the error code `remesh info` gives it, naming the pair and its OBJ line.
//! Runs natively and in Chromium.

use delaunay_remesh::features::UserEdge;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::{remesh, verify_remeshed};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// The unit box with `n`×`n` quads per face, each cut into two triangles, as OBJ text.
fn box_obj(n: u32) -> String {
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut text = String::new();
    let mut faces = String::new();
    let mut id = |p: [f64; 3], text: &mut String| match positions.iter().position(|&q| q == p) {
        Some(i) => i + 1,
        None => {
            positions.push(p);
            text.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
            positions.len()
        }
    };
    let c = |i: u32| i as f64 / n as f64;
    // Each face: a corner and two edge directions (counter-clockwise from outside).
    let sides: [([f64; 3], [f64; 3], [f64; 3]); 6] = [
        ([0., 0., 0.], [0., 1., 0.], [1., 0., 0.]),
        ([0., 0., 1.], [1., 0., 0.], [0., 1., 0.]),
        ([0., 0., 0.], [1., 0., 0.], [0., 0., 1.]),
        ([0., 1., 0.], [0., 0., 1.], [1., 0., 0.]),
        ([0., 0., 0.], [0., 0., 1.], [0., 1., 0.]),
        ([1., 0., 0.], [0., 1., 0.], [0., 0., 1.]),
    ];
    for (o, u, w) in sides {
        let at = |i: u32, j: u32| [0, 1, 2].map(|k| o[k] + u[k] * c(i) + w[k] * c(j));
        for i in 0..n {
            for j in 0..n {
                let q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                    .map(|p| id(p, &mut text));
                faces.push_str(&format!("f {} {} {}\n", q[0], q[1], q[2]));
                faces.push_str(&format!("f {} {} {}\n", q[0], q[2], q[3]));
            }
        }
    }
    text + &faces
}

/// The 0-based id of the vertex at `p`.
fn at(mesh: &PolygonMesh, p: DVec3) -> u32 {
    mesh.positions
        .iter()
        .position(|&q| q == p)
        .expect("a vertex") as u32
}

/// The box of `n` = 4 cells per face and the edges of the line `y = 0.5` across its top face
/// (`z = 1`), from `x = 0` to `x = 1`: interior edges of a flat face.
fn box_with_line() -> (PolygonMesh, Vec<UserEdge>) {
    let mesh = parse_obj(&box_obj(4)).expect("parses").mesh;
    let ids: Vec<u32> = (0..=4)
        .map(|i| at(&mesh, DVec3::new(i as f64 / 4.0, 0.5, 1.0)))
        .collect();
    let flat: Vec<u32> = ids.windows(2).flatten().copied().collect();
    (mesh, UserEdge::from_pairs(&flat))
}

fn protected(feature_edges: Vec<UserEdge>) -> Params {
    Params {
        features: true,
        feature_edges,
        ..Params::default()
    }
}

fn run(mesh: &PolygonMesh, params: &Params) -> Remeshed {
    let out = remesh(mesh, params, &mut |_| true).expect("remeshes");
    verify_remeshed(mesh, params, &out).unwrap_or_else(|e| panic!("{e}\n{:#?}", out.report));
    assert!(out.report.converged, "{}", out.report.stop_reason);
    out
}

/// Whether the segment `y = 0.5, z = 1`, `0 ≤ x ≤ 1` is a chain of output edges: the output
/// vertices on it, in order of `x`, start at `x = 0`, end at `x = 1`, and each two consecutive
/// ones are joined by an output edge.
fn line_is_a_chain(out: &Remeshed) -> bool {
    let eps = 1e-9;
    let p = &out.positions;
    let mut on: Vec<(f64, u32)> = (0..p.len() as u32)
        .filter(|&v| {
            let x = p[v as usize];
            (x.y - 0.5).abs() <= eps && (x.z - 1.0).abs() <= eps
        })
        .map(|v| (p[v as usize].x, v))
        .collect();
    on.sort_by(|a, b| a.0.total_cmp(&b.0));
    let edges: std::collections::HashSet<(u32, u32)> = out
        .triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    on.len() >= 2
        && on[0].0.abs() <= eps
        && (on[on.len() - 1].0 - 1.0).abs() <= eps
        && on
            .windows(2)
            .all(|w| edges.contains(&(w[0].1.min(w[1].1), w[0].1.max(w[1].1))))
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_user_edge_on_a_flat_face_is_kept_only_when_given() {
    let (mesh, line) = box_with_line();
    let given = run(&mesh, &protected(line.clone()));
    assert!(line_is_a_chain(&given), "the given line is not kept");
    let f = given.report.features.as_ref().expect("feature report");
    assert_eq!(f.figures.user_edges, line.len());
    // The box's 12 creases and the line, split where it meets two of them.
    assert_eq!(f.figures.feature_edges, 12 * 4 + line.len());
    assert_eq!(f.figures.corners, 8 + 2);
    assert_eq!(f.broken_fans, 0);
    // Without it, the flat face is remeshed freely: no chain of edges along the line.
    let detected = run(&mesh, &protected(Vec::new()));
    assert!(!line_is_a_chain(&detected), "kept without being given");
    assert_eq!(
        detected
            .report
            .features
            .as_ref()
            .unwrap()
            .figures
            .user_edges,
        0
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn ids_are_those_of_the_mesh_as_given_and_verify_needs_the_same_edges() {
    let (mut mesh, line) = box_with_line();
    // A copy of the line's middle vertex, after all others (welding maps it to the first),
    // and a vertex no face uses before it.
    let middle = line[1].ends[1];
    let copy = mesh.positions.len() as u32 + 1;
    mesh.positions.push(DVec3::new(5.0, 5.0, 5.0));
    mesh.positions.push(mesh.positions[middle as usize]);
    let mut through_copy = line.clone();
    through_copy[1].ends[1] = copy;
    through_copy[2].ends[0] = copy;
    let params = protected(through_copy);
    let out = run(&mesh, &params);
    assert!(
        line_is_a_chain(&out),
        "the line through the welded copy is not kept"
    );
    // The same output, verified without the edges or with others: refused, and told why.
    for other in [Vec::new(), line[..2].to_vec()] {
        let e = verify_remeshed(&mesh, &protected(other), &out).expect_err("other edges");
        assert!(e.contains("user feature edges"), "{e}");
    }
    // The vertex on no face is named as such.
    let lone = UserEdge {
        ends: [middle, copy - 1],
        line: None,
    };
    let e = remesh(&mesh, &protected(vec![lone]), &mut |_| true).unwrap_err();
    assert_eq!(e.code(), "FeatureEdgeNotOnSurface");
    assert!(e.to_string().contains("on no face"), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_bad_user_edge_gets_its_code_and_names_its_line() {
    let (mesh, line) = box_with_line();
    let corner = at(&mesh, DVec3::ZERO);
    let far = at(&mesh, DVec3::ONE);
    let n = mesh.positions.len() as u32;
    let cases = [
        (
            [corner, far],
            "FeatureEdgeNotOnSurface",
            "are not joined by an edge",
        ),
        ([corner, n], "FeatureEdgeIndex", "is beyond the"),
        ([corner, corner], "FeatureEdgeCollapsed", "the same vertex"),
    ];
    for (ends, code, words) in cases {
        let mut edges = line.clone();
        edges.push(UserEdge {
            ends,
            line: Some(77),
        });
        let e = remesh(&mesh, &protected(edges), &mut |_| true).unwrap_err();
        assert_eq!(e.code(), code, "{e}");
        let text = e.to_string();
        assert!(text.contains("feature edge 5 (line 77)"), "{text}");
        assert!(text.contains(words), "{text}");
    }
    // Feature edges are protected by feature protection only.
    let off = Params {
        features: false,
        ..protected(line)
    };
    let e = remesh(&mesh, &off, &mut |_| true).unwrap_err();
    assert_eq!(e.code(), "InvalidFeatureEdges");
}
