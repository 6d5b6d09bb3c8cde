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
//! this graph (union–find over pieces, joined at equal node keys as the pieces arrive: an edge
//! node is looked up in a per-edge list, a pierce node among the current triangle's).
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

/// A node of the boundary graph: a crossing of edge `e` by plane `i`, or the point where the
/// Voronoi edge of planes `i < j` pierces the current triangle (its key includes the triangle
/// implicitly: such nodes are matched within one triangle).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Node {
    Edge(u32, u32),
    Pierce(u32, u32),
}

#[inline]
fn edge_node(e: u32, i: usize) -> Node {
    Node::Edge(e, i as u32)
}

#[inline]
fn pierce_node(i: usize, j: usize) -> Node {
    Node::Pierce(i.min(j) as u32, i.max(j) as u32)
}

const NONE: u32 = u32::MAX;

/// The pieces of `∂W` found so far, joined as they arrive: pieces with an equal node are
/// merged in a union–find, so the number of curves is the number of pieces minus the
/// successful merges. Edge nodes are found through a per-edge list (stamped per call, so the
/// per-edge arrays are never cleared); pierce nodes in a short per-triangle list. No sort.
#[derive(Clone, Debug, Default)]
pub(crate) struct BoundaryGraph {
    pieces: u32,
    merges: u32,
    parent: Vec<u32>,
    /// Per edge of G: the call stamp and the head of its list in `edge_ends`.
    edge_stamp: Vec<u32>,
    edge_head: Vec<u32>,
    stamp: u32,
    /// `(plane, piece, next)`: the pieces ending on an edge, one list per edge.
    edge_ends: Vec<(u32, u32, u32)>,
    /// `(node, piece)`: the pierce nodes of the current triangle.
    pierces: Vec<(Node, u32)>,
}

impl BoundaryGraph {
    /// Forgets all pieces (keeps the buffers), for a surface with `edges` edges.
    pub(crate) fn clear(&mut self, edges: usize) {
        self.pieces = 0;
        self.merges = 0;
        self.parent.clear();
        self.edge_ends.clear();
        if self.edge_stamp.len() != edges {
            self.edge_stamp.clear();
            self.edge_stamp.resize(edges, 0);
            self.edge_head.resize(edges, NONE);
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.edge_stamp.fill(0);
            self.stamp = 1;
        }
    }

    /// The number of closed curves formed by the pieces (components of the graph).
    pub(crate) fn cycles(&mut self) -> usize {
        (self.pieces - self.merges) as usize
    }

    /// Adds a piece with end nodes `ends`, merging it with the pieces sharing a node.
    fn add_piece(&mut self, ends: [Node; 2]) {
        let piece = self.pieces;
        self.pieces += 1;
        self.parent.push(piece);
        for node in ends {
            match node {
                Node::Edge(e, i) => self.add_edge_end(e as usize, i, piece),
                Node::Pierce(..) => {
                    for k in 0..self.pierces.len() {
                        let (other, p) = self.pierces[k];
                        if other == node {
                            self.merge(piece, p);
                        }
                    }
                    self.pierces.push((node, piece));
                }
            }
        }
    }

    /// Records that `piece` ends where plane `i` crosses edge `e`.
    fn add_edge_end(&mut self, e: usize, i: u32, piece: u32) {
        if self.edge_stamp[e] != self.stamp {
            self.edge_stamp[e] = self.stamp;
            self.edge_head[e] = NONE;
        }
        let mut at = self.edge_head[e];
        while at != NONE {
            let (plane, other, next) = self.edge_ends[at as usize];
            if plane == i {
                self.merge(piece, other);
            }
            at = next;
        }
        let next = self.edge_head[e];
        self.edge_head[e] = self.edge_ends.len() as u32;
        self.edge_ends.push((i, piece, next));
    }

    /// Merges the curves of pieces `a` and `b`, counting a merge when they differ.
    fn merge(&mut self, a: u32, b: u32) {
        let (ra, rb) = (find(&mut self.parent, a), find(&mut self.parent, b));
        if ra != rb {
            self.parent[ra as usize] = rb;
            self.merges += 1;
        }
    }
}

/// Adds to `graph` every boundary piece of a triangle: `edges` are its edges (edge `k`
/// joins corners `k` and `k + 1`), `cut` the ids of the planes cutting `t` (ascending) and
/// `values[a][k]` = `h_i(corner k)` for plane `i = cut[a]`. Only cutting planes can clip a
/// piece: a plane with all three corners inside contains the triangle. The values of plane `j`
/// at a crossing are interpolated from the corner values (exactly what both triangles of the
/// edge compute, and never positive when both corner values are not), so the two pieces
/// meeting at an edge node agree.
pub(crate) fn boundary_pieces(
    edges: &[u32; 3],
    values: &[[f64; 3]],
    cut: &[usize],
    graph: &mut BoundaryGraph,
) {
    graph.pierces.clear();
    for (a, &i) in cut.iter().enumerate() {
        let v = values[a];
        // Each end: (corner lo, corner hi, node key).
        let mut ends = [(0usize, 0usize, Node::Edge(0, 0)); 2];
        let mut n = 0;
        for k in 0..3 {
            let j = (k + 1) % 3;
            if (v[k] > 0.0) == (v[j] > 0.0) {
                continue;
            }
            let (lo, hi) = if v[k] > 0.0 { (j, k) } else { (k, j) };
            if n < 2 {
                ends[n] = (lo, hi, edge_node(edges[k], i));
            }
            n += 1;
        }
        if n != 2 {
            continue;
        }
        if let Some(ends) = clip_piece(i, ends, v, values, cut) {
            graph.add_piece(ends);
        }
    }
}

/// Clips the piece of plane `i` (corner values `v`) by the other cutting planes, replacing a
/// clipped end's key by the key of the plane that bound it; `None` when nothing is left. The
/// ends' parameters (divisions) are only computed when another plane cuts the triangle.
fn clip_piece(
    i: usize,
    ends: [(usize, usize, Node); 2],
    v: [f64; 3],
    values: &[[f64; 3]],
    cut: &[usize],
) -> Option<[Node; 2]> {
    let (mut key0, mut key1) = (ends[0].2, ends[1].2);
    if cut.len() == 1 {
        return Some([key0, key1]);
    }
    let ends = ends.map(|(lo, hi, _)| (lo, hi, (v[lo] / (v[lo] - v[hi])).clamp(0.0, 1.0)));
    let value = |b: usize, (lo, hi, s): (usize, usize, f64)| {
        let v = values[b];
        v[lo] + s * (v[hi] - v[lo])
    };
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
                    (t0, key0) = (s, pierce_node(i, j));
                } else if !p_out && s < t1 {
                    (t1, key1) = (s, pierce_node(i, j));
                }
            }
        }
    }
    (t0 <= t1).then_some([key0, key1])
}
