//! Building tetrahedralizations of random and degenerate point sets, one by one and in bulk;
//! the validator after every batch, the brute-force empty-sphere test on small sets.

mod delaunay_util;

use delaunay_remesh::delaunay::{Delaunay, InsertError, MAX_COORDINATE};
use delaunay_remesh::geom::DVec3;
use delaunay_util::*;

/// Bulk and one-by-one builds of `points`: both valid (brute force when `brute`), with the
/// same tetrahedra (the perturbation does not depend on the insertion order).
fn build_both_ways(points: &[DVec3], batch: usize, brute: bool) -> Delaunay {
    let (one, ids) = build_one_by_one(points, batch);
    let (bulk, results) = Delaunay::from_points(points);
    bulk.check().unwrap();
    if brute {
        one.check_brute_force().unwrap();
        bulk.check_brute_force().unwrap();
    }
    let inserted = ids.iter().filter(|i| i.is_some()).count();
    assert_eq!(one.num_vertices(), inserted);
    assert_eq!(
        bulk.num_vertices(),
        results.iter().filter(|r| r.is_ok()).count()
    );
    assert_eq!(geometric_tets(&one), geometric_tets(&bulk));
    assert!(one.num_finite_tets() > 0);
    bulk
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_cube_seed_1() {
    build_both_ways(&cube(1, 300), 25, true);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_cube_large_seed_2() {
    let points = cube(2, 20_000);
    let dt = build_both_ways(&points, 5000, false);
    assert_eq!(dt.num_vertices(), 20_000);
    // About 6.5 tets per vertex for uniform random points.
    let ratio = dt.num_finite_tets() as f64 / 20_000.0;
    assert!((6.0..7.0).contains(&ratio), "{ratio}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_sphere_seed_3() {
    let mut r = Rng(3);
    // Nearly cospherical points drive every in-sphere test to exact arithmetic: the brute
    // force runs on a small set only.
    let points: Vec<DVec3> = (0..120).map(|_| r.on_sphere()).collect();
    let dt = build_both_ways(&points, 10, true);
    assert!((1..=120).all(|v| dt.is_hull_vertex(v)));
    let points: Vec<DVec3> = (0..3000).map(|_| r.on_sphere()).collect();
    let dt = build_both_ways(&points, 500, false);
    assert!((1..=3000).all(|v| dt.is_hull_vertex(v)));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn lattice_5_seed_4() {
    let dt = build_both_ways(&lattice(4, 5), 10, true);
    // The cube of side 4 has volume 64; the tets tile it exactly.
    let volume: f64 = dt
        .tets()
        .filter(|&t| !dt.is_infinite(t))
        .map(|t| {
            let [a, b, c, d] = dt.tet_vertices(t).map(|v| dt.position(v));
            (a - d).dot((b - d).cross(c - d)) / 6.0
        })
        .sum();
    assert!((volume - 64.0).abs() < 1e-9, "{volume}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn lattice_9_seed_5() {
    build_both_ways(&lattice(5, 9), 100, false);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cospherical_seed_6() {
    let mut points = cospherical(6);
    points.push(DVec3::ZERO);
    build_both_ways(&points, 5, true);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cube_corners_seed_7() {
    let mut points: Vec<DVec3> = (0..8)
        .map(|i| DVec3::new((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2 & 1) as f64))
        .collect();
    Rng(7).shuffle(&mut points);
    let dt = build_both_ways(&points, 1, true);
    assert_eq!(dt.num_vertices(), 8);
    // A cube splits into 5 or 6 tets; the hull has 12 triangles.
    assert!((5..=6).contains(&dt.num_finite_tets()));
    assert_eq!(dt.num_tets() - dt.num_finite_tets(), 12);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn few_planes_seed_8() {
    build_both_ways(&planes(8, 400, 3), 40, true);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn clustered_seed_9() {
    build_both_ways(&clustered(9, 150), 15, true);
    build_both_ways(&clustered(9, 3000), 500, false);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn duplicates_are_reported_seed_10() {
    let base = cube(10, 100);
    let mut points = base.clone();
    let mut r = Rng(10);
    for _ in 0..50 {
        points.push(base[r.below(base.len())]);
    }
    points.push(DVec3::new(-0.0, 0.5, 0.5));
    points.push(DVec3::new(0.0, 0.5, 0.5));
    r.shuffle(&mut points);
    let (dt, results) = Delaunay::from_points(&points);
    dt.check_brute_force().unwrap();
    assert_eq!(dt.num_vertices(), 101);
    for (p, res) in points.iter().zip(&results) {
        match res {
            Ok(v) => assert_eq!(dt.position(*v), *p),
            Err(InsertError::Duplicate(v)) => assert_eq!(dt.position(*v), *p),
            Err(e) => panic!("unexpected {e}"),
        }
    }
    // One by one, the duplicates name the earlier vertex.
    let mut one = Delaunay::new();
    for &p in &points {
        match one.insert(p, None) {
            Ok(r) => assert_eq!(one.position(r.vertex), p),
            Err(InsertError::Duplicate(v)) => assert_eq!(one.position(v), p),
            Err(e) => panic!("unexpected {e}"),
        }
    }
    one.check_brute_force().unwrap();
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn non_finite_points_are_rejected() {
    let mut points = cube(11, 20);
    points.insert(3, DVec3::new(f64::NAN, 0.0, 0.0));
    points.push(DVec3::new(0.0, f64::INFINITY, 0.0));
    let (dt, results) = Delaunay::from_points(&points);
    assert_eq!(results[3], Err(InsertError::NonFinite));
    assert_eq!(results[21], Err(InsertError::NonFinite));
    assert_eq!(dt.num_vertices(), 20);
    dt.check_brute_force().unwrap();
    let mut one = Delaunay::new();
    assert_eq!(
        one.insert(DVec3::NAN, None).err(),
        Some(InsertError::NonFinite)
    );
    assert_eq!(one.num_vertices(), 0);
    // Beyond the range where the predicates are exact, before and after the set is 3D.
    let huge = DVec3::new(0.0, 2.0 * MAX_COORDINATE, 0.0);
    assert_eq!(one.insert(huge, None).err(), Some(InsertError::NonFinite));
    let mut dt = dt;
    assert_eq!(dt.insert(huge, None).err(), Some(InsertError::NonFinite));
    let edge = DVec3::new(MAX_COORDINATE, -MAX_COORDINATE, MAX_COORDINATE);
    assert!(dt.insert(edge, None).is_ok());
    dt.check_brute_force().unwrap();
    assert!(InsertError::NonFinite.to_string().contains("finite"));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn flat_start_collinear_then_coplanar_seed_12() {
    // Ten collinear points, then ten coplanar ones, then the rest in 3D.
    let mut r = Rng(12);
    let mut points: Vec<DVec3> = (0..10).map(|i| DVec3::new(i as f64, 0.0, 0.0)).collect();
    points.extend((0..10).map(|_| DVec3::new(r.unit() * 9.0, r.unit() * 9.0, 0.0)));
    points.push(DVec3::new(0.0, 0.0, 0.0)); // duplicate while still flat
    points.extend(cube(12, 50).into_iter().map(|p| p * 5.0));
    let mut dt = Delaunay::new();
    for (i, &p) in points.iter().enumerate() {
        let before = dt.num_vertices();
        match dt.insert(p, None) {
            Ok(rep) => {
                assert_eq!(rep.vertex as usize, before + 1);
                if dt.is_3d() && !rep.created.is_empty() && rep.removed.is_empty() && i == 20 {
                    // The insertion that built the tetrahedra reports all of them.
                    assert_eq!(rep.created.len(), dt.num_tets());
                    assert_eq!(rep.boundary.len(), dt.num_vertices() - 1);
                }
            }
            Err(InsertError::Duplicate(v)) => assert_eq!((i, v), (20, 1)),
            Err(e) => panic!("{e}"),
        }
        dt.check().unwrap();
        assert_eq!(dt.is_3d(), i >= 21, "point {i}");
    }
    dt.check_brute_force().unwrap();
    assert_eq!(dt.num_vertices(), 70);
    let (bulk, _) = Delaunay::from_points(&points);
    bulk.check_brute_force().unwrap();
    assert_eq!(geometric_tets(&bulk), geometric_tets(&dt));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn coplanar_only_stays_flat() {
    let points: Vec<DVec3> = (0..30)
        .map(|i| DVec3::new((i % 6) as f64, (i / 6) as f64, 0.0))
        .collect();
    let (dt, results) = Delaunay::from_points(&points);
    assert!(results.iter().all(|r| r.is_ok()));
    assert!(!dt.is_3d());
    assert_eq!(dt.num_tets(), 0);
    dt.check().unwrap();
    let v = dt.nearest_vertex(DVec3::new(2.1, 3.2, 1.0), None);
    assert_eq!(dt.position(v), DVec3::new(2.0, 3.0, 0.0));
}

/// `insert_apart` refuses exactly the points within the minimum distance of a vertex (by brute
/// force over all vertices), names such a vertex, and leaves the tetrahedralization as it was;
/// the others are inserted as by `insert_into`.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn insert_apart_refuses_exactly_the_close_points_seed_57() {
    use delaunay_remesh::delaunay::Insertion;
    let mut rng = Rng(58);
    let mut dt = Delaunay::from_points(&cube(57, 200)).0;
    let mut out = Insertion::default();
    let (mut refused, mut accepted) = (0, 0);
    for k in 0..400 {
        let d = 0.05;
        // Half the queries next to a vertex (within or beyond d), half anywhere.
        let p = if k % 2 == 0 {
            let v = 1 + rng.below(dt.num_vertices()) as u32;
            dt.position(v) + rng.on_sphere() * d * (0.2 + 1.6 * rng.unit())
        } else {
            rng.in_cube()
        };
        let nearest = (1..=dt.num_vertices() as u32)
            .map(|v| dt.position(v).distance_squared(p))
            .fold(f64::INFINITY, f64::min);
        let (vertices, tets) = (dt.num_vertices(), dt.num_tets());
        match dt.insert_apart(p, None, d, &mut out) {
            Ok(()) => {
                assert!(nearest > d * d, "{p} accepted within {d}");
                assert_eq!(dt.position(out.vertex), p);
                accepted += 1;
            }
            Err(InsertError::TooClose(v) | InsertError::Duplicate(v)) => {
                assert!(nearest <= d * d, "{p} refused beyond {d}");
                assert!(dt.position(v).distance_squared(p) <= d * d);
                assert_eq!((dt.num_vertices(), dt.num_tets()), (vertices, tets));
                refused += 1;
            }
            Err(e) => panic!("unexpected {e}"),
        }
        if k % 50 == 0 {
            dt.check_brute_force().unwrap();
        }
    }
    dt.check_brute_force().unwrap();
    assert!(
        refused > 50 && accepted > 50,
        "{refused} refused, {accepted} accepted"
    );
}
