//! A small static bounding-volume hierarchy for nearest-distance queries with a filter: the
//! distance from a point to the nearest feature segment, triangle or anchor that a predicate
//! admits, cut off at a limit (protection only ever needs `min(distance, limit)`).
//!
//!
//! Items may carry labels (the triangles' patches): each node keeps the set of the labels below
//! it while that has at most two members, and a query given a sorted list `skip` passes over
//! whole nodes whose labels are all in it, unopened. Protection's clearance skips the patches
//! a ball is incident to: the nodes along a crease hold the triangles of its two patches, which
//! it used to open only to refuse every item. The predicate still refuses those items in the
//! nodes it opens, so the skip changes no result (nor the order of the items it admits).
//!
//! A search's stack holds at most one entry more than the tree is deep (the entries' depths
//! rise from the bottom, only the top two equal); it is an array on the call stack unless the
//! tree is deeper than `STACK - 1` (then a vector that size): no allocation per query. The
//! midpoint splits are deeper than their item count suggests on CAD fans and slivers (the
//! ground triangles of a 1,560-triangle bracket: depth 80; of an 864-triangle tee: 57).

use crate::geom::aabb::Aabb;
use crate::geom::DVec3;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: items `items[start..start + count]`; inner: children `start`, `start + 1`.
    start: u32,
    count: u32,
    /// The labels of the items below, `[a, a]` or `[a, b]`; one is [`MANY`] when they have
    /// more than two (or none).
    labels: [u32; 2],
}

/// A label no item has: the mark of a node with more than two labels (or none).
const MANY: u32 = u32::MAX;

/// The stack entries a query holds in place (trees deeper than this search on the heap).
const STACK: usize = 96;

/// `set` with `x` added, as in [`Node::labels`].
fn add_label(set: [u32; 2], x: u32) -> [u32; 2] {
    match set {
        _ if set[0] == x || set[1] == x => set,
        [a, b] if a == b => [a, x],
        _ => [MANY; 2],
    }
}

/// A hierarchy over item boxes (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct Index {
    nodes: Vec<Node>,
    items: Vec<u32>,
    /// The largest depth of a node (the root's is 0).
    depth: usize,
}

const LEAF: usize = 4;

impl Index {
    /// The hierarchy of `boxes` (item `i` has box `boxes[i]`), split at the middle of the
    /// longest axis; item `i` has label `labels[i]` (below [`u32::MAX`]) for `skip` in
    /// [`Index::nearest`], if `labels` is not empty.
    pub fn build(boxes: &[Aabb], labels: &[u32]) -> Index {
        let mut index = Index {
            nodes: Vec::new(),
            items: (0..boxes.len() as u32).collect(),
            depth: 0,
        };
        if boxes.is_empty() {
            return index;
        }
        let blank = Node {
            bounds: Aabb::EMPTY,
            start: 0,
            count: 0,
            labels: [MANY; 2],
        };
        index.nodes.push(blank);
        let mut stack = vec![(0usize, 0usize, boxes.len(), 0usize)];
        while let Some((node, lo, hi, depth)) = stack.pop() {
            index.depth = index.depth.max(depth);
            let mut bounds = Aabb::EMPTY;
            let mut set = [MANY; 2];
            for (k, &i) in index.items[lo..hi].iter().enumerate() {
                bounds = bounds.union(boxes[i as usize]);
                if let Some(&l) = labels.get(i as usize) {
                    set = match k {
                        0 => [l; 2],
                        _ => add_label(set, l),
                    };
                }
            }
            if hi - lo <= LEAF {
                index.nodes[node] = Node {
                    bounds,
                    start: lo as u32,
                    count: (hi - lo) as u32,
                    labels: set,
                };
                continue;
            }
            let extent = bounds.max - bounds.min;
            let axis = match (
                extent.x >= extent.y,
                extent.x >= extent.z,
                extent.y >= extent.z,
            ) {
                (true, true, _) => 0,
                (false, _, true) => 1,
                _ => 2,
            };
            // Split at the box's middle along its longest axis (an in-place partition, no
            // sort: the package's size budget); in halves when all centres fall on one side.
            let centre = |i: u32| {
                let b = boxes[i as usize];
                (b.min + b.max)[axis]
            };
            let split = bounds.min[axis] + bounds.max[axis];
            let (mut i, mut j) = (lo, hi);
            while i < j {
                if centre(index.items[i]) < split {
                    i += 1;
                } else {
                    j -= 1;
                    index.items.swap(i, j);
                }
            }
            let mid = match i == lo || i == hi {
                true => (lo + hi) / 2,
                false => i,
            };
            let child = index.nodes.len();
            index.nodes.push(blank);
            index.nodes.push(blank);
            index.nodes[node] = Node {
                bounds,
                start: child as u32,
                count: 0,
                labels: set,
            };
            stack.push((child, lo, mid, depth + 1));
            stack.push((child + 1, mid, hi, depth + 1));
        }
        index
    }

    /// `min(limit, min over admitted items of distance(item))`, visiting only the boxes closer
    /// than the best distance so far, and none whose labels are all in `skip` (sorted; the
    /// predicate must refuse those items).
    /// (`distance` is a trait object: one copy of the search serves every query, for the
    /// package's size.)
    pub fn nearest(
        &self,
        p: DVec3,
        limit: f64,
        skip: &[u32],
        distance: &mut dyn FnMut(usize) -> Option<f64>,
    ) -> f64 {
        let mut best = limit;
        if self.nodes.is_empty() {
            return best;
        }
        // Nodes with their boxes' distances, `stack[..len]`.
        // (`u64`, with no padding on wasm32, so that the array's zeroing is a `memset`.)
        let mut fixed = [(0u64, 0.0); STACK];
        let mut heap;
        let stack: &mut [(u64, f64)] = match self.depth < STACK {
            true => &mut fixed,
            false => {
                heap = vec![(0, 0.0); self.depth + 1];
                &mut heap
            }
        };
        stack[0] = (0, box_distance(&self.nodes[0].bounds, p));
        let mut len = 1;
        while len > 0 {
            len -= 1;
            let (n, d) = stack[len];
            let n = n as usize;
            if d >= best || self.skipped(n, skip) {
                continue;
            }
            let node = self.nodes[n];
            if node.count > 0 {
                let (s, c) = (node.start as usize, node.count as usize);
                for &item in &self.items[s..s + c] {
                    if let Some(d) = distance(item as usize) {
                        best = best.min(d);
                    }
                }
            } else {
                // The nearer child last, so that it is searched first.
                let a = node.start as usize;
                let (da, db) = (
                    box_distance(&self.nodes[a].bounds, p),
                    box_distance(&self.nodes[a + 1].bounds, p),
                );
                let (a, b) = (a as u64, a as u64 + 1);
                let [far, near] = match da <= db {
                    true => [(b, db), (a, da)],
                    false => [(a, da), (b, db)],
                };
                stack[len] = far;
                stack[len + 1] = near;
                len += 2;
            }
        }
        best
    }

    /// Whether node `n`'s labels are all in `skip`.
    fn skipped(&self, n: usize, skip: &[u32]) -> bool {
        for l in &self.nodes[n].labels {
            if skip.binary_search(l).is_err() {
                return false;
            }
        }
        true
    }
}

/// Distance from `p` to the box (0 inside).
pub fn box_distance(b: &Aabb, p: DVec3) -> f64 {
    let d = (b.min - p).max(p - b.max).max(DVec3::ZERO);
    d.length()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `nearest` over points `at` with labels `label(i)`, refusing those in `skip`, against the
    /// brute force.
    fn check(at: &[DVec3], label: fn(usize) -> u32, queries: &[DVec3]) {
        let boxes: Vec<Aabb> = at.iter().map(|&q| Aabb::from_points([q])).collect();
        let labels: Vec<u32> = (0..at.len()).map(label).collect();
        let index = Index::build(&boxes, &labels);
        for &p in queries {
            for skip in [&[][..], &[1], &[0, 2], &[0, 1], &[0, 1, 2]] {
                let admit = |i: usize| skip.binary_search(&labels[i]).is_err();
                let brute = (0..at.len())
                    .filter(|&i| admit(i))
                    .map(|i| (at[i] - p).length())
                    .fold(1.5, f64::min);
                let (mut seen, mut refused) = (Vec::new(), 0);
                let got = index.nearest(p, 1.5, skip, &mut |i| {
                    seen.push(i);
                    refused += !admit(i) as usize;
                    admit(i).then(|| (at[i] - p).length())
                });
                assert_eq!(got, brute, "query {p}, skip {skip:?}");
                // Without the skip, the same admitted items in the same order.
                let mut all = Vec::new();
                index.nearest(p, 1.5, &[], &mut |i| {
                    all.push(i);
                    admit(i).then(|| (at[i] - p).length())
                });
                all.retain(|&i| admit(i));
                seen.retain(|&i| admit(i));
                assert_eq!(seen, all);
                if labels.iter().all(|l| skip.contains(l)) && labels.iter().all(|&l| l < 2) {
                    assert_eq!(refused, 0, "two labels: every node is skipped");
                }
            }
        }
    }

    #[test]
    fn nearest_with_a_skip_is_the_brute_force() {
        let at: Vec<DVec3> = (0..500)
            .map(|i| {
                let t = i as f64;
                DVec3::new(
                    (t * 0.618).fract(),
                    (t * 0.377).fract(),
                    (t * 0.261).fract(),
                )
            })
            .collect();
        let queries = [
            DVec3::splat(0.5),
            DVec3::new(0.1, 0.9, 0.3),
            DVec3::splat(2.0),
        ];
        check(&at, |i| i as u32 % 3, &queries);
        check(&at, |i| (i % 7 == 0) as u32, &queries);
    }

    #[test]
    fn a_tree_deeper_than_the_array_searches_on_the_heap() {
        // Each midpoint split cuts off one point: depth about 200.
        let at: Vec<DVec3> = (0..200)
            .map(|k| DVec3::new(0.5f64.powi(k), 0.0, 0.0))
            .collect();
        let boxes: Vec<Aabb> = at.iter().map(|&q| Aabb::from_points([q])).collect();
        assert!(Index::build(&boxes, &[]).depth >= STACK);
        check(
            &at,
            |i| i as u32 % 3,
            &[DVec3::ZERO, DVec3::new(0.3, 0.1, 0.0)],
        );
    }
}
