//! Work queues, one per test class (CGAL Mesh_3's refinement levels), popped in a per-phase
//! order.
//!
//! Every test of the paper is a function of one sample's Voronoi cell and of the restricted
//! facets around it, and an insertion changes exactly the cells of the new sample and of the
//! samples on the boundary of its cavity. So the queues hold samples: after each insertion those
//! are pushed to every queue (a sample already queued is not queued twice), and popping takes
//! the front of the first non-empty queue in the phase's order ([`MANIFOLD`], [`TOPOLOGY`],
//! [`GEOMETRY`]). A sample that passes a test leaves that queue until its cell changes again;
//! nothing is ever rescanned.
//!
//! **Order of GeomRecov.** MfldRecov and TopoRecov run VEdge, Disk, FCycle, VCell, the order of
//! Dey–Li–Ray (section 6). In GeomRecov the cell-clipping tests FCycle and VCell are served
//! *after* the geometry criteria: they are the expensive ones (each clips `G ∩ V_q` against the
//! BVH), an insertion changes about fifteen cells, and most of them change again before the
//! geometry queue drains. Served last, a cell is clipped about once, in its final state, instead
//! of after every insertion around it. The guarantee is the paper's because a phase ends only
//! when every one of its queues is empty: the final state passes every test, whatever order the
//! tests ran in (`refine::verify` checks it from scratch). VEdge and Disk stay first: they read
//! only the dual table, and the geometry test's inserted point `dual(t) ∩ G` is only meaningful
//! on a manifold umbrella.
//!
//! A sample's VEdge, Disk and geometry tests read the same umbrella, so the driver serves them
//! in one visit ([`Queues::remove`] takes the sample out of the later queues it runs).

use crate::delaunay::VertexId;
use std::collections::VecDeque;

/// The tests, in priority order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Test {
    /// A Voronoi edge meets G tangentially or at least twice.
    VEdge = 0,
    /// The umbrella is not a disk.
    Disk = 1,
    /// A Voronoi facet meets G in a cycle.
    FCycle = 2,
    /// `G ∩ V_q` has Euler characteristic other than 1.
    VCell = 3,
    /// GeomRecov: radius-edge, pole ratio, size cap.
    Geometry = 4,
}

impl Test {
    /// All tests in priority order.
    pub const ALL: [Test; 5] = [
        Test::VEdge,
        Test::Disk,
        Test::FCycle,
        Test::VCell,
        Test::Geometry,
    ];

    /// True for the tests that read only the umbrella of the sample (the dual table), not a
    /// clip of its cell.
    pub fn reads_umbrella(self) -> bool {
        matches!(self, Test::VEdge | Test::Disk | Test::Geometry)
    }

    /// The paper's name of the test.
    pub fn name(self) -> &'static str {
        match self {
            Test::VEdge => "VEdge",
            Test::Disk => "Disk",
            Test::FCycle => "FCycle",
            Test::VCell => "VCell",
            Test::Geometry => "GeomRecov",
        }
    }
}

/// MfldRecov's order.
pub const MANIFOLD: &[Test] = &[Test::VEdge, Test::Disk];
/// TopoRecov's order.
pub const TOPOLOGY: &[Test] = &[Test::VEdge, Test::Disk, Test::FCycle, Test::VCell];
/// GeomRecov's order: the cell clips last (see the module docs).
pub const GEOMETRY: &[Test] = &[
    Test::VEdge,
    Test::Disk,
    Test::Geometry,
    Test::FCycle,
    Test::VCell,
];

/// One FIFO per test with membership flags; an entry whose flag was cleared by
/// [`Queues::remove`] is skipped when it reaches the front.
#[derive(Debug, Default)]
pub struct Queues {
    queues: [VecDeque<VertexId>; 5],
    queued: Vec<u8>,
}

impl Queues {
    /// Pushes `v` to every queue it is not already in.
    pub fn push_all(&mut self, v: VertexId) {
        for t in Test::ALL {
            self.push(t, v);
        }
    }

    /// Pushes `v` to `t`'s queue unless it is already there.
    pub fn push(&mut self, t: Test, v: VertexId) {
        let i = v as usize;
        if self.queued.len() <= i {
            self.queued.resize(i + 1, 0);
        }
        let bit = 1u8 << t as u8;
        if self.queued[i] & bit == 0 {
            self.queued[i] |= bit;
            self.queues[t as usize].push_back(v);
        }
    }

    /// Pops the front of the first non-empty queue in `order`.
    pub fn pop(&mut self, order: &[Test]) -> Option<(Test, VertexId)> {
        for &t in order {
            let bit = 1u8 << t as u8;
            while let Some(v) = self.queues[t as usize].pop_front() {
                if self.queued[v as usize] & bit != 0 {
                    self.queued[v as usize] &= !bit;
                    return Some((t, v));
                }
            }
        }
        None
    }

    /// Takes `v` out of `t`'s queue; true when it was queued there.
    pub fn remove(&mut self, t: Test, v: VertexId) -> bool {
        let bit = 1u8 << t as u8;
        match self.queued.get_mut(v as usize) {
            Some(flags) if *flags & bit != 0 => {
                *flags &= !bit;
                true
            }
            _ => false,
        }
    }

    /// Appends to `out` the samples queued for `t`, front first, among the first `scan`
    /// entries of its queue.
    pub fn queued(&self, t: Test, scan: usize, out: &mut Vec<VertexId>) {
        let bit = 1u8 << t as u8;
        out.extend(
            self.queues[t as usize]
                .iter()
                .take(scan)
                .filter(|&&v| self.queued[v as usize] & bit != 0),
        );
    }

    /// True when `v` is queued for `t`.
    pub fn contains(&self, t: Test, v: VertexId) -> bool {
        self.queued
            .get(v as usize)
            .is_some_and(|f| f & (1u8 << t as u8) != 0)
    }

    /// True when no sample is queued for any test in `order`.
    pub fn is_empty(&self, order: &[Test]) -> bool {
        let mask = order.iter().fold(0u8, |m, &t| m | 1u8 << t as u8);
        self.queued.iter().all(|f| f & mask == 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn priority_and_dedup() {
        let mut q = Queues::default();
        q.push_all(3);
        q.push_all(5);
        q.push_all(3);
        assert_eq!(q.pop(MANIFOLD), Some((Test::VEdge, 3)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::VEdge, 5)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::Disk, 3)));
        q.push_all(3);
        assert_eq!(q.pop(MANIFOLD), Some((Test::VEdge, 3)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::Disk, 5)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::Disk, 3)));
        assert!(q.is_empty(MANIFOLD) && !q.is_empty(GEOMETRY));
        assert_eq!(q.pop(TOPOLOGY), Some((Test::FCycle, 3)));
    }

    #[test]
    fn geometry_order_serves_cell_clips_last() {
        let mut q = Queues::default();
        q.push_all(7);
        assert_eq!(q.pop(GEOMETRY), Some((Test::VEdge, 7)));
        assert_eq!(q.pop(GEOMETRY), Some((Test::Disk, 7)));
        assert_eq!(q.pop(GEOMETRY), Some((Test::Geometry, 7)));
        assert_eq!(q.pop(GEOMETRY), Some((Test::FCycle, 7)));
        assert_eq!(q.pop(GEOMETRY), Some((Test::VCell, 7)));
        assert_eq!(q.pop(GEOMETRY), None);
    }

    #[test]
    fn removed_entries_are_skipped_and_requeueable() {
        let mut q = Queues::default();
        q.push_all(1);
        q.push_all(2);
        assert!(q.remove(Test::VEdge, 1));
        assert!(!q.remove(Test::VEdge, 1));
        assert!(!q.contains(Test::VEdge, 1) && q.contains(Test::Disk, 1));
        assert_eq!(q.pop(MANIFOLD), Some((Test::VEdge, 2)));
        q.push_all(1);
        assert_eq!(q.pop(MANIFOLD), Some((Test::VEdge, 1)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::Disk, 1)));
        assert_eq!(q.pop(MANIFOLD), Some((Test::Disk, 2)));
        assert_eq!(q.pop(MANIFOLD), None);
        assert!(q.is_empty(MANIFOLD) && !q.is_empty(GEOMETRY));
        let mut listed = Vec::new();
        q.push_all(4);
        q.queued(Test::FCycle, 10, &mut listed);
        assert_eq!(listed, [1, 2, 4]);
        assert!(q.remove(Test::FCycle, 2));
        listed.clear();
        q.queued(Test::FCycle, 10, &mut listed);
        assert_eq!(listed, [1, 4]);
    }
}
