//! The `remesh` program: `info` output and exit codes, usage errors, the remesh stub.
#![cfg(not(target_arch = "wasm32"))]

mod cli_support;
use cli_support::{data, remesh, stderr, stdout};

#[test]
fn info_on_a_closed_mesh_exits_0_with_the_figures() {
    let out = remesh(&["info", &data("quad_torus.obj")]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    for line in [
        "polygons:        4608 (4-gons: 4608)",
        "triangles:       9216",
        "remeshable:      yes",
    ] {
        assert!(text.contains(line), "{text}");
    }
}

#[test]
fn info_json_has_the_documented_fields_and_exits_1_when_not_remeshable() {
    let out = remesh(&["info", "--no-weld", "--json", &data("suzanne.obj")]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    let documented = include_str!("../docs/cli.md");
    let fields = json.as_object().unwrap();
    for (name, _) in fields {
        assert!(
            documented.contains(&format!("`{name}`")),
            "{name} is not in docs/cli.md"
        );
    }
    assert_eq!(json["vertices"], 507);
    assert_eq!(json["polygonSizes"]["4"], 468);
    assert_eq!(json["nonManifoldEdges"], 1);
    assert_eq!(json["boundaryLoops"], 4);
    assert_eq!(json["remeshable"], false);
    assert_eq!(json["perComponent"].as_array().unwrap().len(), 3);
    let codes: Vec<&str> = json["problems"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["code"].as_str().unwrap())
        .collect();
    assert_eq!(
        codes,
        [
            "NonManifoldEdge",
            "NonManifoldVertex",
            "BoundaryEdges",
            "SelfIntersection"
        ]
    );
}

#[test]
fn welding_is_on_unless_turned_off() {
    let welded = remesh(&["info", "--json", &data("two_spheres.obj")]);
    assert_eq!(welded.status.code(), Some(0), "{}", stdout(&welded));
    let json: serde_json::Value = serde_json::from_str(&stdout(&welded)).unwrap();
    assert_eq!(
        (
            json["weldedVertices"].as_u64(),
            json["collapsedFaces"].as_u64()
        ),
        (Some(16), Some(32))
    );
    let apart = remesh(&["info", "--no-weld", &data("two_spheres.obj")]);
    assert_eq!(apart.status.code(), Some(1));
    assert!(stdout(&apart).contains("problem ZeroAreaFace: face 1470 (line 10423)"));
}

#[test]
fn unreadable_input_exits_2_naming_file_and_line() {
    let missing = remesh(&["info", "/nonexistent/x.obj"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("cannot read /nonexistent/x.obj"));
    let path = std::env::temp_dir().join(format!("remesh-bad-{}.obj", std::process::id()));
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n").unwrap();
    let bad = remesh(&["info", path.to_str().unwrap()]);
    std::fs::remove_file(&path).ok();
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        stderr(&bad).contains("line 3: bad number \"zero\""),
        "{}",
        stderr(&bad)
    );
}

#[test]
fn usage_errors_exit_2_and_help_exits_0() {
    for args in [
        &[][..],
        &["info"],
        &["info", "a.obj", "b.obj"],
        &["info", "--frobnicate", "a.obj"],
    ] {
        let out = remesh(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(stderr(&out).contains("usage:"), "{args:?}");
    }
    let help = remesh(&["--help"]);
    assert_eq!(help.status.code(), Some(0));
    // Every input format is accepted, so the usage names no extension.
    let text = stdout(&help);
    assert!(text.contains("remesh info INPUT [--json]"), "{text}");
    assert!(text.contains("remesh INPUT -o OUTPUT "), "{text}");
    assert!(
        !text.contains(".obj -o") && !text.contains("INPUT.obj"),
        "{text}"
    );
}

#[test]
fn the_boundary_problem_does_not_promise_what_the_hole_check_denies() {
    let out = remesh(&["info", &data("suzanne.obj")]);
    let text = stdout(&out);
    assert!(
        text.contains("holes:           4 (--fill-holes cannot close them)"),
        "{text}"
    );
    let line = text
        .lines()
        .find(|l| l.starts_with("problem BoundaryEdges: "))
        .expect("BoundaryEdges line");
    assert!(
        line.contains(
            "(hole filling, --fill-holes / fillHoles, cannot close these holes as the mesh is) \
             or feature protection, which keeps the boundary (--features / features: 'auto')"
        ),
        "{line}"
    );
    assert!(!line.contains("closes"), "{line}");
    assert!(!text.contains("in JavaScript"), "{text}");
}

#[test]
fn genus_is_printed_only_where_it_is_defined() {
    // Suzanne's head has a non-manifold edge and vertices: no genus for it nor for the total;
    // its eyes (unwelded) are disks of genus 0.
    let text = stdout(&remesh(&["info", "--no-weld", &data("suzanne.obj")]));
    assert!(text.contains("euler / genus:   3 / —\n"), "{text}");
    assert_eq!(text.matches(", genus —\n").count(), 1, "{text}");
    assert_eq!(
        text.matches("boundary loops, euler 1, genus 0\n").count(),
        2,
        "{text}"
    );
    assert!(!text.contains("-0.5"), "{text}");
    // The JSON keeps the formula's value (documented in docs/cli.md).
    let json = remesh(&["info", "--no-weld", "--json", &data("suzanne.obj")]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&json)).unwrap();
    assert_eq!(json["genus"], -0.5);
    let torus = stdout(&remesh(&["info", &data("quad_torus.obj")]));
    assert!(torus.contains("euler / genus:   0 / 1\n"), "{torus}");
    assert!(torus.contains(", euler 0, genus 1\n"), "{torus}");
}

/// A valid mesh with a part thinner than the default size floor: `info` calls it remeshable
/// (validation accepts it) but warns that `remesh` at the default floor refuses it, naming the
/// part, its line and its thickness, and `remesh` does refuse it with the same code.
#[test]
fn info_warns_of_a_component_thinner_than_the_default_size_floor() {
    let plate = &data("bad/cube_and_thin_plate.obj");
    let out = remesh(&["info", plate]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("remeshable:      yes"), "{text}");
    let thickness = 2e-5 / 11f64.sqrt();
    assert!(
        text.contains(&format!(
            "warning ThinComponent: component 2, with face 7 (line 24), is too thin for the \
             size floor: it lies in a slab {thickness:.3e} of the model's diagonal thick"
        )),
        "{text}"
    );
    let json = remesh(&["info", "--json", plate]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&json)).expect("JSON");
    assert_eq!(json["warnings"][0]["code"], "ThinComponent");
    assert_eq!(json["problems"].as_array().map(Vec::len), Some(0));
    let run = remesh(&[plate, "-o", &cli_support::temp("thin.obj")]);
    assert_eq!(run.status.code(), Some(1));
    assert!(stderr(&run).contains("[ThinComponent]"), "{}", stderr(&run));
    // Not thin: no warning.
    let torus = remesh(&["info", "--json", &data("quad_torus.obj")]);
    let torus: serde_json::Value = serde_json::from_str(&stdout(&torus)).expect("JSON");
    assert_eq!(torus["warnings"].as_array().map(Vec::len), Some(0));
}
