//! Double-word arithmetic: a real number as an unevaluated sum `hi + lo` of two `f64`s with
//! `|lo| ≤ ulp(hi) / 2`, about 106 significant bits, for the second stage of the power and
//! in-sphere predicates (`geom::power`): between the `f64` filter and the exact expansions.
//!
//! The operations are those of Joldes, Muller and Popescu, *Tight and rigorous error bounds
//! for basic building blocks of double-word arithmetic* (ACM TOMS 44(2), 2017), without fused
//! multiply-add so that native and wasm builds take the same steps:
//! - the sum is their `AccurateDWPlusDW` (Algorithm 6), relative error at most
//!   `3u² / (1 − 4u)` whatever the signs (`u = 2^-53`);
//! - the product is their `DWTimesDW1` (Algorithm 10, the product `lo × lo` dropped), relative
//!   error at most `7u²`.
//!
//! So every operation returns the exact result of its operands times `(1 + δ)`, `|δ| ≤ 7u²`,
//! the model under which `geom::power` bounds a whole determinant's error. The bounds hold
//! while nothing overflows and no partial result underflows (`geom::power` states the range).
//!
//! In the wasm build the sum and the product are calls, not inlined: this stage runs for a
//! few per cent of the power tests, and inlined it cost 2 KB more of the package (475,553
//! against 473,537 bytes gzipped).

use super::expansion::{fast_two_sum, two_diff, two_product, two_sum};
use std::ops::{Add, Mul, Neg, Sub};

/// `hi + lo`, `|lo| ≤ ulp(hi) / 2`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DoubleWord {
    /// The leading part, the sum rounded to `f64`.
    pub hi: f64,
    /// The trailing part.
    pub lo: f64,
}

impl DoubleWord {
    /// `a − b` exactly (Two-Diff).
    #[inline]
    pub fn diff(a: f64, b: f64) -> DoubleWord {
        let (hi, lo) = two_diff(a, b);
        DoubleWord { hi, lo }
    }
}

impl Add for DoubleWord {
    type Output = DoubleWord;
    /// `AccurateDWPlusDW`.
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn add(self, y: DoubleWord) -> DoubleWord {
        let (sh, sl) = two_sum(self.hi, y.hi);
        let (th, tl) = two_sum(self.lo, y.lo);
        let (vh, vl) = fast_two_sum(sh, sl + th);
        let (hi, lo) = fast_two_sum(vh, tl + vl);
        DoubleWord { hi, lo }
    }
}

impl Neg for DoubleWord {
    type Output = DoubleWord;
    #[inline]
    fn neg(self) -> DoubleWord {
        DoubleWord {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for DoubleWord {
    type Output = DoubleWord;
    #[inline]
    fn sub(self, y: DoubleWord) -> DoubleWord {
        self + (-y)
    }
}

impl Mul for DoubleWord {
    type Output = DoubleWord;
    /// `DWTimesDW1`.
    #[cfg_attr(not(target_arch = "wasm32"), inline)]
    #[cfg_attr(target_arch = "wasm32", inline(never))]
    fn mul(self, y: DoubleWord) -> DoubleWord {
        let (ch, cl1) = two_product(self.hi, y.hi);
        let cl2 = self.hi * y.lo + self.lo * y.hi;
        let (hi, lo) = fast_two_sum(ch, cl1 + cl2);
        DoubleWord { hi, lo }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each operation is within its relative bound of the exact result, on operands whose
    /// exact sums and products are known: `(1 + 2^-60)` and friends.
    #[test]
    fn operations_are_within_their_bounds() {
        let u = f64::EPSILON / 2.0;
        let t = 2f64.powi(-60);
        let x = DoubleWord { hi: 1.0, lo: t };
        let y = DoubleWord { hi: 3.0, lo: -t };
        // (1 + t)(3 − t) = 3 + 2t − t²: the t² is below the bound.
        let p = x * y;
        let exact_hi_lo = 3.0 + 2.0 * t;
        assert!(((p.hi - 3.0) + p.lo - 2.0 * t).abs() <= 7.0 * u * u * exact_hi_lo + t * t);
        // (1 + t) + (3 − t) = 4 exactly; (1 + t) − (1 + t) = 0 exactly.
        assert_eq!(x + y, DoubleWord { hi: 4.0, lo: 0.0 });
        assert_eq!((x - x).hi, 0.0);
        // Cancellation keeps the trailing parts: (1 + t) − 1 = t.
        let one = DoubleWord { hi: 1.0, lo: 0.0 };
        assert_eq!(x - one, DoubleWord { hi: t, lo: 0.0 });
        assert_eq!(DoubleWord::diff(1.0, t), DoubleWord { hi: 1.0, lo: -t });
    }
}
