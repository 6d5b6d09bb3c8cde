//! Validation of the real test meshes: the closed ones become surfaces with the inventory's
//! topology, the open one is refused with the right error.

use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{validate, ValidateOptions, Validated};

fn validated(text: &str, weld: bool) -> Validated {
    let obj = parse_obj(text).expect("fixture parses");
    validate(&obj.mesh, Some(&obj.face_lines), &ValidateOptions { weld }).expect("valid")
}

/// Invariants of every validated surface: `Surface::check`, positive volume per component.
fn assert_sound(v: &Validated) {
    let s = &v.surface;
    s.check().expect("surface invariants");
    let mut volume = vec![0.0; s.component_count];
    for t in 0..s.triangles.len() {
        let [a, b, c] = s.corners(t);
        volume[s.triangle_component[t] as usize] += a.dot(b.cross(c)) / 6.0;
    }
    assert!(volume.iter().all(|&vol| vol > 0.0), "volumes {volume:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn closed_fixtures_validate_with_inventory_topology() {
    let cases: [(&str, &str, usize, usize, usize, i64); 6] = [
        ("bunny", include_str!("data/bunny.obj"), 1839, 3674, 1, 2),
        (
            "fandisk",
            include_str!("data/fandisk.obj"),
            6475,
            12946,
            1,
            2,
        ),
        (
            "quad_torus",
            include_str!("data/quad_torus.obj"),
            4608,
            9216,
            1,
            0,
        ),
        ("spot", include_str!("data/spot.obj"), 2930, 5856, 1, 2),
        (
            "spot_quad",
            include_str!("data/spot_quadrangulated.obj"),
            2930,
            5856,
            1,
            2,
        ),
        (
            "two_spheres",
            include_str!("data/two_spheres.obj"),
            8952,
            17896,
            2,
            4,
        ),
    ];
    for (name, text, vertices, triangles, components, euler) in cases {
        let v = validated(text, true);
        assert_sound(&v);
        let s = &v.surface;
        // Inventory figures are without welding; welding merges copies and drops the slivers
        // between them (all triangles in these files).
        let kept = vertices - v.welded_vertices - v.unused_vertices;
        assert_eq!(s.positions.len(), kept, "{name} vertices");
        assert_eq!(
            s.triangles.len(),
            triangles - v.collapsed_faces,
            "{name} triangles"
        );
        let expect_welds = if name == "two_spheres" {
            (16, 32)
        } else {
            (0, 0)
        };
        let welds = (v.welded_vertices, v.collapsed_faces);
        assert_eq!(
            welds, expect_welds,
            "{name} welded vertices, collapsed faces"
        );
        assert_eq!(s.component_count, components, "{name} components");
        assert_eq!(s.euler_characteristic(), euler, "{name} euler");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn suzanne_is_refused_for_its_non_manifold_edge() {
    let obj = parse_obj(include_str!("data/suzanne.obj")).unwrap();
    let err = validate(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions { weld: false },
    )
    .expect_err("suzanne is open and non-manifold");
    assert_eq!(err.code(), "NonManifoldEdge", "{err}");
}
