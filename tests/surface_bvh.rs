//! The BVH over G: the validator accepts trees built on the test surfaces and rejects
//! corrupted ones; box traversal returns exactly the triangles whose boxes meet the query.

mod surface_support;

use delaunay_remesh::geom::Aabb;
use delaunay_remesh::surface::bvh_build::{Bvh, LEAF_SIZE};
use surface_support::*;

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn bvh_is_valid_and_balanced_on_test_surfaces() {
    for (name, o) in test_surfaces() {
        let bvh = o.bvh();
        bvh.validate(o.surface())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let n = o.surface().triangles.len();
        let bound = (n as f64 / LEAF_SIZE as f64).log2().ceil() as usize + 2;
        assert!(
            bvh.depth() <= bound,
            "{name}: depth {} > {bound}",
            bvh.depth()
        );
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn validator_rejects_corrupted_trees() {
    let (_, o) = test_surfaces().remove(0);
    let s = o.surface();
    let mut bad = o.bvh().clone();
    bad.order.swap(0, 7);
    assert!(bad.validate(s).is_err(), "leaf corners out of sync");
    let mut bad = o.bvh().clone();
    let leaf = bad.nodes.iter().position(|n| n.is_leaf()).unwrap();
    bad.nodes[leaf].bbox.max = bad.nodes[leaf].bbox.min;
    assert!(bad.validate(s).is_err(), "shrunken leaf box");
    let mut bad = o.bvh().clone();
    bad.nodes[0].first = 0;
    assert!(bad.validate(s).is_err(), "cyclic child link");
    assert!(Bvh::default().validate(s).is_err());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn box_query_returns_triangles_meeting_the_box_seed_41() {
    let mut rng = Rng(41);
    for (name, o) in test_surfaces() {
        let s = o.surface();
        let diag = s.bbox.diagonal();
        for i in 0..100 {
            let c = rng.in_box(s.bbox.min, s.bbox.max);
            let query = Aabb::from_points([c]).expand(rng.range(0.0, 0.1) * diag);
            let mut fast = Vec::new();
            o.bvh()
                .for_each_in_box(&query, |_| true, |k| fast.push(o.bvh().order[k]));
            fast.sort_unstable();
            // Brute force: triangles whose own box meets the query (leaf boxes are looser, so
            // the BVH may return more, but never fewer).
            let brute: Vec<u32> = (0..s.triangles.len() as u32)
                .filter(|&t| Aabb::from_points(s.corners(t as usize)).overlaps(&query))
                .collect();
            assert!(
                brute.iter().all(|t| fast.binary_search(t).is_ok()),
                "{name} box {i}"
            );
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn nearest_triangle_matches_brute_force_seed_43() {
    use delaunay_remesh::geom::construct::point_triangle_distance;
    let mut rng = Rng(43);
    for (name, o) in test_surfaces() {
        let (s, bvh) = (o.surface(), o.bvh());
        let far = s.bbox.expand(0.5 * s.bbox.diagonal());
        for i in 0..100 {
            let p = rng.in_box(far.min, far.max);
            let exact = (0..s.triangles.len())
                .map(|t| {
                    let [a, b, c] = s.corners(t);
                    point_triangle_distance(p, a, b, c)
                })
                .fold(f64::INFINITY, f64::min);
            let dist = |k: usize| {
                let [a, b, c] = bvh.leaf_corners[k];
                point_triangle_distance(p, a, b, c)
            };
            let (d, k) = bvh.nearest(p, f64::INFINITY, dist).unwrap();
            assert_eq!(d, exact, "{name} point {i}");
            assert_eq!(dist(k), d, "{name} point {i}: leaf index");
            // A bound at or below the answer finds nothing closer; a looser one the same.
            assert!(bvh.nearest(p, exact, dist).is_none(), "{name} point {i}");
            assert_eq!(bvh.nearest(p, exact * 1.5 + 1e-9, dist).unwrap().0, exact);
        }
    }
}
