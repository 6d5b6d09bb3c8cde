//! A bounding-volume hierarchy over the triangles of G, built by object-median splits.
//!
//! Layout (as in parry's `Qbvh` and most ray tracers): one flat array of nodes; an internal
//! node stores the index of its first child and the second child follows it, a leaf stores a
//! range of the permuted triangle order (at most [`LEAF_SIZE`] triangles). Leaves also keep
//! the corners of their triangles contiguously (`leaf_corners`) so a query touches one cache
//! line per triangle instead of chasing three vertex ids, and each triangle's own enlarged box
//! (`leaf_boxes`), which segment queries test before the exact predicates. Every node knows the
//! contiguous range of leaf positions below it (`node_range`), and an entry grid
//! (`bvh_grid`) lets short queries start at the deepest node that can matter.
//!
//! Build: the triangles of a node (32-byte items: id and centroid) are split at the median of
//! their centroids along the longest axis of the centroid box (`select_nth_unstable`, linear
//! per level), so the tree is balanced, its depth is at most `ceil(log2(n / LEAF_SIZE)) + 1`
//! and the build is `O(n log n)`; the node boxes are filled in afterwards from the leaves up
//! (the same unions as a fold over each node's triangles, without one per node and level). Every box is enlarged by a tiny absolute margin (`1e-12` of the diagonal)
//! so that floating-point box tests never cull a triangle that an exact predicate would hit.

use crate::geom::{Aabb, DVec3};
use crate::surface::Surface;

/// Maximum number of triangles in a leaf.
pub const LEAF_SIZE: usize = 4;

/// Maximum depth of the tree; traversal stacks are this deep.
pub const MAX_DEPTH: usize = 64;

/// One node of the flat tree.
#[derive(Clone, Copy, Debug)]
pub struct BvhNode {
    /// Box containing every triangle below the node (slightly enlarged, see the module docs).
    pub bbox: Aabb,
    /// Internal node: index of the first child (the second is `first + 1`). Leaf: index of the
    /// first triangle in [`Bvh::order`].
    pub first: u32,
    /// Number of triangles of a leaf; 0 for an internal node.
    pub count: u32,
}

impl BvhNode {
    /// True for a leaf.
    #[inline]
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }
}

/// The hierarchy: nodes (root at 0), the triangle permutation and the leaf-ordered corners.
#[derive(Clone, Debug, Default)]
pub struct Bvh {
    /// Flat node array, root first. Empty for an empty surface.
    pub nodes: Vec<BvhNode>,
    /// Triangle ids in leaf order.
    pub order: Vec<u32>,
    /// `leaf_corners[i]` are the corners of triangle `order[i]`.
    pub leaf_corners: Vec<[DVec3; 3]>,
    /// The absolute margin every box was enlarged by.
    pub margin: f64,
    /// `leaf_boxes[i]`: the box of triangle `order[i]`, enlarged by the margin.
    pub(crate) leaf_boxes: Vec<Aabb>,
    /// Per node, the leaves below it: the half-open range of positions in `order`.
    pub(crate) node_range: Vec<(u32, u32)>,
    /// Entry points for short queries (`bvh_grid`).
    pub(crate) grid: super::bvh_grid::EntryGrid,
}

/// A triangle during the build: what the splits read (32 bytes; the boxes are filled in
/// afterwards, from the leaves up).
struct Item {
    triangle: u32,
    centroid: DVec3,
}

impl Bvh {
    /// Builds the tree over all triangles of `surface` in `O(n log n)`.
    pub fn build(surface: &Surface) -> Bvh {
        let margin = 1e-12 * surface.bbox.diagonal().max(f64::MIN_POSITIVE);
        let mut items: Vec<Item> = (0..surface.triangles.len())
            .map(|t| {
                let c = surface.corners(t);
                Item {
                    triangle: t as u32,
                    centroid: (c[0] + c[1] + c[2]) / 3.0,
                }
            })
            .collect();
        let mut bvh = Bvh {
            margin,
            ..Bvh::default()
        };
        if items.is_empty() {
            return bvh;
        }
        bvh.nodes.reserve(2 * items.len() / LEAF_SIZE + 1);
        bvh.nodes.push(BvhNode {
            bbox: Aabb::EMPTY,
            first: 0,
            count: 0,
        });
        bvh.node_range.push((0, 0));
        bvh.split(0, &mut items, 0);
        bvh.order = items.iter().map(|i| i.triangle).collect();
        bvh.leaf_corners = bvh
            .order
            .iter()
            .map(|&t| surface.corners(t as usize))
            .collect();
        // Node boxes from the leaves up (a child's id is above its parent's): the union of
        // the same enlarged triangle boxes as a fold over a node's triangles, bit for bit.
        for n in (0..bvh.nodes.len()).rev() {
            let node = bvh.nodes[n];
            bvh.nodes[n].bbox = if node.is_leaf() {
                let leaves = node.first as usize..(node.first + node.count) as usize;
                bvh.order[leaves].iter().fold(Aabb::EMPTY, |b, &t| {
                    b.union(Aabb::from_points(surface.corners(t as usize)).expand(margin))
                })
            } else {
                let (l, r) = (node.first as usize, node.first as usize + 1);
                bvh.nodes[l].bbox.union(bvh.nodes[r].bbox)
            };
        }
        let margin = DVec3::splat(margin);
        bvh.leaf_boxes = bvh
            .leaf_corners
            .iter()
            .map(|&[p, q, r]| Aabb {
                min: p.min(q).min(r) - margin,
                max: p.max(q).max(r) + margin,
            })
            .collect();
        bvh.grid = super::bvh_grid::EntryGrid::build(&bvh);
        bvh
    }

    /// Fills node `node` (all but its box) with the items `items`, which start at `offset` in
    /// the final order.
    fn split(&mut self, node: usize, items: &mut [Item], offset: usize) {
        self.node_range[node] = (offset as u32, (offset + items.len()) as u32);
        if items.len() <= LEAF_SIZE {
            self.nodes[node].first = offset as u32;
            self.nodes[node].count = items.len() as u32;
            return;
        }
        let centroids = Aabb::from_points(items.iter().map(|i| i.centroid));
        let extent = centroids.max - centroids.min;
        let axis = if extent.x >= extent.y && extent.x >= extent.z {
            0
        } else if extent.y >= extent.z {
            1
        } else {
            2
        };
        let mid = items.len() / 2;
        items.select_nth_unstable_by(mid, |p, q| p.centroid[axis].total_cmp(&q.centroid[axis]));
        let first = self.nodes.len();
        let blank = BvhNode {
            bbox: Aabb::EMPTY,
            first: 0,
            count: 0,
        };
        self.nodes.push(blank);
        self.nodes.push(blank);
        self.node_range.extend([(0, 0); 2]);
        self.nodes[node].first = first as u32;
        let (left, right) = items.split_at_mut(mid);
        self.split(first, left, offset);
        self.split(first + 1, right, offset + mid);
    }

    /// Depth of the tree (1 for a single leaf, 0 when empty).
    pub fn depth(&self) -> usize {
        fn go(b: &Bvh, n: usize) -> usize {
            let node = &b.nodes[n];
            if node.is_leaf() {
                1
            } else {
                1 + go(b, node.first as usize).max(go(b, node.first as usize + 1))
            }
        }
        if self.nodes.is_empty() {
            0
        } else {
            go(self, 0)
        }
    }
}
