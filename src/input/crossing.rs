//! Self-intersection of a triangle soup, decided with exact predicates on a bounding-volume
//! hierarchy self-join.
//!
//! The paper's guarantees (Dey–Li–Ray, section 2: G is a compact 2-manifold *embedded* in R³;
//! Theorem 1's topological ball property) need a surface that does not cross or touch itself:
//! where it does, restricted Voronoi cells meet two sheets, refinement runs to the size floor
//! and the output is not a manifold. So such inputs are refused up front.
//!
//! **Pairs.** The triangles' boxes (exact minima and maxima of their corners, so no rounding
//! can cull a touching pair) go into a linear BVH (triangles sorted along a Morton curve of
//! their box centres, each range split at its middle, boxes filled in from the leaves up; the
//! ids and corners copied in leaf order); a self-join of the tree
//! (node pairs whose boxes overlap, descending the larger) yields every pair of triangles whose
//! boxes overlap. A [`Budget`] bounds the number of pairs examined, so that a pathological
//! input (every box overlapping every other) cannot take quadratic time.
//!
//! **The exact test** treats triangles as closed sets and asks whether they meet anywhere
//! other than in the vertices and edges they share by index:
//! * three shared vertices: the same triangle twice — they meet;
//! * a shared edge `ab` with opposite corners `c`, `d`: they meet elsewhere only when
//!   `orient3d(a, b, c, d) = 0` and `c`, `d` lie on the same side of `ab` (a fold);
//! * a shared vertex `v`, triangles `vab` and `vcd`: when `a`, `b` lie strictly on one side
//!   of the plane of `vcd`, `vab` meets that plane in `v` only (the usual case, two
//!   `orient3d`), and likewise when `c`, `d` lie strictly on one side of the plane of `vab`
//!   (two more, where the surface bends both ways); otherwise they meet elsewhere if and only if the
//!   segment `ab` meets `vcd` or `cd` meets `vab` (the intersection of two convex sets through
//!   `v` is a convex set through `v`; its far end lies on one triangle's boundary away from
//!   `v`, so on an opposite edge, or on an edge through `v` that then reaches the other's
//!   opposite edge or ends at a corner on it);
//! * no shared vertex: two closed triangles meet if and only if an edge of one meets the other
//!   (Möller, *A fast triangle–triangle intersection test*, 1997), after a plane-side reject.
//!
//! A segment `pq` meets triangle `abc` when `p`, `q` are not strictly on one side of its plane
//! and the line `pq` passes through the closed triangle (the three `orient3d(p, q, ·, ·)` of
//! its edges do not disagree); when both lie in the plane, the test is done in 2D with
//! `orient2d` in a coordinate projection where the triangle is not degenerate. Every decision
//! is an exact sign of `orient3d` (its filtered form, which defers to the exact predicate
//! whenever the floating-point value is not certain) or `orient2d` (`geom::predicates`).

use crate::geom::predicates::{orient2d, orient3d_filtered as orient3d, Sign};
use crate::geom::{Aabb, DVec3};

/// The most triangles in a leaf of the self-join tree.
const LEAF: usize = 4;

/// Bound on the work of the search, in pairs of triangles whose boxes overlap.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    /// Pairs examined before giving up when no crossing has been found.
    pub pairs: u64,
    /// Crossing pairs recorded before stopping (the count is then a lower bound).
    pub crossings: usize,
}

impl Budget {
    /// The default for `n` triangles: `32 n + 2²²` pairs, 10,000 crossings. Closed meshes
    /// have 6–8 overlapping pairs per triangle (`mc_genus2`: 7.3; a 300k-triangle torus: 6.4);
    /// a fan of `k` slivers round one vertex (a cylinder cap as exported) has `k²/2`, so fans
    /// of up to about 2,900 slivers fit the constant term.
    pub fn for_triangles(n: usize) -> Budget {
        Budget {
            pairs: 32 * n as u64 + (1 << 22),
            crossings: 10_000,
        }
    }
}

/// What the search found.
#[derive(Clone, Debug, Default)]
pub struct Crossings {
    /// Crossing pairs of triangles `(t, u)` with `t < u`, in the order found.
    pub pairs: Vec<(u32, u32)>,
    /// True when a budget stopped the search (more crossings may exist).
    pub stopped: bool,
    /// Pairs of overlapping boxes examined.
    pub examined: u64,
}

/// Every pair of triangles of `triangles` (ids into `positions`) that meet away from their
/// shared vertices and edges, within `budget` (see the module docs).
///
/// The self-join is a depth-first search over pairs of nodes. Natively with the `parallel`
/// feature, its first levels, down to the pairs that hold at most `TASK` triangles between
/// them (and every leaf pair met on the way), are expanded first, in the search's own order,
/// into a list of tasks, searched on the thread pool, each with its own findings,
/// concatenated in task order. That is the same search, event for event (a depth-first
/// search finishes everything below a popped pair before it pops the pair under it): the
/// same pairs in the same order and the same count, unless a budget could have stopped the
/// search, in which case it is run again serially (a shared count makes the pool give up
/// once the budget is spent, so that costs at most the budget twice).
pub fn find_crossings(positions: &[DVec3], triangles: &[[u32; 3]], budget: Budget) -> Crossings {
    let tree = Tree::build(positions, triangles);
    if tree.nodes.is_empty() {
        return Crossings::default();
    }
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    if let Some(found) = tree.search_parallel(&tree.tasks(), budget) {
        return found;
    }
    let mut out = Crossings::default();
    out.stopped = tree.search((0, 0), budget, &mut out, || false);
    out
}

/// The most triangles in the two nodes of a pair that [`Tree::tasks`] leaves to one task.
/// (The tasks serve the thread pool; serially, and in wasm, the search runs from the root.)
#[cfg_attr(
    not(all(feature = "parallel", not(target_arch = "wasm32"))),
    allow(dead_code)
)]
const TASK: u32 = 2048;

#[derive(Clone, Copy)]
struct Node {
    bbox: Aabb,
    /// Internal: first child (the second follows). Leaf: first slot in `order`.
    first: u32,
    /// Leaf: number of triangles; internal: 0.
    count: u32,
}

/// A BVH over triangle boxes: the triangles sorted along a Morton curve of their box centres,
/// each node's range split at its middle (a linear BVH; no median selection), boxes filled in
/// from the leaves up. The triangles' ids and corners are copied in leaf order, so the tests
/// of a leaf pair read consecutive memory.
struct Tree {
    nodes: Vec<Node>,
    /// Triangles under each node.
    #[cfg_attr(
        not(all(feature = "parallel", not(target_arch = "wasm32"))),
        allow(dead_code)
    )]
    size: Vec<u32>,
    /// Triangle ids in leaf order.
    order: Vec<u32>,
    /// Box of `order[i]`.
    boxes: Vec<Aabb>,
    /// Vertex ids of `order[i]`.
    tris: Vec<[u32; 3]>,
    /// Corners of `order[i]`.
    corners: Vec<[DVec3; 3]>,
}

/// Spreads the low 21 bits of `x` to every third bit (Morton interleave).
fn spread3(x: u64) -> u64 {
    let mut x = x & 0x1f_ffff;
    x = (x | x << 32) & 0x1f_0000_0000_ffff;
    x = (x | x << 16) & 0x1f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    (x | x << 2) & 0x1249_2492_4924_9249
}

impl Tree {
    fn build(positions: &[DVec3], triangles: &[[u32; 3]]) -> Tree {
        let box_of = |t: &[u32; 3]| Aabb::from_points(t.map(|v| positions[v as usize]));
        let all: Vec<Aabb> = triangles.iter().map(box_of).collect();
        let span = all
            .iter()
            .fold(Aabb::EMPTY, |b, x| b.include(0.5 * (x.min + x.max)));
        let scale = (span.max - span.min).max_element();
        let cells = ((1u64 << 21) - 1) as f64;
        let key = |b: &Aabb| {
            let c = (0.5 * (b.min + b.max) - span.min) / scale * cells;
            let q = |x: f64| {
                if x.is_finite() {
                    x.clamp(0.0, cells) as u64
                } else {
                    0
                }
            };
            spread3(q(c.x)) | spread3(q(c.y)) << 1 | spread3(q(c.z)) << 2
        };
        let mut keyed: Vec<(u64, u32)> = all
            .iter()
            .enumerate()
            .map(|(t, b)| (key(b), t as u32))
            .collect();
        keyed.sort_unstable();
        let order: Vec<u32> = keyed.into_iter().map(|(_, t)| t).collect();
        let boxes: Vec<Aabb> = order.iter().map(|&t| all[t as usize]).collect();
        let mut nodes = Vec::new();
        let mut size = Vec::new();
        if !order.is_empty() {
            let blank = Node {
                bbox: Aabb::EMPTY,
                first: 0,
                count: 0,
            };
            nodes.push(blank);
            // (node, lo, hi) in creation order: a parent comes before its children.
            let mut ranges = vec![(0usize, 0usize, order.len())];
            size.push(order.len() as u32);
            let mut next = 0;
            while next < ranges.len() {
                let (node, lo, hi) = ranges[next];
                next += 1;
                if hi - lo <= LEAF {
                    nodes[node].first = lo as u32;
                    nodes[node].count = (hi - lo) as u32;
                    continue;
                }
                let mid = lo + (hi - lo) / 2;
                let first = nodes.len();
                nodes[node].first = first as u32;
                nodes.extend([blank, blank]);
                size.extend([(mid - lo) as u32, (hi - mid) as u32]);
                ranges.push((first, lo, mid));
                ranges.push((first + 1, mid, hi));
            }
            for &(node, lo, hi) in ranges.iter().rev() {
                let n = nodes[node];
                nodes[node].bbox = if n.count > 0 {
                    boxes[lo..hi].iter().fold(Aabb::EMPTY, |b, &x| b.union(x))
                } else {
                    let (l, r) = (nodes[n.first as usize], nodes[n.first as usize + 1]);
                    l.bbox.union(r.bbox)
                };
            }
        }
        let tris: Vec<[u32; 3]> = order.iter().map(|&t| triangles[t as usize]).collect();
        let corners = tris
            .iter()
            .map(|t| t.map(|v| positions[v as usize]))
            .collect();
        Tree {
            nodes,
            size,
            order,
            boxes,
            tris,
            corners,
        }
    }

    /// The pairs a node pair `(a, b)` expands to in the self-join (pushed in this order, so
    /// popped in reverse), or `None` for a pair whose search ends here (a leaf pair, or boxes
    /// apart).
    #[cfg_attr(
        not(all(feature = "parallel", not(target_arch = "wasm32"))),
        allow(dead_code)
    )]
    fn children(&self, a: u32, b: u32) -> Option<([(u32, u32); 3], usize)> {
        let (na, nb) = (self.nodes[a as usize], self.nodes[b as usize]);
        if a == b {
            let (l, r) = (na.first, na.first + 1);
            return (na.count == 0).then_some(([(l, l), (r, r), (l, r)], 3));
        }
        if !na.bbox.overlaps(&nb.bbox) {
            return None;
        }
        let split_a = [(na.first, b), (na.first + 1, b), (0, 0)];
        let split_b = [(a, nb.first), (a, nb.first + 1), (0, 0)];
        match (na.count > 0, nb.count > 0) {
            (true, true) => None,
            (false, true) => Some((split_a, 2)),
            (true, false) => Some((split_b, 2)),
            (false, false) => {
                if na.bbox.diagonal() >= nb.bbox.diagonal() {
                    Some((split_a, 2))
                } else {
                    Some((split_b, 2))
                }
            }
        }
    }

    /// The tasks of [`find_crossings`]: the node pairs of the self-join's first levels that
    /// hold at most [`TASK`] triangles, or end the search, in the order the depth-first search
    /// pops them.
    #[cfg_attr(
        not(all(feature = "parallel", not(target_arch = "wasm32"))),
        allow(dead_code)
    )]
    fn tasks(&self) -> Vec<(u32, u32)> {
        let mut tasks = Vec::new();
        let mut stack = vec![(0u32, 0u32)];
        while let Some((a, b)) = stack.pop() {
            let small = self.size[a as usize] + if a == b { 0 } else { self.size[b as usize] };
            match self.children(a, b) {
                Some((pairs, k)) if small > TASK => stack.extend_from_slice(&pairs[..k]),
                _ => tasks.push((a, b)),
            }
        }
        tasks
    }

    /// The self-join below the node pair `start`, adding to `out`; true when `budget` stops
    /// it (checked after every pair, as the whole search would) or `give_up()` says so.
    fn search(
        &self,
        start: (u32, u32),
        budget: Budget,
        out: &mut Crossings,
        give_up: impl Fn() -> bool,
    ) -> bool {
        let mut stack = vec![start];
        while let Some((a, b)) = stack.pop() {
            let (na, nb) = (self.nodes[a as usize], self.nodes[b as usize]);
            if a == b {
                if na.count > 0 {
                    let range = na.first as usize..(na.first + na.count) as usize;
                    for i in range.clone() {
                        for j in i + 1..range.end {
                            self.test(i, j, out);
                        }
                    }
                } else {
                    let (l, r) = (na.first, na.first + 1);
                    stack.extend([(l, l), (r, r), (l, r)]);
                }
            } else if na.bbox.overlaps(&nb.bbox) {
                match (na.count > 0, nb.count > 0) {
                    (true, true) => {
                        for i in na.first..na.first + na.count {
                            if !self.boxes[i as usize].overlaps(&nb.bbox) {
                                continue;
                            }
                            for j in nb.first..nb.first + nb.count {
                                self.test(i as usize, j as usize, out);
                            }
                        }
                    }
                    (false, true) => stack.extend([(na.first, b), (na.first + 1, b)]),
                    (true, false) => stack.extend([(a, nb.first), (a, nb.first + 1)]),
                    (false, false) => {
                        if na.bbox.diagonal() >= nb.bbox.diagonal() {
                            stack.extend([(na.first, b), (na.first + 1, b)]);
                        } else {
                            stack.extend([(a, nb.first), (a, nb.first + 1)]);
                        }
                    }
                }
            }
            let over_pairs = out.examined > budget.pairs && out.pairs.is_empty();
            if over_pairs || out.pairs.len() >= budget.crossings || give_up() {
                return true;
            }
        }
        false
    }

    /// [`find_crossings`] on the thread pool; `None` when a budget could have stopped the
    /// serial search (run it then, for the same answer).
    #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
    fn search_parallel(&self, tasks: &[(u32, u32)], budget: Budget) -> Option<Crossings> {
        use rayon::prelude::*;
        use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};
        let (spent, quit) = (AtomicU64::new(0), AtomicBool::new(false));
        let parts: Vec<Crossings> = tasks
            .par_iter()
            .map(|&task| {
                let mut part = Crossings::default();
                let unbounded = Budget {
                    pairs: u64::MAX,
                    crossings: usize::MAX,
                };
                let give_up = || quit.load(Relaxed);
                if !self.search(task, unbounded, &mut part, give_up) {
                    let total = spent.fetch_add(part.examined, Relaxed) + part.examined;
                    if total > budget.pairs {
                        quit.store(true, Relaxed);
                    }
                }
                part
            })
            .collect();
        let mut out = Crossings::default();
        for part in parts {
            out.examined += part.examined;
            out.pairs.extend(part.pairs);
        }
        let unstopped = !quit.load(Relaxed)
            && out.examined <= budget.pairs
            && out.pairs.len() < budget.crossings;
        unstopped.then_some(out)
    }

    /// Tests the triangles in leaf slots `i` and `j` when their boxes overlap. The box test is
    /// inlined into the join's loops (most slot pairs of overlapping leaves fail it); the
    /// exact test stays out of line.
    #[inline(always)]
    fn test(&self, i: usize, j: usize, out: &mut Crossings) {
        if self.boxes[i].overlaps(&self.boxes[j]) {
            self.test_exact(i, j, out);
        }
    }

    /// The exact test of the triangles in leaf slots `i` and `j`, whose boxes overlap.
    #[inline(never)]
    fn test_exact(&self, i: usize, j: usize, out: &mut Crossings) {
        out.examined += 1;
        if corners_meet(self.tris[i], self.corners[i], self.tris[j], self.corners[j]) {
            let (t, u) = (self.order[i], self.order[j]);
            out.pairs.push((t.min(u), t.max(u)));
        }
    }
}

/// Whether triangles `t` and `u` meet away from the vertices and edges they share by index.
pub fn triangles_meet(positions: &[DVec3], t: [u32; 3], u: [u32; 3]) -> bool {
    let p = |v: u32| positions[v as usize];
    corners_meet(t, t.map(p), u, u.map(p))
}

/// [`triangles_meet`] on triangles `t`, `u` given with their corners `tp`, `up`.
fn corners_meet(t: [u32; 3], tp: [DVec3; 3], u: [u32; 3], up: [DVec3; 3]) -> bool {
    let mut shared = [0usize; 3];
    let mut count = 0;
    for (k, v) in t.iter().enumerate() {
        if u.contains(v) {
            shared[count] = k;
            count += 1;
        }
    }
    match count {
        3 => true,
        2 => {
            let (a, b) = (tp[shared[0]], tp[shared[1]]);
            let c = tp[3 - shared[0] - shared[1]];
            let d = up[(0..3).find(|&m| !t.contains(&u[m])).unwrap_or(0)];
            if orient3d(a, b, c, d) != Sign::Zero {
                return false;
            }
            let Some(axis) = projection(a, b, c) else {
                return false;
            };
            let q = |x: DVec3| project(x, axis);
            let side_c = orient2d(q(a), q(b), q(c));
            let side_d = orient2d(q(a), q(b), q(d));
            side_c != Sign::Zero && side_c == side_d
        }
        1 => {
            let k = shared[0];
            let m = (0..3).find(|&m| u[m] == t[k]).unwrap_or(0);
            let (a, b) = (tp[(k + 1) % 3], tp[(k + 2) % 3]);
            let (sa, sb) = (
                orient3d(up[0], up[1], up[2], a),
                orient3d(up[0], up[1], up[2], b),
            );
            if sa == sb && sa != Sign::Zero {
                // `ab` strictly on one side of `u`'s plane: `t` meets that plane in `v` only.
                return false;
            }
            let (c, d) = (up[(m + 1) % 3], up[(m + 2) % 3]);
            let (sc, sd) = (
                orient3d(tp[0], tp[1], tp[2], c),
                orient3d(tp[0], tp[1], tp[2], d),
            );
            if sc == sd && sc != Sign::Zero {
                // The same with the roles swapped: `u` meets `t`'s plane in `v` only.
                return false;
            }
            segment_meets_triangle(a, b, up) || segment_meets_triangle(c, d, tp)
        }
        _ => {
            if all_one_side(tp, up) || all_one_side(up, tp) {
                return false;
            }
            (0..3).any(|k| segment_meets_triangle(tp[k], tp[(k + 1) % 3], up))
                || (0..3).any(|k| segment_meets_triangle(up[k], up[(k + 1) % 3], tp))
        }
    }
}

/// True when all corners of `other` lie strictly on one side of the plane of `tri`.
fn all_one_side(tri: [DVec3; 3], other: [DVec3; 3]) -> bool {
    let s = other.map(|x| orient3d(tri[0], tri[1], tri[2], x));
    s[0] != Sign::Zero && s[0] == s[1] && s[1] == s[2]
}

/// Whether the closed segment `pq` meets the closed triangle `tri` (see the module docs).
pub fn segment_meets_triangle(p: DVec3, q: DVec3, tri: [DVec3; 3]) -> bool {
    let [a, b, c] = tri;
    let (sp, sq) = (orient3d(a, b, c, p), orient3d(a, b, c, q));
    if sp == sq && sp != Sign::Zero {
        return false;
    }
    if sp == Sign::Zero && sq == Sign::Zero {
        return coplanar_segment_meets_triangle(p, q, tri);
    }
    let s = [
        orient3d(p, q, a, b),
        orient3d(p, q, b, c),
        orient3d(p, q, c, a),
    ];
    !(s.contains(&Sign::Positive) && s.contains(&Sign::Negative))
}

/// The coordinate to drop so that the projection of triangle `abc` is not degenerate.
fn projection(a: DVec3, b: DVec3, c: DVec3) -> Option<usize> {
    (0..3)
        .find(|&axis| orient2d(project(a, axis), project(b, axis), project(c, axis)) != Sign::Zero)
}

fn project(p: DVec3, axis: usize) -> [f64; 2] {
    match axis {
        0 => [p.y, p.z],
        1 => [p.z, p.x],
        _ => [p.x, p.y],
    }
}

fn coplanar_segment_meets_triangle(p: DVec3, q: DVec3, tri: [DVec3; 3]) -> bool {
    let Some(axis) = projection(tri[0], tri[1], tri[2]) else {
        return false;
    };
    let [a, b, c] = tri.map(|x| project(x, axis));
    let (p, q) = (project(p, axis), project(q, axis));
    let inside = |x: [f64; 2]| {
        let s = [orient2d(a, b, x), orient2d(b, c, x), orient2d(c, a, x)];
        !(s.contains(&Sign::Positive) && s.contains(&Sign::Negative))
    };
    inside(p)
        || inside(q)
        || segments_meet(p, q, a, b)
        || segments_meet(p, q, b, c)
        || segments_meet(p, q, c, a)
}

/// Whether closed segments `pq` and `rs` of the plane meet (collinear overlaps included).
fn segments_meet(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2]) -> bool {
    let (d1, d2) = (orient2d(p, q, r), orient2d(p, q, s));
    let (d3, d4) = (orient2d(r, s, p), orient2d(r, s, q));
    let on = |a: [f64; 2], b: [f64; 2], x: [f64; 2]| {
        (0..2).all(|k| a[k].min(b[k]) <= x[k] && x[k] <= a[k].max(b[k]))
    };
    if ![d1, d2, d3, d4].contains(&Sign::Zero) {
        return d1 != d2 && d3 != d4;
    }
    (d1 == Sign::Zero && on(p, q, r))
        || (d2 == Sign::Zero && on(p, q, s))
        || (d3 == Sign::Zero && on(r, s, p))
        || (d4 == Sign::Zero && on(r, s, q))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: f64, y: f64, z: f64) -> DVec3 {
        DVec3::new(x, y, z)
    }

    /// Brute force over all pairs against the tree, on a random soup.
    #[test]
    fn tree_finds_what_brute_force_finds() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64 * 8.0).floor() / 4.0
        };
        let positions: Vec<DVec3> = (0..60).map(|_| v(rnd(), rnd(), rnd())).collect();
        let triangles: Vec<[u32; 3]> = (0..40)
            .map(|k| [k as u32, (k + 7) as u32 % 60, (k * 3 + 11) as u32 % 60])
            .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
            .collect();
        let mut brute = Vec::new();
        for i in 0..triangles.len() {
            for j in i + 1..triangles.len() {
                if triangles_meet(&positions, triangles[i], triangles[j]) {
                    brute.push((i as u32, j as u32));
                }
            }
        }
        let mut found = find_crossings(&positions, &triangles, Budget::for_triangles(40)).pairs;
        found.sort();
        assert!(!brute.is_empty());
        assert_eq!(found, brute);
    }

    /// The search split into tasks (run on the pool with `parallel`) finds the same pairs in
    /// the same order, examines the same count and stops where the single depth-first search
    /// from the root stops, under every kind of budget.
    #[test]
    fn tasks_search_as_one_depth_first_search() {
        let mut seed = 99u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        // 12,000 small triangles in a unit cube, many crossing: far more than one task.
        let mut positions = Vec::new();
        let mut triangles = Vec::new();
        for t in 0..12_000u32 {
            let c = v(rnd(), rnd(), rnd());
            for _ in 0..3 {
                positions.push(c + 0.03 * v(rnd(), rnd(), rnd()));
            }
            triangles.push([3 * t, 3 * t + 1, 3 * t + 2]);
        }
        let tree = Tree::build(&positions, &triangles);
        assert!(tree.tasks().len() > 10);
        let budgets = [
            Budget::for_triangles(triangles.len()),
            Budget {
                pairs: 1000,
                crossings: usize::MAX,
            },
            Budget {
                pairs: u64::MAX,
                crossings: 37,
            },
        ];
        for budget in budgets {
            let mut one = Crossings::default();
            one.stopped = tree.search((0, 0), budget, &mut one, || false);
            let split = find_crossings(&positions, &triangles, budget);
            assert!(one.pairs.len() > 30);
            // The tasks, searched one after the other, are the same search.
            let mut tasks = Crossings::default();
            for &task in &tree.tasks() {
                if tree.search(task, budget, &mut tasks, || false) {
                    tasks.stopped = true;
                    break;
                }
            }
            assert_eq!(tasks.pairs, one.pairs);
            assert_eq!((tasks.examined, tasks.stopped), (one.examined, one.stopped));
            assert_eq!(split.pairs, one.pairs);
            assert_eq!((split.examined, split.stopped), (one.examined, one.stopped));
        }
    }

    /// A fan of slivers round one vertex: every pair of boxes overlaps, so a small budget
    /// stops the search (validation then reports `TooManyOverlaps`), a large one finds no
    /// crossing.
    #[test]
    fn the_pair_budget_stops_a_quadratic_search() {
        let k = 200;
        let mut positions = vec![v(0., 0., 0.)];
        for i in 0..=k {
            let a = 1.5 * i as f64 / k as f64;
            positions.push(v(a.cos(), a.sin(), 0.));
        }
        let triangles: Vec<[u32; 3]> = (1..=k as u32).map(|i| [0, i, i + 1]).collect();
        let small = Budget {
            pairs: 1000,
            crossings: 10,
        };
        let stopped = find_crossings(&positions, &triangles, small);
        assert!(stopped.stopped && stopped.pairs.is_empty());
        assert!(stopped.examined > 1000 && stopped.examined < 1100);
        let all = find_crossings(&positions, &triangles, Budget::for_triangles(k));
        assert!(!all.stopped && all.pairs.is_empty());
        assert!(all.examined >= (k * (k - 1) / 2) as u64 / 2);
    }

    /// The plane-side rejects of a shared-vertex pair never change the answer of the segment
    /// tests alone (the module docs' rule), on pairs with small integer corners, where
    /// coplanar and collinear cases are common.
    #[test]
    fn shared_vertex_rejects_agree_with_the_segment_rule() {
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) % 5) as f64 - 2.0
        };
        let (mut met, mut apart) = (0, 0);
        for _ in 0..20_000 {
            let p: Vec<DVec3> = (0..5).map(|_| v(rnd(), rnd(), rnd())).collect();
            let distinct = (0..5).all(|i| (i + 1..5).all(|j| p[i] != p[j]));
            let flat = |a: DVec3, b: DVec3, c: DVec3| (b - a).cross(c - a) == DVec3::ZERO;
            if !distinct || flat(p[0], p[1], p[2]) || flat(p[0], p[3], p[4]) {
                continue;
            }
            let (t, u) = ([0, 1, 2], [3, 0, 4]);
            let rule = segment_meets_triangle(p[1], p[2], [p[3], p[0], p[4]])
                || segment_meets_triangle(p[4], p[3], [p[0], p[1], p[2]]);
            assert_eq!(triangles_meet(&p, t, u), rule, "{p:?}");
            if rule {
                met += 1;
            } else {
                apart += 1;
            }
        }
        assert!(met > 100 && apart > 100, "{met} {apart}");
    }

    #[test]
    fn shared_features() {
        let p = vec![
            v(0., 0., 0.),
            v(1., 0., 0.),
            v(0., 1., 0.),
            v(0., -1., 0.),
            v(0.2, 0.2, 0.),
            v(0.2, 0.2, 1.),
            v(0.1, 0.1, -1.),
        ];
        // Shared edge, opposite sides in one plane: only the edge.
        assert!(!triangles_meet(&p, [0, 1, 2], [1, 0, 3]));
        // Shared edge, folded onto the same side.
        assert!(triangles_meet(&p, [0, 1, 2], [1, 0, 4]));
        // Shared vertex, the other triangle pierces this one.
        assert!(triangles_meet(&p, [0, 1, 2], [0, 5, 6]));
        // Shared vertex, standing up from it without crossing.
        assert!(!triangles_meet(&p, [0, 1, 2], [0, 3, 5]));
        // The same triangle twice.
        assert!(triangles_meet(&p, [0, 1, 2], [0, 2, 1]));
        // Touching at a point only (a corner on the other's interior) counts.
        let q = vec![
            v(0., 0., 0.),
            v(1., 0., 0.),
            v(0., 1., 0.),
            v(0.2, 0.2, 0.),
            v(0.2, 0.2, 1.),
            v(0.5, 0.2, 1.),
        ];
        assert!(triangles_meet(&q, [0, 1, 2], [3, 4, 5]));
    }
}
