//! Topology of the tetrahedralization: who is whose neighbour, nothing about positions.
//!
//! A tetrahedron is a slot holding four vertex ids and four *corners*. The corner of a
//! neighbour is `4 * tet + face`: the neighbour's id together with the index of the shared face
//! in the neighbour (its mirror index), so that walking across a face and back needs no search,
//! as in geogram's `Delaunay_3d`. Neighbour `i` is opposite vertex `i`. Dead slots are kept in a
//! free list and reused by later insertions; a dead slot has `DEAD` as its first vertex.
//!
//! Local facet table: the facet opposite vertex `i` is `FACET[i]`, ordered so that for a
//! positively oriented tetrahedron its normal `(b - a) × (c - a)` points away from vertex `i`
//! (each row together with `i` is an even permutation of `0 1 2 3`).

use super::{TetId, VertexId, INFINITE};

/// Marks a dead slot (its first vertex).
pub(crate) const DEAD: VertexId = u32::MAX;

/// The facet opposite vertex `i`, outward oriented (see the module doc).
pub(crate) const FACET: [[usize; 3]; 4] = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]];

/// Tetrahedra as vertex quadruples and neighbour corners.
#[derive(Clone, Debug, Default)]
pub(crate) struct Tds {
    /// Vertex ids per slot; `[DEAD, ..]` for a free slot.
    pub verts: Vec<[VertexId; 4]>,
    /// Neighbour corners per slot (`4 * tet + mirror face`).
    pub adj: Vec<[u32; 4]>,
    /// Free slots, reused last-in first-out.
    free: Vec<TetId>,
    /// Alive slots.
    pub alive: usize,
    /// Alive slots having the infinite vertex.
    pub infinite: usize,
}

impl Tds {
    /// Room for about `tets` tetrahedra.
    pub fn with_capacity(tets: usize) -> Tds {
        Tds {
            verts: Vec::with_capacity(tets),
            adj: Vec::with_capacity(tets),
            ..Tds::default()
        }
    }

    /// A slot for a new tetrahedron with vertices `v`; its neighbours are unset.
    #[inline]
    pub fn create(&mut self, v: [VertexId; 4]) -> TetId {
        self.alive += 1;
        if v.contains(&INFINITE) {
            self.infinite += 1;
        }
        match self.free.pop() {
            Some(t) => {
                self.verts[t as usize] = v;
                t
            }
            None => {
                self.verts.push(v);
                self.adj.push([u32::MAX; 4]);
                (self.verts.len() - 1) as TetId
            }
        }
    }

    /// Frees slot `t`.
    #[inline]
    pub fn kill(&mut self, t: TetId) {
        let v = &mut self.verts[t as usize];
        self.alive -= 1;
        if v.contains(&INFINITE) {
            self.infinite -= 1;
        }
        v[0] = DEAD;
        self.free.push(t);
    }

    /// True when `t` is a slot in use.
    #[inline]
    pub fn is_alive(&self, t: TetId) -> bool {
        self.verts.get(t as usize).is_some_and(|v| v[0] != DEAD)
    }

    /// Neighbour of `t` opposite vertex `i`.
    #[inline]
    pub fn neighbor(&self, t: TetId, i: usize) -> TetId {
        self.adj[t as usize][i] >> 2
    }

    /// Corner (`4 * tet + face`) across face `i` of `t`.
    #[inline]
    pub fn corner(&self, t: TetId, i: usize) -> u32 {
        self.adj[t as usize][i]
    }

    /// Makes face `i` of `t` and face `j` of `n` neighbours of each other.
    #[inline]
    pub fn link(&mut self, t: TetId, i: usize, n: TetId, j: usize) {
        self.adj[t as usize][i] = 4 * n + j as u32;
        self.adj[n as usize][j] = 4 * t + i as u32;
    }

    /// Index of `v` in `t` (`None` when `v` is not a vertex of `t`).
    #[inline]
    pub fn index_of(&self, t: TetId, v: VertexId) -> Option<usize> {
        self.verts[t as usize].iter().position(|&w| w == v)
    }

    /// Index of the infinite vertex in `t`, if any.
    #[inline]
    pub fn infinite_index(&self, t: TetId) -> Option<usize> {
        self.index_of(t, INFINITE)
    }

    /// The facet of `t` opposite vertex `i`, outward oriented.
    #[inline]
    pub fn facet(&self, t: TetId, i: usize) -> [VertexId; 3] {
        let v = self.verts[t as usize];
        FACET[i].map(|k| v[k])
    }

    /// Alive slots in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = TetId> + '_ {
        self.verts
            .iter()
            .enumerate()
            .filter(|(_, v)| v[0] != DEAD)
            .map(|(t, _)| t as TetId)
    }
}

/// Parity of the permutation `p` of `0 1 2 3`: true when even.
pub(crate) fn is_even_permutation(p: [usize; 4]) -> bool {
    let mut inversions = 0;
    for i in 0..4 {
        for j in i + 1..4 {
            if p[i] > p[j] {
                inversions += 1;
            }
        }
    }
    inversions % 2 == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn facet_rows_are_even_with_their_vertex() {
        for (i, f) in FACET.iter().enumerate() {
            assert!(is_even_permutation([f[0], f[1], f[2], i]));
        }
    }
}
