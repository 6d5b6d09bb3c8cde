//! Triangulation of polygons: against the shoelace area of random concave (star-shaped)
//! polygons placed in random planes, and the concave quad that defeats the shorter diagonal.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::triangulate::{newell_normal, triangulate_polygon};

fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn uniform(state: &mut u64) -> f64 {
    (splitmix(state) >> 11) as f64 / (1u64 << 53) as f64
}

/// Area of a counter-clockwise simple polygon (shoelace formula).
fn shoelace(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (p, q) = (points[i], points[(i + 1) % n]);
            p[0] * q[1] - p[1] * q[0]
        })
        .sum::<f64>()
        / 2.0
}

/// Checks that `triangles` tile the polygon `face`: `n - 2` of them, all turning like the
/// polygon (normal along its Newell normal) and adding up to its area. Triangles with one
/// orientation whose areas add up to the polygon's cannot overlap, so together they cover it.
fn assert_tiles(positions: &[DVec3], corners: &[u32], area: f64, triangles: &[[u32; 3]]) {
    assert_eq!(triangles.len(), corners.len() - 2);
    let face: std::collections::HashSet<u32> = corners.iter().copied().collect();
    let normal = newell_normal(positions, corners).normalize();
    let mut total = 0.0;
    for &[a, b, c] in triangles {
        assert!([a, b, c].iter().all(|v| face.contains(v)), "{a} {b} {c}");
        let (pa, pb, pc) = (
            positions[a as usize],
            positions[b as usize],
            positions[c as usize],
        );
        let n = (pb - pa).cross(pc - pa);
        assert!(n.dot(normal) > 0.0, "triangle {a} {b} {c} is folded over");
        total += n.length() / 2.0;
    }
    assert!(
        (total - area).abs() <= 1e-9 * area,
        "area {total} vs {area}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_star_polygons_in_random_planes_are_tiled_seed_3() {
    let mut s = 3u64;
    let (mut fan_would_fold, mut cases) = (0, 0);
    for _ in 0..300 {
        let n = 5 + (splitmix(&mut s) % 40) as usize;
        // Star-shaped around the origin: sorted angles, random radii (concave in general).
        let mut angles: Vec<f64> = (0..n)
            .map(|_| uniform(&mut s) * std::f64::consts::TAU)
            .collect();
        angles.sort_by(f64::total_cmp);
        // Gaps below pi keep the origin inside: the polygon is simple and counter-clockwise.
        let gap = |i: usize| (angles[(i + 1) % n] - angles[i]).rem_euclid(std::f64::consts::TAU);
        if (0..n).any(|i| gap(i) >= 3.0) {
            continue;
        }
        let points: Vec<[f64; 2]> = angles
            .iter()
            .map(|&t| {
                let r = 0.2 + uniform(&mut s);
                [r * t.cos(), r * t.sin()]
            })
            .collect();
        let area = shoelace(&points);
        // A random plane: orthonormal u, v and an offset far from the origin.
        let mut dir = || DVec3::new(uniform(&mut s), uniform(&mut s), uniform(&mut s)) - 0.5;
        let normal = dir().normalize();
        let u = normal.any_orthonormal_vector();
        let v = normal.cross(u);
        let offset = dir() * 1000.0;
        let positions: Vec<DVec3> = points
            .iter()
            .map(|p| offset + u * p[0] + v * p[1])
            .collect();
        let face: Vec<u32> = (0..n as u32).collect();
        let mut triangles = Vec::new();
        triangulate_polygon(&positions, &face, &mut triangles);
        assert_tiles(&positions, &face, area, &triangles);
        let fan_folds = (1..n - 1).any(|k| shoelace(&[points[0], points[k], points[k + 1]]) <= 0.0);
        fan_would_fold += usize::from(fan_folds);
        cases += 1;
    }
    assert!(cases > 200, "{cases}");
    // The cases are concave enough that a plain fan fails on many of them.
    assert!(fan_would_fold > 100, "{fan_would_fold}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn concave_quad_takes_the_diagonal_inside() {
    // A notch cut into the top of a tall triangle: the short diagonal a-c runs outside.
    let points = [[-0.1, 0.0], [0.0, -2.0], [0.1, 0.0], [0.0, -1.0]];
    let positions: Vec<DVec3> = points.iter().map(|p| DVec3::new(p[0], p[1], 0.0)).collect();
    let mut triangles = Vec::new();
    triangulate_polygon(&positions, &[0, 1, 2, 3], &mut triangles);
    assert_tiles(&positions, &[0, 1, 2, 3], shoelace(&points), &triangles);
    // A convex quad takes the shorter diagonal.
    let square = [
        DVec3::ZERO,
        DVec3::X * 3.0,
        DVec3::new(3.0, 1.0, 0.0),
        DVec3::Y,
    ];
    let mut triangles = Vec::new();
    triangulate_polygon(&square, &[0, 1, 2, 3], &mut triangles);
    let uses_bd = triangles.iter().all(|t| t.contains(&1) && t.contains(&3));
    let uses_ac = triangles.iter().all(|t| t.contains(&0) && t.contains(&2));
    assert!(uses_bd || uses_ac);
    let (ac, bd) = (square[0].distance(square[2]), square[1].distance(square[3]));
    assert_eq!(uses_ac, ac <= bd, "{triangles:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn large_polygons_are_tiled() {
    // A 20000-corner cylinder cap and a 4000-corner star with every other corner reflex.
    for (n, inner) in [(20_000usize, 1.0), (4_000, 0.6)] {
        let points: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let t = i as f64 / n as f64 * std::f64::consts::TAU;
                let r = if i % 2 == 1 { inner } else { 1.0 };
                [r * t.cos(), r * t.sin()]
            })
            .collect();
        let positions: Vec<DVec3> = points.iter().map(|p| DVec3::new(p[0], 5.0, p[1])).collect();
        let face: Vec<u32> = (0..n as u32).collect();
        let mut triangles = Vec::new();
        triangulate_polygon(&positions, &face, &mut triangles);
        assert_tiles(&positions, &face, shoelace(&points), &triangles);
    }
}
