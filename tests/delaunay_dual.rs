//! Voronoi dual queries against brute force on small inputs.

mod delaunay_util;

use delaunay_remesh::delaunay::{Delaunay, TetId, VertexId, VoronoiEdge, INFINITE};
use delaunay_remesh::geom::DVec3;
use delaunay_util::*;

/// Relative tolerance of floating-point distance comparisons.
const TOL: f64 = 1e-9;

/// Sites nearest to `x`, within tolerance, in increasing order.
fn nearest_sites(dt: &Delaunay, x: DVec3) -> Vec<VertexId> {
    let n = dt.num_vertices() as VertexId;
    let best = (1..=n)
        .map(|v| dt.position(v).distance(x))
        .fold(f64::INFINITY, f64::min);
    (1..=n)
        .filter(|&v| dt.position(v).distance(x) <= best * (1.0 + TOL) + TOL)
        .collect()
}

/// `x` is equidistant to `sites` and no other site is closer.
fn assert_voronoi_point(dt: &Delaunay, x: DVec3, sites: &[VertexId]) {
    let near = nearest_sites(dt, x);
    for s in sites {
        assert!(
            near.contains(s),
            "site {s} not among nearest {near:?} of {x}"
        );
    }
}

fn small(seed: u64) -> Delaunay {
    let dt = Delaunay::from_points(&cube(seed, 120)).0;
    dt.check_brute_force().unwrap();
    dt
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn voronoi_vertices_seed_31() {
    let dt = small(31);
    for t in dt.tets().filter(|&t| !dt.is_infinite(t)) {
        assert_voronoi_point(&dt, dt.circumcenter(t), &dt.tet_vertices(t));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn voronoi_edges_seed_32() {
    let dt = small(32);
    let diameter = 4.0;
    let (mut segments, mut rays) = (0, 0);
    for t in dt.tets() {
        for i in 0..4 {
            let f = dt.facet_vertices(t, i);
            if f.contains(&INFINITE) {
                continue;
            }
            let n = dt.tet_neighbors(t)[i];
            match dt.facet_dual(t, i) {
                VoronoiEdge::Segment(a, b) => {
                    segments += 1;
                    assert_eq!((a, b), (dt.circumcenter(t), dt.circumcenter(n)));
                    assert_voronoi_point(&dt, (a + b) / 2.0, &f);
                }
                VoronoiEdge::Ray { origin, dir } => {
                    rays += 1;
                    let finite = if dt.is_infinite(t) { n } else { t };
                    assert_eq!(origin, dt.circumcenter(finite));
                    assert!((dir.length() - 1.0).abs() < 1e-12);
                    // Away from the finite tet's fourth vertex, perpendicular to the facet.
                    let [a, b, c] = f.map(|v| dt.position(v));
                    let apex = dt
                        .tet_vertices(finite)
                        .into_iter()
                        .find(|v| !f.contains(v))
                        .map(|v| dt.position(v))
                        .unwrap();
                    assert!(dir.dot(apex - a) < 0.0);
                    assert!(dir.dot(b - a).abs() < 1e-9 && dir.dot(c - a).abs() < 1e-9);
                    assert_voronoi_point(&dt, origin + dir * diameter * 10.0, &f);
                }
            }
        }
    }
    assert!(segments > 0 && rays > 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn edge_rings_seed_33() {
    let dt = small(33);
    let mut ring = Vec::new();
    let mut bounded = 0;
    for t in dt.tets() {
        let v = dt.tet_vertices(t);
        for (a, b) in [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)] {
            let (a, b) = (v[a], v[b]);
            dt.edge_ring(t, a, b, &mut ring);
            assert_eq!(ring[0], t);
            // Exactly the tets having both a and b, each once, consecutive ones adjacent.
            let mut expected: Vec<TetId> = dt
                .tets()
                .filter(|&s| dt.tet_vertices(s).contains(&a) && dt.tet_vertices(s).contains(&b))
                .collect();
            let mut got = ring.clone();
            got.sort_unstable();
            expected.sort_unstable();
            assert_eq!(got, expected);
            for k in 0..ring.len() {
                let next = ring[(k + 1) % ring.len()];
                assert!(dt.tet_neighbors(ring[k]).contains(&next));
            }
            if a == INFINITE || b == INFINITE || ring.iter().any(|&s| dt.is_infinite(s)) {
                continue;
            }
            // A bounded Voronoi facet: on the bisector of a, b, turning positively about a->b.
            bounded += 1;
            let pts: Vec<DVec3> = ring.iter().map(|&s| dt.circumcenter(s)).collect();
            let (pa, pb) = (dt.position(a), dt.position(b));
            let mut normal = DVec3::ZERO;
            for k in 0..pts.len() {
                normal += pts[k].cross(pts[(k + 1) % pts.len()]);
                assert_voronoi_point(&dt, pts[k], &[a, b]);
            }
            assert!(normal.dot(pb - pa) > 0.0);
        }
    }
    assert!(bounded > 0);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn voronoi_cells_seed_34() {
    let dt = small(34);
    let (mut tets, mut nbrs) = (Vec::new(), Vec::new());
    for v in 1..=dt.num_vertices() as VertexId {
        dt.incident_tets(v, &mut tets);
        let mut expected: Vec<TetId> = dt
            .tets()
            .filter(|&t| dt.tet_vertices(t).contains(&v))
            .collect();
        tets.sort_unstable();
        expected.sort_unstable();
        assert_eq!(tets, expected);
        dt.vertex_neighbors(v, &mut nbrs);
        let mut sharing: Vec<VertexId> = expected
            .iter()
            .flat_map(|&t| dt.tet_vertices(t))
            .filter(|&u| u != v && u != INFINITE)
            .collect();
        sharing.sort_unstable();
        sharing.dedup();
        assert_eq!(nbrs, sharing);
        // The cell's vertices are closer to v than to any other site; a neighbour's bisector
        // really bounds the cell (the circumcenters on it are equidistant).
        for &t in expected.iter().filter(|&&t| !dt.is_infinite(t)) {
            assert_voronoi_point(&dt, dt.circumcenter(t), &[v]);
        }
        let hull = expected.iter().any(|&t| dt.is_infinite(t));
        assert_eq!(dt.is_hull_vertex(v), hull);
        assert!(dt.tet_vertices(dt.vertex_tet(v)).contains(&v));
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn locate_and_nearest_seed_35() {
    let dt = Delaunay::from_points(&cube(35, 2000)).0;
    let mut r = Rng(35);
    for _ in 0..500 {
        let p = r.in_cube() * 1.2;
        let t = dt.locate(p, None);
        let vs = dt.tet_vertices(t);
        if dt.is_infinite(t) {
            // p strictly beyond the hull facet.
            let k = vs.iter().position(|&v| v == INFINITE).unwrap();
            let f = dt.facet_vertices(t, k).map(|v| dt.position(v));
            let outward = -(f[1] - f[0]).cross(f[2] - f[0]);
            assert!(outward.dot(p - f[0]) > 0.0);
        } else {
            for i in 0..4 {
                let f = dt.facet_vertices(t, i).map(|v| dt.position(v));
                assert!((f[1] - f[0]).cross(f[2] - f[0]).dot(p - f[0]) <= 1e-12);
            }
        }
        let v = dt.nearest_vertex(p, Some(dt.tets().next().unwrap()));
        let best = (1..=2000u32)
            .map(|u| dt.position(u).distance(p))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(dt.position(v).distance(p), best);
    }
}

/// A vertex with a large star (the centre of points on a sphere, about twice as many
/// tetrahedra as sphere points): a one-shot walk past the linear-scan limit (its hash set) and
/// a reused scratch both find exactly the tetrahedra holding the vertex.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn large_stars_one_shot_and_reused() {
    use delaunay_remesh::delaunay::StarScratch;
    let mut points = vec![DVec3::ZERO];
    let n = 300;
    for k in 0..n {
        // Fibonacci sphere.
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
        let phi = k as f64 * 2.399_963_229_728_653;
        let r = (1.0 - z * z).sqrt();
        points.push(DVec3::new(r * phi.cos(), r * phi.sin(), z));
    }
    let (dt, _) = Delaunay::from_points(&points);
    let mut reused = StarScratch::reused();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let mut largest = 0;
    for v in 1..=dt.num_vertices() as VertexId {
        dt.incident_tets(v, &mut a);
        dt.star_into(v, &mut reused, &mut b);
        let mut expected: Vec<TetId> = dt
            .tets()
            .filter(|&t| dt.tet_vertices(t).contains(&v))
            .collect();
        largest = largest.max(expected.len());
        expected.sort_unstable();
        a.sort_unstable();
        b.sort_unstable();
        assert_eq!(a, expected, "one-shot star of {v}");
        assert_eq!(b, expected, "reused star of {v}");
    }
    assert!(largest > 4 * delaunay_remesh::delaunay::LINEAR_LIMIT);
}
