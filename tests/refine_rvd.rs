//! The candidate lists of `refine::rvd` (one flood of each triangle of G through the Voronoi
//! cells it reaches) against the BVH search of each cell: on samples of G, sparse and dense,
//! on and off the surface, every triangle the clip finds meeting a cell is in its list, and the
//! clip over the list is the BVH clip (same answer, same meeting triangles).

mod surface_support;

use delaunay_remesh::delaunay::{Delaunay, VertexId};
use delaunay_remesh::geom::power::WeightedPoint;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::refine::rvd::cell_candidates;
use delaunay_remesh::refine::state::{clip_cell_of, CellScratch};
use delaunay_remesh::surface::{CellClip, SurfaceOracle};
use surface_support::*;

fn key(c: &CellClip) -> impl PartialEq + std::fmt::Debug {
    (
        c.empty,
        c.furthest.map(|(p, t)| (p.to_array(), t)),
        c.furthest_dist,
        c.vertices,
        c.edges,
        c.triangles,
        c.components,
    )
}

/// Checks every cell of the Delaunay triangulation of `points`; returns how many cells met G.
fn check(name: &str, o: &SurfaceOracle, points: &[DVec3]) -> usize {
    let (dt, _) = Delaunay::from_points(points);
    check_cells(name, o, &dt)
}

/// Checks every cell of `dt` (power cells when it is regular; hidden vertices have none).
fn check_cells(name: &str, o: &SurfaceOracle, dt: &Delaunay) -> usize {
    let ids = dt.num_vertices() + 1;
    let lists = cell_candidates(dt, o, ids).expect("3-dimensional");
    assert_eq!(lists.len(), ids);
    let mut scratch = CellScratch::default();
    let mut met = 0;
    for q in 1..ids as VertexId {
        if dt.is_hidden(q) {
            assert!(
                lists[q as usize].is_empty(),
                "{name}: hidden {q} has no cell"
            );
            continue;
        }
        let mut center = |t| dt.dual_center(t);
        let (bvh, meeting) = clip_cell_of(dt, o, q, None, &mut scratch, &mut center);
        let list = &lists[q as usize];
        assert!(
            list.windows(2).all(|w| w[0] < w[1]),
            "{name}: list of {q} sorted"
        );
        for t in &meeting {
            assert!(
                list.binary_search(t).is_ok(),
                "{name}: triangle {t} meets the cell of {q} but is not in its list {list:?}"
            );
        }
        let (among, meeting2) =
            clip_cell_of(dt, o, q, Some(list.clone()), &mut scratch, &mut center);
        assert_eq!(key(&bvh), key(&among), "{name}: cell {q}");
        assert_eq!(meeting, meeting2, "{name}: meeting triangles of {q}");
        met += !bvh.empty as usize;
    }
    met
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
fn lists_hold_every_triangle_meeting_a_cell() {
    let mut rng = Rng(0x5eed_0010);
    for (name, o) in test_surfaces() {
        let diag = o.surface().bbox.diagonal();
        for (count, off) in [(12, 0.0), (60, 0.0), (400, 0.0), (150, 0.02)] {
            let points: Vec<DVec3> = (0..count)
                .map(|_| {
                    let (p, _) = point_on(&o, &mut rng);
                    p + rng.direction() * (off * diag * rng.unit())
                })
                .collect();
            let met = check(name, &o, &points);
            assert!(met > 0, "{name}: some cell meets G");
        }
    }
}

/// Power cells: samples of G with weights, as protecting balls carry them (squared radii up
/// to about the spacing, zero for the surface samples between them), some of them hidden
/// by heavier neighbours; and samples at G's own vertices with weights.
#[cfg_attr(not(target_arch = "wasm32"), test)]
fn lists_hold_every_triangle_meeting_a_power_cell() {
    let mut rng = Rng(0x5eed_0014);
    for (name, o) in test_surfaces() {
        let diag = o.surface().bbox.diagonal();
        for (count, ball) in [(40, 0.05), (300, 0.02), (300, 0.005)] {
            let points: Vec<WeightedPoint> = (0..count)
                .map(|k| {
                    let (p, _) = point_on(&o, &mut rng);
                    let w = match k % 3 {
                        0 => 0.0,
                        _ => (ball * diag * rng.unit()).powi(2),
                    };
                    WeightedPoint::new(p, w)
                })
                .collect();
            let (dt, _) = Delaunay::from_weighted_points(&points);
            let met = check_cells(name, &o, &dt);
            assert!(met > 0, "{name}: some power cell meets G");
        }
        let at_vertices: Vec<WeightedPoint> = o
            .surface()
            .positions
            .iter()
            .step_by(3)
            .enumerate()
            .map(|(k, &p)| WeightedPoint::new(p, [0.0, 1e-4 * diag * diag][k % 2]))
            .collect();
        check_cells(name, &o, &Delaunay::from_weighted_points(&at_vertices).0);
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
fn lists_on_samples_at_the_vertices_of_g() {
    // Samples at G's own vertices: triangles' corners lie on bisectors and Voronoi vertices,
    // the ties the flood's tolerance is there for.
    for (name, o) in test_surfaces() {
        let points: Vec<DVec3> = o.surface().positions.iter().copied().step_by(3).collect();
        check(name, &o, &points);
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
fn no_lists_before_three_dimensions() {
    let (_, o) = test_surfaces().remove(0);
    let (dt, _) = Delaunay::from_points(&[DVec3::ZERO, DVec3::X, DVec3::Y]);
    assert!(cell_candidates(&dt, &o, dt.num_vertices() + 1).is_none());
}
