//! The input surface G as the refinement sees it: a closed, consistently oriented triangle
//! mesh with adjacency and components.
//!
//! Polygons with more than three vertices are fan- or ear-triangulated by validation
//! (`surface::validate`); each triangle remembers its polygon. The VCell count
//! `#v - #e + #g` of the paper (section 2.2) is evaluated on the triangulation: every triangle,
//! edge and vertex meets a convex Voronoi cell in a convex (hence contractible) piece, so the
//! alternating count over the triangulation equals the Euler characteristic of `W = G ∩ V_q`,
//! which is what the paper's count over polygons computes for convex polygons.
//!
//! Orientation convention: every component is oriented so that its signed volume is positive,
//! i.e. triangle normals `(b - a) × (c - a)` point out of the bounded region. (The paper orients
//! normals inward; only the convention differs.)

use crate::geom::{Aabb, DVec3};

/// A closed, oriented 2-manifold triangle mesh (see the module docs for the conventions).
#[derive(Clone, Debug)]
pub struct Surface {
    /// Vertex positions; every vertex is used by some triangle.
    pub positions: Vec<DVec3>,
    /// Triangles as vertex ids, oriented outward (positive signed volume per component).
    pub triangles: Vec<[u32; 3]>,
    /// For each triangle, the index of the input polygon it came from.
    pub triangle_polygon: Vec<u32>,
    /// Number of input polygons.
    pub polygon_count: usize,
    /// Unique undirected edges of the triangulation, each as `[lo, hi]` with `lo < hi`.
    pub edges: Vec<[u32; 2]>,
    /// For triangle `t`, `triangle_edges[t][k]` is the edge joining `triangles[t][k]` and
    /// `triangles[t][(k + 1) % 3]`.
    pub triangle_edges: Vec<[u32; 3]>,
    /// The two triangles sharing each edge.
    pub edge_triangles: Vec<[u32; 2]>,
    /// Connected component of each triangle, `0..component_count`.
    pub triangle_component: Vec<u32>,
    /// Connected component of each vertex.
    pub vertex_component: Vec<u32>,
    /// Number of connected components.
    pub component_count: usize,
    /// Bounding box of all positions.
    pub bbox: Aabb,
}

/// The undirected edges of `triangles` (over `n` vertices) numbered in the order of their
/// first use (triangle by triangle, corner `k` to `k + 1`), each as `[lo, hi]`, and per
/// triangle the ids of its three edges. The uses of each edge are found in a table of the
/// edges by their lower vertex (a counting sort, no hashing): a vertex has a handful of
/// edges, so each lookup scans a few entries.
/// The half-edges of `triangles` (over `n` vertices; half-edge `3t + k` runs from corner `k`
/// of triangle `t` to corner `k + 1`) grouped by their lower vertex by a counting sort, in use
/// order within a group: the half-edges at lower vertex `v` are `by_lo[start[v]..start[v + 1]]`,
/// each as `(upper vertex, half-edge)`. No hashing; a vertex has a handful of entries. Shared
/// by `number_edges` and `input::topology`'s edge uses.
pub fn half_edges_by_lower_vertex(triangles: &[[u32; 3]], n: usize) -> (Vec<u32>, Vec<(u32, u32)>) {
    let key = |t: usize, k: usize| {
        let (a, b) = (triangles[t][k], triangles[t][(k + 1) % 3]);
        (a.min(b), a.max(b))
    };
    let mut start = vec![0u32; n + 1];
    for t in 0..triangles.len() {
        for k in 0..3 {
            start[key(t, k).0 as usize + 1] += 1;
        }
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut by_lo = vec![(0u32, 0u32); 3 * triangles.len()];
    for t in 0..triangles.len() {
        for k in 0..3 {
            let (lo, hi) = key(t, k);
            by_lo[fill[lo as usize] as usize] = (hi, (3 * t + k) as u32);
            fill[lo as usize] += 1;
        }
    }
    (start, by_lo)
}

fn number_edges(triangles: &[[u32; 3]], n: usize) -> (Vec<[u32; 2]>, Vec<[u32; 3]>) {
    let key = |t: usize, k: usize| {
        let (a, b) = (triangles[t][k], triangles[t][(k + 1) % 3]);
        (a.min(b), a.max(b))
    };
    let (start, by_lo) = half_edges_by_lower_vertex(triangles, n);
    let mut id = vec![u32::MAX; 3 * triangles.len()];
    let mut edges = Vec::with_capacity(triangles.len() * 3 / 2);
    for t in 0..triangles.len() {
        for k in 0..3 {
            if id[3 * t + k] != u32::MAX {
                continue;
            }
            let (lo, hi) = key(t, k);
            let e = edges.len() as u32;
            edges.push([lo, hi]);
            let group = &by_lo[start[lo as usize] as usize..start[lo as usize + 1] as usize];
            for &(other, h) in group {
                if other == hi {
                    id[h as usize] = e;
                }
            }
        }
    }
    let triangle_edges = id.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    (edges, triangle_edges)
}

impl Surface {
    /// Builds adjacency and components for triangles that already form a consistently
    /// oriented 2-manifold (as `surface::validate` guarantees), closed or, for feature
    /// protection (`input::validate::validate_open`), with boundary: a boundary edge has
    /// `u32::MAX` as its second triangle. Panics in debug builds when an edge has more than
    /// two triangles; use validation for untrusted input.
    pub fn from_oriented_triangles(
        positions: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        triangle_polygon: Vec<u32>,
        polygon_count: usize,
    ) -> Surface {
        // Ids out of range are `check`'s to report, not a panic here.
        let n = triangles
            .iter()
            .flatten()
            .map(|&v| v as usize + 1)
            .fold(positions.len(), usize::max);
        let (edges, triangle_edges) = number_edges(&triangles, n);
        let mut edge_triangles = vec![[u32::MAX, u32::MAX]; edges.len()];
        for (t, te) in triangle_edges.iter().enumerate() {
            for &id in te {
                let slot = &mut edge_triangles[id as usize];
                if slot[0] == u32::MAX {
                    slot[0] = t as u32;
                } else {
                    debug_assert_eq!(
                        slot[1],
                        u32::MAX,
                        "non-manifold edge {:?}",
                        edges[id as usize]
                    );
                    slot[1] = t as u32;
                }
            }
        }
        // Components by flood fill over edge adjacency.
        let mut triangle_component = vec![u32::MAX; triangles.len()];
        let mut component_count = 0usize;
        let mut stack = Vec::new();
        for seed in 0..triangles.len() {
            if triangle_component[seed] != u32::MAX {
                continue;
            }
            triangle_component[seed] = component_count as u32;
            stack.push(seed);
            while let Some(t) = stack.pop() {
                for &e in &triangle_edges[t] {
                    for &n in &edge_triangles[e as usize] {
                        if n != u32::MAX && triangle_component[n as usize] == u32::MAX {
                            triangle_component[n as usize] = component_count as u32;
                            stack.push(n as usize);
                        }
                    }
                }
            }
            component_count += 1;
        }
        let mut vertex_component = vec![u32::MAX; positions.len()];
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                vertex_component[v as usize] = triangle_component[t];
            }
        }
        let bbox = Aabb::from_points(positions.iter().copied());
        Surface {
            positions,
            triangles,
            triangle_polygon,
            polygon_count,
            edges,
            triangle_edges,
            edge_triangles,
            triangle_component,
            vertex_component,
            component_count,
            bbox,
        }
    }

    /// The three corner positions of triangle `t`.
    #[inline]
    pub fn corners(&self, t: usize) -> [DVec3; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        ]
    }

    /// Unit outward normal of triangle `t`.
    #[inline]
    pub fn triangle_normal(&self, t: usize) -> DVec3 {
        let [a, b, c] = self.corners(t);
        (b - a).cross(c - a).normalize_or_zero()
    }

    /// Euler characteristic `V - E + F` of the triangulation.
    pub fn euler_characteristic(&self) -> i64 {
        self.positions.len() as i64 - self.edges.len() as i64 + self.triangles.len() as i64
    }

    /// Checks the invariants the rest of the crate relies on: indices in range, every edge
    /// shared by exactly two triangles traversing it in opposite directions, components
    /// numbered densely, every vertex used.
    pub fn check(&self) -> Result<(), String> {
        let n = self.positions.len() as u32;
        for (t, tri) in self.triangles.iter().enumerate() {
            if tri.iter().any(|&v| v >= n) {
                return Err(format!("triangle {t} has a vertex out of range"));
            }
        }
        for (e, [a, b]) in self.edges.iter().enumerate() {
            let [t0, t1] = self.edge_triangles[e];
            if t0 == u32::MAX {
                return Err(format!("edge {e} ({a}, {b}) has no triangle"));
            }
            if t1 == u32::MAX {
                // A boundary edge of an open G (`validate_open`).
                continue;
            }
            let dir = |t: u32| {
                let tri = self.triangles[t as usize];
                (0..3).find_map(|k| {
                    let (p, q) = (tri[k], tri[(k + 1) % 3]);
                    if (p, q) == (*a, *b) {
                        Some(true)
                    } else if (p, q) == (*b, *a) {
                        Some(false)
                    } else {
                        None
                    }
                })
            };
            match (dir(t0), dir(t1)) {
                (Some(x), Some(y)) if x != y => {}
                _ => return Err(format!("edge {e} ({a}, {b}) is not consistently oriented")),
            }
        }
        if self
            .vertex_component
            .iter()
            .any(|&c| c as usize >= self.component_count)
        {
            return Err("a vertex is unused or has no component".into());
        }
        Ok(())
    }

    /// The box `[lo, hi]`, two triangles per face, oriented outward (a unit-test fixture).
    #[cfg(test)]
    pub(crate) fn box_between(lo: DVec3, hi: DVec3) -> Surface {
        let v = |i: usize| {
            DVec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        };
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let tris: Vec<[u32; 3]> = quads
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
            .collect();
        Surface::from_oriented_triangles((0..8).map(v).collect(), tris, (0..12).collect(), 12)
    }
}
