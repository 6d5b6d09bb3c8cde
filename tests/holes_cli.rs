//! `--fill-holes`, `--max-hole-edges` and the holes lines of `remesh info`, end to end
//! (native only: spawns the binary).
#![cfg(not(target_arch = "wasm32"))]

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::quality::topology;
mod cli_support;
use cli_support::{assert_exit, remesh, temp};

/// A UV sphere (20 longitudes, 10 bands) as OBJ quads and polar triangles, without the faces
/// whose first corner has z > 0.8 (one hole around the north pole) and without one quad on the
/// equator (a second hole of 4 edges).
fn open_sphere_obj() -> String {
    let (segments, rings) = (20usize, 10usize);
    let mut text = String::from("v 0 0 1\n");
    let mut z = vec![1.0];
    for r in 1..rings {
        let theta = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..segments {
            let phi = std::f64::consts::TAU * s as f64 / segments as f64;
            let p = [
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ];
            text += &format!("v {} {} {}\n", p[0], p[1], p[2]);
            z.push(p[2]);
        }
    }
    text += "v 0 0 -1\n";
    z.push(-1.0);
    let south = 1 + (rings - 1) * segments + 1;
    let at = |r: usize, s: usize| 2 + (r - 1) * segments + s % segments;
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for s in 0..segments {
        faces.push(vec![1, at(1, s), at(1, s + 1)]);
        faces.push(vec![south, at(rings - 1, s + 1), at(rings - 1, s)]);
    }
    for r in 1..rings - 1 {
        for s in 0..segments {
            faces.push(vec![at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)]);
        }
    }
    let equator_quad = vec![at(5, 3), at(6, 3), at(6, 4), at(5, 4)];
    for f in faces {
        if z[f[0] - 1] > 0.8 || f == equator_quad {
            continue;
        }
        let ids: Vec<String> = f.iter().map(|v| v.to_string()).collect();
        text += &format!("f {}\n", ids.join(" "));
    }
    text
}

#[test]
fn info_counts_the_holes_and_fill_holes_closes_them() {
    let input = temp("open_sphere.obj");
    std::fs::write(&input, open_sphere_obj()).unwrap();

    let info = remesh(&["info", &input]);
    assert_eq!(info.status.code(), Some(1));
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(
        text.contains("holes:           2 (--fill-holes would close them)"),
        "{text}"
    );
    let json = remesh(&["info", &input, "--json"]);
    let info: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(info["holes"], 2);
    assert_eq!(info["fillHolesWouldClose"], true);
    // Its boundary is its only problem: feature protection would remesh it open.
    assert_eq!(info["remeshableWithFeatures"], true);
    // Said on the lines a reader looks at: still a problem, but not for --features.
    assert!(
        text.contains(
            "remeshable:      no as it is, but yes with --features: its one problem is the \
             open boundary, which feature protection keeps (as feature polylines)"
        ),
        "{text}"
    );
    assert!(
        text.contains("problem BoundaryEdges (without --features only): open surface: "),
        "{text}"
    );

    assert!(text.contains("(hole filling, --fill-holes / fillHoles, closes these holes)"));
    let refused = remesh(&[&input, "-o", &temp("x.obj")]);
    assert_eq!(refused.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains(
            "(hole filling, --fill-holes / fillHoles, closes these holes) or feature \
             protection, which keeps the boundary (--features / features: 'auto') \
             [BoundaryEdges]"
        ),
        "{stderr}"
    );

    let output = temp("filled.obj");
    let out = remesh(&[
        &input,
        "-o",
        &output,
        "--fill-holes",
        "--lambda",
        "0.1",
        "--json",
    ]);
    assert_exit(&out, 0);
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let holes = report["holesFilled"].as_array().unwrap();
    let mut edges: Vec<u64> = holes
        .iter()
        .map(|h| h["boundaryEdges"].as_u64().unwrap())
        .collect();
    edges.sort_unstable();
    assert_eq!(edges, [4, 20]);
    for h in holes {
        assert!(h["area"].as_f64().unwrap() > 0.0);
        assert_eq!(h["position"].as_array().unwrap().len(), 3);
        assert_eq!(h["fairingConverged"], true);
    }
    assert_eq!(report["topology"]["preserved"], true);
    let mesh = parse_obj(&std::fs::read_to_string(&output).unwrap())
        .unwrap()
        .mesh;
    let tris: Vec<[u32; 3]> = mesh
        .face_indices
        .chunks(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let topo = topology(mesh.positions.len(), &tris);
    assert!(topo.closed && topo.manifold && topo.oriented && topo.euler == 2);

    let text = remesh(&[&input, "-o", &output, "--fill-holes", "--lambda", "0.1"]);
    let stdout = String::from_utf8_lossy(&text.stdout);
    assert_eq!(stdout.matches("  hole    ").count(), 2, "{stdout}");
    // The summary gives the file's own figures apart from those of the filled mesh remeshed.
    let obj = open_sphere_obj();
    let (v, f) = (obj.matches("\nv ").count() + 1, obj.matches("\nf ").count());
    let read = format!("  read    {v} vertices, {f} faces\n  input   ");
    assert!(stdout.contains(&read), "{read} in {stdout}");
    assert!(
        stdout.contains(", 1 component, euler 2 (holes filled: the mesh remeshed)\n"),
        "{stdout}"
    );
}

#[test]
fn max_hole_edges_and_its_errors() {
    let input = temp("open_sphere2.obj");
    std::fs::write(&input, open_sphere_obj()).unwrap();
    let small = remesh(&[
        &input,
        "-o",
        &temp("y.obj"),
        "--fill-holes",
        "--max-hole-edges",
        "10",
    ]);
    assert_eq!(small.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&small.stderr);
    assert!(
        stderr.contains("20 boundary edges") && stderr.contains("more than 10"),
        "{stderr}"
    );
    let alone = remesh(&[&input, "-o", &temp("y.obj"), "--max-hole-edges", "10"]);
    assert_eq!(alone.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&alone.stderr).contains("needs --fill-holes"));
    let bad = remesh(&[
        &input,
        "-o",
        &temp("y.obj"),
        "--fill-holes",
        "--max-hole-edges",
        "2000",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&bad.stderr).contains("maxHoleEdges must be between 3 and 1000")
    );
}
