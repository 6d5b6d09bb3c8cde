//! Hole filling (`input::holes`) on open meshes made here: spheres and a torus with faces
//! removed. The filled mesh validates (closed, manifold, oriented) with the genus of the
//! surface before the faces were removed; every hole error has its code; a closed input is
//! left exactly as it is.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::holes::{fill_holes, FillOptions};
use delaunay_remesh::input::{inspect, validate, PolygonMesh, ValidateOptions};
use delaunay_remesh::{remesh, verify_remeshed, Params};

/// A UV sphere of radius 1: `rings` latitude bands, `segments` longitudes, triangles.
fn sphere(segments: usize, rings: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = vec![DVec3::Z];
    for r in 1..rings {
        let theta = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..segments {
            let phi = std::f64::consts::TAU * s as f64 / segments as f64;
            p.push(DVec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ));
        }
    }
    p.push(-DVec3::Z);
    let south = (p.len() - 1) as u32;
    let at = |r: usize, s: usize| (1 + (r - 1) * segments + s % segments) as u32;
    let mut t = Vec::new();
    for s in 0..segments {
        t.push([0, at(1, s), at(1, s + 1)]);
        t.push([south, at(rings - 1, s + 1), at(rings - 1, s)]);
    }
    for r in 1..rings - 1 {
        for s in 0..segments {
            let (a, b, c, d) = (at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
            t.push([a, d, c]);
            t.push([a, c, b]);
        }
    }
    (p, t)
}

/// A torus (radii 1 and 0.4) of `m × n` quads split into triangles.
fn torus(m: usize, n: usize) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut p = Vec::new();
    for i in 0..m {
        for j in 0..n {
            let (u, v) = (
                std::f64::consts::TAU * i as f64 / m as f64,
                std::f64::consts::TAU * j as f64 / n as f64,
            );
            let r = 1.0 + 0.4 * v.cos();
            p.push(DVec3::new(r * u.cos(), r * u.sin(), 0.4 * v.sin()));
        }
    }
    let id = |i: usize, j: usize| ((i % m) * n + j % n) as u32;
    let mut t = Vec::new();
    for i in 0..m {
        for j in 0..n {
            t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (p, t)
}

/// The mesh without the triangles whose centroid is within `radius` of one of `centres`.
fn without_near(
    (positions, triangles): &(Vec<DVec3>, Vec<[u32; 3]>),
    centres: &[DVec3],
    radius: f64,
) -> PolygonMesh {
    let kept: Vec<[u32; 3]> = triangles
        .iter()
        .copied()
        .filter(|t| {
            let c = t.iter().map(|&v| positions[v as usize]).sum::<DVec3>() / 3.0;
            centres.iter().all(|&x| c.distance(x) > radius)
        })
        .collect();
    assert!(kept.len() < triangles.len());
    PolygonMesh::from_triangles(positions.clone(), &kept)
}

fn opts() -> FillOptions {
    FillOptions {
        weld: true,
        max_hole_edges: None,
    }
}

/// Fills `mesh`, validates the result and checks its genus and the report against the patch.
fn fill_and_check(
    mesh: &PolygonMesh,
    holes: usize,
    genus: i64,
) -> delaunay_remesh::input::holes::Filled {
    let before = inspect(mesh, None, &ValidateOptions::default());
    assert_eq!(before.holes, holes);
    assert!(before.fill_holes_would_close, "{:?}", before.problems);
    let filled = fill_holes(mesh, &opts())
        .unwrap()
        .expect("an open mesh is filled");
    assert_eq!(filled.holes.len(), holes);
    // The input's vertices and faces come first, unchanged.
    assert_eq!(
        filled.mesh.positions[..mesh.positions.len()],
        mesh.positions[..]
    );
    assert_eq!(
        filled.mesh.face_indices[..mesh.face_indices.len()],
        mesh.face_indices[..]
    );
    let added: usize = filled.holes.iter().map(|h| h.added_vertices).sum();
    assert_eq!(filled.mesh.positions.len(), mesh.positions.len() + added);
    let patch_triangles: usize = filled.holes.iter().map(|h| h.added_triangles).sum();
    assert_eq!(
        filled.mesh.face_count(),
        mesh.face_count() + patch_triangles
    );
    for h in &filled.holes {
        // A disc of b boundary edges and v inner vertices has b + 2v − 2 triangles.
        assert_eq!(
            h.added_triangles,
            h.boundary_edges + 2 * h.added_vertices - 2
        );
        assert!(h.area > 0.0 && h.max_dihedral_deg.is_finite());
    }
    // The patches close the mesh into a closed, manifold, oriented surface of the same genus.
    let v = validate(&filled.mesh, None, &ValidateOptions::default()).expect("closed");
    v.surface.check().expect("surface invariants");
    assert_eq!(v.surface.euler_characteristic(), 2 - 2 * genus);
    let after = inspect(&filled.mesh, None, &ValidateOptions::default());
    assert!(after.remeshable && after.closed && after.manifold && after.holes == 0);
    assert_eq!(after.genus, genus as f64);
    filled
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_sphere_with_two_holes_closes_into_a_sphere_and_the_patch_follows_it() {
    let s = sphere(32, 16);
    let centres = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 0.0)];
    let mesh = without_near(&s, &centres, 0.45);
    let filled = fill_and_check(&mesh, 2, 0);
    // The patches are refined to the mesh's density and faired: the new vertices lie near
    // the unit sphere, far nearer than a flat patch over the hole (sagitta ≈ 0.1).
    let new = &filled.mesh.positions[mesh.positions.len()..];
    assert!(new.len() > 10, "{} new vertices", new.len());
    let worst = new
        .iter()
        .map(|p| (p.length() - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(worst < 0.03, "farthest new vertex {worst} off the sphere");
    for h in &filled.holes {
        assert!(h.fairing_converged);
        // The patch covers about the removed cap, whose area is about 0.63 (radius ≈ 0.45).
        assert!(h.area > 0.4 && h.area < 0.8, "area {}", h.area);
        assert!(h.max_dihedral_deg < 30.0, "{h:?}");
    }
}

/// An inside-out open mesh (every face reversed, as scans with inward normals come):
/// validation reorients it after building the topology, and the holes must still be found
/// as simple loops and filled (the edge uses follow the flips).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn an_inside_out_sphere_with_two_holes_is_filled_too() {
    let (p, t) = sphere(32, 16);
    let inside_out: Vec<[u32; 3]> = t.iter().map(|&[a, b, c]| [a, c, b]).collect();
    let centres = [DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 0.0, 0.0)];
    let mesh = without_near(&(p, inside_out), &centres, 0.45);
    assert!(inspect(&mesh, None, &ValidateOptions::default()).reoriented_faces > 0);
    fill_and_check(&mesh, 2, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_torus_with_holes_keeps_its_genus() {
    let t = torus(40, 16);
    let centres = [DVec3::new(1.4, 0.0, 0.0), DVec3::new(-1.0, 0.0, 0.4)];
    let mesh = without_near(&t, &centres, 0.3);
    fill_and_check(&mesh, 2, 1);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_polar_hole_and_a_single_missing_triangle() {
    // The north cap of the UV sphere is a fan: its hole is a 12-gon with no inner vertex.
    let s = sphere(12, 8);
    let mesh = without_near(&s, &[DVec3::Z], 0.3);
    fill_and_check(&mesh, 1, 0);
    // One triangle missing: a 3-edge hole, patched by that triangle and nothing more.
    let mut one = PolygonMesh::from_triangles(s.0.clone(), &s.1[1..]);
    let filled = fill_and_check(&one, 1, 0);
    assert_eq!(filled.holes[0].added_triangles, 1);
    // Also through polygons and duplicated vertices (welded before the loops are found).
    one.positions.push(one.positions[0]);
    let last = one.positions.len() as u32 - 1;
    one.face_indices.iter_mut().take(3).for_each(|v| {
        if *v == 0 {
            *v = last
        }
    });
    fill_and_check(&one, 1, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_closed_input_is_left_exactly_as_it_is() {
    let (p, t) = sphere(16, 8);
    let mesh = PolygonMesh::from_triangles(p, &t);
    assert!(fill_holes(&mesh, &opts()).unwrap().is_none());
    let info = inspect(&mesh, None, &ValidateOptions::default());
    assert!(info.holes == 0 && !info.fill_holes_would_close);
    let params = Params {
        lambda: 0.2,
        max_vertices: 2000,
        ..Params::default()
    };
    let plain = remesh(&mesh, &params, &mut |_| true).unwrap();
    let with_fill = remesh(
        &mesh,
        &Params {
            fill_holes: true,
            ..params.clone()
        },
        &mut |_| true,
    )
    .unwrap();
    verify_remeshed(&mesh, &params, &plain).unwrap();
    assert_eq!(plain.positions, with_fill.positions);
    assert_eq!(plain.triangles, with_fill.triangles);
    assert!(with_fill.report.holes_filled.is_empty());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn remeshing_with_fill_holes_gives_a_closed_genus_0_output() {
    let mesh = without_near(&sphere(24, 12), &[DVec3::Z], 0.5);
    let params = Params {
        lambda: 0.1,
        max_vertices: 20_000,
        ..Params::default()
    };
    let refused = remesh(&mesh, &params, &mut |_| true).unwrap_err();
    assert_eq!(refused.code(), "BoundaryEdges");
    assert!(refused.to_string().contains("--fill-holes"), "{refused}");
    let filling = Params {
        fill_holes: true,
        ..params
    };
    let out = remesh(&mesh, &filling, &mut |_| true).unwrap();
    verify_remeshed(&mesh, &filling, &out).unwrap();
    let r = &out.report;
    assert_eq!(r.holes_filled.len(), 1);
    assert!(r.converged, "{}", r.stop_reason);
    let t = &r.topology.output;
    assert!(r.topology.preserved && t.closed && t.manifold && t.components == 1 && t.euler == 2);
}

/// The error `fill_holes` gives, and the same one through `remesh` with `fill_holes`.
fn fill_error(mesh: &PolygonMesh, max_hole_edges: Option<usize>) -> String {
    let opts = FillOptions {
        weld: true,
        max_hole_edges,
    };
    let err = fill_holes(mesh, &opts).unwrap_err();
    let params = Params {
        fill_holes: true,
        max_hole_edges,
        ..Params::default()
    };
    let through_api = remesh(mesh, &params, &mut |_| true).unwrap_err();
    assert_eq!(through_api.code(), err.code());
    assert_eq!(through_api.to_string(), err.to_string());
    format!("{} {err}", err.code())
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn every_hole_error_has_its_code_and_place() {
    let (p, t) = sphere(12, 8);
    // Two missing triangles that share only a vertex: the loop passes through it twice.
    let shared = t[1][1]; // vertex at(1, 0) of the first two fans
    let touching: Vec<usize> = (0..t.len()).filter(|&i| t[i].contains(&shared)).collect();
    let (a, b) = (touching[0], touching[3]);
    assert_eq!(t[a].iter().filter(|v| t[b].contains(v)).count(), 1);
    let kept: Vec<[u32; 3]> = (0..t.len())
        .filter(|&i| i != a && i != b)
        .map(|i| t[i])
        .collect();
    let pinched = PolygonMesh::from_triangles(p.clone(), &kept);
    assert!(!inspect(&pinched, None, &ValidateOptions::default()).fill_holes_would_close);
    let e = fill_error(&pinched, None);
    assert!(
        e.starts_with("HoleNotSimple") && e.contains(&format!("vertex {}", shared + 1)),
        "{e}"
    );

    // Over the caller's limit, and over the absolute limit of 1000 edges.
    let capped = without_near(&(p.clone(), t.clone()), &[DVec3::Z], 0.3);
    let e = fill_error(&capped, Some(5));
    assert!(
        e.starts_with("HoleTooLarge")
            && e.contains("12 boundary edges")
            && e.contains("more than 5"),
        "{e}"
    );
    let wide = without_near(&sphere(1001, 3), &[DVec3::Z], 0.7);
    let info = inspect(&wide, None, &ValidateOptions::default());
    assert!(info.holes == 1 && !info.fill_holes_would_close);
    let e = fill_error(&wide, None);
    assert!(
        e.starts_with("HoleTooLarge") && e.contains("1001 boundary edges"),
        "{e}"
    );

    // Three collinear boundary corners: the only patch has zero area.
    let q = |x, y, z| DVec3::new(x, y, z);
    let flat_fan = PolygonMesh::from_triangles(
        vec![q(0., 0., 0.), q(1., 0., 0.), q(2., 0., 0.), q(1., 1., 0.)],
        &[[0, 1, 3], [1, 2, 3], [2, 0, 3]],
    );
    let e = fill_error(&flat_fan, None);
    assert!(
        e.starts_with("HoleNoPatch") && e.contains("3 boundary edges"),
        "{e}"
    );

    // A flat square, and a single triangle: closing them encloses nothing.
    let square = PolygonMesh::from_triangles(
        vec![q(0., 0., 0.), q(1., 0., 0.), q(1., 1., 0.), q(0., 1., 0.)],
        &[[0, 1, 2], [0, 2, 3]],
    );
    assert!(fill_error(&square, None).starts_with("HoleEnclosesNothing"));
    let single = PolygonMesh::from_triangles(
        vec![q(0., 0., 0.), q(1., 0., 0.), q(0., 1., 0.)],
        &[[0, 1, 2]],
    );
    let e = fill_error(&single, None);
    assert!(
        e.starts_with("HoleEnclosesNothing") && e.contains("(0.333333, 0.333333, 0.000000)"),
        "{e}"
    );

    // Other problems are reported as validation would.
    let mut extra = capped.clone();
    let first: Vec<u32> = capped.face_indices[..3].to_vec();
    extra.face_indices.extend_from_slice(&first); // a face repeated: its edges have 3 faces
    extra.face_sizes.push(3);
    assert!(fill_error(&extra, None).starts_with("NonManifoldEdge"));

    // And a bad limit is a parameter error.
    let params = Params {
        fill_holes: true,
        max_hole_edges: Some(2),
        ..Params::default()
    };
    let e = remesh(&capped, &params, &mut |_| true).unwrap_err();
    assert_eq!(e.code(), "InvalidMaxHoleEdges");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_hole_among_long_thin_triangles_is_faired_without_folding_and_reproducibly() {
    // The polar cap of a UV sphere of 200 longitudes and 8 bands: a 200-edge hole at 22.5°
    // from the pole, ringed by triangles 30 times longer than wide.
    let mesh = without_near(&sphere(200, 8), &[DVec3::Z], 0.35);
    let filled = fill_and_check(&mesh, 1, 0);
    let h = &filled.holes[0];
    assert_eq!(h.boundary_edges, 200);
    assert!(h.fairing_converged);
    // (Uniform umbrella weights fold it: 160°. The boundary is planar, so every triangulation
    // ties and the last bits of the sphere's sines pick one: 36° natively, 52° in wasm.)
    assert!(h.max_dihedral_deg < 60.0, "{h:?}");
    // The faired patch has about the area of the spherical cap it replaces (a flat disc: 0.45).
    let cap = std::f64::consts::TAU * (1.0 - (std::f64::consts::PI / 8.0).cos());
    assert!(
        (h.area - cap).abs() < 0.02 * cap,
        "area {} against the cap's {cap}",
        h.area
    );
    // Nothing depends on hash order: a second fill gives the same mesh, bit for bit.
    let again = fill_holes(&mesh, &opts()).unwrap().unwrap();
    assert_eq!(again.mesh, filled.mesh);
}
