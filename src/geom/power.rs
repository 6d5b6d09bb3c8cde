//! Exact power predicates for weighted points, the kernel of a regular (weighted Delaunay)
//! triangulation and its power diagram (issue 14: protecting balls on feature polylines,
//! after Cheng–Dey–Ramos 2007 and Dey–Levine's DelPSC 2009, as CGAL Mesh_3 does).
//!
//! A weighted point `(p, w)` is the sphere of centre `p` and squared radius `w`; the *power*
//! of a point `x` to it is `π(x) = |x − p|² − w`. Lifting `p` to `(p, |p|² − w)` in R⁴ turns
//! orthogonal spheres into hyperplanes: the weighted points `a, b, c, d` have one orthosphere
//! (the sphere orthogonal to all four), and `e` has negative power to it — `e` conflicts with
//! the tetrahedron, the weighted analogue of "inside the circumsphere" — iff the lifted `e`
//! lies below the hyperplane through the lifted `a, b, c, d`. Translating everything by `−e`
//! (a column operation) gives the 4×4 determinant of [`power_test`]: rows
//! `(p − e, |p − e|² − (w_p − w_e))` for `p = a, b, c, d`, evaluated exactly as Shewchuk's
//! `insphere`, with the lift of each row lowered by the weight difference. With every weight
//! zero it *is* the in-sphere determinant, term by term: `power_test` then returns exactly
//! `predicates::insphere`, and [`power_test_perturbed`] exactly the perturbed in-sphere test
//! of `delaunay::perturb`.
//!
//! **Filter and exact fallback.** As `predicates::insphere_filtered`: the determinant in `f64`
//! against Shewchuk's first-stage bound for `insphere`, `(16 + 224ε)ε` times the permanent,
//! taken three times over (the weighted lift costs two more roundings than `|p − e|²`; the
//! permanent counts `|w_p − w_e|` beside `|p − e|²` in each lift). When the filter cannot
//! tell, a second stage evaluates the same formula on double-word numbers (about 106 bits,
//! `geom::double_word`) from exact differences, against a rigorous bound of `512u²` times the
//! permanent ([`power_test_double_word`]); only what it cannot tell either (ties and
//! near-ties within `2^-97` of the permanent) goes exact: the `robust` crate's in-sphere test
//! when the weights are all equal (the lifts are then `|p − e|²`), else the formula on exact
//! expansions (`geom::expansion`; the `robust` crate's expansion arithmetic is private). The
//! same formula in all three, written once over a [`Ring`], so they cannot drift apart. The
//! unweighted core's in-sphere test (`predicates::insphere_filtered`) falls back to the same
//! second stage. Why a second stage: samples on the flat faces of CAD parts are nearly
//! cospherical so often that the adaptive exact stages were 16 % of a creased run (block s88
//! at 20k vertices: 60k fallbacks of ~24k instructions each); the double-word stage decides
//! all but about 600 of them for ~4k instructions.
//!
//! **Ties.** [`power_test_perturbed`] resolves a zero by the symbolic perturbation the
//! Delaunay core uses (Devillers–Teillaud: each lift raised by an infinitesimal `ε_p`, larger
//! for lexicographically larger points; a perturbed weight `w_p − ε_p`). The lift's
//! derivatives do not depend on the weights, so the tie-break is the unweighted one:
//! orientations of the tetrahedra with one vertex replaced by `e`, from the largest point
//! down. It returns `Zero` only when `e` repeats one of the four, position and weight (at
//! one position with different weights the determinant is not zero: the heavier point
//! conflicts, and the lighter one is hidden, a decision the triangulation makes).
//!
//! [`power_compare`] is the two-point test of power diagrams (which side of the power bisector
//! of `p` and `q` a point is on), filtered and exact the same way.
//!
//! **Range.** Exact for finite inputs whose products neither overflow nor underflow. The
//! determinant has terms of degree five (a lift, degree two, times three coordinates), and
//! the expansion arithmetic is exact only while every partial product is a multiple of the
//! smallest subnormal, `2^-1074`; that is certain when every coordinate is a multiple of
//! `2^-214` and every weight of `2^-428`, as any nonzero coordinate of magnitude at least
//! `2^-162` (1.7e-49) and any nonzero weight of at least `2^-376` (6.5e-114) are. At the
//! top, coordinates up to 1e60 (the Delaunay core's `MAX_COORDINATE`) and weights up to
//! 1e120 keep the sums below `f64::MAX`. Outside the range a sign can be wrong: a weight of
//! 1e-300 on a cube of side `2^-30` makes the exact determinant about 1e-327, which
//! underflows to `Zero`. The working frame (coordinates multiples of `2^-32`, at most 1) and
//! weights that are squared radii above the size floor are far inside; `tests/geom_power.rs`
//! checks both ends of the range against a big-integer brute force.

use super::double_word::DoubleWord;
use super::expansion::Expansion;
use super::predicates::{insphere, lifted_tie, Sign};
use glam::DVec3;
use std::ops::{Add, Mul, Sub};

/// A weighted point: the sphere of centre `position` and squared radius `weight` (a weight
/// may be negative or zero; zero is an ordinary point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightedPoint {
    /// The centre.
    pub position: DVec3,
    /// The squared radius.
    pub weight: f64,
}

impl WeightedPoint {
    /// `(position, weight)`.
    pub const fn new(position: DVec3, weight: f64) -> WeightedPoint {
        WeightedPoint { position, weight }
    }

    /// An unweighted point (weight 0).
    pub const fn unweighted(position: DVec3) -> WeightedPoint {
        WeightedPoint {
            position,
            weight: 0.0,
        }
    }

    /// The power of `x` to this sphere, `|x − p|² − w`, in `f64` (a construction, never a
    /// decision).
    pub fn power(&self, x: DVec3) -> f64 {
        (x - self.position).length_squared() - self.weight
    }
}

/// Numbers the determinant formulas are written over: `f64` for the filter, [`Expansion`]
/// for the exact path.
pub trait Ring: Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {}
impl Ring for f64 {}
impl Ring for Expansion {}
impl Ring for DoubleWord {}

/// The 4×4 lifted determinant of rows `(x, y, z, lift)`, in the order of terms of Shewchuk's
/// `insphere` (and of `predicates::insphere_filtered`).
fn lifted_det<T: Ring>(rows: [[T; 4]; 4]) -> T {
    let [[ax, ay, az, al], [bx, by, bz, bl], [cx, cy, cz, cl], [dx, dy, dz, dl]] = rows;
    let ab = ax.clone() * by.clone() - bx.clone() * ay.clone();
    let bc = bx.clone() * cy.clone() - cx.clone() * by.clone();
    let cd = cx.clone() * dy.clone() - dx.clone() * cy.clone();
    let da = dx.clone() * ay.clone() - ax.clone() * dy.clone();
    let ac = ax * cy - cx * ay;
    let bd = bx * dy - dx * by;
    let abc = az.clone() * bc.clone() - bz.clone() * ac.clone() + cz.clone() * ab.clone();
    let bcd = bz.clone() * cd.clone() - cz.clone() * bd.clone() + dz.clone() * bc;
    let cda = cz * da.clone() + dz.clone() * ac + az.clone() * cd;
    let dab = dz * ab + az * bd + bz * da;
    (dl * abc - cl * dab) + (bl * cda - al * bcd)
}

/// Half an ulp of 1.0.
const HALF_ULP: f64 = f64::EPSILON / 2.0;
/// Three times Shewchuk's first-stage `insphere` coefficient (see the module docs).
const POWER_FILTER: f64 = 3.0 * (16.0 + 224.0 * HALF_ULP) * HALF_ULP;
/// Twice the roundings of the two-point power comparison (about seven), with margin.
const COMPARE_FILTER: f64 = 16.0 * HALF_ULP;
/// Below this bound the filters defer to the exact path (underflow would void the bound).
const FILTER_FLOOR: f64 = 1e-200;
/// The second stage's bound on the determinant's error, times the permanent: `512 u²`,
/// more than four times `γ₁₂` for double-word operations of relative error `8u²` (see
/// [`power_test_double_word`]).
const DOUBLE_WORD_FILTER: f64 = 512.0 * HALF_ULP * HALF_ULP;

/// For a positively oriented tetrahedron `abcd` (`predicates::orient3d`), `Positive` iff `e`
/// has negative power to the orthosphere of the weighted `a, b, c, d` (it conflicts with the
/// tetrahedron: inside the circumsphere when all weights are 0), `Negative` iff positive
/// power, `Zero` when orthogonal; reversed for a negatively oriented one. Exact (filtered).
#[inline]
pub fn power_test(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
    e: WeightedPoint,
) -> Sign {
    match power_filter(a, b, c, d, e) {
        Some(sign) => sign,
        None => power_test_exact(a, b, c, d, e),
    }
}

/// The floating-point stage of [`power_test`]: the sign when the determinant is clear of
/// its error bound, `None` otherwise.
#[inline(always)]
fn power_filter(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
    e: WeightedPoint,
) -> Option<Sign> {
    let rows = [a, b, c, d].map(|p| {
        let q = p.position - e.position;
        let squared = q.x * q.x + q.y * q.y + q.z * q.z;
        let dw = p.weight - e.weight;
        ([q.x, q.y, q.z, squared - dw], squared + dw.abs())
    });
    let det = lifted_det(rows.map(|r| r.0));
    let permanent = power_permanent(rows.map(|(r, lift)| [r[0], r[1], r[2], lift]));
    let bound = POWER_FILTER * permanent;
    (det.abs() > bound && bound > FILTER_FLOOR && bound.is_finite()).then(|| Sign::of(det))
}

/// The permanent of the lifted determinant (every term by its absolute value), rows
/// `(|x|, |y|, |z|, lift permanent)`.
fn power_permanent(rows: [[f64; 4]; 4]) -> f64 {
    let [[ax, ay, az, al], [bx, by, bz, bl], [cx, cy, cz, cl], [dx, dy, dz, dl]] =
        rows.map(|r| r.map(f64::abs));
    let ab = ax * by + bx * ay;
    let bc = bx * cy + cx * by;
    let cd = cx * dy + dx * cy;
    let da = dx * ay + ax * dy;
    let ac = ax * cy + cx * ay;
    let bd = bx * dy + dx * by;
    let abc = az * bc + bz * ac + cz * ab;
    let bcd = bz * cd + cz * bd + dz * bc;
    let cda = cz * da + dz * ac + az * cd;
    let dab = dz * ab + az * bd + bz * da;
    (dl * abc + cl * dab) + (bl * cda + al * bcd)
}

/// [`power_test`] without the filter: the double-word stage, then the determinant exactly
/// (the in-sphere test of the `robust` crate when the weights are all equal, the lifts then
/// being `|p − e|²`; exact expansions otherwise).
#[cold]
#[inline(never)]
pub fn power_test_exact(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
    e: WeightedPoint,
) -> Sign {
    if let Some(sign) = power_test_double_word(a, b, c, d, e) {
        return sign;
    }
    if [a, b, c, d].iter().all(|p| p.weight == e.weight) {
        return insphere(a.position, b.position, c.position, d.position, e.position);
    }
    power_test_expansions(a, b, c, d, e)
}

/// The second stage of [`power_test`]: the determinant of the same formula on double-word
/// numbers (`geom::double_word`), from exact differences `p − e` and `w_p − w_e`; the sign
/// when it is clear of the stage's error bound, `None` otherwise.
///
/// **The bound.** Every double-word operation returns its operands' exact result times
/// `(1 + δ)`, `|δ| ≤ η = 8u²` (`u = 2^-53`; the published bounds are `7u²` and `3u²`), and
/// the inputs are exact. By induction over the formula (Higham, *Accuracy and Stability of
/// Numerical Algorithms*, §3.1), the computed value of each node is the sum of its monomials,
/// each times a product of at most `k` factors `(1 + δ)`, where `k` counts the roundings
/// above the monomial's leaves, adding over the two sides of a product: a lift `|q|² − Δw`
/// has `k ≤ 4`, a 2×2 minor 2, a 3×3 minor 5, a lift times a minor 10, the determinant 12.
/// So its error is at most `γ₁₂ = 12η / (1 − 12η) < 97u²` times the permanent, the formula
/// on absolute values. The permanent is evaluated in `f64` from the rounded differences,
/// within a factor `1 + 30u` of the exact one, and the leading part of the result is within
/// `u` of its value; `512u²` covers all of it with a margin of more than four.
///
/// **Range.** No operation may overflow or underflow: on the range of the module docs every
/// partial result is a multiple of `2^-1074` of magnitude below `f64::MAX`, so none does, as
/// for the exact path; the same floor as the filter's guards the rest.
#[inline(never)]
pub fn power_test_double_word(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
    e: WeightedPoint,
) -> Option<Sign> {
    let rows = [a, b, c, d].map(|p| {
        let [x, y, z] = [0, 1, 2].map(|k| DoubleWord::diff(p.position[k], e.position[k]));
        let dw = DoubleWord::diff(p.weight, e.weight);
        let squared = x.hi * x.hi + y.hi * y.hi + z.hi * z.hi;
        (
            [x, y, z, x * x + y * y + z * z - dw],
            [x.hi, y.hi, z.hi, squared + dw.hi.abs()],
        )
    });
    let det = lifted_det(rows.map(|r| r.0));
    let bound = DOUBLE_WORD_FILTER * power_permanent(rows.map(|r| r.1));
    (det.hi.abs() > bound && bound > FILTER_FLOOR && bound.is_finite()).then(|| Sign::of(det.hi))
}

/// [`power_test`] on exact expansions.
fn power_test_expansions(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
    e: WeightedPoint,
) -> Sign {
    let rows = [a, b, c, d].map(|p| {
        let q = [
            Expansion::diff(p.position.x, e.position.x),
            Expansion::diff(p.position.y, e.position.y),
            Expansion::diff(p.position.z, e.position.z),
        ];
        let squared = q
            .iter()
            .fold(Expansion::default(), |s, c| s + c.clone() * c.clone());
        let lift = squared - Expansion::diff(p.weight, e.weight);
        let [x, y, z] = q;
        [x, y, z, lift]
    });
    match lifted_det(rows).signum() {
        1 => Sign::Positive,
        -1 => Sign::Negative,
        _ => Sign::Zero,
    }
}

/// [`power_test`] with ties broken by the symbolic perturbation of the module docs, for a
/// positively oriented `t`: `Positive` conflict, `Negative` none; `Zero` only when `e` is a
/// vertex of `t` again (same position, same weight: at the same position with another
/// weight the exact test already decides). With all weights zero this is exactly the
/// Delaunay core's perturbed in-sphere test.
#[inline]
pub fn power_test_perturbed(t: [WeightedPoint; 4], e: WeightedPoint) -> Sign {
    let s = power_test(t[0], t[1], t[2], t[3], e);
    if s != Sign::Zero {
        return s;
    }
    let pts = [t[0], t[1], t[2], t[3], e].map(|p| p.position);
    if pts[..4].contains(&pts[4]) {
        // A duplicate of a vertex with its weight: no perturbation of lifts separates them.
        return Sign::Zero;
    }
    lifted_tie([pts[0], pts[1], pts[2], pts[3]], pts[4])
}

/// The side of the power bisector of `p` and `q` that `x` is on: the sign of
/// `π_p(x) − π_q(x) = (|x − p|² − w_p) − (|x − q|² − w_q)`: `Positive` when `x` is closer to
/// `q` in power (in `q`'s power cell side), `Negative` closer to `p`, `Zero` on the bisector.
/// Exact (filtered).
pub fn power_compare(p: WeightedPoint, q: WeightedPoint, x: DVec3) -> Sign {
    let (dp, dq) = (x - p.position, x - q.position);
    let (sp, sq) = (dp.length_squared(), dq.length_squared());
    let value = (sp - p.weight) - (sq - q.weight);
    let bound = COMPARE_FILTER * (sp + sq + p.weight.abs() + q.weight.abs());
    if value.abs() > bound && bound > FILTER_FLOOR && bound.is_finite() {
        return Sign::of(value);
    }
    power_compare_exact(p, q, x)
}

/// [`power_compare`] on exact expansions.
#[cold]
#[inline(never)]
fn power_compare_exact(p: WeightedPoint, q: WeightedPoint, x: DVec3) -> Sign {
    let power = |s: WeightedPoint| {
        let d = [
            Expansion::diff(x.x, s.position.x),
            Expansion::diff(x.y, s.position.y),
            Expansion::diff(x.z, s.position.z),
        ];
        d.iter()
            .fold(Expansion::default(), |acc, c| acc + c.clone() * c.clone())
            - Expansion::from_f64(s.weight)
    };
    match (power(p) - power(q)).signum() {
        1 => Sign::Positive,
        -1 => Sign::Negative,
        _ => Sign::Zero,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The filter answers well-separated cases and defers exact ties; what it answers is
    /// the exact sign (the brute-force differential tests are in `tests/geom_power.rs`).
    #[test]
    fn the_filter_decides_clear_cases_and_defers_ties() {
        let mut state = 5u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut decided = 0;
        for _ in 0..10_000 {
            let p: Vec<WeightedPoint> = (0..5)
                .map(|_| WeightedPoint::new(DVec3::new(unit(), unit(), unit()), unit() * 0.1))
                .collect();
            if let Some(s) = power_filter(p[0], p[1], p[2], p[3], p[4]) {
                decided += 1;
                assert_eq!(s, power_test_exact(p[0], p[1], p[2], p[3], p[4]));
            }
        }
        assert!(decided > 9_900, "{decided}");
        let cube = [DVec3::ZERO, DVec3::Y, DVec3::X, DVec3::Z].map(WeightedPoint::unweighted);
        let corner = WeightedPoint::unweighted(DVec3::ONE);
        assert_eq!(
            power_filter(cube[0], cube[1], cube[2], cube[3], corner),
            None
        );
        assert_eq!(
            power_test(cube[0], cube[1], cube[2], cube[3], corner),
            Sign::Zero
        );
    }
}
