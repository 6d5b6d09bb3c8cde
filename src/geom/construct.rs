//! Floating-point constructions: circumcenters, circumradii, normals.
//!
//! Circumcenters are computed relative to one vertex of the simplex (the translated formula
//! keeps the cancellation small, as in Shewchuk's *Lecture Notes on Geometric Robustness*,
//! section 3): for a tetrahedron with edge vectors `u = b - a`, `v = c - a`, `w = d - a`,
//!
//! ```text
//! center = a + (|u|² (v × w) + |v|² (w × u) + |w|² (u × v)) / (2 u · (v × w))
//! ```
//!
//! and for a triangle with `u = b - a`, `v = c - a`, `n = u × v`,
//!
//! ```text
//! center = a + (|u|² (v × n) + |v|² (n × u)) / (2 |n|²).
//! ```
//!
//! A (nearly) flat tetrahedron has a huge or infinite circumcenter; callers cut Voronoi edges at
//! the bounding box of the surface before using them.

use glam::DVec3;

/// Circumcenter of the tetrahedron `abcd`; non-finite when it is flat.
#[inline]
pub fn tet_circumcenter(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> DVec3 {
    let (u, v, w) = (b - a, c - a, d - a);
    let den = 2.0 * u.dot(v.cross(w));
    a + (u.length_squared() * v.cross(w)
        + v.length_squared() * w.cross(u)
        + w.length_squared() * u.cross(v))
        / den
}

/// Circumcenter of the triangle `abc` (in its plane); non-finite when it is degenerate.
#[inline]
pub fn tri_circumcenter(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    a + (u.length_squared() * v.cross(n) + v.length_squared() * n.cross(u))
        / (2.0 * n.length_squared())
}

/// The weighted circumcentre (orthocentre) of the triangle `abc` with weights `w`: the point
/// of its plane with equal power `|x − p|² − w_p` to the three corners, where the power-diagram
/// edge dual to the triangle crosses its plane. [`tri_circumcenter`]'s formula with each
/// `|u|²` lowered by the weight difference, so with equal weights it is the circumcentre bit
/// for bit.
#[inline]
pub fn tri_orthocenter(a: DVec3, b: DVec3, c: DVec3, w: [f64; 3]) -> DVec3 {
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    let ru = u.length_squared() - (w[1] - w[0]);
    let rv = v.length_squared() - (w[2] - w[0]);
    a + (ru * v.cross(n) + rv * n.cross(u)) / (2.0 * n.length_squared())
}

/// Circumradius of the triangle `abc`: `|ab| |bc| |ca| / (4 area)`.
#[inline]
pub fn tri_circumradius(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let area2 = (b - a).cross(c - a).length();
    (b - a).length() * (c - b).length() * (a - c).length() / (2.0 * area2)
}

/// Unnormalised normal `(b - a) × (c - a)` of the triangle `abc` (twice its area in length).
#[inline]
pub fn tri_normal(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    (b - a).cross(c - a)
}

/// The three interior angles of triangle `abc` in radians (at `a`, `b`, `c`).
pub fn tri_angles(a: DVec3, b: DVec3, c: DVec3) -> [f64; 3] {
    let ang = |p: DVec3, q: DVec3, r: DVec3| {
        let (x, y) = (q - p, r - p);
        x.cross(y).length().atan2(x.dot(y))
    };
    [ang(a, b, c), ang(b, c, a), ang(c, a, b)]
}

/// Distance from `p` to the closed triangle `abc` (the Voronoi-region case analysis of Ericson,
/// *Real-Time Collision Detection*, section 5.1.5).
pub fn point_triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return (p - a).length();
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return (p - b).length();
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (p - (a + v * ab)).length();
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return (p - c).length();
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (p - (a + w * ac)).length();
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + w * (c - b))).length();
    }
    let denom = 1.0 / (va + vb + vc);
    let (v, w) = (vb * denom, vc * denom);
    (p - (a + ab * v + ac * w)).length()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circumcenters_are_equidistant() {
        let (a, b, c, d) = (
            DVec3::new(0.1, 0.2, 0.3),
            DVec3::new(1.3, 0.1, -0.2),
            DVec3::new(0.4, 1.7, 0.2),
            DVec3::new(0.2, 0.5, 1.9),
        );
        let o = tet_circumcenter(a, b, c, d);
        let r = (o - a).length();
        for p in [b, c, d] {
            assert!(((o - p).length() - r).abs() < 1e-12);
        }
        let o = tri_circumcenter(a, b, c);
        let r = (o - a).length();
        assert!(((o - b).length() - r).abs() < 1e-12 && ((o - c).length() - r).abs() < 1e-12);
        assert!((tri_circumradius(a, b, c) - r).abs() < 1e-12);
        assert!(o.sub(a).dot(tri_normal(a, b, c)).abs() < 1e-12);
        let s: f64 = tri_angles(a, b, c).iter().sum();
        assert!((s - std::f64::consts::PI).abs() < 1e-12);
    }

    use std::ops::Sub;
}
