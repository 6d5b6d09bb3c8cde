//! Welding, dropping of unused vertices, and re-orientation: consistent per component, then
//! outward (positive volume), nested shells included.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{validate, PolygonMesh, ValidateOptions, Validated};
use delaunay_remesh::surface::Surface;
use std::collections::HashSet;

fn validated(mesh: &PolygonMesh, weld: bool) -> Validated {
    validate(mesh, None, &ValidateOptions { weld }).expect("valid")
}

/// Signed volume of each component (Σ a · (b × c) / 6).
fn volumes(s: &Surface) -> Vec<f64> {
    let mut v = vec![0.0; s.component_count];
    for t in 0..s.triangles.len() {
        let [a, b, c] = s.corners(t);
        v[s.triangle_component[t] as usize] += a.dot(b.cross(c)) / 6.0;
    }
    v
}

/// An axis-aligned cube of 6 outward quads around `center` with half-side `h`; with
/// `per_face_vertices`, every quad has its own 4 vertices (24 in all), as exporters write
/// meshes with per-face normals.
fn cube(center: DVec3, h: f64, per_face_vertices: bool) -> PolygonMesh {
    let corner = |i: u32| {
        let bit = |k: u32| if i >> k & 1 == 1 { h } else { -h };
        center + DVec3::new(bit(0), bit(1), bit(2))
    };
    let quads: [[u32; 4]; 6] = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    let mut mesh = PolygonMesh::default();
    if per_face_vertices {
        for q in quads {
            let base = mesh.positions.len() as u32;
            mesh.positions.extend(q.map(corner));
            mesh.face_indices
                .extend([base, base + 1, base + 2, base + 3]);
            mesh.face_sizes.push(4);
        }
    } else {
        mesh.positions = (0..8).map(corner).collect();
        mesh.face_indices = quads.iter().flatten().copied().collect();
        mesh.face_sizes = vec![4; 6];
    }
    mesh
}

/// `b` appended to `a`.
fn join(mut a: PolygonMesh, b: &PolygonMesh) -> PolygonMesh {
    let base = a.positions.len() as u32;
    a.positions.extend(&b.positions);
    a.face_indices
        .extend(b.face_indices.iter().map(|&i| i + base));
    a.face_sizes.extend(&b.face_sizes);
    a
}

/// Reverses the corner order of face `f`.
fn reverse_face(mesh: &mut PolygonMesh, f: usize) {
    let start: usize = mesh.face_sizes[..f].iter().map(|&s| s as usize).sum();
    let end = start + mesh.face_sizes[f] as usize;
    mesh.face_indices[start..end].reverse();
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_consistent_outward_cube_is_left_alone() {
    let v = validated(&cube(DVec3::ZERO, 1.0, false), true);
    v.surface.check().unwrap();
    assert_eq!(v.surface.triangles.len(), 12);
    assert_eq!((v.reoriented_faces, v.reoriented_components), (0, 0));
    assert!((volumes(&v.surface)[0] - 8.0).abs() < 1e-12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn per_face_vertices_are_welded_and_otherwise_read_as_open() {
    let split = cube(DVec3::ZERO, 1.0, true);
    let v = validated(&split, true);
    assert_eq!(v.welded_vertices, 16);
    assert_eq!(v.surface.positions.len(), 8);
    assert_eq!(v.surface.euler_characteristic(), 2);
    let err = validate(&split, None, &ValidateOptions { weld: false }).unwrap_err();
    assert_eq!(err.code(), "BoundaryEdges");
    assert!(
        err.to_string().contains("24 boundary edges in 6 loops"),
        "{err}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn unused_vertices_are_dropped_and_counted() {
    let mut mesh = cube(DVec3::ZERO, 1.0, false);
    mesh.positions.insert(0, DVec3::splat(9.0));
    mesh.face_indices.iter_mut().for_each(|i| *i += 1);
    let v = validated(&mesh, true);
    assert_eq!(v.unused_vertices, 1);
    assert_eq!(v.surface.positions.len(), 8);
    assert_eq!(v.input_vertex, (1..9).collect::<Vec<u32>>());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn flipped_faces_and_inside_out_shells_are_reoriented() {
    let mut one_flipped = cube(DVec3::ZERO, 1.0, false);
    reverse_face(&mut one_flipped, 3);
    let v = validated(&one_flipped, true);
    v.surface.check().unwrap();
    assert_eq!((v.reoriented_faces, v.reoriented_components), (1, 1));
    let mut inside_out = cube(DVec3::ZERO, 1.0, false);
    (0..6).for_each(|f| reverse_face(&mut inside_out, f));
    let v = validated(&inside_out, true);
    assert_eq!((v.reoriented_faces, v.reoriented_components), (6, 1));
    assert!(volumes(&v.surface)[0] > 0.0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn nested_shells_are_separate_components_each_outward() {
    // A cavity written the usual way: the inner shell's normals point into the cavity.
    let mut inner = cube(DVec3::splat(0.1), 0.5, false);
    (0..6).for_each(|f| reverse_face(&mut inner, f));
    let mesh = join(cube(DVec3::ZERO, 2.0, false), &inner);
    let v = validated(&mesh, true);
    v.surface.check().unwrap();
    assert_eq!(v.surface.component_count, 2);
    assert_eq!((v.reoriented_faces, v.reoriented_components), (6, 1));
    let vol = volumes(&v.surface);
    assert!(
        (vol[0] - 64.0).abs() < 1e-9 && (vol[1] - 1.0).abs() < 1e-9,
        "{vol:?}"
    );
}

fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// Oriented triangles as a set of rotations normalised to start at their smallest vertex.
fn oriented_set(s: &Surface) -> HashSet<[u32; 3]> {
    s.triangles
        .iter()
        .map(|&[a, b, c]| {
            let m = a.min(b).min(c);
            if m == a {
                [a, b, c]
            } else if m == b {
                [b, c, a]
            } else {
                [c, a, b]
            }
        })
        .collect()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn randomly_flipped_fixtures_recover_their_orientation_seed_11() {
    let fixtures = [
        include_str!("data/quad_torus.obj"),
        include_str!("data/two_spheres.obj"),
        include_str!("data/spot_quadrangulated.obj"),
    ];
    let mut seed = 11u64;
    for text in fixtures {
        let obj = parse_obj(text).unwrap();
        let original = validated(&obj.mesh, true);
        assert_eq!(
            original.reoriented_faces, 0,
            "the fixtures are outward already"
        );
        // Faces that welding collapses (two_spheres has some) are dropped, not reoriented.
        let kept: HashSet<u32> = original.surface.triangle_polygon.iter().copied().collect();
        let mut scrambled = obj.mesh.clone();
        let mut flipped = 0;
        for f in 0..scrambled.face_count() {
            if splitmix(&mut seed) % 3 == 0 {
                reverse_face(&mut scrambled, f);
                flipped += usize::from(kept.contains(&(f as u32)));
            }
        }
        let v = validated(&scrambled, true);
        assert_eq!(v.reoriented_faces, flipped);
        assert_eq!(oriented_set(&v.surface), oriented_set(&original.surface));
    }
}
