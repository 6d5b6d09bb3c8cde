//! How far the output T is from the input G: a two-sided Hausdorff distance estimate, reported
//! relative to G's bounding-box diagonal beside the other quality figures (DESIGN section 8).
//!
//! We measure at each triangle's centroid and each edge's midpoint (T → G), and at every vertex of G
//! towards T (G → T, with a BVH over T). Each distance is one nearest-triangle query of a BVH
//! (`Bvh::nearest`, branch and bound), seeded with the distance to the triangle that was
//! nearest to the previous point (consecutive points are neighbours on their surface) and, for
//! T → G, to the triangles of G that contain the output triangle's vertices: the seed is tight
//! and a query visits `O(log n)` nodes. Only the maximum is wanted, so a point whose seed
//! (an upper bound of its distance) is not above the maximum so far is not searched at all
//! (the G → T pass starts from the T → G maximum): most points are decided by their three or
//! four seed distances (see `distance_to` for why the maximum is bit for bit the same). The
//! whole estimate costs
//! `O((|G| + |T|) log)`, with no search box sized by the longest edge anywhere. The points go
//! in chunks of 2,048, each chunk's seed chain starting afresh (natively with the `parallel`
//! feature the chunks run on the thread pool; the maximum is the same either way). These are
//! samples of the supremum, so the figure is a lower bound of the true Hausdorff distance that is tight
//! for meshes whose triangles are small compared with their curvature.

use crate::geom::construct::point_triangle_distance;
use crate::geom::DVec3;
use crate::surface::{Surface, SurfaceOracle};

/// Points per chunk of [`max_distance`]: each chunk's first search starts without a seed from
/// a previous point, in the serial and the parallel path alike, so both give the same value.
const CHUNK: usize = 2048;

/// Largest distance from any of `points` to the surface of `oracle`, where each point comes
/// with a known upper bound of its distance and up to three triangles of `oracle` near it
/// (`u32::MAX` for none) whose distances tighten that bound before the search. The points
/// are taken in chunks of [`CHUNK`], each seeded by its own previous point; natively with the
/// `parallel` feature the chunks run on the thread pool, and their maxima are combined in
/// chunk order (the maximum of the same numbers either way). The maximum starts at `floor`
/// (the result is `max(floor, the largest distance)`), so that the points that cannot raise
/// it are not searched ([`distance_to`]).
fn max_distance(oracle: &SurfaceOracle, points: &[(DVec3, f64, [u32; 3])], floor: f64) -> f64 {
    let chunk = |part: &[(DVec3, f64, [u32; 3])]| {
        let mut previous = None;
        part.iter().fold(floor, |worst, &(p, bound, near)| {
            worst.max(distance_to(oracle, p, bound, near, worst, &mut previous))
        })
    };
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    let maxima: Vec<f64> = {
        use rayon::prelude::*;
        points.par_chunks(CHUNK).map(chunk).collect()
    };
    #[cfg(not(all(feature = "parallel", not(target_arch = "wasm32"))))]
    let maxima: Vec<f64> = points.chunks(CHUNK).map(chunk).collect();
    maxima.into_iter().fold(floor, f64::max)
}

/// The distance from `p` to the surface of `oracle` (one point of [`max_distance`]), or an
/// upper bound of it not above `worst` (the maximum so far, which it then cannot raise: only
/// the maximum is wanted, so the search is skipped); `previous` is the leaf of the last
/// searched point's nearest triangle, a seed, updated to this point's. The value returned by
/// a search is `min(bound, exact distance)` whatever the seed (the branch and bound is exact
/// below its seed, and every seed but `bound` is the distance to a triangle), so skipping
/// points, which changes later seeds, leaves the maximum bit for bit the same. Never
/// inlined: in wasm, V8 moves a function to optimised code only between calls, so the search
/// inlined into the once-called estimate ran in the baseline compiler's code for a whole first
/// run (0.4–0.6 of native for this step instead of 0.65–0.8).
#[inline(never)]
fn distance_to(
    oracle: &SurfaceOracle,
    p: DVec3,
    bound: f64,
    near: [u32; 3],
    worst: f64,
    previous: &mut Option<usize>,
) -> f64 {
    let bvh = oracle.bvh();
    let s = oracle.surface();
    let distance = |i: usize| {
        let [a, b, c] = bvh.leaf_corners[i];
        point_triangle_distance(p, a, b, c)
    };
    let mut seed = previous.map_or(bound, |i| distance(i).min(bound));
    for t in near.into_iter().filter(|&t| t != u32::MAX) {
        let [a, b, c] = s.corners(t as usize);
        seed = seed.min(point_triangle_distance(p, a, b, c));
    }
    if seed <= worst {
        return seed;
    }
    match bvh.nearest(p, seed, distance) {
        Some((d, i)) => {
            *previous = Some(i);
            d
        }
        None => seed,
    }
}

/// The two-sided distance estimate between G (in `oracle`) and the oriented manifold T
/// (closed, or open when G is: feature protection), divided by G's bounding-box diagonal;
/// `None` when T is empty. On an open T the midpoints of boundary edges running `u > w` in
/// their one triangle are not sampled (the estimate stays a lower bound).
/// `vertex_triangle[v]` is a triangle of G containing output vertex `v` (the triangles of a
/// point's triangle's vertices seed its search towards G).
pub fn hausdorff_relative(
    oracle: &SurfaceOracle,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    vertex_triangle: &[u32],
) -> Option<f64> {
    if triangles.is_empty() {
        return None;
    }
    // T → G: centroids and edge midpoints of the output triangles; each edge once (T is a
    // closed oriented manifold, so an edge `(u, w)` with `u < w` occurs in exactly one of its
    // two triangles in that direction). The bounds are distances to vertices, which lie on G.
    let t_points: Vec<(DVec3, f64, [u32; 3])> = triangles
        .iter()
        .flat_map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let r = (a - b).length().max((b - c).length()).max((c - a).length());
            let mid = |k: usize| {
                let (u, w) = (t[k], t[(k + 1) % 3]);
                let (p, q) = (positions[u as usize], positions[w as usize]);
                let near = [
                    vertex_triangle[u as usize],
                    vertex_triangle[w as usize],
                    u32::MAX,
                ];
                (u < w).then(|| ((p + q) * 0.5, (p - q).length() * 0.5, near))
            };
            let near = t.map(|v| vertex_triangle[v as usize]);
            std::iter::once(((a + b + c) / 3.0, r, near)).chain((0..3).filter_map(mid))
        })
        .collect();
    let t_to_g = max_distance(oracle, &t_points, 0.0);
    // G → T: every vertex of G, bounded by the distance to the nearest output vertex found by
    // a box search in T's BVH.
    let t_surface = Surface::from_oriented_triangles(
        positions.to_vec(),
        triangles.to_vec(),
        (0..triangles.len() as u32).collect(),
        triangles.len(),
    );
    let t_oracle = SurfaceOracle::new(t_surface);
    let g = oracle.surface();
    let g_points: Vec<(DVec3, f64, [u32; 3])> = g
        .positions
        .iter()
        .map(|&p| (p, f64::INFINITY, [u32::MAX; 3]))
        .collect();
    // Started at the T → G maximum: only the larger of the two is reported.
    let g_to_t = max_distance(&t_oracle, &g_points, t_to_g);
    let diag = g.bbox.diagonal();
    Some(t_to_g.max(g_to_t) / diag)
}
