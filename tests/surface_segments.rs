//! Segment and ray queries on G: BVH answers against brute force, canonical answers under
//! reversal, crossing parity against an independent inside test, and hand-built degenerate
//! cases (through a vertex, through an edge, along an edge, grazing a ridge, ending on G,
//! lying in a triangle's plane).

mod surface_support;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::surface::{Feature, Hit, HitKind, SurfaceOracle};
use surface_support::*;

fn hits(o: &SurfaceOracle, a: DVec3, b: DVec3) -> Vec<Hit> {
    let mut out = Vec::new();
    o.segment_hits(a, b, &mut out);
    out
}

fn vertex_at(o: &SurfaceOracle, p: DVec3) -> u32 {
    o.surface()
        .positions
        .iter()
        .position(|&q| q == p)
        .expect("a vertex there") as u32
}

/// A random segment of refinement size near G: from near a point of G, 1-20% of the diagonal.
fn random_segment(o: &SurfaceOracle, rng: &mut Rng) -> (DVec3, DVec3) {
    let diag = o.surface().bbox.diagonal();
    let (p, _) = point_on(o, rng);
    let a = p + rng.direction() * rng.range(0.0, 0.05) * diag;
    let b = a + rng.direction() * rng.range(0.01, 0.2) * diag;
    (a, b)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn segment_hits_match_brute_force_seed_11() {
    let mut rng = Rng(11);
    for (name, o) in test_surfaces() {
        o.bvh().validate(o.surface()).expect("valid bvh");
        let mut brute = Vec::new();
        for i in 0..400 {
            let (a, b) = if i % 4 == 3 {
                // Exactly from a vertex of G outward.
                let v = rng.below(o.surface().positions.len());
                let p = o.surface().positions[v];
                (p, p + rng.direction() * 0.3)
            } else {
                random_segment(&o, &mut rng)
            };
            let fast = hits(&o, a, b);
            o.segment_hits_brute(a, b, &mut brute);
            assert_eq!(fast, brute, "{name} segment {i}: {a} -> {b}");
            assert!(
                fast.windows(2).all(|w| w[0].t <= w[1].t),
                "{name} {i} unsorted"
            );
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn reversed_segment_gets_mirrored_hits_seed_12() {
    let mut rng = Rng(12);
    for (name, o) in test_surfaces() {
        for i in 0..200 {
            let (a, b) = random_segment(&o, &mut rng);
            let fwd = hits(&o, a, b);
            let mut back = hits(&o, b, a);
            back.reverse();
            assert_eq!(fwd.len(), back.len(), "{name} {i}");
            for (f, r) in fwd.iter().zip(&back) {
                assert_eq!(
                    (f.point, f.feature, f.kind, f.triangle),
                    (r.point, r.feature, r.kind, r.triangle)
                );
                assert!(
                    (f.t - (1.0 - r.t)).abs() < 1e-15,
                    "{name} {i}: {} vs {}",
                    f.t,
                    r.t
                );
            }
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn crossing_parity_matches_winding_number_seed_13() {
    let mut rng = Rng(13);
    for (name, o) in test_surfaces() {
        let s = o.surface();
        let mut checked = 0;
        for i in 0..300 {
            let (a, b) = random_segment(&o, &mut rng);
            let (wa, wb) = (winding_number(s, a), winding_number(s, b));
            // Skip endpoints too close to G for the float winding number.
            if (wa - wa.round()).abs() > 0.2 || (wb - wb.round()).abs() > 0.2 {
                continue;
            }
            let h = hits(&o, a, b);
            if h.iter().any(|h| h.kind == HitKind::Touch) {
                continue;
            }
            let crossings = h.len() as i64;
            let sides_differ = wa.round() != wb.round();
            assert_eq!(
                crossings % 2 == 1,
                sides_differ,
                "{name} {i}: {a} -> {b}, {h:?}"
            );
            for x in &h {
                assert!((x.point - (a + x.t * (b - a))).length() < 1e-9 * s.bbox.diagonal());
            }
            checked += 1;
        }
        assert!(checked > 100, "{name}: only {checked} segments checked");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ray_hits_match_segment_to_bounds_seed_14() {
    let mut rng = Rng(14);
    for (name, o) in test_surfaces() {
        let s = o.surface();
        for i in 0..200 {
            let (origin, _) = point_on(&o, &mut rng);
            let origin = origin + rng.direction() * 0.05;
            let dir = rng.direction() * rng.range(0.1, 3.0);
            let mut ray = Vec::new();
            o.ray_hits(origin, dir, &mut ray);
            let Some((s0, s1)) = o.bounds().clip_line(origin, dir, 0.0, f64::INFINITY) else {
                assert!(ray.is_empty(), "{name} ray {i} misses the bounds");
                continue;
            };
            let start = if s0 == 0.0 { origin } else { origin + s0 * dir };
            let mut seg = Vec::new();
            o.segment_hits_brute(start, origin + s1 * dir, &mut seg);
            assert_eq!(ray.len(), seg.len(), "{name} ray {i}");
            for (r, g) in ray.iter().zip(&seg) {
                assert_eq!((r.feature, r.point), (g.feature, g.point));
                assert!((r.t - (s0 + g.t * (s1 - s0))).abs() < 1e-12 * s1.max(1.0));
            }
            // The ray leaves the bounds outside G: crossings parity = inside(origin).
            let w = winding_number(s, origin);
            if (w - w.round()).abs() < 0.2 && ray.iter().all(|h| h.kind == HitKind::Crossing) {
                assert_eq!(ray.len() % 2 == 1, w.round() == 1.0, "{name} ray {i}");
            }
        }
    }
}

fn cube() -> SurfaceOracle {
    let (p, t) = grid_cube(4);
    SurfaceOracle::new(surface(p, t))
}

fn single(o: &SurfaceOracle, a: DVec3, b: DVec3) -> Hit {
    let h = hits(o, a, b);
    assert_eq!(h.len(), 1, "{a} -> {b}: {h:?}");
    h[0]
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn segment_through_vertex_and_edge_of_flat_face() {
    let o = cube();
    let v = DVec3::new(1.0, 1.0, 0.0);
    let h = single(&o, DVec3::new(1.0, 1.0, -1.0), DVec3::new(1.0, 1.0, 1.0));
    assert_eq!(
        (h.feature, h.kind, h.t, h.point),
        (Feature::Vertex(vertex_at(&o, v)), HitKind::Crossing, 0.5, v)
    );
    // An oblique line through the same vertex.
    let h = single(&o, DVec3::new(0.5, 0.75, -0.5), DVec3::new(1.5, 1.25, 0.5));
    assert_eq!(
        (h.feature, h.kind),
        (Feature::Vertex(vertex_at(&o, v)), HitKind::Crossing)
    );
    // Through a grid edge and a diagonal edge of the bottom face.
    for p in [DVec3::new(1.5, 1.0, 0.0), DVec3::new(1.5, 1.5, 0.0)] {
        let h = single(
            &o,
            p - DVec3::new(0.25, 0.5, 1.0),
            p + DVec3::new(0.25, 0.5, 1.0),
        );
        assert!(matches!(h.feature, Feature::Edge(_)), "{h:?}");
        assert_eq!((h.kind, h.point), (HitKind::Crossing, p));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn segment_through_and_grazing_convex_ridges_and_corners() {
    let o = cube();
    let ridge = DVec3::new(0.0, 1.5, 0.0);
    let into = single(
        &o,
        ridge - DVec3::new(1.0, 0.0, 1.0),
        ridge + DVec3::new(1.0, 0.0, 1.0),
    );
    assert!(matches!(into.feature, Feature::Edge(_)));
    assert_eq!((into.kind, into.point), (HitKind::Crossing, ridge));
    let graze = single(
        &o,
        ridge + DVec3::new(-1.0, 0.0, 1.0),
        ridge + DVec3::new(1.0, 0.0, -1.0),
    );
    assert_eq!(
        (graze.feature, graze.kind, graze.point),
        (into.feature, HitKind::Touch, ridge)
    );
    // The corner at the origin: into the box, and grazing it.
    let corner = Feature::Vertex(vertex_at(&o, DVec3::ZERO));
    let h = single(&o, DVec3::splat(-1.0), DVec3::splat(1.0));
    assert_eq!((h.feature, h.kind), (corner, HitKind::Crossing));
    let h = single(&o, DVec3::new(-1.0, -1.0, 1.0), DVec3::new(1.0, 1.0, -1.0));
    assert_eq!((h.feature, h.kind), (corner, HitKind::Touch));
    // Grazing the corner along a face diagonal direction (line in no plane of G).
    let h = single(
        &o,
        DVec3::new(-1.0, 0.5, -0.25),
        DVec3::new(1.0, -0.5, 0.25),
    );
    assert_eq!((h.feature, h.kind), (corner, HitKind::Touch));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn segment_along_an_edge_or_in_a_face_plane_is_one_touch() {
    let o = cube();
    // Along the grid line y = 1 of the bottom face, entering over the ridge at x = 0.
    let (a, b) = (DVec3::new(-1.0, 1.0, 0.0), DVec3::new(2.5, 1.0, 0.0));
    let h = single(&o, a, b);
    assert_eq!(h.kind, HitKind::Touch);
    assert!(
        h.point.z == 0.0 && h.point.x >= 0.0 && h.point.x <= 2.5,
        "{h:?}"
    );
    assert!((h.t - 0.5 * (1.0 / 3.5 + 1.0)).abs() < 1e-12);
    // Inside the bottom face plane, not along edges.
    let h = single(&o, DVec3::new(0.2, 0.3, 0.0), DVec3::new(3.1, 2.7, 0.0));
    assert_eq!((h.kind, h.t), (HitKind::Touch, 0.5));
    // In the plane but outside G: no hit.
    assert!(hits(&o, DVec3::new(5.0, 0.3, 0.0), DVec3::new(6.0, 2.7, 0.0)).is_empty());
    // Along a whole ridge of the cube and beyond.
    let h = single(&o, DVec3::new(-1.0, 0.0, 0.0), DVec3::new(5.0, 0.0, 0.0));
    assert_eq!(
        (h.kind, h.point),
        (HitKind::Touch, DVec3::new(2.0, 0.0, 0.0))
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn segment_ending_exactly_on_g() {
    let o = cube();
    let p = DVec3::new(1.25, 1.75, 0.0);
    let h = single(&o, DVec3::new(1.25, 1.75, -1.0), p);
    assert_eq!((h.t, h.point, h.kind), (1.0, p, HitKind::Crossing));
    assert!(matches!(h.feature, Feature::Face(_)));
    let h = single(&o, p, DVec3::new(1.25, 1.75, 1.0));
    assert_eq!((h.t, h.point), (0.0, p));
    // Starting at a vertex of G, going inside: the site itself at t = 0, and the far wall.
    let v = DVec3::new(1.0, 2.0, 0.0);
    let h = hits(&o, v, DVec3::new(1.0, 2.0, 5.0));
    assert_eq!(h.len(), 2, "{h:?}");
    assert_eq!(
        (h[0].t, h[0].feature),
        (0.0, Feature::Vertex(vertex_at(&o, v)))
    );
    assert_eq!((h[1].t, h[1].point), (0.8, DVec3::new(1.0, 2.0, 4.0)));
    // Ending on an edge.
    let e = DVec3::new(1.5, 4.0, 2.0);
    let h = single(&o, DVec3::new(1.5, 3.0, 2.0), e);
    assert!(matches!(h.feature, Feature::Edge(_)));
    assert_eq!((h.t, h.point), (1.0, e));
    // From vertices of a curved surface outward along the normal: the vertex at t = 0.
    let (p, t) = uv_sphere(DVec3::ZERO, 1.0, 10, 14);
    let s = SurfaceOracle::new(surface(p, t));
    for v in 0..s.surface().positions.len() {
        let x = s.surface().positions[v];
        let h = hits(&s, x, x * 1.5);
        assert_eq!(h.len(), 1, "vertex {v}: {h:?}");
        assert_eq!(
            (h[0].t, h[0].feature, h[0].kind),
            (0.0, Feature::Vertex(v as u32), HitKind::Crossing)
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn lines_through_vertices_cross_or_touch_consistently_seed_15() {
    let mut rng = Rng(15);
    for (name, o) in test_surfaces() {
        check_lines_through_vertices(name, &o, &mut rng, 300);
    }
}

/// `segment_hits_among` with the one triangle of a simple crossing (what `restricted::duals`
/// asks for a cavity-boundary facet whose old dual crossed G once) gives the full answer, on
/// the segment and on parts of it (the new dual is a part of the old one).
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn hits_among_the_crossing_triangle_equal_full_answers_seed_15() {
    let mut rng = Rng(15);
    let mut simple = 0;
    let mut among = Vec::new();
    for (name, o) in test_surfaces() {
        for i in 0..400 {
            let (a, b) = random_segment(&o, &mut rng);
            let full = hits(&o, a, b);
            if full.len() != 1 || full[0].kind != HitKind::Crossing {
                continue;
            }
            simple += 1;
            let tri = full[0].triangle;
            o.segment_hits_among(a, b, &[tri], &mut among);
            assert_eq!(among, full, "{name} segment {i}");
            for _ in 0..4 {
                // A part of the segment, from either end: it keeps the crossing or loses it.
                let (s, u) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
                let (p, q) = (a + s.min(u) * (b - a), a + s.max(u) * (b - a));
                o.segment_hits_among(p, q, &[tri], &mut among);
                assert_eq!(among, hits(&o, p, q), "{name} segment {i} part {s} {u}");
            }
        }
    }
    assert!(simple > 100, "too few simple crossings: {simple}");
}
