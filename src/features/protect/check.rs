//! The brute-force checker of the protection conditions (module docs of `protect`, 1–7, and
//! the chains' structure): every pair of balls, every ball against every feature segment and
//! every triangle. O(balls² + balls·(segments + triangles)); for tests.

use super::geometry::{ball_segment_interval, Geometry};
use super::march::covers;
use super::{Home, Place, Protection};
use crate::features::Features;
use crate::geom::construct::point_triangle_distance;
use crate::geom::DVec3;
use crate::input::topology::DisjointSets;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// Which condition a protection breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViolationKind {
    /// The chains do not list the balls along the polylines (a corner without exactly one
    /// ball, a ball off its home, out of order, a chain not ending at its corners).
    Structure,
    /// Condition 1: consecutive balls that do not overlap, or leave part of the polyline
    /// between their centres uncovered.
    Uncovered,
    /// Condition 2: a ball contains another's centre.
    ContainsCentre,
    /// Condition 3: non-consecutive balls that intersect.
    Overlap,
    /// Condition 4: `B(c, r/φ)` meets the feature graph in more than one arc (or star), in a
    /// corner, or in a whole loop.
    NotOneArc,
    /// Condition 5: `B(c, r/φ)` meets a patch the ball is not incident to.
    ReachesPatch,
    /// Condition 6: a radius above `maxRadius` or the sizing function.
    TooLarge,
    /// Condition 7: consecutive non-anchor radii change faster than `L`.
    NotLipschitz,
}

/// A broken condition: which, the balls involved, and what.
#[derive(Clone, Debug, PartialEq)]
pub struct ProtectionViolation {
    /// Which condition.
    pub kind: ViolationKind,
    /// The balls involved (indices into `Protection::balls`).
    pub balls: Vec<usize>,
    /// What and where.
    pub message: String,
}

impl fmt::Display for ProtectionViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:?} (balls {:?}): {}",
            self.kind, self.balls, self.message
        )
    }
}

/// Checks every condition of the module docs on `protection` of `features` (detected on
/// `triangles` over `positions`), with the sizing function it was built with.
pub fn check_protection(
    protection: &Protection,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    features: &Features,
    sizing: Option<&dyn Fn(Place) -> f64>,
) -> Result<(), ProtectionViolation> {
    let geo = Geometry::new(positions, triangles, features, protection.params.kink_angle);
    let balls = &protection.balls;
    let params = &protection.params;
    let fail = |kind, balls: Vec<usize>, message: String| {
        Err(ProtectionViolation {
            kind,
            balls,
            message,
        })
    };
    // Structure.
    let mut corner_ball = BTreeMap::new();
    for (i, b) in balls.iter().enumerate() {
        if b.centre != geo.centre(&b.home) || !(b.radius > 0.0 && b.radius.is_finite()) {
            return fail(
                ViolationKind::Structure,
                vec![i],
                "centre off its home or radius not positive".into(),
            );
        }
        if let Home::Corner { vertex } = b.home {
            if features.corners.binary_search(&vertex).is_err()
                || corner_ball.insert(vertex, i).is_some()
            {
                return fail(
                    ViolationKind::Structure,
                    vec![i],
                    format!("vertex {vertex} is not a corner or has two balls"),
                );
            }
        }
    }
    if corner_ball.len() != features.corners.len()
        || protection.chains.len() != features.polylines.len()
    {
        return fail(
            ViolationKind::Structure,
            vec![],
            "a corner without a ball, or a chain count other than the polylines'".into(),
        );
    }
    let mut listed = vec![0usize; balls.len()];
    for &i in protection.chains.iter().flatten() {
        if i >= balls.len() {
            return fail(ViolationKind::Structure, vec![i], "no such ball".into());
        }
        listed[i] += 1;
    }
    if let Some(i) = listed
        .iter()
        .enumerate()
        .position(|(i, &c)| c == 0 || (c > 1 && !matches!(balls[i].home, Home::Corner { .. })))
    {
        return fail(
            ViolationKind::Structure,
            vec![i],
            "a ball in no chain, or off a corner in several".into(),
        );
    }
    let mut consecutive = BTreeSet::new();
    for (p, chain) in protection.chains.iter().enumerate() {
        let line = &features.polylines[p];
        let n = geo.seg_count(p) as f64;
        let v = &line.vertices;
        let position = |i: usize| match balls[i].home {
            Home::Polyline {
                polyline,
                segment,
                u,
            } if polyline == p => Some(segment as f64 + u),
            _ => None,
        };
        let mut arc = Vec::with_capacity(chain.len());
        for (k, &i) in chain.iter().enumerate() {
            let end = !line.closed && (k == 0 || k + 1 == chain.len());
            let pos = match end {
                true => {
                    let vertex = if k == 0 { v[0] } else { v[v.len() - 1] };
                    (corner_ball.get(&vertex) == Some(&i)).then_some(if k == 0 { 0.0 } else { n })
                }
                false => position(i),
            };
            match pos {
                Some(pos) => arc.push(pos),
                None => {
                    return fail(
                        ViolationKind::Structure,
                        vec![i],
                        format!("ball {k} of chain {p} is not where the chain says"),
                    )
                }
            }
        }
        let least = match line.closed {
            true => 3,
            false => 2,
        };
        if chain.len() < least {
            return fail(
                ViolationKind::Structure,
                chain.clone(),
                format!("chain {p} has fewer than {least} balls"),
            );
        }
        // Positions increase along the chain (cyclically from the first on a loop).
        let start = arc[0];
        let unwrapped: Vec<f64> = arc
            .iter()
            .map(|&s| match line.closed && s < start {
                true => s + n,
                false => s,
            })
            .collect();
        if unwrapped.windows(2).any(|w| w[0] >= w[1]) {
            return fail(
                ViolationKind::Structure,
                chain.clone(),
                format!("chain {p} is not in order along its polyline"),
            );
        }
        let pairs = chain.len() - 1 + line.closed as usize;
        for k in 0..pairs {
            let (i, j) = (chain[k], chain[(k + 1) % chain.len()]);
            let (s0, mut s1) = (unwrapped[k], unwrapped[(k + 1) % chain.len()]);
            if k + 1 == chain.len() {
                s1 += n;
            }
            consecutive.insert((i.min(j), i.max(j)));
            let (bi, bj) = (&balls[i], &balls[j]);
            let d = (bi.centre - bj.centre).length();
            if d >= bi.radius + bj.radius || !arc_covered(&geo, p, s0, s1, bi, bj) {
                return fail(
                    ViolationKind::Uncovered,
                    vec![i, j],
                    format!("consecutive balls on polyline {p} leave a gap"),
                );
            }
            if !bi.anchor && !bj.anchor && (bi.radius - bj.radius).abs() > params.lipschitz * d {
                return fail(
                    ViolationKind::NotLipschitz,
                    vec![i, j],
                    format!(
                        "radii {} and {} at distance {d} (L = {})",
                        bi.radius, bj.radius, params.lipschitz
                    ),
                );
            }
        }
    }
    // Conditions 2 and 3, every pair.
    for i in 0..balls.len() {
        for j in i + 1..balls.len() {
            let (bi, bj) = (&balls[i], &balls[j]);
            let d = (bi.centre - bj.centre).length();
            if d <= bi.radius.max(bj.radius) {
                return fail(
                    ViolationKind::ContainsCentre,
                    vec![i, j],
                    format!("distance {d}, radii {} and {}", bi.radius, bj.radius),
                );
            }
            if d <= bi.radius + bj.radius && !consecutive.contains(&(i, j)) {
                return fail(
                    ViolationKind::Overlap,
                    vec![i, j],
                    format!("distance {d}, radii {} and {}", bi.radius, bj.radius),
                );
            }
        }
    }
    // Conditions 4–6, every ball.
    for (i, b) in balls.iter().enumerate() {
        let reach = b.radius / params.separation;
        if let Err(why) = one_arc(&geo, b.centre, reach, &b.home) {
            return fail(ViolationKind::NotOneArc, vec![i], why);
        }
        let incident = geo.incident_patches(&b.home);
        for (t, tri) in triangles.iter().enumerate() {
            if incident.contains(&geo.patch[t]) {
                continue;
            }
            let [p, q, r] = tri.map(|v| positions[v as usize]);
            if point_triangle_distance(b.centre, p, q, r) < reach {
                return fail(
                    ViolationKind::ReachesPatch,
                    vec![i],
                    format!("B(c, r/φ) meets triangle {t} of patch {}", geo.patch[t]),
                );
            }
        }
        let size = sizing.map_or(f64::INFINITY, |s| s(geo.place(&b.home)));
        if b.radius > params.max_radius || b.radius > size {
            return fail(
                ViolationKind::TooLarge,
                vec![i],
                format!(
                    "radius {} above maxRadius {} or the sizing {size}",
                    b.radius, params.max_radius
                ),
            );
        }
    }
    Ok(())
}

/// Whether the polyline `p` from position `s0` to `s1` (`s = segment + u`, `s1 ≤ s0 + n`)
/// lies in the union of the two balls.
fn arc_covered(
    geo: &Geometry,
    p: usize,
    s0: f64,
    s1: f64,
    a: &super::Ball,
    b: &super::Ball,
) -> bool {
    let j0 = s0.floor() as usize;
    let j1 = (s1.ceil() as usize).max(j0 + 1);
    (j0..j1).all(|j| {
        let [x, y] = geo.segment(p, j % geo.seg_count(p));
        let (lo, hi) = ((s0 - j as f64).max(0.0), (s1 - j as f64).min(1.0));
        lo >= hi
            || covers(
                lo,
                hi,
                &[
                    ball_segment_interval(a.centre, a.radius, x, y),
                    ball_segment_interval(b.centre, b.radius, x, y),
                ],
            )
    })
}

/// Condition 4 for the open ball `B(c, ρ)`: its intersection with the feature segments is a
/// tree (an arc, or a star at a corner) connected to the centre, with no corner but the home.
fn one_arc(geo: &Geometry, c: DVec3, rho: f64, home: &Home) -> Result<(), String> {
    let features = geo.features;
    // The vertex the ball is centred on, when a corner or a kink (the arcs' ends).
    let home_corner = match *home {
        Home::Corner { vertex } => Some(vertex),
        Home::Polyline {
            polyline,
            segment,
            u,
        } => match (
            u == 0.0 && geo.is_kink(polyline, segment),
            u == 1.0 && geo.is_kink(polyline, segment + 1),
        ) {
            (true, _) => Some(geo.vertex(polyline, segment)),
            (_, true) => Some(geo.vertex(polyline, segment + 1)),
            _ => None,
        },
    };
    let is_end = |p: usize, k: usize, end: u32| {
        let at = match geo.vertex(p, k) == end {
            true => k,
            false => k + 1,
        };
        features.corners.binary_search(&end).is_ok() || geo.is_kink(p, at)
    };
    let mut node_of: BTreeMap<u32, u32> = BTreeMap::new();
    let mut nodes = 1u32; // node 0: the centre
    let mut links: Vec<(u32, u32)> = Vec::new();
    for (p, line) in features.polylines.iter().enumerate() {
        for k in 0..line.edge_count() {
            let [a, b] = geo.segment(p, k);
            if ball_segment_interval(c, rho, a, b).is_none() {
                continue;
            }
            let piece = nodes;
            nodes += 1;
            for end in [geo.vertex(p, k), geo.vertex(p, k + 1)] {
                if (geo.positions[end as usize] - c).length() >= rho {
                    continue;
                }
                if is_end(p, k, end) && Some(end) != home_corner {
                    return Err(format!("contains corner or kink {end}"));
                }
                let node = match Some(end) == home_corner {
                    true => 0,
                    false => *node_of.entry(end).or_insert_with(|| {
                        nodes += 1;
                        nodes - 1
                    }),
                };
                links.push((piece, node));
            }
            if let Home::Polyline {
                polyline, segment, ..
            } = *home
            {
                if polyline == p && segment == k && home_corner.is_none() {
                    links.push((piece, 0));
                }
            }
        }
    }
    let mut sets = DisjointSets::new(nodes as usize);
    for &(a, b) in &links {
        sets.union(a, b);
    }
    let root = sets.find(0);
    if (1..nodes).any(|n| sets.find(n) != root) {
        return Err("meets the feature graph away from its own arc".into());
    }
    if links.len() + 1 != nodes as usize {
        return Err("its arcs close a loop".into());
    }
    Ok(())
}
