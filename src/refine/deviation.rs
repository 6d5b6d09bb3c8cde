//! The distance bound (`Params::max_distance`): how far a restricted triangle `t` strays from G.
//!
//! CGAL Mesh_3's `facet_distance` measures the distance between the circumcentre of `t` and the
//! centre of its surface Delaunay ball, `c = dual(t) ∩ G`. That is one probe, at the
//! circumcentre; on a curved G the largest gap between `t` and G can sit elsewhere (towards an
//! edge whose neighbour bends the other way), and measured on the bunny that test alone let the
//! output's Hausdorff distance reach 1.6–1.9× the bound. We take the largest of
//!
//! * `|circumcentre(t) − c|` (CGAL's figure), and
//! * the exact distance from G of `t`'s centroid, its three edge midpoints and three interior
//!   points (barycentric 0.6, 0.2, 0.2) (point–triangle
//!   distances to the triangles of G near `t`, found with G's BVH in a box of radius the longest
//!   edge: `t`'s vertices lie on G, so no point of `t` is further than that from G).
//!
//! Those probe T → G. The other direction matters at G's own creases and corners, which T can
//! cut off while all of T stays close to G: where G folds by an interior angle θ, a chord of T
//! that is `d` from the crease is only `d·sin(θ/2)` from G's faces. So [`far_input_vertex`]
//! takes the vertices of G, and points along G's edges (a quarter of the umbrella's smallest
//! circumradius apart), in the part of G near a sample `q` (the triangles of G that meet its
//! Voronoi cell), keeps those
//! nearer to `q` than to the other vertices of its umbrella, and measures their exact distance
//! to the umbrella's triangles; the furthest beyond the bound is inserted itself (it is a point
//! of G), unless a triangle of a neighbour's umbrella lies within the bound of it (where the
//! umbrella's triangles are obtuse, `q`'s cell reaches past its link: such a point is close to
//! T, and inserting it only spent a badly spaced vertex, 8–11 % of the output on a smooth
//! sphere).
//!
//! When the largest exceeds the bound, GeomRecov inserts `c`, as for its other criteria: `t` is
//! split where G is, and the triangles around `c` are smaller, so the deviation falls as the
//! square of their size on a smooth part of G. The size floor bounds the run on a crease.
//!
//! # Protected features
//! With feature protection (`refine::protection`) the refinement runs in the power diagram,
//! and every part of the distance test reads it, so that nothing asks for points the balls
//! own (before, the far-point probes asked for G's points inside and just outside the balls,
//! and those just outside piled samples onto the balls' spheres: a target search on a CSG
//! bracket passed 37k samples unconverged where it aimed at 8k):
//! * **Far points of G are judged in power cells.** A point of G belongs to the sample whose
//!   power cell holds it: [`far_input_vertex`] keeps a point only when it has less power to `q`
//!   than to `q`'s other umbrella corners (a ball centre's power is `|x − c|² − r²`) and
//!   `q`'s neighbours in the regular triangulation (exact power comparisons), so no point in
//!   or next to a ball is asked for. A ball centre's own cell is exempt, as its facets are.
//! * **A facet with a ball corner is held to the bound while its surface power ball is larger
//!   than its balls** (`refine::geometry`): a sample at its dual point then lies at least a
//!   ball radius from every weight-0 sample, so this terminates as the size criteria do; the
//!   smaller ones are the balls' own resolution, bounded by sizing the balls (next). CGAL's
//!   figure for such a facet ([`deviation_power`]) measures from its *weighted* circumcentre,
//!   where its power edge crosses its plane: the distance from the dual point to that plane.
//! * **The balls are sized for the bound** ([`ball_radius_bounds`], read by
//!   `protection::protect_surface` beside `12λ·H`): a ball's triangles span about `1.5 r`, a
//!   chord that strays `(1.5 r)²κ/8` from a curve of curvature `κ` and `0.375 r θ` across a
//!   single turn `θ` of a coarse G. G's turns are read at its vertices: a feature polyline's
//!   turning angle over its segments, and each non-feature edge's dihedral angle over the
//!   width of its two triangles; the bound is made `BALL_SLOPE`-Lipschitz along G's edges so
//!   that a ball on a straight crease does not reach into a curved one next to it. Which bound
//!   ([`ball_distance`]): the run's own; in a target search every step keeps the balls of its
//!   first run, so they are sized for half the bound predicted for N (a function of G and N,
//!   which `refine::verify` recomputes). Measured (release, `--features --target-vertices`,
//!   two-sided Hausdorff over 200k samples, share of the diagonal): CSG bracket seed 41 at
//!   20k 5.0e-5 (before: 5.2e-3, unconverged after 60 s), fandisk at 30k 9.1e-5 (5.0e-4).

use super::state::Refiner;
use crate::features::Features;
use crate::geom::construct::{point_triangle_distance, tri_circumcenter, tri_circumradius};
use crate::geom::DVec3;
use crate::restricted::DualHit;
use crate::surface::{Surface, SurfaceOracle};

/// Distance from `p` to G, given an upper bound `bound` of it (`bound` itself when no
/// triangle of G is nearer): a branch-and-bound nearest-triangle query of G's BVH.
pub fn distance_to_g(oracle: &SurfaceOracle, p: DVec3, bound: f64) -> f64 {
    let s = oracle.surface();
    let bvh = oracle.bvh();
    bvh.nearest(p, bound, |i| {
        let [a, b, c] = s.corners(bvh.order[i] as usize);
        point_triangle_distance(p, a, b, c)
    })
    .map_or(bound, |(d, _)| d)
}

/// The points of `abc` whose distance from G is measured (module docs).
fn probes([a, b, c]: [DVec3; 3]) -> [DVec3; 7] {
    [
        (a + b + c) / 3.0,
        (a + b) * 0.5,
        (b + c) * 0.5,
        (c + a) * 0.5,
        a * 0.6 + (b + c) * 0.2,
        b * 0.6 + (c + a) * 0.2,
        c * 0.6 + (a + b) * 0.2,
    ]
}

/// CGAL's figure: the distance between the circumcentre of `abc` and `dual_point`.
fn centre_gap([a, b, c]: [DVec3; 3], dual_point: DVec3) -> f64 {
    let centre = tri_circumcenter(a, b, c);
    if centre.is_finite() {
        (centre - dual_point).length()
    } else {
        0.0
    }
}

/// The deviation of the restricted triangle `abc`, whose dual meets G at `dual_point` (see the
/// module docs).
pub fn deviation(oracle: &SurfaceOracle, [a, b, c]: [DVec3; 3], dual_point: DVec3) -> f64 {
    let longest = (b - a).length().max((c - b).length()).max((a - c).length());
    probes([a, b, c])
        .into_iter()
        .map(|p| distance_to_g(oracle, p, longest))
        .fold(centre_gap([a, b, c], dual_point), f64::max)
}

/// [`deviation`] of a restricted facet with a protecting ball among its corners: the centre
/// in CGAL's figure is then the facet's *weighted* circumcentre, where its power-diagram edge
/// (perpendicular to the facet) crosses its plane, so the figure is the distance from
/// `dual_point` to that plane (the unweighted circumcentre of such a needle is far off it).
pub fn deviation_power(oracle: &SurfaceOracle, [a, b, c]: [DVec3; 3], dual_point: DVec3) -> f64 {
    let longest = (b - a).length().max((c - b).length()).max((a - c).length());
    probes([a, b, c])
        .into_iter()
        .map(|p| distance_to_g(oracle, p, longest))
        .fold(plane_gap([a, b, c], dual_point), f64::max)
}

/// The distance from `dual_point` to the plane of `abc` ([`deviation_power`]).
fn plane_gap([a, b, c]: [DVec3; 3], dual_point: DVec3) -> f64 {
    let n = (b - a).cross(c - a);
    let gap = ((dual_point - a).dot(n) / n.length()).abs();
    if gap.is_finite() {
        gap
    } else {
        0.0
    }
}

/// Whether [`deviation`] exceeds `bound` — the criterion's question ([`deviation_within`]).
pub fn deviates(
    oracle: &SurfaceOracle,
    abc: [DVec3; 3],
    dual_point: DVec3,
    hints: Hints,
    bound: f64,
) -> bool {
    deviation_within(oracle, abc, dual_point, hints, bound).is_none()
}

/// Triangles of G for [`deviation_within`]: the one holding the dual point first, then up to
/// three more (`u32::MAX` for none; with feature protection the refinement passes the
/// triangles holding the facet's corners).
pub type Hints = [u32; 4];

/// [`Hints`] with the dual point's triangle alone.
pub fn hint(t: u32) -> Hints {
    [t, u32::MAX, u32::MAX, u32::MAX]
}

/// [`deviation`] against `bound`, answered faster than computing it: `None` when it exceeds
/// `bound`, else an upper bound of it, found on the way at no extra cost (what a target search
/// caches per sample to know which samples a tighter bound can fail, see
/// [`super::driver::refine_further`]). A probe within `bound` of `hint` (the triangle of G
/// holding `dual_point`; once T is finer than G, nearly always) passes at once with that
/// distance as its upper bound, any other asks G's BVH only within `bound` (a query pruned at
/// `bound` visits a few nodes, one pruned at the triangle's longest edge many), and the answer
/// comes at the first probe beyond it. A probe exactly at `bound` counts as beyond (a tie of
/// measure zero). The other `hints` (seeds) serve as the first does, for a probe that is not
/// within `bound` of it: a facet across a crease of G has its dual point's triangle on one
/// side, and its probes near the corners on the other side are within the bound of their
/// corners' triangles (with feature protection the refinement passes those; the answer is
/// `None` exactly when without them, the upper bound can be larger).
pub fn deviation_within(
    oracle: &SurfaceOracle,
    abc: [DVec3; 3],
    dual_point: DVec3,
    hints: Hints,
    bound: f64,
) -> Option<f64> {
    within(oracle, abc, centre_gap(abc, dual_point), hints, bound)
}

/// [`deviation_within`] for [`deviation_power`]: a facet with a protecting ball corner.
pub fn deviation_power_within(
    oracle: &SurfaceOracle,
    abc: [DVec3; 3],
    dual_point: DVec3,
    hints: Hints,
    bound: f64,
) -> Option<f64> {
    within(oracle, abc, plane_gap(abc, dual_point), hints, bound)
}

/// [`deviation_within`] given the centre figure `gap`.
fn within(
    oracle: &SurfaceOracle,
    abc: [DVec3; 3],
    gap: f64,
    hints: Hints,
    bound: f64,
) -> Option<f64> {
    let s = oracle.surface();
    let [ha, hb, hc] = s.corners(hints[0] as usize);
    let mut upper = gap;
    if upper > bound {
        return None;
    }
    for p in probes(abc) {
        let mut d = point_triangle_distance(p, ha, hb, hc);
        if d > bound {
            d = hints[1..]
                .iter()
                .filter(|&&t| t != u32::MAX && t != hints[0])
                .map(|&t| {
                    let [a, b, c] = s.corners(t as usize);
                    point_triangle_distance(p, a, b, c)
                })
                .fold(f64::INFINITY, f64::min);
        }
        if d > bound {
            d = distance_to_g(oracle, p, bound);
            if d >= bound {
                return None;
            }
        }
        upper = upper.max(d);
    }
    Some(upper)
}

/// The largest [`deviation`] over the simple restricted triangles of `r` (the report's
/// `density.maxDeviation`). The upper bounds cached per sample by the geometry tests
/// (`Refiner::deviation_upper`, valid while the sample's cell is unchanged, and a triangle's
/// record changes only with the cells of all three of its vertices) bound each triangle through
/// a vertex whose bound is valid; triangles are measured exactly in decreasing order of that
/// bound, and the scan stops at the first bound not above the maximum found: the same value as
/// measuring every triangle.
pub fn max_deviation(r: &Refiner) -> f64 {
    let mut facets: Vec<(f64, &DualHit)> = r
        .duals
        .iter()
        .filter(|f| f.is_simple())
        .map(|f| {
            let bound = f
                .vertices
                .map(|v| r.deviation_upper[v as usize][0])
                .into_iter()
                .filter(|b| !b.is_nan())
                .fold(f64::INFINITY, f64::min);
            (bound, f)
        })
        .collect();
    facets.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
    let mut worst = 0.0f64;
    for (bound, f) in facets {
        if bound <= worst {
            break;
        }
        let corners = f.vertices.map(|v| r.position(v));
        let dev = match f.vertices.iter().any(|&v| r.dt.weight(v) != 0.0) {
            false => deviation(r.oracle, corners, f.point),
            true => deviation_power(r.oracle, corners, f.point),
        };
        worst = worst.max(dev);
    }
    worst
}

/// How fast the balls' radius bound may grow along G (module docs): the protection's own
/// growth rate (`ProtectParams::growth`), so that a ball is at most `1 / (1 − slope)` times the
/// bound at any point of G inside it.
pub const BALL_SLOPE: f64 = 0.25;

/// The largest radius of a protecting ball whose triangles keep within `bound` of G where G
/// turns by the angle `theta` over the length `len` (module docs): a chord of length `1.5 r`
/// (between consecutive centres, or from a centre to a sample just outside its ball) strays
/// `(1.5 r)² κ / 8` from a curve of curvature `κ = θ / len` when it spans many such turns, and
/// `0.375 r θ` when it spans one (G coarser than the ball); the smaller radius of the two.
pub fn ball_radius_for(bound: f64, theta: f64, len: f64) -> f64 {
    if !(theta > 0.0 && len > 0.0) {
        return f64::INFINITY;
    }
    let smooth = (8.0 * bound * len / theta).sqrt() / 1.5;
    let single = bound / (0.375 * theta);
    smooth.min(single)
}

/// Per vertex of G, the radius of a protecting ball whose triangles keep within `bound` of G
/// (module docs): [`ball_radius_for`] the turning angle of a feature polyline through the
/// vertex over its mean segment length there, and for each non-feature edge `e` at it its
/// dihedral angle `φ_e` over the mean height `(h₁ + h₂)/2` of its two triangles (a strip of
/// width `w` bent by `φ`), the smallest, at least `floor` (the run's size floor), made
/// [`BALL_SLOPE`]-Lipschitz along G's edges; infinite where G is flat throughout.
pub fn ball_radius_bounds(s: &Surface, features: &Features, bound: f64, floor: f64) -> Vec<f64> {
    let mut r = vec![f64::INFINITY; s.positions.len()];
    let pos = |v: u32| s.positions[v as usize];
    let angle = |a: DVec3, b: DVec3| a.cross(b).length().atan2(a.dot(b));
    for poly in &features.polylines {
        let v = &poly.vertices;
        let n = v.len();
        let inner = match poly.closed {
            true => 0..n,
            false => 1..n.saturating_sub(1),
        };
        for i in inner {
            let (a, b, c) = (pos(v[(i + n - 1) % n]), pos(v[i]), pos(v[(i + 1) % n]));
            let len = 0.5 * ((b - a).length() + (c - b).length());
            let x = &mut r[v[i] as usize];
            *x = x.min(ball_radius_for(bound, angle(b - a, c - b), len));
        }
    }
    for (&[a, b], &[t0, t1]) in s.edges.iter().zip(&s.edge_triangles) {
        let key = [a.min(b), a.max(b)];
        if t1 == u32::MAX
            || features
                .edges
                .binary_search_by_key(&key, |e| e.ends)
                .is_ok()
        {
            continue;
        }
        let len = (pos(a) - pos(b)).length();
        let (n0, n1) = (
            s.triangle_normal(t0 as usize),
            s.triangle_normal(t1 as usize),
        );
        let height = |t: u32| {
            let [x, y, z] = s.corners(t as usize);
            (y - x).cross(z - x).length() / len
        };
        let radius = ball_radius_for(bound, angle(n0, n1), 0.5 * (height(t0) + height(t1)));
        for v in [a, b] {
            r[v as usize] = r[v as usize].min(radius);
        }
    }
    for x in &mut r {
        *x = x.max(floor) / BALL_SLOPE;
    }
    super::sizing::lipschitz(s, &mut r);
    for x in &mut r {
        *x *= BALL_SLOPE;
    }
    r
}

/// The share of a target search's predicted distance bound its balls are sized for (module
/// docs): the prediction is off by up to about 1.6× either way on creased models, and smaller
/// balls cost only the vertices along the features.
pub const BALL_MARGIN: f64 = 0.5;

/// The distance bound the protecting balls of a run with `params` on G are sized for (module
/// docs): `params.ball_distance` when a target search set it, else, with a target vertex
/// count, [`BALL_MARGIN`] times the bound predicted for it
/// ([`super::target::predicted_distance`]), capped by the user's, else the run's own bound. A
/// function of G and the user's parameters alone, so `refine::verify` recomputes the same balls.
pub fn ball_distance(s: &Surface, params: &super::Params) -> Option<f64> {
    let own = params.distance_bound(s.bbox.diagonal());
    match (params.ball_distance, params.target_vertices) {
        (Some(d), _) => Some(d),
        (None, Some(n)) => {
            let protected = params.features.then_some(params.feature_angle);
            let predicted = BALL_MARGIN * super::target::predicted_distance(s, n, protected);
            Some(own.map_or(predicted, |c| c.min(predicted)))
        }
        (None, None) => own,
    }
}

/// Most probes per edge of G in [`far_input_vertex`].
const EDGE_PROBES: usize = 16;

/// The point of G furthest beyond `bound` from the umbrella `facets` of sample `q` (module
/// docs), among the corners of G's triangles `near` and points along their edges: its
/// position, a triangle of G containing it and its distance from `q` — the size the size floor
/// is checked against, as for any refinement point (its distance from the umbrella, at most
/// that, can be below the floor when the bound is: a bound under the size floor must not leave
/// the run unconverged). A candidate counts only when
/// `in_cell`, the first of the pair, confirms that `q` is its nearest sample — in power, with
/// protecting balls: `weights` are the corners' (module docs) — (asked only of a candidate that
/// would become the furthest): a point nearer another sample — an existing sample itself, above
/// all — is that sample's to judge, and inserting it would be refused as too close.
///
/// A candidate beyond `bound` from the umbrella for which `covered`, the second, says T is
/// within reach of it otherwise does not count either. The caller's cover: a triangle of a
/// neighbour's umbrella within `bound` (a point of `q`'s cell can project past the umbrella's
/// link where its triangles are obtuse; inserting it only spent a badly spaced vertex, on a
/// smooth sphere under a distance bound 8–11 % of the output's vertices), or `q` itself
/// within the size floor (G's detail below what the run resolves: a UV sphere's pole, whose
/// fans of slivers fold at their width, left δ runs there unconverged, refused as too small).
///
/// `upper` is raised to the largest distance within `bound` among the candidates, and to the
/// umbrella distance of every covered one (their cover lies in other cells, which can change
/// while `q`'s does not: so a tighter bound tests `q` again): when the answer is `None`, every
/// other candidate beyond `bound` was found outside `q`'s cell, so `upper` bounds the distance
/// of every candidate in it (for as long as the cell does not change).
pub fn far_input_vertex(
    oracle: &SurfaceOracle,
    q: DVec3,
    (facets, weights): (&[[DVec3; 3]], &[[f64; 3]]),
    near: &[u32],
    bound: f64,
    upper: &mut f64,
    (mut in_cell, mut covered): (impl FnMut(DVec3) -> bool, impl FnMut(DVec3) -> bool),
) -> Option<(DVec3, u32, f64)> {
    let s = oracle.surface();
    let mut best: Option<(DVec3, u32, f64)> = None;
    // Probes along G's edges, a quarter of the umbrella's smallest circumradius apart (at most
    // EDGE_PROBES per edge), besides the vertices themselves.
    let spacing = facets
        .iter()
        .map(|&[a, b, c]| tri_circumradius(a, b, c))
        .fold(f64::INFINITY, f64::min)
        * 0.25;
    // The umbrella's other corners, each once (a corner is in two or three facets: the same
    // `any` below, over a third of the terms).
    let mut others: Vec<(DVec3, f64)> = Vec::with_capacity(3 * facets.len());
    for (&p, &w) in facets.iter().flatten().zip(weights.iter().flatten()) {
        if p != q && !others.contains(&(p, w)) {
            others.push((p, w));
        }
    }
    // Each facet's bounding sphere: its centroid and the distance to its furthest corner.
    let spheres: Vec<(DVec3, f64)> = facets
        .iter()
        .map(|&[a, b, c]| {
            let g = (a + b + c) / 3.0;
            let r = (a - g).length().max((b - g).length()).max((c - g).length());
            (g, r)
        })
        .collect();
    let mut probes: Vec<DVec3> = Vec::new();
    // A vertex of G is probed at the first of its triangles only: the same point again gives
    // the same answers, which change neither `upper` nor `best` (replaced only by a larger
    // distance), so the result is the same bits.
    let mut probed: Vec<u32> = Vec::new();
    for &t in near {
        let tri = s.triangles[t as usize];
        probes.clear();
        for k in 0..3 {
            let u = s.positions[tri[k] as usize];
            let w = s.positions[tri[(k + 1) % 3] as usize];
            if !probed.contains(&tri[k]) {
                probed.push(tri[k]);
                probes.push(u);
            }
            let steps = ((u - w).length() / spacing)
                .ceil()
                .clamp(1.0, EDGE_PROBES as f64) as usize;
            probes.extend((1..steps).map(|i| u + (w - u) * (i as f64 / steps as f64)));
        }
        for &x in &probes {
            let dq = (x - q).length_squared();
            // In power: `q` has weight 0, a ball centre among the corners its radius².
            let nearer_umbrella_vertex = others
                .iter()
                .any(|&(p, w)| (x - p).length_squared() - w < dq);
            if nearer_umbrella_vertex {
                continue;
            }
            // The distance to the umbrella, as far as it matters: a facet whose bounding
            // sphere lies further than the nearest distance so far cannot lower it (skipped
            // with a margin far above the rounding, so the minimum is the same bits), and once
            // a facet is within both the bound and `upper`, the rest changes nothing below.
            let settled = bound.min(*upper);
            let mut d = f64::INFINITY;
            for (&[a, b, c], &(g, r)) in facets.iter().zip(&spheres) {
                let reach = (x - g).length();
                if reach - r > d + 1e-12 * (reach + r) {
                    continue;
                }
                d = d.min(point_triangle_distance(x, a, b, c));
                if d <= settled {
                    break;
                }
            }
            if d <= bound {
                *upper = upper.max(d);
            } else if d > bound && best.map_or(true, |(_, _, e)| d > e) && in_cell(x) {
                if covered(x) {
                    *upper = upper.max(d);
                } else {
                    best = Some((x, t, d));
                }
            }
        }
    }
    best.map(|(x, t, _)| (x, t, (x - q).length()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::Surface;

    #[test]
    fn ball_radii_keep_their_chords_within_the_bound() {
        // A chord of 1.5 r across many turns of a curve of curvature θ/len strays
        // (1.5 r)² κ / 8, across one turn θ about 0.375 r θ: each radius meets the bound on
        // the regime that decides it, the smaller one.
        let (bound, theta) = (1e-3, 0.1);
        for len in [1e-3, 1.0] {
            let r = ball_radius_for(bound, theta, len);
            let smooth = (1.5 * r).powi(2) * (theta / len) / 8.0;
            let single = 0.375 * r * theta;
            assert!(smooth <= bound * (1.0 + 1e-12) && single <= bound * (1.0 + 1e-12));
            assert!(
                (smooth.max(single) / bound - 1.0).abs() < 1e-12,
                "{smooth} {single}"
            );
        }
        assert_eq!(ball_radius_for(bound, 0.0, 1.0), f64::INFINITY);
        // A box is flat along its straight creases: no bound on its balls.
        let s = Surface::box_between(DVec3::ZERO, DVec3::ONE);
        let f = crate::features::detect(
            &s.positions,
            &s.triangles,
            &[],
            &crate::features::FeatureOptions { angle: 60.0 },
        )
        .expect("features");
        assert_eq!(f.polylines.len(), 12);
        let r = ball_radius_bounds(&s, &f, bound, 1e-6);
        assert!(r.iter().all(|x| x.is_infinite()), "{r:?}");
    }

    #[test]
    fn flat_and_bent() {
        // G: the box [-5, 5]² × [-10, 0], whose top face is the plane z = 0.
        let s = Surface::box_between(DVec3::new(-5.0, -5.0, -10.0), DVec3::new(5.0, 5.0, 0.0));
        let oracle = SurfaceOracle::new(s);
        // A triangle in G with its dual point at its circumcentre deviates by nothing.
        let p = |x, y| DVec3::new(x, y, 0.0);
        let t = [p(0.1, 0.1), p(0.6, 0.1), p(0.1, 0.6)];
        let cc = tri_circumcenter(t[0], t[1], t[2]);
        assert!(deviation(&oracle, t, cc) < 1e-12);
        // Lift one corner by 0.3: the furthest probe is the interior point of weight 0.6 at
        // that corner, 0.18 off G (the edge midpoints towards it are 0.15 off).
        let lifted = [t[0], t[1], DVec3::new(0.1, 0.6, 0.3)];
        let d = deviation(&oracle, lifted, cc);
        assert!((d - 0.18).abs() < 1e-9, "{d}");
        // The criterion's faster question agrees, whatever triangle of G it is hinted with
        // (2 holds the dual point, 0 is the bottom face).
        for hints in [hint(2), hint(0), [0, 2, 1, u32::MAX], [2, 0, 0, 3]] {
            assert!(deviates(&oracle, lifted, cc, hints, 0.17));
            assert!(!deviates(&oracle, lifted, cc, hints, 0.19));
            assert!(!deviates(&oracle, t, cc, hints, 1e-9));
        }
        // CGAL's figure alone: the circumcentre's distance from the dual point.
        let far = cc + DVec3::new(0.0, 0.0, 0.4);
        assert!((deviation(&oracle, t, far) - 0.4).abs() < 1e-12);
    }

    #[test]
    fn a_far_point_of_g_covered_by_the_neighbours_is_not_inserted() {
        // G: the box [-5, 5]² × [-10, 0]; q's umbrella is one small triangle near the top
        // corner (5, 5, 0), which is 0.71 from it: past the umbrella's link.
        let s = Surface::box_between(DVec3::new(-5.0, -5.0, -10.0), DVec3::new(5.0, 5.0, 0.0));
        let near: Vec<u32> = (0..s.triangles.len() as u32).collect();
        let oracle = SurfaceOracle::new(s);
        let p = |x, y| DVec3::new(x, y, 0.0);
        let q = p(4.5, 4.5);
        let umbrella = [[q, p(4.0, 4.4), p(4.4, 4.0)]];
        let weights = [[0.0; 3]];
        let in_cell = |x: DVec3| (x - q).length() < 1.0;
        let bound = 0.5;
        // Nothing of T covers the corner: it is inserted, and the bound cached stays below.
        let mut upper = 0.0;
        let far = far_input_vertex(
            &oracle,
            q,
            (&umbrella, &weights),
            &near,
            bound,
            &mut upper,
            (in_cell, |_| false),
        );
        let (x, _, size) = far.expect("the corner is beyond the bound");
        let [a, b, c] = umbrella[0];
        assert!(
            point_triangle_distance(x, a, b, c) > bound && (size - (x - q).length()).abs() < 1e-12
        );
        assert!(upper <= bound);
        // The neighbours' triangles cover it (and the points of G's edges near it): not
        // inserted, and the cached bound says that a tighter bound must test q again.
        let mut upper = 0.0;
        let covered = |x: DVec3| (x - p(5.0, 5.0)).length() < 1.0;
        let far = far_input_vertex(
            &oracle,
            q,
            (&umbrella, &weights),
            &near,
            bound,
            &mut upper,
            (in_cell, covered),
        );
        assert!(far.is_none());
        assert!(upper > bound, "{upper}");
    }
}
