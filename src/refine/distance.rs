//! How far the output T is from the input G: a two-sided Hausdorff distance estimate, reported
//! relative to G's bounding-box diagonal beside the other quality figures (DESIGN section 8).
//!
//! T's vertices lie on G, so `d(x, G)` for a point `x` of an output triangle is at most the
//! distance from `x` to that triangle's vertices: the BVH of G is asked only for the triangles
//! in a box of that radius around `x`. We measure at each triangle's centroid and edge
//! midpoints (T → G), and at every vertex of G towards T (G → T) with a BVH over T and the same
//! bound (the distance to the nearest output vertex). These are samples of the supremum, so the
//! figure is a lower bound of the true Hausdorff distance that is tight for meshes whose
//! triangles are small compared with their curvature.

use crate::geom::construct::point_triangle_distance;
use crate::geom::{Aabb, DVec3};
use crate::surface::{Surface, SurfaceOracle};

/// Largest distance from any of `points` to the surface of `oracle`, where `bound[i]` is a known
/// upper bound of the distance of `points[i]`.
fn max_distance(oracle: &SurfaceOracle, points: impl Iterator<Item = (DVec3, f64)>) -> f64 {
    let s = oracle.surface();
    let bvh = oracle.bvh();
    let mut worst = 0.0f64;
    for (p, bound) in points {
        let mut best = bound;
        let query = Aabb::EMPTY.include(p).expand(bound);
        bvh.for_each_in_box(
            &query,
            |_| true,
            |i| {
                let [a, b, c] = s.corners(bvh.order[i] as usize);
                best = best.min(point_triangle_distance(p, a, b, c));
            },
        );
        worst = worst.max(best);
    }
    worst
}

/// The two-sided distance estimate between G (in `oracle`) and the closed, oriented manifold
/// T, divided by G's bounding-box diagonal; `None` when T is empty.
pub fn hausdorff_relative(
    oracle: &SurfaceOracle,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Option<f64> {
    if triangles.is_empty() {
        return None;
    }
    // T → G: centroids and edge midpoints of the output triangles.
    let t_to_g = max_distance(
        oracle,
        triangles.iter().flat_map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            let r = (a - b).length().max((b - c).length()).max((c - a).length());
            [
                ((a + b + c) / 3.0, r),
                ((a + b) * 0.5, r),
                ((b + c) * 0.5, r),
                ((c + a) * 0.5, r),
            ]
        }),
    );
    // G → T: every vertex of G, bounded by the distance to the nearest output vertex found by
    // a box search in T's BVH.
    let t_surface = Surface::from_oriented_triangles(
        positions.to_vec(),
        triangles.to_vec(),
        (0..triangles.len() as u32).collect(),
        triangles.len(),
    );
    let t_oracle = SurfaceOracle::new(t_surface);
    let longest = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            (a - b).length().max((b - c).length()).max((c - a).length())
        })
        .fold(0.0f64, f64::max);
    let g = oracle.surface();
    let g_to_t = max_distance(
        &t_oracle,
        g.positions
            .iter()
            .map(|&p| (p, longest.max(f64::MIN_POSITIVE) * 2.0)),
    );
    let diag = g.bbox.diagonal();
    Some(t_to_g.max(g_to_t) / diag)
}
