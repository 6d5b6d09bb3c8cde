//! Validators: the invariants of the tetrahedralization, and a brute-force Delaunay (regular)
//! test.
//!
//! [`Delaunay::check`] verifies, in O(n) with exact predicates: neighbour symmetry (mirror
//! corners, shared faces), at most one infinite vertex per tetrahedron, positive orientation of
//! every finite tetrahedron, the orientation of every infinite one against its finite
//! neighbour (the hull is consistent with the infinite vertex), the local Delaunay property of
//! every facet with the same perturbed predicate as insertion (which, across facets between
//! infinite tetrahedra, is the convexity of the hull), `vertex_tet`, the counters, and the
//! Euler relation `V - E + F - T = 0` of the triangulated 3-sphere (infinite vertex included,
//! hidden vertices not, `F = 2T`). By the Delaunay lemma, local Delaunay everywhere implies
//! global Delaunay; [`Delaunay::check_brute_force`] tests the empty-circumsphere property
//! directly.
//!
//! **Regular triangulations.** The same checks with the power test: the local condition
//! across a facet is *local regularity* (the opposite vertex has non-negative power to the
//! orthosphere, i.e. the lifted complex is locally convex there), which everywhere implies
//! that the lifted tetrahedra form the lower hull of the lifted vertices (the weighted
//! Delaunay lemma, Edelsbrunner–Shah 1996). Hidden vertices are then checked to be really
//! redundant: each is in no tetrahedron, and the tetrahedron containing it (located by a walk)
//! is not in conflict with it, so its lifted point lies on or above the lower hull and adding
//! it changes nothing. [`Delaunay::check_brute_force`] tests every vertex, hidden ones
//! included, against every tetrahedron's orthosphere (global regularity: no vertex has
//! negative power to any of them).

use super::insert::{in_conflict, in_conflict_weighted};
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
        // Which vertices are in a tetrahedron (only needed with hidden vertices).
        let mut in_tets = vec![
            false;
            if self.is_regular() {
                self.points.len()
            } else {
                0
            }
        ];
        for t in self.tets() {
            alive += 1;
            let v = self.tet_vertices(t);
            if self.is_regular() {
                if v.iter().any(|&u| u as usize >= self.points.len()) {
                    return Err(format!("tet {t} {v:?} has an unknown vertex"));
                }
                v.iter().for_each(|&u| in_tets[u as usize] = true);
            }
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
        self.check_vertex_tets(&in_tets)?;
        let (v, e, t) = (self.points.len() - self.hidden, edges.len(), alive);
        if v + t != e {
            return Err(format!("Euler: V {v} - E {e} + F {} - T {t} != 0", 2 * t));
        }
        Ok(())
    }

    /// [`Delaunay::check`] plus the empty-circumsphere (empty-orthosphere) test of every
    /// tetrahedron against every vertex, hidden ones included (O(n²): small inputs only).
    pub fn check_brute_force(&self) -> Result<(), String> {
        self.check()?;
        for t in self.tets() {
            let v = self.tet_vertices(t);
            for u in 1..self.points.len() as VertexId {
                if !v.contains(&u) && self.conflicts_vertex(t, u) {
                    return Err(format!(
                        "vertex {u} is inside the circumsphere (negative power to the \
                         orthosphere) of tet {t} {v:?}"
                    ));
                }
            }
        }
        Ok(())
    }

    /// Does the (weighted) vertex `u` conflict with `t`?
    #[inline(always)]
    fn conflicts_vertex(&self, t: TetId, u: VertexId) -> bool {
        if self.is_regular() {
            self.conflicts_weighted_vertex(t, u)
        } else {
            in_conflict(&self.tds, &self.points, t, self.position(u))
        }
    }

    /// The regular case of [`Delaunay::conflicts_vertex`], out of line so that the Delaunay
    /// check keeps its code.
    #[inline(never)]
    fn conflicts_weighted_vertex(&self, t: TetId, u: VertexId) -> bool {
        in_conflict_weighted(&self.tds, self.sites(), t, self.weighted_point(u))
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
        if w != INFINITE && self.conflicts_vertex(t, w) {
            return Err(format!(
                "facet ({t}, {i}) is not locally Delaunay (regular): vertex {w} of {n}"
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

    /// Every finite vertex has an alive incident `vertex_tet`, except the hidden ones, which
    /// are in no tetrahedron (`in_tets`), only in a regular triangulation, counted, and
    /// redundant (see the module doc).
    fn check_vertex_tets(&self, in_tets: &[bool]) -> Result<(), String> {
        let mut hidden = 0;
        for v in 1..self.points.len() as VertexId {
            let t = self.vertex_tet[v as usize];
            if t == NO_TET {
                if !self.is_regular() {
                    return Err(format!("vertex {v} is hidden without weights"));
                }
                if in_tets[v as usize] {
                    return Err(format!("hidden vertex {v} is a vertex of a tetrahedron"));
                }
                let s = self.locate(self.position(v), None);
                if s == NO_TET || self.conflicts_vertex(s, v) {
                    return Err(format!(
                        "hidden vertex {v} is not redundant: it conflicts with tet {s}"
                    ));
                }
                hidden += 1;
                continue;
            }
            if !self.is_alive(t) || !self.tet_vertices(t).contains(&v) {
                return Err(format!(
                    "vertex {v}: vertex_tet {t} is not an alive incident tet"
                ));
            }
        }
        if hidden != self.hidden {
            return Err(format!(
                "{hidden} hidden vertices, the counter says {}",
                self.hidden
            ));
        }
        if self.is_regular() && self.weights.len() != self.points.len() {
            return Err(format!(
                "{} weights for {} vertices",
                self.weights.len(),
                self.points.len()
            ));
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
