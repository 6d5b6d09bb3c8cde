//! The umbrella `Δt_q`: the restricted triangles incident to a sample `q`, and whether they form
//! a topological disk (the Disk test of MfldRecov, Dey–Li–Ray section 2.1).
//!
//! The triangles around `q` form a disk exactly when their *link* — the edges opposite `q` — is
//! one simple closed cycle: every link vertex has degree two and the link is connected. An empty
//! umbrella is not a disk (`q` has no restricted triangle yet, paper section 6, proof of
//! Theorem 2). An edge `qa` with three or more restricted triangles shows up as a link vertex of
//! degree three or more; one with a single triangle as degree one.

use super::duals::{DualHit, DualTable};
use crate::delaunay::{Delaunay, TetId, VertexId};

/// Collects the restricted facets incident to `q` (each once) into `out`, given the tetrahedra
/// incident to `q`.
pub fn umbrella(
    dt: &Delaunay,
    table: &DualTable,
    q: VertexId,
    tets: &[TetId],
    out: &mut Vec<DualHit>,
) {
    out.clear();
    for &t in tets {
        let verts = dt.tet_vertices(t);
        let nbrs = dt.tet_neighbors(t);
        for i in 0..4 {
            // Facets through q are those opposite the other three vertices; each is seen from
            // both of its tetrahedra, which are both incident to q: keep the smaller id.
            if verts[i] == q || nbrs[i] < t {
                continue;
            }
            if let Some(rec) = table.get(t, i) {
                out.push(*rec);
            }
        }
    }
}

/// True when the umbrella whose facets are `facets` (all containing `q`) is a topological disk.
/// `scratch` is reused between calls.
pub fn is_disk(q: VertexId, facets: &[DualHit], scratch: &mut Vec<(VertexId, VertexId)>) -> bool {
    if facets.len() < 3 {
        return false;
    }
    link_edges(q, facets, scratch) && link_is_cycle(scratch)
}

/// The link of `q` in its umbrella `facets`, into `out`: the edge of each facet opposite `q`;
/// false when a facet has fewer than two other corners.
fn link_edges(q: VertexId, facets: &[DualHit], out: &mut Vec<(VertexId, VertexId)>) -> bool {
    out.clear();
    for f in facets {
        let mut other = f.vertices.iter().copied().filter(|&v| v != q);
        let (Some(a), Some(b)) = (other.next(), other.next()) else {
            return false;
        };
        out.push((a, b));
    }
    true
}

/// One step of a walk along `edges`: the first edge other than `prev_edge` at `cur`, and the
/// vertex it leads to.
fn next_along(
    edges: &[(VertexId, VertexId)],
    cur: VertexId,
    prev_edge: usize,
) -> Option<(usize, VertexId)> {
    let next =
        (0..edges.len()).find(|&e| e != prev_edge && (edges[e].0 == cur || edges[e].1 == cur))?;
    let (a, b) = edges[next];
    Some((next, if a == cur { b } else { a }))
}

/// True when the undirected edges form exactly one simple cycle (through all of their vertices).
pub fn link_is_cycle(edges: &[(VertexId, VertexId)]) -> bool {
    let n = edges.len();
    if n < 3 {
        return false;
    }
    // Degrees by sorting endpoint occurrences: every vertex must occur exactly twice, so the
    // number of distinct vertices equals the number of edges.
    let mut ends: Vec<VertexId> = edges.iter().flat_map(|&(a, b)| [a, b]).collect();
    ends.sort_unstable();
    if ends.chunks(2).any(|c| c[0] != c[1]) || ends.windows(3).any(|w| w[0] == w[2]) {
        return false;
    }
    // Connected: walk the cycle from the first edge and count its length.
    let (start, mut cur) = edges[0];
    let mut prev_edge = 0usize;
    let mut steps = 1usize;
    while cur != start {
        let Some((next, to)) = next_along(edges, cur, prev_edge) else {
            return false;
        };
        cur = to;
        prev_edge = next;
        steps += 1;
        if steps > n {
            return false;
        }
    }
    steps == n
}

/// True when the umbrella `facets` of `q` is a topological half-disk: its link edges form
/// exactly one simple path (not closed). The umbrella of a sample on the boundary of an
/// open G (a ball centre on a boundary loop, `refine::protection`).
pub fn is_half_disk(q: VertexId, facets: &[DualHit]) -> bool {
    let mut edges = Vec::with_capacity(facets.len());
    link_edges(q, facets, &mut edges) && link_is_path(&edges)
}

/// True when the undirected edges form exactly one simple path through all their vertices
/// (two ends used once, every other vertex twice, connected, at least one edge).
pub fn link_is_path(edges: &[(VertexId, VertexId)]) -> bool {
    let n = edges.len();
    if n == 0 || edges.iter().any(|&(a, b)| a == b) {
        return false;
    }
    let mut ends: Vec<VertexId> = edges.iter().flat_map(|&(a, b)| [a, b]).collect();
    ends.sort_unstable();
    let mut once = Vec::new();
    for run in ends.chunk_by(|a, b| a == b) {
        match run.len() {
            1 => once.push(run[0]),
            2 => {}
            _ => return false,
        }
    }
    if once.len() != 2 {
        return false;
    }
    // Connected: walk from one end; a path visits all n edges.
    let (mut cur, mut prev_edge, mut steps) = (once[0], usize::MAX, 0usize);
    while let Some((next, to)) = next_along(edges, cur, prev_edge) {
        cur = to;
        prev_edge = next;
        steps += 1;
        if steps > n {
            return false;
        }
    }
    steps == n && cur == once[1]
}

#[cfg(test)]
mod tests {
    use super::{link_is_cycle, link_is_path};

    #[test]
    fn paths_and_non_paths() {
        assert!(link_is_path(&[(1, 2)]));
        assert!(link_is_path(&[(2, 3), (1, 2), (3, 4)]));
        assert!(!link_is_path(&[(1, 2), (2, 3), (3, 1)]));
        assert!(!link_is_path(&[(1, 2), (3, 4)]));
        assert!(!link_is_path(&[(1, 2), (2, 3), (3, 4), (2, 5)]));
        assert!(!link_is_path(&[(1, 2), (3, 4), (4, 5), (5, 3)]));
        assert!(!link_is_path(&[]));
    }

    #[test]
    fn cycles_and_non_cycles() {
        assert!(link_is_cycle(&[(1, 2), (2, 3), (3, 1)]));
        assert!(link_is_cycle(&[(1, 2), (3, 4), (2, 3), (4, 1)]));
        // Two disjoint triangles (a pinched umbrella).
        assert!(!link_is_cycle(&[
            (1, 2),
            (2, 3),
            (3, 1),
            (4, 5),
            (5, 6),
            (6, 4)
        ]));
        // An open path, a vertex of degree 3, too few edges.
        assert!(!link_is_cycle(&[(1, 2), (2, 3), (3, 4)]));
        assert!(!link_is_cycle(&[
            (1, 2),
            (2, 3),
            (3, 1),
            (1, 4),
            (4, 5),
            (5, 1)
        ]));
        assert!(!link_is_cycle(&[(1, 2), (2, 1)]));
        assert!(!link_is_cycle(&[]));
    }
}
