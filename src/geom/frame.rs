//! The working frame of a run: coordinates centred on the model and scaled to a unit diagonal,
//! obtained from the user's by an **exact** map, so that the result depends neither on where
//! the model sits nor on its units.
//!
//! Floating point is not translation invariant: a model at 1e6 from the origin has a coordinate
//! grid 1e6 times coarser than the same model at the origin, and tolerances relative to its
//! size fall below one ulp. So before anything else each coordinate is mapped by
//!
//! ```text
//! w = (x - c) · 2^k
//! ```
//!
//! - `c` is non-zero only along an axis where the box `[lo, hi]` is far from the origin: `lo`
//!   at least [`FAR`] diagonals from it, hence `hi ≤ 3 lo` (or the mirror image). Nearer, the
//!   grid is fine enough (every tolerance of the crate stays many ulps wide), and leaving the
//!   axis alone keeps the way back exact. Then `c`, the rounded midpoint, lies in
//!   `[hi / 2, 2 lo]`, so `x - c` is exact for every `x` of the box (Sterbenz's lemma: `y / 2 ≤ x ≤
//!   2 y` implies `x - y` is representable).
//! - `2^k` is the power of two that brings the box's diagonal into `[1, 2)`; multiplying by it
//!   is exact (barring underflow, far below the coordinates a model can have).
//!
//! So welding, validation and every predicate see exactly the geometry the user gave, and a
//! model scaled by a power of two gives the same output, bit for bit, scaled back. The output's
//! new points are mapped back by `x = w · 2^-k + c`, which rounds once when `c ≠ 0` (at the
//! user's position, where the grid is coarser: the report's shape figures are measured on the
//! output as delivered).

use super::{Aabb, DVec3};

/// An axis is centred when the box lies beyond this many diagonals from the origin along it.
pub const FAR: f64 = 64.0;

/// An exact map between the user's coordinates and the working frame (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// Subtracted from the user's coordinates (zero along axes near the origin).
    pub center: DVec3,
    /// The power of two the centred coordinates are multiplied by.
    pub scale: f64,
}

impl Default for Frame {
    fn default() -> Frame {
        Frame::IDENTITY
    }
}

impl Frame {
    /// The identity map.
    pub const IDENTITY: Frame = Frame {
        center: DVec3::ZERO,
        scale: 1.0,
    };

    /// The frame of the finite points among `points` (the identity when there are none, or
    /// when their box is degenerate or overflows).
    pub fn of(points: &[DVec3]) -> Frame {
        let finite = points.iter().copied().filter(|p| p.is_finite());
        let bbox = Aabb::from_points(finite);
        if bbox.is_empty() {
            return Frame::IDENTITY;
        }
        let diag = (bbox.max - bbox.min).length();
        // Far: beyond 64 diagonals, where the coordinate grid is coarser than 2^-46 of the
        // model. Then `hi ≤ 3 lo` (Sterbenz) holds too; nearer, nothing is moved, so the
        // output comes back without rounding.
        let axis = |lo: f64, hi: f64| {
            let far = (lo >= FAR * diag && hi <= 3.0 * lo) || (hi <= -FAR * diag && lo >= 3.0 * hi);
            if far {
                lo * 0.5 + hi * 0.5
            } else {
                0.0
            }
        };
        let center = DVec3::new(
            axis(bbox.min.x, bbox.max.x),
            axis(bbox.min.y, bbox.max.y),
            axis(bbox.min.z, bbox.max.z),
        );
        if !diag.is_finite() || diag == 0.0 {
            return Frame { center, scale: 1.0 };
        }
        let k = -(diag.log2().floor() as i32);
        let scale = 2f64.powi(k.clamp(-1000, 1000));
        Frame { center, scale }
    }

    /// The user's point `p` in the working frame (exact for points of the box the frame was
    /// made from).
    #[inline]
    pub fn to_work(&self, p: DVec3) -> DVec3 {
        (p - self.center) * self.scale
    }

    /// The working point `w` in the user's coordinates (rounds once when `center ≠ 0`).
    #[inline]
    pub fn to_user(&self, w: DVec3) -> DVec3 {
        w / self.scale + self.center
    }

    /// A length of the user's in the working frame.
    #[inline]
    pub fn length_to_work(&self, l: f64) -> f64 {
        l * self.scale
    }

    /// A length of the working frame in the user's units (exact: the scale is a power of two).
    #[inline]
    pub fn length_to_user(&self, l: f64) -> f64 {
        l / self.scale
    }

    /// True when the way back ([`Frame::to_user`]) rounds: the frame is shifted. The delivered
    /// coordinates are then the working ones rounded once, each within half an ulp of its own
    /// magnitude (the map back is a power-of-two scaling, exact, and one addition).
    pub fn rounds_back(&self) -> bool {
        self.center != DVec3::ZERO
    }

    /// True when the map is the identity.
    pub fn is_identity(&self) -> bool {
        *self == Frame::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_is_exact_on_the_box_and_lands_near_the_origin() {
        let far: Vec<DVec3> = (0..50)
            .map(|i| {
                let t = i as f64 * 0.37;
                DVec3::new(1e6 + t.sin(), 1e6 + 0.5 * t.cos(), 0.1 * t)
            })
            .collect();
        let f = Frame::of(&far);
        assert!(f.center.x > 0.0 && f.center.y > 0.0 && f.center.z == 0.0);
        let work: Vec<DVec3> = far.iter().map(|&p| f.to_work(p)).collect();
        let d = Aabb::from_points(work.iter().copied()).diagonal();
        assert!((0.5..2.0).contains(&d), "diagonal {d}");
        for (p, w) in far.iter().zip(&work) {
            // Exact: the way back gives the same bits.
            assert_eq!(f.to_user(*w), *p);
            assert!(w.abs().max_element() <= 2.0);
        }
        // A power-of-two rescale of the model gives the same working coordinates.
        let scaled: Vec<DVec3> = far.iter().map(|&p| p * 0.25).collect();
        let g = Frame::of(&scaled);
        for (s, w) in scaled.iter().zip(&work) {
            assert_eq!(g.to_work(*s), *w);
        }
        assert_eq!(Frame::of(&[]), Frame::IDENTITY);
        assert_eq!(Frame::of(&[DVec3::NAN]), Frame::IDENTITY);
    }
}
