//! Exact orientation and in-sphere predicates, with fixed sign conventions.
//!
//! Both wrap Shewchuk's adaptive-precision predicates (*Adaptive Precision Floating-Point
//! Arithmetic and Fast Robust Geometric Predicates*, 1997) from the `robust` crate; the results
//! are exact for every finite `f64` input. This is the only module that calls `robust`, so the
//! sign conventions are stated once, here.
//!
//! [`orient3d_filtered`] and [`insphere_filtered`] give the same signs faster: an inlined
//! floating-point stage (Shewchuk's first-stage error bounds, with a factor 2 of margin; for
//! `insphere` a semi-static bound from the largest coordinate differences) answers when the
//! determinant is clearly away from zero and defers to the exact predicate otherwise.
//!
//! Ties (`Sign::Zero`) are returned as they are; the Delaunay code resolves them by symbolic
//! perturbation (see `delaunay::perturb`).

use super::power::{power_test_double_word, WeightedPoint};
use glam::DVec3;

/// The sign of an exact determinant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sign {
    /// Strictly negative.
    Negative,
    /// Exactly zero: a degenerate configuration.
    Zero,
    /// Strictly positive.
    Positive,
}

impl Sign {
    /// The sign of `x` (zero for `0.0` and `-0.0`).
    #[inline]
    pub fn of(x: f64) -> Sign {
        if x > 0.0 {
            Sign::Positive
        } else if x < 0.0 {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    /// The opposite sign.
    #[inline]
    pub fn flip(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }
}

#[inline]
fn c(p: DVec3) -> robust::Coord3D<f64> {
    robust::Coord3D {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

/// `Positive` iff `(a - d) · ((b - d) × (c - d)) > 0`, i.e. iff `d` lies on the side of the plane
/// `abc` opposite to `(b - a) × (c - a)`: seen from `d`, `a, b, c` turn clockwise. A tetrahedron
/// `abcd` with `Positive` orientation is called positively oriented throughout the crate.
#[inline]
pub fn orient3d(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
    Sign::of(robust::orient3d(
        self::c(a),
        self::c(b),
        self::c(c),
        self::c(d),
    ))
}

/// For a positively oriented tetrahedron `abcd` (see [`orient3d`]), `Positive` iff `e` lies
/// strictly inside its circumsphere, `Negative` iff strictly outside, `Zero` on it. For a
/// negatively oriented one the sign is reversed.
#[inline]
pub fn insphere(a: DVec3, b: DVec3, c: DVec3, d: DVec3, e: DVec3) -> Sign {
    Sign::of(robust::insphere(
        self::c(a),
        self::c(b),
        self::c(c),
        self::c(d),
        self::c(e),
    ))
}

/// `Positive` iff `a, b, c` turn counter-clockwise in the plane (exact 2D orientation); used for
/// coplanar fallbacks after projecting along an axis.
#[inline]
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Sign {
    Sign::of(robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    ))
}

/// Half an ulp of 1.0 (Shewchuk's `epsilon`).
const HALF_ULP: f64 = f64::EPSILON / 2.0;
/// Twice Shewchuk's first-stage error bound coefficient of `orient3d`, `(7 + 56ε)ε`: the margin
/// costs nothing measurable and guards the filter against an analysis slip.
const ORIENT3D_FILTER: f64 = 2.0 * (7.0 + 56.0 * HALF_ULP) * HALF_ULP;
/// Twice Shewchuk's first-stage error bound coefficient of `insphere`, `(16 + 224ε)ε`.
const INSPHERE_FILTER: f64 = 2.0 * (16.0 + 224.0 * HALF_ULP) * HALF_ULP;
/// Below this error bound the filters defer to the exact predicates (underflow would void the
/// bound).
const FILTER_FLOOR: f64 = 1e-200;

/// Same result as [`orient3d`], faster: an inlined floating-point filter (Shewchuk's first
/// stage, determinant against permanent times error bound) answers the clear cases, the exact
/// adaptive predicate the rest.
#[inline(always)]
pub fn orient3d_filtered(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
    let (ad, bd, cd) = (a - d, b - d, c - d);
    let (bc, cb) = (bd.x * cd.y, cd.x * bd.y);
    let (ca, ac) = (cd.x * ad.y, ad.x * cd.y);
    let (ab, ba) = (ad.x * bd.y, bd.x * ad.y);
    let det = ad.z * (bc - cb) + bd.z * (ca - ac) + cd.z * (ab - ba);
    let permanent = (bc.abs() + cb.abs()) * ad.z.abs()
        + (ca.abs() + ac.abs()) * bd.z.abs()
        + (ab.abs() + ba.abs()) * cd.z.abs();
    let bound = ORIENT3D_FILTER * permanent;
    if det.abs() > bound && bound > FILTER_FLOOR {
        return Sign::of(det);
    }
    orient3d_exact(a, b, c, d)
}

/// The exact fallback, kept out of line so that the filter inlines into its callers.
#[cold]
#[inline(never)]
fn orient3d_exact(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Sign {
    orient3d(a, b, c, d)
}

/// Same result as [`insphere`], faster: an inlined floating-point filter (Shewchuk's first
/// stage) answers the clear cases, the exact adaptive predicate the rest.
#[inline(always)]
pub fn insphere_filtered(a: DVec3, b: DVec3, c: DVec3, d: DVec3, e: DVec3) -> Sign {
    let (ae, be, ce, de) = (a - e, b - e, c - e, d - e);
    let (aexbey, bexaey) = (ae.x * be.y, be.x * ae.y);
    let (bexcey, cexbey) = (be.x * ce.y, ce.x * be.y);
    let (cexdey, dexcey) = (ce.x * de.y, de.x * ce.y);
    let (dexaey, aexdey) = (de.x * ae.y, ae.x * de.y);
    let (aexcey, cexaey) = (ae.x * ce.y, ce.x * ae.y);
    let (bexdey, dexbey) = (be.x * de.y, de.x * be.y);
    let (ab, bc, cd, da) = (
        aexbey - bexaey,
        bexcey - cexbey,
        cexdey - dexcey,
        dexaey - aexdey,
    );
    let (ac, bd) = (aexcey - cexaey, bexdey - dexbey);
    let abc = ae.z * bc - be.z * ac + ce.z * ab;
    let bcd = be.z * cd - ce.z * bd + de.z * bc;
    let cda = ce.z * da + de.z * ac + ae.z * cd;
    let dab = de.z * ab + ae.z * bd + be.z * da;
    let (alift, blift) = (ae.length_squared(), be.length_squared());
    let (clift, dlift) = (ce.length_squared(), de.length_squared());
    let det = (dlift * abc - clift * dab) + (blift * cda - alift * bcd);
    // Semi-static bound: Shewchuk's permanent is at most 24 mx my mz (mx² + my² + mz²) with
    // m the largest absolute difference per axis (each 2x2 minor's permanent is at most
    // 2 mx my, each of the four 3x3 ones 6 mx my mz, each lift mx² + my² + mz²); the factor
    // 1.0001 covers the rounding of this product. Cheaper than the permanent itself.
    let max_abs =
        |a: f64, b: f64, c: f64, d: f64| larger(larger(a.abs(), b.abs()), larger(c.abs(), d.abs()));
    let mx = max_abs(ae.x, be.x, ce.x, de.x);
    let my = max_abs(ae.y, be.y, ce.y, de.y);
    let mz = max_abs(ae.z, be.z, ce.z, de.z);
    let permanent = 24.0001 * (mx * my * mz) * (mx * mx + my * my + mz * mz);
    let bound = INSPHERE_FILTER * permanent;
    if det.abs() > bound && bound > FILTER_FLOOR {
        return Sign::of(det);
    }
    insphere_exact(a, b, c, d, e)
}

/// The larger of two numbers that are not NaN (one `maxsd`, unlike `f64::max`).
#[inline]
fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// The exact fallback, kept out of line so that the filter inlines into its callers: the
/// power test's double-word stage with every weight zero (`geom::power`: the same determinant,
/// about 106 bits, with a rigorous error bound), then the exact adaptive predicate. Nearly
/// cospherical samples of a flat region of G come here; the second stage decides most of them
/// at a tenth of the adaptive predicate's cost.
#[cold]
#[inline(never)]
fn insphere_exact(a: DVec3, b: DVec3, c: DVec3, d: DVec3, e: DVec3) -> Sign {
    let w = [a, b, c, d, e].map(WeightedPoint::unweighted);
    power_test_double_word(w[0], w[1], w[2], w[3], w[4]).unwrap_or_else(|| insphere(a, b, c, d, e))
}

/// Lexicographic order of points by `(x, y, z)` with `total_cmp`: a total order on finite
/// points, the order of the symbolic perturbation (`delaunay::perturb`, `geom::power`) and of
/// canonical constructions. (`total_cmp` puts `-0.0` before `+0.0`; the working frame never
/// makes `-0.0`, see `geom::frame`.)
#[inline]
pub fn lex(a: DVec3, b: DVec3) -> std::cmp::Ordering {
    a.x.total_cmp(&b.x)
        .then(a.y.total_cmp(&b.y))
        .then(a.z.total_cmp(&b.z))
}

/// The sign of the lifted in-sphere determinant of `t` (positively oriented) and `e` when it is
/// exactly zero, under the symbolic perturbation of the lifts in which the lexicographically
/// larger point ([`lex`]) carries the dominant term: the first nonzero cofactor, taken from the
/// largest point down, is an orientation of four of the five points. Shared by the Delaunay
/// core's perturbed in-sphere test (`delaunay::perturb`) and the weighted one
/// (`geom::power::power_test_perturbed`), whose perturbation is the same. `Zero` only when no
/// four of the points are affinely independent after the replacement (repeated points).
#[cold]
pub fn lifted_tie(t: [DVec3; 4], e: DVec3) -> Sign {
    let pts = [t[0], t[1], t[2], t[3], e];
    let mut order = [0usize, 1, 2, 3, 4];
    // Largest first: the lexicographically largest point carries the dominant perturbation.
    order.sort_unstable_by(|&i, &j| lex(pts[j], pts[i]));
    for &i in &order {
        let s = if i == 4 {
            orient3d(t[0], t[1], t[2], t[3]).flip()
        } else {
            let mut q = t;
            q[i] = e;
            orient3d(q[0], q[1], q[2], q[3])
        };
        if s != Sign::Zero {
            return s;
        }
    }
    Sign::Zero
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_conventions() {
        let o = DVec3::ZERO;
        let x = DVec3::X;
        let y = DVec3::Y;
        let z = DVec3::Z;
        // (x - o) × (y - o) = +z points towards d = z: seen from d, o -> x -> y is
        // counter-clockwise, so the orientation is negative.
        assert_eq!(orient3d(o, x, y, z), Sign::Negative);
        assert_eq!(orient3d(o, y, x, z), Sign::Positive);
        assert_eq!(orient3d(o, x, y, x + y), Sign::Zero);
        // Inside / outside the circumsphere of a positive tetrahedron.
        let (a, b, c, d) = (o, y, x, z);
        assert_eq!(insphere(a, b, c, d, DVec3::splat(0.25)), Sign::Positive);
        assert_eq!(insphere(a, b, c, d, DVec3::splat(2.0)), Sign::Negative);
        assert_eq!(insphere(a, b, c, d, x + y + z), Sign::Zero);
        assert_eq!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), Sign::Positive);
    }

    /// Points near or on a common sphere / plane, where the filters must defer.
    #[test]
    fn filtered_predicates_agree_with_exact_ones() {
        let mut state = 7u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for round in 0..20_000 {
            let mut p: Vec<DVec3> = (0..5).map(|_| DVec3::new(unit(), unit(), unit())).collect();
            if round % 2 == 0 {
                // Cospherical up to rounding: on the unit sphere, or on a lattice.
                p.iter_mut().for_each(|q| *q = (*q - 0.5).normalize());
            }
            if round % 3 == 0 {
                p.iter_mut().for_each(|q| *q = (*q * 4.0).round());
            }
            if round % 5 == 0 {
                p[3] = p[0] + (p[1] - p[0]) * 0.5 + (p[2] - p[0]) * 0.25;
            }
            assert_eq!(
                orient3d_filtered(p[0], p[1], p[2], p[3]),
                orient3d(p[0], p[1], p[2], p[3])
            );
            assert_eq!(
                insphere_filtered(p[0], p[1], p[2], p[3], p[4]),
                insphere(p[0], p[1], p[2], p[3], p[4])
            );
        }
    }
}
