//! The queries on the real meshes of `tests/data` (read with the OBJ reader and validated):
//! BVH validity, and every query against its brute-force version on random segments, rays,
//! cells (sites on G, at vertices of G, neighbours on G) and facets.

mod surface_support;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{validate, ValidateOptions};
use delaunay_remesh::surface::{ClipScratch, Feature, SurfaceOracle};
use surface_support::*;

fn load(text: &str) -> SurfaceOracle {
    let obj = parse_obj(text).expect("fixture parses");
    let v = validate(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions::default(),
    )
    .expect("fixture is a closed manifold");
    SurfaceOracle::new(v.surface)
}

fn fixtures() -> Vec<(&'static str, SurfaceOracle)> {
    vec![
        ("bunny", load(include_str!("data/bunny.obj"))),
        ("fandisk", load(include_str!("data/fandisk.obj"))),
        ("quad_torus", load(include_str!("data/quad_torus.obj"))),
        (
            "spot_quadrangulated",
            load(include_str!("data/spot_quadrangulated.obj")),
        ),
        ("two_spheres", load(include_str!("data/two_spheres.obj"))),
    ]
}

/// Up to `count` vertices of G within `radius` of `x` (a linear scan; tests only).
fn vertices_near(o: &SurfaceOracle, x: DVec3, radius: f64, count: usize) -> Vec<DVec3> {
    o.surface()
        .positions
        .iter()
        .copied()
        .filter(|p| (*p - x).length() < radius && *p != x)
        .take(count)
        .collect()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn real_meshes_all_queries_match_brute_force_seed_51() {
    let mut rng = Rng(51);
    let mut scratch = ClipScratch::default();
    for (name, o) in fixtures() {
        o.bvh()
            .validate(o.surface())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let s = o.surface();
        let diag = s.bbox.diagonal();
        let (mut fast, mut brute) = (Vec::new(), Vec::new());
        for i in 0..60 {
            let (p, _) = point_on(&o, &mut rng);
            let a = p + rng.direction() * rng.range(0.0, 0.03) * diag;
            let b = a + rng.direction() * rng.range(0.01, 0.3) * diag;
            o.segment_hits(a, b, &mut fast);
            o.segment_hits_brute(a, b, &mut brute);
            assert_eq!(fast, brute, "{name} segment {i}");
            // From a vertex of G: the vertex itself is the hit at t = 0.
            let v = rng.below(s.positions.len());
            let x = s.positions[v];
            o.segment_hits(x, b, &mut fast);
            o.segment_hits_brute(x, b, &mut brute);
            assert_eq!(fast, brute, "{name} segment {i} from vertex {v}");
            assert_eq!(
                (fast[0].t, fast[0].feature),
                (0.0, Feature::Vertex(v as u32))
            );
        }
        check_lines_through_vertices(name, &o, &mut rng, 60);
        for i in 0..12 {
            // Sites alternately inside a triangle and at a vertex of G; neighbours on G.
            let site = if i % 2 == 0 {
                point_on(&o, &mut rng).0
            } else {
                s.positions[rng.below(s.positions.len())]
            };
            let h = rng.range(0.02, 0.06) * diag;
            let mut neighbors = vertices_near(&o, site, 2.0 * h, 8);
            while neighbors.len() < 15 {
                neighbors.push(site + rng.direction() * h);
            }
            let cell_box = brute_cell_box(site, &neighbors, o.bounds()).unwrap();
            let w = o.clip_cell(site, &neighbors, cell_box, &mut scratch);
            let wb = o.clip_cell_brute(site, &neighbors, &mut scratch);
            assert_eq!(
                (w.furthest, w.vertices, w.edges, w.triangles, w.components),
                (
                    wb.furthest,
                    wb.vertices,
                    wb.edges,
                    wb.triangles,
                    wb.components
                ),
                "{name} cell {i}"
            );
            assert!(!w.empty, "{name} cell {i}: the site is on G");
            let twice_genus =
                2 * w.components as i64 - w.boundary_cycles.unwrap() as i64 - w.euler();
            assert!(
                twice_genus >= 0 && twice_genus % 2 == 0,
                "{name} cell {i}: {w:?}"
            );
            let (p, others) = neighbors.split_first().unwrap();
            let f = o.clip_facet(site, *p, others, cell_box, &mut scratch);
            let fb = o.clip_facet_brute(site, *p, others, &mut scratch);
            assert_eq!(
                (f.pieces, f.cycles, f.furthest, f.furthest_on_cycle),
                (fb.pieces, fb.cycles, fb.furthest, fb.furthest_on_cycle),
                "{name} facet {i}"
            );
        }
    }
}
