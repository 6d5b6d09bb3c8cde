//! The power diagram dual to the regular triangulation: orthocentres.
//!
//! The power diagram of weighted points cuts space into power cells, `x` in the cell of
//! `(p, w)` when its power `|x − p|² − w` is smallest; it is dual to the regular triangulation
//! as the Voronoi diagram is to the Delaunay one (weight 0 everywhere: the same diagram). The
//! vertex of the power diagram dual to a tetrahedron `abcd` is its *orthocentre*: the centre
//! `c` of the orthosphere, the sphere orthogonal to the four weighted spheres, where the
//! four powers are equal. Subtracting the equation of `a` from the others makes it linear:
//! with `u = b − a`, `v = c − a`, `w = d − a` and `(c − a)` unknown,
//!
//! ```text
//! 2 u · (c − a) = |u|² − (w_b − w_a)    (and likewise for v, w),
//! c = a + (r_u (v × w) + r_v (w × u) + r_w (u × v)) / (2 u · (v × w)),   r_u = |u|² − (w_b − w_a),
//! ```
//!
//! the circumcentre formula of `geom::construct::tet_circumcenter` with each `|u|²` lowered by
//! the weight difference: with weights 0 it is the circumcentre, bit for bit. The orthosphere's
//! squared radius is the common power, `|c − a|² − w_a`. Like circumcentres, orthocentres are
//! floating-point constructions, never decisions, and the vertices are taken in lexicographic
//! order so that one tetrahedron gives one rounded centre whatever its vertex order.

use super::{Delaunay, TetId};
use crate::geom::power::WeightedPoint;
use crate::geom::predicates::lex;
use glam::DVec3;

/// Orthocentre of the weighted tetrahedron `abcd` (the centre of the sphere orthogonal to the
/// four weighted spheres: the power-diagram vertex); non-finite when it is flat.
#[inline]
pub fn tet_orthocenter(
    a: WeightedPoint,
    b: WeightedPoint,
    c: WeightedPoint,
    d: WeightedPoint,
) -> DVec3 {
    let o = a.position;
    let (u, v, w) = (b.position - o, c.position - o, d.position - o);
    let den = 2.0 * u.dot(v.cross(w));
    let ru = u.length_squared() - (b.weight - a.weight);
    let rv = v.length_squared() - (c.weight - a.weight);
    let rw = w.length_squared() - (d.weight - a.weight);
    o + (ru * v.cross(w) + rv * w.cross(u) + rw * u.cross(v)) / den
}

impl Delaunay {
    /// Orthocentre of the finite tetrahedron `t` (`DVec3::INFINITY` for an infinite one): the
    /// power-diagram vertex dual to `t`, equal to [`Delaunay::circumcenter`] when its weights
    /// are 0.
    pub fn orthocenter(&self, t: TetId) -> DVec3 {
        if self.is_infinite(t) {
            return DVec3::INFINITY;
        }
        let mut p = self.tet_vertices(t).map(|v| self.weighted_point(v));
        // The same sorting network as `circumcenter`, so that the rounding is the same.
        for (i, j) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
            if lex(p[j].position, p[i].position).is_lt() {
                p.swap(i, j);
            }
        }
        tet_orthocenter(p[0], p[1], p[2], p[3])
    }

    /// The vertex of the diagram dual to the finite tetrahedron `t` that the refinement
    /// reads: the orthocentre once the triangulation is regular, else the circumcentre (the
    /// same bits at weight 0: an unweighted run computes exactly what it did before weights).
    #[inline]
    pub fn dual_center(&self, t: TetId) -> DVec3 {
        match self.is_regular() {
            true => self.orthocenter(t),
            false => self.circumcenter(t),
        }
    }

    /// Squared radius of the orthosphere of the finite tetrahedron `t` (the power of its
    /// orthocentre to each of its vertices; negative when the weights are large enough that
    /// no real sphere is orthogonal to all four), `f64::INFINITY` for an infinite one.
    pub fn orthoradius_squared(&self, t: TetId) -> f64 {
        if self.is_infinite(t) {
            return f64::INFINITY;
        }
        let c = self.orthocenter(t);
        let v = self.tet_vertices(t);
        let a = self.weighted_point(v[0]);
        a.power(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::construct::tet_circumcenter;

    /// Equal powers at the orthocentre; the circumcentre, bit for bit, without weights.
    #[test]
    fn orthocentres_have_equal_powers() {
        let p = [
            DVec3::new(0.1, 0.0, 0.0),
            DVec3::new(1.0, 0.2, 0.0),
            DVec3::new(0.0, 1.0, 0.3),
            DVec3::new(0.2, 0.1, 1.0),
        ];
        let w = [0.3, 0.05, 0.2, 0.0];
        let q: Vec<WeightedPoint> = (0..4).map(|i| WeightedPoint::new(p[i], w[i])).collect();
        let c = tet_orthocenter(q[0], q[1], q[2], q[3]);
        let powers: Vec<f64> = q.iter().map(|x| x.power(c)).collect();
        for x in &powers {
            assert!((x - powers[0]).abs() < 1e-12, "{powers:?}");
        }
        let z = p.map(WeightedPoint::unweighted);
        assert_eq!(
            tet_orthocenter(z[0], z[1], z[2], z[3]),
            tet_circumcenter(p[0], p[1], p[2], p[3])
        );
    }
}
