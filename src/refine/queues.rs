//! Work queues, one per test class, highest class first (CGAL Mesh_3's refinement levels).
//!
//! Every test of the paper is a function of one sample's Voronoi cell and of the restricted
//! facets around it, and an insertion changes exactly the cells of the new sample and of the
//! samples on the boundary of its cavity. So the queues hold samples: after each insertion those
//! are pushed to every queue (a sample already queued is not queued twice), and popping takes
//! the front of the highest non-empty queue among the active ones — VEdge, then Disk, then
//! FCycle, then VCell, then the geometry criteria, the order the termination proof of Dey–Li–Ray
//! (section 6) relies on. A sample that passes a test leaves that queue until its cell changes
//! again; nothing is ever rescanned.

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

/// One FIFO per test with membership flags.
#[derive(Debug, Default)]
pub struct Queues {
    queues: [VecDeque<VertexId>; 5],
    queued: Vec<u8>,
}

impl Queues {
    /// Pushes `v` to every queue it is not already in.
    pub fn push_all(&mut self, v: VertexId) {
        let i = v as usize;
        if self.queued.len() <= i {
            self.queued.resize(i + 1, 0);
        }
        for t in Test::ALL {
            let bit = 1u8 << t as u8;
            if self.queued[i] & bit == 0 {
                self.queued[i] |= bit;
                self.queues[t as usize].push_back(v);
            }
        }
    }

    /// Pops the front of the highest-priority non-empty queue among the first `active` tests.
    pub fn pop(&mut self, active: usize) -> Option<(Test, VertexId)> {
        for t in &Test::ALL[..active] {
            if let Some(v) = self.queues[*t as usize].pop_front() {
                self.queued[v as usize] &= !(1u8 << *t as u8);
                return Some((*t, v));
            }
        }
        None
    }

    /// True when the first `active` queues are empty.
    pub fn is_empty(&self, active: usize) -> bool {
        self.queues[..active].iter().all(VecDeque::is_empty)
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
        assert_eq!(q.pop(2), Some((Test::VEdge, 3)));
        assert_eq!(q.pop(2), Some((Test::VEdge, 5)));
        assert_eq!(q.pop(2), Some((Test::Disk, 3)));
        q.push_all(3);
        assert_eq!(q.pop(2), Some((Test::VEdge, 3)));
        assert_eq!(q.pop(2), Some((Test::Disk, 5)));
        assert_eq!(q.pop(2), Some((Test::Disk, 3)));
        assert!(q.is_empty(2) && !q.is_empty(5));
        assert_eq!(q.pop(5), Some((Test::FCycle, 3)));
    }
}
