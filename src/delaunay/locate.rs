//! Point location by a remembering stochastic visibility walk, and nearest-vertex search.
//!
//! The walk (Devillers, Pion, Teillaud, *Walking in a triangulation*, 2002) moves from the
//! current tetrahedron across a face whose plane separates it from `p` (exact `orient3d`),
//! trying the faces in a random cyclic order so that it cannot cycle, and skipping the face it
//! came through. It stops in a finite tetrahedron whose closure contains `p`, or in an infinite
//! tetrahedron whose hull facet has `p` strictly beyond it. In a Delaunay triangulation the walk
//! is expected to visit O(distance) tetrahedra.
//!
//! The nearest vertex is found by a greedy walk over Delaunay neighbours, which is exact for a
//! Delaunay graph: `p` lies in the Voronoi cell of `v` iff no Delaunay neighbour of `v` is
//! closer to `p` than `v` (the cell is cut out by the bisectors with those neighbours).

use super::perturb::orient_replacing;
use super::{Delaunay, StarScratch, TetId, VertexId, INFINITE, NO_TET};
use crate::geom::predicates::Sign;
use glam::DVec3;

impl Delaunay {
    /// A tetrahedron containing `p`, walking from `hint` (or from the last insertion): a finite
    /// one whose closure contains `p`, or, for `p` outside the hull, an infinite one whose hull
    /// facet has `p` strictly beyond it. [`NO_TET`] before the set is 3-dimensional or for a
    /// non-finite `p`.
    pub fn locate(&self, p: DVec3, hint: Option<TetId>) -> TetId {
        if !self.is_3d() || !p.is_finite() {
            return NO_TET;
        }
        let mut rng = self.rng;
        self.walk(p, self.start_tet(hint), &mut rng)
            .unwrap_or_else(|t| t)
    }

    /// The walk's start: the hint when it is alive, else the last created tetrahedron.
    pub(super) fn start_tet(&self, hint: Option<TetId>) -> TetId {
        match hint {
            Some(t) if self.is_alive(t) => t,
            _ if self.is_alive(self.last) => self.last,
            _ => self.tds.iter().next().unwrap_or(NO_TET),
        }
    }

    /// The visibility walk from `t` (alive) to `p`; see the module doc. `Err` with the last
    /// tetrahedron when the walk was cut short (only with inconsistent predicates).
    pub(super) fn walk(&self, p: DVec3, mut t: TetId, rng: &mut u64) -> Result<TetId, TetId> {
        if let Some(k) = self.tds.infinite_index(t) {
            if orient_replacing(self.tet_points(t), k, p) == Sign::Positive {
                return Ok(t);
            }
            t = self.tds.neighbor(t, k);
        }
        let mut previous = NO_TET;
        // A visibility walk in a Delaunay triangulation never meets a tetrahedron twice
        // (Edelsbrunner's acyclicity theorem), so more steps than tetrahedra would mean
        // inconsistent predicates: stop rather than loop (the caller checks the result).
        let mut steps = 0;
        'walk: loop {
            steps += 1;
            if steps > self.tds.alive + 16 {
                return Err(t);
            }
            let v = self.tet_points(t);
            *rng ^= *rng << 13;
            *rng ^= *rng >> 7;
            *rng ^= *rng << 17;
            let first = (*rng >> 32) as usize;
            for s in 0..4 {
                let i = (first + s) & 3;
                let n = self.tds.neighbor(t, i);
                if n == previous {
                    continue;
                }
                if orient_replacing(v, i, p) == Sign::Negative {
                    previous = t;
                    t = n;
                    if self.tds.v(n).contains(&INFINITE) {
                        return Ok(n);
                    }
                    continue 'walk;
                }
            }
            return Ok(t);
        }
    }

    /// The finite vertex nearest to `p` (ties broken arbitrarily); 0 for an empty set or a
    /// non-finite `p`. Distances are compared in floating point.
    pub fn nearest_vertex(&self, p: DVec3, hint: Option<TetId>) -> VertexId {
        self.nearest_vertex_with(p, hint, &mut StarScratch::default(), &mut Vec::new())
    }

    /// [`Delaunay::nearest_vertex`] with the caller's star scratch and buffer: a greedy walk
    /// from the located tetrahedron's nearest corner to a closer vertex of its star while there
    /// is one (the nearest vertex is a Delaunay neighbour of any farther one on the way: the
    /// Delaunay graph contains the nearest-neighbour graph), without allocation.
    pub fn nearest_vertex_with(
        &self,
        p: DVec3,
        hint: Option<TetId>,
        scratch: &mut StarScratch,
        tets: &mut Vec<TetId>,
    ) -> VertexId {
        if !self.is_3d() {
            return self.nearest_by_scan(p);
        }
        let t = self.locate(p, hint);
        if t == NO_TET {
            return INFINITE;
        }
        let mut best = INFINITE;
        let mut best_d = f64::INFINITY;
        for v in self.tet_vertices(t) {
            if v != INFINITE && self.position(v).distance_squared(p) < best_d {
                best = v;
                best_d = self.position(v).distance_squared(p);
            }
        }
        loop {
            self.star_into(best, scratch, tets);
            let mut next = best;
            for &s in tets.iter() {
                for w in self.tet_vertices(s) {
                    if w != INFINITE {
                        let d = self.position(w).distance_squared(p);
                        if d < best_d {
                            (next, best_d) = (w, d);
                        }
                    }
                }
            }
            if next == best {
                return best;
            }
            best = next;
        }
    }

    /// Nearest vertex by scanning all vertices (only while the set is not 3-dimensional).
    fn nearest_by_scan(&self, p: DVec3) -> VertexId {
        (1..self.points.len())
            .min_by(|&a, &b| {
                let da = self.points[a].distance_squared(p);
                da.total_cmp(&self.points[b].distance_squared(p))
            })
            .map_or(INFINITE, |v| v as VertexId)
    }
}
