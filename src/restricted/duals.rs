//! The dual Voronoi edge of each Delaunay facet and how it meets G.
//!
//! The Voronoi edge dual to a facet `abc` lies on the line through the circumcenter `c` of the
//! triangle, perpendicular to its plane; its ends are the circumcenters of the two tetrahedra
//! sharing the facet (or it is a ray for a hull facet). We write every point of the line as
//! `c + s n` and solve each end in the facet's own frame ([`FacetFrame::dual_interval`]):
//! for the apex `d` of a tetrahedron, `s_d = (|d - c|² - r²) / (2 (d - c)·n)`.
//!
//! **Nearly flat tetrahedra.** Once the sample is finer than G's facets, many samples lie in
//! one plane of G up to rounding, and the tetrahedra between them are nearly flat: their
//! circumcenters are huge and ill-conditioned. Intersecting the segment between two rounded
//! circumcenters put an end on the wrong side of the facet, and the dual then ran across the
//! whole model and "crossed" G on its far side (a spurious VEdge failure whose point is already
//! a sample, a wrong restricted triangle, a non-manifold output). So the side of each apex is
//! taken from the exact orientation of its tetrahedron, and an end whose denominator is within
//! its rounding error (or of the wrong sign) is solved with the exact sign and the largest
//! magnitude the error allows (the nearest end consistent with the rounding).
//!
//! **Canonical.** The facet's corners are put in lexicographic order of their positions before
//! anything is computed, so the same facet gets the same interval, bit for bit, in any
//! tetrahedralization — the incremental one and one rebuilt from scratch (`refine::verify`).
//! Only then is the interval cut at the bounding box of G and the surface asked for its hits.
//!
//! **Cavity-boundary facets that missed G are not asked again.** An insertion re-creates the
//! facets on its cavity's boundary (about 24 of the ~59 facets it computes); each existed
//! before, with the same three vertices, and its Voronoi edge `{x : |x − a| = |x − b| =
//! |x − c| ≤ |x − s| for every site s}` only loses points when a site is added. So when the
//! surviving outer tetrahedron's slot says the old dual missed G (no record), the new one
//! misses too and is stored as a miss without a segment query (bunny at 11.5k samples: 7 % of
//! a run's instructions; outputs bit-identical on bunny, spot, fandisk and mc_genus2, and
//! `refine::verify`'s from-scratch table agrees). Only the computed segments are rounded:
//! the new one lies within rounding of a part of the old one, which G would have to pass
//! within an ulp of to tell them apart. It does, exactly, when a Voronoi vertex lies on G
//! (symmetric samples on a plane of G; fuzz finds such as `tests/data/tet_at_1e15.obj`): the
//! new dual ends there and meets G at its end, the old one passed through it and missed by a
//! rounding; `refine::verify` tolerates that one difference. Likewise, when the old dual
//! crossed G exactly once, transversally, the new one can only meet G at that crossing: only the triangle of G holding
//! it is asked (`SurfaceOracle::segment_hits_among`), not the BVH. The records released by an
//! insertion are reused only after its new facets are computed, so the old records are still
//! there to read (another 8 % of bunny's instructions, outputs again bit-identical).
//!
//! Storage: the table is indexed by tetrahedron slot and local facet index, and points into a
//! pool of records, one per restricted (or VEdge-suspect) facet, shared by the two tetrahedra of
//! the facet. Facets whose dual misses G store nothing. Each vertex keeps the ids of the live
//! records through it ([`DualTable::umbrella`]): the umbrella `Δt_q` of the refinement's tests
//! without a walk around `q`.
//!
//! **The distance test's answers** (`refine::deviation::deviation_within`) are kept per
//! record with the bound they were asked under ([`DualTable::deviation`]): the test is a
//! function of the facet's corners, its dual point and triangle and the bound, and a facet is
//! in the umbrellas of its three corners, each tested by GeomRecov. A record made anew (its
//! dual changed) forgets its answer. Same bits as asking again; a protected gear at 20k
//! vertices spent 3.1 G instructions in the test before, 0.68 G after.
//!
//! **Built once** (`refine::state::Refiner::compute_duals`): a protected run inserts its balls
//! and its initial sample with the table switched off, then computes every facet once. While
//! the sample is mostly ball centres on G's feature curves, the power cells are long and so
//! are the duals, which cross G many times; updated per insertion, each ball recomputed about
//! thirty of them (a gear with 4 k balls: 6.3 G instructions, against 0.18 G for the table
//! computed once after them).

use crate::delaunay::{Delaunay, TetId, VertexId, INFINITE};
use crate::geom::construct::tri_orthocenter;
use crate::geom::{Aabb, DVec3};
use crate::surface::{Hit, HitKind, SurfaceOracle};

const NONE: u32 = u32::MAX;

/// How the dual Voronoi edge of one facet meets G.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualHit {
    /// The facet's vertices in increasing id order.
    pub vertices: [VertexId; 3],
    /// Number of transversal crossings of the dual with G (saturating).
    pub crossings: u8,
    /// True when the dual touches G tangentially somewhere.
    pub touch: bool,
    /// With exactly one crossing and no touch: that crossing. Otherwise the intersection furthest
    /// from the facet's vertices (all points of the dual are equidistant to them), which is the
    /// point VEdge inserts.
    pub point: DVec3,
    /// A triangle of G containing `point` (for its normal).
    pub triangle: u32,
    /// Distance from the facet's first corner to the end of the dual on the outer side of G at
    /// `point` (the side G's normal points to); infinite for a ray. The ends are Voronoi
    /// vertices of the cells of all three vertices, so on a facet without a ball (all three
    /// equidistant from its dual) these bound their pole distances from below (see
    /// `restricted::poles`); with a ball corner they are not a bound for the other corners.
    pub outer_end: f64,
    /// The same for the end on the inner side.
    pub inner_end: f64,
}

impl DualHit {
    /// True when the dual meets G exactly once, transversally: the facet is a proper restricted
    /// triangle.
    #[inline]
    pub fn is_simple(&self) -> bool {
        self.crossings == 1 && !self.touch
    }
}

/// Per-facet dual intersections for every alive tetrahedron (see the module docs).
#[derive(Clone, Debug, Default)]
pub struct DualTable {
    slots: Vec<[u32; 4]>,
    records: Vec<DualHit>,
    live: Vec<bool>,
    free: Vec<u32>,
    /// Records released by the last `forget_removed`, reused only after `add_created`: until
    /// then they still describe the old duals of the cavity's boundary facets.
    released: Vec<u32>,
    stamp: Vec<u32>,
    current: u32,
    hits: Vec<Hit>,
    /// Per vertex, the live records through it: the umbrella without a star walk.
    incident: Vec<Incident>,
    /// Per record, the answer of the refinement's distance test on its facet
    /// (`refine::deviation::deviation_within`) with the bound it was asked under: `[bound,
    /// answer]`, answer NaN for "beyond the bound", bound NaN while not asked since the record
    /// was made ([`DualTable::deviation`]).
    deviations: Vec<[f64; 2]>,
}

/// The live records through one vertex (its umbrella), in no particular order. A vertex that
/// ever has more than [`Incident::CAPACITY`] of them is marked overflowed for good and its
/// umbrella is found by a star walk instead ([`DualTable::umbrella`] says so).
#[derive(Clone, Copy, Debug)]
struct Incident {
    ids: [u32; Incident::CAPACITY],
    /// Number of ids, or [`Incident::OVERFLOWED`].
    len: u32,
}

impl Incident {
    const CAPACITY: usize = 15;
    const OVERFLOWED: u32 = u32::MAX;
    const EMPTY: Incident = Incident {
        ids: [NONE; Incident::CAPACITY],
        len: 0,
    };

    fn add(&mut self, id: u32) {
        if self.len == Self::OVERFLOWED {
            return;
        }
        if self.len as usize == Self::CAPACITY {
            self.len = Self::OVERFLOWED;
            return;
        }
        self.ids[self.len as usize] = id;
        self.len += 1;
    }

    fn remove(&mut self, id: u32) {
        if self.len == Self::OVERFLOWED {
            return;
        }
        let n = self.len as usize;
        if let Some(k) = self.ids[..n].iter().position(|&x| x == id) {
            self.ids[k] = self.ids[n - 1];
            self.len -= 1;
        }
    }
}

impl DualTable {
    /// An empty table.
    pub fn new() -> DualTable {
        DualTable::default()
    }

    /// The record of facet `i` of tetrahedron `t`, if its dual meets G.
    #[inline]
    pub fn get(&self, t: TetId, i: usize) -> Option<&DualHit> {
        let r = *self.slots.get(t as usize)?.get(i)?;
        (r != NONE).then(|| &self.records[r as usize])
    }

    /// Number of facets whose dual meets G.
    pub fn restricted_count(&self) -> usize {
        self.live.iter().filter(|&&l| l).count()
    }

    /// Fills `out` (cleared first) with the records through vertex `q` — its umbrella, each
    /// restricted facet once, by increasing vertex ids — from the per-vertex table, without a
    /// star walk. False when the
    /// table cannot tell (`q` once had too many records): the caller walks the star instead
    /// (`restricted::umbrella::umbrella`), which gives the same set.
    pub fn umbrella(&self, q: VertexId, out: &mut Vec<DualHit>) -> bool {
        out.clear();
        let Some(inc) = self.incident.get(q as usize) else {
            return true;
        };
        if inc.len == Incident::OVERFLOWED {
            return false;
        }
        out.extend(
            inc.ids[..inc.len as usize]
                .iter()
                .map(|&id| self.records[id as usize]),
        );
        // In the order of the facets' vertex ids, whatever the history of the lists.
        out.sort_unstable_by_key(|f| f.vertices);
        true
    }

    /// The id of the live record of the facet `vertices` (increasing ids) through `q`, read
    /// from the per-vertex lists; `None` when they cannot tell (every one of its vertices once
    /// had too many records) or the facet has no record.
    pub fn record_id(&self, q: VertexId, vertices: [VertexId; 3]) -> Option<u32> {
        let through = |v: VertexId| {
            let inc = self.incident.get(v as usize)?;
            (inc.len != Incident::OVERFLOWED).then_some(inc)
        };
        let inc = through(q).or_else(|| vertices.into_iter().find_map(through))?;
        inc.ids[..inc.len as usize]
            .iter()
            .copied()
            .find(|&id| self.records[id as usize].vertices == vertices)
    }

    /// The distance test's answer on record `id` under `bound`, when it was asked under that
    /// very bound since the record was made: the test is a function of the facet, its dual
    /// point and triangle, and the bound, so each facet is measured once per bound instead of
    /// once per corner (a facet is in three umbrellas).
    pub fn deviation(&self, id: u32, bound: f64) -> Option<Option<f64>> {
        let [b, answer] = *self.deviations.get(id as usize)?;
        (b.to_bits() == bound.to_bits()).then(|| (!answer.is_nan()).then_some(answer))
    }

    /// Keeps the distance test's `answer` on record `id` under `bound` ([`DualTable::deviation`]).
    pub fn keep_deviation(&mut self, id: u32, bound: f64, answer: Option<f64>) {
        if let Some(d) = self.deviations.get_mut(id as usize) {
            *d = [bound, answer.unwrap_or(f64::NAN)];
        }
    }

    fn link(&mut self, id: u32) {
        for v in self.records[id as usize].vertices {
            let need = v as usize + 1;
            if self.incident.len() < need {
                self.incident
                    .resize(need.max(2 * self.incident.len()), Incident::EMPTY);
            }
            self.incident[v as usize].add(id);
        }
    }

    fn unlink(&mut self, id: u32) {
        for v in self.records[id as usize].vertices {
            self.incident[v as usize].remove(id);
        }
    }

    /// Iterates over all live records (each restricted facet once).
    pub fn iter(&self) -> impl Iterator<Item = &DualHit> + '_ {
        self.records
            .iter()
            .zip(&self.live)
            .filter_map(|(r, &l)| l.then_some(r))
    }

    /// Drops the records of tetrahedra that an insertion destroyed. Must be called with the
    /// insertion's `removed` list before [`DualTable::add_created`], while the table still holds
    /// the old state of those slots.
    pub fn forget_removed(&mut self, removed: &[TetId]) {
        for &t in removed {
            let Some(slot) = self.slots.get_mut(t as usize) else {
                continue;
            };
            for r in std::mem::replace(slot, [NONE; 4]) {
                if r != NONE && self.live[r as usize] {
                    self.live[r as usize] = false;
                    self.released.push(r);
                    self.unlink(r);
                }
            }
        }
    }

    /// Computes the duals of every facet of the newly created tetrahedra (each shared facet
    /// once) and stores those that meet G.
    pub fn add_created(&mut self, dt: &Delaunay, oracle: &SurfaceOracle, created: &[TetId]) {
        self.current = self.current.wrapping_add(1);
        if self.current == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.current = 1;
        }
        for &t in created {
            self.ensure(t);
            self.stamp[t as usize] = self.current;
        }
        for &t in created {
            let verts = dt.tet_vertices(t);
            let nbrs = dt.tet_neighbors(t);
            for (i, &n) in nbrs.iter().enumerate() {
                // A facet shared by two created tetrahedra is computed from the smaller id.
                if self.stamp.get(n as usize) == Some(&self.current) && n < t {
                    continue;
                }
                let has_infinite = (0..4).any(|k| k != i && verts[k] == INFINITE);
                let j = dt.mirror_index(t, i);
                self.ensure(n);
                // A facet on the cavity's boundary (its other tetrahedron survived) existed
                // before the insertion, and its Voronoi edge can only have shrunk (one more
                // site): if the old one missed G, so does the new one (see the module docs).
                let old = if self.stamp[n as usize] != self.current {
                    Some(self.slots[n as usize][j])
                } else {
                    None
                };
                let rec = if has_infinite || old == Some(NONE) {
                    NONE
                } else {
                    // An old dual that crossed G once, transversally: the new one can only
                    // meet G there, so only the triangle holding that crossing is asked.
                    let only = old
                        .map(|r| &self.records[r as usize])
                        .filter(|r| r.is_simple())
                        .map(|r| r.triangle);
                    self.compute(dt, oracle, t, i, only)
                };
                self.set_slot(t, i, rec);
                self.set_slot(n, j, rec);
            }
        }
        self.free.append(&mut self.released);
    }

    /// Overwrites a slot without releasing what it held: a boundary facet's surviving outer
    /// tetrahedron still points at the record of its destroyed neighbour, which
    /// `forget_removed` already released (and which may have been reused since).
    fn set_slot(&mut self, t: TetId, i: usize, rec: u32) {
        self.slots[t as usize][i] = rec;
    }

    fn ensure(&mut self, t: TetId) {
        let need = t as usize + 1;
        if self.slots.len() < need {
            self.slots.resize(need, [NONE; 4]);
            self.stamp.resize(need, 0);
        }
    }

    /// The record of facet `i` of `t`; `only`: the one triangle of G its dual can meet (see
    /// `add_created`), else every triangle is a candidate.
    fn compute(
        &mut self,
        dt: &Delaunay,
        oracle: &SurfaceOracle,
        t: TetId,
        i: usize,
        only: Option<u32>,
    ) -> u32 {
        let mut v = dt.facet_vertices(t, i);
        v.sort_unstable();
        // The facet as seen from `t`: its normal points away from `t`'s apex (vertex `i`).
        let fv = dt.facet_vertices(t, i);
        let outward = fv.map(|x| dt.position(x));
        let Some(facet) = FacetFrame::new(outward, fv.map(|x| dt.weight(x))) else {
            return NONE;
        };
        let apex = |u: TetId, k: usize| {
            let x = dt.tet_vertices(u)[k];
            (x != INFINITE).then(|| (dt.position(x), dt.weight(x)))
        };
        let n_tet = dt.tet_neighbors(t)[i];
        // `t`'s apex lies on the side opposite to the outward normal, the neighbour's on its side.
        let (own, other) = (apex(t, i), apex(n_tet, dt.mirror_index(t, i)));
        let (below, above) = if facet.flipped {
            (other, own)
        } else {
            (own, other)
        };
        let Some((s0, s1)) = facet.dual_interval(below, above) else {
            return NONE;
        };
        let (a, center, n) = (facet.corners[0], facet.center, facet.normal);
        let ends = (s0, s1);
        let Some((s0, s1)) = clip(oracle.bounds(), center, n, s0, s1) else {
            return NONE;
        };
        let mut hits = std::mem::take(&mut self.hits);
        let (p0, p1) = (center + s0 * n, center + s1 * n);
        match only {
            Some(tri) => oracle.segment_hits_among(p0, p1, &[tri], &mut hits),
            None => oracle.segment_hits(p0, p1, &mut hits),
        }
        let rec = summarize(v, a, &hits);
        self.hits = hits;
        let Some(mut rec) = rec else { return NONE };
        let (s0, s1) = ends;
        let radius2 = (a - center).length_squared();
        let dist = |s: f64| (radius2 + s * s).sqrt();
        let g = oracle.surface().triangle_normal(rec.triangle as usize);
        (rec.outer_end, rec.inner_end) = if g.dot(n) >= 0.0 {
            (dist(s1), dist(s0))
        } else {
            (dist(s0), dist(s1))
        };
        let id = match self.free.pop() {
            Some(id) => {
                self.records[id as usize] = rec;
                self.live[id as usize] = true;
                self.deviations[id as usize] = [f64::NAN; 2];
                id
            }
            None => {
                self.records.push(rec);
                self.live.push(true);
                self.deviations.push([f64::NAN; 2]);
                (self.records.len() - 1) as u32
            }
        };
        self.link(id);
        id
    }
}

fn clip(bounds: Aabb, center: DVec3, n: DVec3, s0: f64, s1: f64) -> Option<(f64, f64)> {
    let (lo, hi) = bounds.clip_line(center, n, s0, s1)?;
    (hi > lo).then_some((lo, hi))
}

fn summarize(vertices: [VertexId; 3], site: DVec3, hits: &[Hit]) -> Option<DualHit> {
    if hits.is_empty() {
        return None;
    }
    let crossings = hits
        .iter()
        .filter(|h| h.kind == HitKind::Crossing)
        .count()
        .min(255) as u8;
    let touch = hits.iter().any(|h| h.kind == HitKind::Touch);
    let far = hits
        .iter()
        .max_by(|x, y| {
            let (dx, dy) = (
                (x.point - site).length_squared(),
                (y.point - site).length_squared(),
            );
            dx.total_cmp(&dy)
        })
        .expect("non-empty");
    Some(DualHit {
        vertices,
        crossings,
        touch,
        point: far.point,
        triangle: far.triangle,
        outer_end: 0.0,
        inner_end: 0.0,
    })
}

/// A Delaunay facet in its own frame: its corners in lexicographic order of their positions
/// (so the same facet gives the same bits whichever tetrahedralization it comes from), their
/// circumcenter `c`, circumradius² `r²` and unit normal `n = (b - a) × (c - a) / |…|`.
///
/// **Weights** (feature protection, a regular triangulation): the dual is the power-diagram
/// edge, on the line through the corners' *orthocentre* `c` (the point of their plane with
/// equal power `|c − p|² − w_p` to the three, `geom::construct::tri_orthocenter`),
/// perpendicular to their plane; an apex `d` bounds it at
/// `s_d = (|d − c|² − w_d − |a − c|² + w_a) / (2 (d − c)·n)`. With weights 0 every figure is
/// the unweighted one bit for bit.
#[derive(Clone, Copy, Debug)]
pub struct FacetFrame {
    /// The corners in lexicographic `(x, y, z)` order.
    pub corners: [DVec3; 3],
    /// Circumcenter of the corners.
    pub center: DVec3,
    /// Unit normal of the corners in the order above.
    pub normal: DVec3,
    /// The corners' weights, in the order of `corners`.
    pub weights: [f64; 3],
    /// Relative error bound of `normal` (grows as the triangle gets skinny).
    normal_error: f64,
    /// True when the lexicographic order is an odd permutation of the order given to
    /// [`FacetFrame::new`], i.e. `normal` points against that order's normal.
    pub flipped: bool,
}

impl FacetFrame {
    /// The frame of the triangle with corners `p` (any order) of weights `w`; `None` when it is
    /// degenerate in floating point.
    pub fn new(p: [DVec3; 3], w: [f64; 3]) -> Option<FacetFrame> {
        let key = |x: &DVec3| (x.x, x.y, x.z);
        let lt = |x: &DVec3, y: &DVec3| {
            let (a, b) = (key(x), key(y));
            a.0.total_cmp(&b.0)
                .then(a.1.total_cmp(&b.1))
                .then(a.2.total_cmp(&b.2))
                .is_lt()
        };
        // Sort three items, counting swaps for the parity.
        let mut c = p;
        let mut weights = w;
        let mut swaps = 0;
        for (i, j) in [(0, 1), (1, 2), (0, 1)] {
            if lt(&c[j], &c[i]) {
                c.swap(i, j);
                weights.swap(i, j);
                swaps += 1;
            }
        }
        let [a, b, cc] = c;
        let center = tri_orthocenter(a, b, cc, weights);
        let (u, w) = (b - a, cc - a);
        let cross = u.cross(w);
        let len = cross.length();
        let normal = cross / len;
        if !center.is_finite() || !normal.is_finite() || len == 0.0 {
            return None;
        }
        let normal_error = 8.0 * f64::EPSILON * (u.length() * w.length() / len + 1.0);
        Some(FacetFrame {
            corners: c,
            center,
            normal,
            weights,
            normal_error,
            flipped: swaps % 2 == 1,
        })
    }

    /// The Voronoi edge dual to the facet as an interval `[s0, s1]` of the line
    /// `center + s normal`, given the apexes of its two tetrahedra: `below` on the side opposite
    /// to `normal`, `above` on its side (`None` for the infinite vertex), each with its weight.
    /// `None` when the interval is empty in floating point.
    ///
    /// A point `x = c + s n` is at squared distance `r² + s²` from the corners and at
    /// `|d - c|² - 2 s (d - c)·n + s²` from an apex `d`; it is no nearer to `d` than to the
    /// corners iff `2 s (d - c)·n ≤ |d - c|² - r²`. So the apex above bounds `s` from above and
    /// the one below from below, at `s_d = (|d - c|² - r²) / (2 (d - c)·n)` — the circumcenter
    /// of the tetrahedron, solved in the facet's own frame. The side of each apex is known
    /// exactly (from the orientation of its tetrahedron). When the rounded denominator
    /// disagrees with it or is within its error bound (a nearly flat tetrahedron, whose
    /// circumcenter is huge and ill-conditioned), the denominator is taken with the exact sign
    /// and the largest magnitude the error allows: the end is then the nearest one consistent
    /// with the rounding. (Pushing it to `±∞` instead made the duals of nearly cocircular
    /// coplanar samples run across the model: a far crossing that VEdge asks for, already a
    /// sample, with a record that never changes.) An infinite apex leaves its side unbounded.
    pub fn dual_interval(
        &self,
        below: Option<(DVec3, f64)>,
        above: Option<(DVec3, f64)>,
    ) -> Option<(f64, f64)> {
        let end = |(d, wd): (DVec3, f64), side: f64| {
            let [a, ..] = self.corners;
            // |d - c|² - w_d - |a - c|² + w_a and 2 (d - a)·n ((a - c)·n = 0 exactly in the
            // plane); `x - 0.0` is `x`, so weights 0 change nothing.
            let num = (d - a).dot((d - self.center) + (a - self.center)) - (wd - self.weights[0]);
            let rel = d - a;
            let den = 2.0 * rel.dot(self.normal);
            let bound = 2.0 * rel.length() * (self.normal_error + 4.0 * f64::EPSILON);
            if den * side <= bound {
                // |den| is within its error: only its sign (`side`) is known, and its true
                // magnitude is at most `max(side den, 0) + bound`, so `|s_d|` is at least
                // `|num| / (that)`. Take that, the shortest end the rounding allows.
                num / (side * ((den * side).max(0.0) + bound))
            } else {
                num / den
            }
        };
        let s0 = below.map_or(f64::NEG_INFINITY, |d| end(d, -1.0));
        let s1 = above.map_or(f64::INFINITY, |d| end(d, 1.0));
        (s0 < s1 && !s0.is_nan() && !s1.is_nan()).then_some((s0, s1))
    }
}
