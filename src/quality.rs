//! Figures of a triangle mesh: angles, radius-edge ratios, and topology (closed, manifold,
//! oriented, components, Euler characteristic, genus).
//!
//! The radius-edge ratio `ρ(t) = R(t) / ℓ(t)` (circumradius over shortest edge) is the quality
//! measure of Delaunay refinement (Dey–Li–Ray section 3); it relates to the smallest angle
//! `θ_min` by `ρ = 1 / (2 sin θ_min)`, so `ρ ≤ 1 + 8λ = 1.16` (λ = 0.02) means
//! `θ_min ≥ 25.5°`.

use crate::geom::construct::{tri_angles, tri_circumradius};
use crate::geom::DVec3;
use serde::Serialize;

/// Shape figures of a set of triangles.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Quality {
    /// Number of triangles measured.
    pub triangles: usize,
    /// Smallest interior angle, degrees.
    pub min_angle_deg: f64,
    /// Largest interior angle, degrees.
    pub max_angle_deg: f64,
    /// Mean of the smallest angle of each triangle, degrees.
    pub mean_min_angle_deg: f64,
    /// Largest radius-edge ratio.
    pub max_radius_edge: f64,
    /// Largest `r(t) / h_q` over triangles and their vertices (GeomRecov (ii)); 0 when not
    /// computed.
    pub max_pole_ratio: f64,
    /// Share of triangles whose smallest angle is below 30°.
    pub below30_fraction: f64,
    /// Triangles exempted from the pole criterion `r(t) ≤ 12λ h_q` at one of their vertices by
    /// the resolution floor (see `refine::geometry`); `max_pole_ratio` is taken over the others.
    pub exempted_by_resolution_floor: usize,
    /// Two-sided Hausdorff distance estimate to the input, relative to its bounding-box
    /// diagonal (see `refine::distance`); `None` when not measured.
    pub hausdorff_relative: Option<f64>,
}

/// Topological figures of a triangle mesh.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Topology {
    /// Vertices used by triangles.
    pub vertices: usize,
    /// Distinct undirected edges.
    pub edges: usize,
    /// Triangles.
    pub triangles: usize,
    /// Connected components (through shared edges and vertices).
    pub components: usize,
    /// `V - E + F`.
    pub euler: i64,
    /// `(2 · components - euler) / 2` (the total genus for a closed orientable surface).
    pub genus: f64,
    /// Every edge has exactly two triangles.
    pub closed: bool,
    /// No edge has more than two triangles and every vertex has a single fan of triangles.
    pub manifold: bool,
    /// Every edge with two triangles is traversed in opposite directions by them.
    pub oriented: bool,
    /// Euler characteristic and closedness of each component, sorted (a multiset: two
    /// surfaces are homeomorphic only when these agree, not just their totals).
    pub per_component: Vec<ComponentTopology>,
}

/// The topology of one connected component.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ComponentTopology {
    /// `V - E + F` of the component.
    pub euler: i64,
    /// Every edge of the component has exactly two triangles.
    pub closed: bool,
    /// Connected components of the edges with one triangle (0 when closed): with the Euler
    /// characteristic, what classifies an orientable surface with boundary.
    pub boundary_loops: usize,
}

impl Topology {
    /// True when both are oriented manifolds with the same multiset of per-component Euler
    /// characteristics, closedness and boundary loops (hence homeomorphic, by the
    /// classification of compact orientable surfaces with boundary). Closed inputs need
    /// closed outputs (the per-component flags); an open G (feature protection) an output
    /// with as many boundary loops per component.
    pub fn same_surface_as(&self, o: &Topology) -> bool {
        self.manifold
            && self.oriented
            && o.manifold
            && o.oriented
            && self.components == o.components
            && self.euler == o.euler
            && self.per_component == o.per_component
    }
}

/// Angles and radius-edge ratios of `triangles`.
pub fn quality(positions: &[DVec3], triangles: &[[u32; 3]]) -> Quality {
    let mut q = Quality {
        triangles: triangles.len(),
        min_angle_deg: if triangles.is_empty() { 0.0 } else { 180.0 },
        ..Quality::default()
    };
    let mut below = 0usize;
    let mut sum_min = 0.0;
    for t in triangles {
        let [a, b, c] = t.map(|v| positions[v as usize]);
        let angles = tri_angles(a, b, c).map(f64::to_degrees);
        let (lo, hi) = angles.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
        q.min_angle_deg = q.min_angle_deg.min(lo);
        q.max_angle_deg = q.max_angle_deg.max(hi);
        sum_min += lo;
        if lo < 30.0 {
            below += 1;
        }
        let shortest = (b - a).length().min((c - b).length()).min((a - c).length());
        let rho = tri_circumradius(a, b, c) / shortest;
        q.max_radius_edge = q
            .max_radius_edge
            .max(if rho.is_finite() { rho } else { f64::MAX });
    }
    if !triangles.is_empty() {
        q.below30_fraction = below as f64 / triangles.len() as f64;
        q.mean_min_angle_deg = sum_min / triangles.len() as f64;
    }
    q
}

/// Topology of the triangle mesh on `vertex_count` vertices (unused vertices are not counted).
///
/// Linear in the mesh up to one sort: the edges are the runs of a sorted array of edge uses,
/// and the fans around each vertex are found from its triangles alone (an array of triangles
/// per vertex), so a 270k-triangle input takes a few tens of milliseconds.
pub fn topology(vertex_count: usize, triangles: &[[u32; 3]]) -> Topology {
    // Every use of an edge as one sortable key: `lo`, `hi`, and 1 when it runs hi → lo.
    let mut uses: Vec<u64> = Vec::with_capacity(3 * triangles.len());
    let mut parent: Vec<u32> = (0..vertex_count as u32).collect();
    let mut used = vec![false; vertex_count];
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            used[a as usize] = true;
            let (lo, hi) = (a.min(b) as u64, a.max(b) as u64);
            uses.push(lo << 33 | hi << 1 | u64::from(a > b));
            union(&mut parent, a, b);
        }
    }
    uses.sort_unstable();
    // Undirected edges: (lo, forward uses, backward uses).
    let mut edges: Vec<(u32, u32, u32)> = Vec::with_capacity(uses.len() / 2 + 1);
    // Edges with one triangle (an open surface's boundary), as (lo, hi).
    let mut boundary: Vec<(u32, u32)> = Vec::new();
    let mut i = 0;
    while i < uses.len() {
        let key = uses[i] >> 1;
        let (mut f, mut b) = (0u32, 0u32);
        while i < uses.len() && uses[i] >> 1 == key {
            match uses[i] & 1 {
                0 => f += 1,
                _ => b += 1,
            }
            i += 1;
        }
        edges.push(((key >> 32) as u32, f, b));
        if f + b == 1 {
            boundary.push(((key >> 32) as u32, (key & 0xffff_ffff) as u32));
        }
    }
    drop(uses);
    let vertices = used.iter().filter(|&&u| u).count();
    let components = (0..vertex_count as u32)
        .filter(|&v| used[v as usize] && find(&mut parent, v) == v)
        .count();
    let closed = edges.iter().all(|&(_, f, b)| f + b == 2);
    let oriented = edges
        .iter()
        .all(|&(_, f, b)| f + b != 2 || (f == 1 && b == 1));
    let manifold =
        edges.iter().all(|&(_, f, b)| f + b <= 2) && single_fans(vertex_count, triangles);
    let euler = vertices as i64 - edges.len() as i64 + triangles.len() as i64;
    let per_component = per_component(&mut parent, &used, &edges, &boundary, triangles);
    Topology {
        vertices,
        edges: edges.len(),
        triangles: triangles.len(),
        components,
        euler,
        genus: (2 * components as i64 - euler) as f64 / 2.0,
        closed,
        manifold,
        oriented,
        per_component,
    }
}

/// Sorted per-component Euler characteristics, closedness and boundary loops (components by
/// `parent`; `edges` as `(lo, forward uses, backward uses)`, `boundary` the edges with one
/// triangle).
fn per_component(
    parent: &mut [u32],
    used: &[bool],
    edges: &[(u32, u32, u32)],
    boundary: &[(u32, u32)],
    triangles: &[[u32; 3]],
) -> Vec<ComponentTopology> {
    let mut slot = vec![u32::MAX; parent.len()];
    let mut out: Vec<ComponentTopology> = Vec::new();
    let mut comp = |parent: &mut [u32], v: u32, out: &mut Vec<ComponentTopology>| {
        let r = find(parent, v) as usize;
        if slot[r] == u32::MAX {
            slot[r] = out.len() as u32;
            out.push(ComponentTopology {
                euler: 0,
                closed: true,
                boundary_loops: 0,
            });
        }
        slot[r] as usize
    };
    for v in 0..parent.len() as u32 {
        if used[v as usize] {
            let c = comp(parent, v, &mut out);
            out[c].euler += 1;
        }
    }
    for &(a, f, b) in edges {
        let c = comp(parent, a, &mut out);
        out[c].euler -= 1;
        out[c].closed &= f + b == 2;
    }
    for t in triangles {
        let c = comp(parent, t[0], &mut out);
        out[c].euler += 1;
    }
    // Boundary loops: connected components of the boundary edges, each in one component.
    if !boundary.is_empty() {
        let mut loop_parent: Vec<u32> = (0..parent.len() as u32).collect();
        let mut on_boundary = vec![false; parent.len()];
        for &(a, b) in boundary {
            union(&mut loop_parent, a, b);
            on_boundary[a as usize] = true;
            on_boundary[b as usize] = true;
        }
        for v in 0..parent.len() as u32 {
            if on_boundary[v as usize] && find(&mut loop_parent, v) == v {
                let c = comp(parent, v, &mut out);
                out[c].boundary_loops += 1;
            }
        }
    }
    out.sort_unstable();
    out
}

/// True when the triangles around every vertex are connected through shared edges (one fan).
/// Two triangles around `v` share an edge through `v` when they share another vertex: per
/// vertex, its triangles' other corners are sorted and equal corners join their triangles.
fn single_fans(vertex_count: usize, triangles: &[[u32; 3]]) -> bool {
    // The triangles around each vertex, as one array with offsets.
    let mut start = vec![0u32; vertex_count + 1];
    for t in triangles {
        for &v in t {
            start[v as usize + 1] += 1;
        }
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut around = vec![0u32; start[vertex_count] as usize];
    for (i, t) in triangles.iter().enumerate() {
        for &v in t {
            around[fill[v as usize] as usize] = i as u32;
            fill[v as usize] += 1;
        }
    }
    drop(fill);
    let (mut corners, mut parent) = (Vec::new(), Vec::new());
    (0..vertex_count).all(|v| {
        let ts = &around[start[v] as usize..start[v + 1] as usize];
        if ts.len() <= 1 {
            return true;
        }
        corners.clear();
        for (i, &t) in ts.iter().enumerate() {
            let others = triangles[t as usize].into_iter().filter(|&x| x != v as u32);
            corners.extend(others.map(|x| (x, i as u32)));
        }
        corners.sort_unstable();
        parent.clear();
        parent.extend(0..ts.len() as u32);
        for w in corners.windows(2) {
            if w[0].0 == w[1].0 {
                union(&mut parent, w[0].1, w[1].1);
            }
        }
        let root = find(&mut parent, 0);
        (1..ts.len() as u32).all(|i| find(&mut parent, i) == root)
    })
}

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        parent[x as usize] = parent[parent[x as usize] as usize];
        x = parent[x as usize];
    }
    x
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        parent[ra.max(rb) as usize] = ra.min(rb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetrahedron() -> (Vec<DVec3>, Vec<[u32; 3]>) {
        let p = vec![DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
        (p, vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    }

    #[test]
    fn closed_tetrahedron_is_a_sphere() {
        let (p, t) = tetrahedron();
        let topo = topology(p.len(), &t);
        assert!(topo.closed && topo.manifold && topo.oriented);
        assert_eq!((topo.components, topo.euler, topo.genus), (1, 2, 0.0));
        assert!(topo.same_surface_as(&topo));
        assert_eq!(
            topo.per_component,
            vec![ComponentTopology {
                euler: 2,
                closed: true,
                boundary_loops: 0,
            }]
        );
        let q = quality(&p, &t);
        assert!((q.min_angle_deg - 45.0).abs() < 1e-9 && (q.max_angle_deg - 90.0).abs() < 1e-9);
    }

    #[test]
    fn open_flipped_and_pinched_are_detected() {
        let (p, mut t) = tetrahedron();
        t.pop();
        assert!(!topology(p.len(), &t).closed);
        let (p, mut t) = tetrahedron();
        t[0] = [0, 1, 2];
        assert!(!topology(p.len(), &t).oriented);
        // Two tetrahedra sharing only vertex 0: closed, but vertex 0 has two fans.
        let (mut p, mut t) = tetrahedron();
        p.extend([-DVec3::X, -DVec3::Y, -DVec3::Z]);
        t.extend([[0, 5, 4], [0, 4, 6], [0, 6, 5], [4, 5, 6]]);
        let topo = topology(p.len(), &t);
        assert!(topo.closed && !topo.manifold);
    }

    /// The brute-force reading of the definitions: edges in a map, fans by pairwise tests.
    fn reference(n: usize, tris: &[[u32; 3]]) -> (usize, usize, bool, bool, bool, i64) {
        let mut edges = std::collections::BTreeMap::<(u32, u32), (u32, u32)>::new();
        for t in tris {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let e = edges.entry((a.min(b), a.max(b))).or_default();
                *if a < b { &mut e.0 } else { &mut e.1 } += 1;
            }
        }
        let closed = edges.values().all(|&(f, b)| f + b == 2);
        let oriented = edges.values().all(|&(f, b)| f + b != 2 || f == b);
        let mut fans = true;
        for v in 0..n as u32 {
            let ts: Vec<&[u32; 3]> = tris.iter().filter(|t| t.contains(&v)).collect();
            let mut parent: Vec<u32> = (0..ts.len() as u32).collect();
            for i in 0..ts.len() {
                for j in i + 1..ts.len() {
                    if ts[i].iter().any(|&x| x != v && ts[j].contains(&x)) {
                        union(&mut parent, i as u32, j as u32);
                    }
                }
            }
            fans &= (0..ts.len() as u32).all(|i| find(&mut parent, i) == find(&mut parent, 0));
        }
        let manifold = fans && edges.values().all(|&(f, b)| f + b <= 2);
        let used = (0..n as u32).filter(|v| tris.iter().any(|t| t.contains(v)));
        let euler = used.count() as i64 - edges.len() as i64 + tris.len() as i64;
        (edges.len(), tris.len(), closed, oriented, manifold, euler)
    }

    #[test]
    fn topology_agrees_with_the_definitions_on_random_soups() {
        let mut state = 0x853c_49e6_748f_ea9bu64;
        let mut next = |m: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % m) as u32
        };
        for round in 0..300 {
            let n = 4 + next(6) as usize;
            let mut tris: Vec<[u32; 3]> = Vec::new();
            if round % 3 == 0 {
                // Closed pieces (tetrahedra, maybe flipped, maybe glued at a vertex) too.
                let (_, t) = tetrahedron();
                tris.extend(&t);
                if next(2) == 0 {
                    tris[0].swap(1, 2);
                }
            }
            for _ in 0..next(8) {
                let (a, b, c) = (next(n as u64), next(n as u64), next(n as u64));
                if a != b && b != c && a != c {
                    tris.push([a, b, c]);
                }
            }
            let topo = topology(n, &tris);
            let (e, t, closed, oriented, manifold, euler) = reference(n, &tris);
            assert_eq!(
                (
                    topo.edges,
                    topo.triangles,
                    topo.closed,
                    topo.oriented,
                    topo.manifold
                ),
                (e, t, closed, oriented, manifold),
                "{tris:?}"
            );
            let per: i64 = topo.per_component.iter().map(|c| c.euler).sum();
            assert_eq!((topo.euler, per), (euler, euler), "{tris:?}");
        }
    }

    /// A sphere plus a genus-2 surface has the totals of two tori (2 components, χ 0) but is
    /// not homeomorphic to them.
    #[test]
    fn boundary_loops_tell_open_surfaces_apart() {
        let (p, mut t) = tetrahedron();
        let closed = topology(p.len(), &t);
        t.pop();
        let disk = topology(p.len(), &t);
        assert_eq!(
            disk.per_component,
            vec![ComponentTopology {
                euler: 1,
                closed: false,
                boundary_loops: 1,
            }]
        );
        assert!(disk.same_surface_as(&disk));
        assert!(!disk.same_surface_as(&closed) && !closed.same_surface_as(&disk));
        // A torus less a disk and a sphere less three disks: both χ = -1, one loop or three.
        let fake = |loops: usize| Topology {
            manifold: true,
            oriented: true,
            components: 1,
            euler: -1,
            per_component: vec![ComponentTopology {
                euler: -1,
                closed: false,
                boundary_loops: loops,
            }],
            ..Topology::default()
        };
        assert!(!fake(1).same_surface_as(&fake(3)));
        assert!(fake(3).same_surface_as(&fake(3)));
    }

    #[test]
    fn per_component_topology_tells_sphere_plus_genus_two_from_two_tori() {
        let fake = |eulers: &[i64]| Topology {
            closed: true,
            manifold: true,
            oriented: true,
            components: eulers.len(),
            euler: eulers.iter().sum(),
            per_component: eulers
                .iter()
                .map(|&euler| ComponentTopology {
                    euler,
                    closed: true,
                    boundary_loops: 0,
                })
                .collect(),
            ..Topology::default()
        };
        assert!(!fake(&[-2, 2]).same_surface_as(&fake(&[0, 0])));
        assert!(fake(&[-2, 2]).same_surface_as(&fake(&[-2, 2])));
        // Measured: two tetrahedra give two spheres.
        let (mut p, mut t) = tetrahedron();
        p.extend(p.clone().iter().map(|&x| x + DVec3::splat(3.0)));
        t.extend(t.clone().iter().map(|f| f.map(|v| v + 4)));
        assert_eq!(
            topology(p.len(), &t).per_component,
            fake(&[2, 2]).per_component
        );
    }
}
