//! Traversals of the [`Bvh`]: every triangle whose (enlarged) box meets a segment, or a box
//! and a caller's convex test, and the nearest triangle to a point (branch and bound, nearer
//! child first, pruned by the distance to a box).
//!
//! Iterative depth-first traversal with a fixed stack of [`MAX_DEPTH`] entries: no allocation
//! per query. Segment–box tests use the slab method with precomputed reciprocals; an axis on
//! which the segment does not move (or moves so little that the reciprocal is infinite) is tested
//! directly (avoids `0 * inf = NaN`, so plain comparisons replace NaN-aware `min`/`max`). These
//! tests only cull; the exact classification happens per triangle in `intersect`.

use super::bvh_build::{Bvh, MAX_DEPTH};
use crate::geom::{Aabb, DVec3};

/// Where a box lies relative to a query region (see [`Bvh::for_each_classified`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Region {
    /// Nothing in the box can meet the region.
    Outside,
    /// The box may meet the region in part.
    Partial,
    /// The whole box lies in the region.
    Inside,
}

/// The segment `a + t (b - a)`, `t ∈ [0, 1]`, prepared for slab tests.
struct SlabSegment {
    origin: DVec3,
    inv: DVec3,
    flat: [bool; 3],
    /// The segment's own box: most queries (duals of new facets) are short, and a box–box
    /// rejection is cheaper than the slab test it precedes.
    bbox: Aabb,
}

impl SlabSegment {
    fn new(a: DVec3, b: DVec3) -> SlabSegment {
        let d = b - a;
        let inv = DVec3::ONE / d;
        // An axis along which the segment moves less than `1 / f64::MAX` (so `inv` is infinite)
        // is tested as flat: its move is far below the box margin.
        SlabSegment {
            origin: a,
            inv,
            flat: [0, 1, 2].map(|k| !inv[k].is_finite()),
            bbox: Aabb::from_points([a, b]),
        }
    }

    /// True when the segment meets the closed box. Every product is finite (no `0 * inf`), so
    /// plain comparisons (one `minsd`/`maxsd` each, no NaN handling) suffice.
    #[inline]
    fn meets(&self, bbox: &Aabb) -> bool {
        if !self.bbox.overlaps(bbox) {
            return false;
        }
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for k in 0..3 {
            let o = self.origin[k];
            if self.flat[k] {
                if o < bbox.min[k] || o > bbox.max[k] {
                    return false;
                }
                continue;
            }
            let a = (bbox.min[k] - o) * self.inv[k];
            let b = (bbox.max[k] - o) * self.inv[k];
            let (near, far) = if a < b { (a, b) } else { (b, a) };
            t0 = if near > t0 { near } else { t0 };
            t1 = if far < t1 { far } else { t1 };
        }
        t0 <= t1
    }
}

impl Bvh {
    /// Calls `visit(leaf_index)` for every triangle whose (enlarged) box meets the closed segment
    /// `[a, b]`;
    /// `leaf_index` indexes [`Bvh::order`] and [`Bvh::leaf_corners`].
    pub fn for_each_on_segment(&self, a: DVec3, b: DVec3, mut visit: impl FnMut(usize)) {
        // Most short queries end at the grid: ask it with the segment's box before the
        // reciprocals of the slab test are computed.
        let Some(range) = self.grid.leaves(&Aabb::from_points([a, b])) else {
            return;
        };
        let seg = SlabSegment::new(a, b);
        // Leaves hold several triangles; testing each one's own (equally enlarged, precomputed)
        // box first is cheaper than the exact predicates it saves (measured: about 10% fewer
        // microseconds per query on mc_genus2).
        // Start at the deepest node holding every triangle whose box can overlap the
        // segment's (`bvh_grid`: the same triangles in the same order as from the root).
        let start = self.entry_node(range);
        self.traverse_from(start, |bbox| seg.meets(bbox), &mut |i| {
            if seg.meets(&self.leaf_boxes[i]) {
                visit(i)
            }
        });
    }

    /// [`Bvh::for_each_on_segment`] from the root, without the entry grid (for tests).
    pub fn for_each_on_segment_from_root(&self, a: DVec3, b: DVec3, mut visit: impl FnMut(usize)) {
        let seg = SlabSegment::new(a, b);
        self.traverse(|bbox| seg.meets(bbox), &mut |i| {
            if seg.meets(&self.leaf_boxes[i]) {
                visit(i)
            }
        });
    }

    /// Calls `visit(leaf_index)` for every triangle whose box overlaps `query` and for which
    /// `keep(box)` holds for the boxes of all its ancestors and its own. `keep` must be
    /// conservative: false only when nothing in the box can matter.
    pub fn for_each_in_box(
        &self,
        query: &Aabb,
        keep: impl Fn(&Aabb) -> bool,
        mut visit: impl FnMut(usize),
    ) {
        self.traverse(|bbox| bbox.overlaps(query) && keep(bbox), &mut visit);
    }

    /// Like [`Bvh::for_each_in_box`] with a three-way test: `classify(box)` says whether a
    /// node can be skipped, must be looked into, or lies wholly inside the caller's region;
    /// below a wholly-inside node no more tests are made and `visit(leaf_index, true)` is
    /// called for all its triangles (`false` for triangles of partial leaves).
    pub fn for_each_classified(
        &self,
        classify: impl Fn(&Aabb) -> Region,
        visit: impl FnMut(usize, bool),
    ) {
        if !self.nodes.is_empty() {
            self.for_each_classified_from(0, classify, visit);
        }
    }

    /// [`Bvh::for_each_classified`] for a region inside the box `query` whose `classify` says
    /// `Outside` for every box not overlapping `query`: starts at the entry node of `query`
    /// (`bvh_grid`), the deepest node holding every triangle whose box overlaps it.
    pub fn for_each_classified_in(
        &self,
        query: &Aabb,
        classify: impl Fn(&Aabb) -> Region,
        visit: impl FnMut(usize, bool),
    ) {
        if let Some(range) = self.grid.leaves(query) {
            self.for_each_classified_from(self.entry_node(range), classify, visit);
        }
    }

    /// [`Bvh::for_each_classified_in`] for a region cut out of `query` by up to 64 conditions
    /// (a cell's bisector planes), each node inheriting its parent's *active* conditions:
    /// `classify(box, active)` returns `None` when the box is outside (one active condition
    /// excludes it, or it misses `query`), else the active conditions that do not hold on the
    /// whole box — a condition holding on a node's box holds on every box below it (they lie
    /// inside), so it is not tested again in that subtree. A node with no active condition
    /// left is wholly inside: `visit(leaf_index, true)` for all its triangles without more
    /// tests; `visit(leaf_index, false)` for the triangles of other leaves reached.
    pub fn for_each_masked_in(
        &self,
        query: &Aabb,
        active: u64,
        classify: impl Fn(&Aabb, u64) -> Option<u64>,
        mut visit: impl FnMut(usize, bool),
    ) {
        let Some(range) = self.grid.leaves(query) else {
            return;
        };
        let mut stack = [(0u32, 0u64); MAX_DEPTH];
        stack[0] = (self.entry_node(range), active);
        let mut len = 1usize;
        // Each node is classified when popped, with its parent's active conditions (one call
        // site, so the caller's test is inlined here).
        while len > 0 {
            len -= 1;
            let (id, parent) = stack[len];
            let node = &self.nodes[id as usize];
            let mask = match parent {
                0 => 0,
                _ => match classify(&node.bbox, parent) {
                    Some(m) => m,
                    None => continue,
                },
            };
            if node.is_leaf() {
                let start = node.first as usize;
                for i in start..start + node.count as usize {
                    visit(i, mask == 0);
                }
                continue;
            }
            for child in [node.first, node.first + 1] {
                stack[len] = (child, mask);
                len += 1;
            }
        }
    }

    fn for_each_classified_from(
        &self,
        start: u32,
        classify: impl Fn(&Aabb) -> Region,
        mut visit: impl FnMut(usize, bool),
    ) {
        let mut stack = [(0u32, false); MAX_DEPTH];
        let mut len = 0usize;
        match classify(&self.nodes[start as usize].bbox) {
            Region::Outside => return,
            Region::Partial => stack[0] = (start, false),
            Region::Inside => stack[0] = (start, true),
        }
        len += 1;
        while len > 0 {
            len -= 1;
            let (id, inside) = stack[len];
            let node = &self.nodes[id as usize];
            if node.is_leaf() {
                let start = node.first as usize;
                for i in start..start + node.count as usize {
                    visit(i, inside);
                }
                continue;
            }
            for child in [node.first, node.first + 1] {
                let class = if inside {
                    Region::Inside
                } else {
                    classify(&self.nodes[child as usize].bbox)
                };
                if class != Region::Outside {
                    stack[len] = (child, class == Region::Inside);
                    len += 1;
                }
            }
        }
    }

    /// The triangle nearest to `p` among those closer than `bound`: `(distance, leaf_index)`,
    /// `None` when none is. `distance(leaf_index)` is the exact point–triangle distance. A good
    /// `bound` (the distance to the triangle nearest to a previous, nearby point) makes the
    /// query visit `O(log n)` nodes.
    pub fn nearest(
        &self,
        p: DVec3,
        bound: f64,
        distance: impl Fn(usize) -> f64,
    ) -> Option<(f64, usize)> {
        if self.nodes.is_empty() {
            return None;
        }
        let mut best = (bound, usize::MAX);
        let mut stack = [(0u32, 0.0f64); MAX_DEPTH];
        stack[0] = (0, box_distance(&self.nodes[0].bbox, p));
        let mut len = 1usize;
        while len > 0 {
            len -= 1;
            let (id, d) = stack[len];
            if d >= best.0 {
                continue;
            }
            let node = &self.nodes[id as usize];
            if node.is_leaf() {
                let start = node.first as usize;
                for i in start..start + node.count as usize {
                    if box_distance(&self.leaf_boxes[i], p) < best.0 {
                        let di = distance(i);
                        if di < best.0 {
                            best = (di, i);
                        }
                    }
                }
                continue;
            }
            let (a, b) = (node.first, node.first + 1);
            let (da, db) = (
                box_distance(&self.nodes[a as usize].bbox, p),
                box_distance(&self.nodes[b as usize].bbox, p),
            );
            // The nearer child is popped first.
            let (near, far) = if da <= db {
                ((a, da), (b, db))
            } else {
                ((b, db), (a, da))
            };
            for (child, dc) in [far, near] {
                if dc < best.0 {
                    stack[len] = (child, dc);
                    len += 1;
                }
            }
        }
        (best.1 != usize::MAX).then_some(best)
    }

    /// Depth-first traversal of the nodes accepted by `accept`, visiting the triangles of the
    /// accepted leaves (each leaf's triangles are tested with their own boxes).
    #[inline]
    fn traverse(&self, accept: impl Fn(&Aabb) -> bool, visit: &mut impl FnMut(usize)) {
        if !self.nodes.is_empty() {
            self.traverse_from(0, accept, visit);
        }
    }

    /// [`Bvh::traverse`] of the subtree of node `start`.
    #[inline]
    fn traverse_from(
        &self,
        start: u32,
        accept: impl Fn(&Aabb) -> bool,
        visit: &mut impl FnMut(usize),
    ) {
        if !accept(&self.nodes[start as usize].bbox) {
            return;
        }
        let mut stack = [start; MAX_DEPTH];
        let mut len = 1usize;
        while len > 0 {
            len -= 1;
            let node = &self.nodes[stack[len] as usize];
            if node.is_leaf() {
                let start = node.first as usize;
                for i in start..start + node.count as usize {
                    visit(i);
                }
                continue;
            }
            for child in [node.first, node.first + 1] {
                if accept(&self.nodes[child as usize].bbox) {
                    stack[len] = child;
                    len += 1;
                }
            }
        }
    }
}

/// Euclidean distance from `p` to the closed box (0 inside).
#[inline]
fn box_distance(b: &Aabb, p: DVec3) -> f64 {
    let d = (b.min - p).max(DVec3::ZERO).max(p - b.max);
    d.length()
}
