//! Feature detection (`features`): sharp edges by dihedral angle, boundary loops, OBJ `l`
//! lines and user edges through welding, chaining into polylines between corners; against a
//! brute-force angle classification on the real meshes. Runs natively and in Chromium.

use delaunay_remesh::features::{self, detect, is_sharp, kind, FeatureOptions, Features, UserEdge};
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{read_mesh, PolygonMesh, ValidateOptions};
use std::collections::{BTreeMap, BTreeSet, HashMap};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

const CUBE: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n\
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4\n";

/// Features of OBJ text through the `remesh info` path (welding on).
fn inspect_obj(text: &str, angle: f64) -> (Features, features::FeatureSummary) {
    let obj = parse_obj(text).expect("parses");
    let user = UserEdge::from_obj_lines(&obj.lines);
    inspect_mesh(&obj.mesh, Some(&obj.face_lines), &user, angle)
}

fn inspect_mesh(
    mesh: &PolygonMesh,
    lines: Option<&[u32]>,
    user: &[UserEdge],
    angle: f64,
) -> (Features, features::FeatureSummary) {
    let (_, f, summary) = features::inspect(
        mesh,
        lines,
        user,
        &ValidateOptions { weld: true },
        &FeatureOptions { angle },
    )
    .expect("valid angle");
    assert_consistent(&f);
    (f, summary)
}

/// What every result must satisfy: sorted unique edges; each in exactly one polyline, whose
/// consecutive vertices are feature edges; corners exactly the vertices of degree ≠ 2; open
/// polylines run corner to corner with no corner inside, closed ones contain none.
fn assert_consistent(f: &Features) {
    assert!(f.edges.windows(2).all(|w| w[0].ends < w[1].ends), "sorted");
    assert!(f
        .edges
        .iter()
        .all(|e| e.ends[0] < e.ends[1] && e.kinds != 0));
    let mut degree: BTreeMap<u32, usize> = BTreeMap::new();
    for e in &f.edges {
        e.ends
            .iter()
            .for_each(|&v| *degree.entry(v).or_default() += 1);
    }
    let corners: Vec<u32> = degree
        .iter()
        .filter(|(_, &d)| d != 2)
        .map(|(&v, _)| v)
        .collect();
    assert_eq!(f.corners, corners);
    let corner_set: BTreeSet<u32> = corners.iter().copied().collect();
    let mut seen = BTreeSet::new();
    for p in &f.polylines {
        let v = &p.vertices;
        let mut steps: Vec<[u32; 2]> = v.windows(2).map(|w| [w[0], w[1]]).collect();
        if p.closed {
            assert!(v.len() >= 3, "a loop has at least 3 vertices: {v:?}");
            steps.push([v[v.len() - 1], v[0]]);
            assert!(
                v.iter().all(|x| !corner_set.contains(x)),
                "corner in a loop"
            );
        } else {
            assert!(corner_set.contains(&v[0]) && corner_set.contains(&v[v.len() - 1]));
            assert!(v[1..v.len() - 1].iter().all(|x| !corner_set.contains(x)));
        }
        assert_eq!(steps.len(), p.edge_count());
        for [a, b] in steps {
            let key = [a.min(b), a.max(b)];
            assert!(
                f.edges.binary_search_by(|e| e.ends.cmp(&key)).is_ok(),
                "polyline step {key:?} is not a feature edge"
            );
            assert!(seen.insert(key), "edge {key:?} in two polylines");
        }
    }
    assert_eq!(
        seen.len(),
        f.edges.len(),
        "every feature edge in a polyline"
    );
}

/// A regular `n`-gon prism of radius 1 and height 1, side quads and two `n`-gon caps.
fn prism(n: usize) -> PolygonMesh {
    let mut positions = Vec::new();
    for z in [0.0, 1.0] {
        for i in 0..n {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            positions.push(DVec3::new(a.cos(), a.sin(), z));
        }
    }
    let n32 = n as u32;
    let mut faces: Vec<Vec<u32>> = (0..n32)
        .map(|i| vec![i, (i + 1) % n32, n32 + (i + 1) % n32, n32 + i])
        .collect();
    faces.push((0..n32).rev().collect());
    faces.push((n32..2 * n32).collect());
    polygons(positions, &faces)
}

fn polygons(positions: Vec<DVec3>, faces: &[Vec<u32>]) -> PolygonMesh {
    PolygonMesh {
        positions,
        face_indices: faces.iter().flatten().copied().collect(),
        face_sizes: faces.iter().map(|f| f.len() as u32).collect(),
    }
}

/// An icosahedron subdivided `levels` times, projected on the unit sphere.
fn sphere(levels: usize) -> PolygonMesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut p: Vec<DVec3> = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ]
    .iter()
    .map(|&a| DVec3::from_array(a).normalize())
    .collect();
    let mut tris: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut next = Vec::new();
        for [a, b, c] in tris {
            let mut m = |x: u32, y: u32| {
                *mid.entry((x.min(y), x.max(y))).or_insert_with(|| {
                    p.push(((p[x as usize] + p[y as usize]) / 2.0).normalize());
                    p.len() as u32 - 1
                })
            };
            let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        tris = next;
    }
    PolygonMesh::from_triangles(p, &tris)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_cube_has_12_sharp_edges_8_corners_and_12_polylines() {
    let (f, s) = inspect_obj(CUBE, 60.0);
    assert_eq!((s.feature_edges, s.sharp_edges), (12, 12));
    assert_eq!((s.polylines, s.closed_polylines, s.corners), (12, 0, 8));
    assert_eq!(
        (s.boundary_edges, s.boundary_loops, s.user_edges),
        (0, 0, 0)
    );
    assert_eq!(f.corners, (0..8).collect::<Vec<u32>>());
    assert!(f.polylines.iter().all(|p| p.vertices.len() == 2));
    // The quads' diagonals are flat: not features at any angle above 0.
    assert_eq!(inspect_obj(CUBE, 1.0).1.sharp_edges, 12);
    // 90° is a tie (the normals are exactly perpendicular): sharp; above it, nothing is.
    assert_eq!(inspect_obj(CUBE, 90.0).1.sharp_edges, 12);
    assert_eq!(inspect_obj(CUBE, 90.001).1.sharp_edges, 0);
    // At 0° every edge is sharp, the 6 diagonals too.
    assert_eq!(inspect_obj(CUBE, 0.0).1.sharp_edges, 18);
}

/// The cube with every face reversed (inside out) or with some faces reversed: validation
/// reorients them after building the topology, and the features must not change.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn reoriented_faces_keep_their_features() {
    let flip = |line: &str| match line.strip_prefix("f ") {
        Some(ids) => format!("f {}", ids.split(' ').rev().collect::<Vec<_>>().join(" ")),
        None => line.to_string(),
    };
    let inside_out: String = CUBE.lines().map(|l| flip(l) + "\n").collect();
    let mixed: String = CUBE
        .lines()
        .enumerate()
        .map(|(i, l)| if i % 3 == 0 { flip(l) } else { l.to_string() } + "\n")
        .collect();
    for (name, text) in [("inside out", &inside_out), ("mixed", &mixed)] {
        let (f, s) = inspect_obj(text, 60.0);
        assert_eq!(
            (s.sharp_edges, s.polylines, s.corners),
            (12, 12, 8),
            "{name}"
        );
        assert_eq!(f.corners, (0..8).collect::<Vec<u32>>(), "{name}");
        assert_eq!(inspect_obj(text, 0.0).1.sharp_edges, 18, "{name}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn angle_ties_at_rounded_coordinates_count_as_sharp() {
    // A regular hexagonal prism: its side edges are at 60° (= the default) only up to the
    // rounding of cos/sin; all six must count, and the 12 rim edges (90°).
    let (f, s) = inspect_mesh(&prism(6), None, &[], 60.0);
    assert_eq!(s.sharp_edges, 18, "{:?}", f.edges);
    assert_eq!((s.corners, s.polylines), (12, 18));
    assert_eq!(inspect_mesh(&prism(6), None, &[], 60.001).1.sharp_edges, 12);
    // A 12-gon prism's sides are at 30°: ties at 30, none at 30.001.
    assert_eq!(inspect_mesh(&prism(12), None, &[], 30.0).1.sharp_edges, 36);
    assert_eq!(
        inspect_mesh(&prism(12), None, &[], 30.001).1.sharp_edges,
        24
    );
    // A rotated, translated copy of the cube (rounded coordinates): the same 12 at 90°.
    let (ax, ay) = (0.3f64, 1.1f64);
    let rotate = |p: DVec3| {
        let p = DVec3::new(
            p.x,
            p.y * ax.cos() - p.z * ax.sin(),
            p.y * ax.sin() + p.z * ax.cos(),
        );
        DVec3::new(
            p.x * ay.cos() + p.z * ay.sin(),
            p.y,
            -p.x * ay.sin() + p.z * ay.cos(),
        ) + DVec3::new(1e3, -7.0, 0.1)
    };
    let mut cube = parse_obj(CUBE).unwrap().mesh;
    cube.positions.iter_mut().for_each(|p| *p = rotate(*p));
    assert_eq!(inspect_mesh(&cube, None, &[], 90.0).1.sharp_edges, 12);
    assert_eq!(inspect_mesh(&cube, None, &[], 89.999).1.sharp_edges, 12);
    assert_eq!(inspect_mesh(&cube, None, &[], 90.001).1.sharp_edges, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_sharp_test_follows_the_angle_whatever_the_orientation_and_order() {
    // Two triangles on the edge (0,0,0)-(1,0,0), the second turned by `t` degrees from the
    // flat position: the normals' angle is `t`.
    let (u, v) = (DVec3::ZERO, DVec3::X);
    let w1 = DVec3::new(0.3, 1.0, 0.0);
    for t in [0.5, 10.0, 45.0, 60.0, 89.0, 120.0, 179.0] {
        let r = (180.0f64 - t).to_radians();
        let w2 = DVec3::new(0.7, r.cos(), r.sin()) * 2.5;
        for angle in [0.0, t - 0.01, t + 0.01, 180.0] {
            let expect = angle <= t + 1e-9;
            // Either end first, either opposite corner first: the same answer.
            for (a, b, c, d) in [
                (u, v, w1, w2),
                (v, u, w1, w2),
                (u, v, w2, w1),
                (v, u, w2, w1),
            ] {
                assert_eq!(is_sharp(angle, a, b, c, d), expect, "t {t} angle {angle}");
            }
        }
    }
    // No normal, no angle: a zero-area triangle's edges are not sharp.
    assert!(!is_sharp(0.0, u, v, DVec3::new(2.0, 0.0, 0.0), w1));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_smooth_sphere_has_no_features() {
    let (f, s) = inspect_mesh(&sphere(3), None, &[], 60.0);
    assert_eq!(f, Features::default());
    assert_eq!(s.feature_edges, 0);
    // Below its smallest normal angle (brute force) every one of its 1920 edges is sharp,
    // above its largest none is.
    let angles: Vec<f64> = brute_force_angles(&sphere(3)).iter().map(|a| a.1).collect();
    let (lo, hi) = angles
        .iter()
        .fold((180f64, 0f64), |(lo, hi), &a| (lo.min(a), hi.max(a)));
    assert!(angles.len() == 1920 && hi < 15.0, "{lo}..{hi}");
    assert_eq!(
        inspect_mesh(&sphere(3), None, &[], lo - 0.01).1.sharp_edges,
        1920
    );
    assert_eq!(
        inspect_mesh(&sphere(3), None, &[], hi + 0.01).1.sharp_edges,
        0
    );
    assert!(inspect_mesh(&sphere(3), None, &[], hi - 0.01).1.sharp_edges > 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn every_boundary_loop_of_an_open_mesh_is_a_feature_polyline() {
    // A 24-sided tube without caps: two boundary loops, no corners, no sharp edges.
    let mut tube = prism(24);
    let caps = 24 + 24;
    tube.face_indices.truncate(tube.face_indices.len() - caps);
    tube.face_sizes.truncate(24);
    let (f, s) = inspect_mesh(&tube, None, &[], 60.0);
    assert_eq!(
        (s.boundary_edges, s.boundary_loops, s.sharp_edges),
        (48, 2, 0)
    );
    assert_eq!((s.polylines, s.closed_polylines, s.corners), (2, 2, 0));
    assert_eq!(f.polylines[0].vertices, (0..24).collect::<Vec<u32>>());
    assert_eq!(f.polylines[1].vertices, (24..48).collect::<Vec<u32>>());
    assert!(f.edges.iter().all(|e| e.kinds == kind::BOUNDARY));
    // A box without its lid: the rim's four corners also end a vertical sharp edge each.
    let open_box = CUBE.replace("f 5 6 7 8\n", "");
    let (_, s) = inspect_obj(&open_box, 60.0);
    assert_eq!(
        (s.boundary_edges, s.boundary_loops, s.sharp_edges),
        (4, 1, 8)
    );
    assert_eq!((s.polylines, s.closed_polylines, s.corners), (12, 0, 8));
    // Suzanne has 4 boundary loops and a non-manifold edge, which is a feature too.
    let (_, s) = inspect_obj(include_str!("data/suzanne.obj"), 60.0);
    assert_eq!(
        (s.boundary_edges, s.boundary_loops, s.non_manifold_edges),
        (42, 4, 1)
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn obj_l_lines_are_user_feature_edges_mapped_through_welding() {
    // A flat 2×1 strip of four triangles, with every vertex repeated (no shared vertex as
    // given): welding joins them. `l` lines name copies; errors name their line.
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n\
                v 1 0 0\nv 1 1 0\n\
                f 1 2 3\nf 1 3 4\nf 7 5 6\nf 7 6 8\n\
                l 7 8\n\
                l 2/1 3 4\n\
                l 1 9\n\
                l 2 7\n\
                l 1 6\n";
    let obj = parse_obj(text).unwrap();
    assert_eq!(obj.lines.len(), 5);
    assert_eq!(
        (obj.lines[1].vertices.clone(), obj.lines[1].line),
        (vec![1, 2, 3], 14)
    );
    let (f, s) = inspect_obj(text, 60.0);
    // 7-8 is 2-3 after welding, which `l 2/1 3 4` names too: one edge; 3-4 is another.
    assert_eq!(s.user_edges, 2);
    let user: Vec<[u32; 2]> = f
        .edges
        .iter()
        .filter(|e| e.kinds & kind::USER != 0)
        .map(|e| e.ends)
        .collect();
    assert_eq!(user, [[1, 2], [2, 3]]);
    let codes: Vec<&str> = s.problems.iter().map(|p| p.code.as_str()).collect();
    assert_eq!(
        codes,
        [
            "FeatureEdgeIndex",
            "FeatureEdgeCollapsed",
            "FeatureEdgeNotOnSurface"
        ]
    );
    assert!(
        s.problems[0].message.contains("line 15"),
        "{}",
        s.problems[0].message
    );
    assert!(s.problems[1].message.contains("line 16"));
    assert!(s.problems[2].message.contains("line 17"));
    // The boundary of the strip is one loop; the user edge 2-3 (1-2 0-based) crosses the
    // strip between two boundary vertices, which become corners of degree 3.
    assert_eq!(s.boundary_loops, 1);
    assert!(f.corners.contains(&1) && f.corners.contains(&2));
    // The same lines through `read_mesh`, as the CLI and the page read files.
    let (_, read) = read_mesh(text.as_bytes(), "strip.obj", None).unwrap();
    assert_eq!(read.obj_lines, obj.lines);
    assert!(
        read.notes.iter().any(|n| n.contains("5 line elements")),
        "{:?}",
        read.notes
    );
    // Syntax: an `l` needs two vertices; index 0 is refused with its line.
    for (bad, what) in [
        ("l 1\n", "at least two"),
        ("l 1 0\n", "index 0 in line element"),
    ] {
        let e = parse_obj(&format!("v 0 0 0\nv 1 0 0\n{bad}")).unwrap_err();
        assert_eq!(e.line, 3);
        assert!(e.message.contains(what), "{e}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn detect_on_triangles_checks_its_input() {
    let cube = parse_obj(CUBE).unwrap().mesh;
    let tris: Vec<[u32; 3]> = cube
        .faces()
        .flat_map(|f| [[f[0], f[1], f[2]], [f[0], f[2], f[3]]])
        .collect();
    let f = detect(&cube.positions, &tris, &[], &FeatureOptions::default()).unwrap();
    assert_eq!(
        (f.edges.len(), f.corners.len(), f.polylines.len()),
        (12, 8, 12)
    );
    let err = |tris: &[[u32; 3]], user: &[UserEdge], angle: f64| {
        detect(&cube.positions, tris, user, &FeatureOptions { angle })
            .unwrap_err()
            .code()
    };
    assert_eq!(err(&tris, &[], 181.0), "InvalidFeatureAngle");
    assert_eq!(err(&tris, &[], f64::NAN), "InvalidFeatureAngle");
    assert_eq!(err(&tris, &[], -1.0), "InvalidFeatureAngle");
    assert_eq!(err(&[[0, 1, 8]], &[], 60.0), "FeatureTriangle");
    assert_eq!(err(&[[0, 1, 1]], &[], 60.0), "FeatureTriangle");
    let user = UserEdge::from_pairs(&[0, 6]);
    assert_eq!(err(&tris, &user, 60.0), "FeatureEdgeNotOnSurface");
    // A user edge on a face diagonal joins the features (0-2 is a diagonal of the bottom).
    let user = UserEdge::from_pairs(&[2, 0]);
    let f = detect(&cube.positions, &tris, &user, &FeatureOptions::default()).unwrap();
    assert_eq!(
        (f.edges.len(), f.corners.len(), f.polylines.len()),
        (13, 8, 13)
    );
}

/// Sharp edges by brute force: per edge of a consistently oriented triangle mesh, the angle
/// between the unit normals by `acos`, in degrees.
fn brute_force_angles(mesh: &PolygonMesh) -> Vec<([u32; 2], f64)> {
    let p = &mesh.positions;
    let mut by_edge: BTreeMap<[u32; 2], Vec<DVec3>> = BTreeMap::new();
    for f in mesh.faces() {
        let n = (p[f[1] as usize] - p[f[0] as usize])
            .cross(p[f[2] as usize] - p[f[0] as usize])
            .normalize();
        for k in 0..3 {
            let (a, b) = (f[k], f[(k + 1) % 3]);
            by_edge.entry([a.min(b), a.max(b)]).or_default().push(n);
        }
    }
    by_edge
        .into_iter()
        .filter(|(_, n)| n.len() == 2)
        .map(|(e, n)| (e, n[0].dot(n[1]).clamp(-1.0, 1.0).acos().to_degrees()))
        .collect()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn sharp_edges_agree_with_a_brute_force_classification_on_real_meshes() {
    for (name, text) in [
        ("fandisk", include_str!("data/fandisk.obj")),
        ("bunny", include_str!("data/bunny.obj")),
        ("spot", include_str!("data/spot.obj")),
    ] {
        let obj = parse_obj(text).unwrap();
        let angles = brute_force_angles(&obj.mesh);
        let mut previous = usize::MAX;
        for angle in [5.0, 20.0, 30.0, 45.0, 60.0, 89.0, 120.0] {
            let (f, s) = inspect_mesh(&obj.mesh, None, &[], angle);
            let ours: BTreeSet<[u32; 2]> = f
                .edges
                .iter()
                .filter(|e| e.kinds & kind::SHARP != 0)
                .map(|e| e.ends)
                .collect();
            for &(e, theta) in &angles {
                // Far from the threshold, acos is accurate enough to judge.
                if (theta - angle).abs() > 1e-4 {
                    assert_eq!(
                        ours.contains(&e),
                        theta >= angle,
                        "{name} {e:?} {theta}° at {angle}°"
                    );
                }
            }
            // Fewer edges as the angle grows.
            assert!(s.sharp_edges <= previous, "{name} at {angle}°");
            previous = s.sharp_edges;
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn fandisk_features_at_the_default_angle() {
    let (f, s) = inspect_obj(include_str!("data/fandisk.obj"), 60.0);
    // Measured once and checked by the brute-force test above: fandisk's creases.
    assert_eq!((s.sharp_edges, s.polylines, s.corners), (700, 34, 24));
    assert_eq!((s.boundary_edges, s.closed_polylines), (0, 0));
    // Its corners are where three creases meet or a crease fades out (degree 1).
    let mut degree: BTreeMap<u32, usize> = BTreeMap::new();
    for e in &f.edges {
        e.ends
            .iter()
            .for_each(|&v| *degree.entry(v).or_default() += 1);
    }
    assert!(f.corners.iter().all(|c| degree[c] == 1 || degree[c] >= 3));
}

fn graph(edges: &[[u32; 2]]) -> Features {
    let mut edges: Vec<features::FeatureEdge> = edges
        .iter()
        .map(|&[a, b]| features::FeatureEdge {
            ends: [a.min(b), a.max(b)],
            kinds: kind::USER,
        })
        .collect();
    edges.sort_unstable_by_key(|e| e.ends);
    edges.dedup_by_key(|e| e.ends);
    let (polylines, corners) = features::chain(&edges);
    let f = Features {
        edges,
        polylines,
        corners,
        boundary_loops: 0,
    };
    assert_consistent(&f);
    f
}

fn open(vertices: &[u32]) -> features::Polyline {
    features::Polyline {
        vertices: vertices.to_vec(),
        closed: false,
    }
}

/// Chaining on the graphs where it can go wrong: a figure eight (two loops through one corner
/// of degree four), a lollipop (a loop hanging off a path), two loops with no corner, a lone
/// edge; then random graphs of every shape against the invariants.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn chaining_handles_loops_at_corners_lone_loops_and_any_graph() {
    let eight = graph(&[[0, 1], [1, 2], [2, 0], [0, 3], [3, 4], [4, 0]]);
    assert_eq!(eight.corners, [0]);
    assert_eq!(eight.polylines, [open(&[0, 1, 2, 0]), open(&[0, 3, 4, 0])]);
    let lollipop = graph(&[[5, 6], [6, 7], [7, 8], [8, 9], [9, 7]]);
    assert_eq!(lollipop.corners, [5, 7]);
    assert_eq!(lollipop.polylines, [open(&[5, 6, 7]), open(&[7, 8, 9, 7])]);
    let loops = graph(&[[7, 3], [3, 9], [9, 7], [1, 4], [4, 2], [2, 1]]);
    assert!(loops.corners.is_empty());
    let closed = |v: &[u32]| features::Polyline {
        vertices: v.to_vec(),
        closed: true,
    };
    assert_eq!(loops.polylines, [closed(&[1, 2, 4]), closed(&[3, 7, 9])]);
    assert_eq!(graph(&[[4, 2]]).polylines, [open(&[2, 4])]);
    let mut rng = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = |n: u64| {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng % n) as u32
    };
    for round in 0..300 {
        let vertices = 3 + u64::from(next(12));
        let edges: Vec<[u32; 2]> = (0..1 + next(2 * vertices) as usize)
            .map(|_| [next(vertices), next(vertices)])
            .filter(|[a, b]| a != b)
            .collect();
        // The invariants are checked in `graph`; a loop starts at its smallest vertex,
        // towards the smaller of its two neighbours.
        for p in graph(&edges).polylines.iter().filter(|p| p.closed) {
            let v = &p.vertices;
            assert_eq!(v.iter().min(), Some(&v[0]), "round {round}: {v:?}");
            assert!(v[1] < v[v.len() - 1], "round {round}: {v:?}");
        }
    }
}
