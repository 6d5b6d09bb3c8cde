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

/// Clips the convex polygon in `poly` by all `planes` (Sutherland–Hodgman), using `next` as
/// the second buffer. The result is left in `poly` (possibly empty).
pub(crate) fn clip_polygon(planes: &[HalfSpace], poly: &mut Vec<DVec3>, next: &mut Vec<DVec3>) {
    for h in planes {
        if poly.is_empty() {
            return;
        }
        next.clear();
        let n = poly.len();
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let (vp, vq) = (h.value(p), h.value(q));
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
pub(crate) fn set_planes(scratch: &mut ClipScratch, site: DVec3, neighbors: &[DVec3]) {
    scratch.planes.clear();
    for (k, &n) in neighbors.iter().enumerate() {
        if n != site && n.is_finite() && !neighbors[..k].contains(&n) {
            scratch.planes.push(HalfSpace::bisector(site, n));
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
