//! Poles of a Voronoi cell and the pole distance `h_q` of GeomRecov (Dey–Li–Ray section 3).
//!
//! After topology recovery, `W = G ∩ V_q` is a disk that splits the cell `V_q` into two parts
//! `V_q^+` and `V_q^-`. The poles `q^+`, `q^-` are the Voronoi vertices (vertices of `V_q`,
//! i.e. circumcenters of the tetrahedra around `q`) furthest from `q` in either part, at
//! infinity when that part is unbounded; `h_q = min(|q - q^+|, |q - q^-|)`.
//!
//! Which part a Voronoi vertex `v` is in: the segment from `q` to `v` lies in the convex cell, so
//! it starts on the side of W given by the sign of `(v - q) · n_q` (`n_q` the normal of G at
//! `q`) and changes side at each transversal crossing of G after leaving `q`. For an unbounded
//! cell (`q` on the hull) the direction `d` of the outward normal of a hull facet at `q` is a
//! recession direction of `V_q` (it lies in the normal cone of the hull at `q`), so the same rule
//! applied to the segment `q → q + L d`, with `L` beyond G's bounding box, tells the unbounded
//! side. A side with no Voronoi vertex at all does not constrain `h_q`.

use crate::delaunay::{Delaunay, StarScratch, TetId, VertexId, INFINITE};
use crate::geom::DVec3;
use crate::surface::{Hit, HitKind, SurfaceOracle};

/// Distances from `q` to its two poles (positive side along `n_q` first); `f64::INFINITY` for an
/// unbounded side, `None` for a side without Voronoi vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Poles {
    /// Distance to the pole on the side `n_q` points to.
    pub plus: Option<f64>,
    /// Distance to the pole on the other side.
    pub minus: Option<f64>,
}

impl Poles {
    /// `h_q`: the smaller pole distance (infinite when neither side is constrained).
    pub fn h(&self) -> f64 {
        match (self.plus, self.minus) {
            (Some(a), Some(b)) => a.min(b),
            (Some(a), None) | (None, Some(a)) => a,
            (None, None) => f64::INFINITY,
        }
    }
}

/// Scratch buffers for [`poles`].
#[derive(Debug)]
pub struct PoleScratch {
    star: StarScratch,
    tets: Vec<TetId>,
    hits: Vec<Hit>,
}

impl Default for PoleScratch {
    fn default() -> Self {
        PoleScratch {
            star: StarScratch::reused(),
            tets: Vec::new(),
            hits: Vec::new(),
        }
    }
}

/// The poles of the cell of `q` (see the module docs). `normal` is the unit normal of G at `q`.
pub fn poles(
    dt: &Delaunay,
    oracle: &SurfaceOracle,
    q: VertexId,
    normal: DVec3,
    scratch: &mut PoleScratch,
) -> Poles {
    let p = dt.position(q);
    let far = oracle.bounds().diagonal() * 2.0 + 1.0;
    let eps = oracle.bounds().diagonal() * 1e-12;
    let mut out = Poles {
        plus: None,
        minus: None,
    };
    dt.star_into(q, &mut scratch.star, &mut scratch.tets);
    for k in 0..scratch.tets.len() {
        let t = scratch.tets[k];
        let verts = dt.tet_vertices(t);
        let (target, dist) = if let Some(inf) = verts.iter().position(|&v| v == INFINITE) {
            // The finite facet of an infinite tetrahedron is a hull facet; its outward normal
            // points away from the apex of the finite tetrahedron on its other side.
            let [a, b, c] = dt.facet_vertices(t, inf).map(|v| dt.position(v));
            let n = dt.tet_neighbors(t)[inf];
            let apex = dt.tet_vertices(n)[dt.mirror_index(t, inf)];
            let mut d = (b - a).cross(c - a).normalize_or_zero();
            if d.dot(dt.position(apex) - a) > 0.0 {
                d = -d;
            }
            if d == DVec3::ZERO {
                continue;
            }
            (p + d * far, f64::INFINITY)
        } else {
            let c = dt.dual_center(t);
            if !c.is_finite() {
                continue;
            }
            (c, (c - p).length())
        };
        let dir = target - p;
        let mut side = dir.dot(normal) >= 0.0;
        oracle.segment_hits(p, target, &mut scratch.hits);
        let len = dir.length();
        let crossings = scratch
            .hits
            .iter()
            .filter(|h| h.kind == HitKind::Crossing && h.t * len > eps)
            .count();
        if crossings % 2 == 1 {
            side = !side;
        }
        let slot = if side { &mut out.plus } else { &mut out.minus };
        *slot = Some(slot.map_or(dist, |d| d.max(dist)));
    }
    out
}
