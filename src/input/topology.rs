//! Combinatorial facts about a triangle soup: undirected edges and the triangles using them,
//! boundary edges and loops, non-manifold edges and vertices, connected components.
//!
//! An edge used by one triangle is a boundary edge, by two a manifold edge, by more a
//! non-manifold edge. Boundary loops are the connected components of the graph of boundary
//! edges. A vertex is non-manifold when its triangles form more than one *fan*: triangles
//! around a vertex belong to one fan when they are linked through manifold edges at that
//! vertex (a vertex where two cones touch tip to tip has two fans; the ends of a non-manifold
//! edge have one fan per sheet). Components are linked through any shared edge, as in
//! `Surface`.

/// Disjoint sets with path halving and union by index (small and fast enough here).
pub struct DisjointSets(Vec<u32>);

impl DisjointSets {
    /// `n` singletons.
    pub fn new(n: usize) -> DisjointSets {
        DisjointSets((0..n as u32).collect())
    }

    /// The representative of `x`'s set.
    pub fn find(&mut self, mut x: u32) -> u32 {
        while self.0[x as usize] != x {
            let parent = self.0[x as usize];
            self.0[x as usize] = self.0[parent as usize];
            x = parent;
        }
        x
    }

    /// Merges the sets of `a` and `b`.
    pub fn union(&mut self, a: u32, b: u32) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra.max(rb) as usize] = ra.min(rb);
        }
    }
}

/// One use of an edge: triangle `triangle` traverses it from its corner `slot` to the next.
#[derive(Clone, Copy, Debug)]
pub struct EdgeUse {
    /// The triangle.
    pub triangle: u32,
    /// The edge is `triangle[slot] → triangle[(slot + 1) % 3]`.
    pub slot: u8,
}

/// Edges, their uses, and what follows from them (see the module docs).
#[derive(Debug, Default)]
pub struct Topology {
    /// Undirected edges `[lo, hi]`, sorted.
    pub edges: Vec<[u32; 2]>,
    /// Uses of edge `e` are `uses[use_start[e]..use_start[e + 1]]`.
    pub use_start: Vec<u32>,
    /// All edge uses, grouped by edge.
    pub uses: Vec<EdgeUse>,
    /// Component of each triangle, `0..component_count`, numbered by first triangle.
    pub triangle_component: Vec<u32>,
    /// Number of components.
    pub component_count: usize,
    /// Edges with exactly one triangle.
    pub boundary_edges: Vec<u32>,
    /// Boundary loop of each boundary edge (parallel to `boundary_edges`), `0..loop_count`.
    pub boundary_edge_loop: Vec<u32>,
    /// Number of boundary loops.
    pub loop_count: usize,
    /// Edges with three or more triangles.
    pub nonmanifold_edges: Vec<u32>,
    /// Vertices whose triangles form more than one fan, with the number of fans.
    pub nonmanifold_vertices: Vec<(u32, u32)>,
}

impl Topology {
    /// Analyses `triangles` (vertex ids below `vertex_count`, no repeated id in a triangle).
    pub fn of(triangles: &[[u32; 3]], vertex_count: usize) -> Topology {
        let mut topo = Topology::default();
        topo.collect_edges(triangles);
        topo.find_components(triangles.len());
        topo.find_boundary_loops(vertex_count);
        topo.find_nonmanifold_vertices(triangles, vertex_count);
        topo
    }

    /// The uses of edge `e`.
    pub fn uses_of(&self, e: usize) -> &[EdgeUse] {
        &self.uses[self.use_start[e] as usize..self.use_start[e + 1] as usize]
    }

    /// Keeps the uses true to triangles that were flipped by swapping corners 1 and 2
    /// (`flipped[t]`; validation's reorientation): `[a, b, c]` becomes `[a, c, b]`, so its
    /// edge from slot `s` (`ab`, `bc`, `ca`) is now the one from slot `2 - s` (`ba`, `cb`,
    /// `ac`). Everything else here is undirected and stays as it is.
    pub fn flip_triangles(&mut self, flipped: &[bool]) {
        for u in &mut self.uses {
            if flipped[u.triangle as usize] {
                u.slot = 2 - u.slot;
            }
        }
    }

    /// The uses sorted by `(edge, triangle)`: a counting sort by the edge's lower vertex (in
    /// triangle order), then each vertex's few uses by the upper one, keeping that order.
    fn collect_edges(&mut self, triangles: &[[u32; 3]]) {
        let n = triangles
            .iter()
            .flatten()
            .map(|&v| v as usize + 1)
            .max()
            .unwrap_or(0);
        let (start, by_lo) = crate::surface::mesh::half_edges_by_lower_vertex(triangles, n);
        let mut keyed: Vec<(u64, EdgeUse)> = Vec::with_capacity(by_lo.len());
        for lo in 0..n {
            for &(hi, h) in &by_lo[start[lo] as usize..start[lo + 1] as usize] {
                let edge_use = EdgeUse {
                    triangle: h / 3,
                    slot: (h % 3) as u8,
                };
                keyed.push((((lo as u64) << 32) | u64::from(hi), edge_use));
            }
        }
        for v in 0..n {
            let group = &mut keyed[start[v] as usize..start[v + 1] as usize];
            // By the upper vertex, stably: an insertion sort for the usual handful of uses, a
            // merge sort for a vertex with many (a fan of slivers).
            if group.len() > 32 {
                group.sort_by_key(|u| u.0);
                continue;
            }
            for i in 1..group.len() {
                let mut j = i;
                while j > 0 && group[j - 1].0 > group[j].0 {
                    group.swap(j - 1, j);
                    j -= 1;
                }
            }
        }
        for (i, &(key, edge_use)) in keyed.iter().enumerate() {
            if i == 0 || keyed[i - 1].0 != key {
                self.edges.push([(key >> 32) as u32, key as u32]);
                self.use_start.push(i as u32);
            }
            self.uses.push(edge_use);
        }
        self.use_start.push(keyed.len() as u32);
        for e in 0..self.edges.len() {
            match self.uses_of(e).len() {
                1 => self.boundary_edges.push(e as u32),
                2 => {}
                _ => self.nonmanifold_edges.push(e as u32),
            }
        }
    }

    fn find_components(&mut self, triangle_count: usize) {
        let mut sets = DisjointSets::new(triangle_count);
        for e in 0..self.edges.len() {
            let uses = self.uses_of(e);
            for u in &uses[1..] {
                sets.union(uses[0].triangle, u.triangle);
            }
        }
        let (labels, count) = dense_labels(&mut sets, triangle_count);
        self.triangle_component = labels;
        self.component_count = count;
    }

    fn find_boundary_loops(&mut self, vertex_count: usize) {
        let mut sets = DisjointSets::new(vertex_count);
        for &e in &self.boundary_edges {
            let [a, b] = self.edges[e as usize];
            sets.union(a, b);
        }
        let mut loop_of_root = std::collections::HashMap::new();
        for &e in &self.boundary_edges {
            let root = sets.find(self.edges[e as usize][0]);
            let next = loop_of_root.len() as u32;
            self.boundary_edge_loop
                .push(*loop_of_root.entry(root).or_insert(next));
        }
        self.loop_count = loop_of_root.len();
    }

    /// Fans by disjoint sets over triangle corners: the corners at `v` of the two triangles
    /// of a manifold edge ending at `v` are in one fan.
    fn find_nonmanifold_vertices(&mut self, triangles: &[[u32; 3]], vertex_count: usize) {
        let corner = |u: EdgeUse, k: u8| u.triangle * 3 + ((u.slot + k) % 3) as u32;
        let mut sets = DisjointSets::new(triangles.len() * 3);
        for e in 0..self.edges.len() {
            if let &[u0, u1] = self.uses_of(e) {
                let same_direction = triangles[u0.triangle as usize][u0.slot as usize]
                    == triangles[u1.triangle as usize][u1.slot as usize];
                // Corner k of u0's edge is vertex tri[slot + k]; find the same vertex in u1.
                for k in 0..2u8 {
                    let k1 = if same_direction { k } else { 1 - k };
                    sets.union(corner(u0, k), corner(u1, k1));
                }
            }
        }
        let mut fans = vec![0u32; vertex_count];
        let mut seen_root = vec![false; triangles.len() * 3];
        for (t, tri) in triangles.iter().enumerate() {
            for (k, &v) in tri.iter().enumerate() {
                let root = sets.find((t * 3 + k) as u32) as usize;
                if !seen_root[root] {
                    seen_root[root] = true;
                    fans[v as usize] += 1;
                }
            }
        }
        self.nonmanifold_vertices = (0..vertex_count as u32)
            .filter(|&v| fans[v as usize] > 1)
            .map(|v| (v, fans[v as usize]))
            .collect();
    }
}

/// Labels `0..count` for the sets of `0..n`, numbered in order of their first member.
pub fn dense_labels(sets: &mut DisjointSets, n: usize) -> (Vec<u32>, usize) {
    let mut label_of_root = vec![u32::MAX; n];
    let mut labels = Vec::with_capacity(n);
    let mut count = 0usize;
    for x in 0..n as u32 {
        let root = sets.find(x) as usize;
        if label_of_root[root] == u32::MAX {
            label_of_root[root] = count as u32;
            count += 1;
        }
        labels.push(label_of_root[root]);
    }
    (labels, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The edges and uses are those of a plain sort of `(edge, triangle)` keys, on a soup
    /// with boundary, non-manifold and repeated edges and a fan of 60 triangles round one
    /// vertex (more uses than the insertion sort takes).
    #[test]
    fn uses_are_sorted_by_edge_then_triangle() {
        let mut seed = 5u64;
        let mut rnd = |n: u64| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) % n) as u32
        };
        let mut triangles: Vec<[u32; 3]> = (1..=60).map(|i| [0, i, i % 60 + 1]).collect();
        while triangles.len() < 3000 {
            let t = [rnd(400), rnd(400), rnd(400)];
            if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
                triangles.push(t);
            }
        }
        let topo = Topology::of(&triangles, 400);
        let mut reference = Vec::new();
        for (t, tri) in triangles.iter().enumerate() {
            for slot in 0..3 {
                let (a, b) = (tri[slot], tri[(slot + 1) % 3]);
                reference.push(([a.min(b), a.max(b)], t as u32, slot as u8));
            }
        }
        reference.sort_unstable_by_key(|&(e, t, _)| (e, t));
        let mut edges: Vec<[u32; 2]> = reference.iter().map(|r| r.0).collect();
        edges.dedup();
        assert_eq!(topo.edges, edges);
        let uses: Vec<(u32, u8)> = topo.uses.iter().map(|u| (u.triangle, u.slot)).collect();
        let expected: Vec<(u32, u8)> = reference.iter().map(|r| (r.1, r.2)).collect();
        assert_eq!(uses, expected);
        for e in 0..topo.edges.len() {
            for u in topo.uses_of(e) {
                let tri = triangles[u.triangle as usize];
                let (a, b) = (tri[u.slot as usize], tri[(u.slot as usize + 1) % 3]);
                assert_eq!([a.min(b), a.max(b)], topo.edges[e]);
            }
        }
        assert!(!topo.nonmanifold_edges.is_empty() && !topo.boundary_edges.is_empty());
    }
}
