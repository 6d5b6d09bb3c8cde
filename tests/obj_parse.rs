//! OBJ reading: the forms of face corners, relative indices, comments, CRLF, continuation,
//! and errors that name the line; writing and reading back gives the same mesh.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::{parse_obj, parse_obj_bytes, write_obj, write_obj_triangles};

/// The line and message of the error for `text`.
fn error_of(text: &str) -> (u32, String) {
    let e = parse_obj(text).expect_err("should not parse");
    assert!(
        e.to_string().starts_with(&format!("line {}: ", e.line)),
        "{e}"
    );
    (e.line, e.message)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn all_corner_forms_give_the_same_indices() {
    let text = "# a quad and a triangle\r\n\
                v 0 0 0\r\nv 1 0 0\r\nv 1 1 0 1.0\r\nv 0 1 0 0.5 0.5 0.5\r\n\
                vt 0 0\nvn 0 0 1\no thing\ng group\ns off\nusemtl red\nmtllib x.mtl\n\n\
                f 1/1 2/1/1 3//1 4\n\
                f -4 -3 -2 # relative\n";
    let obj = parse_obj(text).unwrap();
    assert_eq!(obj.mesh.positions.len(), 4);
    assert_eq!(obj.mesh.positions[2], DVec3::new(1.0, 1.0, 0.0));
    assert_eq!(obj.mesh.face_sizes, vec![4, 3]);
    assert_eq!(obj.mesh.face_indices, vec![0, 1, 2, 3, 0, 1, 2]);
    assert_eq!(obj.face_lines, vec![14, 15]);
    let faces: Vec<&[u32]> = obj.mesh.faces().collect();
    assert_eq!(faces, vec![&[0, 1, 2, 3][..], &[0, 1, 2][..]]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn relative_indices_count_back_from_the_vertices_read_so_far() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 0 0 1\nf -4 -1 -2\n";
    let obj = parse_obj(text).unwrap();
    assert_eq!(obj.mesh.face_indices, vec![0, 1, 2, 0, 3, 2]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn continued_lines_join_and_keep_the_first_line_number() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 2 \\\r\n 3\nf 1 2 x\n";
    let obj = parse_obj(text);
    let (line, message) = (obj.as_ref().unwrap_err().line, obj.unwrap_err().message);
    assert_eq!(line, 7, "{message}");
    let obj = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 \\\n 2 \\\r\n 3\n").unwrap();
    assert_eq!(obj.mesh.face_indices, vec![0, 1, 2]);
    assert_eq!(obj.face_lines, vec![4]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn each_syntax_error_names_its_line_and_what_is_wrong() {
    let head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let cases: &[(&str, &str)] = &[
        ("v 1 2\n", "too few coordinates"),
        ("v 1 2.5.3 4\n", "bad number \"2.5.3\""),
        ("f 1 2 0\n", "index 0"),
        ("f 1 2 -4\n", "relative vertex index -4"),
        ("f 1 2 x\n", "bad vertex index \"x\""),
        ("f 1 /2 3\n", "missing vertex index"),
        ("f 1 2/a 3\n", "bad texture index \"a\""),
        ("f 1 2//b 3\n", "bad normal index \"b\""),
        ("f 1 2/1/1/1 3\n", "too many '/'"),
        ("f\n", "face with no vertices"),
        ("f 1 2 99999999999\n", "too large"),
        ("1.0 2.0 3.0\n", "unknown statement"),
    ];
    for (bad, expected) in cases {
        let text = format!("{head}# comment\n\n{bad}f 1 2 3\n");
        let (line, message) = error_of(&text);
        assert_eq!(line, 6, "{bad:?}: {message}");
        assert!(
            message.contains(expected),
            "{bad:?}: {message:?} lacks {expected:?}"
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn invalid_utf8_names_its_line() {
    let bytes = b"v 0 0 0\nv 1 0 0\ng caf\xe9\nv 0 1 0\nf 1 2 3\n";
    let e = parse_obj_bytes(bytes).unwrap_err();
    assert_eq!(e.line, 3, "{e}");
    assert!(e.message.contains("UTF-8"), "{e}");
    let with_bom = parse_obj_bytes(b"\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_eq!(with_bom.mesh.face_indices, vec![0, 1, 2]);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn unknown_keywords_are_skipped_and_indices_beyond_the_vertices_are_kept() {
    let obj = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nnewthing 1 2\nf 1 2 7\n").unwrap();
    // Out of range is a validation error (IndexOutOfRange with the line), not a syntax error.
    assert_eq!(obj.mesh.face_indices, vec![0, 1, 6]);
    assert_eq!(obj.face_lines, vec![5]);
}

/// splitmix64, for reproducible random meshes.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_polygon_soup_round_trips_exactly_seed_7() {
    let mut s = 7u64;
    let positions: Vec<DVec3> = (0..200)
        .map(|_| {
            // Any finite double: every exponent, subnormals and signed zeros included.
            let mut coord = || loop {
                let x = f64::from_bits(splitmix(&mut s));
                if x.is_finite() {
                    break x;
                }
            };
            DVec3::new(coord(), coord(), coord())
        })
        .collect();
    let (mut face_indices, mut face_sizes) = (Vec::new(), Vec::new());
    for _ in 0..300 {
        let size = 3 + (splitmix(&mut s) % 5) as u32;
        face_sizes.push(size);
        face_indices.extend((0..size).map(|_| (splitmix(&mut s) % 200) as u32));
    }
    let text = write_obj(&positions, &face_indices, &face_sizes);
    let back = parse_obj(&text).unwrap();
    assert_eq!(back.mesh.positions.len(), positions.len());
    for (a, b) in back.mesh.positions.iter().zip(&positions) {
        assert_eq!(
            a.to_array().map(f64::to_bits),
            b.to_array().map(f64::to_bits)
        );
    }
    assert_eq!(back.mesh.face_indices, face_indices);
    assert_eq!(back.mesh.face_sizes, face_sizes);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn fixture_round_trips_through_the_triangle_writer() {
    let obj = parse_obj(include_str!("data/bunny.obj")).unwrap();
    let triangles: Vec<[u32; 3]> = obj.mesh.faces().map(|f| [f[0], f[1], f[2]]).collect();
    let text = write_obj_triangles(&obj.mesh.positions, &triangles);
    let back = parse_obj(&text).unwrap();
    assert_eq!(back.mesh, obj.mesh);
}
