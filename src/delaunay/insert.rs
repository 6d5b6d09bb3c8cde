//! Bowyer–Watson insertion: locate, dig the cavity, star its boundary from the new vertex.
//!
//! The cavity is the set of tetrahedra in conflict with `p` (perturbed `insphere`, see
//! `perturb`), grown by a breadth-first search across faces from the located tetrahedron; every
//! face from a cavity tetrahedron to a non-conflicting one is a boundary facet. Each boundary
//! facet joined to `p` is a new tetrahedron that keeps the vertex order of the cavity
//! tetrahedron it came from (with `p` in place of the vertex it replaces: `p` is on the same
//! side of the facet), hence positively oriented. The new tetrahedra are glued to each other
//! across the faces through `p`, which correspond one-to-one to the edges of the cavity
//! boundary: an edge seen a second time in a small open-addressing hash table gives the pair.
//! All work is O(size of the cavity) and reuses the buffers of [`Work`].

use super::perturb::{insphere_perturbed, orient_replacing, power_perturbed};
use super::tds::{Tds, CAVITY_BIT};
use super::{Delaunay, InsertError, Insertion, TetId, VertexId, INFINITE, NO_TET};
use crate::geom::power::WeightedPoint;
use crate::geom::predicates::Sign;
use glam::DVec3;

/// A boundary facet of the cavity, already turned into the new tetrahedron it becomes.
#[derive(Clone, Copy, Debug)]
struct Facet {
    /// Vertices of the new tetrahedron (the new vertex at `apex`).
    verts: [VertexId; 4],
    /// Index of the new vertex.
    apex: usize,
    /// Corner of the tetrahedron outside the cavity, across the facet.
    outer: u32,
}

/// Scratch buffers of insertion, kept between insertions so that none allocates once warm.
#[derive(Clone, Debug, Default)]
pub(super) struct Work {
    /// Per vertex: `epoch` when already reported on the boundary.
    vertex_mark: Vec<u32>,
    /// Per vertex: `epoch` when seen on the boundary or among the redundant vertices of this
    /// insertion (regular triangulations only).
    seen: Vec<u32>,
    /// Vertices of the cavity on none of its boundary facets: made redundant by this
    /// insertion (regular triangulations only).
    redundant: Vec<VertexId>,
    /// Number of the current insertion.
    epoch: u32,
    /// Tetrahedra of the cavity, in search order (also the search queue).
    cavity: Vec<TetId>,
    /// Boundary facets of the cavity.
    facets: Vec<Facet>,
    /// The new tetrahedra, one per boundary facet, in the same order.
    created: Vec<TetId>,
    /// Open-addressing table of the boundary edges of this insertion: key `(min << 32) | max`,
    /// corner of the first new face seen through the edge, `epoch` of the insertion (entries
    /// of older epochs are empty, so the table needs no clearing).
    edges: Vec<(u64, u32, u32)>,
}

impl Work {
    /// Starts a new insertion: fresh vertex marks sized for `vertices` vertices.
    #[inline]
    fn begin(&mut self, vertices: usize) {
        if self.epoch == u32::MAX {
            self.vertex_mark.iter_mut().for_each(|m| *m = 0);
            self.seen.iter_mut().for_each(|m| *m = 0);
            self.edges.iter_mut().for_each(|e| *e = (0, 0, 0));
            self.epoch = 0;
        }
        self.epoch += 1;
        if self.vertex_mark.len() < vertices {
            self.vertex_mark
                .resize(vertices.max(2 * self.vertex_mark.len()), 0);
        }
        self.cavity.clear();
        self.facets.clear();
        self.created.clear();
        self.redundant.clear();
    }

    /// Grows the edge table to at least four slots per boundary facet (load at most 3/8).
    fn size_edge_table(&mut self) {
        let need = (4 * self.facets.len()).next_power_of_two().max(64);
        if self.edges.len() < need {
            self.edges = vec![(0, 0, 0); need];
        }
    }

    /// The new face through the boundary edge `a b`: the first time the edge is seen, records
    /// `corner` and returns `None`; the second time (each boundary edge has exactly two
    /// boundary facets) returns the recorded corner.
    #[inline]
    fn match_edge(&mut self, a: VertexId, b: VertexId, corner: u32) -> Option<u32> {
        let key = ((a.min(b) as u64) << 32) | a.max(b) as u64;
        let mask = self.edges.len() - 1;
        let shift = 64 - self.edges.len().trailing_zeros();
        let mut slot = (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> shift) as usize;
        loop {
            let (k, c, stamp) = self.edges[slot];
            if stamp != self.epoch {
                self.edges[slot] = (key, corner, self.epoch);
                return None;
            }
            if k == key {
                return Some(c);
            }
            slot = (slot + 1) & mask;
        }
    }
}

/// Largest coordinate magnitude accepted: the degree-5 in-sphere determinant of differences of
/// such coordinates stays below `f64::MAX`, so Shewchuk's predicates stay exact.
pub const MAX_COORDINATE: f64 = 1e60;

/// Largest weight magnitude accepted: with coordinates within [`MAX_COORDINATE`], the lifts
/// `|p − e|² − (w_p − w_e)` of the power test stay within the exact range of `geom::power`.
pub const MAX_WEIGHT: f64 = 1e120;

/// Finite and within [`MAX_COORDINATE`] (otherwise the insertion reports
/// [`InsertError::NonFinite`]).
#[inline]
fn is_in_range(p: DVec3) -> bool {
    p.is_finite() && p.abs().max_element() <= MAX_COORDINATE
}

/// The positions and weights that conflict tests read: `weights` is empty for a Delaunay
/// triangulation (`W = false`), parallel to `points` for a regular one (`W = true`).
#[derive(Clone, Copy)]
pub(super) struct Sites<'a> {
    pub points: &'a [DVec3],
    pub weights: &'a [f64],
}

/// Does `p` conflict with tetrahedron `t`: inside its circumsphere (see `perturb` for the
/// infinite case and the ties)? The Delaunay test, for triangulations that are not regular.
#[inline]
pub(super) fn in_conflict(tds: &Tds, points: &[DVec3], t: TetId, p: DVec3) -> bool {
    conflicts(tds, points, t, tds.v(t), p)
}

/// Does the weighted point `e` conflict with tetrahedron `t`: of negative power to its
/// orthosphere (see `perturb` for the infinite case and the ties)? The test of regular
/// triangulations (`sites.weights` parallel to `sites.points`).
#[inline]
pub(super) fn in_conflict_weighted(tds: &Tds, sites: Sites, t: TetId, e: WeightedPoint) -> bool {
    conflicts_weighted(tds, sites, t, tds.v(t), e)
}

/// [`in_conflict`] with the vertices `v` of `t` already loaded.
#[inline]
fn conflicts(tds: &Tds, points: &[DVec3], t: TetId, mut v: [VertexId; 4], p: DVec3) -> bool {
    // The fourth vertex may carry the cavity mark (a finite neighbour read below may be in
    // the cavity).
    v[3] &= !CAVITY_BIT;
    let q = v.map(|x| points[x as usize]);
    match v.iter().position(|&x| x == INFINITE) {
        None => insphere_perturbed(q, p) == Sign::Positive,
        Some(k) => match orient_replacing(q, k, p) {
            Sign::Positive => true,
            Sign::Negative => false,
            Sign::Zero => {
                let n = tds.neighbor(t, k);
                let mut r = tds.v(n);
                r[3] &= !CAVITY_BIT;
                let r = r.map(|x| points[x as usize]);
                insphere_perturbed(r, p) == Sign::Positive
            }
        },
    }
}

/// [`in_conflict_weighted`] with the vertices `v` of `t` already loaded: the same case
/// analysis with the power test in place of the in-sphere test.
#[inline]
fn conflicts_weighted(
    tds: &Tds,
    sites: Sites,
    t: TetId,
    mut v: [VertexId; 4],
    e: WeightedPoint,
) -> bool {
    let weighted = |mut u: [VertexId; 4]| {
        u[3] &= !CAVITY_BIT;
        u.map(|x| WeightedPoint::new(sites.points[x as usize], sites.weights[x as usize]))
    };
    v[3] &= !CAVITY_BIT;
    match v.iter().position(|&x| x == INFINITE) {
        None => power_perturbed(weighted(v), e) == Sign::Positive,
        Some(k) => {
            let q = v.map(|x| sites.points[x as usize]);
            match orient_replacing(q, k, e.position) {
                Sign::Positive => true,
                Sign::Negative => false,
                Sign::Zero => {
                    power_perturbed(weighted(tds.v(tds.neighbor(t, k))), e) == Sign::Positive
                }
            }
        }
    }
}

/// Collects the cavity of the new vertex `$v` from `$t0` (in conflict) and its boundary
/// facets into `$dt.work`: a breadth-first search across faces, `$conflict` deciding whether
/// the neighbour `$n` with vertices `$vs` joins. One text for the Delaunay and the regular
/// search, expanded into each (a macro rather than a generic function taking a closure: that
/// one measured 1.5% more instructions per insertion, its four-face loop no longer unrolled).
macro_rules! dig_cavity_with {
    ($dt:tt, $v:expr, $t0:expr, |$n:ident, $vs:ident| $conflict:expr) => {{
        let (v, t0) = ($v, $t0);
        let w = &mut $dt.work;
        w.begin($dt.points.len());
        $dt.tds.mark_cavity(t0);
        w.cavity.push(t0);
        // Breadth first, with the cavity list itself as the queue.
        let mut next = 0;
        while let Some(&c) = w.cavity.get(next) {
            next += 1;
            // Load the four neighbours at once so that their cache misses overlap.
            let corners = $dt.tds.adj_of(c);
            let around = corners.map(|x| $dt.tds.v(x >> 2));
            for i in 0..4 {
                let corner = corners[i];
                let $n = corner >> 2;
                // Neighbours of one tetrahedron are distinct, so `around` is not stale.
                if around[i][3] & CAVITY_BIT != 0 {
                    continue;
                }
                // A tetrahedron outside next to two cavity faces is tested twice: rarer and
                // cheaper than a mark array's cache miss on every test.
                let $vs = around[i];
                if $conflict {
                    $dt.tds.mark_cavity($n);
                    w.cavity.push($n);
                    continue;
                }
                let mut verts = $dt.tds.v(c);
                verts[3] &= !CAVITY_BIT;
                verts[i] = v;
                w.facets.push(Facet {
                    verts,
                    apex: i,
                    outer: corner,
                });
            }
        }
    }};
}

impl Delaunay {
    /// Inserts `p`; `hint` is a tetrahedron near `p` (or `None`: start where the last insertion
    /// ended). Reports what changed.
    pub fn insert(&mut self, p: DVec3, hint: Option<TetId>) -> Result<Insertion, InsertError> {
        let mut out = Insertion::default();
        self.insert_into(p, hint, &mut out)?;
        Ok(out)
    }

    /// As [`Delaunay::insert`], reusing the buffers of `out` (cleared first).
    pub fn insert_into(
        &mut self,
        p: DVec3,
        hint: Option<TetId>,
        out: &mut Insertion,
    ) -> Result<(), InsertError> {
        out.clear();
        self.insert_point(p, 0.0, hint, 0.0, Some(out)).map(|_| ())
    }

    /// Inserts the weighted point `(p, w)` (`w` a squared radius, in squared length units;
    /// it may be negative) into the regular triangulation; `hint` as for [`Delaunay::insert`].
    /// The first nonzero weight makes the triangulation regular ([`Delaunay::is_regular`]);
    /// weight 0 everywhere is the Delaunay triangulation. A point whose power cell is empty is
    /// stored as a hidden vertex and reported by [`Insertion::vertex_hidden`]; the old
    /// vertices the new one makes redundant are listed in [`Insertion::hidden`]. A point at the position
    /// of a vertex with another weight is no duplicate: the heavier of the two is kept.
    pub fn insert_weighted(
        &mut self,
        p: DVec3,
        w: f64,
        hint: Option<TetId>,
    ) -> Result<Insertion, InsertError> {
        let mut out = Insertion::default();
        self.insert_weighted_into(p, w, hint, &mut out)?;
        Ok(out)
    }

    /// As [`Delaunay::insert_weighted`], reusing the buffers of `out` (cleared first).
    pub fn insert_weighted_into(
        &mut self,
        p: DVec3,
        w: f64,
        hint: Option<TetId>,
        out: &mut Insertion,
    ) -> Result<(), InsertError> {
        out.clear();
        self.insert_point(p, w, hint, 0.0, Some(out)).map(|_| ())
    }

    /// Bulk build of the regular triangulation of `points` (spatial sort, then insertion);
    /// returns, for each input point in input order, its vertex id or the error (hidden
    /// points have their id too, and are [`Delaunay::is_hidden`]). The triangulation
    /// is regular ([`Delaunay::regular`]) even when every weight is 0.
    pub fn from_weighted_points(
        points: &[WeightedPoint],
    ) -> (Self, Vec<Result<VertexId, InsertError>>) {
        let mut dt = Delaunay::regular(points.len());
        let positions: Vec<DVec3> = points.iter().map(|q| q.position).collect();
        let mut result = vec![Err(InsertError::NonFinite); points.len()];
        for i in super::spatial_order(&positions) {
            result[i] = dt.insert_point(points[i].position, points[i].weight, None, 0.0, None);
        }
        (dt, result)
    }

    /// As [`Delaunay::insert_into`], but refuses `p` with [`InsertError::TooClose`] (nothing
    /// changed) when an existing vertex lies within `min_distance` of it. The check costs no
    /// search: the vertex nearest to `p` is a Delaunay neighbour of `p` once inserted (the
    /// nearest-neighbour graph is a subgraph of the Delaunay graph), so it is a vertex of the
    /// cavity, which is dug before anything is changed. Distances are compared in floating
    /// point. While the set spans fewer than three dimensions only duplicates are refused.
    pub fn insert_apart(
        &mut self,
        p: DVec3,
        hint: Option<TetId>,
        min_distance: f64,
        out: &mut Insertion,
    ) -> Result<(), InsertError> {
        out.clear();
        self.insert_point(p, 0.0, hint, min_distance, Some(out))
            .map(|_| ())
    }

    /// Bulk build: spatial sort ([`super::spatial_order`]) then insertion; returns, for each
    /// input point in input order, its vertex id or the error.
    pub fn from_points(points: &[DVec3]) -> (Self, Vec<Result<VertexId, InsertError>>) {
        let mut dt = Delaunay::with_capacity(points.len());
        let mut result = vec![Err(InsertError::NonFinite); points.len()];
        for i in super::spatial_order(points) {
            result[i] = dt.insert_point(points[i], 0.0, None, 0.0, None);
        }
        (dt, result)
    }

    /// The positions and weights the conflict tests read.
    #[inline]
    pub(super) fn sites(&self) -> Sites<'_> {
        Sites {
            points: &self.points,
            weights: &self.weights,
        }
    }

    /// Insertion of `(p, w)` with an optional report, refusing points within `min_distance`
    /// of a vertex (`0`: only duplicates; Euclidean distance) once the set is
    /// 3-dimensional.
    pub(super) fn insert_point(
        &mut self,
        p: DVec3,
        w: f64,
        hint: Option<TetId>,
        min_distance: f64,
        report: Option<&mut Insertion>,
    ) -> Result<VertexId, InsertError> {
        if !is_in_range(p) || !w.is_finite() || w.abs() > MAX_WEIGHT {
            return Err(InsertError::NonFinite);
        }
        // -0.0 becomes +0.0, so that equal points have equal bits (duplicates, lexicographic
        // order of the perturbation).
        let p = p + DVec3::ZERO;
        let w = w + 0.0;
        if w != 0.0 && !self.is_regular() {
            self.weights = vec![0.0; self.points.len()];
        }
        if !self.is_3d() {
            return self.insert_flat(p, w, report);
        }
        let mut rng = self.rng;
        let walked = self.walk(p, self.start_tet(hint), &mut rng);
        self.rng = rng;
        let mut t = walked.unwrap_or_else(|t| t);
        if let Some(&v) = self
            .tds
            .v(t)
            .iter()
            .find(|&&v| v != INFINITE && self.points[v as usize] == p && self.weight(v) == w)
        {
            return Err(InsertError::Duplicate(v));
        }
        if self.is_regular() {
            return self.insert_regular(p, w, t, walked.is_err(), min_distance, report);
        }
        if walked.is_err() && !in_conflict(&self.tds, &self.points, t, p) {
            // Only reachable when the walk was cut short by inconsistent predicates (see
            // `is_in_range`); a scan keeps the structure valid instead of corrupting it.
            t = self
                .tds
                .iter()
                .find(|&s| in_conflict(&self.tds, &self.points, s, p))
                .ok_or(InsertError::NonFinite)?;
        }
        let v = self.points.len() as VertexId;
        self.points.push(p);
        self.vertex_tet.push(NO_TET);
        if min_distance > 0.0 {
            self.dig_cavity(v, t);
            if let Some(near) = self.cavity_vertex_within(p, min_distance) {
                for &c in &self.work.cavity {
                    self.tds.slots[c as usize].v[3] &= !CAVITY_BIT;
                }
                self.points.pop();
                self.vertex_tet.pop();
                return Err(InsertError::TooClose(near));
            }
            self.star(v);
            if let Some(out) = report {
                self.report(v, out);
            }
            return Ok(v);
        }
        self.insert_located(v, t, report);
        Ok(v)
    }

    /// The regular case of [`Delaunay::insert_point`] from the located tetrahedron `t`
    /// (`cut_short`: the walk stopped early). `(p, w)` is hidden when `t` is not in conflict
    /// (see `perturb`: the test is the same from every tetrahedron whose closure holds `p`).
    fn insert_regular(
        &mut self,
        p: DVec3,
        w: f64,
        mut t: TetId,
        cut_short: bool,
        min_distance: f64,
        report: Option<&mut Insertion>,
    ) -> Result<VertexId, InsertError> {
        let e = WeightedPoint::new(p, w);
        let mut conflict = in_conflict_weighted(&self.tds, self.sites(), t, e);
        if cut_short && !conflict {
            // As in the unweighted case: a scan instead of trusting a walk cut short.
            if let Some(s) = self
                .tds
                .iter()
                .find(|&s| in_conflict_weighted(&self.tds, self.sites(), s, e))
            {
                (t, conflict) = (s, true);
            }
        }
        let v = self.points.len() as VertexId;
        self.points.push(p);
        self.weights.push(w);
        self.vertex_tet.push(NO_TET);
        if !conflict {
            self.hidden += 1;
            if let Some(out) = report {
                out.vertex = v;
                out.vertex_hidden = true;
            }
            return Ok(v);
        }
        if min_distance > 0.0 {
            self.dig_cavity_of::<true>(v, t);
            if let Some(near) = self.cavity_vertex_within(p, min_distance) {
                for &c in &self.work.cavity {
                    self.tds.slots[c as usize].v[3] &= !CAVITY_BIT;
                }
                self.points.pop();
                self.weights.pop();
                self.vertex_tet.pop();
                return Err(InsertError::TooClose(near));
            }
            self.finish_regular(v, report);
            return Ok(v);
        }
        self.dig_cavity_of::<true>(v, t);
        self.finish_regular(v, report);
        Ok(v)
    }

    /// A finite vertex of the dug cavity within `d` of `p`, if any.
    fn cavity_vertex_within(&self, p: DVec3, d: f64) -> Option<VertexId> {
        let d2 = d * d;
        self.work.cavity.iter().find_map(|&c| {
            let mut vs = self.tds.v(c);
            vs[3] &= !CAVITY_BIT;
            vs.into_iter().find(|&u| {
                u != INFINITE
                    && (u as usize) < self.points.len() - 1
                    && self.points[u as usize].distance_squared(p) <= d2
            })
        })
    }

    /// Inserts the already stored vertex `v` whose position is in conflict with `t`.
    pub(super) fn insert_located(&mut self, v: VertexId, t: TetId, report: Option<&mut Insertion>) {
        if self.is_regular() {
            self.dig_cavity_of::<true>(v, t);
            self.finish_regular(v, report);
            return;
        }
        self.dig_cavity_of::<false>(v, t);
        self.star(v);
        if let Some(out) = report {
            self.report(v, out);
        }
    }

    /// After the regular cavity of `v` is dug: hides the vertices it makes redundant, stars
    /// the cavity, reports.
    fn finish_regular(&mut self, v: VertexId, report: Option<&mut Insertion>) {
        self.find_redundant(v);
        self.star(v);
        for &u in &self.work.redundant {
            self.vertex_tet[u as usize] = NO_TET;
        }
        self.hidden += self.work.redundant.len();
        if let Some(out) = report {
            self.report(v, out);
        }
    }

    /// Collects the cavity of the unweighted `v` from `t0` and its boundary facets.
    fn dig_cavity(&mut self, v: VertexId, t0: TetId) {
        self.dig_cavity_of::<false>(v, t0);
    }

    /// The vertices of the dug cavity on none of its boundary facets (into
    /// `work.redundant`): in the lifted picture they lie above the new lower hull, so their
    /// power cells are empty once `v` is in (see `perturb`).
    fn find_redundant(&mut self, v: VertexId) {
        let w = &mut self.work;
        if w.seen.len() < self.points.len() {
            w.seen.resize(self.points.len().max(2 * w.seen.len()), 0);
        }
        for f in &w.facets {
            for u in f.verts {
                w.seen[u as usize] = w.epoch;
            }
        }
        for &c in &w.cavity {
            let mut vs = self.tds.v(c);
            vs[3] &= !CAVITY_BIT;
            for u in vs {
                if u != INFINITE && u != v && w.seen[u as usize] != w.epoch {
                    w.seen[u as usize] = w.epoch;
                    w.redundant.push(u);
                }
            }
        }
    }

    /// Collects the cavity of `v` from `t0` and its boundary facets, with the power test when
    /// `W`.
    #[inline]
    fn dig_cavity_of<const W: bool>(&mut self, v: VertexId, t0: TetId) {
        let p = self.points[v as usize];
        if W {
            let e = WeightedPoint::new(p, self.weights[v as usize]);
            dig_cavity_with!(self, v, t0, |n, vs| conflicts_weighted(
                &self.tds,
                Sites {
                    points: &self.points,
                    weights: &self.weights
                },
                n,
                vs,
                e
            ));
        } else {
            dig_cavity_with!(self, v, t0, |n, vs| conflicts(
                &self.tds,
                &self.points,
                n,
                vs,
                p
            ));
        }
    }

    /// Replaces the cavity by the star of `v` over its boundary facets, gluing each new
    /// tetrahedron to the outside across its boundary facet and to the other new ones across
    /// its faces through `v` (see [`Work::match_edge`]).
    fn star(&mut self, v: VertexId) {
        let w = &mut self.work;
        for &c in &w.cavity {
            self.tds.kill(c);
        }
        w.size_edge_table();
        for fi in 0..w.facets.len() {
            let f = w.facets[fi];
            let t = self.tds.create(f.verts);
            let (n, j) = (f.outer >> 2, (f.outer & 3) as usize);
            self.tds.link(t, f.apex, n, j);
            for u in f.verts {
                self.vertex_tet[u as usize] = t;
            }
            w.created.push(t);
            for &[j, k, l] in &SIDES[f.apex] {
                if let Some(corner) = w.match_edge(f.verts[k], f.verts[l], 4 * t + j as u32) {
                    self.tds.link(t, j, corner >> 2, (corner & 3) as usize);
                }
            }
        }
        self.last = w.created.first().copied().unwrap_or(self.last);
        debug_assert!(self.vertex_tet[v as usize] != NO_TET);
    }

    /// Fills `out` from the last insertion's buffers.
    fn report(&mut self, v: VertexId, out: &mut Insertion) {
        let w = &mut self.work;
        out.vertex = v;
        out.removed.extend_from_slice(&w.cavity);
        out.created.extend_from_slice(&w.created);
        out.hidden.extend_from_slice(&w.redundant);
        for f in &w.facets {
            for (k, &u) in f.verts.iter().enumerate() {
                if k != f.apex && u != INFINITE && w.vertex_mark[u as usize] != w.epoch {
                    w.vertex_mark[u as usize] = w.epoch;
                    out.boundary.push(u);
                }
            }
        }
    }
}

/// `SIDES[i]`: for a new tetrahedron with its apex at index `i`, each face through the apex
/// as `[j, k, l]`: the face opposite `j`, holding the apex and the boundary edge `k l`.
const SIDES: [[[usize; 3]; 3]; 4] = [
    [[1, 2, 3], [2, 1, 3], [3, 1, 2]],
    [[0, 2, 3], [2, 0, 3], [3, 0, 2]],
    [[0, 1, 3], [1, 0, 3], [3, 0, 1]],
    [[0, 1, 2], [1, 0, 2], [2, 0, 1]],
];

#[cfg(test)]
mod tests {
    use super::SIDES;

    #[test]
    fn sides_are_the_faces_through_the_apex() {
        for (i, sides) in SIDES.iter().enumerate() {
            for &[j, k, l] in sides {
                let mut all = [i, j, k, l];
                all.sort_unstable();
                assert_eq!(all, [0, 1, 2, 3]);
            }
            let mut js: Vec<usize> = sides.iter().map(|s| s[0]).collect();
            js.sort_unstable();
            assert!(!js.contains(&i) && js.windows(2).all(|w| w[0] != w[1]));
        }
    }
}
