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
//!
//! Memory: a slot is one 32-byte record (vertices and corners together, aligned so that a
//! slot never straddles a cache line), because insertion is bound by memory latency: the
//! cavity search reads both halves of every tetrahedron it meets. During a cavity search the
//! top bit of the fourth vertex (`CAVITY_BIT`) marks the tetrahedra already taken; vertex ids
//! stay below 2^31.

use super::{TetId, VertexId, INFINITE};

/// Marks a dead slot (its first vertex).
pub(crate) const DEAD: VertexId = u32::MAX;

/// The facet opposite vertex `i`, outward oriented (see the module doc).
pub(crate) const FACET: [[usize; 3]; 4] = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]];

/// Marks a tetrahedron of the current cavity (top bit of its fourth vertex).
pub(crate) const CAVITY_BIT: u32 = 1 << 31;

/// One slot: vertex ids (`[DEAD, ..]` when free) and neighbour corners.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
pub(crate) struct Slot {
    /// Vertex ids.
    pub v: [VertexId; 4],
    /// Neighbour corners (`4 * tet + mirror face`).
    pub a: [u32; 4],
}

/// Tetrahedra as vertex quadruples and neighbour corners.
#[derive(Clone, Debug, Default)]
pub(crate) struct Tds {
    /// The slots.
    pub slots: Vec<Slot>,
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
            slots: Vec::with_capacity(tets),
            ..Tds::default()
        }
    }

    /// Vertices of slot `t`.
    #[inline]
    pub fn v(&self, t: TetId) -> [VertexId; 4] {
        self.slots[t as usize].v
    }

    /// Neighbour corners of slot `t`.
    #[inline]
    pub fn adj_of(&self, t: TetId) -> [u32; 4] {
        self.slots[t as usize].a
    }

    /// Marks `t` as a cavity tetrahedron (cleared when the slot is reused).
    #[inline]
    pub fn mark_cavity(&mut self, t: TetId) {
        self.slots[t as usize].v[3] |= CAVITY_BIT;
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
                self.slots[t as usize].v = v;
                t
            }
            None => {
                self.slots.push(Slot {
                    v,
                    a: [u32::MAX; 4],
                });
                (self.slots.len() - 1) as TetId
            }
        }
    }

    /// Frees slot `t`.
    #[inline]
    pub fn kill(&mut self, t: TetId) {
        let v = &mut self.slots[t as usize].v;
        v[3] &= !CAVITY_BIT;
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
        self.slots.get(t as usize).is_some_and(|s| s.v[0] != DEAD)
    }

    /// Neighbour of `t` opposite vertex `i`.
    #[inline]
    pub fn neighbor(&self, t: TetId, i: usize) -> TetId {
        self.slots[t as usize].a[i] >> 2
    }

    /// Corner (`4 * tet + face`) across face `i` of `t`.
    #[inline]
    pub fn corner(&self, t: TetId, i: usize) -> u32 {
        self.slots[t as usize].a[i]
    }

    /// Makes face `i` of `t` and face `j` of `n` neighbours of each other.
    #[inline]
    pub fn link(&mut self, t: TetId, i: usize, n: TetId, j: usize) {
        self.slots[t as usize].a[i] = 4 * n + j as u32;
        self.slots[n as usize].a[j] = 4 * t + i as u32;
    }

    /// Index of `v` in `t` (`None` when `v` is not a vertex of `t`).
    #[inline]
    pub fn index_of(&self, t: TetId, v: VertexId) -> Option<usize> {
        self.slots[t as usize].v.iter().position(|&w| w == v)
    }

    /// Index of the infinite vertex in `t`, if any.
    #[inline]
    pub fn infinite_index(&self, t: TetId) -> Option<usize> {
        self.index_of(t, INFINITE)
    }

    /// The facet of `t` opposite vertex `i`, outward oriented.
    #[inline]
    pub fn facet(&self, t: TetId, i: usize) -> [VertexId; 3] {
        let v = self.slots[t as usize].v;
        FACET[i].map(|k| v[k])
    }

    /// Alive slots in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = TetId> + '_ {
        self.slots
            .iter()
            .enumerate()
            .filter(|(_, s)| s.v[0] != DEAD)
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
