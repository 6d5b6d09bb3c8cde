//! Remeshing with feature protection (`Params::features`, issue 14): on polyhedra made at test
//! time (a box, a prism with a 20° edge) every crease of the input comes out as a chain of
//! output edges lying on it, every corner as an output vertex, every output triangle in one
//! face, the topology is kept and the output lies on the input; away from the features the
//! radius-edge bound holds. Fandisk keeps its corners and gets much closer to the input than
//! without features. A smooth model with no sharp edge remeshes exactly as without features.
//! Every output goes through `verify_remeshed` (the protecting balls recomputed from G, the
//! restricted regular triangulation of the output's weighted vertices rebuilt from scratch),
//! and mutated protected outputs (a ball centre dropped, an edge flipped next to a ball, report
//! figures changed, the rebuild without weights) fail it.
//! Runs natively and in Chromium (fandisk natively only).

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::refine::{Params, Remeshed};
use delaunay_remesh::{remesh, verify_remeshed};

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// A convex polyhedron: its corners, triangulated faces (each face a grid of `n`×`n` cells, or
/// a triangular grid), and the planes of its faces (`normal · x = offset`, outward).
struct Polyhedron {
    mesh: PolygonMesh,
    planes: Vec<(DVec3, f64)>,
    corners: Vec<DVec3>,
}

/// Adds the vertex `p` (welded by exact position) and returns its id.
fn vertex(positions: &mut Vec<DVec3>, p: DVec3) -> u32 {
    match positions.iter().position(|&q| q == p) {
        Some(i) => i as u32,
        None => {
            positions.push(p);
            (positions.len() - 1) as u32
        }
    }
}

fn push_triangle(mesh: &mut PolygonMesh, t: [u32; 3]) {
    mesh.face_indices.extend(t);
    mesh.face_sizes.push(3);
}

/// Adds the quad `a b c d` (counter-clockwise from outside) as an `n`×`n` grid of triangles.
fn grid_quad(mesh: &mut PolygonMesh, [a, b, c, d]: [DVec3; 4], n: u32) {
    let at = |i: u32, j: u32| {
        let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
        a + (b - a) * u + (d - a) * v + (a - b + c - d) * (u * v)
    };
    for i in 0..n {
        for j in 0..n {
            let p = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                .map(|p| vertex(&mut mesh.positions, p));
            push_triangle(mesh, [p[0], p[1], p[2]]);
            push_triangle(mesh, [p[0], p[2], p[3]]);
        }
    }
}

/// Adds the triangle `a b c` (counter-clockwise from outside) as a triangular grid of `n²`.
fn grid_triangle(mesh: &mut PolygonMesh, [a, b, c]: [DVec3; 3], n: u32) {
    let at = |i: u32, j: u32| a + (b - a) * (i as f64 / n as f64) + (c - a) * (j as f64 / n as f64);
    for i in 0..n {
        for j in 0..n - i {
            let p = [at(i, j), at(i + 1, j), at(i, j + 1)].map(|p| vertex(&mut mesh.positions, p));
            push_triangle(mesh, p);
            if i + j + 1 < n {
                let q = [at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]
                    .map(|p| vertex(&mut mesh.positions, p));
                push_triangle(mesh, q);
            }
        }
    }
}

fn empty_mesh() -> PolygonMesh {
    PolygonMesh {
        positions: Vec::new(),
        face_indices: Vec::new(),
        face_sizes: Vec::new(),
    }
}

/// The box `[0, s]` with `n`×`n` cells per face.
fn boxed(s: DVec3, n: u32) -> Polyhedron {
    let mut mesh = empty_mesh();
    let p = |x: f64, y: f64, z: f64| DVec3::new(x * s.x, y * s.y, z * s.z);
    let faces = [
        [p(0., 0., 0.), p(0., 1., 0.), p(1., 1., 0.), p(1., 0., 0.)],
        [p(0., 0., 1.), p(1., 0., 1.), p(1., 1., 1.), p(0., 1., 1.)],
        [p(0., 0., 0.), p(1., 0., 0.), p(1., 0., 1.), p(0., 0., 1.)],
        [p(0., 1., 0.), p(0., 1., 1.), p(1., 1., 1.), p(1., 1., 0.)],
        [p(0., 0., 0.), p(0., 0., 1.), p(0., 1., 1.), p(0., 1., 0.)],
        [p(1., 0., 0.), p(1., 1., 0.), p(1., 1., 1.), p(1., 0., 1.)],
    ];
    for f in faces {
        grid_quad(&mut mesh, f, n);
    }
    let planes = vec![
        (DVec3::NEG_Z, 0.0),
        (DVec3::Z, s.z),
        (DVec3::NEG_Y, 0.0),
        (DVec3::Y, s.y),
        (DVec3::NEG_X, 0.0),
        (DVec3::X, s.x),
    ];
    let mut corners = Vec::new();
    for i in 0..8 {
        corners.push(p((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2 & 1) as f64));
    }
    Polyhedron {
        mesh,
        planes,
        corners,
    }
}

/// A prism of height `h` over the triangle with a corner of `angle` degrees at the origin
/// (sides 1 along x and along the direction at `angle`), `n` cells per side.
fn prism(angle: f64, h: f64, n: u32) -> Polyhedron {
    let a = angle.to_radians();
    let base = [DVec3::ZERO, DVec3::X, DVec3::new(a.cos(), a.sin(), 0.0)];
    let up = DVec3::new(0.0, 0.0, h);
    let mut mesh = empty_mesh();
    let mut planes = Vec::new();
    for k in 0..3 {
        let (p, q) = (base[k], base[(k + 1) % 3]);
        grid_quad(&mut mesh, [p, q, q + up, p + up], n);
        let normal = (q - p).cross(DVec3::Z).normalize();
        planes.push((normal, normal.dot(p)));
    }
    grid_triangle(&mut mesh, [base[0], base[2], base[1]], n);
    grid_triangle(&mut mesh, [base[0] + up, base[1] + up, base[2] + up], n);
    planes.push((DVec3::NEG_Z, 0.0));
    planes.push((DVec3::Z, h));
    let corners = base.iter().flat_map(|&b| [b, b + up]).collect();
    Polyhedron {
        mesh,
        planes,
        corners,
    }
}

fn with_features() -> Params {
    Params {
        features: true,
        ..Params::default()
    }
}

/// Remeshes and checks the result from scratch (`verify_remeshed`: with features, the
/// restricted regular triangulation of the output's weighted vertices, the protecting balls
/// recomputed from G).
fn run(mesh: &PolygonMesh, params: &Params) -> Remeshed {
    let out = remesh(mesh, params, &mut |_| true).expect("remeshes");
    verify_remeshed(mesh, params, &out).unwrap_or_else(|e| panic!("{e}\n{:#?}", out.report));
    out
}

/// The faces of `shape` a point lies on (within `eps`).
fn faces_at(shape: &Polyhedron, p: DVec3, eps: f64) -> Vec<usize> {
    (0..shape.planes.len())
        .filter(|&k| (shape.planes[k].0.dot(p) - shape.planes[k].1).abs() <= eps)
        .collect()
}

/// Checks the output of a protected run on `shape`: converged with the topology kept, every
/// vertex on the surface, every triangle in one face, every corner an output vertex, and
/// every edge of the polyhedron (a pair of faces meeting) a chain of output edges: the output
/// vertices on it, in order along it, are joined consecutively by output edges, from corner
/// to corner.
fn check_protected_polyhedron(shape: &Polyhedron, out: &Remeshed) {
    let r = &out.report;
    assert!(r.converged && r.topology.preserved, "{}", r.stop_reason);
    let eps = 1e-9;
    let p = &out.positions;
    for (i, &x) in p.iter().enumerate() {
        assert!(
            !faces_at(shape, x, eps).is_empty(),
            "vertex {i} {x} off the surface"
        );
    }
    let mut edges = std::collections::HashSet::new();
    for t in &out.triangles {
        let common: Vec<usize> = faces_at(shape, p[t[0] as usize], eps)
            .into_iter()
            .filter(|k| {
                t[1..]
                    .iter()
                    .all(|&v| faces_at(shape, p[v as usize], eps).contains(k))
            })
            .collect();
        assert!(!common.is_empty(), "triangle {t:?} spans two faces");
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.insert((a.min(b), a.max(b)));
        }
    }
    // The working frame snaps G's coordinates (`geom::frame`): positions come back within
    // its rounding, far below `eps`.
    for &c in &shape.corners {
        assert!(
            p.iter().any(|&x| (x - c).length() <= eps),
            "corner {c} is no output vertex"
        );
    }
    let n = shape.planes.len();
    let mut creases = 0;
    for i in 0..n {
        for j in i + 1..n {
            // The corners on both faces i and j are the ends of their common edge.
            let ends: Vec<DVec3> = shape
                .corners
                .iter()
                .copied()
                .filter(|&c| {
                    let f = faces_at(shape, c, eps);
                    f.contains(&i) && f.contains(&j)
                })
                .collect();
            if ends.len() != 2 {
                continue;
            }
            creases += 1;
            let dir = ends[1] - ends[0];
            let mut on: Vec<(f64, u32)> = (0..p.len() as u32)
                .filter(|&v| {
                    let f = faces_at(shape, p[v as usize], eps);
                    f.contains(&i) && f.contains(&j)
                })
                .map(|v| ((p[v as usize] - ends[0]).dot(dir) / dir.length_squared(), v))
                .collect();
            on.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert!(on.len() >= 2, "edge {i}-{j}: {} vertices on it", on.len());
            assert!(on[0].0.abs() < eps && (on[on.len() - 1].0 - 1.0).abs() < eps);
            for w in on.windows(2) {
                let (a, b) = (w[0].1, w[1].1);
                assert!(
                    edges.contains(&(a.min(b), a.max(b))),
                    "edge {i}-{j}: output vertices {a} and {b}, consecutive on it, not joined"
                );
            }
        }
    }
    // Euler: E = V + F − 2.
    let expected = shape.corners.len() + shape.planes.len() - 2;
    assert_eq!(creases, expected, "every edge of the polyhedron checked");
    let f = r.features.as_ref().expect("feature report");
    assert_eq!(f.figures.corners, shape.corners.len());
    assert!(f.protecting_balls > 0 && f.figures.feature_vertices == f.protecting_balls);
    assert_eq!(f.broken_fans, 0, "per-patch fans at the ball centres");
    assert!(f.max_radius_edge_away <= Params::default().radius_edge_bound() + 1e-9);
    assert!(f.figures.min_angle_away_deg.unwrap() > 25.0, "{f:?}");
    let h = r.quality.hausdorff_relative.expect("measured");
    assert!(h < 1e-9, "Hausdorff {h}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_box_keeps_its_edges_and_corners() {
    let shape = boxed(DVec3::new(1.0, 0.8, 0.6), 6);
    let out = run(&shape.mesh, &with_features());
    check_protected_polyhedron(&shape, &out);
    // Without features the creases are cut: the output leaves the box's surface.
    let plain = run(&shape.mesh, &Params::default());
    let h = plain.report.quality.hausdorff_relative.expect("measured");
    assert!(h > 1e-3, "without features: {h}");
    assert!(plain.report.features.is_none());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_prism_with_a_20_degree_edge_keeps_it() {
    let shape = prism(20.0, 0.7, 8);
    let out = run(&shape.mesh, &with_features());
    check_protected_polyhedron(&shape, &out);
    let f = out.report.features.as_ref().expect("feature report");
    // The 20° wedge: angles at the features are what the input gives.
    assert!(f.figures.min_angle_at_features_deg.unwrap() < 25.0, "{f:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_smooth_model_remeshes_as_without_features() {
    // No edge of the bumpy sphere reaches 60°: no balls, the unweighted run exactly.
    let obj = parse_obj(include_str!("data/coarse_bumpy_sphere.obj")).expect("parses");
    let plain = run(&obj.mesh, &Params::default());
    let featured = run(&obj.mesh, &with_features());
    assert_eq!(plain.positions, featured.positions);
    assert_eq!(plain.triangles, featured.triangles);
    let f = featured.report.features.as_ref().expect("feature report");
    assert_eq!((f.figures.feature_edges, f.protecting_balls), (0, 0));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_bad_feature_angle_is_refused() {
    let shape = boxed(DVec3::ONE, 2);
    for angle in [-1.0, 181.0, f64::NAN] {
        let params = Params {
            feature_angle: angle,
            ..with_features()
        };
        let e = remesh(&shape.mesh, &params, &mut |_| true).unwrap_err();
        assert_eq!(e.code(), "InvalidFeatureAngle");
    }
}

#[cfg(not(target_arch = "wasm32"))]
#[test]
fn fandisk_keeps_its_corners_and_gets_closer_to_the_input() {
    use delaunay_remesh::features::{detect, FeatureOptions};
    let obj = parse_obj(include_str!("data/fandisk.obj")).expect("parses");
    let mesh = &obj.mesh;
    let params = with_features();
    let out = run(mesh, &params);
    let r = &out.report;
    assert!(r.converged && r.topology.preserved, "{}", r.stop_reason);
    let plain = run(
        mesh,
        &Params {
            features: false,
            ..params.clone()
        },
    );
    let (h, h0) = (
        r.quality.hausdorff_relative.expect("measured"),
        plain.report.quality.hausdorff_relative.expect("measured"),
    );
    assert!(h < 0.5 * h0, "with features {h}, without {h0}");
    // The corners of fandisk's feature graph are output vertices.
    let mut triangles = Vec::new();
    let mut k = 0;
    for &s in &mesh.face_sizes {
        let f = &mesh.face_indices[k..k + s as usize];
        for i in 1..f.len() - 1 {
            triangles.push([f[0], f[i], f[i + 1]]);
        }
        k += s as usize;
    }
    let features = detect(&mesh.positions, &triangles, &[], &FeatureOptions::default()).unwrap();
    let (lo, hi) = mesh
        .positions
        .iter()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
    let tolerance = 1e-9 * (hi - lo).length();
    for &c in &features.corners {
        let x = mesh.positions[c as usize];
        let near = out
            .positions
            .iter()
            .map(|&p| (p - x).length())
            .fold(f64::INFINITY, f64::min);
        assert!(
            near <= tolerance,
            "corner {c} at {x}: nearest output vertex {near} away"
        );
    }
    let f = r.features.as_ref().expect("feature report");
    assert_eq!(f.figures.corners, features.corners.len());
    assert!(f.figures.min_angle_away_deg.unwrap() > 25.0, "{f:?}");
    // Fandisk's creases that fade out inside a patch have a whole disk there.
    assert_eq!(f.broken_fans, 0, "per-patch fans at the ball centres");
}

/// `out` with the report's counts, topology and shape figures remeasured after a mutation,
/// so that the check meant to catch it is not pre-empted by the report's own checks.
fn remeasured(mut out: Remeshed) -> Remeshed {
    use delaunay_remesh::quality::{quality, topology};
    let r = &mut out.report;
    r.output_vertices = out.positions.len();
    r.output_triangles = out.triangles.len();
    r.topology.output = topology(out.positions.len(), &out.triangles);
    r.topology.preserved = r.topology.output.same_surface_as(&r.topology.input);
    let q = quality(&out.positions, &out.triangles);
    let rq = &mut r.quality;
    (rq.triangles, rq.min_angle_deg, rq.max_angle_deg) =
        (q.triangles, q.min_angle_deg, q.max_angle_deg);
    (rq.max_radius_edge, rq.below30_fraction) = (q.max_radius_edge, q.below30_fraction);
    out
}

/// `out` without output vertex `v`, its umbrella replaced by a fan from one of its
/// neighbours (same orientation): still a closed oriented manifold.
fn without_vertex(out: &Remeshed, v: u32) -> Remeshed {
    let mut next = std::collections::HashMap::new();
    let mut kept = Vec::new();
    for &t in &out.triangles {
        match t.iter().position(|&x| x == v) {
            Some(k) => {
                next.insert(t[(k + 1) % 3], t[(k + 2) % 3]);
            }
            None => kept.push(t),
        }
    }
    let start = *next.keys().min().expect("an umbrella");
    let mut ring = vec![start];
    while next[ring.last().unwrap()] != start {
        ring.push(next[ring.last().unwrap()]);
    }
    assert_eq!(ring.len(), next.len(), "the umbrella is one cycle");
    for w in ring[1..].windows(2) {
        kept.push([ring[0], w[0], w[1]]);
    }
    let renumber = |x: u32| if x > v { x - 1 } else { x };
    let mut mutated = out.clone();
    mutated.positions.remove(v as usize);
    mutated.triangles = kept.into_iter().map(|t| t.map(renumber)).collect();
    remeasured(mutated)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn verify_rebuilds_the_protected_output_and_catches_mutations() {
    use delaunay_remesh::input::{validate, ValidateOptions};
    use delaunay_remesh::refine::remesh_surface;
    use delaunay_remesh::refine::verify::verify;
    use delaunay_remesh::surface::SurfaceOracle;
    let shape = boxed(DVec3::new(1.0, 0.8, 0.6), 4);
    let valid = validate(&shape.mesh, None, &ValidateOptions { weld: true }).expect("valid");
    let oracle = SurfaceOracle::new(valid.surface);
    let params = with_features();
    let out = remesh_surface(&oracle, &params, &mut |_| true).expect("remeshes");
    assert!(out.report.converged, "{}", out.report.stop_reason);
    verify(&oracle, &params, &out).unwrap_or_else(|e| panic!("{e}"));
    let fails = |mutated: &Remeshed, params: &Params, expected: &str| {
        let e = verify(&oracle, params, mutated).expect_err(expected);
        assert!(e.contains(expected), "expected {expected:?}, got: {e}");
    };
    // Unweighted, the rebuild is the Delaunay triangulation: not the protected output.
    let unweighted = Params {
        features: false,
        ..params.clone()
    };
    fails(&out, &unweighted, "computed from scratch");
    // A ball centre dropped: a box corner (a corner ball), its hole closed by a fan.
    let p = &out.positions;
    let corner = (0..p.len() as u32)
        .find(|&v| faces_at(&shape, p[v as usize], 1e-12).len() == 3)
        .expect("a corner vertex");
    fails(
        &without_vertex(&out, corner),
        &params,
        "is no output vertex",
    );
    // And a ball centre inside a crease (every output vertex on a crease is one).
    let on_crease = (0..p.len() as u32)
        .find(|&v| faces_at(&shape, p[v as usize], 1e-12).len() == 2)
        .expect("a crease vertex");
    fails(
        &without_vertex(&out, on_crease),
        &params,
        "is no output vertex",
    );
    // An edge flipped inside a face, next to a ball: two triangles (a, b, c), (b, a, d) with
    // `a` on a crease and b, c, d inside the same face become (a, d, c), (b, c, d).
    let inside = |v: u32| faces_at(&shape, p[v as usize], 1e-12).len() == 1;
    let edges: std::collections::HashSet<(u32, u32)> = out
        .triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
        .collect();
    let (i, j, flipped) = (0..out.triangles.len())
        .flat_map(|i| (0..3).map(move |k| (i, k)))
        .find_map(|(i, k)| {
            let t = out.triangles[i];
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let j = out
                .triangles
                .iter()
                .position(|u| (0..3).any(|m| u[m] == b && u[(m + 1) % 3] == a))?;
            let u = out.triangles[j];
            let d = u.into_iter().find(|&x| x != a && x != b)?;
            let ok = faces_at(&shape, p[a as usize], 1e-12).len() == 2
                && [b, c, d].into_iter().all(inside)
                && faces_at(&shape, p[b as usize], 1e-12) == faces_at(&shape, p[c as usize], 1e-12)
                && faces_at(&shape, p[b as usize], 1e-12) == faces_at(&shape, p[d as usize], 1e-12)
                && !edges.contains(&(c, d))
                && !edges.contains(&(d, c));
            ok.then_some((i, j, [[a, d, c], [b, c, d]]))
        })
        .expect("an edge to flip");
    let mut mutated = out.clone();
    (mutated.triangles[i], mutated.triangles[j]) = (flipped[0], flipped[1]);
    let mut mutated = remeasured(mutated);
    {
        use delaunay_remesh::features::{detect, FeatureFigures, FeatureOptions, Ground};
        let s = oracle.surface();
        let features =
            detect(&s.positions, &s.triangles, &[], &FeatureOptions::default()).expect("features");
        let ground = Ground {
            positions: &s.positions,
            triangles: &s.triangles,
            features: &features,
        };
        let f = mutated.report.features.as_mut().unwrap();
        f.figures = FeatureFigures::measure(
            &ground,
            f.figures.feature_angle,
            &mutated.positions,
            &mutated.triangles,
        );
    }
    fails(&mutated, &params, "computed from scratch");
    // Report figures changed.
    let mut mutated = out.clone();
    mutated
        .report
        .features
        .as_mut()
        .unwrap()
        .max_radius_edge_away *= 1.5;
    fails(&mutated, &params, "radius-edge ratio away from the balls");
    let mut mutated = out.clone();
    mutated.report.features.as_mut().unwrap().protecting_balls += 1;
    fails(&mutated, &params, "protecting balls");
}

/// A protected run stopped early (`maxVertices`) carries no guarantee: verify holds only its
/// report to the truth, as for any unconverged run, and does not ask that the output keep G's
/// features (a scan whose run ends unconverged with features on, the Stanford bunny at 60°,
/// was shown as an error by the page's `?verify` and `--verify` before). fandisk: native only,
/// as above.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn an_unconverged_protected_run_is_verified_for_its_report() {
    let mesh = parse_obj(include_str!("data/fandisk.obj"))
        .expect("parses")
        .mesh;
    let mut params = with_features();
    params.max_vertices = 2_000;
    let out = run(&mesh, &params);
    assert!(!out.report.converged, "{}", out.report.stop_reason);
    assert_eq!(out.report.stop_reason, "max vertices reached");
    // The report still has to be the output's own.
    let mut lying = out.clone();
    lying.report.features.as_mut().unwrap().figures.corners += 1;
    let e = verify_remeshed(&mesh, &params, &lying).unwrap_err();
    assert!(e.contains("feature figures"), "{e}");
}

/// The geometry test skips the exact poles of a sample `q` when a triangle is below 12λ of
/// `refine::geometry::pole_lower_bound`, so that bound must never exceed `h_q`. On a protected
/// run the umbrellas hold ball facets, whose dual records measure their ends from a ball's
/// centre; counting them overstated `h_q` (a converged protected Stanford bunny then failed
/// verify). Checked here against the exact poles at every weight-0 sample of a protected
/// fandisk, stopped early so that the balls are a large share of the sample.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_pole_lower_bound_stays_below_the_poles_next_to_protecting_balls() {
    use delaunay_remesh::input::{validate, ValidateOptions};
    use delaunay_remesh::refine::geometry::pole_lower_bound;
    use delaunay_remesh::refine::sizing::SizingField;
    use delaunay_remesh::refine::start_run;
    use delaunay_remesh::restricted::poles::{poles, PoleScratch};
    use delaunay_remesh::surface::SurfaceOracle;
    let mesh = parse_obj(include_str!("data/fandisk.obj"))
        .expect("parses")
        .mesh;
    let valid = validate(&mesh, None, &ValidateOptions { weld: true }).expect("valid");
    let oracle = SurfaceOracle::new(valid.surface);
    let mut params = with_features();
    params.max_vertices = 3_000;
    let sizing = std::sync::Arc::new(SizingField::from_surface(oracle.surface()));
    let mut r = start_run(&oracle, &params, &sizing, None, &mut |_| true).refiner;
    let (mut scratch, mut facets) = (PoleScratch::default(), Vec::new());
    let (mut checked, mut next_to_balls) = (0, 0);
    for q in 1..=r.dt.num_vertices() as u32 {
        if r.dt.is_hidden(q) || r.dt.weight(q) != 0.0 {
            continue;
        }
        r.umbrella(q, &mut facets);
        if facets.is_empty() {
            continue;
        }
        let lower = pole_lower_bound(&r, &facets);
        let h = poles(&r.dt, r.oracle, q, r.normal(q), &mut scratch).h();
        assert!(
            lower <= h * (1.0 + 1e-12),
            "sample {q}: lower bound {lower} above h_q = {h}"
        );
        checked += 1;
        next_to_balls += usize::from(
            facets
                .iter()
                .any(|f| f.vertices.iter().any(|&v| r.dt.weight(v) != 0.0)),
        );
    }
    assert!(
        checked > 1_000 && next_to_balls > 100,
        "{checked} samples, {next_to_balls} next to balls"
    );
}
