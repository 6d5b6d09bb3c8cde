//! The geometry tests of GeomRecov (Dey–Li–Ray section 3), at one sample `q`: for every
//! restricted triangle `t` of the umbrella `Δt_q`, with circumradius `r(t)` and shortest edge
//! `ℓ(t)`, insert `c = dual(t) ∩ G` when
//!
//! 1. `ρ(t) = r(t) / ℓ(t) > 1 + 8λ` (radius-edge ratio, step 3(i)), or
//! 2. `r(t) / h_q > 12λ` with `h_q` the distance to the nearer pole (step 3(ii)), or
//! 3. `r(t)` exceeds the optional absolute cap, or
//! 4. `r(t) > 12λ·s·H(q)` with `H` the sizing field estimated once from G ([`super::sizing`]):
//!    the density keeps following λ where criterion 2 is switched off by its resolution floor,
//!    or
//! 5. the deviation of `t` from G exceeds the optional distance bound ([`super::deviation`]).
//!
//! **Resolution floor of criterion 2.** G is piecewise flat: every concave edge of G is a crease
//! where the medial axis of G itself touches the surface. Once the sample is much denser than
//! G's facets, `Vor Q` starts to see those creases, `h_q` shrinks with the sampling, and
//! criterion 2 would refine towards every concave edge without end. The paper excludes this by
//! assumption (G `(δ, μ)`-flat with `√(6δ) < λ / (1 + 8λ)`: the features of the smooth surface
//! are far larger than G's facets). We make it explicit: criterion 2 does not fire for a triangle
//! whose circumradius is below `Params::resolution_floor` times G's local edge length at `q`
//! (the largest mean edge length at the corners of the facet of G that contains `q`,
//! [`super::sizing::resolution_scale`]), i.e. `h_q` is read as `max(h_q, floor / 12λ)`.
//!
//! Topology is restored before the next geometry test runs: the queues of the topology tests
//! have priority (see `refine::queues`).

use super::deviation::{deviation_power_within, deviation_within, far_input_vertex};
use super::params::Params;
use super::report::Insertions;
use super::state::{Outcome, Refiner};
use crate::delaunay::VertexId;
use crate::geom::construct::{point_triangle_distance, tri_circumradius};
use crate::restricted::poles::{poles, PoleScratch};
use crate::restricted::DualHit;

/// Which geometry criterion fired.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Criterion {
    /// Radius-edge ratio.
    RadiusEdge,
    /// Circumradius over pole distance.
    PoleRatio,
    /// Absolute size cap.
    MaxRadius,
    /// Circumradius over the sizing field `H`.
    Sizing,
    /// Deviation from G above the distance bound.
    MaxDistance,
}

impl Criterion {
    /// Counts an insertion for this criterion.
    pub fn count(self, ins: &mut Insertions) {
        match self {
            Criterion::RadiusEdge => ins.radius_edge += 1,
            Criterion::PoleRatio => ins.pole_ratio += 1,
            Criterion::MaxRadius => ins.max_radius += 1,
            Criterion::Sizing => ins.sizing += 1,
            Criterion::MaxDistance => ins.max_distance += 1,
        }
    }
}

/// `h_q`, cached until the cell of `q` changes.
pub fn pole_distance(r: &mut Refiner, q: VertexId, scratch: &mut PoleScratch) -> f64 {
    let cached = r.pole_h[q as usize];
    if !cached.is_nan() {
        return cached;
    }
    let h = poles(&r.dt, r.oracle, q, r.normal(q), scratch).h();
    r.pole_h[q as usize] = h;
    h
}

/// Feature protection: the size of a restricted facet with a protecting ball among its
/// vertices, the radius of its *surface power ball*: the square root of the power of its dual
/// point `c` (on G) to its vertices (all equal), `|c − v|` for a weight-0 vertex `v`. A
/// point inserted for it lies at least that far from every weight-0 sample and with at least
/// its square as power to every ball, so the size criteria (sizing, cap, poles, distance)
/// terminate as without weights. The radius-edge ratio is not asked of such facets: next to a
/// ball, a triangle with the ball's centre and two samples near its sphere is skinny
/// whatever is inserted (the refinement then piles samples onto the sphere), and angles at
/// creases and corners of G cannot be bounded anyway. The distance bound is asked only while
/// the power ball is larger than the facet's balls: a chord between consecutive ball centres
/// deviates from a curved crease by its sagitta whatever is inserted next to it (the balls are
/// not refined), which the balls' sizing bounds instead (`refine::deviation`, "Protected
/// features"). Nor is the pole
/// ratio: G's medial axis reaches its creases, so the poles of a sample on one are as near
/// as the sampling (the size there follows `H` and the balls).
fn power_radius(r: &Refiner, f: &DualHit) -> f64 {
    match f.vertices.iter().find(|&&v| r.dt.weight(v) == 0.0) {
        Some(&v) => (f.point - r.position(v)).length(),
        None => {
            r.dt.weighted_point(f.vertices[0])
                .power(f.point)
                .max(0.0)
                .sqrt()
        }
    }
}

/// A lower bound of `h_q` from the umbrella `facets` of a weight-0 sample `q`: the nearer of
/// the largest ends of their duals on either side of G, which are Voronoi (power) vertices of
/// `V_q` on that side (`restricted::poles`). Only facets without a ball count: a record's end
/// distances are measured from its first corner, and from a ball's centre a power vertex `c`
/// is further than from `q` (`|q − c|² = |a − c|² − w_a`), so a ball facet's ends overstate
/// `q`'s poles (a converged protected Stanford bunny failed verify by it).
pub fn pole_lower_bound(r: &Refiner, facets: &[DualHit]) -> f64 {
    let (outer, inner) = facets
        .iter()
        .filter(|f| f.vertices.iter().all(|&v| r.dt.weight(v) == 0.0))
        .fold((0.0f64, 0.0f64), |(o, i), f| {
            (o.max(f.outer_end), i.max(f.inner_end))
        });
    outer.min(inner)
}

/// The GeomRecov test at `q`, given its umbrella `facets` ([`Refiner::umbrella`]).
pub fn geometry(
    r: &mut Refiner,
    params: &Params,
    q: VertexId,
    facets: &[DualHit],
    scratch: &mut PoleScratch,
) -> (Outcome, Option<Criterion>) {
    let mut h = None;
    // A triangle below 12λ of this lower bound of h_q passes without the exact poles.
    let h_lower = pole_lower_bound(r, facets);
    let resolution = params.resolution_floor * r.input_edge(q);
    let size_bound = r.sizing.as_ref().map_or(f64::INFINITY, |s| {
        let t = r.sample_triangle[q as usize];
        params.pole_ratio_bound() * s.at(r.oracle.surface(), t, r.position(q))
    });
    let distance_bound = r.distance_bound;
    // Upper bounds of the umbrella's deviations and of its far points' distances, found by the
    // distance tests on the way (`Refiner::deviation_upper`).
    let (mut upper, mut far_upper) = (0.0f64, 0.0f64);
    for f in facets.iter() {
        let [a, b, c] = f.vertices.map(|v| r.position(v));
        let weighted = f.vertices.iter().any(|&v| r.dt.weight(v) != 0.0);
        let radius = match weighted {
            false => tri_circumradius(a, b, c),
            true => power_radius(r, f),
        };
        let shortest = (b - a).length().min((c - b).length()).min((a - c).length());
        let fired = if !weighted && radius > params.radius_edge_bound() * shortest {
            Some(Criterion::RadiusEdge)
        } else if params.max_radius.is_some_and(|m| radius > m) {
            Some(Criterion::MaxRadius)
        } else if radius > size_bound {
            Some(Criterion::Sizing)
        } else if distance_bound.is_some_and(|d| {
            let dev = facet_deviation(r, q, f, [a, b, c], weighted, d);
            if weighted {
                // Held to the bound only while its surface power ball is larger than its
                // balls (`refine::deviation`, "Protected features"); measured either way: the
                // sample's cached bound (`Refiner::deviation_upper`) covers its umbrella.
                let held = radius > largest_ball(r, f);
                // An exempt facet beyond the bound leaves no finite bound of its deviation.
                upper = upper.max(dev.unwrap_or(f64::INFINITY));
                return dev.is_none() && held;
            }
            match dev {
                Some(u) => {
                    upper = upper.max(u);
                    false
                }
                None => true,
            }
        }) {
            Some(Criterion::MaxDistance)
        } else if weighted || radius <= resolution || radius <= params.pole_ratio_bound() * h_lower
        {
            None
        } else {
            let hq = *h.get_or_insert_with(|| pole_distance(r, q, scratch));
            (radius > params.pole_ratio_bound() * hq).then_some(Criterion::PoleRatio)
        };
        if let Some(c) = fired {
            let out = Outcome::Insert {
                point: f.point,
                triangle: f.triangle,
                size: radius,
            };
            return (out, Some(c));
        }
    }
    // The far points of G are judged at the sample whose power cell holds them; a ball
    // centre's cell is exempt, as its facets are (`refine::protection`).
    let far_test = distance_bound.filter(|_| !facets.is_empty() && r.dt.weight(q) == 0.0);
    if let Some(bound) = far_test {
        // The triangles meeting the cell: a first clip among those its insertion inherited
        // (`Refiner::inherited_meeting`), or the BVH's.
        if r.meeting[q as usize].is_none() || r.meeting_inherited[q as usize] {
            r.cell(q);
        }
        let corners: Vec<[_; 3]> = facets
            .iter()
            .map(|f| f.vertices.map(|v| r.position(v)))
            .collect();
        let weights: Vec<[f64; 3]> = facets
            .iter()
            .map(|f| f.vertices.map(|v| r.dt.weight(v)))
            .collect();
        // With balls, `q`'s cell is its power cell: the points with less power to `q` than
        // to each of its neighbours in the regular triangulation. Found when a candidate first
        // asks (most tests have none beyond the bound), as are the umbrella's other vertices.
        let mut neighbours: Option<Vec<VertexId>> = None;
        let near = r.meeting[q as usize].as_deref().unwrap_or(&[]);
        // The umbrella's other vertices, whose umbrellas cover what lies past its link.
        let mut umbrella_vertices: Option<Vec<VertexId>> = None;
        let mut theirs = Vec::new();
        let (dt, duals, floor, at) = (&r.dt, &r.duals, r.floor, r.position(q));
        if let Some((point, triangle, size)) = far_input_vertex(
            r.oracle,
            r.position(q),
            (&corners, &weights),
            near,
            bound,
            &mut far_upper,
            (
                |x| match r.dt.is_regular() {
                    false => r.dt.nearest_vertex(x, Some(r.dt.vertex_tet(q))) == q,
                    true => {
                        let n = neighbours.get_or_insert_with(|| power_neighbours(&r.dt, q));
                        in_power_cell(r, q, n, x)
                    }
                },
                |x| {
                    // Within the size floor of q, G's detail is below what the run resolves (a
                    // UV sphere's pole: fans of G's slivers fold at their width): x is within the
                    // floor of T (of q itself), and inserting it would be refused as too small.
                    (x - at).length() < floor
                        || umbrella_vertices
                            .get_or_insert_with(|| {
                                let mut u: Vec<VertexId> = facets
                                    .iter()
                                    .flat_map(|f| f.vertices)
                                    .filter(|&v| v != q)
                                    .collect();
                                u.sort_unstable();
                                u.dedup();
                                u
                            })
                            .iter()
                            .any(|&v| {
                                theirs.clear();
                                duals.umbrella(v, &mut theirs)
                                    && theirs.iter().any(|f| {
                                        let [a, b, c] = f.vertices.map(|u| dt.position(u));
                                        !f.vertices.contains(&q)
                                            && point_triangle_distance(x, a, b, c) <= bound
                                    })
                            })
                },
            ),
        ) {
            let out = Outcome::Insert {
                point,
                triangle,
                size,
            };
            return (out, Some(Criterion::MaxDistance));
        }
    }
    if distance_bound.is_some() {
        r.deviation_upper[q as usize] = [upper, far_upper];
    }
    (Outcome::Pass, None)
}

/// The distance test on the restricted facet `f` (corners `abc`) of `q`'s umbrella under
/// `bound`: [`deviation_power_within`] with a ball corner (`weighted`), else
/// [`deviation_within`]. Asked once per facet and bound: the answer is kept with the facet's
/// record (`DualTable::deviation`) for its other two corners' tests, the same bits as asking
/// again.
fn facet_deviation(
    r: &mut Refiner,
    q: VertexId,
    f: &DualHit,
    abc: [crate::geom::DVec3; 3],
    weighted: bool,
    bound: f64,
) -> Option<f64> {
    let id = r.duals.record_id(q, f.vertices);
    if let Some(answer) = id.and_then(|id| r.duals.deviation(id, bound)) {
        return answer;
    }
    // With balls, the triangles holding the corners are hints too (the same answer, with an
    // upper bound that can be larger: only the distance tests' cached bounds move, so outputs
    // with features off stay as they were without them).
    let hints = match r.dt.is_regular() {
        true => {
            let [a, b, c] = f.vertices.map(|v| r.sample_triangle[v as usize]);
            [f.triangle, a, b, c]
        }
        false => super::deviation::hint(f.triangle),
    };
    let answer = match weighted {
        true => deviation_power_within(r.oracle, abc, f.point, hints, bound),
        false => deviation_within(r.oracle, abc, f.point, hints, bound),
    };
    if let Some(id) = id {
        r.duals.keep_deviation(id, bound, answer);
    }
    answer
}

/// The finite neighbours of `q` in the regular triangulation: `q`'s power cell is the set of
/// points with no more power to `q` than to any of them.
fn power_neighbours(dt: &crate::delaunay::Delaunay, q: VertexId) -> Vec<VertexId> {
    let mut tets = Vec::new();
    dt.incident_tets(q, &mut tets);
    let mut out: Vec<VertexId> = tets
        .iter()
        .flat_map(|&t| dt.tet_vertices(t))
        .filter(|&v| v != q && v != crate::delaunay::INFINITE)
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// Whether `x` lies in the closed power cell of `q` (neighbours `neighbours`), by exact power
/// comparisons.
fn in_power_cell(r: &Refiner, q: VertexId, neighbours: &[VertexId], x: crate::geom::DVec3) -> bool {
    use crate::geom::predicates::Sign;
    let wq = r.dt.weighted_point(q);
    neighbours.iter().all(|&w| {
        crate::geom::power::power_compare(wq, r.dt.weighted_point(w), x) != Sign::Positive
    })
}

/// The radius of the largest protecting ball among the corners of `f`.
fn largest_ball(r: &Refiner, f: &DualHit) -> f64 {
    f.vertices
        .iter()
        .map(|&v| r.dt.weight(v))
        .fold(0.0, f64::max)
        .sqrt()
}
