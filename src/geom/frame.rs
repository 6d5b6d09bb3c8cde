//! The working frame of a run: coordinates centred on the model's box, divided by its
//! diagonal and **snapped to a grid** of `2^-GRID_BITS`, so that the result depends neither on
//! where the model sits nor on its units.
//!
//! Refinement is chaotic in the last bits once the samples are finer than G's facets (nearly
//! coplanar samples on one facet of G: which nearly flat tetrahedra exist, and where their
//! duals end, is decided by rounding). A model scaled by 1e-3 is not the same set of numbers as
//! the original, so without care its output differs (by ±0.6 % in vertices and up to ±20 % in
//! the Hausdorff distance, measured). So each coordinate is mapped by
//!
//! ```text
//! w = snap((x - c) / D),    snap(v) = round(v · 2^GRID_BITS) / 2^GRID_BITS
//! ```
//!
//! with `c` the box's midpoint and `D` its diagonal, computed as `((x - lo) - h) / D` from the
//! box's low corner `lo` and half-extent `h = (hi - lo) / 2` (see below why not `x - c`). A
//! scaled or moved copy of the model gives `(x' - c') / D'` equal to `(x - c) / D` up to a few
//! ulps (of 1) plus the rounding of its input, and the snap maps both to the same grid point
//! unless the value lies within that distance of a half-step: then the working model, and the
//! run, are the same bit for bit.
//!
//! - A power-of-two scale is exact all the way (`lo`, `h`, `D` and every operation scale
//!   exactly), so the output is the original's, scaled, bit for bit.
//! - Any other scale (1e-3, 0.3) perturbs `w` by a few ulps: the snap absorbs it except for
//!   coordinates within that of a half-step, about `2^(GRID_BITS - 50)` of them (2e-6 each).
//! - A translation by `t` rounds the input at the new position: the moved copy holds
//!   `x' = fl(x + t)`, not `x + t` (at 1e6 from the origin, to the ulp there, 1.2e-10). That is
//!   a different model, the rounded one `x'' = x' - t` moved exactly (`x' - t` is exact
//!   when the move is larger than the model's coordinates, Sterbenz), and the frame is
//!   exactly invariant under an exact move: `x' - lo'` is the same real number as
//!   `x'' - lo''`, and a correctly rounded operation depends only on its exact result, so
//!   `x - lo`, `hi - lo`, the halving, the difference and the division give the same bits in
//!   both, and the run on the moved copy is the run on `x''` in place, bit for bit
//!   (tested). The box's midpoint `lo/2 + hi/2` would
//!   not do: at 1e6 it rounds to the ulp there, in place it does not (half the time per axis),
//!   and the half-ulp shift of every coordinate moved about 1 % of them to another grid point
//!   (fandisk by (1e6, 0, 0): 153 coordinates off the model's grid points instead of its
//!   rounding's 99). What is left is
//!   the rounding of the input itself, which no frame can undo: it moves a coordinate to the
//!   next grid point when it falls within the rounding of a half-step (1 % of fandisk's at 1e6),
//!   and refinement finer than G's facets is chaotic in such bits; the vertex count agrees to
//!   ±1 %, an extremal figure such as the Hausdorff distance under a pure size cap does not
//!   (ARCHITECTURE, Working frame).
//!
//! The cost: G in the working frame is the user's G moved by at most half a grid step,
//! `2^-(GRID_BITS + 1)` of the diagonal (1.2e-10) per coordinate, and the output is mapped back
//! by `x = w · D + c`, which rounds. So the output vertices lie on the snapped G (which every
//! check of the crate sees: validation, refinement, `verify`) and within `√3 · 2^-(GRID_BITS +
//! 1) · D` plus an ulp of their coordinates of the user's G; `Remeshed::working_positions`
//! keeps the working ones. The grid is far below every tolerance of the crate (thin components
//! are refused at 1e-8 of the diagonal, `verify`'s on-G tolerance is 1e-9).

use super::{Aabb, DVec3};

/// The working coordinates are multiples of `2^-GRID_BITS` (in units of the diagonal).
pub const GRID_BITS: i32 = 32;

/// The map between the user's coordinates and the working frame (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    /// The midpoint of the box, added back on the way out ([`Frame::to_user`]); the way in
    /// centres by `low` and `half` instead, which a move does not round (module docs).
    pub center: DVec3,
    /// The centred coordinates are divided by it: the box's diagonal.
    pub unit: f64,
    /// The box's low corner and half its extent: the way in centres by `(p - low) - half`
    /// (see [`Frame::to_work`]).
    low: DVec3,
    half: DVec3,
}

impl Default for Frame {
    fn default() -> Frame {
        Frame::IDENTITY
    }
}

/// `v` rounded to the nearest multiple of `2^-GRID_BITS` (exact: scaling by a power of two and
/// rounding to an integer are; a value exactly half-way rounds away from zero, so the snap is
/// odd, `snap(-v) = -snap(v)`). Zero is always `+0.0`: a coordinate at the box's centre can
/// come out as `-0.0` or `+0.0` depending on the rounding of its input (`x - c` of a moved
/// copy), and the two differ where bits decide (the lexicographic order of the symbolic
/// perturbation and of the canonical duals uses `total_cmp`, which puts `-0.0` first).
#[inline]
fn snap(v: f64) -> f64 {
    let g = (GRID_BITS as f64).exp2();
    (v * g).round() / g + 0.0
}

impl Frame {
    /// The identity map (no snapping).
    pub const IDENTITY: Frame = Frame {
        center: DVec3::ZERO,
        unit: 1.0,
        low: DVec3::ZERO,
        half: DVec3::ZERO,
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
        if !diag.is_finite() || diag == 0.0 {
            return Frame::IDENTITY;
        }
        let center = bbox.min * 0.5 + bbox.max * 0.5;
        Frame {
            center,
            unit: diag,
            low: bbox.min,
            half: (bbox.max - bbox.min) * 0.5,
        }
    }

    /// The user's point `p` in the working frame.
    #[inline]
    pub fn to_work(&self, p: DVec3) -> DVec3 {
        if self.is_identity() {
            return p;
        }
        let w = ((p - self.low) - self.half) / self.unit;
        DVec3::new(snap(w.x), snap(w.y), snap(w.z))
    }

    /// The working point `w` in the user's coordinates (rounds).
    #[inline]
    pub fn to_user(&self, w: DVec3) -> DVec3 {
        w * self.unit + self.center
    }

    /// A length of the user's in the working frame.
    #[inline]
    pub fn length_to_work(&self, l: f64) -> f64 {
        l / self.unit
    }

    /// A length of the working frame in the user's units.
    #[inline]
    pub fn length_to_user(&self, l: f64) -> f64 {
        l * self.unit
    }

    /// True when the way back ([`Frame::to_user`]) rounds: any frame but the identity. The
    /// delivered coordinates are then the working ones mapped back with two roundings (a
    /// product and a sum), each within an ulp of its magnitude.
    pub fn rounds_back(&self) -> bool {
        !self.is_identity()
    }

    /// True when the map is the identity.
    pub fn is_identity(&self) -> bool {
        *self == Frame::IDENTITY
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn far() -> Vec<DVec3> {
        (0..200)
            .map(|i| {
                let t = i as f64 * 0.37;
                DVec3::new(1e6 + t.sin(), 1e6 + 0.5 * t.cos(), 0.1 * t)
            })
            .collect()
    }

    #[test]
    fn the_map_centres_snaps_and_comes_back_within_half_a_step() {
        let pts = far();
        let f = Frame::of(&pts);
        let step = (-GRID_BITS as f64).exp2();
        let work: Vec<DVec3> = pts.iter().map(|&p| f.to_work(p)).collect();
        let d = Aabb::from_points(work.iter().copied()).diagonal();
        assert!((d - 1.0).abs() < 1e-9, "diagonal {d}");
        for (p, w) in pts.iter().zip(&work) {
            assert!(w.abs().max_element() <= 0.5 + step);
            for x in w.to_array() {
                assert_eq!((x / step).fract(), 0.0, "{x} is on the grid");
            }
            let back = f.to_user(*w);
            let ulp = 2.0 * f64::EPSILON * p.abs().max_element();
            assert!((back - *p).abs().max_element() <= 0.5 * step * f.unit + ulp);
        }
        assert_eq!(Frame::of(&[]), Frame::IDENTITY);
        assert_eq!(Frame::of(&[DVec3::NAN]), Frame::IDENTITY);
        assert_eq!(Frame::of(&[DVec3::ONE, DVec3::ONE]), Frame::IDENTITY);
    }

    /// Grid values are the same bits whatever side of them the unsnapped value fell on: no
    /// `-0.0` (which `total_cmp`, and so the perturbation's order, tells from `+0.0`), and
    /// a value exactly half a step off rounds away from zero on both sides.
    #[test]
    fn the_snap_has_one_zero_and_is_odd_at_half_steps() {
        let step = (-GRID_BITS as f64).exp2();
        for v in [-0.0, -1e-300, -0.49 * step, 0.0, 1e-300, 0.49 * step] {
            assert_eq!(snap(v).to_bits(), 0.0f64.to_bits(), "{v:e}");
        }
        for k in [0.5, 1.5, 2.5, 1e6 + 0.5] {
            assert_eq!(snap(k * step), (k + 0.5) * step, "{k}");
            assert_eq!(snap(-k * step), -(k + 0.5) * step, "{k}");
        }
        // A point at the centre of a box, and one whose offset from it rounds to a hair
        // below: both land on +0.0.
        let f = Frame::of(&[DVec3::splat(-1.0), DVec3::splat(1.0)]);
        for p in [DVec3::ZERO, DVec3::splat(-1e-20)] {
            let w = f.to_work(p);
            assert!(
                w.to_array().iter().all(|x| x.to_bits() == 0),
                "{p} -> {w:?}"
            );
        }
    }

    /// A translation is exact on the coordinates it rounds to (`(x + t) - t` is what the
    /// moved copy holds, moved back): the moved copy and that rounded copy in place give the
    /// same working coordinates, every one, bit for bit. Centring on the box's midpoint
    /// `min / 2 + max / 2` did not: at 1e6 the midpoint rounds to the ulp there (half the
    /// time per axis), in place it does not, and every coordinate moved by that half-ulp.
    #[test]
    fn a_moved_copy_lands_on_the_grid_points_of_its_rounding_in_place() {
        let base: Vec<DVec3> = far()
            .iter()
            .map(|&p| (p - DVec3::new(1e6, 1e6, 0.0)) * 3.1)
            .collect();
        let shifts = [
            DVec3::new(1e6, 0.0, 0.0),
            DVec3::new(0.0, 1e6, 0.0),
            DVec3::new(0.0, 0.0, 1e6),
            DVec3::new(1e6, 1e6, 0.0),
            DVec3::new(1234567.89, -0.3, 42.0),
            DVec3::new(-3e7, 5e5, 1e9),
        ];
        for t in shifts {
            // Both ends of every axis's span moved: the midpoint's rounding differs.
            for stretch in [1.0, 1.0 + 2f64.powi(-40), 1.0 + 3.0 * 2f64.powi(-41)] {
                let pts: Vec<DVec3> = base.iter().map(|&p| p * stretch).collect();
                let moved: Vec<DVec3> = pts.iter().map(|&p| p + t).collect();
                let rounded: Vec<DVec3> = moved.iter().map(|&p| p - t).collect();
                let (f, g) = (Frame::of(&moved), Frame::of(&rounded));
                for (m, r) in moved.iter().zip(&rounded) {
                    assert_eq!(f.to_work(*m), g.to_work(*r), "moved by {t}");
                }
            }
        }
    }

    #[test]
    fn scaled_copies_land_on_the_same_grid_points() {
        let pts: Vec<DVec3> = far()
            .iter()
            .map(|&p| p - DVec3::new(1e6, 1e6, 0.0))
            .collect();
        let f = Frame::of(&pts);
        let work: Vec<DVec3> = pts.iter().map(|&p| f.to_work(p)).collect();
        // A power of two: exact, every point, and the way back too.
        let g = Frame::of(&pts.iter().map(|&p| p * 0.25).collect::<Vec<_>>());
        for (p, w) in pts.iter().zip(&work) {
            assert_eq!(g.to_work(*p * 0.25), *w);
            assert_eq!(g.to_user(*w), f.to_user(*w) * 0.25);
        }
        // 1e-3, 1e3, 0.3: the few ulps of difference vanish in the snap (a coordinate within
        // them of a half-step, about 2e-6 of them, would differ by one step).
        for s in [1e-3, 1e3, 0.3] {
            let scaled: Vec<DVec3> = pts.iter().map(|&p| p * s).collect();
            let g = Frame::of(&scaled);
            let same = scaled
                .iter()
                .zip(&work)
                .filter(|(p, w)| g.to_work(**p) == **w)
                .count();
            assert_eq!(same, pts.len(), "scale {s}");
        }
    }
}
