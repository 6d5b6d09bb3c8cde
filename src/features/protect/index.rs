//! A small static bounding-volume hierarchy for nearest-distance queries with a filter: the
//! distance from a point to the nearest feature segment, triangle or anchor that a predicate
//! admits, cut off at a limit (protection only ever needs `min(distance, limit)`).

use crate::geom::aabb::Aabb;
use crate::geom::DVec3;

#[derive(Clone, Copy, Debug)]
struct Node {
    bounds: Aabb,
    /// Leaf: items `items[start..start + count]`; inner: children `start`, `start + 1`.
    start: u32,
    count: u32,
}

/// A hierarchy over item boxes (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct Index {
    nodes: Vec<Node>,
    items: Vec<u32>,
}

const LEAF: usize = 4;

impl Index {
    /// The hierarchy of `boxes` (item `i` has box `boxes[i]`), split at the middle of the
    /// longest axis.
    pub fn build(boxes: &[Aabb]) -> Index {
        let mut index = Index {
            nodes: Vec::new(),
            items: (0..boxes.len() as u32).collect(),
        };
        if boxes.is_empty() {
            return index;
        }
        index.nodes.push(Node {
            bounds: Aabb::EMPTY,
            start: 0,
            count: 0,
        });
        let mut stack = vec![(0usize, 0usize, boxes.len())];
        while let Some((node, lo, hi)) = stack.pop() {
            let bounds = index.items[lo..hi]
                .iter()
                .fold(Aabb::EMPTY, |b, &i| b.union(boxes[i as usize]));
            if hi - lo <= LEAF {
                index.nodes[node] = Node {
                    bounds,
                    start: lo as u32,
                    count: (hi - lo) as u32,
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
            for _ in 0..2 {
                index.nodes.push(Node {
                    bounds: Aabb::EMPTY,
                    start: 0,
                    count: 0,
                });
            }
            index.nodes[node] = Node {
                bounds,
                start: child as u32,
                count: 0,
            };
            stack.push((child, lo, mid));
            stack.push((child + 1, mid, hi));
        }
        index
    }

    /// `min(limit, min over admitted items of distance(item))`, visiting only the boxes closer
    /// than the best distance so far.
    /// (`distance` is a trait object: one copy of the search serves every query, for the
    /// package's size.)
    pub fn nearest(
        &self,
        p: DVec3,
        limit: f64,
        distance: &mut dyn FnMut(usize) -> Option<f64>,
    ) -> f64 {
        let mut best = limit;
        if self.nodes.is_empty() {
            return best;
        }
        let mut stack = vec![0usize];
        while let Some(n) = stack.pop() {
            let node = self.nodes[n];
            if box_distance(&node.bounds, p) >= best {
                continue;
            }
            if node.count > 0 {
                let (s, c) = (node.start as usize, node.count as usize);
                for &item in &self.items[s..s + c] {
                    if let Some(d) = distance(item as usize) {
                        best = best.min(d);
                    }
                }
            } else {
                // The nearer child last, so that it is searched first.
                let (a, b) = (node.start as usize, node.start as usize + 1);
                let (da, db) = (
                    box_distance(&self.nodes[a].bounds, p),
                    box_distance(&self.nodes[b].bounds, p),
                );
                match da <= db {
                    true => stack.extend([b, a]),
                    false => stack.extend([a, b]),
                }
            }
        }
        best
    }
}

/// Distance from `p` to the box (0 inside).
pub fn box_distance(b: &Aabb, p: DVec3) -> f64 {
    let d = (b.min - p).max(p - b.max).max(DVec3::ZERO);
    d.length()
}
