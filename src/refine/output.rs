//! Extracting the output T: the restricted triangles, oriented like G, on their own vertex set.
//!
//! Each restricted facet is oriented so that its normal agrees with the normal of G at the point
//! where its dual meets G (../DESIGN.md section 9, "Orientation of T"); the test suite then
//! checks that the whole of T is consistently oriented.

use super::state::Refiner;
use crate::delaunay::VertexId;
use crate::geom::DVec3;

/// The restricted triangles of the current sample, re-indexed onto the samples they use, and
/// the sample id of each output vertex.
pub fn extract(r: &Refiner) -> (Vec<DVec3>, Vec<[u32; 3]>, Vec<VertexId>) {
    let surface = r.oracle.surface();
    let mut index = vec![u32::MAX; r.dt.num_vertices() + 1];
    let mut samples = Vec::new();
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    let mut records: Vec<_> = r.duals.iter().copied().collect();
    // Deterministic output order regardless of the pool's history.
    records.sort_unstable_by_key(|f| f.vertices);
    for f in records {
        let [a, b, c] = f.vertices;
        let (pa, pb, pc) = (r.position(a), r.position(b), r.position(c));
        let n = (pb - pa).cross(pc - pa);
        let g = surface.triangle_normal(f.triangle as usize);
        let tri = if n.dot(g) >= 0.0 {
            [a, b, c]
        } else {
            [a, c, b]
        };
        triangles.push(tri.map(|v| {
            let slot = &mut index[v as usize];
            if *slot == u32::MAX {
                *slot = positions.len() as u32;
                positions.push(r.position(v));
                samples.push(v);
            }
            *slot
        }));
    }
    (positions, triangles, samples)
}
