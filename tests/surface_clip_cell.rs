//! `G ∩ V` for convex Voronoi cells: the BVH answer against brute force on random cells, the
//! furthest point and `#v` against independent loops, and hand-built cells: a whole small
//! component (Euler 2), a band of a thin tube (annulus, Euler 0), unbounded cells, and vertices
//! exactly on a bisector.

mod surface_support;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::surface::{CellClip, ClipScratch, SurfaceOracle};
use surface_support::*;

fn same(a: &CellClip, b: &CellClip) -> bool {
    (
        a.empty,
        a.furthest,
        a.vertices,
        a.edges,
        a.triangles,
        a.components,
    ) == (
        b.empty,
        b.furthest,
        b.vertices,
        b.edges,
        b.triangles,
        b.components,
    )
}

fn inside(site: DVec3, neighbors: &[DVec3], x: DVec3, slack: f64) -> bool {
    neighbors
        .iter()
        .all(|&n| (x - site).length_squared() <= (x - n).length_squared() + slack)
}

/// A refinement-like cell: a site on G, ~15 neighbours at 1-5% of the diagonal (half of them
/// on G, half around it).
fn random_cell(o: &SurfaceOracle, rng: &mut Rng) -> (DVec3, Vec<DVec3>) {
    let diag = o.surface().bbox.diagonal();
    let (site, _) = point_on(o, rng);
    let h = rng.range(0.01, 0.05) * diag;
    let near: Vec<DVec3> = o
        .surface()
        .positions
        .iter()
        .copied()
        .filter(|p| (*p - site).length() < 2.0 * h && *p != site)
        .collect();
    let mut neighbors = Vec::new();
    for i in 0..15 {
        if i % 2 == 0 && !near.is_empty() {
            neighbors.push(near[rng.below(near.len())]);
        } else {
            neighbors.push(site + rng.direction() * h * rng.range(0.5, 1.5));
        }
    }
    (site, neighbors)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn clip_cell_matches_brute_force_seed_21() {
    let mut rng = Rng(21);
    let mut scratch = ClipScratch::default();
    for (name, o) in test_surfaces() {
        let s = o.surface();
        let diag = s.bbox.diagonal();
        for i in 0..60 {
            let (site, neighbors) = random_cell(&o, &mut rng);
            let cell_box = brute_cell_box(site, &neighbors, o.bounds()).expect("site in its cell");
            let fast = o.clip_cell(site, &neighbors, cell_box, &mut scratch);
            let brute = o.clip_cell_brute(site, &neighbors, &mut scratch);
            assert!(
                same(&fast, &brute),
                "{name} cell {i}: {fast:?} vs {brute:?}"
            );
            let unbounded_box = o.clip_cell(site, &neighbors, o.bounds(), &mut scratch);
            assert!(same(&fast, &unbounded_box), "{name} cell {i} with bounds()");
            // Independent checks: the site is on G, so W is not empty; #v by a direct loop;
            // the furthest point is in V, on G, and at least as far as every vertex in V.
            assert!(!fast.empty && fast.components >= 1, "{name} {i}");
            let inner: Vec<DVec3> = s
                .positions
                .iter()
                .copied()
                .filter(|&p| inside(site, &neighbors, p, 0.0))
                .collect();
            assert_eq!(fast.vertices, inner.len(), "{name} {i}");
            let (x, t) = fast.furthest.unwrap();
            assert!(
                inside(site, &neighbors, x, 1e-9 * diag * diag),
                "{name} {i}"
            );
            let [a, b, c] = s.corners(t as usize);
            let n = (b - a).cross(c - a).normalize();
            assert!(
                (x - a).dot(n).abs() < 1e-9 * diag,
                "{name} {i}: furthest off its triangle"
            );
            assert!((fast.furthest_dist - (x - site).length()).abs() < 1e-12 * diag);
            for p in inner {
                assert!((p - site).length() <= fast.furthest_dist + 1e-12 * diag);
            }
            assert!(fast.triangles >= fast.components && fast.edges + 1 >= fast.vertices);
            // Euler characteristic of a compact orientable surface: χ = 2c - 2g - b, g >= 0.
            let twice_genus =
                2 * fast.components as i64 - fast.boundary_cycles.unwrap() as i64 - fast.euler();
            assert!(
                twice_genus >= 0 && twice_genus % 2 == 0,
                "{name} {i}: {fast:?}"
            );
            if fast.euler() == 1 && fast.components == 1 {
                assert_eq!(
                    fast.boundary_cycles.unwrap(),
                    1,
                    "{name} {i}: a disk has one boundary"
                );
            }
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cell_containing_a_whole_component_has_euler_two() {
    let (p, t) = concat(vec![
        uv_sphere(DVec3::ZERO, 1.0, 12, 16),
        uv_sphere(DVec3::new(2.5, 0.0, 0.0), 0.5, 8, 12),
    ]);
    let o = SurfaceOracle::new(surface(p, t));
    let small_vertices = o
        .surface()
        .vertex_component
        .iter()
        .filter(|&&c| c == 1)
        .count();
    let site = DVec3::new(2.5, 0.0, 0.5); // north pole of the small sphere
    let neighbors: Vec<DVec3> = [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ]
    .iter()
    .map(|&d| DVec3::new(2.5, 0.0, 0.0) + 2.0 * d + (site - DVec3::new(2.5, 0.0, 0.0)))
    .collect();
    let mut scratch = ClipScratch::default();
    let cell_box = brute_cell_box(site, &neighbors, o.bounds()).unwrap();
    let w = o.clip_cell(site, &neighbors, cell_box, &mut scratch);
    assert_eq!(
        (w.euler(), w.components, w.vertices),
        (2, 1, small_vertices),
        "{w:?}"
    );
    // The furthest point is the south pole of the small sphere.
    let (x, _) = w.furthest.unwrap();
    assert_eq!(x, DVec3::new(2.5, 0.0, -0.5));
    assert!((w.furthest_dist - 1.0).abs() < 1e-15);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cell_cut_by_a_thin_tube_is_an_annulus() {
    let (p, t) = torus(DVec3::ZERO, 1.0, 0.04, 48, 8);
    let o = SurfaceOracle::new(surface(p, t));
    let site = DVec3::new(1.04, 0.0, 0.0);
    // A slab |y| <= 0.1 around the tube at x = 1, cut off from the far side of the torus.
    let neighbors = vec![
        DVec3::new(1.04, 0.2, 0.0),
        DVec3::new(1.04, -0.2, 0.0),
        DVec3::new(-1.04, 0.0, 0.0),
    ];
    let mut scratch = ClipScratch::default();
    let w = o.clip_cell(site, &neighbors, o.bounds(), &mut scratch);
    assert_eq!(
        (w.euler(), w.components, w.boundary_cycles.unwrap()),
        (0, 1, 2),
        "{w:?}"
    );
    let brute = o.clip_cell_brute(site, &neighbors, &mut scratch);
    assert!(same(&w, &brute));
    // Tightened to one side of the tube the band becomes a disk.
    let mut one_side = neighbors.clone();
    one_side.push(DVec3::new(0.96, 0.0, 0.0));
    let w = o.clip_cell(site, &one_side, o.bounds(), &mut scratch);
    assert_eq!(
        (w.euler(), w.components, w.boundary_cycles.unwrap()),
        (1, 1, 1),
        "{w:?}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn unbounded_cells_with_few_neighbours() {
    let (p, t) = uv_sphere(DVec3::ZERO, 1.0, 16, 24);
    let o = SurfaceOracle::new(surface(p, t));
    let (north, south) = (DVec3::Z, -DVec3::Z);
    let mut scratch = ClipScratch::default();
    // One neighbour: the closed northern hemisphere, a disk.
    let w = o.clip_cell(north, &[south], o.bounds(), &mut scratch);
    assert_eq!((w.euler(), w.components, w.empty), (1, 1, false), "{w:?}");
    assert_eq!(w.boundary_cycles.unwrap(), 1);
    let ring = o.surface().positions.iter().filter(|p| p.z >= 0.0).count();
    assert_eq!(w.vertices, ring);
    assert!((w.furthest_dist - 2f64.sqrt()).abs() < 1e-12);
    // No neighbour: all of G (a sphere).
    let w = o.clip_cell(north, &[], o.bounds(), &mut scratch);
    assert_eq!(
        (w.euler(), w.triangles, w.boundary_cycles.unwrap()),
        (2, o.surface().triangles.len(), 0)
    );
    assert_eq!(w.furthest.unwrap().0, south);
    // A cell that misses G.
    let w = o.clip_cell(
        DVec3::new(3.0, 0.0, 0.0),
        &[DVec3::new(2.0, 0.0, 0.0)],
        o.bounds(),
        &mut scratch,
    );
    assert!(w.empty && w.furthest.is_none() && w.euler() == 0 && w.components == 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn vertices_on_a_bisector_belong_to_both_cells() {
    let (p, t) = grid_cube(4);
    let o = SurfaceOracle::new(surface(p, t));
    let (q, r) = (DVec3::new(1.5, 1.5, 0.0), DVec3::new(2.5, 1.5, 0.0));
    let mut scratch = ClipScratch::default();
    let wq = o.clip_cell(q, &[r], o.bounds(), &mut scratch);
    let wr = o.clip_cell(r, &[q], o.bounds(), &mut scratch);
    let s = o.surface();
    let on_plane = s.positions.iter().filter(|p| p.x == 2.0).count();
    let on_edges = s
        .edges
        .iter()
        .filter(|[a, b]| s.positions[*a as usize].x == 2.0 && s.positions[*b as usize].x == 2.0)
        .count();
    assert_eq!(wq.vertices + wr.vertices, s.positions.len() + on_plane);
    assert!(wq.edges + wr.edges >= s.edges.len() + on_edges);
    // Each half of a box surface is a disk.
    assert_eq!(
        (wq.euler(), wr.euler(), wq.components, wr.components),
        (1, 1, 1, 1)
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn sites_on_faces_edges_and_vertices_with_bisectors_through_g() {
    // Sites at exact points of the box surface (in a face, on a ridge, at a corner, at a grid
    // vertex); neighbours one unit away along the axes put the bisectors exactly through
    // vertices and edges of G.
    let (p, t) = grid_cube(4);
    let o = SurfaceOracle::new(surface(p, t));
    let mut scratch = ClipScratch::default();
    let axes = [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ];
    for site in [
        DVec3::new(1.5, 1.0, 0.0),
        DVec3::new(1.5, 1.5, 0.0),
        DVec3::new(0.0, 1.5, 0.0),
        DVec3::new(0.0, 2.0, 0.0),
        DVec3::ZERO,
        DVec3::new(2.0, 2.0, 4.0),
        DVec3::new(4.0, 0.5, 3.5),
    ] {
        let neighbors: Vec<DVec3> = axes.iter().map(|&d| site + d).collect();
        let cell_box = brute_cell_box(site, &neighbors, o.bounds()).unwrap();
        let w = o.clip_cell(site, &neighbors, cell_box, &mut scratch);
        let brute = o.clip_cell_brute(site, &neighbors, &mut scratch);
        assert!(same(&w, &brute), "{site}: {w:?} vs {brute:?}");
        assert_eq!((w.euler(), w.components), (1, 1), "{site}: {w:?}");
        // Voronoi edges through edges of G here: the boundary count is only an upper bound.
        assert!(w.boundary_cycles.unwrap() >= 1, "{site}: {w:?}");
        // The counts include exactly the vertices of G in the closed cell.
        let inner = o
            .surface()
            .positions
            .iter()
            .filter(|p| (**p - site).abs().max_element() <= 0.5)
            .count();
        assert_eq!(w.vertices, inner, "{site}");
        // Each neighbour's cell (against the site) shares the vertices on the bisector.
        for &n in &neighbors {
            let mut theirs: Vec<DVec3> = axes.iter().map(|&d| n + d).collect();
            theirs.retain(|&x| x != site);
            theirs.push(site);
            let v = o.clip_cell(n, &theirs, o.bounds(), &mut scratch);
            let shared = o
                .surface()
                .positions
                .iter()
                .filter(|p| {
                    (**p - site).abs().max_element() <= 0.5 && (**p - n).abs().max_element() <= 0.5
                })
                .count();
            let union = o
                .surface()
                .positions
                .iter()
                .filter(|p| {
                    (**p - site).abs().max_element() <= 0.5 || (**p - n).abs().max_element() <= 0.5
                })
                .count();
            assert_eq!(w.vertices + v.vertices, union + shared, "{site} / {n}");
        }
    }
}
