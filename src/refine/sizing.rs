//! A sizing field `H` on G: an estimate of G's local feature size, computed once from G itself,
//! that bounds the pole distance `h_q` of GeomRecov at any density.
//!
//! # Why
//! The pole criterion `r(t) ≤ 12λ h_q` (Dey–Li–Ray section 3, step 3(ii)) grades the mesh by the
//! local feature size of the *smooth* surface G approximates. It reads `h_q` from the poles of
//! the current sample Q. Once Q is finer than G's facets, `Vor Q` starts to see G's own creases
//! (a piecewise-flat G has a medial axis touching every concave edge), so `h_q` collapses and the
//! resolution floor (see [`super::geometry`]) has to switch the criterion off: below that point
//! halving λ no longer refines. `H` gives the criterion a second reading that does not depend on
//! Q: triangles must satisfy `r(t) ≤ 12λ·s·H(q)` as well, where `s` is the size scale
//! ([`super::Params::size_scale`], 1 unless a target vertex count chose another).
//!
//! # How (Amenta–Bern, *Surface reconstruction by Voronoi filtering*, 1999; Dey's cocone work)
//! 1. `Del P`, the Delaunay tetrahedralization ([`crate::delaunay`]) of an *adaptive sample* `P` of
//!    G's *separated* vertices (below), each point moved by less than `10⁻⁶ e(v)` per coordinate
//!    (`e(v)` of step 3) in a direction drawn from a hash of its index. Marching-cubes and
//!    grid-like samplings are full of exactly cospherical points, on which the in-sphere test falls
//!    to its exact stage and the symbolic perturbation; the jitter keeps almost all tests in the
//!    floating-point filter (mc_genus2: the build 10–30 % faster). A pole moves by about the
//!    jitter, far below the field's own tolerance.
//!
//!    **The adaptive sample.** The poles of an ε-sample approximate the medial axis once ε is a
//!    small fraction of the local feature size (Amenta–Bern), so where G is much denser than its
//!    features, most of its vertices add nothing to the field but the cost of a tetrahedralization
//!    of all of them (14–50 % of a default run on such inputs). `P` is chosen on nested grids over
//!    G's box, from cells of 1/8 of its largest extent down by halves: each cell holding vertices
//!    still *active* is represented by its smallest-indexed vertex `u` (so the samples of a coarser
//!    level stay in the finer ones), the representatives are inserted, and a cell of side `a` is
//!    settled when `lfs(u)` read from the poles of the current `Del P` is at least `8a` and every
//!    normal of G in the cell is within 25.8° of `u`'s (a smooth patch, sampled at an eighth of its
//!    feature size); else its vertices stay active for the next level. A cell with one vertex, or
//!    of side at most `2e(u)`, is taken whole. The vertices of settled cells are not in `P`; they
//!    get `H` from step 4. When more than a quarter of V(G) would be sampled, the levels stop and
//!    `P` becomes what is sampled plus every active vertex, built in one bulk build: all separated
//!    vertices when nothing was settled, the field of their full tetrahedralization bit for bit
//!    (bunny, spot, fandisk, mc_genus2 and two_spheres: their features are within a few of G's
//!    edges, the outputs were unchanged by the adaptive sample). On a dense smooth input it samples
//!    4–20 % of V(G) (bumpy torus, 250k triangles: 0.86 → 0.29 CPU s, median `H` +5 %, `∫1/H²`
//!    −8 %; bumpy sphere, 638k triangles: 2.14 → 0.39 s, `∫1/H²` −1 %). The settling test is the
//!    one place where the field is coarser than the full one: a sparser sample's poles lie slightly
//!    further out, so `H` there is a few per cent larger.
//!
//!    **Separation** (issue 12: noisy inputs). Only *separated* vertices enter `P`: in index order,
//!    a vertex is left out when an earlier kept one is within `½ρ(v)` of it along G's edges (`ρ`
//!    G's resolution, step 3). The reason is the bisector of two close samples. Let `u` be a
//!    neighbour of `v` at distance `d`, off `v`'s tangent plane by `η = |n·(u − v)|`: the point
//!    `v + t·n` is as far from `u` as from `v` at `t = d²/2η`, so `v`'s Voronoi cell, and with it
//!    the pole on that side, ends within `d²/2η` of `v`. On a smooth surface of curvature radius
//!    `R`, `η ≈ d²/2R` and the bound is `R` itself, whatever `d` (this is why the poles of a dense
//!    sample approach the medial axis). But where G's vertices carry an error `η` of their own, the
//!    bound is `d²/2η` however flat the surface: the poles report a feature of that size. Marching
//!    cubes and marching tetrahedra interpolate each vertex on a grid edge, with an error of a few
//!    per cent of the grid up to a third of it (the noisy blob below, against its vertices
//!    projected onto the implicit surface: 0.02ρ median, 0.19ρ at the 99th percentile, 0.37ρ at
//!    most), and they put vertices at distances far below the grid wherever the surface passes near
//!    a grid point (`d` down to 10⁻⁴ of the diagonal), so the field made every cluster a feature of
//!    about `ρ`, and the 1-Lipschitz pass of step 4 spread it over a feature size around: on a
//!    marching-tetrahedra mesh of three metaballs and a ring (100k triangles), `H` was 0.26×
//!    (median) the field of the same mesh with its vertices projected onto the implicit surface,
//!    and the default run made 64,623 vertices where the projected mesh made 4,168. This is the
//!    sampling condition of the theory on noisy samples: Dey and Goswami (*Provable surface
//!    reconstruction from noisy samples*, 2006) ask the noise to be `O(ε²)` of the local feature
//!    size for a sample whose points are *at least* a fraction of `ε·lfs` apart, and filter the
//!    small Delaunay balls that noise makes between closer points; for Amenta–Bern's poles the same
//!    bound `d²/2η` says a pair closer than G's resolution carries no feature size, only its error.
//!    So `P` keeps its points at least `½ρ` apart (`SEPARATION`, in G's edge graph, which is never
//!    shorter than the straight distance). A vertex left out takes the pole distance of the kept
//!    vertex that was that close (its *representative*: their cells are one cell of `Vor P`),
//!    floored at its own `ρ`; the pinch bound of any pair of `P` is at least `ρ²/8η`. Measured
//!    (`∫dA/H²`, the count at a given λ; default outputs): the blob above 4,926 → 1,017, median `H`
//!    0.26× → 0.52× the projected mesh's field before, 64,623 → 15,056 vertices (the projected mesh
//!    4,168 → 2,721, its clusters are gone from its field too; what is left is the error of
//!    vertices further apart than `½ρ`, below). On two_spheres (marching cubes, radii 0.9 and 0.5)
//!    the median of `H` over the true local feature size goes 0.74 → 0.94, so its default output
//!    has 690 → 427 vertices; mc_genus2 7,381 → 5,925. Models without vertices closer than half
//!    their resolution are unchanged (the bunny bit for bit, bumpy tori of `gen_surface.py`;
//!    fandisk 19,084 → 19,054 vertices, spot 6,863 → 6,612, a bumpy UV sphere 1,195 → 1,166, from
//!    their few short edges: the UV sphere's at its poles). A separation of `ρ` would take the blob
//!    to 394 (6,178 vertices; measured with the left-out vertices' `H` from step 4 alone), but the
//!    bunny, whose features are within a few of its edges, to 410 → 185: a coarse clean mesh and a
//!    noisy dense one look alike one edge at a time (a quadric fitted to a vertex's two rings
//!    leaves residuals of 0.07ρ median on the bunny, 0.016ρ on the noisy blob); the error between
//!    separated vertices would need an estimate of the noise at a scale above G's, which this field
//!    does not make.
//!
//!    Everything here depends only on the working coordinates (cells relative to G's box) and
//!    the vertex indices, so it scales with the frame (power-of-two scaling is exact) and the
//!    field stays bit-identical; insertion order is the spatial order of each level's batch.
//! 2. At each vertex `v` with area-weighted normal `n`, the poles are the Voronoi vertices of
//!    `v`'s cell (circumcentres of the tetrahedra around it) furthest from `v` on the side `n`
//!    points to and on the other side (an unbounded cell is unbounded on the side its hull
//!    facets face). For a sample of a smooth surface the poles approximate the medial axis, so
//!    the distance to the nearer pole, `lfs(v)`, estimates the local feature size.
//! 3. `H(v) = max(lfs(v), ρ(v))` with `ρ(v)` G's local resolution ([`resolution`]): the mean
//!    length `e(v)` of G's edges at `v`, lifted to a ½-Lipschitz envelope where G's vertices
//!    cluster. G carries no information below its own edges, and this floor keeps the field
//!    from chasing G's creases and the noise of its clustered vertices.
//! 4. `H` is made 1-Lipschitz along G's edges, `H(v) ≤ H(u) + |uv|` (a multi-source Dijkstra
//!    pass), as the true local feature size is; an unbounded side (a flat region, the hull) gets
//!    its size from its neighbours.
//! 5. At a point of G, `H` is read barycentrically on the triangle of G that contains it.
//!
//! Cost: the separation (a Dijkstra within `⅔ρ(v)` of each kept vertex: a few vertices), one
//! Delaunay build of the adaptive sample (at most about a quarter of G's vertices, else all
//! separated ones), per level a star walk per tested representative or, when they are more than a
//! quarter of the level's sample, one pass over its tetrahedra (each circumcentre once instead of
//! once per star it is in; the same offers, so the same decisions), one pass over the final
//! tetrahedra (natively with the `parallel` feature their circumcentres are computed on the thread
//! pool, in chunks, and offered in order) and a Dijkstra over G's edges, once per run. Where
//! nothing settles (mc_genus2 before the separation: levels 3–6 insert 6,282 representatives and
//! test 7,309 flat cells, settling 324 vertices, before level 7 would pass a quarter of V(G)), the
//! levels' tetrahedralization is discarded for the bulk build: that is the 0.31 → 0.40 s of the
//! adaptive sample on that model, now less by the one pass at level 6 (5,853 tests).

use crate::delaunay::{spatial_order, Delaunay, Insertion, StarScratch, INFINITE};
use crate::geom::DVec3;
use crate::surface::Surface;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The sizing field `H` at G's vertices (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct SizingField {
    /// `H` per vertex of G.
    pub vertex: Vec<f64>,
}

impl SizingField {
    /// Estimates `H` from the poles of G's vertices (module docs, steps 1–4).
    pub fn from_surface(s: &Surface) -> SizingField {
        let n = s.positions.len();
        let edge = vertex_edge_length(s);
        let rho = resolution(s);
        let unit = unit_normals(s);
        let points = jittered(s, &edge);
        let rep = separated(s, &rho);
        let keep: Vec<bool> = (0..n).map(|v| rep[v] as usize == v).collect();
        let (dt, ids) = adaptive_sample(s, &points, &unit, &edge, &keep);
        let mut id_normal = vec![DVec3::ZERO; dt.num_vertices() + 1];
        for (v, id) in ids.iter().enumerate() {
            if let Some(id) = *id {
                id_normal[id as usize] = unit[v];
            }
        }
        let lfs = if dt.is_3d() {
            pole_distances(&dt, &id_normal)
        } else {
            Vec::new()
        };
        let mut h = vec![f64::INFINITY; n];
        for v in 0..n {
            // A vertex left out by the separation reads its representative's poles.
            if let Some(id) = ids[rep[v] as usize] {
                let lfs = if dt.is_3d() {
                    lfs[id as usize]
                } else {
                    f64::INFINITY
                };
                h[v] = lfs.max(rho[v]);
            }
        }
        lipschitz(s, &mut h);
        // A component with no bounded estimate at all (a single flat piece): its diagonal.
        let diag = s.bbox.diagonal();
        for x in &mut h {
            if !x.is_finite() {
                *x = diag;
            }
        }
        SizingField { vertex: h }
    }

    /// `H` at `p`, a point of G's triangle `t` (barycentric, clamped to the triangle).
    pub fn at(&self, s: &Surface, t: u32, p: DVec3) -> f64 {
        let tri = s.triangles[t as usize];
        let [a, b, c] = s.corners(t as usize);
        let w = barycentric(p, a, b, c);
        w[0] * self.vertex[tri[0] as usize]
            + w[1] * self.vertex[tri[1] as usize]
            + w[2] * self.vertex[tri[2] as usize]
    }

    /// `∫_G dA / H²`, by the mean of `1/H²` at each triangle's corners times its area: the
    /// number of vertices of a mesh with triangles of circumradius `∝ H` is proportional to it
    /// (used by [`super::target`]).
    pub fn inverse_square_integral(&self, s: &Surface) -> f64 {
        s.triangles
            .iter()
            .enumerate()
            .map(|(t, tri)| {
                let [a, b, c] = s.corners(t);
                let area = 0.5 * (b - a).cross(c - a).length();
                let mean = tri
                    .iter()
                    .map(|&v| 1.0 / (self.vertex[v as usize] * self.vertex[v as usize]))
                    .sum::<f64>()
                    / 3.0;
                area * mean
            })
            .sum()
    }
}

/// The unit area-weighted normal of G at each vertex (module docs, step 2).
fn unit_normals(s: &Surface) -> Vec<DVec3> {
    let mut normal = vec![DVec3::ZERO; s.positions.len()];
    for tri in &s.triangles {
        let [a, b, c] = tri.map(|v| s.positions[v as usize]);
        let area_normal = (b - a).cross(c - a);
        for &v in tri {
            normal[v as usize] += area_normal;
        }
    }
    normal.iter().map(|n| n.normalize_or_zero()).collect()
}

/// The jitter of step 1, as a fraction of `e(v)`.
const JITTER: f64 = 1e-6;

/// G's vertices for step 1, each coordinate of `v` moved by less than `JITTER·e(v)` by an
/// amount drawn from a hash of `v`'s index (module docs, step 1).
fn jittered(s: &Surface, edge: &[f64]) -> Vec<DVec3> {
    s.positions
        .iter()
        .zip(edge)
        .enumerate()
        .map(|(i, (&p, &e))| {
            let [x, y, z] = [0, 1, 2].map(|k| unit_hash(3 * i as u64 + k));
            p + DVec3::new(x, y, z) * (JITTER * e)
        })
        .collect()
}

/// A value in `[-1, 1)` from `k` (SplitMix64).
fn unit_hash(k: u64) -> f64 {
    let mut z = k.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// `e(v)`, the mean length of G's edges at each vertex: G's local resolution (module docs,
/// step 3).
pub fn vertex_edge_length(s: &Surface) -> Vec<f64> {
    let n = s.positions.len();
    let mut sum = vec![0.0f64; n];
    let mut count = vec![0u32; n];
    for &[a, b] in &s.edges {
        let len = (s.positions[a as usize] - s.positions[b as usize]).length();
        for v in [a, b] {
            sum[v as usize] += len;
            count[v as usize] += 1;
        }
    }
    sum.iter()
        .zip(&count)
        .map(|(&x, &k)| x / k.max(1) as f64)
        .collect()
}

/// G's local edge length on each of its triangles, the scale of the pole criterion's
/// resolution floor (`refine::geometry`): the largest resolution `ρ(v)` ([`resolution`]) of
/// its corners. Not the
/// triangle's own mean edge: a tiny or sliver facet (marching cubes makes many) sits among
/// facets of the usual size, and the creases it makes with them — which `Vor Q` sees once the
/// sample is finer — are at their scale; with its own edges as the floor, the pole criterion
/// chased those creases down to the size floor (mc_genus2 at λ 0.0025, one triangle left).
pub fn resolution_scale(s: &Surface) -> Vec<f64> {
    let e = resolution(s);
    s.triangles
        .iter()
        .map(|t| t.iter().map(|&v| e[v as usize]).fold(0.0, f64::max))
        .collect()
}

/// The furthest Voronoi vertex of a site's cell on each side of its normal (module docs, step
/// 2).
#[derive(Clone, Copy, Default)]
struct Far {
    plus: f64,
    minus: f64,
}

impl Far {
    /// Offers a Voronoi vertex in direction `dir` at distance `dist` from a site with unit
    /// normal `normal`.
    fn offer(&mut self, normal: DVec3, dir: DVec3, dist: f64) {
        let side = dir.dot(normal);
        if side > 0.0 {
            self.plus = self.plus.max(dist);
        } else if side < 0.0 {
            self.minus = self.minus.max(dist);
        }
    }

    /// The distance to the nearer pole (infinite when neither side has a Voronoi vertex).
    fn distance(self) -> f64 {
        match (self.plus > 0.0, self.minus > 0.0) {
            (true, true) => self.plus.min(self.minus),
            (true, false) => self.plus,
            (false, true) => self.minus,
            (false, false) => f64::INFINITY,
        }
    }
}

/// The Voronoi vertex dual to tetrahedron `t`, offered to each of its sites `v` as
/// `f(v, direction, distance)`: a finite tetrahedron's circumcentre, or, for a hull facet, the
/// facet's outward normal at infinite distance (the cells of its vertices are unbounded that
/// way).
fn offer_tet(dt: &Delaunay, t: u32, mut f: impl FnMut(u32, DVec3, f64)) {
    let verts = dt.tet_vertices(t);
    if let Some(inf) = verts.iter().position(|&v| v == INFINITE) {
        let facet = dt.facet_vertices(t, inf);
        let [a, b, c] = facet.map(|v| dt.position(v));
        let nb = dt.tet_neighbors(t)[inf];
        let apex = dt.position(dt.tet_vertices(nb)[dt.mirror_index(t, inf)]);
        let mut d = (b - a).cross(c - a);
        if d.dot(apex - a) > 0.0 {
            d = -d;
        }
        for v in facet {
            f(v, d, f64::INFINITY);
        }
    } else {
        let c = dt.circumcenter(t);
        if !c.is_finite() {
            return;
        }
        for v in verts {
            let p = dt.position(v);
            f(v, c - p, (c - p).length());
        }
    }
}

/// Per vertex `id` of `dt` (indexed by id), the distance to the nearer of its two poles
/// (module docs, step 2), with `normal[id]` the unit normal of G there. One pass over the
/// tetrahedra: each Voronoi vertex (circumcentre) is computed once and offered to its four
/// sites, instead of once per site in a walk around each vertex.
fn pole_distances(dt: &Delaunay, normal: &[DVec3]) -> Vec<f64> {
    let tets: Vec<u32> = dt.tets().collect();
    let mut far = vec![Far::default(); dt.num_vertices() + 1];
    // The Voronoi vertices are computed in chunks (on the pool with `parallel`) and offered
    // serially in tetrahedron order; a maximum does not depend on the order anyway.
    for part in tets.chunks(1 << 14) {
        let offers = |&t: &u32| {
            let mut out = [(0u32, DVec3::ZERO, 0.0f64); 4];
            let mut k = 0;
            offer_tet(dt, t, |v, dir, dist| {
                out[k] = (v, dir, dist);
                k += 1;
            });
            (out, k)
        };
        #[cfg(all(feature = "parallel", not(target_arch = "wasm32")))]
        let offered: Vec<_> = {
            use rayon::prelude::*;
            part.par_iter().map(offers).collect()
        };
        #[cfg(not(all(feature = "parallel", not(target_arch = "wasm32"))))]
        let offered: Vec<_> = part.iter().map(offers).collect();
        for (out, k) in offered {
            for &(v, dir, dist) in &out[..k] {
                far[v as usize].offer(normal[v as usize], dir, dist);
            }
        }
    }
    far.into_iter().map(Far::distance).collect()
}

/// The pole distance of one vertex `v` of `dt` with unit normal `normal`, from its star.
fn pole_distance(
    dt: &Delaunay,
    v: u32,
    normal: DVec3,
    scratch: &mut StarScratch,
    star: &mut Vec<u32>,
) -> f64 {
    dt.star_into(v, scratch, star);
    let mut far = Far::default();
    for &t in star.iter() {
        offer_tet(dt, t, |u, dir, dist| {
            if u == v {
                far.offer(normal, dir, dist)
            }
        });
    }
    far.distance()
}

/// Vertices of G closer than `SEPARATION·ρ` along its edges to a vertex of `P` are left out of
/// `P` (module docs, step 1, "Separation").
const SEPARATION: f64 = 0.5;

/// The coarsest grid of the adaptive sample: cells of `1/2^COARSEST` of G's largest extent.
const COARSEST: u32 = 3;

/// A cell of side `a` is resolved by its representative `u` when `lfs(u) ≥ RESOLVED·a`.
const RESOLVED: f64 = 8.0;

/// ... and when every normal of G in the cell is within `acos(BEND)` of `u`'s.
const BEND: f64 = 0.9;

/// A cell of side at most `WHOLE·e(u)` is taken whole (all its vertices).
const WHOLE: f64 = 2.0;

/// The finest grid level (21 bits per axis in a cell key).
const FINEST: u32 = 21;

/// `Del P` of the adaptive sample `P ⊆ V(G)` (module docs, step 1) and, per vertex of G, its
/// id in it (`None`: not in `P`).
fn adaptive_sample(
    s: &Surface,
    points: &[DVec3],
    normal: &[DVec3],
    edge: &[f64],
    keep: &[bool],
) -> (Delaunay, Vec<Option<u32>>) {
    let n = points.len();
    let mut dt = Delaunay::with_capacity(n);
    let mut ids: Vec<Option<u32>> = vec![None; n];
    let mut report = Insertion::default();
    let mut insert = |dt: &mut Delaunay, ids: &mut Vec<Option<u32>>, new: &[u32]| {
        let pts: Vec<DVec3> = new.iter().map(|&v| points[v as usize]).collect();
        for i in spatial_order(&pts) {
            let v = new[i] as usize;
            if dt.insert_into(points[v], None, &mut report).is_ok() {
                ids[v] = Some(report.vertex);
            }
        }
    };
    let origin = s.bbox.min;
    let extent = (s.bbox.max - s.bbox.min).max_element();
    let mut active: Vec<u32> = (0..n as u32).filter(|&v| keep[v as usize]).collect();
    let mut scratch = StarScratch::default();
    let mut star = Vec::new();
    let mut sampled = 0;
    for level in COARSEST..=FINEST {
        if active.is_empty() {
            break;
        }
        let side = extent / (1u64 << level) as f64;
        let cells = (1u64 << level) as f64;
        let key = |v: u32| {
            let q = (s.positions[v as usize] - origin) / extent * cells;
            let c = |x: f64| (x.max(0.0) as u64).min((1 << level) - 1);
            c(q.x) | c(q.y) << 21 | c(q.z) << 42
        };
        let mut keyed: Vec<(u64, u32)> = active.iter().map(|&v| (key(v), v)).collect();
        keyed.sort_unstable();
        let groups: Vec<&[(u64, u32)]> = keyed.chunk_by(|a, b| a.0 == b.0).collect();
        let reps: Vec<u32> = groups
            .iter()
            .map(|g| g[0].1)
            .filter(|&u| ids[u as usize].is_none())
            .collect();
        if sampled + reps.len() > n / 4 {
            // G is not much denser than its features need: the rest of the levels would cost
            // more than they save. One bulk build of what is sampled and what is left (all of
            // V(G) when nothing was resolved: the full field).
            let mut keep = vec![false; n];
            for &v in &active {
                keep[v as usize] = true;
            }
            let all: Vec<u32> = (0..n as u32)
                .filter(|&v| keep[v as usize] || ids[v as usize].is_some())
                .collect();
            let pts: Vec<DVec3> = all.iter().map(|&v| points[v as usize]).collect();
            let (bulk, bulk_ids) = Delaunay::from_points(&pts);
            let mut ids = vec![None; n];
            for (&v, id) in all.iter().zip(bulk_ids) {
                ids[v as usize] = id.ok();
            }
            return (bulk, ids);
        }
        insert(&mut dt, &mut ids, &reps);
        let mut whole = Vec::new();
        let mut next = Vec::new();
        // The groups whose representative's pole distance decides them.
        let mut tested = Vec::new();
        for g in &groups {
            let u = g[0].1;
            if g.len() == 1 {
                continue;
            }
            if side <= WHOLE * edge[u as usize] || level == FINEST {
                whole.extend(g[1..].iter().map(|x| x.1));
                continue;
            }
            let nu = normal[u as usize];
            let flat = g.iter().all(|x| normal[x.1 as usize].dot(nu) >= BEND);
            match ids[u as usize] {
                Some(id) if flat && dt.is_3d() => tested.push((g, id)),
                _ => next.extend(g.iter().map(|x| x.1)),
            }
        }
        // A star walk per tested representative, or, when they are many, one pass over all
        // tetrahedra (each circumcentre once instead of once per star it is in): the same
        // offers, so the same distances.
        let distance: Vec<f64> = if 4 * tested.len() > dt.num_vertices() {
            let mut id_normal = vec![DVec3::ZERO; dt.num_vertices() + 1];
            for (g, id) in &tested {
                id_normal[*id as usize] = normal[g[0].1 as usize];
            }
            let all = pole_distances(&dt, &id_normal);
            tested.iter().map(|(_, id)| all[*id as usize]).collect()
        } else {
            tested
                .iter()
                .map(|(g, id)| {
                    let nu = normal[g[0].1 as usize];
                    pole_distance(&dt, *id, nu, &mut scratch, &mut star)
                })
                .collect()
        };
        for ((g, _), d) in tested.iter().zip(distance) {
            if d < RESOLVED * side {
                next.extend(g.iter().map(|x| x.1));
            }
        }
        insert(&mut dt, &mut ids, &whole);
        sampled += reps.len() + whole.len();
        active = next;
    }
    (dt, ids)
}

/// The vertices of G that may enter `P` (module docs, step 1, "Separation"): greedily in index
/// order, `v` is kept unless an earlier kept vertex is within `SEPARATION·ρ(v)` of it along
/// G's edges. Per vertex, its representative: itself when kept, else the first kept vertex
/// that was that close.
fn separated(s: &Surface, rho: &[f64]) -> Vec<u32> {
    let n = s.positions.len();
    let (start, adj) = adjacency(s);
    let mut rep = vec![u32::MAX; n];
    let mut dist = vec![f64::INFINITY; n];
    let mut touched = Vec::new();
    let mut heap = BinaryHeap::new();
    for v in 0..n {
        if rep[v] != u32::MAX {
            continue;
        }
        rep[v] = v as u32;
        // ρ is ½-Lipschitz, so `d < SEPARATION·ρ(x)` needs
        // `d < SEPARATION·ρ(v) / (1 − SEPARATION/2)`.
        let reach = SEPARATION * rho[v] / (1.0 - 0.5 * SEPARATION);
        dist[v] = 0.0;
        touched.push(v);
        heap.push(Entry(0.0, v as u32));
        while let Some(Entry(d, x)) = heap.pop() {
            if d > dist[x as usize] {
                continue;
            }
            if d < SEPARATION * rho[x as usize] && rep[x as usize] == u32::MAX {
                rep[x as usize] = v as u32;
            }
            let px = s.positions[x as usize];
            for &u in &adj[start[x as usize] as usize..start[x as usize + 1] as usize] {
                let nd = d + (s.positions[u as usize] - px).length();
                if nd < reach && nd < dist[u as usize] {
                    dist[u as usize] = nd;
                    touched.push(u as usize);
                    heap.push(Entry(nd, u));
                }
            }
        }
        for &t in &touched {
            dist[t] = f64::INFINITY;
        }
        touched.clear();
    }
    rep
}

/// `h(v) ← min_u h(u) + d_G(u, v)` over G's edge graph (multi-source Dijkstra).
pub(super) fn lipschitz(s: &Surface, h: &mut [f64]) {
    let n = s.positions.len();
    let (start, adj) = adjacency(s);
    let mut heap: BinaryHeap<Entry> = (0..n)
        .filter(|&v| h[v].is_finite())
        .map(|v| Entry(h[v], v as u32))
        .collect();
    while let Some(Entry(d, v)) = heap.pop() {
        if d > h[v as usize] {
            continue;
        }
        let pv = s.positions[v as usize];
        for &u in &adj[start[v as usize] as usize..start[v as usize + 1] as usize] {
            let nd = d + (s.positions[u as usize] - pv).length();
            if nd < h[u as usize] {
                h[u as usize] = nd;
                heap.push(Entry(nd, u));
            }
        }
    }
}

/// G's vertex adjacency along its edges, compressed: the neighbours of `v` are
/// `adj[start[v]..start[v + 1]]`.
fn adjacency(s: &Surface) -> (Vec<u32>, Vec<u32>) {
    let n = s.positions.len();
    let mut start = vec![0u32; n + 1];
    for &[a, b] in &s.edges {
        start[a as usize + 1] += 1;
        start[b as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut adj = vec![0u32; start[n] as usize];
    for &[a, b] in &s.edges {
        adj[fill[a as usize] as usize] = b;
        fill[a as usize] += 1;
        adj[fill[b as usize] as usize] = a;
        fill[b as usize] += 1;
    }
    (start, adj)
}

/// G's local resolution `ρ(v)`: the smallest function above the mean edge length `e` that is
/// ½-Lipschitz along G's edges, `ρ(v) = max_u (e(u) − ½ d_G(u, v))` (a Dijkstra pass from the
/// longest edges down).
///
/// `e(v)` alone is not G's resolution where G's vertices cluster: marching cubes and marching
/// tetrahedra put several vertices within a tiny distance of a grid point when the surface
/// passes close to it, joined by edges thousands of times shorter than the grid's, and their
/// positions carry the interpolation error of the grid (about `h²κ`), far more than their
/// spacing. Their poles then sit at the scale of that noise, so with `e(v)` as the floor the
/// field (and the pole criterion's resolution floor) asked for elements far below the size
/// floor around each cluster, and a run on a smooth marching-tetrahedra blob (1 % of its
/// edges below 10⁻⁴ of the diagonal) ended unconverged with 833 samples left bad. Clusters
/// are at most a few edges across, and next to them G has edges of its usual length, so the
/// envelope lifts them to about half that length; where G's edges grade smoothly (every shared
/// model) `ρ` is `e` or within a few per cent of it.
pub fn resolution(s: &Surface) -> Vec<f64> {
    let mut rho = vertex_edge_length(s);
    let (start, adj) = adjacency(s);
    // `Entry` is a min-heap: the negated value pops the largest first.
    let mut heap: BinaryHeap<Entry> = rho
        .iter()
        .enumerate()
        .map(|(v, &e)| Entry(-e, v as u32))
        .collect();
    while let Some(Entry(d, v)) = heap.pop() {
        let value = -d;
        if value < rho[v as usize] {
            continue;
        }
        let pv = s.positions[v as usize];
        for &u in &adj[start[v as usize] as usize..start[v as usize + 1] as usize] {
            let lifted = value - 0.5 * (s.positions[u as usize] - pv).length();
            if lifted > rho[u as usize] {
                rho[u as usize] = lifted;
                heap.push(Entry(-lifted, u));
            }
        }
    }
    rho
}

/// A min-heap entry (smallest size first).
#[derive(PartialEq)]
struct Entry(f64, u32);

impl Eq for Entry {}

impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Barycentric coordinates of the projection of `p` on triangle `abc`, clamped to the triangle
/// (non-negative, summing to 1); the centroid's for a degenerate triangle.
fn barycentric(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> [f64; 3] {
    let (e0, e1, d) = (b - a, c - a, p - a);
    let (d00, d01, d11) = (e0.dot(e0), e0.dot(e1), e1.dot(e1));
    let (d20, d21) = (d.dot(e0), d.dot(e1));
    let den = d00 * d11 - d01 * d01;
    if den.is_nan() || den <= 0.0 {
        return [1.0 / 3.0; 3];
    }
    let v = ((d11 * d20 - d01 * d21) / den).max(0.0);
    let w = ((d00 * d21 - d01 * d20) / den).max(0.0);
    let u = (1.0 - v - w).max(0.0);
    let sum = u + v + w;
    [u / sum, v / sum, w / sum]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A UV sphere of radius `r`, its points moved radially by ±0.005 %.
    fn sphere(r: f64, rings: usize, segs: usize) -> Surface {
        uv_sphere(r, rings, segs, 5e-5)
    }

    /// A UV sphere of radius `r`, its points moved radially by up to `±jitter·r`.
    fn uv_sphere(r: f64, rings: usize, segs: usize, jitter: f64) -> Surface {
        let mut pos = vec![DVec3::new(0.0, 0.0, r)];
        for i in 1..rings {
            let th = std::f64::consts::PI * i as f64 / rings as f64;
            for j in 0..segs {
                let ph = std::f64::consts::TAU * j as f64 / segs as f64;
                // A deterministic radial jitter.
                let jitter = 1.0 + jitter * (((i * 7919 + j * 104_729) % 201) as f64 / 100.0 - 1.0);
                let dir = DVec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos());
                pos.push(dir * r * jitter);
            }
        }
        pos.push(DVec3::new(0.0, 0.0, -r));
        let last = pos.len() as u32 - 1;
        let idx = |i: usize, j: usize| (1 + (i - 1) * segs + j % segs) as u32;
        let mut tris = Vec::new();
        for j in 0..segs {
            tris.push([0, idx(1, j), idx(1, j + 1)]);
            tris.push([last, idx(rings - 1, j + 1), idx(rings - 1, j)]);
        }
        for i in 1..rings - 1 {
            for j in 0..segs {
                tris.push([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)]);
                tris.push([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)]);
            }
        }
        let k = tris.len();
        Surface::from_oriented_triangles(pos, tris, (0..k as u32).collect(), k)
    }

    #[test]
    fn sphere_feature_size_is_its_radius() {
        // The medial axis of a sphere is its centre: lfs = radius everywhere.
        for r in [0.5, 3.0] {
            let s = sphere(r, 24, 48);
            let f = SizingField::from_surface(&s);
            // Most estimates are within 5 %, all within 25 %.
            let mut sorted = f.vertex.clone();
            sorted.sort_by(f64::total_cmp);
            let median = sorted[sorted.len() / 2];
            assert!(
                (median - r).abs() < 0.05 * r,
                "median H {median}, radius {r}"
            );
            for &h in &f.vertex {
                assert!((h - r).abs() < 0.25 * r, "H {h} on a sphere of radius {r}");
            }
            let integral = f.inverse_square_integral(&s);
            assert!(
                (integral - 4.0 * std::f64::consts::PI).abs() < 0.5,
                "{integral}"
            );
        }
    }

    #[test]
    fn cospherical_samples_still_give_the_radius() {
        // All points on one sphere (up to rounding): every Delaunay tetrahedron is degenerate
        // without the jitter of step 1; the inner poles are still at the centre.
        let s = uv_sphere(2.0, 16, 32, 0.0);
        let f = SizingField::from_surface(&s);
        for &h in &f.vertex {
            assert!((h - 2.0).abs() < 0.1, "H {h} on a sphere of radius 2");
        }
        assert_eq!(f, SizingField::from_surface(&s));
    }

    #[test]
    fn a_dense_sphere_is_subsampled_and_still_gives_the_radius() {
        // 60k vertices on a sphere of radius 1.5: the adaptive sample of step 1 keeps a small
        // part of them, and the field is still the radius (the full build gives it too).
        let s = uv_sphere(1.5, 180, 340, 5e-5);
        let n = s.positions.len();
        let edge = vertex_edge_length(&s);
        let unit = unit_normals(&s);
        let keep = vec![true; n];
        let (_, ids) = adaptive_sample(&s, &jittered(&s, &edge), &unit, &edge, &keep);
        let sampled = ids.iter().filter(|id| id.is_some()).count();
        assert!(sampled < n / 4, "{sampled} of {n} vertices sampled");
        let f = SizingField::from_surface(&s);
        let mut sorted = f.vertex.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        assert!((median - 1.5).abs() < 0.05 * 1.5, "median H {median}");
        for &h in &f.vertex {
            assert!(
                (h - 1.5).abs() < 0.25 * 1.5,
                "H {h} on a sphere of radius 1.5"
            );
        }
    }

    #[test]
    fn the_field_scales_exactly_with_powers_of_two() {
        // The grid of the adaptive sample, the jitter and the poles are all relative to G: a
        // power-of-two scaling of G scales H bit for bit.
        let s = uv_sphere(1.0, 120, 240, 5e-5);
        let f = SizingField::from_surface(&s);
        for k in [0.125, 4.0] {
            let g = SizingField::from_surface(&uv_sphere(k, 120, 240, 5e-5));
            let scaled: Vec<f64> = f.vertex.iter().map(|h| h * k).collect();
            assert_eq!(g.vertex, scaled, "scale {k}");
        }
    }

    #[test]
    fn lipschitz_and_floor_hold() {
        let s = sphere(1.0, 12, 24);
        let f = SizingField::from_surface(&s);
        for &[a, b] in &s.edges {
            let d = (s.positions[a as usize] - s.positions[b as usize]).length();
            let (ha, hb) = (f.vertex[a as usize], f.vertex[b as usize]);
            assert!((ha - hb).abs() <= d * (1.0 + 1e-12), "{ha} {hb} {d}");
        }
        // Reading at a corner gives the corner's value.
        let t = s.triangles[5];
        let h = f.at(&s, 5, s.positions[t[1] as usize]);
        assert!((h - f.vertex[t[1] as usize]).abs() < 1e-12);
    }
}
