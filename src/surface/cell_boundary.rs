//! The boundary cycles of `W = G ∩ V` (a diagnostic of `clip_cell`): how many closed curves
//! bound the part of G inside a Voronoi cell. With the components `c` and the Euler
//! characteristic `χ = #v - #e + #g`, the genus of W follows from `χ = 2c - 2g - b`; Lemma 11 of
//! Dey, Li and Ray (IMR 2005) is about cells whose W has two or more boundaries.
//!
//! Math. Since G is closed, `∂W = G ∩ ∂V`, a union of curves in the facets of V. In a triangle
//! `t` cut by the bisector plane `i`, the zero set of `h_i` is a segment between two crossings
//! of `t`'s edges; clipped by the other halfspaces it is a piece of `∂W`. A piece ends either on
//! an edge `e` of G (node `(e, i)`, shared with the piece of plane `i` in the other triangle of
//! `e`) or where plane `j` cut it inside `t` (node `(t, {i, j})`: the point where the Voronoi
//! edge of planes `i` and `j` pierces `t`, shared with the piece of plane `j` in `t`). Each node
//! joins two pieces, so the pieces form closed curves; the count is the number of components of
//! this graph (union–find over pieces, joined at equal node keys).
//!
//! Consistency: crossings use the same tie-break as `clip_facet` (a corner with `h_i <= 0` is
//! inside) and every value along a piece is interpolated from the corner values, so both
//! triangles of an edge compute the same numbers for their edge node. Keys are combinatorial and
//! name one point each, so two different curves are never merged; but where a Voronoi edge
//! passes (within rounding) through an edge or vertex of G, or a Voronoi vertex lies on G, the
//! two pieces meeting there may name their common end differently and a curve is split: the
//! count is then an upper bound (seen on the exact lattice cases of `tests/surface_clip_cell.rs`).
//! `#v`, `#e`, `#g` and the components do not depend on it.

use super::halfspace::find;

/// A node of the boundary graph: `(kind, id, plane i, plane j)` packed in one key.
type NodeKey = u128;

#[inline]
fn edge_node(e: u32, i: usize) -> NodeKey {
    (e as u128) << 64 | (i as u128) << 32 | u32::MAX as u128
}

#[inline]
fn pierce_node(t: u32, i: usize, j: usize) -> NodeKey {
    1u128 << 127 | (t as u128) << 64 | (i.min(j) as u128) << 32 | i.max(j) as u128
}

/// The pieces of `∂W` found so far: the two end keys of each, tagged with its number.
#[derive(Clone, Debug, Default)]
pub(crate) struct BoundaryGraph {
    nodes: Vec<(NodeKey, u32)>,
    pieces: u32,
    parent: Vec<u32>,
}

impl BoundaryGraph {
    /// Forgets all pieces (keeps the buffers).
    pub(crate) fn clear(&mut self) {
        self.nodes.clear();
        self.pieces = 0;
    }

    /// The number of closed curves formed by the pieces (components of the graph).
    pub(crate) fn cycles(&mut self) -> usize {
        let parent = &mut self.parent;
        parent.clear();
        parent.extend(0..self.pieces);
        self.nodes.sort_unstable();
        for pair in self.nodes.windows(2) {
            if pair[0].0 == pair[1].0 {
                let (a, b) = (find(parent, pair[0].1), find(parent, pair[1].1));
                parent[a as usize] = b;
            }
        }
        (0..self.pieces).filter(|&x| find(parent, x) == x).count()
    }
}

/// Adds to `graph` every boundary piece of triangle `t`: `edges` are its edges (edge `k`
/// joins corners `k` and `k + 1`), `cut` the ids of the planes cutting `t` (ascending) and
/// `values[a][k]` = `h_i(corner k)` for plane `i = cut[a]`. Only cutting planes can clip a
/// piece: a plane with all three corners inside contains the triangle. The values of plane `j`
/// at a crossing are interpolated from the corner values (exactly what both triangles of the
/// edge compute, and never positive when both corner values are not), so the two pieces
/// meeting at an edge node agree.
pub(crate) fn boundary_pieces(
    t: u32,
    edges: &[u32; 3],
    values: &[[f64; 3]],
    cut: &[usize],
    graph: &mut BoundaryGraph,
) {
    for (a, &i) in cut.iter().enumerate() {
        let v = values[a];
        // Each end: (corner lo, corner hi, parameter from lo, node key).
        let mut ends = [(0usize, 0usize, 0.0f64, 0u128); 2];
        let mut n = 0;
        for k in 0..3 {
            let j = (k + 1) % 3;
            if (v[k] > 0.0) == (v[j] > 0.0) {
                continue;
            }
            let (lo, hi) = if v[k] > 0.0 { (j, k) } else { (k, j) };
            if n < 2 {
                let s = (v[lo] / (v[lo] - v[hi])).clamp(0.0, 1.0);
                ends[n] = (lo, hi, s, edge_node(edges[k], i));
            }
            n += 1;
        }
        if n != 2 {
            continue;
        }
        if let Some([a, b]) = clip_piece(t, i, ends, values, cut) {
            graph.nodes.push((a, graph.pieces));
            graph.nodes.push((b, graph.pieces));
            graph.pieces += 1;
        }
    }
}

/// Clips the piece of plane `i` by the other cutting planes, replacing a clipped end's key by
/// the key of the plane that bound it; `None` when nothing is left.
fn clip_piece(
    t: u32,
    i: usize,
    ends: [(usize, usize, f64, NodeKey); 2],
    values: &[[f64; 3]],
    cut: &[usize],
) -> Option<[NodeKey; 2]> {
    let value = |b: usize, (lo, hi, s, _): (usize, usize, f64, NodeKey)| {
        let v = values[b];
        v[lo] + s * (v[hi] - v[lo])
    };
    let (mut key0, mut key1) = (ends[0].3, ends[1].3);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (b, &j) in cut.iter().enumerate() {
        if j == i {
            continue;
        }
        let (vp, vq) = (value(b, ends[0]), value(b, ends[1]));
        match (vp > 0.0, vq > 0.0) {
            (true, true) => return None,
            (false, false) => {}
            (p_out, _) => {
                let s = (vp / (vp - vq)).clamp(0.0, 1.0);
                if p_out && s > t0 {
                    (t0, key0) = (s, pierce_node(t, i, j));
                } else if !p_out && s < t1 {
                    (t1, key1) = (s, pierce_node(t, i, j));
                }
            }
        }
    }
    (t0 <= t1).then_some([key0, key1])
}
