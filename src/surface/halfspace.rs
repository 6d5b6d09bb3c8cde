//! Closed halfspaces `normal · (x - point) <= 0` and the small convex-clipping kit shared by
//! `clip_cell`, `clip_facet` and `cell_boundary`: bisector halfspaces of a Voronoi cell, plane
//! crossings computed canonically (always from the inside end, so the two triangles of an
//! edge get the same point), Sutherland–Hodgman polygon clipping, and union–find.
//!
//! Tie rule (closed halfspaces): a point with value `<= 0`, evaluated in `f64` always from the
//! same inputs, is inside. The two cells of a bisector evaluate exactly negated values (`p - q`
//! is `-(q - p)` and `(q + p) / 2` is `(p + q) / 2` in floating point), so a point on it lies in
//! both closed cells and never in neither.

use super::oracle::ClipScratch;
use crate::geom::{Aabb, DVec3};

/// A closed halfspace `normal · (x - point) <= 0`.
#[derive(Clone, Copy, Debug)]
pub struct HalfSpace {
    /// Outward normal (pointing away from the kept side).
    pub normal: DVec3,
    /// A point on the boundary plane.
    pub point: DVec3,
}

impl HalfSpace {
    /// The halfspace of points at least as close to `site` as to `other`.
    #[inline]
    pub fn bisector(site: DVec3, other: DVec3) -> HalfSpace {
        HalfSpace {
            normal: other - site,
            point: (site + other) * 0.5,
        }
    }

    /// The halfspace of points with power to the weighted `site` (`|x − s|² − w_s`) at most
    /// their power to the weighted `other`: `2x·(o − s) ≤ |o|² − |s|² − w_o + w_s`, the
    /// bisector moved along `o − s` by `(w_s − w_o) / (2|o − s|²)` of it. Equal weights give
    /// [`HalfSpace::bisector`] bit for bit; the two sides of one pair still evaluate exactly
    /// negated values (the shift `k·(o − s)` is the same product from either side).
    #[inline]
    pub fn power_bisector(
        site: DVec3,
        site_weight: f64,
        other: DVec3,
        other_weight: f64,
    ) -> HalfSpace {
        let mut h = HalfSpace::bisector(site, other);
        if site_weight != other_weight {
            let k = (site_weight - other_weight) / (2.0 * h.normal.length_squared());
            h.point += k * h.normal;
        }
        h
    }

    /// Signed value: `<= 0` inside.
    #[inline]
    pub fn value(&self, x: DVec3) -> f64 {
        self.normal.dot(x - self.point)
    }

    /// The range `[min, max]` of the value over the closed box: centre value minus/plus the
    /// half-extents weighted by `|normal|` (one pass, no corner selection). Rounding is far below
    /// the margin by which BVH boxes are enlarged, so tests on it stay conservative.
    #[inline]
    pub fn box_range(&self, b: &Aabb) -> (f64, f64) {
        let center = self.value(b.center());
        let radius = self.normal.abs().dot((b.max - b.min) * 0.5);
        (center - radius, center + radius)
    }
}

/// The point where the segment from `inside` (value `vi <= 0`) to `outside` (`vo > 0`) crosses
/// the plane; always computed from the inside end, so both directions give the same point.
#[inline]
pub(crate) fn crossing(inside: DVec3, vi: f64, outside: DVec3, vo: f64) -> DVec3 {
    let t = (vi / (vi - vo)).clamp(0.0, 1.0);
    inside + (outside - inside) * t
}

/// True when `x` lies in every halfspace.
#[inline]
pub(crate) fn inside_all(planes: &[HalfSpace], x: DVec3) -> bool {
    planes.iter().all(|h| h.value(x) <= 0.0)
}

/// Clips the triangle in `poly` by all `planes` (Sutherland–Hodgman), using `next` and `vals`
/// as buffers; `first` holds the values of `planes[0]` at the three corners (already known to
/// the caller, and equal to what `value` gives). Each polygon vertex is evaluated once per
/// plane. The result is left in `poly` (possibly empty).
pub(crate) fn clip_polygon(
    planes: &[HalfSpace],
    first: [f64; 3],
    poly: &mut Vec<DVec3>,
    next: &mut Vec<DVec3>,
    vals: &mut Vec<f64>,
) {
    vals.clear();
    vals.extend_from_slice(&first);
    for (i, h) in planes.iter().enumerate() {
        if poly.is_empty() {
            return;
        }
        if i > 0 {
            vals.clear();
            vals.extend(poly.iter().map(|&p| h.value(p)));
        }
        next.clear();
        let n = poly.len();
        for i in 0..n {
            let j = if i + 1 == n { 0 } else { i + 1 };
            let (p, q) = (poly[i], poly[j]);
            let (vp, vq) = (vals[i], vals[j]);
            if vp <= 0.0 {
                next.push(p);
                if vq > 0.0 {
                    next.push(crossing(p, vp, q, vq));
                }
            } else if vq <= 0.0 {
                next.push(crossing(q, vq, p, vp));
            }
        }
        std::mem::swap(poly, next);
    }
}

/// The bisector halfspaces of `site` against every neighbour; coincident or non-finite
/// neighbours (and the site itself) are skipped, so no two planes are equal and none is NaN.
/// With `scratch.weights` (site first, then one per neighbour) the planes are power
/// bisectors; `offset` is the index of the first neighbour's weight (1 for a cell, 2 for a
/// facet, whose second weight is `p`'s).
pub(crate) fn set_planes(
    scratch: &mut ClipScratch,
    site: DVec3,
    neighbors: &[DVec3],
    offset: usize,
) {
    scratch.planes.clear();
    let weighted = !scratch.weights.is_empty();
    debug_assert!(!weighted || scratch.weights.len() == neighbors.len() + offset);
    for (k, &n) in neighbors.iter().enumerate() {
        if n != site && n.is_finite() && !neighbors[..k].contains(&n) {
            scratch.planes.push(match weighted {
                false => HalfSpace::bisector(site, n),
                true => HalfSpace::power_bisector(
                    site,
                    scratch.weights[0],
                    n,
                    scratch.weights[k + offset],
                ),
            });
        }
    }
}

/// Union–find root with path halving.
pub(crate) fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let up = parent[parent[x as usize] as usize];
        parent[x as usize] = up;
        x = up;
    }
    x
}

/// The values of the current bisector planes at the vertices of G, computed once per vertex
/// and call (adjacent candidate triangles share most corners) from struct-of-arrays planes, so
/// the per-vertex loop over planes vectorises. Each value is the exact `f64` expression of
/// [`HalfSpace::value`] (same operands, same order), so every decision taken from the cache is
/// the one the per-triangle evaluation would take. Holds at most [`PlaneCache::MAX_PLANES`]
/// planes (one bit per plane in a vertex's outside mask); callers fall back beyond that.
#[derive(Clone, Debug, Default)]
pub(crate) struct PlaneCache {
    /// Plane normals and points, coordinate by coordinate.
    normal: [Vec<f64>; 3],
    point: [Vec<f64>; 3],
    /// Per vertex of G: the call stamp when its slot was filled, and the slot.
    stamp_of: Vec<u32>,
    slot_of: Vec<u32>,
    stamp: u32,
    /// Per slot: the plane values (`planes` consecutive entries) and the outside mask.
    values: Vec<f64>,
    masks: Vec<u64>,
}

impl PlaneCache {
    /// The most planes the cache handles (bits of an outside mask).
    pub(crate) const MAX_PLANES: usize = 64;

    /// Starts a call with `planes` over a surface of `vertices` vertices: forgets every cached
    /// vertex (by a new stamp). Returns false when there are too many planes to cache.
    pub(crate) fn reset(&mut self, planes: &[HalfSpace], vertices: usize) -> bool {
        if planes.len() > Self::MAX_PLANES {
            return false;
        }
        for k in 0..3 {
            self.normal[k].clear();
            self.normal[k].extend(planes.iter().map(|h| h.normal[k]));
            self.point[k].clear();
            self.point[k].extend(planes.iter().map(|h| h.point[k]));
        }
        if self.stamp_of.len() != vertices {
            self.stamp_of.clear();
            self.stamp_of.resize(vertices, 0);
            self.slot_of.resize(vertices, 0);
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.stamp_of.fill(0);
            self.stamp = 1;
        }
        self.values.clear();
        self.masks.clear();
        true
    }

    /// The slot of vertex `v` at `x`, computing its plane values on first use in this call.
    #[inline]
    pub(crate) fn slot(&mut self, v: u32, x: DVec3) -> usize {
        let v = v as usize;
        if self.stamp_of[v] == self.stamp {
            return self.slot_of[v] as usize;
        }
        let slot = self.masks.len();
        self.stamp_of[v] = self.stamp;
        self.slot_of[v] = slot as u32;
        let [nx, ny, nz] = &self.normal;
        let [px, py, pz] = &self.point;
        let n = nx.len();
        let start = self.values.len();
        // Same expression as `HalfSpace::value`: normal · (x - point), summed x, y, z.
        self.values.extend(
            (0..n).map(|i| (nx[i] * (x.x - px[i]) + ny[i] * (x.y - py[i])) + nz[i] * (x.z - pz[i])),
        );
        let mask = self.values[start..]
            .iter()
            .enumerate()
            .fold(0u64, |m, (i, &value)| m | ((value > 0.0) as u64) << i);
        self.masks.push(mask);
        slot
    }

    /// The outside mask of a slot: bit `i` set iff the vertex is strictly outside plane `i`.
    #[inline]
    pub(crate) fn mask(&self, slot: usize) -> u64 {
        self.masks[slot]
    }

    /// The value of plane `i` at the vertex in `slot`.
    #[inline]
    pub(crate) fn value(&self, slot: usize, i: usize) -> f64 {
        self.values[slot * self.normal[0].len() + i]
    }
}

/// A map from triangle id to its position in the current candidate list, reset per call by a
/// stamp (replaces a binary search per lookup; no clearing of the per-triangle arrays).
#[derive(Clone, Debug, Default)]
pub(crate) struct StampedIndex {
    stamp_of: Vec<u32>,
    index_of: Vec<u32>,
    stamp: u32,
}

impl StampedIndex {
    /// Indexes the candidate codes (`id << 1 | flag`, ids `< len`) by position.
    pub(crate) fn reset(&mut self, len: usize, codes: &[u32]) {
        if self.stamp_of.len() != len {
            self.stamp_of.clear();
            self.stamp_of.resize(len, 0);
            self.index_of.resize(len, 0);
            self.stamp = 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.stamp_of.fill(0);
            self.stamp = 1;
        }
        for (i, &code) in codes.iter().enumerate() {
            let t = (code >> 1) as usize;
            self.stamp_of[t] = self.stamp;
            self.index_of[t] = i as u32;
        }
    }

    /// The position of triangle `t` in the list, if it is in it.
    #[inline]
    pub(crate) fn get(&self, t: u32) -> Option<u32> {
        let t = t as usize;
        (self.stamp_of[t] == self.stamp).then(|| self.index_of[t])
    }
}

/// The parameter interval `[t0, t1] ⊆ [0, 1]` of the segment from `p` to `q` inside every
/// halfspace, given each plane's values `(h(p), h(q))`; `None` when it is empty. Shared by the
/// cell and facet clippers so that both cut segments the same way.
#[inline]
pub(crate) fn clip_interval(values: impl Iterator<Item = (f64, f64)>) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (vp, vq) in values {
        match (vp > 0.0, vq > 0.0) {
            (true, true) => return None,
            (false, false) => {}
            (p_out, _) => {
                let t = (vp / (vp - vq)).clamp(0.0, 1.0);
                if p_out {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
                if t0 > t1 {
                    return None;
                }
            }
        }
    }
    Some((t0, t1))
}
