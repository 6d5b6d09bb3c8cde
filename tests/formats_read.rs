//! Every format fixture of `tests/data/formats/` (made by `scripts/make_format_fixtures.py`
//! from one torus) reads to the same closed genus-1 surface: format told by content (also
//! under a wrong name or none), the same positions and polygons as the OBJ, node transforms
//! applied (and a mirroring one flipping the triangles), and notes on what was skipped.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::{inspect, read_mesh, validate, Format, ReadMesh, ValidateOptions};

macro_rules! fixture {
    ($name:literal, $format:ident) => {
        (
            $name,
            include_bytes!(concat!("data/formats/", $name)) as &[u8],
            Format::$format,
        )
    };
}

const GOOD: [(&str, &[u8], Format); 10] = [
    fixture!("torus.obj", Obj),
    fixture!("torus_binary.stl", Stl),
    fixture!("torus_ascii.stl", Stl),
    fixture!("torus_ascii.ply", Ply),
    fixture!("torus_le.ply", Ply),
    fixture!("torus_be.ply", Ply),
    fixture!("torus.off", Off),
    fixture!("torus_colour.off", Off),
    fixture!("torus_nodes.gltf", Gltf),
    fixture!("torus_mirrored.glb", Glb),
];

fn read(name: &str, bytes: &[u8]) -> ReadMesh {
    let (_, mesh) = read_mesh(bytes, name, None).unwrap_or_else(|e| panic!("{name}: {e}"));
    mesh
}

fn obj() -> ReadMesh {
    read(GOOD[0].0, GOOD[0].1)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn every_fixture_is_the_same_closed_torus() {
    for (name, bytes, format) in GOOD {
        let (found, read) = read_mesh(bytes, name, None).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(found, format, "{name}");
        let opts = ValidateOptions::default();
        let v = validate(&read.mesh, read.face_lines.as_deref(), &opts)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(v.surface.positions.len(), 60, "{name}");
        assert_eq!(v.surface.triangles.len(), 120, "{name}");
        let info = inspect(&read.mesh, None, &opts);
        assert!(info.closed && info.remeshable, "{name}: {info:?}");
        assert_eq!((info.components, info.genus), (1, 1.0), "{name}");
        // Every fixture is outward already; the mirrored GLB only because its triangles
        // were flipped with the mirror.
        assert_eq!(info.reoriented_faces, 0, "{name}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn content_beats_a_missing_or_wrong_extension() {
    for (name, bytes, format) in GOOD {
        for other in ["", "mesh", "wrong.obj", "wrong.stl", "wrong.gltf"] {
            let (found, _) =
                read_mesh(bytes, other, None).unwrap_or_else(|e| panic!("{name} as {other}: {e}"));
            assert_eq!(found, format, "{name} named {other:?}");
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn polygon_formats_hold_exactly_the_obj_positions_and_polygons() {
    let reference = obj().mesh;
    for (name, bytes, _) in &GOOD[3..8] {
        let mesh = read(name, bytes).mesh;
        assert_eq!(mesh, reference, "{name}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn stl_corners_are_welded_to_the_obj_vertices() {
    let mut reference: Vec<[u64; 3]> = obj().mesh.positions.iter().map(bits).collect();
    reference.sort();
    for (name, bytes, _) in &GOOD[1..3] {
        let read = read(name, bytes);
        assert_eq!(read.mesh.face_sizes, vec![3; 120], "{name}");
        let mut positions: Vec<[u64; 3]> = read.mesh.positions.iter().map(bits).collect();
        positions.sort();
        assert_eq!(positions, reference, "{name}: welded exactly, nothing lost");
        assert!(
            read.notes
                .iter()
                .any(|n| n.contains("360 corners welded exactly to 60 vertices")),
            "{name}: {:?}",
            read.notes
        );
    }
}

fn bits(p: &DVec3) -> [u64; 3] {
    p.to_array().map(f64::to_bits)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn gltf_node_transforms_are_applied_from_the_root_down() {
    let reference = obj().mesh.positions;
    let (name, bytes, _) = GOOD[8];
    let read = read(name, bytes);
    assert_eq!(read.mesh.positions.len(), reference.len());
    // Root: scale 2 and translate (10, 0, -2); child: a quarter turn about z.
    for (got, p) in read.mesh.positions.iter().zip(&reference) {
        let want = DVec3::new(-p.y, p.x, p.z) * 2.0 + DVec3::new(10.0, 0.0, -2.0);
        assert!((*got - want).length() < 1e-12, "{got} vs {want}");
    }
    assert!(
        read.notes
            .iter()
            .any(|n| n.contains("1 point or line primitives skipped")),
        "{:?}",
        read.notes
    );
    let (name, bytes, _) = GOOD[9];
    let mirrored = self::read(name, bytes);
    for (got, p) in mirrored.mesh.positions.iter().zip(&reference) {
        assert_eq!(*got, DVec3::new(-p.x, p.y, p.z));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ignored_ply_properties_and_elements_are_named_in_the_notes() {
    let notes = read(GOOD[4].0, GOOD[4].1).notes.join("; ");
    assert!(notes.contains("binary little-endian PLY"), "{notes}");
    assert!(
        notes.contains("vertex.red, vertex.green, vertex.blue, face.flags"),
        "{notes}"
    );
    let notes = read(GOOD[5].0, GOOD[5].1).notes.join("; ");
    assert!(
        notes.contains("binary big-endian PLY") && notes.contains("element edge (1) ignored"),
        "{notes}"
    );
    let ascii = read(GOOD[3].0, GOOD[3].1);
    assert!(ascii.notes.join(" ").contains("vertex.nx"));
    // ASCII PLY has one face per line: 13 header lines, 60 vertex lines, then the faces.
    assert_eq!(
        ascii.face_lines.as_deref().map(|l| &l[..2]),
        Some(&[74, 75][..])
    );
}

/// A glTF with one square as a triangle strip and as a fan, positions in an embedded buffer.
fn strip_and_fan(mode_strip: u32, mode_fan: u32) -> String {
    use base64::Engine;
    let mut buffer = Vec::new();
    for p in [[0f32, 0., 0.], [1., 0., 0.], [0., 1., 0.], [1., 1., 0.]] {
        for c in p {
            buffer.extend_from_slice(&c.to_le_bytes());
        }
    }
    for i in [0u16, 1, 3, 2] {
        buffer.extend_from_slice(&i.to_le_bytes());
    }
    let data = base64::engine::general_purpose::STANDARD.encode(&buffer);
    format!(
        r#"{{"asset":{{"version":"2.0"}},
        "buffers":[{{"byteLength":56,"uri":"data:application/gltf-buffer;base64,{data}"}}],
        "bufferViews":[{{"buffer":0,"byteLength":48}},{{"buffer":0,"byteOffset":48,"byteLength":8}}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3"}},
                     {{"bufferView":1,"componentType":5123,"count":4,"type":"SCALAR"}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"mode":{mode_strip}}},
                                  {{"attributes":{{"POSITION":0}},"indices":1,"mode":{mode_fan}}}]}}],
        "nodes":[{{"mesh":0}}],"scenes":[{{"nodes":[0]}}]}}"#
    )
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn strips_and_fans_give_consistently_wound_triangles() {
    let text = strip_and_fan(5, 6);
    let (_, read) = read_mesh(text.as_bytes(), "square.gltf", None).unwrap();
    // Strip 0 1 2 3: (0 1 2), (1 3 2); fan over 0 1 3 2: (1 3 0), (3 2 0). All counter-clockwise
    // seen from +z, as the square's corners run.
    assert_eq!(
        read.mesh.face_indices,
        vec![0, 1, 2, 1, 3, 2, 4 + 1, 4 + 3, 4, 4 + 3, 4 + 2, 4]
    );
    for face in read.mesh.faces() {
        let [a, b, c] = [0, 1, 2].map(|k| read.mesh.positions[face[k] as usize]);
        assert!((b - a).cross(c - a).z > 0.0, "{face:?}");
    }
    // Points and lines are skipped.
    let (_, read) = read_mesh(strip_and_fan(0, 1).as_bytes(), "", None).unwrap();
    assert_eq!(read.mesh.face_count(), 0);
    assert!(read
        .notes
        .join(" ")
        .contains("2 point or line primitives skipped"));
}
