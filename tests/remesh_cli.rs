//! The `remesh INPUT.obj -o OUTPUT.obj` command end to end (native only: spawns the binary).
#![cfg(not(target_arch = "wasm32"))]

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::quality::topology;
mod cli_support;
use cli_support::{assert_exit, data, remesh, temp};
use std::process::Command;

#[test]
fn remeshes_a_quad_mesh_and_writes_a_closed_obj_with_a_json_report() {
    let out_path = temp("spotq.obj");
    let out = remesh(&[
        &data("spot_quadrangulated.obj"),
        "-o",
        &out_path,
        "--lambda",
        "0.1",
        "--json",
    ]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON report");
    assert_eq!(report["converged"], true);
    assert_eq!(report["topology"]["preserved"], true);
    let text = std::fs::read_to_string(&out_path).unwrap();
    let mesh = parse_obj(&text).unwrap().mesh;
    assert!(mesh.face_sizes.iter().all(|&s| s == 3));
    assert_eq!(
        mesh.face_sizes.len() as u64,
        report["outputTriangles"].as_u64().unwrap()
    );
    let tris: Vec<[u32; 3]> = mesh
        .face_indices
        .chunks(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let topo = topology(mesh.positions.len(), &tris);
    assert!(topo.closed && topo.manifold && topo.oriented && topo.euler == 2);
}

#[test]
fn a_run_out_of_budget_still_writes_its_mesh_and_exits_4() {
    let out_path = temp("budget.obj");
    let out = remesh(&[&data("bunny.obj"), "-o", &out_path, "--max-vertices", "200"]);
    assert_eq!(out.status.code(), Some(4));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("did not converge") && stderr.contains("max vertices"),
        "{stderr}"
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("NOT converged"));
    assert!(std::fs::metadata(&out_path).unwrap().len() > 0);
}

#[test]
fn phases_and_bad_arguments() {
    let out_path = temp("phase.obj");
    let out = remesh(&[
        &data("bunny.obj"),
        "-o",
        &out_path,
        "--phase",
        "topology",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["lastPhase"], "topology");
    assert_eq!(report["insertions"]["radiusEdge"], 0);
    let input = data("bunny.obj");
    for bad in [
        &[&input[..]][..],
        &[&input, "-o"],
        &[&input, "-o", "x", "--lambda", "big"],
        &[&input, "-o", "x", "--phase", "all"],
        &[&input, "-o", "x", "--lambda", "7"],
    ] {
        let out = remesh(bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
    }
    let lam = remesh(&[&input, "-o", "x", "--lambda", "7"]);
    assert!(String::from_utf8_lossy(&lam.stderr).contains("lambda must be"));
}

#[test]
fn an_open_mesh_is_refused_with_its_reason() {
    let out = remesh(&[&data("suzanne.obj"), "-o", &temp("suz.obj")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("suzanne.obj"), "{stderr}");
    assert!(stderr.to_lowercase().contains("edge"), "{stderr}");
}

#[test]
fn crossing_faces_are_refused_naming_their_lines_and_a_time_limit_stops_the_run() {
    let out = remesh(&[&data("bad/crossing_tetrahedra.obj"), "-o", &temp("x.obj")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("face 4 (line 8) meets face 5 (line 13)"),
        "{stderr}"
    );
    let out_path = temp("limited.obj");
    let out = remesh(&[
        &data("bunny.obj"),
        "-o",
        &out_path,
        "--lambda",
        "0.005",
        "--max-seconds",
        "0.05",
        "--json",
    ]);
    assert_exit(&out, 4);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["stopReason"], "time limit");
    assert!(std::fs::metadata(&out_path).unwrap().len() > 0);
}

#[test]
fn a_closed_stdout_ends_the_program_with_status_141() {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_remesh"))
        .args(["info", &data("bunny.obj")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Close the reading end before the program writes (as `| head -0` would).
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_exit(&out, 141);
}

/// Every density and fidelity control is in `--help`, is parsed, reaches the run (the JSON
/// report says which control set the density) and is range-checked with exit code 2.
#[test]
fn density_controls_are_documented_parsed_and_checked() {
    let help = String::from_utf8(remesh(&["--help"]).stdout).unwrap();
    for flag in [
        "--lambda",
        "--max-radius",
        "--max-distance",
        "--max-distance-relative",
        "--target-vertices",
        "--max-vertices",
        "--size-floor",
        "--resolution-floor",
    ] {
        assert!(help.contains(flag), "--help does not mention {flag}");
    }
    let input = data("spot.obj");
    let json = |args: &[&str]| -> serde_json::Value {
        let out_path = temp("density.obj");
        let mut all = vec![input.as_str(), "-o", out_path.as_str(), "--json"];
        all.extend_from_slice(args);
        let out = remesh(&all);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice(&out.stdout).expect("JSON report")
    };
    let target = json(&["--target-vertices", "700", "--lambda", "0.05"]);
    assert_eq!(target["density"]["control"], "targetVertices");
    let n = target["outputVertices"].as_f64().unwrap();
    assert!((n / 700.0 - 1.0).abs() <= 0.05, "{n} vertices for 700");
    let bounded = json(&[
        "--lambda",
        "0.1",
        "--max-distance-relative",
        "0.01",
        "--max-distance",
        "0.5",
        "--size-floor",
        "0.001",
        "--resolution-floor",
        "0.5",
        "--max-radius",
        "1",
    ]);
    let d = &bounded["density"];
    assert_eq!(d["control"], "maxDistance");
    let diag = 2.588; // spot's bounding-box diagonal (inventory)
    assert!((d["maxDistance"].as_f64().unwrap() - 0.01 * diag).abs() < 0.001);
    assert!(d["maxDeviation"].as_f64().unwrap() <= d["maxDistance"].as_f64().unwrap());
    for bad in [
        ["--max-distance", "-1"],
        ["--max-distance-relative", "0"],
        ["--target-vertices", "3"],
        ["--target-vertices", "many"],
        ["--size-floor", "2"],
        ["--resolution-floor", "-1"],
        ["--max-radius", "0"],
    ] {
        let out = remesh(&[&input, "-o", &temp("bad.obj"), bad[0], bad[1]]);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
    }
}

#[test]
fn max_radius_caps_every_output_circumradius_and_bad_values_are_usage_errors() {
    use delaunay_remesh::geom::construct::tri_circumradius;
    let out_path = temp("bunny-capped.obj");
    let cap = 0.5;
    let out = remesh(&[
        &data("bunny.obj"),
        "-o",
        &out_path,
        "--lambda",
        "0.1",
        "--max-radius",
        "0.5",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON report");
    assert!(report["insertions"]["maxRadius"].as_u64().unwrap() > 0);
    let mesh = parse_obj(&std::fs::read_to_string(&out_path).unwrap())
        .unwrap()
        .mesh;
    for c in mesh.face_indices.chunks(3) {
        let [a, b, d] = [c[0], c[1], c[2]].map(|v| mesh.positions[v as usize]);
        // The cap is on the restricted triangles' circumradii; the OBJ's decimals round it.
        assert!(tri_circumradius(a, b, d) <= cap * (1.0 + 1e-6));
    }
    for bad in ["0", "-1", "nan", "x"] {
        let out = remesh(&[&data("bunny.obj"), "-o", &out_path, "--max-radius", bad]);
        assert_eq!(out.status.code(), Some(2), "--max-radius {bad}");
    }
}

#[test]
fn the_text_summary_reads_naturally_and_its_insertion_counts_add_up() {
    let out = remesh(&[
        &data("spot_quadrangulated.obj"),
        "-o",
        &temp("spotq_text.obj"),
        "--lambda",
        "0.1",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains(", 1 component, euler 2"), "{text}");
    assert!(!text.contains(" 1 components"), "{text}");
    assert!(text.ends_with("\n  converged\n"), "{text}");
    // One line counts every insertion, the sizing field's and the distance bound's included,
    // and its total is their sum.
    let line = text
        .lines()
        .find(|l| l.starts_with("  inserted "))
        .expect("inserted line");
    let numbers: Vec<usize> = line
        .split([' ', ',', ':'])
        .filter_map(|w| w.parse().ok())
        .collect();
    assert_eq!(numbers.len(), 11, "{line}");
    assert_eq!(numbers[0], numbers[1..].iter().sum::<usize>(), "{line}");
    assert!(
        line.contains(", sizing ") && line.contains(", max distance "),
        "{line}"
    );
    assert!(!text.contains("insertions"), "{text}");
}

#[test]
fn validation_and_parameter_errors_end_with_their_code_like_read_errors() {
    let pillow = temp("pillow.obj");
    std::fs::write(&pillow, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n").unwrap();
    let out = remesh(&[&pillow, "-o", &temp("pillow_out.obj")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.trim_end().ends_with(" [DegenerateComponent]"),
        "{stderr}"
    );
    let open = remesh(&[&data("suzanne.obj"), "-o", &temp("suz2.obj")]);
    let stderr = String::from_utf8_lossy(&open.stderr);
    assert!(
        stderr.trim_end().ends_with(" [NonManifoldEdge]"),
        "{stderr}"
    );
    let bad = remesh(&[&pillow, "-o", &temp("p.obj"), "--lambda", "7"]);
    assert_eq!(bad.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&bad.stderr);
    assert!(stderr.contains(" [InvalidLambda]\n"), "{stderr}");
    let truncated = temp("truncated.stl");
    let mut stl = vec![0u8; 80];
    stl.extend(2u32.to_le_bytes());
    stl.extend([0u8; 50]);
    std::fs::write(&truncated, stl).unwrap();
    let read = remesh(&[&truncated, "-o", &temp("t.obj")]);
    assert_eq!(read.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&read.stderr);
    assert!(stderr.trim_end().ends_with(" [StlTruncated]"), "{stderr}");
}

#[test]
fn timings_name_every_step_and_add_up_inside_the_total() {
    let out_path = temp("timings.obj");
    let out = remesh(&[
        &data("bunny.obj"),
        "-o",
        &out_path,
        "--lambda",
        "0.1",
        "--json",
        "--timings",
    ]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON report");
    let t = &report["timings"];
    let steps = [
        "read",
        "fillHoles",
        "validate",
        "selfCrossing",
        "bvh",
        "sizing",
        "initialSample",
        "refinement",
        "extract",
        "orient",
        "quality",
        "sizeRatio",
        "poleRatio",
        "deviation",
        "topology",
        "hausdorff",
        "deliver",
        "otherRuns",
        "write",
    ];
    let secs = |k: &str| t[k].as_f64().unwrap_or_else(|| panic!("timings.{k}: {t}"));
    for k in steps {
        assert!(secs(k) >= 0.0, "{k}");
    }
    // The CLI reads and writes a file: those spans were measured (a file of 110 KB takes
    // some time to parse, whatever the clock's resolution).
    assert!(secs("read") > 0.0);
    assert_eq!(
        secs("total"),
        report["phaseSeconds"]["total"].as_f64().unwrap()
    );
    let inside: f64 = steps[1..steps.len() - 1].iter().map(|k| secs(k)).sum();
    assert!(inside <= secs("total") * (1.0 + 1e-9) + 1e-9);
    // With --json the table goes to stderr, one line per step, so stdout stays JSON.
    let stderr = String::from_utf8_lossy(&out.stderr);
    for k in steps {
        assert!(
            stderr.lines().any(|l| l.trim_start().starts_with(k)),
            "{k} missing from\n{stderr}"
        );
    }
    let text = remesh(&[&data("bunny.obj"), "-o", &out_path, "--timings"]);
    assert_exit(&text, 0);
    let stdout = String::from_utf8_lossy(&text.stdout);
    assert!(stdout.contains("timings (seconds, share of"), "{stdout}");
}

#[test]
fn verify_checks_converged_and_unconverged_outputs() {
    // cli_support adds --verify to every remeshing command; here its verdict is read.
    let done = remesh(&[&data("bunny.obj"), "-o", &temp("verified.obj")]);
    assert_exit(&done, 0);
    let said = String::from_utf8_lossy(&done.stderr);
    assert!(
        said.contains("verify: ok") && said.contains("paper's guarantees"),
        "{said}"
    );
    let cut = remesh(&[
        &data("bunny.obj"),
        "-o",
        &temp("verified_cut.obj"),
        "--max-vertices",
        "300",
    ]);
    assert_exit(&cut, 4);
    let said = String::from_utf8_lossy(&cut.stderr);
    assert!(
        said.contains("verify: ok") && said.contains("no other guarantee") && said.contains("on G"),
        "{said}"
    );
}
