//! `W = G ∩ V` for a convex Voronoi cell `V = { x : |x - s| <= |x - n_i| for all i }`:
//! the point of `W` furthest from the site `s`, the counts `#v`, `#e`, `#g` of the vertices,
//! edges and triangles of G meeting `V` (VCell, Dey, Li and Ray, IMR 2005, section 2.2) and the
//! number of components of `W` (Disk and VCell both need the furthest point).
//!
//! Math. The cell is an intersection of closed halfspaces `h_i(x) = (n_i - s) · (x - m_i) <= 0`
//! with `m_i = (s + n_i) / 2`. Each triangle of G is clipped by them (Sutherland–Hodgman); the
//! furthest point of `W` from `s` is a vertex of one of the clipped polygons, since distance
//! from a point is convex. The cut at `bounds()` needs no clipping: G lies inside it.
//!
//! Counting. Every vertex, edge and triangle of G meets the convex `V` in a convex set, so
//! `#v - #e + #g` is the Euler characteristic of `W` (the nerve of the closed triangles). The
//! counts are made consistent with each other even in floating point: a vertex is inside iff
//! all its `h_i` (evaluated in `f64`, always from the same inputs) are `<= 0` — closed
//! halfspaces, so a vertex exactly on a bisector belongs to both cells, and since the two cells
//! evaluate exactly negated values, a vertex is never in neither; an edge meets `V` iff its
//! parametric clip is non-empty *or* an endpoint is inside; a triangle iff its clipped polygon is
//! non-empty *or* one of its edges meets `V`. Each vertex (edge) is counted by one canonical
//! triangle containing it, so no global marks are needed.
//!
//! Components: union–find over the triangles meeting `V`, joined across the edges meeting `V`
//! (two pieces of `W` that share a point share a vertex or edge of G meeting `V`, and a vertex
//! in `V` makes all its edges meet `V`). Boundary cycles: see `cell_boundary`.
//!
//! Speed: candidates come from the BVH, skipping nodes outside one halfspace; below a node
//! wholly inside all halfspaces (its box enlarged at build, so its triangles are well inside)
//! triangles are taken whole without tests. A bisector whose halfspace holds a node's whole
//! box holds every box below it, so the traversal carries a mask of the planes still *active*
//! per node and tests only those (`Bvh::for_each_masked_in`): a refinement cell has 15–20
//! planes and the ~50 partial nodes of its search each tested all of them, though near the
//! cell most planes lie beyond the box (the refiner's cell clip without its callees, search
//! included: −22 % of its instructions on a bumpy torus at 8.9k vertices, −9 % at 30k; the
//! same candidates up to rounding below the boxes' margin). For the others the corners' plane values are
//! computed once, and only the planes that cut the triangle clip it.
//!
//! Per patch (feature protection, `ClipScratch::patch_table` set): each triangle meeting `V`
//! is recorded with its corners in `V` and edges meeting it, and `patch_pieces` cuts the
//! answer into the patches of G (`CellClip::patches`, `CellClip::polyline_pieces`).
//!
//! See also: `halfspace` (the clipping kit and tie rule), `clip_facet`.

use super::bvh_queries::Region;
use super::cell_boundary::boundary_pieces;
use super::halfspace::{clip_interval, clip_polygon, find, set_planes, HalfSpace};
use super::oracle::{CellClip, ClipScratch, SurfaceOracle};
use crate::geom::{Aabb, DVec3};

/// What one triangle contributes to the answer.
struct TriangleClip {
    meets: bool,
    edge_meets: [bool; 3],
    corner_in: [bool; 3],
}

impl TriangleClip {
    /// Corners in the cell (bits 0–2) and edges meeting it (bits 3–5), for `patch_pieces`.
    fn bits(&self) -> u8 {
        (0..3).fold(0, |b, k| {
            b | (self.corner_in[k] as u8) << k | (self.edge_meets[k] as u8) << (k + 3)
        })
    }

    const OUTSIDE: TriangleClip = TriangleClip {
        meets: false,
        edge_meets: [false; 3],
        corner_in: [false; 3],
    };
}

/// The furthest distance so far and its square (`[-1, -1]` before any point).
type Best = [f64; 2];

/// Keeps `x` (of triangle `t`) when it is further from `site` than the best so far. The
/// distance is `sqrt` of the squared length (as `length()` computes it); since a correctly
/// rounded `sqrt` is monotone, a squared length not above the best one cannot win, and its
/// `sqrt` is skipped.
#[inline]
fn consider(x: DVec3, t: u32, site: DVec3, best: &mut Best, furthest: &mut Option<(DVec3, u32)>) {
    let d2 = (x - site).length_squared();
    if d2 <= best[1] {
        return;
    }
    let d = d2.sqrt();
    if d > best[0] {
        *best = [d, d2];
        *furthest = Some((x, t));
    }
}

/// The parametric clip of the edge from corner `p` to corner `q` of a triangle, from the
/// corners' precomputed plane values (`values[i][k]`: plane `i`, corner `k`).
fn segment_meets_values(values: &[[f64; 3]], p: usize, q: usize) -> bool {
    clip_interval(values.iter().map(|v| (v[p], v[q]))).is_some()
}

impl SurfaceOracle {
    /// `W = G ∩ V` for the cell of `site` against `neighbors` (see the module docs).
    /// Non-finite neighbours are ignored (they bound nothing); a non-finite site gives an empty
    /// answer.
    /// `cell_box` must contain `V ∩ bounds()` (pass `bounds()` for an unbounded cell).
    pub fn clip_cell(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        cell_box: Aabb,
        scratch: &mut ClipScratch,
    ) -> CellClip {
        scratch.count_cycles = true;
        self.clip_cell_with(site, neighbors, cell_box, scratch)
    }

    /// [`SurfaceOracle::clip_cell`], counting boundary cycles when `scratch.count_cycles`.
    fn clip_cell_with(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        cell_box: Aabb,
        scratch: &mut ClipScratch,
    ) -> CellClip {
        let skip = std::mem::take(&mut scratch.skip);
        if !site.is_finite() {
            return CellClip {
                empty: true,
                ..CellClip::default()
            };
        }
        set_planes(scratch, site, neighbors, 1);
        let mut candidates = std::mem::take(&mut scratch.candidates);
        candidates.clear();
        let query = cell_box.expand(1e-9 * self.bounds.diagonal());
        let planes = std::mem::take(&mut scratch.planes);
        // Every triangle meeting V overlaps `query` (it contains V ∩ bounds()), so the
        // traversal may start at the query's entry node (`bvh_grid`).
        let push = |i: usize, inside: bool| candidates.push(self.bvh.order[i] << 1 | inside as u32);
        if !planes.is_empty() && planes.len() <= 64 {
            // A node wholly inside a bisector's halfspace leaves it out of its subtree's tests.
            let all = if planes.len() == 64 {
                u64::MAX
            } else {
                (1u64 << planes.len()) - 1
            };
            self.bvh.for_each_masked_in(
                &query,
                all,
                |b, active| cell_region_masked(&planes, &query, b, active),
                push,
            );
        } else {
            self.bvh
                .for_each_classified_in(&query, |b| cell_region(&planes, &query, b), push);
        }
        scratch.planes = planes;
        candidates.sort_unstable();
        if !skip.is_empty() {
            candidates.retain(|c| skip.binary_search(&(c >> 1)).is_err());
        }
        let clip = self.clip_candidates(site, &candidates, scratch, true);
        scratch.candidates = candidates;
        clip
    }

    /// [`SurfaceOracle::clip_cell`] over the given candidate triangles only (sorted ids), which
    /// must include every triangle meeting the cell — for instance the triangles that met a
    /// cell containing this one (Voronoi cells only shrink as points are inserted, and a new
    /// point's cell lies in the old cells of its Delaunay neighbours). Puts the triangles that
    /// meet the cell into `meeting` (cleared first), ready for the next call.
    pub fn clip_cell_among(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        candidates: &[u32],
        scratch: &mut ClipScratch,
        meeting: &mut Vec<u32>,
    ) -> CellClip {
        meeting.clear();
        if !site.is_finite() {
            return CellClip {
                empty: true,
                ..CellClip::default()
            };
        }
        set_planes(scratch, site, neighbors, 1);
        let mut codes = std::mem::take(&mut scratch.candidates);
        codes.clear();
        codes.extend(candidates.iter().map(|&t| t << 1));
        scratch.count_cycles = false;
        let clip = self.clip_candidates(site, &codes, scratch, true);
        scratch.candidates = codes;
        collect_meeting(scratch, meeting);
        clip
    }

    /// [`SurfaceOracle::clip_cell`], also putting the triangles that meet the cell into
    /// `meeting` (cleared first; sorted), for later [`SurfaceOracle::clip_cell_among`] calls.
    pub fn clip_cell_tracked(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        cell_box: Aabb,
        scratch: &mut ClipScratch,
        meeting: &mut Vec<u32>,
    ) -> CellClip {
        meeting.clear();
        scratch.count_cycles = false;
        let clip = self.clip_cell_with(site, neighbors, cell_box, scratch);
        if site.is_finite() {
            collect_meeting(scratch, meeting);
        }
        clip
    }

    /// [`SurfaceOracle::clip_cell`] over all triangles without the BVH (for tests).
    pub fn clip_cell_brute(
        &self,
        site: DVec3,
        neighbors: &[DVec3],
        scratch: &mut ClipScratch,
    ) -> CellClip {
        set_planes(scratch, site, neighbors, 1);
        let all: Vec<u32> = (0..self.surface.triangles.len() as u32)
            .map(|t| t << 1)
            .collect();
        scratch.count_cycles = true;
        self.clip_candidates(site, &all, scratch, false)
    }

    /// Clips the sorted candidate triangles (`id << 1 | wholly inside`) and assembles the
    /// answer. `cached`: evaluate the planes once per vertex of G (`PlaneCache`) rather than
    /// once per triangle corner; both give the same values and so the same answer (the
    /// per-triangle evaluation is the brute-force reference).
    fn clip_candidates(
        &self,
        site: DVec3,
        cands: &[u32],
        scratch: &mut ClipScratch,
        cached: bool,
    ) -> CellClip {
        let mut out = CellClip::default();
        let mut best: Best = [-1.0, -1.0];
        let s = &self.surface;
        let cached = cached && scratch.cache.reset(&scratch.planes, s.positions.len());
        scratch.index.reset(s.triangles.len(), cands);
        scratch.parent.clear();
        scratch.parent.extend(0..cands.len() as u32);
        scratch.flags.clear();
        if scratch.count_cycles {
            scratch.boundary.clear(s.edges.len());
        }
        let record = scratch.patch_table.is_some();
        scratch.records.clear();
        for (i, &code) in cands.iter().enumerate() {
            let t = code >> 1;
            let clip = if code & 1 == 1 {
                self.inside_triangle(t, site, &mut best, &mut out.furthest)
            } else if cached {
                self.clip_triangle_cached(t, site, scratch, &mut best, &mut out.furthest)
            } else {
                self.clip_triangle(t, site, scratch, &mut best, &mut out.furthest)
            };
            scratch.flags.push(clip.meets as u8);
            if !clip.meets {
                continue;
            }
            out.triangles += 1;
            if record {
                scratch.records.push((t, clip.bits()));
            }
            for k in 0..3 {
                let v = s.triangles[t as usize][k];
                // An open G's boundary vertices and edges are left out (`CellClip::vertices`).
                if clip.corner_in[k]
                    && self.vertex_triangle[v as usize] == t
                    && !self.boundary_vertex[v as usize]
                {
                    out.vertices += 1;
                }
                let e = s.triangle_edges[t as usize][k];
                if clip.edge_meets[k]
                    && self.edge_triangle(e) == t
                    && s.edge_triangles[e as usize][1] != u32::MAX
                {
                    out.edges += 1;
                }
            }
            self.join_across_edges(t, i as u32, &clip, scratch);
        }
        out.components = (0..cands.len())
            .filter(|&i| scratch.flags[i] == 1 && find(&mut scratch.parent, i as u32) == i as u32)
            .count();
        out.boundary_cycles = scratch.count_cycles.then(|| scratch.boundary.cycles());
        if let Some(table) = &scratch.patch_table {
            // Feature protection: W cut into patches (`patch_pieces`).
            (out.patches, out.polyline_pieces) = super::patch_pieces::cell_pieces(
                table,
                s,
                &self.vertex_triangle,
                &scratch.records,
                &mut scratch.parent,
            );
        }
        out.empty = out.triangles == 0;
        out.furthest_dist = best[0].max(0.0);
        out
    }

    /// Clips triangle `t` by the planes in `scratch`, updating the furthest point. The values
    /// of the three corners against every plane are computed once; a triangle inside every
    /// halfspace or outside one of them needs no clipping, and only the planes that cut the
    /// triangle are used by Sutherland–Hodgman.
    fn clip_triangle(
        &self,
        t: u32,
        site: DVec3,
        scratch: &mut ClipScratch,
        best: &mut Best,
        furthest: &mut Option<(DVec3, u32)>,
    ) -> TriangleClip {
        let c = self.surface.corners(t as usize);
        scratch.values.clear();
        scratch.cut_planes.clear();
        scratch.cut_index.clear();
        let mut corner_in = [true; 3];
        for (i, h) in scratch.planes.iter().enumerate() {
            let v = c.map(|x| h.value(x));
            let out = v.map(|x| x > 0.0);
            if out == [true; 3] {
                return TriangleClip::OUTSIDE;
            }
            for k in 0..3 {
                corner_in[k] &= !out[k];
            }
            if out != [false; 3] {
                scratch.cut_planes.push(*h);
                scratch.cut_index.push(i);
                scratch.values.push(v);
            }
        }
        self.finish_clip(t, c, corner_in, site, scratch, best, furthest)
    }

    /// [`SurfaceOracle::clip_triangle`] from the per-vertex plane values of `scratch.cache`:
    /// the outside masks of the corners decide "outside one plane", "inside all" and the
    /// cutting planes (ascending, as the per-triangle loop finds them) with a few bit
    /// operations.
    fn clip_triangle_cached(
        &self,
        t: u32,
        site: DVec3,
        scratch: &mut ClipScratch,
        best: &mut Best,
        furthest: &mut Option<(DVec3, u32)>,
    ) -> TriangleClip {
        let c = self.surface.corners(t as usize);
        let tri = self.surface.triangles[t as usize];
        let cache = &mut scratch.cache;
        let slots = [0, 1, 2].map(|k| cache.slot(tri[k], c[k]));
        let masks = slots.map(|slot| cache.mask(slot));
        if masks[0] & masks[1] & masks[2] != 0 {
            return TriangleClip::OUTSIDE;
        }
        let corner_in = masks.map(|m| m == 0);
        scratch.values.clear();
        scratch.cut_planes.clear();
        scratch.cut_index.clear();
        let mut cut = masks[0] | masks[1] | masks[2];
        while cut != 0 {
            let i = cut.trailing_zeros() as usize;
            cut &= cut - 1;
            scratch.cut_planes.push(scratch.planes[i]);
            scratch.cut_index.push(i);
            scratch.values.push(slots.map(|slot| cache.value(slot, i)));
        }
        self.finish_clip(t, c, corner_in, site, scratch, best, furthest)
    }

    /// The rest of a triangle clip once the cutting planes (`scratch.cut_planes`, their ids
    /// `cut_index` and corner values `values`) are known: edges meeting the cell, boundary
    /// pieces, the clipped polygon and its furthest vertex.
    #[allow(clippy::too_many_arguments)]
    fn finish_clip(
        &self,
        t: u32,
        c: [DVec3; 3],
        corner_in: [bool; 3],
        site: DVec3,
        scratch: &mut ClipScratch,
        best: &mut Best,
        furthest: &mut Option<(DVec3, u32)>,
    ) -> TriangleClip {
        let s = &self.surface;
        let tri = s.triangles[t as usize];
        let mut edge_meets = [true; 3];
        if scratch.cut_planes.is_empty() {
            for &x in &c {
                consider(x, t, site, best, furthest);
            }
            return TriangleClip {
                meets: true,
                edge_meets,
                corner_in,
            };
        }
        for (k, meets) in edge_meets.iter_mut().enumerate() {
            // Canonical direction lo -> hi so both triangles of the edge agree.
            let j = (k + 1) % 3;
            let (p, q) = if tri[k] < tri[j] { (k, j) } else { (j, k) };
            *meets = corner_in[p] || corner_in[q] || segment_meets_values(&scratch.values, p, q);
        }
        if scratch.count_cycles {
            boundary_pieces(
                &s.triangle_edges[t as usize],
                &scratch.values,
                &scratch.cut_index,
                &mut scratch.boundary,
            );
        }
        scratch.poly.clear();
        scratch.poly.extend_from_slice(&c);
        clip_polygon(
            &scratch.cut_planes,
            scratch.values[0],
            &mut scratch.poly,
            &mut scratch.poly_next,
            &mut scratch.poly_values,
        );
        for &x in &scratch.poly {
            consider(x, t, site, best, furthest);
        }
        TriangleClip {
            meets: !scratch.poly.is_empty() || edge_meets.iter().any(|&m| m),
            edge_meets,
            corner_in,
        }
    }

    /// A triangle in a BVH node wholly inside the cell (the node box, enlarged at build, keeps
    /// such triangles well away from every bisector, so per-corner tests would agree).
    fn inside_triangle(
        &self,
        t: u32,
        site: DVec3,
        best: &mut Best,
        furthest: &mut Option<(DVec3, u32)>,
    ) -> TriangleClip {
        for x in self.surface.corners(t as usize) {
            consider(x, t, site, best, furthest);
        }
        TriangleClip {
            meets: true,
            edge_meets: [true; 3],
            corner_in: [true; 3],
        }
    }

    /// Unions triangle `t` (candidate `me`) with its neighbours across the edges of `t` that
    /// meet the cell.
    fn join_across_edges(&self, t: u32, me: u32, clip: &TriangleClip, scratch: &mut ClipScratch) {
        for k in 0..3 {
            if !clip.edge_meets[k] {
                continue;
            }
            let e = self.surface.triangle_edges[t as usize][k];
            let [t0, t1] = self.surface.edge_triangles[e as usize];
            let other = if t0 == t { t1 } else { t0 };
            // `u32::MAX`: a boundary edge of an open G, no neighbour.
            if let Some(j) = (other != u32::MAX)
                .then(|| scratch.index.get(other))
                .flatten()
            {
                let parent = &mut scratch.parent;
                let (ra, rb) = (find(parent, me), find(parent, j));
                parent[ra as usize] = rb;
            }
        }
    }
}

/// The triangles of the last clip's candidates (`id << 1 | inside` codes) that met the cell.
fn collect_meeting(scratch: &ClipScratch, meeting: &mut Vec<u32>) {
    meeting.extend(
        scratch
            .candidates
            .iter()
            .zip(&scratch.flags)
            .filter(|(_, &f)| f == 1)
            .map(|(&c, _)| c >> 1),
    );
}

/// [`cell_region`] over the `active` planes only (bit `i`: plane `i`), in ascending order:
/// `None` when the box is outside, else the active planes that cut the box or lie beyond
/// part of it (a plane with the whole box on its inner side is dropped from the mask; the
/// boxes below lie inside it too).
#[inline(always)]
fn cell_region_masked(planes: &[HalfSpace], query: &Aabb, b: &Aabb, active: u64) -> Option<u64> {
    if !b.overlaps(query) {
        return None;
    }
    let mut left = active;
    let mut todo = active;
    while todo != 0 {
        let i = todo.trailing_zeros() as usize;
        todo &= todo - 1;
        let (lo, hi) = planes[i].box_range(b);
        if lo > 0.0 {
            return None;
        }
        if hi <= 0.0 {
            left &= !(1u64 << i);
        }
    }
    Some(left)
}

/// Where a BVH box lies relative to the cell (cut to the query box).
fn cell_region(planes: &[HalfSpace], query: &Aabb, b: &Aabb) -> Region {
    if !b.overlaps(query) {
        return Region::Outside;
    }
    let mut inside = true;
    for h in planes {
        let (lo, hi) = h.box_range(b);
        if lo > 0.0 {
            return Region::Outside;
        }
        inside &= hi <= 0.0;
    }
    if inside {
        Region::Inside
    } else {
        Region::Partial
    }
}
