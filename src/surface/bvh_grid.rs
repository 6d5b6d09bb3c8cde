//! Entry points into the [`Bvh`] for short queries: a uniform grid over the root box whose
//! cells know which leaves can matter there, so a query starts at the deepest node that holds
//! them all instead of at the root, or stops at once when there is none.
//!
//! The duals of the facets of new tetrahedra are short (about the local sample spacing) and
//! most of them miss G; from the root, each costs two box tests per level of the tree
//! (bunny at 30k samples: 22 node tests for 1.5 boxes of triangles tested). Here a cell of the
//! grid stores the range `[lo, hi]` of leaf indices (positions in [`Bvh::order`]) of the
//! triangles whose enlarged boxes overlap it; a pyramid of coarser grids (each cell the union
//! of its eight children) serves longer queries in at most eight lookups. Leaves are numbered
//! in tree order, so every node holds a contiguous range of them (`Bvh::node_range`), and the
//! deepest node whose range contains `[lo, hi]` holds every triangle that can meet the query.
//!
//! **Same answer as from the root.** A query box `B` (a segment's own box) is mapped to the
//! cells its corners fall in by `cell(v) = clamp(floor((v - origin) · inv))`, which is monotone
//! in `v` (rounding is), and a triangle is registered in every cell between the cells of its
//! leaf box's corners. A triangle whose box overlaps `B` (the first test of every segment–box
//! check) shares a coordinate interval with `B` on each axis, so its cell range meets the
//! query's cell range: it lies in `[lo, hi]`, hence below the entry node. Its ancestors' boxes
//! contain its box, so the traversal from the root would have reached it through nodes that
//! all pass; from the entry node it is reached the same way, and a depth-first traversal of a
//! subtree visits its leaves in the same order as the whole traversal does. The visited
//! triangles, and their order, are those of the traversal from the root.

use super::bvh_build::Bvh;
use crate::geom::{Aabb, DVec3};

/// Cells per axis of the finest grid at most (64³ cells of 8 bytes: 2 MiB).
pub const MAX_RESOLUTION: usize = 64;

/// An empty leaf range.
const EMPTY: (u32, u32) = (u32::MAX, 0);

/// The grid pyramid (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct EntryGrid {
    origin: DVec3,
    /// Cells per unit length of the finest grid, per axis.
    inv: DVec3,
    /// `log2` of the cells per axis of the finest grid.
    log_res: u32,
    /// `levels[k]`: `(res >> k)³` cells of inclusive leaf ranges, `x` fastest.
    levels: Vec<Vec<(u32, u32)>>,
    /// `occupied[k]`: one bit per cell of `levels[k]`, set when its range is not empty — a
    /// query away from G is answered from these (32 KiB at 64³) without touching the ranges.
    occupied: Vec<Vec<u64>>,
}

#[inline]
fn union(a: (u32, u32), b: (u32, u32)) -> (u32, u32) {
    (a.0.min(b.0), a.1.max(b.1))
}

impl EntryGrid {
    /// The grid for `bvh` (its leaves and root box already built), about two cells per axis
    /// per cube root of the triangle count, a power of two up to [`MAX_RESOLUTION`].
    pub fn build(bvh: &Bvh) -> EntryGrid {
        let n = bvh.leaf_boxes.len();
        if n == 0 {
            return EntryGrid::default();
        }
        let want = ((16 * n) as f64).cbrt().ceil() as usize;
        let res = want.next_power_of_two().clamp(1, MAX_RESOLUTION);
        let root = bvh.nodes[0].bbox;
        let extent = (root.max - root.min).max(DVec3::splat(f64::MIN_POSITIVE));
        let mut grid = EntryGrid {
            origin: root.min,
            inv: DVec3::splat(res as f64) / extent,
            log_res: res.trailing_zeros(),
            levels: Vec::new(),
            occupied: Vec::new(),
        };
        let mut base = vec![EMPTY; res * res * res];
        for (i, b) in bvh.leaf_boxes.iter().enumerate() {
            let (lo, hi) = (grid.cell(b.min, 0), grid.cell(b.max, 0));
            for z in lo[2]..=hi[2] {
                for y in lo[1]..=hi[1] {
                    for x in lo[0]..=hi[0] {
                        let c = &mut base[(z * res + y) * res + x];
                        *c = union(*c, (i as u32, i as u32));
                    }
                }
            }
        }
        grid.levels.push(base);
        let mut r = res;
        while r > 1 {
            let (fine, h) = (grid.levels.last().expect("a level"), r / 2);
            let mut coarse = vec![EMPTY; h * h * h];
            for z in 0..r {
                for y in 0..r {
                    for x in 0..r {
                        let c = &mut coarse[((z / 2) * h + y / 2) * h + x / 2];
                        *c = union(*c, fine[(z * r + y) * r + x]);
                    }
                }
            }
            grid.levels.push(coarse);
            r = h;
        }
        grid.occupied = grid
            .levels
            .iter()
            .map(|cells| {
                let mut bits = vec![0u64; cells.len().div_ceil(64)];
                for (i, c) in cells.iter().enumerate() {
                    if c.0 <= c.1 {
                        bits[i / 64] |= 1 << (i % 64);
                    }
                }
                bits
            })
            .collect();
        grid
    }

    /// The cell of `v` at level `level` (clamped to the grid).
    #[inline]
    fn cell(&self, v: DVec3, level: u32) -> [usize; 3] {
        let top = (1i64 << self.log_res) - 1;
        // `as i64` truncates towards zero (NaN to 0): on `[0, ∞)` that is `floor`, and every
        // value below 0 is clamped to cell 0 either way, so no `floor` call is needed (without
        // SSE4.1 it is a libm call, ~1 % of a run).
        let f = (v - self.origin) * self.inv;
        [f.x, f.y, f.z].map(|c| ((c as i64).clamp(0, top) >> level) as usize)
    }

    /// The range of leaves whose boxes can overlap the box `b`; `None` when there is none.
    #[inline]
    pub fn leaves(&self, b: &Aabb) -> Option<(u32, u32)> {
        if self.levels.is_empty() {
            return None;
        }
        let (lo, hi) = (self.cell(b.min, 0), self.cell(b.max, 0));
        // The finest level at which the box spans at most two cells per axis.
        let mut level = 0;
        while (0..3).any(|k| (hi[k] >> level) - (lo[k] >> level) > 1) {
            level += 1;
        }
        let res = 1usize << (self.log_res - level);
        let (cells, bits) = (&self.levels[level as usize], &self.occupied[level as usize]);
        let (lo, hi) = (lo.map(|c| c >> level), hi.map(|c| c >> level));
        let mut range = EMPTY;
        for z in lo[2]..=hi[2] {
            for y in lo[1]..=hi[1] {
                for x in lo[0]..=hi[0] {
                    let i = (z * res + y) * res + x;
                    if bits[i / 64] & (1 << (i % 64)) != 0 {
                        range = union(range, cells[i]);
                    }
                }
            }
        }
        (range.0 <= range.1).then_some(range)
    }
}

impl Bvh {
    /// The deepest node holding every leaf of the inclusive range `[lo, hi]` (a descent by the
    /// nodes' leaf ranges).
    #[inline]
    pub(crate) fn entry_node(&self, (lo, hi): (u32, u32)) -> u32 {
        let mut n = 0u32;
        loop {
            let node = &self.nodes[n as usize];
            if node.is_leaf() {
                return n;
            }
            let holds = |c: u32| {
                let (a, b) = self.node_range[c as usize];
                a <= lo && hi < b
            };
            n = if holds(node.first) {
                node.first
            } else if holds(node.first + 1) {
                node.first + 1
            } else {
                return n;
            };
        }
    }
}
