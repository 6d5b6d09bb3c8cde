//! `W = G ∩ V` for a convex Voronoi cell `V = { x : |x - s| <= |x - n_i| for all i }`:
//! the point of `W` furthest from the site `s`, the counts `#v`, `#e`, `#g` of the vertices,
//! edges and triangles of G meeting `V` (VCell, Dey, Li and Ray, IMR 2005, section 2.2) and the
//! number of components of `W` (Disk and VCell both need the furthest point).
//!
//! Math. The cell is an intersection of closed halfspaces `h_i(x) = (n_i - s) · (x - m_i) <= 0`
//! with `m_i = (s + n_i) / 2`. Each triangle of G is clipped by them (Sutherland–Hodgman); the
//! furthest point of `W` from `s` is a vertex of one of the clipped polygons, since distance
//! from a point is convex. The cut at `bounds()` needs no clipping: G lies inside it.
//!
//! Counting. Every vertex, edge and triangle of G meets the convex `V` in a convex set, so
//! `#v - #e + #g` is the Euler characteristic of `W` (the nerve of the closed triangles). The
//! counts are made consistent with each other even in floating point: a vertex is inside iff
//! all its `h_i` (evaluated in `f64`, always from the same inputs) are `<= 0` — closed
//! halfspaces, so a vertex exactly on a bisector belongs to both cells, and since the two cells
//! evaluate exactly negated values, a vertex is never in neither; an edge meets `V` iff its
//! parametric clip is non-empty *or* an endpoint is inside; a triangle iff its clipped polygon is
//! non-empty *or* one of its edges meets `V`. Each vertex (edge) is counted by one canonical
//! triangle containing it, so no global marks are needed.
//!
//! Components: union–find over the triangles meeting `V`, joined across the edges meeting `V`
//! (two pieces of `W` that share a point share a vertex or edge of G meeting `V`, and a vertex
//! in `V` makes all its edges meet `V`).

use super::oracle::{CellClip, ClipScratch, SurfaceOracle};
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

    /// True when the whole closed box lies strictly outside.
    #[inline]
    pub fn excludes_box(&self, b: &Aabb) -> bool {
        let n = self.normal;
        let nearest = DVec3::new(
            if n.x >= 0.0 { b.min.x } else { b.max.x },
            if n.y >= 0.0 { b.min.y } else { b.max.y },
            if n.z >= 0.0 { b.min.z } else { b.max.z },
        );
        self.value(nearest) > 0.0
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

/// True when the segment `[p, q]` meets every halfspace's intersection (parametric clip).
pub(crate) fn segment_meets(planes: &[HalfSpace], p: DVec3, q: DVec3) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for h in planes {
        let (vp, vq) = (h.value(p), h.value(q));
        match (vp > 0.0, vq > 0.0) {
            (true, true) => return false,
            (false, false) => {}
            (p_out, _) => {
                let t = (vp / (vp - vq)).clamp(0.0, 1.0);
                if p_out {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
                if t0 > t1 {
                    return false;
                }
            }
        }
    }
    true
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

/// What one triangle contributes to the answer.
struct TriangleClip {
    meets: bool,
    edge_meets: [bool; 3],
}

impl SurfaceOracle {
    /// `W = G ∩ V` for the cell of `site` against `neighbors` (see the module docs).
    /// `cell_box` must contain `V ∩ bounds()` (pass `bounds()` for an unbounded cell).
    pub fn clip_cell(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        cell_box: Aabb,
        scratch: &mut ClipScratch,
    ) -> CellClip {
        set_planes(scratch, site, neighbors);
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        let query = cell_box.expand(1e-9 * self.bounds.diagonal());
        let planes = std::mem::take(&mut scratch.planes);
        self.bvh.for_each_in_box(
            &query,
            |b| !planes.iter().any(|h| h.excludes_box(b)),
            |i| candidates.push(self.bvh.order[i]),
        );
        scratch.planes = planes;
        candidates.sort_unstable();
        let clip = self.clip_candidates(site, &candidates, scratch);
        scratch.candidates = candidates;
        clip
    }

    /// [`SurfaceOracle::clip_cell`] over all triangles without the BVH (for tests).
    pub fn clip_cell_brute(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        scratch: &mut ClipScratch,
    ) -> CellClip {
        set_planes(scratch, site, neighbors);
        let all: Vec<u32> = (0..self.surface.triangles.len() as u32).collect();
        self.clip_candidates(site, &all, scratch)
    }

    /// Clips the sorted candidate triangles and assembles the answer.
    fn clip_candidates(&self, site: DVec3, cands: &[u32], scratch: &mut ClipScratch) -> CellClip {
        let mut out = CellClip::default();
        let mut best = -1.0f64;
        scratch.parent.clear();
        scratch.parent.extend(0..cands.len() as u32);
        scratch.flags.clear();
        for &t in cands {
            let clip = self.clip_triangle(t, site, scratch, &mut best, &mut out.furthest);
            scratch.flags.push(clip.meets as u8);
            if !clip.meets {
                continue;
            }
            out.triangles += 1;
            let s = &self.surface;
            for k in 0..3 {
                let v = s.triangles[t as usize][k];
                if self.vertex_triangle[v as usize] == t
                    && inside_all(&scratch.planes, s.positions[v as usize])
                {
                    out.vertices += 1;
                }
                let e = s.triangle_edges[t as usize][k];
                if clip.edge_meets[k] && self.edge_triangle(e) == t {
                    out.edges += 1;
                }
            }
            self.join_across_edges(t, &clip, cands, &mut scratch.parent);
        }
        out.components = (0..cands.len())
            .filter(|&i| scratch.flags[i] == 1 && find(&mut scratch.parent, i as u32) == i as u32)
            .count();
        out.empty = out.triangles == 0;
        out.furthest_dist = best.max(0.0);
        out
    }

    /// Clips triangle `t` by the planes in `scratch`, updating the furthest point.
    fn clip_triangle(
        &self,
        t: u32,
        site: DVec3,
        scratch: &mut ClipScratch,
        best: &mut f64,
        furthest: &mut Option<(DVec3, u32)>,
    ) -> TriangleClip {
        let s = &self.surface;
        let c = s.corners(t as usize);
        let tri = s.triangles[t as usize];
        let mut edge_meets = [false; 3];
        for (k, meets) in edge_meets.iter_mut().enumerate() {
            // Canonical direction lo -> hi so both triangles of the edge agree.
            let (p, q) = (tri[k], tri[(k + 1) % 3]);
            let (p, q) = (p.min(q), p.max(q));
            let (p, q) = (s.positions[p as usize], s.positions[q as usize]);
            *meets = inside_all(&scratch.planes, p)
                || inside_all(&scratch.planes, q)
                || segment_meets(&scratch.planes, p, q);
        }
        scratch.poly.clear();
        scratch.poly.extend_from_slice(&c);
        clip_polygon(&scratch.planes, &mut scratch.poly, &mut scratch.poly_next);
        for &x in &scratch.poly {
            let d = (x - site).length();
            if d > *best {
                *best = d;
                *furthest = Some((x, t));
            }
        }
        TriangleClip {
            meets: !scratch.poly.is_empty() || edge_meets.iter().any(|&m| m),
            edge_meets,
        }
    }

    /// Unions triangle `t` with its neighbours across the edges of `t` that meet the cell.
    fn join_across_edges(&self, t: u32, clip: &TriangleClip, cands: &[u32], parent: &mut [u32]) {
        let Ok(me) = cands.binary_search(&t) else {
            return;
        };
        for k in 0..3 {
            if !clip.edge_meets[k] {
                continue;
            }
            let e = self.surface.triangle_edges[t as usize][k];
            let [t0, t1] = self.surface.edge_triangles[e as usize];
            let other = if t0 == t { t1 } else { t0 };
            if let Ok(j) = cands.binary_search(&other) {
                let (ra, rb) = (find(parent, me as u32), find(parent, j as u32));
                parent[ra as usize] = rb;
            }
        }
    }
}

/// The bisector halfspaces of `site` against every neighbour (coincident ones skipped).
fn set_planes(scratch: &mut ClipScratch, site: DVec3, neighbors: &[DVec3]) {
    scratch.planes.clear();
    scratch.planes.extend(
        neighbors
            .iter()
            .filter(|&&n| n != site)
            .map(|&n| HalfSpace::bisector(site, n)),
    );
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
