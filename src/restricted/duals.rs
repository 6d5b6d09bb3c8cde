//! The dual Voronoi edge of each Delaunay facet and how it meets G.
//!
//! The Voronoi edge dual to a facet `abc` lies on the line through the circumcenter `c_abc` of
//! the triangle, perpendicular to its plane; its ends are the circumcenters of the two tetrahedra
//! sharing the facet (or it is a ray for a hull facet). Circumcenters of nearly flat tetrahedra
//! are huge, so instead of intersecting the segment between them directly, we write every point
//! of the line as `c_abc + s n` (unit normal `n` from the facet's vertices in id order, so the
//! parametrisation is canonical), turn the two ends into parameters `s0 < s1`, cut the interval
//! at the bounding box of G, and only then ask the surface for its hits. The same facet therefore
//! always gets the same answer.
//!
//! Storage: the table is indexed by tetrahedron slot and local facet index, and points into a
//! pool of records, one per restricted (or VEdge-suspect) facet, shared by the two tetrahedra of
//! the facet. Facets whose dual misses G store nothing.

use crate::delaunay::{Delaunay, TetId, VertexId, VoronoiEdge, INFINITE};
use crate::geom::construct::tri_circumcenter;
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
    /// Distance from the facet's vertices to the end of the dual on the outer side of G at
    /// `point` (the side G's normal points to); infinite for a ray. The ends are Voronoi
    /// vertices of the cells of all three vertices, so these bound their pole distances from
    /// below (see `restricted::poles`).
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
    stamp: Vec<u32>,
    current: u32,
    hits: Vec<Hit>,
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
                    self.free.push(r);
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
                let rec = if has_infinite {
                    NONE
                } else {
                    self.compute(dt, oracle, t, i)
                };
                self.ensure(n);
                self.set_slot(t, i, rec);
                let j = dt.mirror_index(t, i);
                self.set_slot(n, j, rec);
            }
        }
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

    fn compute(&mut self, dt: &Delaunay, oracle: &SurfaceOracle, t: TetId, i: usize) -> u32 {
        let mut v = dt.facet_vertices(t, i);
        v.sort_unstable();
        let [a, b, c] = v.map(|x| dt.position(x));
        let center = tri_circumcenter(a, b, c);
        let n = (b - a).cross(c - a).normalize_or_zero();
        if !center.is_finite() || n == DVec3::ZERO {
            return NONE;
        }
        let (s0, s1) = match dt.facet_dual(t, i) {
            VoronoiEdge::Segment(p, q) => {
                let (x, y) = ((p - center).dot(n), (q - center).dot(n));
                (x.min(y), x.max(y))
            }
            VoronoiEdge::Ray { origin, dir } => {
                let s = (origin - center).dot(n);
                if dir.dot(n) >= 0.0 {
                    (s, f64::INFINITY)
                } else {
                    (f64::NEG_INFINITY, s)
                }
            }
        };
        let ends = (s0, s1);
        let Some((s0, s1)) = clip(oracle.bounds(), center, n, s0, s1) else {
            return NONE;
        };
        let mut hits = std::mem::take(&mut self.hits);
        oracle.segment_hits(center + s0 * n, center + s1 * n, &mut hits);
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
        match self.free.pop() {
            Some(id) => {
                self.records[id as usize] = rec;
                self.live[id as usize] = true;
                id
            }
            None => {
                self.records.push(rec);
                self.live.push(true);
                (self.records.len() - 1) as u32
            }
        }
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
