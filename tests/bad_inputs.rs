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
    "bowtie_quad_pyramid.obj",
    "collinear_face.obj",
    "comments_only.obj",
    "concave_quad_prism.obj",
    "coordinate_1e300.obj",
    "coordinate_1e39.obj",
    "coordinate_1e41.obj",
    "crlf.obj",
    "crossing_tetrahedra.obj",
    "cube_and_thin_plate.obj",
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
    "fuzz_2_24424_coordinate_1e-300.obj",
    "fuzz_31337_1331_isolated_vertex_1e11.obj",
    "fuzz_31337_1603_fold_at_the_working_grid.obj",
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
    "thin_box_1e-6.obj",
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
    "ThinComponent",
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
    if validated.is_ok() && !info.remeshable {
        // Valid as given, not once snapped to the working grid: `inspect` says so, naming
        // the grid, and `remesh` refuses with the same code.
        let problem = &info.problems[0];
        assert!(
            problem.message.contains("working grid"),
            "{name}: {}",
            problem.message
        );
        let remeshed = remesh(&obj.mesh, &small_params(), &mut |_| true);
        assert_eq!(
            remeshed.err().map(|e| e.code()),
            Some(problem.code.as_str()),
            "{name}"
        );
        return problem.code.clone();
    }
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
        Ok(_) => remesh_outcome(name, &obj.mesh),
    }
}

/// `"ok"` after checking the output of an accepted input, or `"ThinComponent"`: the one
/// refusal that depends on the run's parameters (its size floor), made by `remesh`, not
/// `validate`.
fn remesh_outcome(name: &str, mesh: &PolygonMesh) -> String {
    let out = match remesh(mesh, &small_params(), &mut |_| true) {
        Ok(out) => out,
        Err(e) if e.code() == "ThinComponent" => {
            let message = e.to_string();
            assert!(message.contains("component "), "{name}: {message}");
            // A size floor below its width lets it through (to the budget of a small run).
            let lower = Params {
                size_floor: 1e-8,
                ..small_params()
            };
            let out = remesh(mesh, &lower, &mut |_| true)
                .unwrap_or_else(|e| panic!("{name}: {e} with a size floor of 1e-8"));
            delaunay_remesh::verify_remeshed(mesh, &lower, &out)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            return e.code().into();
        }
        Err(e) => panic!("{name}: accepted but not remeshed: {e}"),
    };
    assert!(out.report.samples <= 400, "{name}");
    assert!(!out.triangles.is_empty(), "{name}: no output triangles");
    let n = out.positions.len() as u32;
    assert!(out.positions.iter().all(|p| p.is_finite()), "{name}");
    assert!(out.triangles.iter().flatten().all(|&v| v < n), "{name}");
    // The report tells the truth about the output, converged or not (`refine::verify`); far
    // from the origin, on the working positions the delivered ones are the rounding of.
    delaunay_remesh::verify_remeshed(mesh, &small_params(), &out)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    "ok".into()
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

/// A cylinder with 20,000-gon caps: ear clipping at every other corner keeps the caps'
/// triangles local, so the self-intersection check stays near linear and the input is
/// accepted (a fan of 19,998 slivers from one corner made it give up as `TooManyOverlaps`).
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn a_cylinder_with_20000_gon_caps_is_accepted() {
    let n = 20_000u32;
    let mut positions = Vec::new();
    for z in [0.0, 1.0] {
        for i in 0..n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            positions.push(delaunay_remesh::geom::DVec3::new(a.cos(), a.sin(), z));
        }
    }
    let mut face_indices: Vec<u32> = (0..n).rev().collect();
    face_indices.extend(n..2 * n);
    let mut face_sizes = vec![n, n];
    for i in 0..n {
        let j = (i + 1) % n;
        face_indices.extend([i, j, n + j, n + i]);
        face_sizes.push(4);
    }
    let mesh = PolygonMesh {
        positions,
        face_indices,
        face_sizes,
    };
    let v = validate(&mesh, None, &ValidateOptions::default()).unwrap();
    assert_eq!(v.surface.triangles.len(), 4 * n as usize - 4);
}

/// Validation refuses the pillow, but the refiner must survive it too: given the flat surface
/// directly, its samples never span three dimensions, no vertex has a tetrahedron, and the run
/// ends not converged (it used to index its stamps by `NO_TET` and ask for 25 GB).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_refiner_survives_a_flat_surface_given_directly() {
    use delaunay_remesh::geom::DVec3;
    use delaunay_remesh::surface::{Surface, SurfaceOracle};
    let positions = vec![DVec3::ZERO, DVec3::X, DVec3::Y];
    let surface =
        Surface::from_oriented_triangles(positions, vec![[0, 1, 2], [0, 2, 1]], vec![0, 1], 2);
    let oracle = SurfaceOracle::new(surface);
    let out =
        delaunay_remesh::refine::remesh_surface(&oracle, &small_params(), &mut |_| true).unwrap();
    assert!(!out.report.converged || out.triangles.is_empty());
    assert!(out.report.samples <= 400);
}

/// The messages of the crossing checks name the faces and their lines.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn crossing_messages_name_faces_and_lines() {
    let message = |bytes: &[u8]| {
        let obj = parse_obj_bytes(bytes).unwrap();
        let opts = ValidateOptions::default();
        validate(&obj.mesh, Some(&obj.face_lines), &opts)
            .unwrap_err()
            .to_string()
    };
    let bowtie = message(include_bytes!("data/bad/bowtie_quad_pyramid.obj"));
    assert!(
        bowtie.starts_with("face 1 (line 7) folds onto itself"),
        "{bowtie}"
    );
    let crossing = message(include_bytes!("data/bad/crossing_tetrahedra.obj"));
    // Only the slanted face 4 of the first tetrahedron meets the second one, whose three faces
    // through its corner inside the first cross it.
    assert!(
        crossing.ends_with(
            "intersects itself: face 4 (line 8) meets face 5 (line 13) (and 2 more pairs of faces)"
        ),
        "{crossing}"
    );
    let pillow = message(include_bytes!("data/bad/pillow.obj"));
    assert!(
        pillow.starts_with("component 1, with face 1 (line 4), is flat"),
        "{pillow}"
    );
}

/// The refusals of issue 11's leftovers name the real problem: the quad pillow is a flat
/// component (not the non-manifold diagonal its triangulation made), and a component thinner
/// than the size floor is named with its face and width, and accepted with a floor below it.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn thin_and_flat_components_are_named() {
    let get = |name: &str| FILES.iter().find(|f| f.0 == name).unwrap().1;
    let pillow = parse_obj_bytes(get("pillow_quads.obj")).unwrap();
    let e = validate(&pillow.mesh, Some(&pillow.face_lines), &Default::default()).unwrap_err();
    assert_eq!(e.code(), "DegenerateComponent");
    assert!(
        e.to_string().contains("component 1") && e.to_string().contains("is flat"),
        "{e}"
    );
    let plate = parse_obj_bytes(get("cube_and_thin_plate.obj"))
        .unwrap()
        .mesh;
    assert!(validate(&plate, None, &Default::default()).is_ok());
    let e = remesh(&plate, &small_params(), &mut |_| true).unwrap_err();
    assert_eq!(e.code(), "ThinComponent");
    let message = e.to_string();
    assert!(message.contains("component 2, with face 7"), "{message}");
    // 2e-5 thick, the box [0, 3] × [0, 1]²: its thickness relative to the diagonal √11, as
    // the width printed (the slab normal to its largest face, not the farthest-point plane's
    // corner-to-corner slab, twice as thick).
    let thickness = 2e-5 / 11f64.sqrt();
    assert!(
        message.contains(&format!(
            "in a slab {thickness:.3e} of the model's diagonal thick"
        )),
        "{message}"
    );
    assert!(message.contains("--size-floor / sizeFloor"), "{message}");
    for (floor, refused) in [(1.01 * thickness, true), (0.99 * thickness, false)] {
        let p = Params {
            size_floor: floor,
            ..small_params()
        };
        let got = remesh(&plate, &p, &mut |_| true).err().map(|e| e.code());
        assert_eq!(
            got == Some("ThinComponent"),
            refused,
            "floor {floor}: {got:?}"
        );
    }
}
