//! The corpus of bad inputs (`tests/data/bad/`, codes in `expected.txt`): each file goes
//! through parse → validate → remesh and must give its expected outcome — an OBJ syntax
//! error, a validation error code, or (`ok`) an accepted input that remeshes without a panic.
//! Run natively, in headless Chromium (the files are embedded) and, through the npm package,
//! by `tests/npm`. Native only: a million-face torus made at test time.

use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::{inspect, validate, PolygonMesh, ValidateOptions};
use delaunay_remesh::{remesh, Params};

#[cfg(target_arch = "wasm32")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// `(name, bytes)` of each corpus file, embedded at compile time.
macro_rules! corpus {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_bytes!(concat!("data/bad/", $name)) as &[u8])),*]
    };
}

const FILES: &[(&str, &[u8])] = corpus![
    "binary_garbage.bin",
    "collinear_face.obj",
    "comments_only.obj",
    "concave_quad_prism.obj",
    "coordinate_1e300.obj",
    "coordinate_1e39.obj",
    "coordinate_1e41.obj",
    "crlf.obj",
    "crossing_tetrahedra.obj",
    "cube_dent_through_face.obj",
    "cube_quads.obj",
    "duplicate_face.obj",
    "empty.obj",
    "far_from_origin_1e15.obj",
    "far_from_origin_1e6.obj",
    "fin.obj",
    "flat_closed_fan.obj",
    "folded_double_cover.obj",
    "fuzz_1_477_needle_1e11.obj",
    "fuzz_1_98_pillow_collapsed_by_welding.obj",
    "huge_index.obj",
    "index_out_of_range.obj",
    "inf_coordinate.obj",
    "inside_out.obj",
    "isolated_vertex.obj",
    "model_1e-30_across.obj",
    "model_1e-45_across.obj",
    "nan_coordinate.obj",
    "negative_index_out_of_range.obj",
    "nested_cubes.obj",
    "no_final_newline.obj",
    "not_a_number.obj",
    "nul_bytes.obj",
    "one_face_flipped.obj",
    "only_vertices.obj",
    "open_tetrahedron.obj",
    "overflow_1e400.obj",
    "pillow.obj",
    "pillow_quads.obj",
    "pillow_tilted_far.obj",
    "projective_plane.obj",
    "repeated_vertex_face.obj",
    "seams_welded.obj",
    "short_vertex_line.obj",
    "single_triangle.obj",
    "slash_indices.obj",
    "tabs_and_comments.obj",
    "tetrahedra_sharing_a_face_position.obj",
    "tetrahedra_sharing_a_vertex.obj",
    "tetrahedron_and_pillow.obj",
    "touching_tetrahedra.obj",
    "two_vertex_face.obj",
    "zero_index.obj",
];

const EXPECTED: &str = include_str!("data/bad/expected.txt");

/// Every code of `InputError`; each must occur in the corpus.
const INPUT_ERROR_CODES: &[&str] = &[
    "Empty",
    "NonFiniteCoordinate",
    "IndexOutOfRange",
    "TooFewVertices",
    "ZeroAreaFace",
    "NonManifoldEdge",
    "NonManifoldVertex",
    "BoundaryEdges",
    "NonOrientable",
    "CoordinateRange",
    "DegenerateComponent",
    "SelfIntersection",
    "AllFacesCollapsed",
];

fn expected() -> Vec<(&'static str, &'static str)> {
    EXPECTED
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| {
            let mut it = l.split_whitespace();
            (
                it.next().unwrap(),
                it.next().expect("a code after the name"),
            )
        })
        .collect()
}

/// Small runs: the corpus checks that nothing panics, not the quality of big meshes.
fn small_params() -> Params {
    Params {
        lambda: 0.1,
        max_vertices: 400,
        max_seconds: Some(30.0),
        ..Params::default()
    }
}

/// The outcome of one input: `"ObjSyntax"`, an `InputError` code, or `"ok"` after a remesh
/// whose output is checked for shape.
fn outcome(name: &str, bytes: &[u8]) -> String {
    let obj = match parse_obj_bytes(bytes) {
        Ok(obj) => obj,
        Err(e) => {
            assert!(e.line >= 1, "{name}: {e}");
            return "ObjSyntax".into();
        }
    };
    let opts = ValidateOptions::default();
    let validated = validate(&obj.mesh, Some(&obj.face_lines), &opts);
    let info = inspect(&obj.mesh, Some(&obj.face_lines), &opts);
    assert_eq!(info.remeshable, validated.is_ok(), "{name}");
    match validated {
        Err(e) => {
            assert_eq!(
                info.problems[0].code,
                e.code(),
                "{name}: inspect lists it first"
            );
            let message = e.to_string();
            if matches!(e.code(), "SelfIntersection" | "DegenerateComponent") {
                assert!(
                    message.contains("(line "),
                    "{name}: {message} names no line"
                );
            }
            let remeshed = remesh(&obj.mesh, &small_params(), &mut |_| true);
            assert_eq!(remeshed.err().map(|e| e.code()), Some(e.code()), "{name}");
            e.code().into()
        }
        Ok(_) => {
            check_remesh(name, &obj.mesh);
            "ok".into()
        }
    }
}

fn check_remesh(name: &str, mesh: &PolygonMesh) {
    let out = remesh(mesh, &small_params(), &mut |_| true)
        .unwrap_or_else(|e| panic!("{name}: accepted but not remeshed: {e}"));
    assert!(out.report.samples <= 400, "{name}");
    assert!(!out.triangles.is_empty(), "{name}: no output triangles");
    let n = out.positions.len() as u32;
    assert!(out.positions.iter().all(|p| p.is_finite()), "{name}");
    assert!(out.triangles.iter().flatten().all(|&v| v < n), "{name}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn every_corpus_file_gives_its_expected_outcome() {
    let expected = expected();
    let names: Vec<&str> = FILES.iter().map(|f| f.0).collect();
    let listed: Vec<&str> = expected.iter().map(|e| e.0).collect();
    assert_eq!(names, listed, "the corpus list and expected.txt differ");
    let mut wrong = Vec::new();
    for ((name, bytes), (_, code)) in FILES.iter().zip(&expected) {
        let got = outcome(name, bytes);
        if got != *code {
            wrong.push(format!("{name} {got} (expected {code})"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn every_input_error_code_is_in_the_corpus() {
    let codes: Vec<&str> = expected().iter().map(|e| e.1).collect();
    for code in INPUT_ERROR_CODES.iter().chain(&["ObjSyntax", "ok"]) {
        assert!(codes.contains(code), "no corpus file for {code}");
    }
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_corpus_directory_is_listed_and_small() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/bad");
    let mut on_disk: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n != "expected.txt")
        .collect();
    on_disk.sort();
    let listed: Vec<&str> = FILES.iter().map(|f| f.0).collect();
    assert_eq!(on_disk, listed, "add new files to FILES and expected.txt");
    let total: usize = FILES.iter().map(|f| f.1.len()).sum();
    assert!(total < 100_000, "the corpus is {total} bytes");
}

/// A torus of `nu × nv` quads split into `2 nu nv` triangles, as OBJ text.
#[cfg(not(target_arch = "wasm32"))]
fn torus_obj(nu: usize, nv: usize) -> String {
    use std::fmt::Write;
    let mut text = String::new();
    for i in 0..nu {
        let u = i as f64 / nu as f64 * std::f64::consts::TAU;
        for j in 0..nv {
            let v = j as f64 / nv as f64 * std::f64::consts::TAU;
            let (x, y, z) = (
                (2.0 + 0.7 * v.cos()) * u.cos(),
                (2.0 + 0.7 * v.cos()) * u.sin(),
                0.7 * v.sin(),
            );
            writeln!(text, "v {x} {y} {z}").unwrap();
        }
    }
    let id = |i: usize, j: usize| (i % nu) * nv + (j % nv) + 1;
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            writeln!(text, "f {a} {b} {c}\nf {a} {c} {d}").unwrap();
        }
    }
    text
}

/// A million faces made at test time: accepted; then one vertex of the inner equator pulled
/// across the hole to the opposite side makes the surface cross itself, and the error names
/// a face next to that vertex.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn a_million_face_torus_is_checked_and_a_crossing_in_it_found() {
    let (nu, nv) = (1000, 500);
    let text = torus_obj(nu, nv);
    let obj = delaunay_remesh::input::obj::parse_obj(&text).unwrap();
    assert_eq!(obj.mesh.face_count(), 1_000_000);
    let v = validate(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions::default(),
    )
    .unwrap();
    assert_eq!(v.surface.triangles.len(), 1_000_000);
    // Vertex (0, nv/2) sits on the inner equator at (1.3, 0, 0); at x = -1.5 it lies inside
    // the tube on the far side of the hole, so its stretched faces pierce that tube.
    let mut mesh = obj.mesh.clone();
    let moved = nv / 2;
    mesh.positions[moved].x = -1.5;
    let err = validate(&mesh, Some(&obj.face_lines), &ValidateOptions::default()).unwrap_err();
    assert_eq!(err.code(), "SelfIntersection", "{err}");
    let delaunay_remesh::input::InputError::SelfIntersection { at, other, .. } = err else {
        unreachable!()
    };
    let touches = |face: usize| {
        obj.mesh
            .faces()
            .nth(face - 1)
            .unwrap()
            .contains(&(moved as u32))
    };
    assert!(touches(at.face) || touches(other.face), "{at} / {other}");
    assert!(at.line.is_some());
}
