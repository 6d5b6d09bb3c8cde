//! Write → read round trips: OBJ, PLY and OFF give back exactly the positions and polygons;
//! binary STL gives the triangles (polygons triangulated as validation does) with each corner
//! rounded to float32. Every written file is recognised by its content.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::triangulate::triangulate_polygon;
use delaunay_remesh::input::{read_mesh, write_mesh, Format, PolygonMesh};

/// The torus fixture with positions that float32 cannot hold (scaled by 1/3, shifted).
fn mesh() -> PolygonMesh {
    let text = include_bytes!("data/formats/torus.obj");
    let (_, read) = read_mesh(text, "torus.obj", None).unwrap();
    let mut mesh = read.mesh;
    for p in &mut mesh.positions {
        *p = *p / 3.0 + DVec3::new(1e-3, -7.25, 1.0 / 7.0);
    }
    mesh
}

fn round_trip(format: Format, mesh: &PolygonMesh) -> PolygonMesh {
    let bytes = write_mesh(
        format,
        &mesh.positions,
        &mesh.face_indices,
        &mesh.face_sizes,
    )
    .unwrap();
    // Read back without a name: the content alone tells the format.
    let (found, read) = read_mesh(&bytes, "", None).unwrap();
    assert_eq!(found, format);
    read.mesh
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn obj_ply_off_round_trip_exactly() {
    let mesh = mesh();
    for format in [Format::Obj, Format::Ply, Format::Off] {
        assert_eq!(round_trip(format, &mesh), mesh, "{format:?}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn large_polygons_round_trip_through_ply_and_off() {
    // A 300-gon and its reverse: the PLY list count needs more than a byte.
    let n = 300u32;
    let positions = (0..n)
        .map(|i| {
            let a = i as f64 * std::f64::consts::TAU / n as f64;
            DVec3::new(a.cos(), a.sin(), 0.1 * a)
        })
        .collect();
    let face_indices: Vec<u32> = (0..n).chain((0..n).rev()).collect();
    let mesh = PolygonMesh {
        positions,
        face_indices,
        face_sizes: vec![n, n],
    };
    for format in [Format::Ply, Format::Off, Format::Obj] {
        assert_eq!(round_trip(format, &mesh), mesh, "{format:?}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn stl_round_trips_the_triangles_within_float32() {
    let mesh = mesh();
    let bytes = write_mesh(
        Format::Stl,
        &mesh.positions,
        &mesh.face_indices,
        &mesh.face_sizes,
    )
    .unwrap();
    assert!(
        !bytes.starts_with(b"solid"),
        "a binary STL header must not start with solid"
    );
    assert_eq!(bytes.len(), 84 + 50 * 120);
    let read = round_trip(Format::Stl, &mesh);
    let mut expected = Vec::new();
    for face in mesh.faces() {
        triangulate_polygon(&mesh.positions, face, &mut expected);
    }
    let as_f32 = |p: DVec3| p.to_array().map(|c| c as f32 as f64);
    let got: Vec<[[f64; 3]; 3]> = read
        .faces()
        .map(|t| [0, 1, 2].map(|k| read.positions[t[k] as usize].to_array()))
        .collect();
    let want: Vec<[[f64; 3]; 3]> = expected
        .iter()
        .map(|t| t.map(|v| as_f32(mesh.positions[v as usize])))
        .collect();
    assert_eq!(got, want);
    // Welding on reading gives back one vertex per input vertex.
    assert_eq!(read.positions.len(), mesh.positions.len());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn gltf_is_not_an_output_format() {
    let mesh = mesh();
    for format in [Format::Gltf, Format::Glb] {
        assert!(!format.writable());
        let e = write_mesh(
            format,
            &mesh.positions,
            &mesh.face_indices,
            &mesh.face_sizes,
        )
        .unwrap_err();
        assert!(e.contains("OBJ, STL, PLY and OFF"), "{e}");
    }
    for format in [Format::Obj, Format::Stl, Format::Ply, Format::Off] {
        assert!(format.writable());
        assert_eq!(
            Format::from_path(&format!("out/x.{}", format.id().to_uppercase())),
            Some(format)
        );
    }
}

/// Sizes that run past the indices (a malformed buffer from code): every writer writes the
/// faces up to the first one that does not fit, the same ones in every format.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn faces_past_the_indices_are_left_out() {
    let mut mesh = mesh();
    let kept = mesh.face_sizes.len();
    mesh.face_sizes.extend([u32::MAX, u32::MAX, 3]);
    for format in [Format::Obj, Format::Ply, Format::Off] {
        let back = round_trip(format, &mesh);
        assert_eq!(back.face_sizes.len(), kept, "{format:?}");
        assert_eq!(back.face_indices, mesh.face_indices, "{format:?}");
    }
}
