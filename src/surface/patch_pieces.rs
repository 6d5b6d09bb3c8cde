//! `W = G ∩ V` cut into patches (feature protection, issue 14): for each patch `σ` of G that a
//! cell `V` meets, the Euler characteristic and the components of `W_σ = σ ∩ V`; for each
//! feature polyline `γ`, the number of pieces of `γ ∩ V`; for a facet `F`, the closed cycles
//! of `F ∩ σ`. These are the figures of the *topological ball property per patch* of
//! Cheng–Dey–Ramos (SODA 2007) and Dey–Levine (DelPSC, 2009) that `refine::topology` tests:
//! `W_σ` a 2-ball, `F ∩ σ` a 1-ball, `γ ∩ V` a 1-ball.
//!
//! # Patches
//! A [`PatchTable`] holds the patch of every triangle (`features::patch_labels`, built by
//! `refine`; `surface` knows nothing of features), which edges *cut* G into patches (the two
//! triangles of the edge are in different patches, or it is a boundary edge of an open G), and
//! the polylines. A feature edge with one patch on both sides (a crease that fades out inside
//! a patch) does not cut: for that patch it is an interior edge.
//!
//! # Euler characteristic of `W_σ`
//! `clip_cell` counts `χ(W) = #v − #e + #g` over the vertices, edges and triangles of G
//! meeting `V` (the paper's VCell): the vertices and edges of `∂W` (where G crosses `∂V`)
//! cancel, since every crossing of an edge of G with `∂V` ends two arcs of `G ∩ ∂V`, one in
//! each triangle of the edge (an arc has two ends; pierce points of Voronoi edges add one
//! vertex and one arc each). On `σ`, a crossing of a *cut* edge ends only one arc of
//! `σ ∩ ∂V`, so `χ(W_σ) = v − e + g + c/2` with `c` the crossings of cut edges with `∂V`
//! (`v`, `e`, `g` counting the vertices, edges and triangles of `σ`'s closure meeting `V`).
//! An edge meeting the convex `V` crosses `∂V` once per end outside `V`, so
//! `c = 2·e_cut − Σ_{v ∈ V} deg_cut,σ(v)` (`deg_cut,σ(v)`: the cut edges at `v` with a
//! triangle of `σ`, always even: the triangles of `σ` around `v` form sectors, each bounded by
//! two of them) and
//!
//! `χ(W_σ) = g_σ − e_int,σ + Σ_{v ∈ V} (1 − deg_cut,σ(v) / 2)`,
//!
//! with `e_int,σ` the edges of `σ` that do not cut. A vertex inside `σ` adds 1, a vertex on a
//! smooth stretch of `σ`'s boundary 0 (the open-G rule of `clip_cell`, boundary vertices and
//! edges left out, is the case `σ = G`), a vertex where `σ` is pinched (two sectors) −1. With
//! one patch and no cut this is `clip_cell`'s count exactly. The same caveats hold (exact for
//! generic positions; the counts are consistent with each other by the clip's tie rules).
//!
//! # Components of `W_σ`
//! Union–find over the triangles of `σ` meeting `V`, joined across the edges meeting `V` that
//! do not cut, and at a vertex in `V` where `σ` is pinched (its sectors meet there).
//!
//! # Pieces of `γ ∩ V`
//! `γ ∩ V` is a union of sub-paths of `γ` (V is convex): with `e` its edges meeting `V` and
//! `v` its vertices in `V` other than its two ends, it has `e − v` pieces (two consecutive
//! edges meeting `V` belong to one piece exactly when their common vertex is in `V`), one
//! when a closed `γ` lies in `V` whole (`e = v`). An open `γ` from a corner back to the same
//! corner joins its end pieces there: one piece fewer when that corner is in `V`.
//!
//! # Cycles of `F ∩ σ`
//! `clip_facet` joins the segments of `F ∩ G` at the crossings of G's edges (nodes); per
//! patch a node is keyed by its edge *and* the patch of the segment's triangle, so a node on a
//! cut edge has one segment of `σ`, ends an arc, and is never on a cycle of `σ`. A cycle of
//! `F ∩ σ` is a component whose nodes all have two whole segments (as in `clip_facet`).

use super::halfspace::find;
use super::mesh::Surface;
use crate::geom::DVec3;

/// The patches of G and its polylines, as the per-patch clips read them (module docs).
#[derive(Clone, Debug, Default)]
pub struct PatchTable {
    /// The patch of each triangle.
    pub triangle_patch: Vec<u32>,
    /// Per edge of G: it cuts G into patches (different patches on its sides, or a boundary
    /// edge).
    edge_cut: Vec<bool>,
    /// Per vertex, the range of `terms` holding its nonzero `1 − deg_cut,σ / 2` by patch.
    term_start: Vec<u32>,
    terms: Vec<(u32, i32)>,
    /// Per vertex: it is pinched in some patch (a negative term).
    pinched: Vec<bool>,
    /// Per edge, its polyline (`u32::MAX`: none).
    edge_polyline: Vec<u32>,
    /// Per vertex, the polyline it is an inner vertex of (`u32::MAX`: none, or an end).
    vertex_polyline: Vec<u32>,
    /// `(corner, polyline)` for every open polyline whose two ends are that corner (sorted):
    /// its two end pieces join there.
    corner_loops: Vec<(u32, u32)>,
}

/// One patch's share of a cell clip: `W_σ = σ ∩ V` (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PatchPiece {
    /// The patch `σ`.
    pub patch: u32,
    /// `χ(W_σ)`.
    pub euler: i64,
    /// Connected components of `W_σ`.
    pub components: u32,
    /// Triangles of `σ` meeting `V`.
    pub triangles: u32,
    /// `W_σ` reaches `σ`'s boundary: a cut edge of `σ` meets `V`.
    pub reaches_cut: bool,
}

impl PatchPiece {
    /// `W_σ` is a 2-ball: connected with Euler characteristic 1 (`2 − 2g − b = 1` forces
    /// `g = 0`, `b = 1` for a connected orientable surface).
    pub fn is_disk(&self) -> bool {
        self.components == 1 && self.euler == 1
    }
}

impl PatchTable {
    /// The table of `surface` with the patch of each triangle and the polylines (vertex ids
    /// in order, `closed` for a loop; an open one's two ends are not inner vertices).
    pub fn new(surface: &Surface, triangle_patch: Vec<u32>, polylines: &[(&[u32], bool)]) -> Self {
        let n = surface.positions.len();
        let edge_cut: Vec<bool> = surface
            .edge_triangles
            .iter()
            .map(|&[a, b]| {
                b == u32::MAX || triangle_patch[a as usize] != triangle_patch[b as usize]
            })
            .collect();
        // Per vertex: (patch, 2 − deg_cut) accumulated, then halved.
        let mut raw: Vec<(u32, u32, i32)> = Vec::new();
        for (t, tri) in surface.triangles.iter().enumerate() {
            for &v in tri {
                raw.push((v, triangle_patch[t], 0));
            }
        }
        for (e, &[a, b]) in surface.edge_triangles.iter().enumerate() {
            if !edge_cut[e] {
                continue;
            }
            for side in [a, b] {
                if side == u32::MAX {
                    continue;
                }
                for &v in &surface.edges[e] {
                    raw.push((v, triangle_patch[side as usize], 1));
                }
            }
        }
        raw.sort_unstable();
        let mut term_start = Vec::with_capacity(n + 1);
        let mut terms = Vec::new();
        let mut pinched = vec![false; n];
        let mut i = 0;
        for v in 0..n as u32 {
            term_start.push(terms.len() as u32);
            while i < raw.len() && raw[i].0 == v {
                let patch = raw[i].1;
                let mut deg = 0;
                while i < raw.len() && raw[i].0 == v && raw[i].1 == patch {
                    deg += raw[i].2;
                    i += 1;
                }
                // Each cut edge at v was pushed once per side in this patch.
                let weight = 1 - deg / 2;
                if weight != 0 {
                    terms.push((patch, weight));
                }
                pinched[v as usize] |= weight < 0;
            }
        }
        term_start.push(terms.len() as u32);
        let mut edge_polyline = vec![u32::MAX; surface.edges.len()];
        let mut vertex_polyline = vec![u32::MAX; n];
        let mut on_polyline: std::collections::HashMap<[u32; 2], u32> = Default::default();
        let mut corner_loops = Vec::new();
        for (k, &(vertices, closed)) in polylines.iter().enumerate() {
            let m = vertices.len();
            let edges = if closed { m } else { m.saturating_sub(1) };
            for j in 0..edges {
                let (a, b) = (vertices[j], vertices[(j + 1) % m]);
                on_polyline.insert([a.min(b), a.max(b)], k as u32);
            }
            if !closed && m > 1 && vertices[0] == vertices[m - 1] {
                corner_loops.push((vertices[0], k as u32));
            }
            let inner = if closed { 0..m } else { 1..m.saturating_sub(1) };
            for j in inner {
                vertex_polyline[vertices[j] as usize] = k as u32;
            }
        }
        for (e, key) in surface.edges.iter().enumerate() {
            if let Some(&k) = on_polyline.get(key) {
                edge_polyline[e] = k;
            }
        }
        corner_loops.sort_unstable();
        PatchTable {
            triangle_patch,
            edge_cut,
            term_start,
            terms,
            pinched,
            edge_polyline,
            vertex_polyline,
            corner_loops,
        }
    }

    fn terms(&self, v: u32) -> &[(u32, i32)] {
        let (a, b) = (self.term_start[v as usize], self.term_start[v as usize + 1]);
        &self.terms[a as usize..b as usize]
    }
}

/// Adds `delta` to patch `patch`'s entry of `pieces` (a short list, found by a linear scan).
fn piece(pieces: &mut Vec<PatchPiece>, patch: u32) -> &mut PatchPiece {
    let i = match pieces.iter().position(|p| p.patch == patch) {
        Some(i) => i,
        None => {
            pieces.push(PatchPiece {
                patch,
                ..PatchPiece::default()
            });
            pieces.len() - 1
        }
    };
    &mut pieces[i]
}

/// The per-patch pieces of a cell clip and the polyline most split by it, from the clip's
/// `records`: per triangle meeting the cell, sorted by triangle, its corners in the cell
/// (bits 0–2) and its edges meeting the cell (bits 3–5). `vertex_triangle` and the first
/// triangle of an edge name the canonical triangle that counts it (as in `clip_cell`).
/// Returns the pieces sorted by patch and the largest number of pieces of one polyline in
/// the cell (0 when none meets it), with that polyline.
pub(crate) fn cell_pieces(
    table: &PatchTable,
    surface: &Surface,
    vertex_triangle: &[u32],
    records: &[(u32, u8)],
    parent: &mut Vec<u32>,
) -> (Vec<PatchPiece>, (u32, u32)) {
    let mut pieces: Vec<PatchPiece> = Vec::new();
    let mut polylines: Vec<(u32, i64)> = Vec::new();
    let mut pinches: Vec<(u32, u32, u32)> = Vec::new();
    parent.clear();
    parent.extend(0..records.len() as u32);
    let index = |t: u32| records.binary_search_by_key(&t, |r| r.0).ok();
    let join = |parent: &mut Vec<u32>, a: u32, b: u32| {
        let (ra, rb) = (find(parent, a), find(parent, b));
        parent[ra as usize] = rb;
    };
    for (i, &(t, bits)) in records.iter().enumerate() {
        let patch = table.triangle_patch[t as usize];
        {
            let p = piece(&mut pieces, patch);
            p.triangles += 1;
            p.euler += 1;
        }
        let tri = surface.triangles[t as usize];
        for (k, &v) in tri.iter().enumerate() {
            if bits & (1 << k) != 0 {
                if vertex_triangle[v as usize] == t {
                    for &(sigma, w) in table.terms(v) {
                        piece(&mut pieces, sigma).euler += w as i64;
                    }
                    let g = table.vertex_polyline[v as usize];
                    if g != u32::MAX {
                        add(&mut polylines, g, -1);
                    }
                    // A polyline from this corner back to it: its end pieces join here.
                    let from = table.corner_loops.partition_point(|x| x.0 < v);
                    for &(_, g) in table.corner_loops[from..].iter().take_while(|x| x.0 == v) {
                        add(&mut polylines, g, -1);
                    }
                }
                if table.pinched[v as usize] {
                    match pinches.iter().find(|x| x.0 == v && x.1 == patch) {
                        Some(&(_, _, j)) => join(parent, i as u32, j),
                        None => pinches.push((v, patch, i as u32)),
                    }
                }
            }
            if bits & (8 << k) == 0 {
                continue;
            }
            let e = surface.triangle_edges[t as usize][k];
            let [t0, t1] = surface.edge_triangles[e as usize];
            if t0 == t {
                let g = table.edge_polyline[e as usize];
                if g != u32::MAX {
                    add(&mut polylines, g, 1);
                }
            }
            if table.edge_cut[e as usize] {
                piece(&mut pieces, patch).reaches_cut = true;
                continue;
            }
            if t0 == t {
                piece(&mut pieces, patch).euler -= 1;
            }
            let other = if t0 == t { t1 } else { t0 };
            if let Some(j) = index(other) {
                join(parent, i as u32, j as u32);
            }
        }
    }
    for i in 0..records.len() as u32 {
        if find(parent, i) == i {
            let patch = table.triangle_patch[records[i as usize].0 as usize];
            piece(&mut pieces, patch).components += 1;
        }
    }
    pieces.sort_unstable_by_key(|p| p.patch);
    let split = polylines
        .iter()
        .map(|&(g, n)| (g, if n == 0 { 1 } else { n.max(0) as u32 }))
        .max_by_key(|&(g, n)| (n, std::cmp::Reverse(g)))
        .map_or((0, u32::MAX), |(g, n)| (n, g));
    (pieces, split)
}

fn add(list: &mut Vec<(u32, i64)>, key: u32, delta: i64) {
    match list.iter_mut().find(|x| x.0 == key) {
        Some(x) => x.1 += delta,
        None => list.push((key, delta)),
    }
}

/// The cycles of `F ∩ σ` over every patch `σ` (module docs), from the segments of a facet
/// clip: how many, and the crossing furthest from `q` on one of them with its triangle.
pub(crate) fn facet_cycles(
    table: &PatchTable,
    q: DVec3,
    segments: &[super::clip_facet::FacetSegment],
    parent: &mut Vec<u32>,
) -> (usize, Option<(DVec3, u32)>) {
    // Nodes: (edge, patch) of every crossing inside F, with its point and a triangle.
    let mut nodes: Vec<((u32, u32), DVec3, u32)> = Vec::new();
    for seg in segments {
        let patch = table.triangle_patch[seg.triangle as usize];
        for k in 0..2 {
            if seg.inside[k] {
                nodes.push(((seg.edges[k], patch), seg.points[k], seg.triangle));
            }
        }
    }
    nodes.sort_unstable_by_key(|n| n.0);
    nodes.dedup_by_key(|n| n.0);
    parent.clear();
    parent.extend(0..nodes.len() as u32);
    let mut whole = vec![0u8; nodes.len()];
    let index = |key: (u32, u32)| nodes.binary_search_by_key(&key, |n| n.0).ok();
    for seg in segments {
        if seg.inside != [true, true] {
            continue;
        }
        let patch = table.triangle_patch[seg.triangle as usize];
        let (Some(a), Some(b)) = (index((seg.edges[0], patch)), index((seg.edges[1], patch)))
        else {
            continue;
        };
        let (ra, rb) = (find(parent, a as u32), find(parent, b as u32));
        parent[ra as usize] = rb;
        whole[a] = whole[a].saturating_add(1);
        whole[b] = whole[b].saturating_add(1);
    }
    let mut groups: Vec<(u32, u32)> = (0..nodes.len() as u32)
        .map(|i| (find(parent, i), i))
        .collect();
    groups.sort_unstable();
    let (mut cycles, mut best, mut furthest) = (0, -1.0f64, None);
    for group in groups.chunk_by(|a, b| a.0 == b.0) {
        if group.iter().all(|g| whole[g.1 as usize] == 2) {
            cycles += 1;
            for &(_, i) in group {
                let (_, x, t) = nodes[i as usize];
                let d = (x - q).length();
                if d > best {
                    (best, furthest) = (d, Some((x, t)));
                }
            }
        }
    }
    (cycles, furthest)
}
