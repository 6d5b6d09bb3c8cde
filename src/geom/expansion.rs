//! Exact arithmetic on floating-point expansions (Shewchuk, *Adaptive Precision
//! Floating-Point Arithmetic and Fast Robust Geometric Predicates*, 1997, sections 2.4–2.8):
//! a real number held exactly as a sum of `f64` components that do not overlap, sorted by
//! increasing magnitude, zeros removed.
//!
//! The `robust` crate has the same primitives but exposes only its four predicates
//! (`orient2d`, `orient3d`, `incircle`, `insphere`), so the power test of weighted points
//! (`geom::power`), whose lifted coordinate `|p|² − w` none of them takes, evaluates its
//! determinant here. Only what a filtered predicate's second stage (`geom::double_word`)
//! cannot decide comes here; the operations allocate and favour clarity over speed (sums are
//! linear merges; each operation returns a new `Vec`).
//!
//! Exact as long as no product overflows or underflows: the power test keeps its inputs in
//! the range stated in `geom::power`.

use std::ops::{Add, Mul, Neg, Sub};

/// `2^27 + 1`, Dekker's splitter for 53-bit significands.
const SPLITTER: f64 = 134_217_729.0;

/// `a + b` exactly as `(sum, error)`.
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let bv = x - a;
    let av = x - bv;
    (x, (a - av) + (b - bv))
}

/// `a + b` exactly when `|a| ≥ |b|` (or `a` is zero).
#[inline]
pub fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    (x, b - (x - a))
}

/// `a − b` exactly as `(difference, error)`.
#[inline]
pub fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let bv = a - x;
    let av = x + bv;
    (x, (a - av) + (bv - b))
}

/// Splits `a` into two halves of at most 26 significant bits each.
#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a × b` exactly as `(product, error)` (Dekker, without fused multiply-add, so that native
/// and wasm builds take the same steps).
#[inline]
pub fn two_product(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let (ahi, alo) = split(a);
    let (bhi, blo) = split(b);
    let err = ((x - ahi * bhi) - alo * bhi) - ahi * blo;
    (x, alo * blo - err)
}

/// Appends a component unless it is zero (the zero elimination of every operation).
#[inline]
fn push_nonzero(out: &mut Vec<f64>, c: f64) {
    if c != 0.0 {
        out.push(c);
    }
}

/// An exact real number as a nonoverlapping sum of `f64`s, smallest first, no zeros.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Expansion(Vec<f64>);

impl Expansion {
    /// The number `x` (exactly).
    pub fn from_f64(x: f64) -> Expansion {
        match x == 0.0 {
            true => Expansion(Vec::new()),
            false => Expansion(vec![x]),
        }
    }

    /// `a − b` exactly.
    pub fn diff(a: f64, b: f64) -> Expansion {
        let (x, y) = two_diff(a, b);
        Expansion([y, x].into_iter().filter(|&c| c != 0.0).collect())
    }

    /// The components, smallest first.
    pub fn components(&self) -> &[f64] {
        &self.0
    }

    /// The sign: that of the largest component (`0` for zero).
    pub fn signum(&self) -> i32 {
        match self.0.last() {
            None => 0,
            Some(&c) if c > 0.0 => 1,
            Some(_) => -1,
        }
    }

    /// The nearest `f64`, roughly (sum of the components from the smallest).
    pub fn estimate(&self) -> f64 {
        self.0.iter().sum()
    }

    /// Multiplies by one `f64` (Scale-Expansion with zero elimination).
    fn scale(&self, b: f64) -> Expansion {
        let Some((&first, rest)) = self.0.split_first() else {
            return Expansion::default();
        };
        let mut out = Vec::with_capacity(self.0.len() * 2);
        let (mut q, h) = two_product(first, b);
        push_nonzero(&mut out, h);
        for &e in rest {
            let (p1, p0) = two_product(e, b);
            let (sum, h) = two_sum(q, p0);
            push_nonzero(&mut out, h);
            let (next, h) = fast_two_sum(p1, sum);
            push_nonzero(&mut out, h);
            q = next;
        }
        push_nonzero(&mut out, q);
        Expansion(out)
    }
}

impl Expansion {
    /// The exact sum: the components of both merged by increasing magnitude and accumulated
    /// by Two-Sum, zeros dropped (Shewchuk's Fast-Expansion-Sum with zero elimination,
    /// Theorem 13, `fast_expansion_sum_zeroelim` of his `predicates.c`; linear in the
    /// lengths). Round-to-nearest-even, as both targets use, keeps the result strongly
    /// nonoverlapping, so its largest component carries the sign.
    fn sum(self, other: Expansion) -> Expansion {
        let (e, f) = (&self.0, &other.0);
        if e.is_empty() {
            return other;
        }
        if f.is_empty() {
            return self;
        }
        let mut out = Vec::with_capacity(e.len() + f.len());
        let (mut i, mut j) = (0, 0);
        let mut q = 0.0;
        while i < e.len() || j < f.len() {
            // The smaller in magnitude of the two heads (Shewchuk's `(f > e) == (f > -e)`).
            let take_e = j == f.len() || (i < e.len() && (f[j] > e[i]) == (f[j] > -e[i]));
            let next = match take_e {
                true => {
                    i += 1;
                    e[i - 1]
                }
                false => {
                    j += 1;
                    f[j - 1]
                }
            };
            let (sum, h) = two_sum(q, next);
            push_nonzero(&mut out, h);
            q = sum;
        }
        push_nonzero(&mut out, q);
        Expansion(out)
    }
}

impl Add for Expansion {
    type Output = Expansion;
    fn add(self, other: Expansion) -> Expansion {
        self.sum(other)
    }
}

impl Neg for Expansion {
    type Output = Expansion;
    fn neg(self) -> Expansion {
        Expansion(self.0.into_iter().map(|c| -c).collect())
    }
}

impl Sub for Expansion {
    type Output = Expansion;
    fn sub(self, other: Expansion) -> Expansion {
        self + (-other)
    }
}

impl Mul for Expansion {
    type Output = Expansion;
    fn mul(self, other: Expansion) -> Expansion {
        let (long, short) = match self.0.len() >= other.0.len() {
            true => (self, other),
            false => (other, self),
        };
        short
            .0
            .iter()
            .fold(Expansion::default(), |acc, &c| acc.sum(long.scale(c)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Products and sums of numbers far apart in magnitude stay exact: `(a + b)² − a² − 2ab`
    /// is `b²` exactly, though `b²` is far below an ulp of `a²`.
    #[test]
    fn sums_and_products_are_exact() {
        for (a, b) in [
            (1e10, 1e-10),
            (3.0, f64::EPSILON),
            (-7.5e20, 1.25e-3),
            (1.0, 1.0),
        ] {
            let (ea, eb) = (Expansion::from_f64(a), Expansion::from_f64(b));
            let s = ea.clone() + eb.clone();
            let left = s.clone() * s - ea.clone() * ea.clone() - Expansion::from_f64(2.0) * ea * eb;
            let b2 = Expansion::from_f64(b) * Expansion::from_f64(b);
            assert_eq!((left.clone() - b2.clone()).signum(), 0, "{a} {b}");
            assert_eq!(left.estimate(), b2.estimate());
            assert!(left
                .components()
                .windows(2)
                .all(|w| w[0].abs() < w[1].abs()));
        }
        assert_eq!(Expansion::diff(1.0, 1.0).signum(), 0);
        assert_eq!(Expansion::diff(1.0, 1.0 + f64::EPSILON).signum(), -1);
        assert_eq!(
            two_product(1.0 + f64::EPSILON, 1.0 - f64::EPSILON).1,
            -f64::EPSILON.powi(2)
        );
    }
}
