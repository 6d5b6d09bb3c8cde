//! The regular (weighted Delaunay) triangulation against a brute force: every 4-subset of the
//! weighted points whose orthosphere no other point has negative power to (with the symbolic
//! perturbation of `geom::power::power_test_perturbed`, itself checked against big integers in
//! `tests/geom_power.rs`) is a tetrahedron, and the points in no such tetrahedron are exactly
//! the hidden ones. On random weighted sets (weights from 0 up to large enough to hide most
//! points), lattices with equal and alternating weights (power ties), one by one in two orders
//! and in bulk; with all weights zero, the unweighted tetrahedralization slot for slot.

mod delaunay_util;

use delaunay_remesh::delaunay::{Delaunay, InsertError, Insertion, VertexId, MAX_WEIGHT};
use delaunay_remesh::geom::power::{power_test_perturbed, WeightedPoint};
use delaunay_remesh::geom::predicates::{orient3d, Sign};
use delaunay_remesh::geom::DVec3;
use delaunay_util::*;
use std::collections::BTreeSet;

/// A weighted point as exact bits (position, weight).
type Key = [u64; 4];

fn key(p: WeightedPoint) -> Key {
    let q = p.position + DVec3::ZERO;
    [
        q.x.to_bits(),
        q.y.to_bits(),
        q.z.to_bits(),
        (p.weight + 0.0).to_bits(),
    ]
}

/// A tetrahedron as the sorted keys of its vertices.
fn tet_key(v: [WeightedPoint; 4]) -> [Key; 4] {
    let mut k = v.map(key);
    k.sort_unstable();
    k
}

/// The finite tetrahedra of the regular triangulation of `points` by brute force (see the
/// module doc), and the keys of the points in none of them.
fn brute_regular(points: &[WeightedPoint]) -> (BTreeSet<[Key; 4]>, BTreeSet<Key>) {
    let mut unique: Vec<WeightedPoint> = Vec::new();
    for &p in points {
        if !unique.iter().any(|&q| key(q) == key(p)) {
            unique.push(p);
        }
    }
    let n = unique.len();
    let mut tets = BTreeSet::new();
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                for d in c + 1..n {
                    let mut t = [unique[a], unique[b], unique[c], unique[d]];
                    let pos = t.map(|q| q.position);
                    match orient3d(pos[0], pos[1], pos[2], pos[3]) {
                        Sign::Zero => continue,
                        Sign::Negative => t.swap(0, 1),
                        Sign::Positive => {}
                    }
                    let empty = (0..n).all(|e| {
                        [a, b, c, d].contains(&e)
                            || power_test_perturbed(t, unique[e]) != Sign::Positive
                    });
                    if empty {
                        tets.insert(tet_key(t));
                    }
                }
            }
        }
    }
    let used: BTreeSet<Key> = tets.iter().flatten().copied().collect();
    let hidden = unique
        .iter()
        .map(|&p| key(p))
        .filter(|k| !used.contains(k))
        .collect();
    (tets, hidden)
}

/// The finite tetrahedra of `dt` as in [`brute_regular`], and the keys of its hidden vertices.
fn regular_view(dt: &Delaunay) -> (BTreeSet<[Key; 4]>, BTreeSet<Key>) {
    let tets = dt
        .tets()
        .filter(|&t| !dt.is_infinite(t))
        .map(|t| tet_key(dt.tet_vertices(t).map(|v| dt.weighted_point(v))))
        .collect();
    let hidden = (1..=dt.num_vertices() as VertexId)
        .filter(|&v| dt.is_hidden(v))
        .map(|v| key(dt.weighted_point(v)))
        .collect();
    (tets, hidden)
}

/// Builds `points` one at a time with the validator after every `batch` insertions, and
/// checks every report: a hidden new point changed nothing, the vertices an insertion made
/// redundant are hidden, every created tetrahedron has the new vertex.
fn build_weighted(points: &[WeightedPoint], batch: usize) -> Delaunay {
    let mut dt = Delaunay::new();
    let mut out = Insertion::default();
    let mut reported_hidden = 0;
    for (i, p) in points.iter().enumerate() {
        let (before, was_3d) = (dt.num_tets(), dt.is_3d());
        match dt.insert_weighted_into(p.position, p.weight, None, &mut out) {
            Ok(()) => {
                let v = out.vertex;
                assert_eq!(dt.weighted_point(v), *p);
                if out.vertex_hidden {
                    assert!(dt.is_hidden(v));
                    reported_hidden += 1;
                } else {
                    assert!(!dt.is_hidden(v));
                }
                if was_3d && out.vertex_hidden {
                    assert!(out.created.is_empty() && out.removed.is_empty());
                    assert_eq!(dt.num_tets(), before);
                } else if was_3d {
                    assert!(out.created.iter().all(|&t| dt.tet_vertices(t).contains(&v)));
                }
                for &u in &out.hidden {
                    assert!(
                        dt.is_hidden(u),
                        "reported redundant vertex {u} is not hidden"
                    );
                    assert!(!out.boundary.contains(&u));
                }
                reported_hidden += out.hidden.len();
            }
            Err(InsertError::Duplicate(u)) => assert_eq!(dt.weighted_point(u), *p),
            Err(e) => panic!("point {i}: {e}"),
        }
        if (i + 1) % batch == 0 {
            dt.check()
                .unwrap_or_else(|e| panic!("after {} points: {e}", i + 1));
        }
    }
    dt.check().unwrap();
    if dt.is_3d() {
        assert_eq!(reported_hidden, dt.num_hidden());
    }
    dt
}

/// One by one (in the given order and reversed) and in bulk: all valid by brute force, all
/// with the tetrahedra and hidden points of [`brute_regular`]. Returns the bulk build.
fn against_brute_force(points: &[WeightedPoint]) -> Delaunay {
    let expected = brute_regular(points);
    let one = build_weighted(points, 7);
    let mut reversed = points.to_vec();
    reversed.reverse();
    let two = build_weighted(&reversed, 11);
    let (bulk, results) = Delaunay::from_weighted_points(points);
    for dt in [&one, &two, &bulk] {
        dt.check_brute_force().unwrap();
        assert_eq!(regular_view(dt), expected);
    }
    for (p, r) in points.iter().zip(&results) {
        match r {
            Ok(v) => assert_eq!(bulk.weighted_point(*v), *p),
            Err(InsertError::Duplicate(v)) => assert_eq!(bulk.weighted_point(*v), *p),
            Err(e) => panic!("{e}"),
        }
    }
    bulk
}

fn weighted(points: &[DVec3], mut weight: impl FnMut(usize, DVec3) -> f64) -> Vec<WeightedPoint> {
    points
        .iter()
        .enumerate()
        .map(|(i, &p)| WeightedPoint::new(p, weight(i, p)))
        .collect()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_weights_from_small_to_hiding() {
    // Points of [-1, 1]³ are about 0.7 apart: weights up to 0.01 hide almost none, up to 0.5
    // a good share.
    for (seed, top) in [(1, 0.01), (2, 0.1), (3, 0.5), (4, 2.0)] {
        let mut r = Rng(seed * 31);
        let points = weighted(&cube(seed, 26), |_, _| r.unit() * top);
        let dt = against_brute_force(&points);
        if top >= 0.5 {
            assert!(dt.num_hidden() > 0, "seed {seed}: nothing hidden");
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn negative_weights_and_one_position_with_two_weights() {
    let mut r = Rng(17);
    let mut points = weighted(&cube(5, 20), |_, _| r.unit() * 0.4 - 0.2);
    // The same positions again, heavier and lighter: the heavier of each pair stays.
    for i in 0..4 {
        let p = points[i];
        points.push(WeightedPoint::new(p.position, p.weight + 0.25));
        points.push(WeightedPoint::new(points[i + 1].position, p.weight - 0.25));
    }
    against_brute_force(&points);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn lattices_with_equal_and_alternating_weights() {
    let grid = lattice(3, 3);
    // Equal weights: the same power ties as the cospherical ties of the lattice, and the
    // Delaunay tetrahedralization itself (a common weight cancels in every power test).
    let equal = against_brute_force(&weighted(&grid, |_, _| 0.3));
    let (plain, _) = Delaunay::from_points(&grid);
    assert_eq!(geometric_tets(&equal), geometric_tets(&plain));
    assert_eq!(equal.num_hidden(), 0);
    // Checkerboard weights: power ties between the two classes.
    let parity = |p: DVec3| (p.x + p.y + p.z) as i64 % 2;
    against_brute_force(&weighted(&grid, |_, p| 0.25 * parity(p) as f64));
    // A larger lattice, checked by the validators (no enumeration).
    let big = lattice(4, 5);
    let dt = build_weighted(&weighted(&big, |_, p| 0.5 * parity(p) as f64), 25);
    dt.check_brute_force().unwrap();
    let (bulk, _) = Delaunay::from_weighted_points(&weighted(&big, |_, p| 0.5 * parity(p) as f64));
    assert_eq!(regular_view(&dt), regular_view(&bulk));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn heavy_corners_hide_most_points() {
    // Eight corners of weight 10: a point x inside is hidden iff w_x ≤ |x|² + 7 (the corners'
    // orthosphere is centred at 0 with squared radius 3 − 10), unless other points hide it.
    let corners: Vec<DVec3> = (0..8)
        .map(|i| DVec3::new((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2) as f64) * 2.0 - 1.0)
        .collect();
    let mut r = Rng(8);
    let inner: Vec<WeightedPoint> = (0..20)
        .map(|_| WeightedPoint::new(r.in_cube() * 0.9, r.unit() * 9.0))
        .collect();
    let heavy = corners.iter().map(|&c| WeightedPoint::new(c, 10.0));
    // Corners last: the inner points are first vertices, then made redundant.
    let points: Vec<WeightedPoint> = inner.iter().copied().chain(heavy).collect();
    let dt = against_brute_force(&points);
    assert!(dt.num_hidden() >= 10, "{} hidden", dt.num_hidden());
    let one = build_weighted(&points, 3);
    assert!(one.num_hidden() >= 10);
    // Many more, by the validators: most of them hidden.
    let many: Vec<WeightedPoint> = (0..300)
        .map(|_| WeightedPoint::new(r.in_cube() * 0.9, r.unit() * 7.5))
        .chain(corners.iter().map(|&c| WeightedPoint::new(c, 10.0)))
        .collect();
    let dt = build_weighted(&many, 50);
    dt.check_brute_force().unwrap();
    assert!(dt.num_hidden() > 250, "{} hidden", dt.num_hidden());
    let (bulk, _) = Delaunay::from_weighted_points(&many);
    assert_eq!(regular_view(&bulk), regular_view(&dt));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn zero_weights_give_the_delaunay_tetrahedralization_slot_for_slot() {
    for points in [cube(9, 2000), lattice(9, 6), cospherical(9)] {
        let mut plain = Delaunay::new();
        let mut regular = Delaunay::regular(points.len());
        let mut lazy = Delaunay::new();
        for &p in &points {
            let a = plain.insert(p, None).map(|i| i.vertex);
            let b = regular.insert_weighted(p, 0.0, None).map(|i| i.vertex);
            let c = lazy.insert_weighted(p, 0.0, None).map(|i| i.vertex);
            assert_eq!(a, b);
            assert_eq!(a, c);
        }
        assert!(regular.is_regular() && !lazy.is_regular());
        regular.check().unwrap();
        assert_eq!(tet_sets(&plain), tet_sets(&regular));
        assert_eq!(tet_sets(&plain), tet_sets(&lazy));
        let (bulk, ids) = Delaunay::from_points(&points);
        let zeros = weighted(&points, |_, _| 0.0);
        let (bulk_regular, regular_ids) = Delaunay::from_weighted_points(&zeros);
        assert_eq!(ids, regular_ids);
        assert_eq!(tet_sets(&bulk), tet_sets(&bulk_regular));
        assert_eq!(bulk_regular.num_hidden(), 0);
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn degenerate_starts_and_bad_weights() {
    // Before the set is 3-dimensional: one position with two weights, then a duplicate.
    let mut dt = Delaunay::new();
    let o = DVec3::ZERO;
    assert!(dt.insert_weighted(o, 0.5, None).is_ok());
    assert!(dt.insert_weighted(o, 0.1, None).is_ok());
    assert_eq!(
        dt.insert_weighted(o, 0.1, None).unwrap_err(),
        InsertError::Duplicate(2)
    );
    for p in [DVec3::X, DVec3::Y, DVec3::Z] {
        dt.insert_weighted(p, 0.0, None).unwrap();
    }
    dt.check_brute_force().unwrap();
    assert!(dt.is_hidden(2) && !dt.is_hidden(1));
    for w in [f64::NAN, f64::INFINITY, 2.0 * MAX_WEIGHT] {
        assert_eq!(
            dt.insert_weighted(DVec3::splat(0.2), w, None).unwrap_err(),
            InsertError::NonFinite
        );
    }
    // A lighter copy of a vertex is hidden at once; an equal one is a duplicate.
    let out = dt.insert_weighted(DVec3::X, -1.0, None).unwrap();
    assert!(out.vertex_hidden && dt.is_hidden(out.vertex));
    assert_eq!(
        dt.insert_weighted(DVec3::X, 0.0, None).unwrap_err(),
        InsertError::Duplicate(3)
    );
    // A heavier copy replaces it.
    let out = dt.insert_weighted(DVec3::X, 1.0, None).unwrap();
    assert_eq!(out.hidden, vec![3]);
    dt.check_brute_force().unwrap();
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn orthocentres_are_power_diagram_vertices() {
    let mut r = Rng(21);
    let points = weighted(&cube(21, 200), |_, _| r.unit() * 0.05);
    let (dt, _) = Delaunay::from_weighted_points(&points);
    let vertices: Vec<VertexId> = (1..=dt.num_vertices() as VertexId)
        .filter(|&v| !dt.is_hidden(v))
        .collect();
    for t in dt.tets().filter(|&t| !dt.is_infinite(t)) {
        let c = dt.orthocenter(t);
        let own = dt.tet_vertices(t).map(|v| dt.weighted_point(v).power(c));
        let scale = 1e-9 * (1.0 + c.length_squared());
        for x in own {
            assert!((x - dt.orthoradius_squared(t)).abs() <= scale, "{own:?}");
        }
        // The orthocentre is in the power cells of its four vertices: no vertex has smaller
        // power there (up to rounding).
        for &v in &vertices {
            assert!(dt.weighted_point(v).power(c) >= own[0] - scale);
        }
    }
    let (plain, _) = Delaunay::from_points(&cube(21, 200));
    for t in plain.tets() {
        assert_eq!(plain.orthocenter(t), plain.circumcenter(t));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn many_weighted_points_one_by_one_and_in_bulk() {
    // 8k points about 0.1 apart: weights up to 0.006 hide a few percent. The validators
    // (local regularity, hidden vertices redundant) instead of the enumeration; both builds
    // the same triangulation (unique under the perturbation, whatever the order).
    let mut r = Rng(40);
    let points = weighted(&cube(40, 8_000), |_, _| r.unit() * 0.006);
    let one = build_weighted(&points, 2_000);
    let (bulk, _) = Delaunay::from_weighted_points(&points);
    bulk.check().unwrap();
    assert!(bulk.num_hidden() > 100, "{} hidden", bulk.num_hidden());
    assert_eq!(regular_view(&one), regular_view(&bulk));
}
