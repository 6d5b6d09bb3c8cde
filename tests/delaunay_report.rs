//! Insertion reports against a brute-force diff of the tetrahedra before and after.

mod delaunay_util;

use delaunay_remesh::delaunay::{Delaunay, Insertion, TetId, VertexId, INFINITE};
use delaunay_remesh::geom::DVec3;
use delaunay_util::*;
use std::collections::{BTreeMap, BTreeSet};

/// Incident tet quadruples of each vertex.
fn stars(sets: &BTreeMap<TetId, [VertexId; 4]>) -> BTreeMap<VertexId, BTreeSet<[VertexId; 4]>> {
    let mut s: BTreeMap<VertexId, BTreeSet<[VertexId; 4]>> = BTreeMap::new();
    for q in sets.values() {
        for &v in q {
            s.entry(v).or_default().insert(*q);
        }
    }
    s
}

/// Inserts `points` one by one with `insert_into`, checking each report against the diff.
fn check_reports(points: &[DVec3]) {
    let mut dt = Delaunay::new();
    let mut rep = Insertion::default();
    for &p in points {
        let before = tet_sets(&dt);
        if dt.insert_into(p, None, &mut rep).is_err() || before.is_empty() {
            continue;
        }
        let after = tet_sets(&dt);
        let old: BTreeSet<_> = before.values().copied().collect();
        let new: BTreeSet<_> = after.values().copied().collect();
        // Removed: exactly the old slots whose tet disappeared.
        let mut removed: Vec<TetId> = rep.removed.clone();
        removed.sort_unstable();
        let gone: Vec<TetId> = before
            .iter()
            .filter(|(_, q)| !new.contains(*q))
            .map(|(&t, _)| t)
            .collect();
        assert_eq!(removed, gone);
        // Created: alive, incident to the new vertex, exactly the new quadruples.
        let made: BTreeSet<_> = rep.created.iter().map(|t| after[t]).collect();
        let fresh: BTreeSet<_> = new.difference(&old).copied().collect();
        assert_eq!(made, fresh);
        assert_eq!(made.len(), rep.created.len());
        assert!(made.iter().all(|q| q.contains(&rep.vertex)));
        // Boundary: exactly the old finite vertices whose star changed.
        let (s0, s1) = (stars(&before), stars(&after));
        let mut changed: Vec<VertexId> = s0
            .keys()
            .filter(|&&v| v != INFINITE && s0.get(&v) != s1.get(&v))
            .copied()
            .collect();
        changed.sort_unstable();
        let mut boundary = rep.boundary.clone();
        boundary.sort_unstable();
        assert_eq!(boundary, changed, "insertion of vertex {}", rep.vertex);
    }
    dt.check_brute_force().unwrap();
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn reports_random_cube_seed_21() {
    check_reports(&cube(21, 150));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn reports_lattice_seed_22() {
    check_reports(&lattice(22, 4));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn reports_planes_and_duplicates_seed_23() {
    let mut points = planes(23, 100, 2);
    points.extend_from_slice(&points.clone()[..10]);
    check_reports(&points);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn hints_from_nearest_vertex_seed_24() {
    // The refinement's pattern: hint = a tet of the nearest vertex; buffers reused.
    let mut dt = Delaunay::from_points(&cube(24, 500)).0;
    let mut rep = Insertion::default();
    let mut r = Rng(24_000);
    for _ in 0..500 {
        let p = r.in_cube();
        let near = dt.nearest_vertex(p, None);
        dt.insert_into(p, Some(dt.vertex_tet(near)), &mut rep)
            .unwrap();
        assert!(rep.created.iter().all(|&t| dt.is_alive(t)));
        assert!(rep
            .removed
            .iter()
            .all(|&t| !dt.is_alive(t) || rep.created.contains(&t)));
    }
    dt.check().unwrap();
    // A dead hint falls back to a live start.
    let dead = rep.removed.iter().copied().find(|&t| !dt.is_alive(t));
    if let Some(t) = dead {
        dt.insert(DVec3::splat(0.123), Some(t)).unwrap();
    }
    dt.insert(DVec3::splat(0.321), Some(u32::MAX - 7)).unwrap();
    dt.check().unwrap();
}
