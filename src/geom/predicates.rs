//! Exact orientation and in-sphere predicates, with fixed sign conventions.
//!
//! Both wrap Shewchuk's adaptive-precision predicates (*Adaptive Precision Floating-Point
//! Arithmetic and Fast Robust Geometric Predicates*, 1997) from the `robust` crate; the results
//! are exact for every finite `f64` input. This is the only module that calls `robust`, so the
//! sign conventions are stated once, here.
//!
//! Ties (`Sign::Zero`) are returned as they are; the Delaunay code resolves them by symbolic
//! perturbation (see `delaunay::perturb`).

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
}
