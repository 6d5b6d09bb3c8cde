//! Protecting balls on the feature graph of G (issue 14, item 2, first half: the balls; the
//! weighted Delaunay refinement that uses them is `refine::protection`).
//!
//! A piecewise smooth surface is meshed by Delaunay refinement only if its feature curves are
//! *protected* first: balls centred on the curves, inserted as weighted points (centre, radius²),
//! whose power cells keep the refinement's ordinary samples away from the curves
//! (Cheng–Dey–Ramos, *Delaunay refinement for piecewise smooth complexes*, SODA 2007, section 3;
//! Dey–Levine, *DelPSC: a Delaunay mesher for piecewise smooth complexes*, 2009, section 3.1,
//! conditions P1–P3; CGAL Mesh_3's `Protect_edges_sizing_field`). [`protect`] builds them on
//! the polylines of [`crate::features`] and [`check_protection`] verifies, by brute force,
//! every condition below.
//!
//! # The conditions
//! Let `F` be the union of the feature edges, `φ` the *separation* (default 0.45, in
//! `(0, 1/2)`), and for a ball `b = B(c, r)` let its *home* be the corner `c` is, or the
//! polyline `c` lies on. Balls are ordered along every polyline in *chains* (a closed polyline
//! cyclically), the corner balls at the ends.
//! 1. **Cover** (DelPSC P1, CGAL's covering condition): consecutive balls of a chain overlap,
//!    `|c_i − c_j| < r_i + r_j`, and the polyline between their centres lies in
//!    `b_i ∪ b_j`; so the union of the balls covers `F`.
//! 2. **No centre in another ball** (DelPSC P2): `|c_i − c_j| > max(r_i, r_j)` for every
//!    pair.
//! 3. **Non-consecutive balls are disjoint** (DelPSC P3, also across polylines):
//!    `|c_i − c_j| > r_i + r_j` unless `i, j` are consecutive in some chain (balls meeting at a
//!    corner ball are consecutive to it, not to each other).
//! 4. **One arc, with room** (Cheng–Dey–Ramos' ball property on the curves): the enlarged open
//!    ball `B(c, r/φ)` meets `F` in one arc of its home polyline through `c` containing no
//!    corner and no kink (below) (a *star* of one arc per polyline end for a ball at a corner
//!    or kink: a tree, no other corner or kink), never in a whole loop.
//! 5. **Away from other patches**: `B(c, r/φ)` meets no triangle of a patch of G (a
//!    component of G cut along `F`) other than those next to the home polyline, or around
//!    the home corner (or the vertex the centre is on).
//! 6. **Size**: `r ≤ maxRadius` and `r ≤ σ(c)` for a sizing function `σ` given by the caller
//!    (e.g. `λ·H` of `refine::sizing`, read on the edge of G `c` lies on; see [`Place`]).
//! 7. **Smooth radii**: consecutive balls that are not anchors (below) satisfy
//!    `|r_i − r_j| ≤ L·|c_i − c_j|` with `L` = [`ProtectParams::lipschitz`] (default 1/2).
//!    The construction aims at it (growth ≤ 1/4, shrinking as the bound does, the join ball
//!    at the mean radius) but does not guarantee it: where the bound drops faster than `L`,
//!    or the fronts meet with unequal balls, the checker reports it (the decimated bunny at
//!    `featureAngle` 20° has one such pair among 2 345 balls; every test output holds it).
//!    (Next to a corner of angle `θ` no bound below `1 − 2φ sin θ` is possible: the corner
//!    ball reaches along every incident polyline while its neighbours must stay `φ`-clear of
//!    the others; so pairs with an anchor are bound by 2 only.)
//!
//! Conditions 2–4 hold with the radius enlarged by `1/φ`, which is what "small against the
//! local feature size" means here: `r ≤ φ·D(c)` with `D(c)` the distance from `c` to the
//! parts of `F` outside the local arcs of `c` (and to the corners that end them) and to the
//! non-incident patches.
//!
//! # Construction
//! * `D(c)` is computed by walking from `c` along its polyline, in both directions (along
//!   every incident polyline from a corner), while the distance to `c` grows: on a segment the
//!   distance is convex, so it stops at the first vertex where it starts to decrease, at the
//!   polyline's end or a kink (whose distance bounds `D`), or beyond the cap. The rest of `F` and the non-incident triangles are
//!   searched in a bounding-volume hierarchy (`index`) for the nearest, cut off at the cap.
//!   The bound at `c` is `min(maxRadius, σ(c), φ·D(c))`.
//! * **Anchors**: every corner; every *kink*, a polyline vertex where the polyline turns by
//!   more than [`ProtectParams::kink_angle`] (default 60°; DelPSC assumes smooth curves, a
//!   sharp turn of a polyline is a corner for the balls) or where triangles of a patch not
//!   next to the polyline meet (a non-manifold vertex pinching another sheet onto it); kinks
//!   end local arcs as corners do, so the balls on either side of one are disjoint by the
//!   argument below; and, so that every piece between anchors has
//!   two different ends, on a loop with fewer than two anchors its smallest vertex (its first,
//!   see `chain`) and the vertex nearest half its length from the first anchor; on a polyline
//!   from a corner back to itself with no turn, the vertex nearest its middle. An anchor ball
//!   has the bound at its centre and at most `φ` times the distance to the nearest other
//!   anchor, so anchor balls are disjoint.
//! * **Pieces** (the polyline between consecutive anchors) are filled by two fronts marching
//!   from the ends, the one with the smaller last ball first: the next ball has radius
//!   `r = min(bound, r₀ + growth·d)` and its centre at distance `d = r₀ + r/2` along the
//!   polyline from the last centre (so consecutive balls overlap by `r/2`, radii grow by at
//!   most [`ProtectParams::growth`] per unit distance, default 1/4, and shrink as the bound
//!   does); a ball that breaks a local condition is shrunk (×3/4) and placed again. The
//!   fronts close when their last balls can be consecutive, or with a join ball where the
//!   gaps to both are equal (radius the mean of theirs, below `g/2 + 0.9·min`), when the gap
//!   `g` is at most half the smaller radius.
//! * Interior balls of different polylines (or on either side of a kink) are disjoint
//!   because both radii are at most `φ` times the distance between the centres (each centre
//!   lies outside the other's local arc, `φ < 1/2`); [`check_protection`] verifies it all
//!   anyway, in floating point (the construction keeps margins, and a tangency is measure
//!   zero).
//! * A piece whose bound falls to zero (a feature or sheet touching it without a shared
//!   vertex) cannot be covered: `ProtectionFailed` names the polyline. Radii below `10⁻⁹` of
//!   the feature graph's diagonal count as zero. `max_balls` bounds the work
//!   (`ProtectionTooDense`): a slab of thickness `t` needs balls of radius `≤ φt` along its
//!   edges.
//!
//! * **Shrinking** ([`protect_shrunk`], DelPSC's refinement of a ball whose neighbourhood the
//!   mesher cannot make right; `refine::protection` decides which): per polyline a level `k`
//!   divides the bound of its balls by `2^k` (a corner ball's by the largest level of its
//!   polylines), and its pieces are marched again from their (shrunk) anchors, so every
//!   condition above still holds: the balls of a shrunk piece overlap and cover it and stay
//!   clear of everything else, as the checker verifies; level 0 everywhere is [`protect`].
//!
//! Cost: per ball, a few dozen evaluations of the bound (a short walk and two nearest
//! queries in the hierarchies), so about `O(balls · log n)`: `remesh info` (dev profile,
//! everything included) on fandisk (700 feature edges, 12 946 triangles, 251 balls) takes
//! 0.09 s, on the open Stanford bunny (5 boundary loops, 58 polylines, 69 451 triangles,
//! 603 balls) 0.24 s, wall clock on a shared machine.
//!
//! The result is deterministic: it depends on the vertex ids and positions only.

mod check;
mod geometry;
pub(crate) mod index;
mod march;

pub use check::{check_protection, ProtectionViolation, ViolationKind};

use super::error::{FeatureError, FeatureErrorKind};
use super::Features;
use crate::geom::DVec3;
use geometry::Geometry;
use march::{Front, March, Piece};

/// Parameters of [`protect`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProtectParams {
    /// Largest radius of a ball (infinite: only the local feature size bounds it).
    pub max_radius: f64,
    /// `φ` in `(0, 1/2)`: a ball of radius `r` is clear of everything non-incident within
    /// `r/φ` (condition 4–5).
    pub separation: f64,
    /// How fast radii may grow along a polyline, per unit distance, in `(0, 1/2]`.
    pub growth: f64,
    /// A polyline vertex turning by more than this many degrees is an anchor, in `(0, 90]`.
    pub kink_angle: f64,
    /// The bound `L` of condition 7 that [`check_protection`] verifies.
    pub lipschitz: f64,
    /// Most balls to place: beyond, `ProtectionTooDense` (a surface thinner than its
    /// features are long needs balls as small as it is thin).
    pub max_balls: usize,
}

impl Default for ProtectParams {
    fn default() -> Self {
        ProtectParams {
            max_radius: f64::INFINITY,
            separation: 0.45,
            growth: 0.25,
            kink_angle: 60.0,
            lipschitz: 0.5,
            max_balls: usize::MAX,
        }
    }
}

impl ProtectParams {
    /// `InvalidProtectParams` unless every parameter is in its range.
    pub fn validate(&self) -> Result<(), FeatureError> {
        let bad = |what: &str, value: f64| {
            Err(FeatureError {
                kind: FeatureErrorKind::InvalidProtectParams,
                edge: None,
                line: None,
                message: format!("protection: {what}, got {value}"),
            })
        };
        if self.max_radius.is_nan() || self.max_radius <= 0.0 {
            return bad("maxRadius must be positive", self.max_radius);
        }
        if !(self.separation > 0.0 && self.separation < 0.5) {
            return bad("separation must be in (0, 1/2)", self.separation);
        }
        if !(self.growth > 0.0 && self.growth <= 0.5) {
            return bad("growth must be in (0, 1/2]", self.growth);
        }
        if !(self.kink_angle > 0.0 && self.kink_angle <= 90.0) {
            return bad("kinkAngle must be in (0, 90] degrees", self.kink_angle);
        }
        if !(self.lipschitz > 0.0 && self.lipschitz.is_finite()) {
            return bad("lipschitz must be positive", self.lipschitz);
        }
        Ok(())
    }
}

/// Where a ball's centre lies, for a sizing function: `point = (1 − t)·edge[0] + t·edge[1]`
/// on an edge of G (`edge = [v, v]`, `t = 0` at a corner `v`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    /// The centre.
    pub point: DVec3,
    /// The edge of G (vertex ids) it lies on.
    pub edge: [u32; 2],
    /// Its parameter on that edge.
    pub t: f64,
}

/// What a ball is centred on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Home {
    /// A corner (a vertex where a number of feature edges other than two meet).
    Corner {
        /// The vertex id.
        vertex: u32,
    },
    /// A point of a polyline: its segment `segment` (from `vertices[segment]` to the next) at
    /// parameter `u`.
    Polyline {
        /// Index into `Features::polylines`.
        polyline: usize,
        /// Segment index along it.
        segment: usize,
        /// Parameter in `[0, 1]`.
        u: f64,
    },
}

/// A protecting ball.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    /// Centre, on the feature graph.
    pub centre: DVec3,
    /// Radius (the weighted point's weight is its square).
    pub radius: f64,
    /// What it is centred on.
    pub home: Home,
    /// Placed first (a corner, a sharp turn, a loop's start), not by a march.
    pub anchor: bool,
}

/// The balls protecting a feature graph.
#[derive(Clone, Debug, PartialEq)]
pub struct Protection {
    /// Every ball.
    pub balls: Vec<Ball>,
    /// For each polyline, its balls in order along it (an open one from its first corner's
    /// ball to its last's; a closed one cyclically, the last consecutive to the first).
    pub chains: Vec<Vec<usize>>,
    /// The parameters used.
    pub params: ProtectParams,
}

/// The patches of G (components of its triangles across edges that are not feature edges):
/// the label of each triangle, `0..count`, and for each polyline of `features` the sorted
/// patches next to its edges. The labelling protection uses (condition 5), for the
/// refinement's per-patch tests (`refine::protection`).
pub fn patches(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    features: &Features,
) -> (Vec<u32>, Vec<Vec<u32>>) {
    let geo = Geometry::new(
        positions,
        triangles,
        features,
        ProtectParams::default().kink_angle,
    );
    (geo.patch, geo.poly_patches)
}

/// Protecting balls on the polylines and corners of `features`, detected on `triangles` over
/// `positions`, bounded by `params` and the optional sizing `sizing` (see the module docs).
/// Errors: `InvalidProtectParams`; `ProtectionFailed` naming the polyline when no ball fits
/// (features or sheets touching without sharing a vertex); `ProtectionTooDense` beyond
/// `max_balls`.
pub fn protect(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    features: &Features,
    params: &ProtectParams,
    sizing: Option<&dyn Fn(Place) -> f64>,
) -> Result<Protection, FeatureError> {
    protect_shrunk(positions, triangles, features, params, sizing, &[]).map_err(|f| f.error)
}

/// Why [`protect_shrunk`] failed: the error, and the polyline it names when it is
/// `ProtectionFailed` on one (no ball fits on it).
#[derive(Clone, Debug, PartialEq)]
pub struct ProtectFailure {
    /// The error [`protect`] returns.
    pub error: FeatureError,
    /// The polyline (index into `Features::polylines`) where no ball fits, if one.
    pub polyline: Option<usize>,
}

/// The factor `2^−level` by which a shrink level divides the radius bound.
pub fn shrink_factor(level: u8) -> f64 {
    0.5f64.powi(level as i32)
}

/// [`protect`] with *shrink levels* (DelPSC's ball refinement, `refine::protection`): the
/// radius bound of every ball on polyline `p` is divided by `2^shrink[p]` (missing entries
/// are 0), a corner's by the largest level of the polylines ending there; the pieces are
/// marched again under the smaller bound, so the balls still satisfy every condition of the
/// module docs (consecutive ones overlap and cover, the others are disjoint).
pub fn protect_shrunk(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    features: &Features,
    params: &ProtectParams,
    sizing: Option<&dyn Fn(Place) -> f64>,
    shrink: &[u8],
) -> Result<Protection, ProtectFailure> {
    let plain = |error: FeatureError| ProtectFailure {
        error,
        polyline: None,
    };
    params.validate().map_err(plain)?;
    if let Some(t) = triangles
        .iter()
        .position(|t| t.iter().any(|&v| !positions[v as usize].is_finite()))
    {
        return Err(plain(FeatureError {
            kind: FeatureErrorKind::ProtectionFailed,
            edge: None,
            line: None,
            message: format!(
                "protection failed: triangle {} has a non-finite vertex",
                t + 1
            ),
        }));
    }
    let geo = Geometry::new(positions, triangles, features, params.kink_angle);
    let failed = |p: usize, why: String| ProtectFailure {
        error: FeatureError {
            kind: FeatureErrorKind::ProtectionFailed,
            edge: None,
            line: None,
            message: format!(
                "protection failed on feature polyline {} (from vertex {}): {why}",
                p + 1,
                features.polylines[p].vertices[0] as u64 + 1
            ),
        },
        polyline: Some(p),
    };
    let level = |p: usize| shrink.get(p).copied().unwrap_or(0);
    // The shrink factor of a ball at `home` (module docs of `protect_shrunk`).
    let factor = |home: &Home| match *home {
        Home::Polyline { polyline, .. } => shrink_factor(level(polyline)),
        Home::Corner { vertex } => {
            let c = corner_id(features, vertex);
            let top = geo.corner_ends.get(c).map_or(0, |ends| {
                ends.iter().map(|&(p, _)| level(p)).max().unwrap_or(0)
            });
            shrink_factor(top)
        }
    };
    // Radii below this count as none.
    let floor = geo.tiny;
    // Anchors: corners first, then the anchors along each polyline (vertex index, home).
    let mut homes: Vec<Home> = features
        .corners
        .iter()
        .map(|&vertex| Home::Corner { vertex })
        .collect();
    let mut along: Vec<Vec<(usize, usize)>> = Vec::new(); // (vertex index, anchor id)
    for (p, line) in features.polylines.iter().enumerate() {
        let mut list = Vec::new();
        let v = &line.vertices;
        let n = geo.seg_count(p);
        if !line.closed {
            list.push((0, corner_id(features, v[0])));
        }
        let inner = match line.closed {
            true => 0..v.len(),
            false => 1..v.len() - 1,
        };
        for i in inner {
            if geo.is_kink(p, i) {
                list.push((i, homes.len()));
                homes.push(Home::Polyline {
                    polyline: p,
                    segment: i % n,
                    u: 0.0,
                });
            }
        }
        let same_ends = !line.closed && v[0] == v[v.len() - 1];
        let distinct = match line.closed {
            true => list.len(),
            false => list.len() + 1 - same_ends as usize,
        };
        if distinct < 2 {
            let lengths: Vec<f64> = (0..n)
                .map(|k| {
                    let [a, b] = geo.segment(p, k);
                    (b - a).length()
                })
                .collect();
            let total: f64 = lengths.iter().sum();
            if line.closed && list.is_empty() {
                list.push((0, homes.len()));
                homes.push(Home::Polyline {
                    polyline: p,
                    segment: 0,
                    u: 0.0,
                });
            }
            let from = list[0].0;
            // The vertex nearest half the length from the first anchor.
            let (mut best, mut best_gap, mut run) = (usize::MAX, f64::INFINITY, 0.0);
            for j in 1..n {
                run += lengths[(from + j - 1) % n];
                let gap = (run - 0.5 * total).abs();
                if gap < best_gap {
                    (best, best_gap) = ((from + j) % n, gap);
                }
            }
            if best == usize::MAX {
                return Err(failed(p, "a loop needs at least two edges".into()));
            }
            // In order along the polyline (an insertion, not a sort: the package's size).
            let at = list.partition_point(|&(i, _)| i < best);
            list.insert(at, (best, homes.len()));
            homes.push(Home::Polyline {
                polyline: p,
                segment: best % n,
                u: 0.0,
            });
        }
        if !line.closed {
            list.push((v.len() - 1, corner_id(features, v[v.len() - 1])));
        }
        along.push(list);
    }
    // Anchor radii: the bound, and φ times the distance to the nearest other anchor.
    let centres: Vec<DVec3> = homes.iter().map(|h| geo.centre(h)).collect();
    let boxes: Vec<_> = centres
        .iter()
        .map(|&c| crate::geom::aabb::Aabb::from_points([c]))
        .collect();
    let anchor_index = index::Index::build(&boxes, &[]);
    if homes.len() > params.max_balls {
        return Err(plain(FeatureError {
            kind: FeatureErrorKind::ProtectionTooDense,
            edge: None,
            line: None,
            message: format!(
                "protection needs more than {} balls ({} anchors)",
                params.max_balls,
                homes.len()
            ),
        }));
    }
    let mut balls: Vec<Ball> = Vec::with_capacity(homes.len());
    for (i, home) in homes.iter().enumerate() {
        let x = centres[i];
        let bound = geo.radius_bound(home, params, sizing) * factor(home);
        let near = anchor_index.nearest(x, bound / params.separation, &[], &mut |j| {
            (j != i).then(|| (centres[j] - x).length())
        });
        let radius = bound.min(params.separation * near * (1.0 - 1e-9));
        if !(radius > floor && radius.is_finite()) {
            let p = match *home {
                Home::Polyline { polyline, .. } => polyline,
                Home::Corner { vertex } => features
                    .polylines
                    .iter()
                    .position(|l| l.vertices.contains(&vertex))
                    .unwrap_or(0),
            };
            return Err(failed(
                p,
                format!("no ball fits at the anchor at {x:?} (radius {radius})"),
            ));
        }
        balls.push(Ball {
            centre: x,
            radius,
            home: *home,
            anchor: true,
        });
    }
    // Pieces between consecutive anchors.
    let mut chains = Vec::with_capacity(features.polylines.len());
    for (p, line) in features.polylines.iter().enumerate() {
        let n = geo.seg_count(p);
        let list = &along[p];
        let mut chain = Vec::new();
        let pieces = match line.closed {
            true => list.len(),
            false => list.len() - 1,
        };
        for k in 0..pieces {
            let (ia, a) = list[k];
            let (ib, b) = list[(k + 1) % list.len()];
            let count = match ib > ia {
                true => ib - ia,
                false => ib + n - ia,
            };
            let march = March {
                geo: &geo,
                piece: Piece {
                    poly: p,
                    first: ia % n,
                    count,
                },
                params,
                sizing,
                scale: shrink_factor(level(p)),
                floor,
            };
            let front = |id: usize, s: f64| Front {
                s,
                x: balls[id].centre,
                r: balls[id].radius,
            };
            let budget = params.max_balls.saturating_sub(balls.len());
            let inner = march
                .fill(front(a, 0.0), front(b, count as f64), budget)
                .map_err(|why| match why {
                    None => plain(FeatureError {
                        kind: FeatureErrorKind::ProtectionTooDense,
                        edge: None,
                        line: None,
                        message: format!(
                            "protection needs more than {} balls (on feature polyline {})",
                            params.max_balls,
                            p + 1
                        ),
                    }),
                    Some(why) => failed(p, why),
                })?;
            chain.push(a);
            for f in inner {
                let home = march.home(f.s);
                chain.push(balls.len());
                balls.push(Ball {
                    centre: geo.centre(&home),
                    radius: f.r,
                    home,
                    anchor: false,
                });
            }
        }
        if !line.closed {
            chain.push(list[list.len() - 1].1);
        }
        chains.push(chain);
    }
    Ok(Protection {
        balls,
        chains,
        params: *params,
    })
}

/// The ball id of corner `v` (corners are the first anchors, in `features.corners` order).
fn corner_id(features: &Features, v: u32) -> usize {
    features.corners.binary_search(&v).unwrap_or(0)
}
