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

#[test]
fn remesh_with_features_passes_verify() {
    // A box of 4×4 cells per face (the helper adds `--verify`, which exits 3 on a wrong
    // output): the protected output checked from scratch, balls recomputed from G.
    let path = temp("box_features.obj");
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
    std::fs::write(&path, obj).unwrap();
    let out_path = temp("box_features_out.obj");
    let out = remesh(&[&path, "-o", &out_path, "--features", "--json"]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("JSON report");
    assert_eq!(report["converged"], true);
    assert!(report["features"]["protectingBalls"].as_u64().unwrap() >= 8);
    assert_eq!(report["features"]["corners"], 8);
}
