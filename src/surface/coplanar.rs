//! Segments lying in the plane of a triangle of G: the overlap interval with the triangle,
//! clipped in 2D after dropping the dominant normal axis (an exact projection) with exact
//! `orient2d` signs, and the merge of such intervals into single `Touch` hits (`intersect`
//! module docs: a segment running inside G's plane is one tangential contact).

use super::intersect::Contact;
use super::oracle::{Feature, Hit, HitKind};
use crate::geom::predicates::{orient2d, Sign};
use crate::geom::DVec3;

/// Parameter tolerance within which a point hit belongs to a coplanar overlap interval.
const OVERLAP_SLACK: f64 = 1e-9;

/// The parameter interval of `[a, b]` inside the triangle `p` whose plane contains it, or
/// `Contact::None`. Dropping the dominant normal axis projects exactly; signs are exact.
pub(crate) fn coplanar_overlap(a: DVec3, b: DVec3, p: &[DVec3; 3]) -> Contact {
    let n = (p[1] - p[0]).cross(p[2] - p[0]).abs();
    let (i, j) = if n.x >= n.y && n.x >= n.z {
        (1, 2)
    } else if n.y >= n.z {
        (2, 0)
    } else {
        (0, 1)
    };
    let flat = |v: DVec3| [v[i], v[j]];
    let mut q = [flat(p[0]), flat(p[1]), flat(p[2])];
    match orient2d(q[0], q[1], q[2]) {
        Sign::Zero => return Contact::None,
        Sign::Negative => q.swap(1, 2),
        Sign::Positive => {}
    }
    let (fa, fb) = (flat(a), flat(b));
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for k in 0..3 {
        let (u, v) = (q[k], q[(k + 1) % 3]);
        let (sa, sb) = (orient2d(u, v, fa), orient2d(u, v, fb));
        let a_out = sa == Sign::Negative;
        let b_out = sb == Sign::Negative;
        if a_out && b_out {
            return Contact::None;
        }
        if a_out == b_out {
            continue;
        }
        let cross = |w: [f64; 2]| (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]);
        let (va, vb) = (cross(fa), cross(fb));
        let t = (va / (va - vb)).clamp(0.0, 1.0);
        if a_out {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
    }
    if t0 <= t1 {
        Contact::Coplanar(t0, t1)
    } else {
        Contact::None
    }
}

/// Merges overlapping coplanar intervals, drops the point hits inside them, and adds one
/// `Touch` hit per merged interval at its midpoint.
pub(crate) fn absorb_overlaps(
    a: DVec3,
    b: DVec3,
    overlaps: &mut [(f64, f64, u32)],
    out: &mut Vec<Hit>,
) {
    overlaps.sort_unstable_by(|p, q| p.0.total_cmp(&q.0).then(p.2.cmp(&q.2)));
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for &(t0, t1, _) in overlaps.iter() {
        match merged.last_mut() {
            Some(last) if t0 <= last.1 + OVERLAP_SLACK => last.1 = last.1.max(t1),
            _ => merged.push((t0, t1)),
        }
    }
    out.retain(|h| {
        !merged
            .iter()
            .any(|&(t0, t1)| h.t >= t0 - OVERLAP_SLACK && h.t <= t1 + OVERLAP_SLACK)
    });
    for (t0, t1) in merged {
        let t = 0.5 * (t0 + t1);
        // The triangle whose own interval contains the midpoint (closest one otherwise).
        let tri = overlaps
            .iter()
            .min_by(|p, q| gap(t, p).total_cmp(&gap(t, q)).then(p.2.cmp(&q.2)))
            .map_or(0, |o| o.2);
        out.push(Hit {
            t,
            point: a + t * (b - a),
            triangle: tri,
            feature: Feature::Face(tri),
            kind: HitKind::Touch,
        });
    }
}

/// Distance from `t` to the interval of an overlap.
fn gap(t: f64, o: &(f64, f64, u32)) -> f64 {
    (o.0 - t).max(t - o.1).max(0.0)
}
