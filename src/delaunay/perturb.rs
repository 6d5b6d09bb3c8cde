//! Symbolic perturbation of the in-sphere predicate, so that every input has a unique
//! tetrahedralization with non-flat tetrahedra.
//!
//! The scheme is the one of Devillers and Teillaud, *Perturbations for Delaunay and weighted
//! Delaunay 3D triangulations* (CGAL's `side_of_oriented_sphere` with perturbation): each point
//! `p` is lifted to `|p|² + ε_p` with infinitesimal `ε_p > 0`, where `ε_p ≫ ε_q` whenever `p`
//! comes after `q` in the lexicographic `(x, y, z)` order. When the exact in-sphere determinant
//! of `a b c d e` is zero, the perturbed sign is the sign of the first non-zero derivative with
//! respect to the lifts, taken from the lexicographically largest point down:
//!
//! * `∂/∂ε_e = -orient3d(a, b, c, d)` (the query lifted up moves outside), and
//! * `∂/∂ε_x = orient3d` of `a b c d` with `x` replaced by `e`, for `x` among `a b c d`
//!   (the in-sphere determinant is alternating in its five points).
//!
//! Positions are never perturbed, only lifts, which makes the triangulation the regular
//! triangulation of the points with infinitesimal weights: its tetrahedra are lower facets of
//! the lifted hull and so never flat, whatever the degeneracy (lattices, cospherical points,
//! cube corners). The order is lexicographic rather than by insertion, so the result does not
//! depend on the insertion order: a bulk build and a one-by-one build give the same tets.
//!
//! **Weights.** A regular triangulation lifts `p` to `|p|² − w_p + ε_p`: the same
//! infinitesimals, so the derivatives above, which do not involve the lifts' values, are the
//! same; `geom::power::power_test_perturbed` ([`power_perturbed`]) is the exact power test
//! followed by the same tie-break (`lifted_tie`), and with all weights 0 it is
//! [`insphere_perturbed`]. At one position with two weights the exact test is never zero (the
//! heavier point conflicts); equal position and weight is a duplicate.
//!
//! A tetrahedron with the infinite vertex `∞` stands for the half-space beyond its hull facet.
//! `p` conflicts with it when `p` is strictly beyond the facet's plane; when `p` is on that
//! plane the decision is the one of the finite tetrahedron across the facet (its sphere meets
//! the plane in the facet's circumcircle, and the perturbation above restricted to the plane
//! does not depend on the fourth vertex), as geogram and CGAL do.

pub use crate::geom::power::power_test_perturbed as power_perturbed;
use crate::geom::predicates::{insphere_filtered, lifted_tie, orient3d_filtered, Sign};
use glam::DVec3;

/// Perturbed in-sphere test of `e` against the positively oriented tetrahedron `t`:
/// `Positive` inside, `Negative` outside; `Zero` only for repeated points.
#[inline(always)]
pub fn insphere_perturbed(t: [DVec3; 4], e: DVec3) -> Sign {
    let s = insphere_filtered(t[0], t[1], t[2], t[3], e);
    if s != Sign::Zero {
        return s;
    }
    lifted_tie(t, e)
}

/// Orientation of `t` with its vertex `k` replaced by `p` (`Negative` when `p` is strictly on
/// the other side of the facet opposite `k` than vertex `k` is).
#[inline]
pub fn orient_replacing(t: [DVec3; 4], k: usize, p: DVec3) -> Sign {
    let mut q = t;
    q[k] = p;
    orient3d_filtered(q[0], q[1], q[2], q[3])
}
