//! Validators: the invariants of the tetrahedralization, and a brute-force Delaunay test.
//!
//! [`Delaunay::check`] verifies, in O(n) with exact predicates: neighbour symmetry (mirror
//! corners, shared faces), at most one infinite vertex per tetrahedron, positive orientation of
//! every finite tetrahedron, the orientation of every infinite one against its finite
//! neighbour (the hull is consistent with the infinite vertex), the local Delaunay property of
//! every facet with the same perturbed predicate as insertion (which, across facets between
//! infinite tetrahedra, is the convexity of the hull), `vertex_tet`, the counters, and the
//! Euler relation `V - E + F - T = 0` of the triangulated 3-sphere (infinite vertex included,
//! `F = 2T`). By the Delaunay lemma, local Delaunay everywhere implies global Delaunay;
//! [`Delaunay::check_brute_force`] tests the empty-circumsphere property directly.

use super::insert::in_conflict;
use super::perturb::orient_replacing;
use super::{Delaunay, TetId, VertexId, INFINITE, NO_TET};
use crate::geom::predicates::{orient3d, Sign};
use std::collections::HashSet;

impl Delaunay {
    /// Checks every invariant listed in the module doc; the error names the first violation.
    pub fn check(&self) -> Result<(), String> {
        if !self.is_3d() {
            return self.check_flat();
        }
        let mut alive = 0;
        let mut infinite = 0;
        let mut edges: HashSet<(VertexId, VertexId)> = HashSet::new();
        for t in self.tets() {
            alive += 1;
            let v = self.tet_vertices(t);
            if v.iter().filter(|&&u| u == INFINITE).count() > 1 {
                return Err(format!("tet {t} {v:?} has two infinite vertices"));
            }
            infinite += usize::from(v.contains(&INFINITE));
            for i in 0..4 {
                self.check_face(t, i)?;
                for j in i + 1..4 {
                    edges.insert((v[i].min(v[j]), v[i].max(v[j])));
                }
            }
            self.check_orientation(t)?;
        }
        if alive != self.tds.alive || infinite != self.tds.infinite {
            return Err(format!(
                "counters {} alive / {} infinite, found {alive} / {infinite}",
                self.tds.alive, self.tds.infinite
            ));
        }
        self.check_vertex_tets()?;
        let (v, e, t) = (self.points.len(), edges.len(), alive);
        if v + t != e {
            return Err(format!("Euler: V {v} - E {e} + F {} - T {t} != 0", 2 * t));
        }
        Ok(())
    }

    /// [`Delaunay::check`] plus the empty-circumsphere test of every tetrahedron against every
    /// vertex (O(n²): small inputs only).
    pub fn check_brute_force(&self) -> Result<(), String> {
        self.check()?;
        for t in self.tets() {
            let v = self.tet_vertices(t);
            for u in 1..self.points.len() as VertexId {
                if !v.contains(&u) && in_conflict(&self.tds, &self.points, t, self.position(u)) {
                    return Err(format!(
                        "vertex {u} is inside the circumsphere of tet {t} {v:?}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// Symmetry of face `i` of `t` and the local Delaunay property across it.
    fn check_face(&self, t: TetId, i: usize) -> Result<(), String> {
        let n = self.tds.neighbor(t, i);
        let j = self.mirror_index(t, i);
        if !self.is_alive(n) {
            return Err(format!("tet {t} face {i}: neighbour {n} is not alive"));
        }
        if self.tds.corner(n, j) != 4 * t + i as u32 {
            return Err(format!(
                "tet {t} face {i}: neighbour {n} face {j} does not point back"
            ));
        }
        let mut f = self.facet_vertices(t, i);
        let mut g = self.facet_vertices(n, j);
        f.sort_unstable();
        g.sort_unstable();
        if f != g {
            return Err(format!(
                "tet {t} face {i} {f:?} differs from tet {n} face {j} {g:?}"
            ));
        }
        let w = self.tet_vertices(n)[j];
        if w != INFINITE && in_conflict(&self.tds, &self.points, t, self.position(w)) {
            return Err(format!(
                "facet ({t}, {i}) is not locally Delaunay: vertex {w} of {n}"
            ));
        }
        Ok(())
    }

    /// Positive orientation of a finite `t`; an infinite `t` against its finite neighbour.
    fn check_orientation(&self, t: TetId) -> Result<(), String> {
        let v = self.tet_vertices(t);
        match self.tds.infinite_index(t) {
            None => {
                let [a, b, c, d] = self.tet_points(t);
                if orient3d(a, b, c, d) != Sign::Positive {
                    return Err(format!("finite tet {t} {v:?} is not positively oriented"));
                }
            }
            Some(k) => {
                let n = self.tds.neighbor(t, k);
                let w = self.tet_vertices(n)[self.mirror_index(t, k)];
                if w == INFINITE
                    || orient_replacing(self.tet_points(t), k, self.position(w)) != Sign::Negative
                {
                    return Err(format!(
                        "infinite tet {t} {v:?} is inconsistent with tet {n}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// Every finite vertex has an alive incident `vertex_tet`.
    fn check_vertex_tets(&self) -> Result<(), String> {
        for v in 1..self.points.len() as VertexId {
            let t = self.vertex_tet[v as usize];
            if t == NO_TET || !self.is_alive(t) || !self.tet_vertices(t).contains(&v) {
                return Err(format!(
                    "vertex {v}: vertex_tet {t} is not an alive incident tet"
                ));
            }
        }
        Ok(())
    }

    /// Before 3 dimensions: no tetrahedra at all.
    fn check_flat(&self) -> Result<(), String> {
        if self.tds.alive != 0 {
            return Err("tetrahedra exist before the set is 3-dimensional".into());
        }
        Ok(())
    }
}
