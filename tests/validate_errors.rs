//! Each input error from a small input of its own: its stable code and a message that says
//! where (1-based vertex and face numbers, the OBJ line).

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{inspect, validate, InputError, PolygonMesh, ValidateOptions};

/// A positively oriented tetrahedron: 4 vertex lines, then 4 face lines (lines 5 to 8).
const TETRA: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

/// The tetrahedron with vertex `i` (1-based) moved to `(x, y, z)` given as text.
fn tetra_with_vertex(i: usize, xyz: &str) -> String {
    let mut lines: Vec<String> = TETRA.lines().map(String::from).collect();
    lines[i - 1] = format!("v {xyz}");
    lines.join("\n") + "\n"
}

/// The error `validate` gives for OBJ text, after checking that `inspect` lists it first.
fn error_of(text: &str, weld: bool) -> InputError {
    let obj = parse_obj(text).expect("test input parses");
    let opts = ValidateOptions { weld };
    let err = validate(&obj.mesh, Some(&obj.face_lines), &opts).expect_err("invalid input");
    let info = inspect(&obj.mesh, Some(&obj.face_lines), &opts);
    assert!(!info.remeshable);
    assert_eq!(info.problems[0].code, err.code(), "{:?}", info.problems);
    // `inspect` knows whether hole filling takes the mesh and says so in the message.
    let message = err.message_knowing_fillable(info.fill_holes_would_close);
    assert_eq!(info.problems[0].message, message);
    if err.code() == "BoundaryEdges" {
        assert!(err
            .to_string()
            .contains("--fill-holes / fillHoles, can close simple holes"));
        assert_ne!(message, err.to_string());
    }
    err
}

fn assert_error(err: &InputError, code: &str, places: &[&str]) {
    assert_eq!(err.code(), code, "{err}");
    let message = err.to_string();
    for place in places {
        assert!(message.contains(place), "{message:?} lacks {place:?}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_tetrahedron_itself_is_valid() {
    let obj = parse_obj(TETRA).unwrap();
    let v = validate(&obj.mesh, None, &ValidateOptions::default()).unwrap();
    assert_eq!(v.surface.triangles.len(), 4);
    assert_eq!(v.reoriented_faces, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn empty_inputs() {
    assert_error(&error_of("", true), "Empty", &["0 vertices and 0 faces"]);
    assert_error(
        &error_of("v 0 0 0\n# no faces\n", true),
        "Empty",
        &["1 vertices and 0 faces"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn inconsistent_face_buffers() {
    let mesh = PolygonMesh {
        positions: parse_obj(TETRA).unwrap().mesh.positions,
        face_indices: vec![0, 2, 1, 0, 1],
        face_sizes: vec![3, 3],
    };
    let err = validate(&mesh, None, &ValidateOptions::default()).unwrap_err();
    assert_error(&err, "FaceLayout", &["add up to 6", "5 face indices"]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn non_finite_coordinates_name_the_vertex() {
    let err = error_of(&tetra_with_vertex(3, "0 nan 0"), true);
    assert_error(&err, "NonFiniteCoordinate", &["vertex 3 "]);
    let two = tetra_with_vertex(2, "inf 0 0").replace("v 0 0 1", "v 0 0 -inf");
    assert_error(
        &error_of(&two, true),
        "NonFiniteCoordinate",
        &["vertex 2 ", "1 more vertex"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn index_out_of_range_names_face_line_and_index() {
    let text = TETRA.replace("f 2 3 4", "f 2 3 9");
    let err = error_of(&text, true);
    assert_error(
        &err,
        "IndexOutOfRange",
        &["face 4 (line 8)", "vertex 9", "only 4 vertices"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn faces_with_fewer_than_three_distinct_vertices() {
    let repeated = TETRA.replace("f 1 2 4", "f 1 2 2 1");
    let err = error_of(&repeated, true);
    assert_error(&err, "TooFewVertices", &["face 2 (line 6)", "2 distinct"]);
    let short = TETRA.replace("f 1 2 4", "f 1 2");
    assert_error(
        &error_of(&short, false),
        "TooFewVertices",
        &["face 2 (line 6)"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn zero_area_faces_exactly_and_within_the_tolerance() {
    // Vertices 1, 2, 3 on a line: face 1 (1 3 2) has no area, the others do.
    let collinear = tetra_with_vertex(3, "2 0 0");
    assert_error(
        &error_of(&collinear, true),
        "ZeroAreaFace",
        &["face 1 (line 5)"],
    );
    // Height 1e-13 of the longest side: below the tolerance 1e-12.
    let sliver = tetra_with_vertex(3, "2 1e-13 0");
    assert_error(
        &error_of(&sliver, true),
        "ZeroAreaFace",
        &["face 1 (line 5)"],
    );
    // Height 1e-9: a thin but real triangle. (The tetrahedron as a whole is then thinner than
    // 1e-8 of its diagonal, which validation refuses as DegenerateComponent.)
    let obj = parse_obj(&tetra_with_vertex(3, "2 1e-9 0")).unwrap();
    let info = inspect(&obj.mesh, None, &ValidateOptions::default());
    let codes: Vec<&str> = info.problems.iter().map(|p| p.code.as_str()).collect();
    assert_eq!(codes, ["DegenerateComponent"], "thin is not zero");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn an_edge_of_three_faces_is_non_manifold() {
    let text = format!("{TETRA}v 1 1 1\nf 1 2 5\n");
    let err = error_of(&text, true);
    assert_error(
        &err,
        "NonManifoldEdge",
        &["vertices 1 and 2", "3 faces", "face 1 (line 5)"],
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn two_tetrahedra_touching_at_a_vertex_make_it_non_manifold() {
    // The second tetrahedron is the first reflected through vertex 4 (0, 0, 1).
    let text = format!("{TETRA}v 0 0 2\nv -1 0 2\nv 0 -1 2\nf 4 6 7\nf 4 5 6\nf 4 7 5\nf 5 7 6\n");
    let err = error_of(&text, true);
    assert_error(&err, "NonManifoldVertex", &["vertex 4 ", "2 separate fans"]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn open_surfaces_count_boundary_edges_and_loops() {
    let one_hole = TETRA.replace("f 2 3 4\n", "");
    let err = error_of(&one_hole, true);
    assert_error(&err, "BoundaryEdges", &["3 boundary edges in 1 loops"]);
    // A second open tetrahedron, moved by 3 along x, with OBJ indices shifted by 4.
    let second: String = one_hole
        .lines()
        .map(|l| {
            let mut words = l.split(' ');
            if words.next() == Some("v") {
                let xyz: Vec<f64> = words.map(|w| w.parse().unwrap()).collect();
                format!("v {} {} {}\n", xyz[0] + 3.0, xyz[1], xyz[2])
            } else {
                let ids: Vec<String> = words
                    .map(|i| (i.parse::<u32>().unwrap() + 4).to_string())
                    .collect();
                format!("f {}\n", ids.join(" "))
            }
        })
        .collect();
    let two = format!("{one_hole}{second}");
    let err = error_of(&two, true);
    assert_error(
        &err,
        "BoundaryEdges",
        &["6 boundary edges in 2 loops", "(line "],
    );
}

/// The 6-vertex triangulation of the real projective plane (the hemi-icosahedron): closed,
/// every edge in two triangles, every vertex link a 5-cycle, and not orientable.
const PROJECTIVE_PLANE: [[u32; 3]; 10] = [
    [1, 2, 3],
    [1, 3, 4],
    [1, 4, 5],
    [1, 5, 6],
    [1, 6, 2],
    [2, 3, 5],
    [3, 4, 6],
    [4, 5, 2],
    [5, 6, 3],
    [6, 2, 4],
];

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_projective_plane_is_non_orientable() {
    // Positions in general position, so that no face has zero area.
    let mut text = String::new();
    for k in 0..6 {
        let t = k as f64;
        text += &format!("v {} {} {}\n", t.cos(), (1.7 * t).sin(), 0.3 * t * t - t);
    }
    for [a, b, c] in PROJECTIVE_PLANE {
        text += &format!("f {a} {b} {c}\n");
    }
    let err = error_of(&text, true);
    assert_error(&err, "NonOrientable", &["component 1", "(line "]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn inspect_reports_every_problem_in_validation_order() {
    // An out-of-range face, a collinear face and a hole, all at once.
    let text = tetra_with_vertex(3, "2 0 0").replace("f 2 3 4", "f 2 3 9");
    let obj = parse_obj(&text).unwrap();
    let info = inspect(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions::default(),
    );
    let codes: Vec<&str> = info.problems.iter().map(|p| p.code.as_str()).collect();
    // Faces 2 and 3 then lie in one plane on the same side of their shared edge: they overlap.
    assert_eq!(
        codes,
        [
            "IndexOutOfRange",
            "ZeroAreaFace",
            "BoundaryEdges",
            "SelfIntersection"
        ]
    );
    assert_eq!((info.boundary_edges, info.boundary_loops), (3, 1));
    assert_eq!(info.triangles, 3);
}
