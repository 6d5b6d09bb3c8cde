//! The patches of G: the connected components of its triangles across edges that are not
//! feature edges (DelPSC's *surface patches*, the smooth pieces of a piecewise smooth
//! surface). Two triangles are in one patch when a chain of triangles joins them, each
//! consecutive pair sharing an edge of G that is not a feature edge; a boundary or
//! non-manifold edge is always a feature (see `features`), so the cut is along every such
//! edge too. Labels are `0..count`, numbered in order of each patch's first triangle, so they
//! depend on the triangle order only through that numbering.
//!
//! Protection (`protect`, "away from other patches") and the output checker
//! (`features::output`) read the same labels from here.

use super::Features;
use crate::input::topology::{dense_labels, DisjointSets, Topology};

/// The patch of every triangle and the number of patches (see the module docs). `topology`
/// is that of `triangles`; `features.edges` must be sorted by their ends (as `detect` makes
/// them).
pub fn patch_labels(
    triangles: &[[u32; 3]],
    topology: &Topology,
    features: &Features,
) -> (Vec<u32>, usize) {
    let is_feature = |e: &[u32; 2]| features.edges.binary_search_by(|f| f.ends.cmp(e)).is_ok();
    let mut sets = DisjointSets::new(triangles.len());
    for (e, ends) in topology.edges.iter().enumerate() {
        if is_feature(ends) {
            continue;
        }
        let uses = topology.uses_of(e);
        for w in uses.windows(2) {
            sets.union(w[0].triangle, w[1].triangle);
        }
    }
    dense_labels(&mut sets, triangles.len())
}
