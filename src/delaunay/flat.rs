//! Point sets of fewer than 3 dimensions: buffering, then the first tetrahedra.
//!
//! Until four affinely independent points exist no tetrahedron can be positively oriented, so
//! points are stored (each gets its vertex id, duplicates are detected by their exact
//! coordinates) and a basis of affinely independent points is grown: a second distinct point,
//! a third not collinear with them (exact: the three axis-projected `orient2d` vanish iff the
//! points are collinear), a fourth with non-zero `orient3d`. The fourth builds one finite
//! tetrahedron and its four infinite neighbours, then every other buffered point is inserted
//! normally; that insertion reports every alive tetrahedron as created and every other finite
//! vertex as boundary, or as hidden when weights made it redundant (then the new vertex itself
//! may be hidden too).

use super::insert::in_conflict_weighted;
use super::tds::FACET;
use super::{Delaunay, Flat, Insertion, TetId, VertexId, INFINITE};
use crate::geom::power::WeightedPoint;
use crate::geom::predicates::{orient2d, orient3d, Sign};
use glam::DVec3;

/// True when `a`, `b`, `c` lie on one line (exact).
fn collinear(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let zero =
        |i: usize, j: usize| orient2d([a[i], a[j]], [b[i], b[j]], [c[i], c[j]]) == Sign::Zero;
    zero(0, 1) && zero(1, 2) && zero(2, 0)
}

impl Flat {
    /// Whether `p` is affinely independent of the basis so far.
    fn extends_basis(&self, points: &[DVec3], p: DVec3) -> bool {
        let b: Vec<DVec3> = self.basis.iter().map(|&v| points[v as usize]).collect();
        match b.len() {
            0 => true,
            // Not a duplicate, but maybe the same position with another weight.
            1 => p != b[0],
            2 => !collinear(b[0], b[1], p),
            _ => orient3d(b[0], b[1], b[2], p) != Sign::Zero,
        }
    }
}

impl Delaunay {
    /// Buffers `p` with weight `w` (already finite and normalised); builds the tetrahedra
    /// once possible.
    pub(super) fn insert_flat(
        &mut self,
        p: DVec3,
        w: f64,
        report: Option<&mut Insertion>,
    ) -> Result<VertexId, super::InsertError> {
        let Some(flat) = self.flat.as_mut() else {
            unreachable!("insert_flat is only called before the set is 3-dimensional")
        };
        let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits(), w.to_bits()];
        if let Some(&v) = flat.seen.get(&key) {
            return Err(super::InsertError::Duplicate(v));
        }
        let v = self.points.len() as VertexId;
        let independent = flat.extends_basis(&self.points, p);
        self.points.push(p);
        if !self.weights.is_empty() {
            self.weights.push(w);
        }
        self.vertex_tet.push(super::NO_TET);
        flat.seen.insert(key, v);
        if independent {
            flat.basis.push(v);
        }
        if flat.basis.len() == 4 {
            self.build_3d();
            if let Some(out) = report {
                self.report_everything(v, out);
            }
        } else if let Some(out) = report {
            out.vertex = v;
        }
        Ok(v)
    }

    /// The first tetrahedra from the basis, then every other buffered point.
    fn build_3d(&mut self) {
        let Some(flat) = self.flat.take() else { return };
        let [mut a, mut b, c, d] = [0, 1, 2, 3].map(|i| flat.basis[i]);
        let pos = |v: VertexId| self.points[v as usize];
        if orient3d(pos(a), pos(b), pos(c), pos(d)) == Sign::Negative {
            std::mem::swap(&mut a, &mut b);
        }
        let finite = [a, b, c, d];
        let mut tets: Vec<TetId> = vec![self.tds.create(finite)];
        for row in FACET {
            // `∞ f0 f1 f2` is an odd permutation of `f0 f1 f2 v_i`: with a point beyond the
            // outward facet in place of `∞` it is positively oriented.
            let f = row.map(|k| finite[k]);
            tets.push(self.tds.create([INFINITE, f[0], f[1], f[2]]));
        }
        self.link_by_faces(&tets);
        for &t in &tets {
            for u in self.tds.v(t) {
                self.vertex_tet[u as usize] = t;
            }
        }
        self.last = tets[0];
        let rest = (1..self.points.len() as VertexId).filter(|v| !finite.contains(v));
        for v in rest.collect::<Vec<_>>() {
            let mut rng = self.rng;
            let p = self.points[v as usize];
            let t = self.walk(p, self.last, &mut rng).unwrap_or_else(|t| t);
            self.rng = rng;
            if self.is_regular() {
                let e = WeightedPoint::new(p, self.weights[v as usize]);
                if !in_conflict_weighted(&self.tds, self.sites(), t, e) {
                    // Hidden: its power cell is empty (see `perturb`).
                    self.hidden += 1;
                    continue;
                }
            }
            self.insert_located(v, t, None);
        }
    }

    /// Links the faces of `tets` that have the same three vertices (brute force, tiny input).
    fn link_by_faces(&mut self, tets: &[TetId]) {
        let face = |tds: &super::tds::Tds, t: TetId, i: usize| {
            let mut f = tds.facet(t, i);
            f.sort_unstable();
            f
        };
        for (x, &s) in tets.iter().enumerate() {
            for &t in &tets[x + 1..] {
                for i in 0..4 {
                    for j in 0..4 {
                        if face(&self.tds, s, i) == face(&self.tds, t, j) {
                            self.tds.link(s, i, t, j);
                        }
                    }
                }
            }
        }
    }

    /// The report of the insertion that made the set 3-dimensional.
    fn report_everything(&self, v: VertexId, out: &mut Insertion) {
        out.vertex = v;
        // A heavier point buffered before, at the same position, may hide `v`.
        out.vertex_hidden = self.is_hidden(v);
        out.created.extend(self.tds.iter());
        for u in (1..self.points.len() as VertexId).filter(|&u| u != v) {
            if self.is_hidden(u) {
                out.hidden.push(u);
            } else {
                out.boundary.push(u);
            }
        }
    }
}
