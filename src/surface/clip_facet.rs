//! `F ∩ G` for a Voronoi facet `F` dual to the Delaunay edge `(q, p)`: its pieces, how many are
//! closed cycles, and its furthest point from `q` (FCycle, Dey, Li and Ray, IMR 2005, section
//! 2.2: "if `F ∩ G` has a cycle, return the point of `F ∩ G` furthest from `q`", a crossing of
//! an edge of G with `F`).
//!
//! Math. `F` is the bisector plane `β(x) = (p - q) · (x - (p + q) / 2) = 0` cut by the closed
//! halfspaces `|x - q| <= |x - r|` of the other vertices `r` around the edge. The plane meets a
//! triangle of G in a segment between two crossings of its edges; a crossing of edge `e` is a
//! node, a triangle's segment joins its two nodes. Every crossed edge has two triangles, so
//! without the halfspaces the segments form closed cycles; a segment is cut where it leaves the
//! convex `F`, and since `F` is convex a segment whose two nodes lie in `F` lies in `F` entirely.
//! Pieces are the components of the node graph (union–find) plus segments cut at both ends
//! (whose middle crosses `F`); a piece is a cycle iff every node of it has two whole segments.
//! On an open G (feature protection) a crossed boundary edge has one triangle, so its node has
//! at most one segment and a piece through it is an arc ending on G's boundary, never a cycle.
//!
//! Tie-break on the plane: a vertex of G with `β <= 0` (evaluated in `f64`, always from the same
//! inputs) counts as on `q`'s side, so the plane never passes through a vertex; it is as if the
//! plane were pushed an infinitesimal amount towards `p`. The result is always a 1-manifold, and
//! a triangle lying in the plane is not crossed. A crossing is computed from the `q`-side end of
//! its edge, so both triangles of the edge get the same point (a vertex exactly on the plane
//! gives the vertex itself). Nodes are in `F` iff all the halfspaces hold (closed).

use super::halfspace::{clip_interval, crossing, find, inside_all, set_planes, HalfSpace};
use super::oracle::{ClipScratch, FacetClip, SurfaceOracle};
use crate::geom::{Aabb, DVec3};

/// The plane of the facet of `(q, p)`: their bisector, or their power bisector when the
/// scratch holds weights (`[q, p, others…]`).
fn facet_plane(scratch: &ClipScratch, q: DVec3, p: DVec3) -> HalfSpace {
    match scratch.weights.as_slice() {
        [] => HalfSpace::bisector(q, p),
        w => HalfSpace::power_bisector(q, w[0], p, w[1]),
    }
}

/// One triangle's segment of `β = 0` between its two crossed edges.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FacetSegment {
    pub(crate) triangle: u32,
    pub(crate) edges: [u32; 2],
    pub(crate) points: [DVec3; 2],
    pub(crate) inside: [bool; 2],
}

impl SurfaceOracle {
    /// `F ∩ G` for the facet of `(q, p)` cut by the bisectors against `others` (module docs).
    /// `facet_box` must contain `F ∩ bounds()` (pass `bounds()` for an unbounded facet).
    /// Non-finite `others` are ignored; a non-finite or degenerate edge (`q == p`) gives an
    /// empty answer.
    pub fn clip_facet(
        &self,
        q: DVec3,
        p: DVec3,
        others: &[DVec3],
        facet_box: Aabb,
        scratch: &mut ClipScratch,
    ) -> FacetClip {
        if !q.is_finite() || !p.is_finite() || q == p {
            return FacetClip {
                empty: true,
                ..FacetClip::default()
            };
        }
        set_planes(scratch, q, others, 2);
        scratch.planes.retain(|h| h.normal != p - q);
        let plane = facet_plane(scratch, q, p);
        let query = facet_box.expand(1e-9 * self.bounds.diagonal());
        let mut segments = std::mem::take(&mut scratch.segments);
        segments.clear();
        let planes = std::mem::take(&mut scratch.planes);
        self.bvh.for_each_in_box(
            &query,
            |b| {
                let (lo, hi) = plane.box_range(b);
                lo <= 0.0 && hi >= 0.0 && planes.iter().all(|h| h.box_range(b).0 <= 0.0)
            },
            |i| self.push_segment(self.bvh.order[i], &plane, &planes, &mut segments),
        );
        scratch.planes = planes;
        let mut clip = self.assemble_facet(q, &segments, scratch);
        patch_cycles(&mut clip, q, &segments, scratch);
        scratch.segments = segments;
        clip
    }

    /// [`SurfaceOracle::clip_facet`] over all triangles without the BVH (for tests).
    pub fn clip_facet_brute(
        &self,
        q: DVec3,
        p: DVec3,
        others: &[DVec3],
        scratch: &mut ClipScratch,
    ) -> FacetClip {
        set_planes(scratch, q, others, 2);
        scratch.planes.retain(|h| h.normal != p - q);
        let plane = facet_plane(scratch, q, p);
        let mut segments = Vec::new();
        for t in 0..self.surface.triangles.len() as u32 {
            self.push_segment(t, &plane, &scratch.planes, &mut segments);
        }
        let mut clip = self.assemble_facet(q, &segments, scratch);
        patch_cycles(&mut clip, q, &segments, scratch);
        clip
    }

    /// Adds the segment of `plane` in triangle `t`, if the plane crosses it.
    fn push_segment(
        &self,
        t: u32,
        plane: &HalfSpace,
        planes: &[HalfSpace],
        out: &mut Vec<FacetSegment>,
    ) {
        let s = &self.surface;
        let tri = s.triangles[t as usize];
        let value = |v: u32| plane.value(s.positions[v as usize]);
        let values = tri.map(value);
        let side = values.map(|v| v > 0.0);
        let mut seg = FacetSegment {
            triangle: t,
            edges: [0; 2],
            points: [DVec3::ZERO; 2],
            inside: [false; 2],
        };
        let mut n = 0;
        for k in 0..3 {
            let j = (k + 1) % 3;
            if side[k] == side[j] {
                continue;
            }
            let (lo, hi) = if side[k] { (j, k) } else { (k, j) };
            let x = crossing(
                s.positions[tri[lo] as usize],
                values[lo],
                s.positions[tri[hi] as usize],
                values[hi],
            );
            seg.edges[n] = s.triangle_edges[t as usize][k];
            seg.points[n] = x;
            seg.inside[n] = inside_all(planes, x);
            n += 1;
        }
        if n == 2 {
            out.push(seg);
        }
    }

    /// Builds the node graph of the segments and reads off pieces, cycles and furthest points.
    fn assemble_facet(
        &self,
        q: DVec3,
        segs: &[FacetSegment],
        scratch: &mut ClipScratch,
    ) -> FacetClip {
        let mut out = FacetClip::default();
        let mut best = -1.0f64;
        let consider = |x: DVec3, t: u32, best: &mut f64, furthest: &mut Option<(DVec3, u32)>| {
            let d = (x - q).length();
            if d > *best {
                *best = d;
                *furthest = Some((x, t));
            }
        };
        // Nodes: the crossed edges whose crossing lies in F, sorted by edge for lookup.
        let nodes = &mut scratch.facet_nodes;
        nodes.clear();
        for seg in segs {
            for k in 0..2 {
                if seg.inside[k] {
                    nodes.push((seg.edges[k], seg.points[k]));
                }
            }
        }
        nodes.sort_unstable_by_key(|n| n.0);
        nodes.dedup_by_key(|n| n.0);
        let parent = &mut scratch.parent;
        parent.clear();
        parent.extend(0..nodes.len() as u32);
        let whole = &mut scratch.flags;
        whole.clear();
        whole.resize(nodes.len(), 0);
        let index = |e: u32| {
            nodes
                .binary_search_by_key(&e, |n| n.0)
                .map_or(u32::MAX, |i| i as u32)
        };
        for seg in segs {
            if seg.inside == [true, true] {
                let [i0, i1] = seg.edges.map(index);
                let (r0, r1) = (find(parent, i0), find(parent, i1));
                parent[r0 as usize] = r1;
                whole[i0 as usize] += 1;
                whole[i1 as usize] += 1;
                continue;
            }
            let Some((x0, x1)) = clip_segment(seg, &scratch.planes) else {
                continue;
            };
            consider(x0, seg.triangle, &mut best, &mut out.furthest);
            consider(x1, seg.triangle, &mut best, &mut out.furthest);
            if seg.inside == [false, false] {
                out.pieces += 1;
            }
        }
        // Group the nodes by component; a component is a cycle iff each node has two whole
        // segments.
        let groups = &mut scratch.edge_state;
        groups.clear();
        for i in 0..nodes.len() as u32 {
            let (e, x) = nodes[i as usize];
            consider(x, self.edge_triangle(e), &mut best, &mut out.furthest);
            groups.push((find(parent, i), i));
        }
        groups.sort_unstable();
        let mut cycle_best = -1.0f64;
        for group in groups.chunk_by(|a, b| a.0 == b.0) {
            out.pieces += 1;
            if group.iter().all(|g| whole[g.1 as usize] == 2) {
                out.cycles += 1;
                for &(_, i) in group {
                    let (e, x) = nodes[i as usize];
                    let t = self.edge_triangle(e);
                    consider(x, t, &mut cycle_best, &mut out.furthest_on_cycle);
                }
            }
        }
        out.empty = out.pieces == 0;
        out
    }
}

/// With a patch table in `scratch` (feature protection), the cycles of `F ∩ σ` per patch
/// (`patch_pieces::facet_cycles`).
fn patch_cycles(
    clip: &mut FacetClip,
    q: DVec3,
    segments: &[FacetSegment],
    scratch: &mut ClipScratch,
) {
    if let Some(table) = &scratch.patch_table {
        (clip.patch_cycles, clip.furthest_on_patch_cycle) =
            super::patch_pieces::facet_cycles(table, q, segments, &mut scratch.parent);
    }
}

/// The part of a segment inside all halfspaces, as its two end points.
fn clip_segment(seg: &FacetSegment, planes: &[HalfSpace]) -> Option<(DVec3, DVec3)> {
    let [p, q] = seg.points;
    let (t0, t1) = clip_interval(planes.iter().map(|h| (h.value(p), h.value(q))))?;
    Some((p + (q - p) * t0, p + (q - p) * t1))
}
