//! `remesh info` reports features: the text lines, the JSON `features` object (documented in
//! docs/cli.md), `--feature-angle`, OBJ `l` lines with their problems; `--features` on a
//! box remeshes and passes `--verify`.
#![cfg(not(target_arch = "wasm32"))]

mod cli_support;
use cli_support::{assert_exit, data, remesh, stdout, temp};

#[test]
fn info_prints_the_features_of_fandisk() {
    let out = remesh(&["info", &data("fandisk.obj")]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    for line in [
        "features:        700 edges (700 sharp at 60°, 0 boundary, 0 non-manifold, 0 given)",
        "polylines:       34 (0 closed), 24 corners, 0 boundary loops",
    ] {
        assert!(text.contains(line), "{text}");
    }
    // At least a ball per corner and one inside each of the 34 polylines.
    let balls: usize = text
        .lines()
        .find_map(|l| l.strip_prefix("protection:"))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .expect("a protection line");
    assert!(balls >= 24 + 34, "{text}");
}

#[test]
fn info_reports_protection_and_why_it_failed() {
    let json = |name: &str| {
        let out = remesh(&["info", "--json", &data(name)]);
        serde_json::from_str::<serde_json::Value>(&stdout(&out)).expect("JSON")["features"].clone()
    };
    let fandisk = json("fandisk.obj");
    assert!(fandisk["protectingBalls"].as_u64().unwrap() >= 24 + 34);
    assert!(fandisk["protectionProblem"].is_null());
    let suzanne = json("suzanne.obj");
    assert!(suzanne["protectingBalls"].is_null());
    assert_eq!(suzanne["protectionProblem"]["code"], "ProtectionFailed");
    let text = stdout(&remesh(&["info", &data("suzanne.obj")]));
    assert!(
        text.contains("protection:      none (ProtectionFailed: protection failed on feature"),
        "{text}"
    );
}

#[test]
fn info_json_has_the_documented_feature_fields_and_the_angle_option() {
    let out = remesh(&[
        "info",
        "--json",
        "--feature-angle",
        "90.5",
        &data("suzanne.obj"),
    ]);
    assert_exit(&out, 1);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    let f = json["features"].as_object().expect("a features object");
    let documented = include_str!("../docs/cli.md");
    for name in f.keys() {
        assert!(
            documented.contains(&format!("`features.{name}`")),
            "{name} not in docs/cli.md"
        );
    }
    assert_eq!(f["featureAngle"], 90.5);
    assert_eq!(
        (f["boundaryEdges"].as_u64(), f["boundaryLoops"].as_u64()),
        (Some(42), Some(4))
    );
    assert_eq!(f["nonManifoldEdges"], 1);
    let sharp_at_90 = f["sharpEdges"].as_u64().unwrap();
    let out = remesh(&["info", "--json", &data("suzanne.obj")]);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON");
    assert!(json["features"]["sharpEdges"].as_u64().unwrap() > sharp_at_90);
    for bad in ["181", "-1", "x", "NaN"] {
        let out = remesh(&["info", "--feature-angle", bad, &data("suzanne.obj")]);
        assert_exit(&out, 2);
    }
    assert_exit(
        &remesh(&["info", &data("suzanne.obj"), "--feature-angle"]),
        2,
    );
}

#[test]
fn info_takes_obj_l_lines_and_names_the_bad_ones_by_line() {
    let path = temp("cube_lines.obj");
    let cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
                f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n\
                l 1 2 3\nl 1 7\n";
    std::fs::write(&path, cube).unwrap();
    let out = remesh(&["info", &path]);
    assert_exit(&out, 0);
    let text = stdout(&out);
    assert!(text.contains("2 line elements (l) with 3 edges"), "{text}");
    assert!(text.contains("12 edges (12 sharp at 60°, 0 boundary, 0 non-manifold, 2 given)"));
    assert!(
        text.contains("feature problem FeatureEdgeNotOnSurface: feature edge 3 (line 16):"),
        "{text}"
    );
}

/// A box of 4×4 quads per face as OBJ text, and the OBJ ids of the vertices on the line
/// `y = 0.5` across its top face (`z = 1`), in order of `x`: grid lines of a flat face.
fn box_obj() -> (String, Vec<usize>) {
    let mut obj = String::new();
    let n = 4;
    let mut index = std::collections::HashMap::new();
    let mut faces = Vec::new();
    let corner = |axis: usize, side: f64, u: f64, v: f64| {
        let mut p = [0.0; 3];
        p[axis] = side;
        p[(axis + 1) % 3] = u;
        p[(axis + 2) % 3] = v;
        p
    };
    for axis in 0..3 {
        for side in [0.0, 1.0] {
            for i in 0..n {
                for j in 0..n {
                    let at = |i: usize, j: usize| {
                        corner(axis, side, i as f64 / n as f64, j as f64 / n as f64)
                    };
                    let mut q = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
                    if side == 0.0 {
                        q.reverse();
                    }
                    let ids: Vec<usize> = q
                        .iter()
                        .map(|p| {
                            let key = p.map(f64::to_bits);
                            let next = index.len() + 1;
                            *index.entry(key).or_insert_with(|| {
                                obj.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
                                next
                            })
                        })
                        .collect();
                    faces.push(format!("f {} {} {} {}\n", ids[0], ids[1], ids[2], ids[3]));
                }
            }
        }
    }
    obj.extend(faces);
    let line = (0..=n)
        .map(|i| index[&[i as f64 / n as f64, 0.5, 1.0].map(f64::to_bits)])
        .collect();
    (obj, line)
}

#[test]
fn remesh_with_features_passes_verify() {
    // The box (the helper adds `--verify`, which exits 3 on a wrong output): the protected
    // output checked from scratch, balls recomputed from G.
    let path = temp("box_features.obj");
    std::fs::write(&path, box_obj().0).unwrap();
    let out_path = temp("box_features_out.obj");
    let out = remesh(&[&path, "-o", &out_path, "--features", "--json"]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON report");
    assert_eq!(report["converged"], true);
    assert!(report["features"]["protectingBalls"].as_u64().unwrap() >= 8);
    assert_eq!(report["features"]["corners"], 8);
    assert_eq!(report["features"]["userEdges"], 0);
    // `--no-features` is the explicit default; the last of the two wins.
    let out = remesh(&[
        &path,
        "-o",
        &out_path,
        "--features",
        "--no-features",
        "--json",
    ]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON report");
    assert!(report.get("features").is_none(), "{report}");
}

/// Whether the output OBJ at `path` has the segment `y = 0.5, z = 1`, `0 ≤ x ≤ 1` as a chain
/// of its edges (its vertices on it, in order, joined one to the next, end to end).
fn keeps_the_line(path: &str) -> bool {
    let text = std::fs::read_to_string(path).unwrap();
    let out = delaunay_remesh::input::obj::parse_obj(&text).expect("an OBJ");
    let (p, f) = (&out.mesh.positions, &out.mesh.face_indices);
    let mut on: Vec<(f64, u32)> = (0..p.len() as u32)
        .filter(|&v| {
            let x = p[v as usize];
            (x.y - 0.5).abs() <= 1e-9 && (x.z - 1.0).abs() <= 1e-9
        })
        .map(|v| (p[v as usize].x, v))
        .collect();
    on.sort_by(|a, b| a.0.total_cmp(&b.0));
    let edges: std::collections::HashSet<(u32, u32)> = f
        .chunks_exact(3)
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    on.len() >= 2
        && on[0].0.abs() <= 1e-9
        && (on[on.len() - 1].0 - 1.0).abs() <= 1e-9
        && on
            .windows(2)
            .all(|w| edges.contains(&(w[0].1.min(w[1].1), w[0].1.max(w[1].1))))
}

#[test]
fn remesh_with_features_keeps_the_obj_l_lines_unless_told_to_ignore_them() {
    // An `l` line across a flat face (no dihedral angle): kept only as given.
    let (obj, line) = box_obj();
    let ids: Vec<String> = line.iter().map(|i| i.to_string()).collect();
    let path = temp("box_l.obj");
    std::fs::write(&path, format!("{obj}l {}\n", ids.join(" "))).unwrap();
    let out_path = temp("box_l_out.obj");
    let out = remesh(&[&path, "-o", &out_path, "--features", "--json"]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON report");
    assert_eq!(report["features"]["userEdges"], 4);
    assert_eq!(report["features"]["corners"], 8 + 2);
    assert!(keeps_the_line(&out_path), "the l line is not kept");
    let out = remesh(&[&path, "-o", &out_path, "--features"]);
    assert_exit(&out, 0);
    assert!(
        stdout(&out).contains("at 60° (4 given by l lines),"),
        "{}",
        stdout(&out)
    );
    // --ignore-lines: the lines are left out (the run is that of the box alone).
    let out = remesh(&[
        &path,
        "-o",
        &out_path,
        "--features",
        "--ignore-lines",
        "--json",
    ]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON report");
    assert_eq!(report["features"]["userEdges"], 0);
    assert!(!keeps_the_line(&out_path), "kept though ignored");
    let info = stdout(&remesh(&["info", &path, "--ignore-lines"]));
    assert!(info.contains("0 given)"), "{info}");
    // Without --features the lines are not features (the plain run).
    assert_exit(&remesh(&[&path, "-o", &out_path]), 0);
    assert!(!keeps_the_line(&out_path));
    // A line that is no edge of the mesh: refused with its line and code, as by `info`.
    let bad = temp("box_bad_l.obj");
    let lines = obj.lines().count();
    std::fs::write(&bad, format!("{obj}l {} {}\nl 1 99999\n", ids[0], ids[1])).unwrap();
    let out = remesh(&[&bad, "-o", &out_path, "--features"]);
    assert_exit(&out, 1);
    let message = cli_support::stderr(&out);
    assert!(
        message.contains(&format!(
            "feature edge 2 (line {}): vertex 99999 is beyond the 98 vertices [FeatureEdgeIndex]",
            lines + 2
        )),
        "{message}"
    );
    let info = stdout(&remesh(&["info", &bad]));
    assert!(
        info.contains(&format!(
            "feature problem FeatureEdgeIndex: feature edge 2 (line {}): vertex 99999",
            lines + 2
        )),
        "{info}"
    );
    assert!(
        info.contains("(remesh --features refuses these l lines;"),
        "{info}"
    );
    let ignored = stdout(&remesh(&["info", &bad, "--ignore-lines"]));
    assert!(!ignored.contains("feature problem"), "{ignored}");
}

/// A protection the input cannot have (a thin box whose sharp edges would need more than
/// 10 000 balls; a fuzz find) exits 2 with its code and the input's name, not the usage text
/// of a bad command line.
#[test]
fn a_protection_too_dense_is_named_without_the_usage_text() {
    let out = remesh(&[
        &data("thin_box_protection_too_dense.obj"),
        "-o",
        &temp("too_dense.obj"),
        "--features",
    ]);
    assert_exit(&out, 2);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("[ProtectionTooDense]"), "{err}");
    assert!(err.contains("thin_box_protection_too_dense.obj"), "{err}");
    assert!(!err.contains("usage:"), "{err}");
}
