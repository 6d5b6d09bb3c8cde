//! All intersections of a segment or ray with G, each classified by feature (face, edge,
//! vertex) and kind (crossing or touch). VEdge of Dey, Li and Ray (IMR 2005, section 2.1)
//! needs every intersection and must recognise a tangential contact.
//!
//! Classification is decided by exact signs only (`geom::predicates::orient3d_filtered`: the
//! exact `orient3d` sign, answered by an inlined floating-point filter when it is certain), so a
//! geometric point gets one answer from every triangle that contains it:
//!
//! - the segment `[a, b]` reaches the plane of triangle `p0 p1 p2` iff `orient(p, a)` and
//!   `orient(p, b)` are not the same non-zero sign; both zero means the segment lies in the
//!   plane (the coplanar case below);
//! - the line `ab` meets the closed triangle iff the three Plücker signs
//!   `orient(a, b, p1, p2)`, `orient(a, b, p2, p0)`, `orient(a, b, p0, p1)` do not differ;
//!   one zero puts the point on an edge, two on a vertex. The signs for an edge are the same
//!   (negated) for both triangles sharing it, so a hit on an edge or vertex is found by all its
//!   triangles and reported once, under the canonical feature id.
//!
//! Kind: a face hit is a crossing. At an edge the line crosses iff it passes both triangle
//! planes in the same direction (outward or inward); otherwise it grazes the ridge (touch). At a
//! vertex the line crosses iff the link of the vertex, projected along the line, winds around
//! it (winding number ±1 rather than 0): the projected link is summed as signed angles, the
//! signs exact and the magnitudes in `f64`. A contact in which the line lies in the plane of a
//! triangle is a touch: such coplanar overlaps are intervals (clipped in 2D with exact
//! `orient2d` signs), adjacent ones are merged, every point hit inside them is absorbed, and
//! each interval is reported as one `Touch` hit at its midpoint.
//!
//! Canonical orientation (DESIGN.md section 4): the segment is turned so that `a < b`
//! lexicographically before anything is computed, so `[b, a]` gets exactly the mirrored answer.
//!
//! Endpoints on G: a hit at `t = 0` (resp. `1`) is reported iff the exact predicates put `a`
//! (resp. `b`) on G; its kind describes the line there. A site computed in floating point is
//! usually not exactly on G, so a segment from it reports its own location at a tiny `t` or not
//! at all; callers filter hits with `t` below an epsilon. A degenerate segment (`a == b`) has no
//! hits.

use super::coplanar::{absorb_overlaps, coplanar_overlap};
use super::hit_kind::face_point;
use super::oracle::{Feature, Hit, HitKind, SurfaceOracle};
use crate::geom::predicates::{orient3d_filtered as orient3d, Sign};
use crate::geom::DVec3;

/// Which part of a triangle (local indices) the line of a segment meets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Local {
    Face,
    /// Local edge `k` joins corners `k` and `k + 1`.
    Edge(usize),
    Vertex(usize),
}

/// The contact of a segment with one triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Contact {
    None,
    Point {
        at: Local,
        at_start: bool,
        at_end: bool,
    },
    Coplanar(f64, f64),
}

/// Classifies the closed segment `[a, b]` against the closed triangle `p`.
fn triangle_contact(a: DVec3, b: DVec3, p: &[DVec3; 3]) -> Contact {
    let sa = orient3d(p[0], p[1], p[2], a);
    let sb = orient3d(p[0], p[1], p[2], b);
    if sa == sb {
        return match sa {
            Sign::Zero => coplanar_overlap(a, b, p),
            _ => Contact::None,
        };
    }
    // Edge k of the triangle joins corners k and k + 1.
    let s = [
        orient3d(a, b, p[0], p[1]),
        orient3d(a, b, p[1], p[2]),
        orient3d(a, b, p[2], p[0]),
    ];
    let pos = s.contains(&Sign::Positive);
    let neg = s.contains(&Sign::Negative);
    if pos && neg {
        return Contact::None;
    }
    let zero = |k: usize| (s[k] == Sign::Zero) as u8;
    let at = match zero(0) | zero(1) << 1 | zero(2) << 2 {
        0 => Local::Face,
        1 => Local::Edge(0),
        2 => Local::Edge(1),
        4 => Local::Edge(2),
        // Edges k and k + 1 share corner k + 1.
        3 => Local::Vertex(1),
        6 => Local::Vertex(2),
        5 => Local::Vertex(0),
        _ => return Contact::None, // degenerate triangle
    };
    Contact::Point {
        at,
        at_start: sa == Sign::Zero,
        at_end: sb == Sign::Zero,
    }
}

/// Parameter of the point `x` projected on the segment `a + t d`.
#[inline]
fn parameter(a: DVec3, d: DVec3, x: DVec3) -> f64 {
    ((x - a).dot(d) / d.length_squared()).clamp(0.0, 1.0)
}

impl SurfaceOracle {
    /// All intersections of the closed segment `[a, b]` with G, sorted by `t ∈ [0, 1]` from `a`
    /// (see the module docs for the classification and the conventions at endpoints). A hit on
    /// an edge or vertex shared by several triangles is one hit; `[b, a]` gets the same hits with
    /// mirrored `t`. Clears `out` first; allocates only for coplanar overlaps.
    pub fn segment_hits(&self, a: DVec3, b: DVec3, out: &mut Vec<Hit>) {
        self.segment_hits_with(a, b, out, |oracle, a, b, visit| {
            oracle.bvh.for_each_on_segment(a, b, |i| {
                visit(oracle.bvh.order[i], &oracle.bvh.leaf_corners[i])
            })
        });
    }

    /// [`SurfaceOracle::segment_hits`] with only the triangles `among` as candidates: the same
    /// hits when every triangle of G meeting the segment is among them (the classification
    /// is exact and per triangle; the BVH only culls).
    pub fn segment_hits_among(&self, a: DVec3, b: DVec3, among: &[u32], out: &mut Vec<Hit>) {
        self.segment_hits_with(a, b, out, |oracle, _, _, visit| {
            for &t in among {
                visit(t, &oracle.surface.corners(t as usize))
            }
        });
    }

    /// [`SurfaceOracle::segment_hits`] by a loop over all triangles (for tests).
    pub fn segment_hits_brute(&self, a: DVec3, b: DVec3, out: &mut Vec<Hit>) {
        self.segment_hits_with(a, b, out, |oracle, _, _, visit| {
            for t in 0..oracle.surface.triangles.len() {
                visit(t as u32, &oracle.surface.corners(t))
            }
        });
    }

    /// All intersections of the ray `origin + s dir` (`s >= 0`) with G, cut where it leaves
    /// [`SurfaceOracle::bounds`]; `t` is the ray parameter `s`. Otherwise as `segment_hits`.
    pub fn ray_hits(&self, origin: DVec3, dir: DVec3, out: &mut Vec<Hit>) {
        out.clear();
        let Some((s0, s1)) = self.bounds.clip_line(origin, dir, 0.0, f64::INFINITY) else {
            return;
        };
        let start = if s0 == 0.0 { origin } else { origin + s0 * dir };
        self.segment_hits(start, origin + s1 * dir, out);
        for h in out.iter_mut() {
            h.t = s0 + h.t * (s1 - s0);
        }
    }

    /// The shared driver: canonical orientation, candidates from `candidates`, dedup by
    /// feature, coplanar merge, sort, mirror.
    fn segment_hits_with<C>(&self, a: DVec3, b: DVec3, out: &mut Vec<Hit>, candidates: C)
    where
        C: FnOnce(&SurfaceOracle, DVec3, DVec3, &mut dyn FnMut(u32, &[DVec3; 3])),
    {
        out.clear();
        if a == b || !a.is_finite() || !b.is_finite() {
            return;
        }
        let swapped = b.to_array() < a.to_array();
        let (a, b) = if swapped { (b, a) } else { (a, b) };
        let mut overlaps: Vec<(f64, f64, u32)> = Vec::new();
        candidates(
            self,
            a,
            b,
            &mut |tri, corners| match triangle_contact(a, b, corners) {
                Contact::None => {}
                Contact::Coplanar(t0, t1) => overlaps.push((t0, t1, tri)),
                Contact::Point {
                    at,
                    at_start,
                    at_end,
                } => {
                    let feature = self.global_feature(tri, at);
                    if out.iter().all(|h| h.feature != feature) {
                        out.push(self.make_hit(a, b, feature, tri, corners, at_start, at_end));
                    }
                }
            },
        );
        if !overlaps.is_empty() {
            absorb_overlaps(a, b, &mut overlaps, out);
        }
        out.sort_unstable_by(|p, q| {
            p.t.total_cmp(&q.t)
                .then(p.feature.key().cmp(&q.feature.key()))
        });
        if swapped {
            out.reverse();
            for h in out.iter_mut() {
                h.t = 1.0 - h.t;
            }
        }
    }

    /// The global id of a local feature of triangle `tri`.
    fn global_feature(&self, tri: u32, at: Local) -> Feature {
        let t = tri as usize;
        match at {
            Local::Face => Feature::Face(tri),
            Local::Edge(k) => Feature::Edge(self.surface.triangle_edges[t][k]),
            Local::Vertex(k) => Feature::Vertex(self.surface.triangles[t][k]),
        }
    }

    /// Builds the hit for `feature`, computing the point, parameter and kind from the feature
    /// itself (not from the triangle that found it), so the answer is canonical.
    #[allow(clippy::too_many_arguments)]
    fn make_hit(
        &self,
        a: DVec3,
        b: DVec3,
        feature: Feature,
        tri: u32,
        corners: &[DVec3; 3],
        at_start: bool,
        at_end: bool,
    ) -> Hit {
        let d = b - a;
        let (point, triangle, kind) = match feature {
            Feature::Face(_) => (face_point(a, b, corners), tri, HitKind::Crossing),
            Feature::Edge(e) => (
                self.edge_point(a, d, e),
                self.edge_triangle(e),
                self.edge_kind(a, b, e),
            ),
            Feature::Vertex(v) => (
                self.surface.positions[v as usize],
                self.vertex_triangle[v as usize],
                self.vertex_kind(a, b, v),
            ),
        };
        let (point, t) = if at_start {
            (a, 0.0)
        } else if at_end {
            (b, 1.0)
        } else {
            (point, parameter(a, d, point))
        };
        Hit {
            t,
            point,
            triangle,
            feature,
            kind,
        }
    }
}
