//! The Voronoi diagram as the dual of the tetrahedralization.
//!
//! Voronoi vertex = circumcenter of a finite tetrahedron (computed on demand relative to its
//! first vertex, see [`crate::geom::construct`]); Voronoi edge = dual of a facet (the segment
//! between the circumcenters of its two tetrahedra, or, for a hull facet, the ray from the
//! finite circumcenter along the outward facet normal); Voronoi facet = dual of an edge (the
//! polygon of the circumcenters of the tetrahedra around it, unbounded when one of them is
//! infinite); Voronoi cell of `v` = dual of `v` (cut out by the bisectors with its Delaunay
//! neighbours, with the circumcenters of its incident tetrahedra as vertices, unbounded iff
//! `v` is on the hull).

use super::tds::is_even_permutation;
use super::{Delaunay, TetId, VertexId, INFINITE, NO_TET};
use crate::geom::construct::{tet_circumcenter, tri_normal};
use glam::DVec3;

/// The Voronoi edge dual to a Delaunay facet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VoronoiEdge {
    /// Between the circumcenters of the two finite tetrahedra sharing the facet (in the order
    /// `t`, neighbour of `t`).
    Segment(DVec3, DVec3),
    /// A hull facet: from the finite tetrahedron's circumcenter, `dir` = unit facet normal
    /// pointing away from the finite tetrahedron (out of the hull).
    Ray {
        /// The finite tetrahedron's circumcenter.
        origin: DVec3,
        /// Unit outward normal of the hull facet.
        dir: DVec3,
    },
}

impl Delaunay {
    /// Circumcenter of the finite tetrahedron `t` (`DVec3::INFINITY` for an infinite one).
    pub fn circumcenter(&self, t: TetId) -> DVec3 {
        if self.is_infinite(t) {
            return DVec3::INFINITY;
        }
        // In the lexicographic order of the positions, so the same four points give the same
        // rounded centre whatever their order in the tetrahedron: the centre of a nearly flat
        // tetrahedron is ill-conditioned, and a rebuild from scratch (`refine::verify`) must
        // see the Voronoi vertices the refinement saw.
        // A sorting network of five compare-exchanges (distinct vertices have distinct
        // positions, so the order is total and any sort gives the same result).
        let mut p = self.tet_points(t);
        let lt = |x: DVec3, y: DVec3| {
            x.x.total_cmp(&y.x)
                .then(x.y.total_cmp(&y.y))
                .then(x.z.total_cmp(&y.z))
                .is_lt()
        };
        for (i, j) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
            if lt(p[j], p[i]) {
                p.swap(i, j);
            }
        }
        tet_circumcenter(p[0], p[1], p[2], p[3])
    }

    /// The Voronoi edge dual to the facet of `t` opposite vertex `i`. The facet's vertices must
    /// be finite; for a facet with the infinite vertex the result is a ray with infinite origin
    /// and zero direction.
    pub fn facet_dual(&self, t: TetId, i: usize) -> VoronoiEdge {
        let n = self.tds.neighbor(t, i);
        let (t_inf, n_inf) = (self.is_infinite(t), self.is_infinite(n));
        match (t_inf, n_inf) {
            (false, false) => VoronoiEdge::Segment(self.circumcenter(t), self.circumcenter(n)),
            (false, true) => {
                let [a, b, c] = self.facet_vertices(t, i).map(|v| self.position(v));
                VoronoiEdge::Ray {
                    origin: self.circumcenter(t),
                    dir: tri_normal(a, b, c).normalize(),
                }
            }
            (true, false) if self.tds.v(t)[i] == INFINITE => {
                self.facet_dual(n, self.mirror_index(t, i))
            }
            _ => VoronoiEdge::Ray {
                origin: DVec3::INFINITY,
                dir: DVec3::ZERO,
            },
        }
    }

    /// All alive tetrahedra incident to `v`, cleared then appended (the vertices of the
    /// Voronoi cell of `v`; infinite ones mean it is unbounded). A fresh [`StarScratch`]: the
    /// duplicate check is a linear scan of the (small) star; loops that ask for many stars use
    /// [`Delaunay::star_into`] with one scratch.
    pub fn incident_tets(&self, v: VertexId, out: &mut Vec<TetId>) {
        self.star_into(v, &mut StarScratch::default(), out);
    }

    /// The star of `v`, cleared then appended to `out`: a walk across the facets through `v`.
    /// The crate's one vertex-star walk. A scratch that is reused marks each tetrahedron slot
    /// with its current stamp, so one visit costs O(1), the walk is linear in the size of the
    /// star, and nothing is allocated once the stamps have grown to the number of slots. A
    /// fresh scratch checks duplicates by a linear scan of `out` while the star is small (its
    /// stamps would cost a memset of one entry per slot) and by a small hash set sized to the
    /// star beyond [`LINEAR_LIMIT`] tetrahedra.
    pub fn star_into(&self, v: VertexId, scratch: &mut StarScratch, out: &mut Vec<TetId>) {
        out.clear();
        let start = self.vertex_tet[v as usize];
        if start == NO_TET {
            return;
        }
        let mark = scratch.next_mark();
        scratch.visit(start, mark, out);
        let mut next = 0;
        while next < out.len() {
            let t = out[next];
            next += 1;
            let (vs, ns) = (self.tds.v(t), self.tds.adj_of(t));
            for i in 0..4 {
                if vs[i] != v {
                    scratch.visit(ns[i] >> 2, mark, out);
                }
            }
        }
    }

    /// The finite Delaunay neighbours of `v` (the sites whose bisectors bound its Voronoi
    /// cell), cleared then appended, in increasing order.
    pub fn vertex_neighbors(&self, v: VertexId, out: &mut Vec<VertexId>) {
        let mut tets = Vec::new();
        self.incident_tets(v, &mut tets);
        out.clear();
        for t in tets {
            out.extend(self.tds.v(t).iter().filter(|&&u| u != v && u != INFINITE));
        }
        out.sort_unstable();
        out.dedup();
    }

    /// True when `v` is on the convex hull (its Voronoi cell is unbounded).
    pub fn is_hull_vertex(&self, v: VertexId) -> bool {
        let mut tets = Vec::new();
        self.incident_tets(v, &mut tets);
        tets.iter().any(|&t| self.is_infinite(t))
    }

    /// The tetrahedra around the edge `(a, b)` of `t`, in cyclic order starting at `t`, turning
    /// positively (right-hand rule) about the direction `a → b`. Their circumcenters are the
    /// vertices of the Voronoi facet dual to the edge; an infinite one means it is unbounded.
    /// Cleared then appended; empty when `a` or `b` is not a vertex of `t`.
    pub fn edge_ring(&self, t: TetId, a: VertexId, b: VertexId, out: &mut Vec<TetId>) {
        out.clear();
        let (Some(ia), Some(ib)) = (self.tds.index_of(t, a), self.tds.index_of(t, b)) else {
            return;
        };
        if ia == ib {
            return;
        }
        let mut rest = (0..4).filter(|&k| k != ia && k != ib);
        let (k, l) = (rest.next().unwrap_or(0), rest.next().unwrap_or(0));
        let v = self.tds.v(t);
        // The tetrahedron (a, b, end, start), positively oriented, spans the angle from
        // `start` to `end` about a → b; the next one is across the face opposite `start`.
        let (mut end, mut start) = if is_even_permutation([ia, ib, k, l]) {
            (v[k], v[l])
        } else {
            (v[l], v[k])
        };
        let mut cur = t;
        loop {
            out.push(cur);
            let i = self.tds.index_of(cur, start).unwrap_or(0);
            cur = self.tds.neighbor(cur, i);
            if cur == t || out.len() > self.tds.alive {
                return;
            }
            let new = self
                .tds
                .v(cur)
                .into_iter()
                .find(|&u| u != a && u != b && u != end)
                .unwrap_or(INFINITE);
            (start, end) = (end, new);
        }
    }
}

/// Reusable visit marks for [`Delaunay::star_into`]: stamps per tetrahedron slot for a scratch
/// that walks many stars ([`StarScratch::reused`]), or, for a fresh one, a linear scan of the
/// star while it is small and then a small open-addressing set sized to the star (never an
/// array sized to the number of slots: a one-shot walk must not cost a memset of the whole
/// tetrahedralization).
#[derive(Clone, Debug, Default)]
pub struct StarScratch {
    stamp: Vec<u32>,
    mark: u32,
    /// The hash set of a one-shot walk beyond [`LINEAR_LIMIT`] (`EMPTY` = free slot).
    set: Vec<u32>,
}

/// Stars up to this size are deduplicated by a linear scan when the scratch has no stamps yet.
pub const LINEAR_LIMIT: usize = 48;

/// A free slot of [`StarScratch::set`].
const EMPTY: u32 = u32::MAX;

impl StarScratch {
    fn next_mark(&mut self) -> u32 {
        self.set.clear();
        self.mark = self.mark.wrapping_add(1);
        if self.mark == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.mark = 1;
        }
        self.mark
    }

    /// A scratch that dedups by stamps from the first walk: for a caller that walks many stars
    /// (the refiner), whose stamps grow once to the number of slots.
    pub fn reused() -> StarScratch {
        StarScratch {
            stamp: vec![0],
            mark: 0,
            set: Vec::new(),
        }
    }

    #[inline(always)]
    fn visit(&mut self, t: TetId, mark: u32, out: &mut Vec<TetId>) {
        if self.stamp.is_empty() {
            if out.len() < LINEAR_LIMIT {
                if !out.contains(&t) {
                    out.push(t);
                }
                return;
            }
            if self.set_insert(t, out) {
                out.push(t);
            }
            return;
        }
        let i = t as usize;
        if self.stamp.len() <= i {
            self.stamp.resize(i + 1 + i / 2, 0);
        }
        if self.stamp[i] != mark {
            self.stamp[i] = mark;
            out.push(t);
        }
    }

    /// Inserts `t` into the one-shot set (built from `out`, the tetrahedra visited so far, when
    /// it is empty or over half full); true when it was not there.
    #[cold]
    fn set_insert(&mut self, t: TetId, out: &[TetId]) -> bool {
        if self.set.len() < 4 * (out.len() + 1) {
            let size = (8 * (out.len() + 1)).next_power_of_two();
            self.set.clear();
            self.set.resize(size, EMPTY);
            for &u in out {
                Self::probe(&mut self.set, u);
            }
        }
        Self::probe(&mut self.set, t)
    }

    /// Puts `t` into the open-addressing `set`; true when it was not there.
    fn probe(set: &mut [u32], t: TetId) -> bool {
        let mask = set.len() - 1;
        let mut i = (t.wrapping_mul(0x9e37_79b9) >> 7) as usize & mask;
        loop {
            match set[i] {
                EMPTY => {
                    set[i] = t;
                    return true;
                }
                u if u == t => return false,
                _ => i = (i + 1) & mask,
            }
        }
    }
}
