//! The `remesh` program with every format: `info` on each fixture (and `--format`), read errors
//! naming file, format and place with exit 2, and remeshing into each output format by the
//! `-o` extension.
#![cfg(not(target_arch = "wasm32"))]

mod cli_support;
use cli_support::{remesh, stderr};

fn data(name: &str) -> String {
    cli_support::data(&format!("formats/{name}"))
}

fn info_json(path: &str, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["info", "--json"];
    args.extend_from_slice(extra);
    args.push(path);
    let out = remesh(&args);
    assert_eq!(out.status.code(), Some(0), "{path}: {}", stderr(&out));
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn info_reads_every_format_with_its_notes() {
    let documented = include_str!("../docs/cli.md");
    for (name, format) in [
        ("torus.obj", "obj"),
        ("torus_binary.stl", "stl"),
        ("torus_ascii.stl", "stl"),
        ("torus_ascii.ply", "ply"),
        ("torus_le.ply", "ply"),
        ("torus_be.ply", "ply"),
        ("torus.off", "off"),
        ("torus_colour.off", "off"),
        ("torus_nodes.gltf", "gltf"),
        ("torus_mirrored.glb", "glb"),
    ] {
        let json = info_json(&data(name), &[]);
        assert_eq!(json["format"], format, "{name}");
        assert_eq!(
            (json["surfaceVertices"].as_u64(), json["genus"].as_f64()),
            (Some(60), Some(1.0)),
            "{name}"
        );
        assert!(!json["readNotes"].as_array().unwrap().is_empty(), "{name}");
        for field in json.as_object().unwrap().keys() {
            assert!(
                documented.contains(&format!("`{field}`")),
                "{field} is not in docs/cli.md"
            );
        }
    }
    let text = remesh(&["info", &data("torus_le.ply")]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.contains("format:          PLY (binary little-endian PLY, 60 vertices"),
        "{text}"
    );
}

#[test]
fn format_option_overrides_detection() {
    let json = info_json(&data("torus.off"), &["--format", "OFF"]);
    assert_eq!(json["format"], "off");
    let out = remesh(&["info", "--format", "ply", &data("torus.off")]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("PLY: line 1: a PLY file starts with the line \"ply\" [PlyHeader]"),
        "{}",
        stderr(&out)
    );
    let out = remesh(&[
        &data("torus.off"),
        "--format",
        "stl",
        "-o",
        "/dev/null/x.obj",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("torus.off: not an STL file: ")
            && stderr(&out).contains("[UnknownFormat]"),
        "{}",
        stderr(&out)
    );
    let out = remesh(&["info", "--format", "3ds", &data("torus.off")]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--format must be obj, stl, ply, off, gltf or glb, not 3ds"));
}

#[test]
fn read_errors_name_file_format_and_place_and_exit_2() {
    for (name, expected) in [
        (
            "broken_truncated.stl",
            "STL: byte 584: binary STL ends after 10 of the 12 triangles",
        ),
        ("broken_format.ply", "PLY: line 2: unknown format \"text\""),
        (
            "broken_count.off",
            "OFF: line 118: the header announces 60 faces",
        ),
        (
            "broken_magic.glb",
            "GLB: byte 0: a GLB file starts with the magic bytes",
        ),
        (
            "broken_external.gltf",
            "glTF: buffers[0]: the data is in another file (\"torus.bin\")",
        ),
    ] {
        let path = data(name);
        for args in [
            vec!["info", path.as_str()],
            vec![path.as_str(), "-o", "/dev/null/x.obj"],
        ] {
            let out = remesh(&args);
            assert_eq!(out.status.code(), Some(2), "{name}");
            let err = stderr(&out);
            assert!(
                err.contains(&format!("{path}: {expected}")),
                "{name}: {err}"
            );
        }
    }
}

#[test]
fn remesh_writes_the_format_of_the_output_extension() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("remesh-formats");
    std::fs::create_dir_all(&dir).unwrap();
    for ext in ["obj", "stl", "ply", "off"] {
        let output = dir.join(format!("out.{ext}"));
        let output = output.to_str().unwrap();
        let out = remesh(&[&data("torus_mirrored.glb"), "-o", output, "--json"]);
        assert_eq!(out.status.code(), Some(0), "{ext}: {}", stderr(&out));
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let json = info_json(output, &[]);
        assert_eq!(json["format"], ext);
        assert_eq!(json["surfaceVertices"], report["outputVertices"], "{ext}");
        assert_eq!(
            (json["closed"].as_bool(), json["genus"].as_f64()),
            (Some(true), Some(1.0))
        );
    }
    let bad = dir.join("out.glb");
    let out = remesh(&[&data("torus.obj"), "-o", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("use the extension .obj, .stl, .ply or .off"),
        "{}",
        stderr(&out)
    );
    assert!(!bad.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
