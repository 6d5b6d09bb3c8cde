//! The topological ball property per patch (issue 14 item 2, DelPSC; `surface::patch_pieces`,
//! `refine::topology`, `refine::patch_check`) on a model where a cell straddling a crease is
//! a disk on G as a whole but not per patch: a 12-sided prism (its side one smooth patch, its
//! rims 90° creases and closed feature polylines) and the Voronoi cell of the top centre
//! between the planes `y = ±0.2`, `z = 1 ± 0.3`. On G as a whole its `W` is a disk (the
//! strip of the top face with the two side flaps it crosses the rim into); per patch the side
//! meets it in two pieces and the top rim is cut in two. The paper's VCell passes there, the
//! per-patch VCell does not; the checker of protected outputs refuses the triangulation;
//! per-patch facet cycles are those that stay in one patch. Runs natively and in Chromium.

mod surface_support;

use delaunay_remesh::delaunay::Delaunay;
use delaunay_remesh::features::{detect, protect::patches, FeatureOptions};
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::refine::patch_check::{check_patch_topology, check_patch_topology_at};
use delaunay_remesh::refine::state::{Outcome, Refiner};
use delaunay_remesh::refine::topology::{fcycle, vcell};
use delaunay_remesh::restricted::DualTable;
use delaunay_remesh::surface::{ClipScratch, PatchPiece, PatchTable, SurfaceOracle};
use std::sync::Arc;
use surface_support::surface;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

const SIDES: u32 = 12;

/// A prism over a regular 12-gon of circumradius 1 (a vertex at `(1, 0)`), from `z = 0` to
/// `z = 1`, caps fanned from their centres; and its patch table (patches by
/// `features::protect::patches` at 60°: top, side, bottom; polylines: the two rims).
fn prism() -> (SurfaceOracle, Arc<PatchTable>) {
    let mut positions = Vec::new();
    for z in [0.0, 1.0] {
        for i in 0..SIDES {
            let a = std::f64::consts::TAU * i as f64 / SIDES as f64;
            positions.push(DVec3::new(a.cos(), a.sin(), z));
        }
    }
    positions.push(DVec3::new(0.0, 0.0, 0.0));
    positions.push(DVec3::new(0.0, 0.0, 1.0));
    let (bottom, top) = (2 * SIDES, 2 * SIDES + 1);
    let mut triangles = Vec::new();
    for i in 0..SIDES {
        let j = (i + 1) % SIDES;
        triangles.push([i, j, SIDES + j]);
        triangles.push([i, SIDES + j, SIDES + i]);
        triangles.push([SIDES + i, SIDES + j, top]);
        triangles.push([j, i, bottom]);
    }
    let s = surface(positions, triangles);
    let options = FeatureOptions { angle: 60.0 };
    let features = detect(&s.positions, &s.triangles, &[], &options).expect("features");
    assert_eq!(features.polylines.len(), 2, "the two rims");
    assert!(features.polylines.iter().all(|p| p.closed));
    let (triangle_patch, _) = patches(&s.positions, &s.triangles, &features);
    let polylines: Vec<(&[u32], bool)> = features
        .polylines
        .iter()
        .map(|p| (p.vertices.as_slice(), p.closed))
        .collect();
    let table = PatchTable::new(&s, triangle_patch, &polylines);
    (SurfaceOracle::new(s), Arc::new(table))
}

/// The cell's site (the top centre, a vertex of G) and its neighbours: the planes
/// `y = ±0.2`, `z = 1.3` and `z = 0.7`.
fn slab() -> (DVec3, Vec<DVec3>) {
    let site = DVec3::new(0.0, 0.0, 1.0);
    let neighbors = vec![
        DVec3::new(0.0, 0.4, 1.0),
        DVec3::new(0.0, -0.4, 1.0),
        DVec3::new(0.0, 0.0, 1.6),
        DVec3::new(0.0, 0.0, 0.4),
    ];
    (site, neighbors)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_cell_straddling_a_crease_is_a_disk_on_g_but_not_per_patch() {
    let (o, table) = prism();
    let (site, neighbors) = slab();
    let mut plain = ClipScratch::default();
    let whole = o.clip_cell(site, &neighbors, o.bounds(), &mut plain);
    assert_eq!((whole.components, whole.euler()), (1, 1), "{whole:?}");
    assert!(whole.patches.is_empty(), "no table, no patches");
    let mut cut = ClipScratch::default();
    cut.patch_table = Some(table.clone());
    let per = o.clip_cell(site, &neighbors, o.bounds(), &mut cut);
    // The table changes nothing of the answer on G as a whole.
    assert_eq!(
        (
            per.vertices,
            per.edges,
            per.triangles,
            per.components,
            per.furthest
        ),
        (
            whole.vertices,
            whole.edges,
            whole.triangles,
            whole.components,
            whole.furthest
        )
    );
    // Triangle 2 is in the top fan (`prism`).
    let top = table.triangle_patch[2];
    assert_eq!(per.patches.len(), 2, "top and side: {:?}", per.patches);
    for p in &per.patches {
        if p.patch == top {
            assert!(p.is_disk() && p.reaches_cut, "the top strip: {p:?}");
        } else {
            assert_eq!((p.components, p.euler), (2, 2), "two side flaps: {p:?}");
            assert!(!p.is_disk());
        }
    }
    assert_eq!(per.polyline_pieces.0, 2, "the top rim cut in two");
    // A cell inside the top face is one disk in one patch, the rim untouched.
    let inner = [0.2, -0.2]
        .map(|y| DVec3::new(0.0, y, 1.0))
        .into_iter()
        .chain([0.2, -0.2].map(|x| DVec3::new(x, 0.0, 1.0)))
        .chain([1.6, 0.4].map(|z| DVec3::new(0.0, 0.0, z)))
        .collect::<Vec<_>>();
    let small = o.clip_cell(site, &inner, o.bounds(), &mut cut);
    assert_eq!(small.patches.len(), 1);
    assert!(small.patches[0].is_disk() && !small.patches[0].reaches_cut);
    assert_eq!(small.polyline_pieces.0, 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn facet_cycles_per_patch_stay_in_one_patch() {
    let (o, table) = prism();
    let mut cut = ClipScratch::default();
    cut.patch_table = Some(table);
    // The plane x = 0.3 cuts G in one loop over top, side and bottom: a cycle of F ∩ G, arcs
    // per patch.
    let (q, p) = (DVec3::new(0.2, 0.05, 0.5), DVec3::new(0.4, 0.05, 0.5));
    let across = o.clip_facet(q, p, &[], o.bounds(), &mut cut);
    assert_eq!((across.cycles, across.patch_cycles), (1, 0), "{across:?}");
    assert!(across.furthest_on_patch_cycle.is_none());
    // The plane z = 0.5 cuts the side alone: a cycle on G and on its patch.
    let (q, p) = (DVec3::new(0.0, 0.0, 0.4), DVec3::new(0.0, 0.0, 0.6));
    let around = o.clip_facet(q, p, &[], o.bounds(), &mut cut);
    assert_eq!((around.cycles, around.patch_cycles), (1, 1), "{around:?}");
    let (x, _) = around
        .furthest_on_patch_cycle
        .expect("a crossing on the cycle");
    assert!((x.z - 0.5).abs() < 1e-12 && (x.truncate().length() - 1.0).abs() < 0.2);
    // Cut by the halfspace x <= 0.5 (a neighbour at (1, 0, 0.5)): no longer closed.
    let bounded = o.clip_facet(q, p, &[DVec3::new(1.0, 0.0, 0.5)], o.bounds(), &mut cut);
    assert_eq!(
        (bounded.cycles, bounded.patch_cycles),
        (0, 0),
        "{bounded:?}"
    );
}

/// The slab's points as a Delaunay tetrahedralization (the site, its four neighbours, and
/// eight points around the prism so that every cell is bounded in the box).
fn slab_triangulation() -> Vec<DVec3> {
    let (site, neighbors) = slab();
    let mut points = vec![site];
    points.extend(neighbors);
    for &x in &[-3.0, 3.0] {
        for &y in &[-3.0, 3.0] {
            for &z in &[-2.0, 3.0] {
                points.push(DVec3::new(x, y, z));
            }
        }
    }
    points
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_protected_output_checker_refuses_a_cell_that_is_a_disk_only_on_g_as_a_whole() {
    let (o, table) = prism();
    let points = slab_triangulation();
    let (dt, ids) = Delaunay::from_points(&points);
    let site = *ids[0].as_ref().expect("inserted");
    let mut duals = DualTable::new();
    let tets: Vec<_> = dt.tets().collect();
    duals.add_created(&dt, &o, &tets);
    let restricted: Vec<_> = duals.iter().map(|f| (f.vertices, f.triangle)).collect();
    let e = check_patch_topology_at(&o, &dt, &table, &restricted, site).expect_err("per patch");
    assert!(
        e.starts_with(&format!("vertex {site} at")) && e.contains("not a 2-ball"),
        "{e}"
    );
    assert!(check_patch_topology(&o, &dt, &table, &restricted).is_err());
    // The same cell on a table with one patch and no polyline (G as a whole) is a disk.
    let whole = Arc::new(PatchTable::new(
        o.surface(),
        vec![0; o.surface().triangles.len()],
        &[],
    ));
    check_patch_topology_at(&o, &dt, &whole, &restricted, site).unwrap_or_else(|e| panic!("{e}"));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_refiners_vcell_fails_per_patch_where_the_papers_passes() {
    let (o, table) = prism();
    let mut r = Refiner::new(&o, 0.0);
    let mut ids = Vec::new();
    for p in slab_triangulation() {
        // Triangle ids only name a normal; the site's is one of the top fan.
        ids.push(r.insert(p, 2, None).expect("inserted"));
    }
    let site = ids[0];
    assert_eq!(vcell(&mut r, site), Outcome::Pass, "the paper's VCell on G");
    assert_eq!(
        fcycle(&mut r, site),
        Outcome::Pass,
        "the paper's FCycle on G"
    );
    r.set_patch_table(table);
    // The top rim is cut in two: the balls would have to change, no point helps.
    assert_eq!(vcell(&mut r, site), Outcome::NoPoint);
}

/// The patch table of a test surface from its features at 60° (`features::protect::patches`).
fn feature_table(o: &SurfaceOracle) -> Arc<PatchTable> {
    let s = o.surface();
    let features = detect(
        &s.positions,
        &s.triangles,
        &[],
        &FeatureOptions { angle: 60.0 },
    )
    .expect("features");
    let (triangle_patch, _) = patches(&s.positions, &s.triangles, &features);
    let polylines: Vec<(&[u32], bool)> = features
        .polylines
        .iter()
        .map(|p| (p.vertices.as_slice(), p.closed))
        .collect();
    Arc::new(PatchTable::new(s, triangle_patch, &polylines))
}

/// Random cells (a site on G, 15 neighbours at 2–10 % of the diagonal around it): with one
/// patch and no polyline the per-patch answer is the answer on G as a whole (every test
/// surface); with the cube's faces as patches (`grid_cube`, 12 creases) each patch's piece
/// is a 2-ball (a convex face cut by a convex cell: the Euler characteristic with cut edges
/// and corners), its components are those of the clip among that patch's triangles alone, the triangles add
/// up, and a cell that reaches no crease is the disjoint union of its pieces.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn per_patch_pieces_against_the_whole_and_the_patch_alone_seed_5() {
    let mut rng = surface_support::Rng(5);
    for (name, o) in surface_support::test_surfaces() {
        let s = o.surface();
        let one = Arc::new(PatchTable::new(s, vec![0; s.triangles.len()], &[]));
        let creased = (name == "grid_cube").then(|| feature_table(&o));
        let diag = s.bbox.diagonal();
        for i in 0..if name == "grid_cube" { 200 } else { 40 } {
            let (site, _) = surface_support::point_on(&o, &mut rng);
            let h = rng.range(0.02, 0.1) * diag;
            let neighbors: Vec<DVec3> = (0..15)
                .map(|_| site + rng.direction() * h * rng.range(0.5, 1.5))
                .collect();
            let mut plain = ClipScratch::default();
            let mut meeting = Vec::new();
            let whole = o.clip_cell_tracked(site, &neighbors, o.bounds(), &mut plain, &mut meeting);
            let mut cut = ClipScratch::default();
            cut.patch_table = Some(one.clone());
            let per = o.clip_cell(site, &neighbors, o.bounds(), &mut cut);
            let expected = PatchPiece {
                patch: 0,
                euler: whole.euler(),
                components: whole.components as u32,
                triangles: whole.triangles as u32,
                reaches_cut: false,
            };
            assert_eq!(per.patches, vec![expected], "{name} cell {i}");
            let Some(table) = &creased else { continue };
            cut.patch_table = Some(table.clone());
            let per = o.clip_cell(site, &neighbors, o.bounds(), &mut cut);
            let total: u32 = per.patches.iter().map(|p| p.triangles).sum();
            assert_eq!(total as usize, whole.triangles, "{name} cell {i}");
            for p in &per.patches {
                // A face of the cube is convex, so is its intersection with the convex cell:
                // a 2-ball however many creases and corners the cell holds.
                assert!(p.is_disk(), "{name} cell {i}: {p:?}");
                let alone: Vec<u32> = meeting
                    .iter()
                    .copied()
                    .filter(|&t| table.triangle_patch[t as usize] == p.patch)
                    .collect();
                let mut scratch = ClipScratch::default();
                let only =
                    o.clip_cell_among(site, &neighbors, &alone, &mut scratch, &mut Vec::new());
                assert_eq!(
                    p.components as usize, only.components,
                    "{name} cell {i} {p:?}"
                );
                assert_eq!(
                    p.triangles as usize, only.triangles,
                    "{name} cell {i} {p:?}"
                );
            }
            if per.patches.iter().all(|p| !p.reaches_cut) {
                // W is the disjoint union of its patches' pieces.
                let euler: i64 = per.patches.iter().map(|p| p.euler).sum();
                let components: u32 = per.patches.iter().map(|p| p.components).sum();
                assert_eq!(euler, whole.euler(), "{name} cell {i}");
                assert_eq!(components as usize, whole.components, "{name} cell {i}");
            }
        }
    }
}

/// A polyline from a corner back to the same corner (a scan's small loop of sharp edges
/// through a corner) meets a cell around that corner in one piece: its two ends join there.
/// The prism's top rim declared that way (from its vertex at `(1, 0, 1)`), and a small cell
/// around that vertex: one piece; the rim as a closed loop: one piece too.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_polyline_back_to_its_corner_is_one_piece_at_that_corner() {
    let (o, table) = prism();
    let s = o.surface();
    let corner = DVec3::new(1.0, 0.0, 1.0);
    let start = s.positions.iter().position(|&p| p == corner).unwrap() as u32;
    assert_eq!(start, SIDES);
    let mut rim: Vec<u32> = (0..SIDES).map(|i| SIDES + i).collect();
    let closed = rim.clone();
    rim.push(start);
    for (vertices, is_closed) in [(&rim, false), (&closed, true)] {
        let looped = Arc::new(PatchTable::new(
            s,
            table.triangle_patch.clone(),
            &[(vertices.as_slice(), is_closed)],
        ));
        let neighbors: Vec<DVec3> = [
            DVec3::X,
            -DVec3::X,
            DVec3::Y,
            -DVec3::Y,
            DVec3::Z,
            -DVec3::Z,
        ]
        .map(|d| corner + 0.2 * d)
        .to_vec();
        let mut cut = ClipScratch::default();
        cut.patch_table = Some(looped);
        let clip = o.clip_cell(corner, &neighbors, o.bounds(), &mut cut);
        assert_eq!(clip.polyline_pieces, (1, 0), "closed: {is_closed}");
        assert!(
            clip.patches.iter().all(|p| p.is_disk()),
            "{:?}",
            clip.patches
        );
    }
}
