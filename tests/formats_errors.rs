//! Every read error code from a small input of its own, with the file, the format and the
//! place (line, byte offset or glTF object) it names; and a seeded fuzz of damaged fixtures
//! that must give a mesh or a typed error, never a panic.

use delaunay_remesh::input::{inspect, read_mesh, Format, Place, ReadError, ValidateOptions};

macro_rules! data {
    ($name:literal) => {
        include_bytes!(concat!("data/formats/", $name)) as &[u8]
    };
}

/// The error for `bytes` named `name`, checked to show the file, the format and the code.
fn error_of(bytes: &[u8], name: &str) -> ReadError {
    let e = read_mesh(bytes, name, None).expect_err("should not read");
    let text = e.to_string();
    assert!(text.starts_with(&format!("{name}: ")), "{text}");
    if let Some(format) = e.format {
        assert!(text.contains(&format!(": {}: ", format.name())), "{text}");
    }
    assert!(text.ends_with(&format!("[{}]", e.code())), "{text}");
    e
}

fn check(e: &ReadError, code: &str, format: Option<Format>, place: Place, words: &str) {
    assert_eq!(e.code(), code, "{e}");
    assert_eq!(e.format, format, "{e}");
    assert_eq!(e.place, place, "{e}");
    assert!(e.message.contains(words), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn unknown_format_and_obj_syntax() {
    let e = error_of(&[0, 1, 2, 3, 200, 201], "blob.bin");
    check(
        &e,
        "UnknownFormat",
        None,
        Place::File,
        "neither the content nor the extension",
    );
    let e = error_of(b"v 0 0 0\nv 1 0\n", "a.obj");
    check(&e, "ObjSyntax", Some(Format::Obj), Place::Line(2), "");
    assert_eq!(e.line(), Some(2));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn stl_errors() {
    let e = error_of(data!("broken_truncated.stl"), "broken_truncated.stl");
    // 12 triangles announced, 10 complete, the 11th starts at byte 84 + 50 * 10.
    check(
        &e,
        "StlTruncated",
        Some(Format::Stl),
        Place::Byte(584),
        "after 10 of the 12 triangles",
    );
    assert_eq!(e.byte_offset(), Some(584));
    let e = error_of(b"\0\0\0", "tiny.stl");
    check(
        &e,
        "StlTruncated",
        Some(Format::Stl),
        Place::Byte(3),
        "84-byte header",
    );
    // Bytes that are not STL at all, named .stl: not reported as a truncated STL.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let random: Vec<u8> = (0..2000)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 32) as u8
        })
        .collect();
    let e = error_of(&random, "g.stl");
    check(&e, "UnknownFormat", None, Place::File, "not an STL file");
    // Finite records, but a count far beyond what the file holds.
    let mut huge = vec![0u8; 2000];
    huge[80..84].copy_from_slice(&3_890_201_328u32.to_le_bytes());
    let e = error_of(&huge, "h.stl");
    check(
        &e,
        "UnknownFormat",
        None,
        Place::File,
        "announces 3890201328",
    );
    let text = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0\n";
    let e = error_of(text.as_bytes(), "a.stl");
    check(
        &e,
        "StlSyntax",
        Some(Format::Stl),
        Place::Line(4),
        "vertex has 2 coordinates",
    );
    let text =
        "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n endloop\n";
    let e = error_of(text.as_bytes(), "b.stl");
    check(
        &e,
        "StlSyntax",
        Some(Format::Stl),
        Place::Line(6),
        "at least 3 vertices",
    );
    let text = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n";
    let e = error_of(text.as_bytes(), "c.stl");
    check(
        &e,
        "StlSyntax",
        Some(Format::Stl),
        Place::Line(5),
        "no endsolid",
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ply_errors() {
    let e = error_of(data!("broken_format.ply"), "broken_format.ply");
    check(
        &e,
        "PlyHeader",
        Some(Format::Ply),
        Place::Line(2),
        "unknown format \"text\"",
    );
    let head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
                property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    let e = error_of(
        format!("{head}0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n").as_bytes(),
        "a.ply",
    );
    check(
        &e,
        "PlyData",
        Some(Format::Ply),
        Place::Line(11),
        "bad number \"zero\" in vertex 2",
    );
    let e = error_of(
        format!("{head}0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").as_bytes(),
        "b.ply",
    );
    check(
        &e,
        "PlyData",
        Some(Format::Ply),
        Place::Line(13),
        "face 1 has the vertex index -1",
    );
    let e = error_of(
        format!("{head}0 0 0\n1 0 0\n0 1 0 7\n3 0 1 2\n").as_bytes(),
        "c.ply",
    );
    check(
        &e,
        "PlyData",
        Some(Format::Ply),
        Place::Line(12),
        "extra value \"7\"",
    );
    let e = error_of(format!("{head}0 0 0\n1 0 0\n").as_bytes(), "d.ply");
    check(
        &e,
        "PlyTruncated",
        Some(Format::Ply),
        Place::Line(11),
        "ends before vertex 3",
    );
    let no_face = head.replace("property list uchar int vertex_indices", "property int n");
    let e = error_of(
        format!("{no_face}0 0 0\n1 0 0\n0 1 0\n3\n").as_bytes(),
        "e.ply",
    );
    check(
        &e,
        "PlyHeader",
        Some(Format::Ply),
        Place::Line(7),
        "no list property vertex_indices",
    );
    // An element without properties stores nothing, whatever its count (no long empty loop).
    let empty = head.replace(
        "element face 1",
        "element nothing 1000000000000000\nelement face 1",
    );
    let (_, read) = read_mesh(
        format!("{empty}0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").as_bytes(),
        "g.ply",
        None,
    )
    .unwrap();
    assert_eq!(read.mesh.face_sizes, vec![3]);
    // Binary: cut inside the faces. Header of torus_le.ply: 17 lines; vertices 60 x 15 bytes.
    let whole = data!("torus_le.ply");
    let data_start = whole
        .windows(11)
        .position(|w| w == b"end_header\n")
        .unwrap()
        + 11;
    let cut = data_start + 60 * 15 + 2 * 18 + 5;
    let e = error_of(&whole[..cut], "f.ply");
    // Face 3: flags byte, count byte, then its first index (4 bytes) ends the file.
    check(
        &e,
        "PlyTruncated",
        Some(Format::Ply),
        Place::Byte(cut as u64 - 3),
        "inside face 3",
    );
    // Binary: a negative index (int -1) in face 1, after its flags and count bytes.
    let mut negative = whole.to_vec();
    let at = data_start + 60 * 15 + 2;
    negative[at..at + 4].copy_from_slice(&(-1i32).to_le_bytes());
    let e = error_of(&negative, "g.ply");
    let words = "face 1 has the vertex index -1";
    check(
        &e,
        "PlyData",
        Some(Format::Ply),
        Place::Byte(at as u64),
        words,
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn off_errors() {
    let e = error_of(data!("broken_count.off"), "broken_count.off");
    // 3 header lines, 60 vertices, 55 of the 60 faces: the last line is 118.
    check(
        &e,
        "OffCountMismatch",
        Some(Format::Off),
        Place::Line(118),
        "60 faces, the file ends after 55",
    );
    let e = error_of(
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n",
        "a.off",
    );
    check(
        &e,
        "OffCountMismatch",
        Some(Format::Off),
        Place::Line(7),
        "the file goes on",
    );
    // A count beyond 32 bits is read as a count (also on wasm32), and the file is too short.
    let e = error_of(b"OFF\n1000000000000000 1 0\n0 0 0\n", "huge.off");
    let words = "1000000000000000 vertices, the file ends after 1";
    check(
        &e,
        "OffCountMismatch",
        Some(Format::Off),
        Place::Line(3),
        words,
    );
    let e = error_of(b"OFF\nthree 1 0\n", "b.off");
    check(
        &e,
        "OffHeader",
        Some(Format::Off),
        Place::Line(2),
        "bad vertex count \"three\"",
    );
    let e = error_of(b"4OFF\n1 0 0\n0 0 0 0\n", "c.off");
    check(
        &e,
        "OffHeader",
        Some(Format::Off),
        Place::Line(1),
        "higher-dimensional",
    );
    let e = error_of(b"OFF BINARY\n", "d.off");
    check(
        &e,
        "OffHeader",
        Some(Format::Off),
        Place::Line(1),
        "binary OFF",
    );
    let e = error_of(b"OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "e.off");
    check(
        &e,
        "OffSyntax",
        Some(Format::Off),
        Place::Line(4),
        "vertex 2 has 2 coordinates",
    );
    let e = error_of(b"OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "f.off");
    check(
        &e,
        "OffSyntax",
        Some(Format::Off),
        Place::Line(5),
        "announces 4 vertices but has 3",
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn gltf_errors() {
    let e = error_of(data!("broken_external.gltf"), "broken_external.gltf");
    let at = |s: &str| Place::Object(s.into());
    check(
        &e,
        "GltfExternalData",
        Some(Format::Gltf),
        at("buffers[0]"),
        "\"torus.bin\"",
    );
    let e = error_of(
        b"{\"asset\": {\"version\": \"2.0\"},\n \"meshes\": [",
        "a.gltf",
    );
    check(
        &e,
        "GltfJson",
        Some(Format::Gltf),
        Place::Line(2),
        "not valid JSON",
    );
    let e = error_of(br#"{"asset":{"version":"1.0"}}"#, "b.gltf");
    check(
        &e,
        "GltfUnsupported",
        Some(Format::Gltf),
        at("asset.version"),
        "only 2.x",
    );
    let draco =
        br#"{"asset":{"version":"2.0"},"extensionsRequired":["KHR_draco_mesh_compression"]}"#;
    let e = error_of(draco, "c.gltf");
    check(
        &e,
        "GltfUnsupported",
        Some(Format::Gltf),
        at("extensionsRequired"),
        "KHR_draco_mesh_compression",
    );
    let good = std::str::from_utf8(data!("torus_nodes.gltf")).unwrap();
    let bad = good.replacen("\"count\": 60", "\"count\": 61", 1);
    let e = error_of(bad.as_bytes(), "d.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("accessors[0]"),
        "61 elements need 732 bytes",
    );
    let bad = good.replacen("\"mesh\": 0", "\"mesh\": 3", 1);
    let e = error_of(bad.as_bytes(), "e.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("nodes[1]"),
        "mesh 3 does not exist",
    );
    let bad = good.replacen("\"children\": [\n    1\n   ]", "\"children\": [0]", 1);
    let e = error_of(bad.as_bytes(), "f.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("nodes[0]"),
        "reached twice",
    );
    // A count and a stride whose byte span overflows 64 bits (on wasm32 the count alone is
    // too large for a usize): an error naming the accessor, never an overflow.
    let huge = good.replacen("\"count\": 60", "\"count\": 18446744073709551615", 1);
    let huge = huge.replacen(
        "\"byteLength\": 720,",
        "\"byteLength\": 720, \"byteStride\": 4294967296,",
        1,
    );
    let e = error_of(huge.as_bytes(), "g.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("accessors[0]"),
        "",
    );
    // An index of 2^32 names nothing (on wasm32 it must not wrap to 0, a real accessor/node).
    for (from, to) in [
        ("\"POSITION\": 0", "\"POSITION\": 4294967296"),
        ("\"nodes\": [\n    0", "\"nodes\": [\n    4294967296"),
    ] {
        let bad = good.replacen(from, to, 1);
        assert_ne!(bad, good, "{from}");
        let e = error_of(bad.as_bytes(), "j.gltf");
        assert_eq!(e.code(), "GltfInvalid", "{e}");
        assert!(e.message.contains("does not exist"), "{e}");
    }
    // Sparse indices must be unsigned integers; float ones (here the positions' own bytes,
    // values far beyond the accessor) are refused.
    let sparse = r#""count": 60, "sparse": {"count": 1, "values": {"bufferView": 0},
        "indices": {"bufferView": 0, "componentType": 5126}},"#;
    let bad = good.replacen("\"count\": 60,", sparse, 1);
    assert_ne!(bad, good, "the fixture's accessor 0 changed its spelling");
    let e = error_of(bad.as_bytes(), "h.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("accessors[0].sparse"),
        "componentType 5126",
    );
    // u32 sparse indices read from the float bytes are far beyond the 60 positions.
    let bad = bad.replacen(
        r#""componentType": 5126}}"#,
        r#""componentType": 5125}}"#,
        1,
    );
    let e = error_of(bad.as_bytes(), "i.gltf");
    check(
        &e,
        "GltfInvalid",
        Some(Format::Gltf),
        at("accessors[0].sparse"),
        "is beyond the accessor",
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn glb_errors() {
    let e = error_of(data!("broken_magic.glb"), "broken_magic.glb");
    check(
        &e,
        "GlbBadMagic",
        Some(Format::Glb),
        Place::Byte(0),
        "\"glTF\"",
    );
    let whole = data!("torus_mirrored.glb");
    let e = error_of(&whole[..whole.len() - 10], "a.glb");
    check(
        &e,
        "GlbTruncated",
        Some(Format::Glb),
        Place::Byte(whole.len() as u64 - 10),
        "the header says",
    );
    let mut version3 = whole.to_vec();
    version3[4] = 3;
    let e = error_of(&version3, "b.glb");
    check(
        &e,
        "GlbBadMagic",
        Some(Format::Glb),
        Place::Byte(4),
        "GLB version 3",
    );
    // A header length that ends inside the first chunk's header: the chunk header is read
    // within the declared length, not from the bytes beyond it.
    let mut short = whole.to_vec();
    short[8..12].copy_from_slice(&16u32.to_le_bytes());
    let e = error_of(&short, "d.glb");
    check(
        &e,
        "GlbTruncated",
        Some(Format::Glb),
        Place::Byte(12),
        "inside a chunk header",
    );
    // A JSON error inside a GLB is reported as GLB.
    let mut broken_json = whole.to_vec();
    broken_json[20] = b'[';
    let e = error_of(&broken_json, "c.glb");
    assert_eq!((e.code(), e.format), ("GltfJson", Some(Format::Glb)), "{e}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn format_override_reads_as_told() {
    let stl = data!("torus_binary.stl");
    let e = read_mesh(stl, "x.stl", Some(Format::Off)).unwrap_err();
    assert_eq!((e.code(), e.format), ("OffHeader", Some(Format::Off)));
    let (format, _) = read_mesh(stl, "x.off", Some(Format::Stl)).unwrap();
    assert_eq!(format, Format::Stl);
}

/// A small deterministic generator (64-bit LCG, high bits).
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 33) % n.max(1) as u64) as usize
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn damaged_fixtures_give_a_mesh_or_a_typed_error() {
    let fixtures: [(&str, &[u8]); 9] = [
        ("a.stl", data!("torus_binary.stl")),
        ("b.stl", data!("torus_ascii.stl")),
        ("c.ply", data!("torus_ascii.ply")),
        ("d.ply", data!("torus_le.ply")),
        ("e.ply", data!("torus_be.ply")),
        ("f.off", data!("torus_colour.off")),
        ("g.gltf", data!("torus_nodes.gltf")),
        ("h.glb", data!("torus_mirrored.glb")),
        ("i.obj", data!("torus.obj")),
    ];
    // `FORMATS_FUZZ_CASES=N FORMATS_FUZZ_SEED=S` (native) run N damaged copies of each fixture
    // from seed S instead of 100 from seed 13.
    let env = |name: &str, default: u64| {
        std::env::var(name)
            .ok()
            .and_then(|n| n.parse().ok())
            .unwrap_or(default)
    };
    let cases = env("FORMATS_FUZZ_CASES", 100);
    let mut rng = Lcg(env("FORMATS_FUZZ_SEED", 13));
    let (mut read, mut refused) = (0, 0);
    for (name, original) in fixtures {
        for _ in 0..cases {
            let mut bytes = original.to_vec();
            for _ in 0..1 + rng.below(4) {
                let at = rng.below(bytes.len());
                let last = bytes.len() - 1;
                match rng.below(5) {
                    0 => bytes.truncate(at),
                    1 => bytes[at.min(last)] = rng.below(256) as u8,
                    2 => bytes[at.min(last)] ^= 1 << rng.below(8),
                    3 => {
                        let piece: Vec<u8> =
                            bytes[at..(at + rng.below(16)).min(bytes.len())].to_vec();
                        let to = rng.below(bytes.len());
                        bytes.splice(to..to, piece);
                    }
                    _ => {
                        let end = (at + rng.below(32)).min(bytes.len());
                        bytes.drain(at..end);
                    }
                }
                if bytes.is_empty() {
                    bytes.push(b'v');
                }
            }
            match read_mesh(&bytes, name, None) {
                Ok((_, mesh)) => {
                    // What reads must also be inspectable without a panic.
                    inspect(
                        &mesh.mesh,
                        mesh.face_lines.as_deref(),
                        &ValidateOptions::default(),
                    );
                    read += 1;
                }
                Err(e) => {
                    assert!(!e.message.is_empty(), "{e}");
                    refused += 1;
                }
            }
        }
    }
    assert!(read > 50 && refused > 50, "read {read}, refused {refused}");
}
