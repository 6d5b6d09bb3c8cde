//! The candidate triangles of every cell at once, triangle by triangle of G: the combinatorial
//! part of the restricted Voronoi diagram `G ∩ Vor Q` (the flood of Lévy and Bonneel,
//! *Variational anisotropic surface meshing with Voronoi parallel linear enumeration*, IMR
//! 2012, section 3: each triangle of G is propagated through the Voronoi cells it meets,
//! across the bisectors it crosses).
//!
//! **Why.** In GeomRecov the cell tests (FCycle, VCell) run last, so each sample's cell is
//! clipped about once, in its final state, and a first clip asked the BVH for the triangles of
//! G meeting the box of the cell's Voronoi vertices, pruning nodes by the bisector planes: about
//! half of a clip's instructions (bumpy torus at 30k vertices: 35k of 69k per cell), and the
//! ~25 candidates it returned were about twice the ~13 triangles that meet the cell. The same
//! answer, for all cells together, falls out of a walk over G: a triangle `t` meets a
//! connected set of cells (a path in `t` between two of them crosses the shared facets of the
//! cells in between), so from one cell meeting it, neighbours across bisectors that `t`
//! reaches find them all.
//!
//! **The pass** ([`cell_candidates`]). For each triangle `t` of G, in index order:
//!
//! 1. the cell of its first corner `c₀` (kept per vertex of G once found): a greedy walk in the
//!    Delaunay graph from the previous triangle's start, to a neighbour strictly nearer `c₀`
//!    while there is one (a vertex of a Delaunay triangulation with no Delaunay neighbour
//!    nearer `x` is a nearest site of `x`);
//! 2. a flood over cells from there. At cell `q`, with `hᵢ(x) = (nᵢ − q)·(x − (q + nᵢ)/2)` for
//!    its Delaunay neighbours `nᵢ`: if some plane has all three corners of `t` beyond `+τᵢ`,
//!    `t` misses `V_q` (and the clip's own first test, with the same comparison at 0, says so
//!    too): `q` is not a candidate and the flood stops there. Otherwise `t` is a candidate of
//!    `q`, and the flood goes on to every `nᵢ` with a corner beyond `−τᵢ`.
//!
//! `τᵢ = 10⁻⁹ |nᵢ − q| (L + diag)`, with `L` the largest coordinate and `diag` the diagonal of
//! G's box, is far above the rounding of either evaluation of `hᵢ` (a few ulps of
//! `|nᵢ − q| L`): a triangle rejected here is rejected by the clip, and a path in `t` from a
//! cell to a neighbouring one passes a point where `hᵢ = 0`, within `τᵢ` of which the flood
//! crosses. So each list is a superset of the triangles the clip finds meeting the cell, and
//! `SurfaceOracle::clip_cell_among` over it gives the answer of the BVH search bit for bit
//! (the clip of one triangle depends only on the triangle and the cell's planes; the
//! candidates are taken in increasing id order either way). Cells only shrink, so a list stays
//! a superset while its sample lives; a cell clipped again uses the triangles that met it.
//!
//! **Cost.** One pass over the tetrahedra for the Delaunay neighbours (in compressed rows, each
//! with its bisector plane), and per triangle one plane sweep per cell visited: those it meets
//! and a ring of rejected ones around them (counted: mc_genus2 at 30k samples, 102,600
//! triangles, 5.6 visits and 3.2 candidates per triangle; the bumpy torus s9191, 36,864
//! larger triangles, 10.4 and 5.1); each list comes out sorted, by a counting sort of the
//! (cell, triangle) pairs. The whole pass is 0.4–0.6 G instructions there, against about 1 G
//! for the BVH searches it replaces. Tried: the corners' plane masks cached per (vertex of G,
//! cell) (a vertex is in six triangles): −0.8 % of mc_genus2's run, +0.3 % of the torus's
//! (every plane evaluated, no early exit at the rejecting one); not kept.
//!
//! **Power cells** (feature protection). In a regular triangulation the cells are power cells
//! and the planes power bisectors, `h(x) = d·x − d·p` through the clip's own point `p`
//! (`HalfSpace::power_bisector`, moved from the midpoint along `d` by the weights; the
//! tolerance grows with `|p|`, as the rounding does), and the walk descends in power. The
//! argument is the same: a power cell is convex and the intersection of its neighbours'
//! halfspaces, and a path in `t` leaves a cell across the facet of a neighbour's. Equal
//! weights give the unweighted planes bit for bit. The pieces of a cell per patch of G are
//! the clip's business; the list only has to hold every triangle meeting the cell.

use crate::delaunay::{Delaunay, VertexId, INFINITE};
use crate::geom::DVec3;
use crate::surface::halfspace::HalfSpace;
use crate::surface::SurfaceOracle;

/// Per vertex id (`0..ids`, the infinite vertex 0 included with an empty list), the sorted
/// triangles of G that may meet its Voronoi cell in `dt` (its power cell when `dt` is
/// regular; a hidden vertex's list is empty): a superset of those meeting it (see the module
/// docs). `None` when `dt` is not 3-dimensional.
pub fn cell_candidates(dt: &Delaunay, oracle: &SurfaceOracle, ids: usize) -> Option<Vec<Vec<u32>>> {
    if !dt.is_3d() || ids < 2 {
        return None;
    }
    let surface = oracle.surface();
    let bounds = oracle.bounds();
    let extent = [bounds.min, bounds.max]
        .iter()
        .map(|p| p.x.abs().max(p.y.abs()).max(p.z.abs()))
        .fold(0.0f64, f64::max);
    let scale = 1e-9 * (extent + bounds.diagonal());
    let adj = Neighbors::of(dt, ids, scale);
    // The power of a point to a site (its squared distance when unweighted).
    let power = |v: VertexId, x: DVec3| (dt.position(v) - x).length_squared() - dt.weight(v);
    let mut seen = vec![0u32; ids];
    let mut epoch = 0u32;
    let mut stack: Vec<VertexId> = Vec::new();
    let mut pairs: Vec<(VertexId, u32)> = Vec::new();
    // A live finite vertex to start the first walk from.
    let mut start = (1..ids as VertexId).find(|&v| !adj.row(v).is_empty())?;
    // Per vertex of G, the sample whose cell holds it, once walked to.
    let mut cell_of = vec![INFINITE; surface.positions.len()];
    for t in 0..surface.triangles.len() {
        let c = surface.corners(t);
        let tri = surface.triangles[t];
        let first = tri[0] as usize;
        if cell_of[first] == INFINITE {
            cell_of[first] = nearest_by_walk(&adj, &power, start, c[0]);
        }
        start = cell_of[first];
        epoch += 1;
        seen[start as usize] = epoch;
        stack.clear();
        stack.push(start);
        while let Some(q) = stack.pop() {
            let range = adj.range(q);
            let planes = &adj.planes[range.clone()];
            let mut outside = false;
            // Bit k: plane k has a corner beyond -τ (the flood crosses it). Cells with more
            // than 64 neighbours are crossed to every neighbour.
            let mut cross = 0u64;
            for (k, h) in planes.iter().enumerate() {
                let d = DVec3::new(h[0], h[1], h[2]);
                let (o, tau) = (h[3], h[4]);
                let v = c.map(|x| d.dot(x) - o);
                if v[0] > tau && v[1] > tau && v[2] > tau {
                    outside = true;
                    break;
                }
                if k < 64 && (v[0] > -tau || v[1] > -tau || v[2] > -tau) {
                    cross |= 1u64 << k;
                }
            }
            if outside {
                continue;
            }
            pairs.push((q, t as u32));
            for (k, &n) in adj.list[range].iter().enumerate() {
                if (k >= 64 || cross >> k & 1 == 1) && seen[n as usize] != epoch {
                    seen[n as usize] = epoch;
                    stack.push(n);
                }
            }
        }
    }
    // Counting sort by cell; stable, so each list keeps the triangles' increasing order.
    let mut count = vec![0usize; ids + 1];
    for &(q, _) in &pairs {
        count[q as usize + 1] += 1;
    }
    let mut lists: Vec<Vec<u32>> = (0..ids).map(|q| Vec::with_capacity(count[q + 1])).collect();
    for &(q, t) in &pairs {
        lists[q as usize].push(t);
    }
    Some(lists)
}

/// The Delaunay neighbours of every vertex (finite ones only), in compressed rows, each with
/// its bisector plane `h(x) = d·x − o` (`d = n − q`, `o = d·(q + n)/2`) and tolerance `τ`.
struct Neighbors {
    start: Vec<u32>,
    list: Vec<VertexId>,
    planes: Vec<[f64; 5]>,
}

impl Neighbors {
    fn of(dt: &Delaunay, ids: usize, scale: f64) -> Neighbors {
        let mut count = vec![0u32; ids + 1];
        let edges = |f: &mut dyn FnMut(VertexId, VertexId)| {
            for t in dt.tets() {
                let v = dt.tet_vertices(t);
                for i in 0..4 {
                    for j in 0..4 {
                        if i != j && v[i] != INFINITE && v[j] != INFINITE {
                            f(v[i], v[j]);
                        }
                    }
                }
            }
        };
        edges(&mut |a, _| count[a as usize + 1] += 1);
        for i in 0..ids {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut list = vec![0 as VertexId; count[ids] as usize];
        edges(&mut |a, b| {
            list[fill[a as usize] as usize] = b;
            fill[a as usize] += 1;
        });
        // Each edge is listed once per tetrahedron around it: keep the first of each row
        // (a stamp per vertex id, the row's own id), compacting in place.
        let mut mark = vec![INFINITE; ids];
        let mut start = vec![0u32; ids + 1];
        let mut planes = Vec::with_capacity(list.len() / 4);
        let mut out = 0usize;
        for v in 0..ids {
            let (lo, hi) = (count[v] as usize, count[v + 1] as usize);
            if lo == hi {
                // The infinite vertex (id 0) and ids without a live vertex have no row.
                start[v + 1] = out as u32;
                continue;
            }
            let (pv, wv) = (dt.position(v as VertexId), dt.weight(v as VertexId));
            for k in lo..hi {
                let x = list[k];
                if mark[x as usize] != v as VertexId {
                    mark[x as usize] = v as VertexId;
                    list[out] = x;
                    out += 1;
                    let (pn, wn) = (dt.position(x), dt.weight(x));
                    let d = pn - pv;
                    let plane = match wv == wn {
                        true => [d.x, d.y, d.z, d.dot(0.5 * (pv + pn)), scale * d.length()],
                        false => {
                            // The power bisector of the clip: through a point moved along `d`
                            // by the weights, whose size the tolerance takes in too.
                            let h = HalfSpace::power_bisector(pv, wv, pn, wn);
                            let reach = h.point.abs().max_element();
                            let tau = (scale + 1e-9 * reach) * d.length();
                            [d.x, d.y, d.z, d.dot(h.point), tau]
                        }
                    };
                    planes.push(plane);
                }
            }
            start[v + 1] = out as u32;
        }
        list.truncate(out);
        Neighbors {
            start,
            list,
            planes,
        }
    }

    #[inline]
    fn range(&self, v: VertexId) -> std::ops::Range<usize> {
        self.start[v as usize] as usize..self.start[v as usize + 1] as usize
    }

    #[inline]
    fn row(&self, v: VertexId) -> &[VertexId] {
        &self.list[self.range(v)]
    }
}

/// A nearest vertex of `x` by a greedy walk from `v` in the Delaunay graph: to the nearest
/// neighbour strictly nearer `x` while there is one (the distances decrease strictly, so the
/// walk ends; where it ends no neighbour is nearer, which in a Delaunay triangulation makes it
/// a nearest vertex, up to the rounding of the distances: the flood's tolerance covers that).
/// In a regular triangulation "nearer" is in power: a power cell is the intersection of the
/// halfspaces of its site's neighbours, so a point outside it has less power to one of them.
fn nearest_by_walk(
    adj: &Neighbors,
    power: &impl Fn(VertexId, DVec3) -> f64,
    mut v: VertexId,
    x: DVec3,
) -> VertexId {
    let mut d = power(v, x);
    loop {
        let mut best = None;
        for &n in adj.row(v) {
            let dn = power(n, x);
            if dn < d {
                d = dn;
                best = Some(n);
            }
        }
        match best {
            Some(n) => v = n,
            None => return v,
        }
    }
}
