//! `F ∩ G` for Voronoi facets: the BVH answer against brute force on random facets, the
//! furthest point against the facet's definition, and hand-built facets: a thin tube cut in a
//! closed cycle, unbounded facets, an arc, and a bisector through vertices and edges of G.

mod surface_support;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::surface::{ClipScratch, FacetClip, SurfaceOracle};
use surface_support::*;

fn same(a: &FacetClip, b: &FacetClip) -> bool {
    (a.empty, a.pieces, a.cycles, a.furthest, a.furthest_on_cycle)
        == (b.empty, b.pieces, b.cycles, b.furthest, b.furthest_on_cycle)
}

/// Checks that `x` lies on F: equidistant from q and p, no closer to any other.
fn on_facet(q: DVec3, p: DVec3, others: &[DVec3], x: DVec3, tol: f64) -> bool {
    let dq = (x - q).length();
    (dq - (x - p).length()).abs() < tol && others.iter().all(|&r| dq <= (x - r).length() + tol)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn clip_facet_matches_brute_force_seed_31() {
    let mut rng = Rng(31);
    let mut scratch = ClipScratch::default();
    for (name, o) in test_surfaces() {
        let diag = o.surface().bbox.diagonal();
        let mut nonempty = 0;
        for i in 0..150 {
            let (q, _) = point_on(&o, &mut rng);
            let h = rng.range(0.01, 0.08) * diag;
            let (p, _) = point_on(&o, &mut rng);
            let p = if (p - q).length() < 3.0 * h {
                p
            } else {
                q + rng.direction() * h
            };
            let count = [0, 2, 5, 8][i % 4];
            let others: Vec<DVec3> = (0..count)
                .map(|_| q + rng.direction() * h * rng.range(0.7, 2.0))
                .collect();
            // F is a face of the cell of q against p and the others: its box bounds F.
            let mut all = others.clone();
            all.push(p);
            let facet_box = brute_cell_box(q, &all, o.bounds()).unwrap();
            let fast = o.clip_facet(q, p, &others, facet_box, &mut scratch);
            let brute = o.clip_facet_brute(q, p, &others, &mut scratch);
            assert!(
                same(&fast, &brute),
                "{name} facet {i}: {fast:?} vs {brute:?}"
            );
            let wide = o.clip_facet(q, p, &others, o.bounds(), &mut scratch);
            assert!(same(&fast, &wide), "{name} facet {i} with bounds()");
            assert_eq!(fast.empty, fast.pieces == 0);
            assert!(fast.cycles <= fast.pieces);
            assert_eq!(fast.furthest.is_some(), !fast.empty);
            assert_eq!(fast.furthest_on_cycle.is_some(), fast.cycles > 0);
            for (x, _) in fast.furthest.iter().chain(fast.furthest_on_cycle.iter()) {
                assert!(on_facet(q, p, &others, *x, 1e-9 * diag), "{name} {i}: {x}");
            }
            if let (Some((x, _)), Some((y, _))) = (fast.furthest, fast.furthest_on_cycle) {
                assert!((y - q).length() <= (x - q).length());
            }
            nonempty += !fast.empty as usize;
        }
        assert!(nonempty > 20, "{name}: only {nonempty} non-empty facets");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn facet_cutting_a_thin_tube_is_one_cycle() {
    let (p, t) = torus(DVec3::ZERO, 1.0, 0.04, 48, 8);
    let o = SurfaceOracle::new(surface(p, t));
    let (q, p) = (DVec3::new(1.04, -0.05, 0.0), DVec3::new(1.04, 0.05, 0.0));
    let mut scratch = ClipScratch::default();
    // Unbounded: the plane y = 0 cuts the torus in two circles.
    let f = o.clip_facet(q, p, &[], o.bounds(), &mut scratch);
    assert_eq!((f.pieces, f.cycles), (2, 2), "{f:?}");
    // Cut off at x = 0 by another vertex: one cycle around the tube near q.
    let others = [DVec3::new(-1.04, -0.05, 0.0)];
    let f = o.clip_facet(q, p, &others, o.bounds(), &mut scratch);
    assert_eq!((f.pieces, f.cycles), (1, 1), "{f:?}");
    let (x, _) = f.furthest_on_cycle.unwrap();
    assert!(x.x > 0.9 && x.x < 1.05 && x.y.abs() < 1e-12, "{x}");
    // The furthest crossing is on the inner side of the tube, about 0.08 + from q.
    assert!((x - q).length() > 0.07, "{x}");
    assert_eq!(f.furthest, f.furthest_on_cycle);
    // A facet bounded to a small window on the outer side: an arc, not a cycle.
    let others = [
        DVec3::new(1.04, -0.05, 0.06),
        DVec3::new(1.04, -0.05, -0.06),
        DVec3::new(1.1, -0.05, 0.0),
        DVec3::new(0.98, -0.05, 0.0),
    ];
    let f = o.clip_facet(q, p, &others, o.bounds(), &mut scratch);
    assert_eq!(
        (f.pieces, f.cycles, f.furthest_on_cycle),
        (1, 0, None),
        "{f:?}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bisector_through_vertices_and_edges_of_g() {
    let (p, t) = grid_cube(4);
    let o = SurfaceOracle::new(surface(p, t));
    let mut scratch = ClipScratch::default();
    // The plane x = 2 contains grid lines of four faces: still one closed cycle around the box.
    let (q, p) = (DVec3::new(1.5, 1.5, 0.0), DVec3::new(2.5, 1.5, 0.0));
    let f = o.clip_facet(q, p, &[], o.bounds(), &mut scratch);
    assert_eq!((f.pieces, f.cycles), (1, 1), "{f:?}");
    let g = o.clip_facet(p, q, &[], o.bounds(), &mut scratch);
    assert_eq!((g.pieces, g.cycles), (1, 1), "{g:?}");
    // A plane through a face of the box (x = 0): touches G in a whole face, one cycle.
    let f = o.clip_facet(
        DVec3::new(-0.5, 1.0, 1.0),
        DVec3::new(0.5, 1.0, 1.0),
        &[],
        o.bounds(),
        &mut scratch,
    );
    assert_eq!((f.pieces, f.cycles), (1, 1), "{f:?}");
    // A plane missing G.
    let f = o.clip_facet(
        DVec3::new(5.0, 0.0, 0.0),
        DVec3::new(6.0, 0.0, 0.0),
        &[],
        o.bounds(),
        &mut scratch,
    );
    assert!(f.empty && f.pieces == 0 && f.furthest.is_none());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn facet_lying_along_edges_of_g() {
    // q on an edge of the bottom face, p one unit along x: F is the square x = 2,
    // |y - 1| <= 0.5, |z| <= 0.5, which meets G along the grid line x = 2 of the bottom face.
    let (p, t) = grid_cube(4);
    let o = SurfaceOracle::new(surface(p, t));
    let mut scratch = ClipScratch::default();
    let q = DVec3::new(1.5, 1.0, 0.0);
    let p = q + DVec3::X;
    let others: Vec<DVec3> = [DVec3::Y, -DVec3::Y, DVec3::Z, -DVec3::Z]
        .iter()
        .map(|&d| q + d)
        .collect();
    let f = o.clip_facet(q, p, &others, o.bounds(), &mut scratch);
    let b = o.clip_facet_brute(q, p, &others, &mut scratch);
    assert!(same(&f, &b), "{f:?} vs {b:?}");
    assert_eq!((f.pieces, f.cycles), (1, 0), "{f:?}");
    let (x, _) = f.furthest.unwrap();
    assert!(((x - q).length() - 0.5f64.sqrt()).abs() < 1e-15, "{x}");
    assert_eq!((x.x, x.z), (2.0, 0.0));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn degenerate_and_non_finite_inputs_give_empty_answers() {
    let (p, t) = uv_sphere(DVec3::ZERO, 1.0, 8, 12);
    let o = SurfaceOracle::new(surface(p, t));
    let mut scratch = ClipScratch::default();
    let nan = DVec3::splat(f64::NAN);
    let mut hits = Vec::new();
    for (a, b) in [
        (nan, DVec3::ZERO),
        (DVec3::X, DVec3::X),
        (DVec3::ZERO, DVec3::INFINITY),
    ] {
        o.segment_hits(a, b, &mut hits);
        assert!(hits.is_empty(), "{a} -> {b}");
    }
    o.ray_hits(DVec3::ZERO, DVec3::ZERO, &mut hits);
    assert!(hits.is_empty());
    o.ray_hits(nan, DVec3::X, &mut hits);
    assert!(hits.is_empty());
    assert!(
        o.clip_cell(nan, &[DVec3::X], o.bounds(), &mut scratch)
            .empty
    );
    // A non-finite neighbour bounds nothing: the cell against it alone is all of G.
    let w = o.clip_cell(DVec3::Z, &[nan, DVec3::INFINITY], o.bounds(), &mut scratch);
    assert_eq!((w.euler(), w.triangles), (2, o.surface().triangles.len()));
    assert!(
        o.clip_facet(DVec3::Z, DVec3::Z, &[], o.bounds(), &mut scratch)
            .empty
    );
    assert!(
        o.clip_facet(nan, DVec3::Z, &[], o.bounds(), &mut scratch)
            .empty
    );
    let f = o.clip_facet(DVec3::Z, -DVec3::Z, &[nan], o.bounds(), &mut scratch);
    assert_eq!((f.pieces, f.cycles), (1, 1), "the equator");
}
