//! Canonical point and kind of a hit on an edge or vertex of G, for `intersect` (see its
//! module docs for the rules): the point and kind are computed from the feature itself, never
//! from the triangle that happened to find it, so every triangle around an edge or vertex gives
//! the same hit.
//!
//! - Edge: the point is where the segment's line meets the edge's line, parametrised from the
//!   edge's lower vertex id; the line crosses G iff it passes both triangle planes in the same
//!   direction (exact `orient3d` signs).
//! - Vertex: the line crosses G iff the link of the vertex, projected along the line, winds
//!   around the vertex (signed angle sum of ±2π rather than 0; signs exact, magnitudes `f64`).
//!   A line lying in the plane of a triangle of the fan is a touch (the coplanar overlap).

use super::oracle::{HitKind, SurfaceOracle};
use crate::geom::predicates::{orient3d, Sign};
use crate::geom::DVec3;

impl SurfaceOracle {
    /// The point where the line `a + t d` meets the line of edge `e` (they are coplanar).
    pub(crate) fn edge_point(&self, a: DVec3, d: DVec3, e: u32) -> DVec3 {
        let [lo, hi] = self.surface.edges[e as usize];
        let p = self.surface.positions[lo as usize];
        let u = self.surface.positions[hi as usize] - p;
        let r = d.cross(u);
        let s = ((p - a).cross(d)).dot(r) / r.length_squared();
        p + s.clamp(0.0, 1.0) * u
    }

    /// Crossing iff the segment passes both planes at edge `e` in the same direction.
    pub(crate) fn edge_kind(&self, a: DVec3, b: DVec3, e: u32) -> HitKind {
        let mut dirs = [Sign::Zero; 2];
        if self.surface.edge_triangles[e as usize][1] == u32::MAX {
            // A boundary edge of an open G: the segment touches G's boundary, it does not
            // cross from one side to the other.
            return HitKind::Touch;
        }
        for (k, &t) in self.surface.edge_triangles[e as usize].iter().enumerate() {
            let p = self.surface.corners(t as usize);
            let sa = orient3d(p[0], p[1], p[2], a);
            let sb = orient3d(p[0], p[1], p[2], b);
            dirs[k] = if sb != Sign::Zero { sb } else { sa.flip() };
        }
        if dirs[0] != Sign::Zero && dirs[0] == dirs[1] {
            HitKind::Crossing
        } else {
            HitKind::Touch
        }
    }

    /// Crossing iff the link of `v` projected along `ab` winds around `v` (module docs).
    pub(crate) fn vertex_kind(&self, a: DVec3, b: DVec3, v: u32) -> HitKind {
        let d = (b - a).normalize();
        let origin = self.surface.positions[v as usize];
        let project = |p: DVec3| {
            let w = p - origin;
            w - w.dot(d) * d
        };
        let mut turn = 0.0f64;
        let mut coplanar = false;
        let closed = self.for_each_link_edge(v, |t, x, y| {
            let p = self.surface.corners(t as usize);
            if orient3d(p[0], p[1], p[2], a) == Sign::Zero
                && orient3d(p[0], p[1], p[2], b) == Sign::Zero
            {
                coplanar = true;
            }
            let (px, py) = (
                self.surface.positions[x as usize],
                self.surface.positions[y as usize],
            );
            let sign = match orient3d(a, b, px, py) {
                Sign::Positive => 1.0,
                Sign::Negative => -1.0,
                Sign::Zero => 0.0,
            };
            let (u, w) = (project(px), project(py));
            turn += sign * u.cross(w).length().atan2(u.dot(w));
        });
        // At a boundary vertex of an open G (an open fan) the segment touches the boundary.
        if closed && !coplanar && turn.abs() > std::f64::consts::PI {
            HitKind::Crossing
        } else {
            HitKind::Touch
        }
    }

    /// Calls `visit(triangle, x, y)` for the triangles around vertex `v` in order, where
    /// `x -> y` is the link edge of `v` in that triangle. Returns false when the walk meets a
    /// boundary edge of an open G (`v` is on the boundary; part of its fan was visited).
    pub(crate) fn for_each_link_edge(&self, v: u32, mut visit: impl FnMut(u32, u32, u32)) -> bool {
        let s = &self.surface;
        let start = self.vertex_triangle[v as usize];
        let mut t = start;
        // A closed manifold fan has at most as many triangles as G; the bound guards bad input.
        for _ in 0..s.triangles.len() {
            let tri = s.triangles[t as usize];
            let k = tri.iter().position(|&w| w == v).unwrap_or(0);
            let (x, y) = (tri[(k + 1) % 3], tri[(k + 2) % 3]);
            visit(t, x, y);
            // Edge k + 2 joins y and v; the next triangle around v lies across it.
            let e = s.triangle_edges[t as usize][(k + 2) % 3];
            let [t0, t1] = s.edge_triangles[e as usize];
            t = if t0 == t { t1 } else { t0 };
            if t == u32::MAX {
                return false;
            }
            if t == start {
                break;
            }
        }
        true
    }
}

/// The crossing point of the line `ab` with the triangle `p`, from Plücker barycentrics.
pub(crate) fn face_point(a: DVec3, b: DVec3, p: &[DVec3; 3]) -> DVec3 {
    let d = b - a;
    let vol = |x: DVec3, y: DVec3| d.dot((x - a).cross(y - a));
    let w = [vol(p[1], p[2]), vol(p[2], p[0]), vol(p[0], p[1])];
    let sum = w[0] + w[1] + w[2];
    if sum == 0.0 || !sum.is_finite() {
        return (p[0] + p[1] + p[2]) / 3.0;
    }
    // Same-sign weights (guaranteed in sign by the exact test; clamp rounding noise).
    let w = w.map(|x| (x / sum).max(0.0));
    let total = w[0] + w[1] + w[2];
    (w[0] * p[0] + w[1] * p[1] + w[2] * p[2]) / total
}
