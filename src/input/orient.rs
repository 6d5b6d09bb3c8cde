//! Consistent orientation of a triangle soup, then outward orientation per component.
//!
//! Two triangles sharing a manifold edge are consistently oriented when they traverse it in
//! opposite directions. A breadth-first search from a seed triangle fixes, for every triangle
//! it reaches, whether it must be flipped to agree with the seed; reaching an already decided
//! triangle with the opposite demand proves the piece non-orientable (it contains a Möbius
//! strip). Afterwards each component whose signed volume `Σ a · (b × c) / 6` is negative is
//! flipped as a whole, so that normals point out of the region it bounds (the convention of
//! `Surface`); nested shells are separate components and each gets a positive volume.

use super::topology::Topology;
use crate::geom::DVec3;
use std::collections::VecDeque;

/// What orientation found and did.
#[derive(Debug, Default)]
pub struct Orientation {
    /// For each triangle, whether it must be reversed.
    pub flip: Vec<bool>,
    /// For each non-orientable piece, a triangle at which the contradiction was found.
    pub conflicts: Vec<u32>,
}

/// Decides the flips for `triangles` (see the module docs). Only manifold edges link
/// triangles; pieces joined through non-manifold edges are oriented independently.
pub fn orient(positions: &[DVec3], triangles: &[[u32; 3]], topo: &Topology) -> Orientation {
    let mut flip = vec![false; triangles.len()];
    let conflicts = make_consistent(triangles, topo, &mut flip);
    flip_inside_out_components(positions, triangles, topo, &mut flip);
    Orientation { flip, conflicts }
}

/// Breadth-first flipping over manifold edges; returns a triangle per contradiction found.
fn make_consistent(triangles: &[[u32; 3]], topo: &Topology, flip: &mut [bool]) -> Vec<u32> {
    // Neighbour across each triangle side through a manifold edge, or u32::MAX.
    let mut across = vec![[u32::MAX; 3]; triangles.len()];
    for e in 0..topo.edges.len() {
        if let &[u0, u1] = topo.uses_of(e) {
            across[u0.triangle as usize][u0.slot as usize] = u1.triangle;
            across[u1.triangle as usize][u1.slot as usize] = u0.triangle;
        }
    }
    let mut decided = vec![false; triangles.len()];
    let mut conflicts = Vec::new();
    let mut queue = VecDeque::new();
    for seed in 0..triangles.len() {
        if decided[seed] {
            continue;
        }
        decided[seed] = true;
        queue.push_back(seed);
        let mut conflict = None;
        while let Some(t) = queue.pop_front() {
            for (slot, &n) in across[t].iter().enumerate() {
                if n == u32::MAX {
                    continue;
                }
                let n = n as usize;
                let want = flip[t] ^ same_direction(triangles[t], slot, triangles[n]);
                if !decided[n] {
                    decided[n] = true;
                    flip[n] = want;
                    queue.push_back(n);
                } else if flip[n] != want && conflict.is_none() {
                    conflict = Some(n as u32);
                }
            }
        }
        conflicts.extend(conflict);
    }
    conflicts
}

/// True when `other` traverses the edge `t[slot] → t[slot + 1]` in the same direction as `t`.
fn same_direction(t: [u32; 3], slot: usize, other: [u32; 3]) -> bool {
    let (a, b) = (t[slot], t[(slot + 1) % 3]);
    (0..3).any(|k| other[k] == a && other[(k + 1) % 3] == b)
}

/// Reverses every component whose signed volume (with the flips so far) is negative.
fn flip_inside_out_components(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    topo: &Topology,
    flip: &mut [bool],
) {
    let mut volume6 = vec![0.0f64; topo.component_count];
    let mut origin = vec![None; topo.component_count];
    for (t, &[a, b, c]) in triangles.iter().enumerate() {
        let comp = topo.triangle_component[t] as usize;
        // Volumes relative to a point of the component stay accurate far from the origin.
        let o = *origin[comp].get_or_insert(positions[a as usize]);
        let (pa, pb, pc) = (
            positions[a as usize] - o,
            positions[b as usize] - o,
            positions[c as usize] - o,
        );
        let v = pa.dot(pb.cross(pc));
        volume6[comp] += if flip[t] { -v } else { v };
    }
    for (t, f) in flip.iter_mut().enumerate() {
        if volume6[topo.triangle_component[t] as usize] < 0.0 {
            *f = !*f;
        }
    }
}
