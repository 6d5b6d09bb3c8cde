//! Benchmark of the queries on G (issue 4): BVH build time, segment queries per second, and
//! cell and facet clips per second, for query sizes typical of refinement (segments of 1-5% of
//! the diagonal near the surface; cells with 15 neighbours on G at that scale).
//!
//! `cargo run --release --example bench_queries -- /work/shared/meshes/mc_genus2.obj [SECTION]`
//! (SECTION: `segments`, `cells` or `delaunay`; all by default)
//!
//! Figures measured on the shared 2-core machine are in `docs/queries.md`.

use delaunay_remesh::geom::{Aabb, DVec3};
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{validate, ValidateOptions};
use delaunay_remesh::surface::{ClipScratch, Hit, SurfaceOracle};
use std::time::Instant;

/// splitmix64 with a fixed seed: the same queries every run.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn direction(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(self.unit(), self.unit(), self.unit()) * 2.0 - DVec3::ONE;
            if v.length() > 1e-3 && v.length() <= 1.0 {
                return v.normalize();
            }
        }
    }
    fn point_on(&mut self, o: &SurfaceOracle) -> DVec3 {
        let s = o.surface();
        let t = ((self.unit() * s.triangles.len() as f64) as usize).min(s.triangles.len() - 1);
        let [a, b, c] = s.corners(t);
        let (mut u, mut v) = (self.unit(), self.unit());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        a + u * (b - a) + v * (c - a)
    }
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "/work/shared/meshes/mc_genus2.obj".into());
    let text = std::fs::read_to_string(&path).expect("readable OBJ file");
    let obj = parse_obj(&text).expect("valid OBJ");
    let surface = validate(
        &obj.mesh,
        Some(&obj.face_lines),
        &ValidateOptions::default(),
    )
    .expect("closed manifold")
    .surface;
    let n = surface.triangles.len();
    let mut oracle = None;
    let build = best_of(|| oracle = Some(SurfaceOracle::new(surface.clone())));
    let oracle = oracle.unwrap();
    println!("{path}: {n} triangles, BVH build {:.1} ms", build * 1e3);
    let diag = oracle.surface().bbox.diagonal();
    let mut rng = Rng(2026);
    // Optional second argument: run one section only (segments, cells or delaunay).
    let only = std::env::args().nth(2).unwrap_or_default();
    if only.is_empty() || only == "segments" {
        bench_segments(&oracle, &mut rng, diag);
    }
    if only.is_empty() || only == "cells" {
        bench_cells(&oracle, &mut rng, diag);
    }
    if only.is_empty() || only == "delaunay" {
        bench_delaunay_cells(&oracle, &mut rng, 20_000);
    }
}

/// Cells as the refinement asks for them: `n` random samples on G, their Delaunay
/// tetrahedralization, and for every sample its Delaunay neighbours with the box of its Voronoi
/// vertices (`bounds()` when the cell is unbounded).
fn bench_delaunay_cells(oracle: &SurfaceOracle, rng: &mut Rng, n: usize) {
    use delaunay_remesh::delaunay::Delaunay;
    let samples: Vec<DVec3> = (0..n).map(|_| rng.point_on(oracle)).collect();
    let (dt, ids) = Delaunay::from_points(&samples);
    let (mut verts, mut tets) = (Vec::new(), Vec::new());
    let mut cells = Vec::new();
    for v in ids.into_iter().flatten() {
        dt.vertex_neighbors(v, &mut verts);
        let neighbors: Vec<DVec3> = verts.iter().map(|&w| dt.position(w)).collect();
        dt.incident_tets(v, &mut tets);
        let mut b = Aabb::EMPTY.include(dt.position(v));
        for &t in &tets {
            let c = dt.circumcenter(t);
            if dt.is_infinite(t) || !c.is_finite() {
                b = oracle.bounds();
                break;
            }
            b = b.include(c);
        }
        cells.push((dt.position(v), neighbors, b));
    }
    let unbounded = cells.iter().filter(|c| c.2 == oracle.bounds()).count();
    let mut scratch = ClipScratch::default();
    let mut triangles = 0;
    let secs = best_of(|| {
        triangles = 0;
        for (site, neighbors, b) in &cells {
            triangles += oracle
                .clip_cell(*site, neighbors, *b, &mut scratch)
                .triangles;
        }
    });
    println!(
        "clip_cell on the Delaunay cells of {n} random samples: {:.0} calls/s ({:.1} us/call, \
         {:.1} triangles of G per cell, {unbounded} unbounded cells)",
        cells.len() as f64 / secs,
        secs * 1e6 / cells.len() as f64,
        triangles as f64 / cells.len() as f64
    );
}

fn bench_segments(oracle: &SurfaceOracle, rng: &mut Rng, diag: f64) {
    let queries: Vec<(DVec3, DVec3)> = (0..200_000)
        .map(|_| {
            let a = rng.point_on(oracle) + rng.direction() * (0.01 + 0.02 * rng.unit()) * diag;
            (a, a + rng.direction() * (0.01 + 0.04 * rng.unit()) * diag)
        })
        .collect();
    let mut out: Vec<Hit> = Vec::new();
    let mut hits = 0usize;
    let secs = best_of(|| {
        hits = 0;
        for &(a, b) in &queries {
            oracle.segment_hits(a, b, &mut out);
            hits += out.len();
        }
    });
    println!(
        "segment_hits: {:.0} queries/s ({:.2} us/query, {:.3} hits/query)",
        queries.len() as f64 / secs,
        secs * 1e6 / queries.len() as f64,
        hits as f64 / queries.len() as f64
    );
    let rays = 20_000;
    let secs = best_of(|| {
        for &(a, b) in queries.iter().take(rays) {
            oracle.ray_hits(a, b - a, &mut out);
        }
    });
    println!(
        "ray_hits (to the bounds): {:.0} queries/s",
        rays as f64 / secs
    );
}

/// Cells: a site on G and 15 neighbours on G within 1-5% of the diagonal; the cell box is the
/// box of the cell's vertices (found by brute force outside the timing).
fn bench_cells(oracle: &SurfaceOracle, rng: &mut Rng, diag: f64) {
    let count = 5_000;
    let mut cells = Vec::with_capacity(count);
    while cells.len() < count {
        let site = rng.point_on(oracle);
        let h = (0.01 + 0.04 * rng.unit()) * diag;
        let neighbors: Vec<DVec3> = (0..15)
            .map(|_| {
                let x = site + rng.direction() * h;
                // Snap towards G: the nearest hit of a short segment through x, else x itself.
                let mut out = Vec::new();
                oracle.segment_hits(x - rng.direction() * h, x + rng.direction() * h, &mut out);
                out.first().map_or(x, |hit| hit.point)
            })
            .collect();
        if let Some(b) = cell_box(site, &neighbors, oracle.bounds()) {
            cells.push((site, neighbors, b));
        }
    }
    let mut scratch = ClipScratch::default();
    let (mut euler_ones, mut triangles) = (0, 0);
    let secs = best_of(|| {
        (euler_ones, triangles) = (0, 0);
        for (site, neighbors, b) in &cells {
            let w = oracle.clip_cell(*site, neighbors, *b, &mut scratch);
            euler_ones += (w.euler() == 1) as usize;
            triangles += w.triangles;
        }
    });
    println!(
        "clip_cell: {:.0} calls/s ({:.1} us/call, {:.1} triangles of G per cell, {:.0}% disks)",
        count as f64 / secs,
        secs * 1e6 / count as f64,
        triangles as f64 / count as f64,
        100.0 * euler_ones as f64 / count as f64
    );
    let secs = best_of(|| {
        for (site, neighbors, _) in &cells {
            oracle.clip_cell(*site, neighbors, oracle.bounds(), &mut scratch);
        }
    });
    println!(
        "clip_cell with cell_box = bounds() (as for unbounded cells): {:.0} calls/s ({:.1} us/call)",
        count as f64 / secs,
        secs * 1e6 / count as f64
    );
    // As the refinement asks: candidates are the triangles meeting an older, larger cell of
    // the same site (here: the cell against its first 12 neighbours only).
    let mut meeting = Vec::new();
    let candidates: Vec<Vec<u32>> = cells
        .iter()
        .map(|(site, neighbors, _)| {
            let bounds = oracle.bounds();
            oracle.clip_cell_tracked(*site, &neighbors[..12], bounds, &mut scratch, &mut meeting);
            meeting.clone()
        })
        .collect();
    let passes = 4;
    let (mut among, mut meets) = (0, 0);
    let secs = best_of(|| {
        (among, meets) = (0, 0);
        for _ in 0..passes {
            for ((site, neighbors, _), cands) in cells.iter().zip(&candidates) {
                let w = oracle.clip_cell_among(*site, neighbors, cands, &mut scratch, &mut meeting);
                among += cands.len();
                meets += w.triangles;
            }
        }
    }) / passes as f64;
    println!(
        "clip_cell_among: {:.0} calls/s ({:.2} us/call, {:.1} candidates, {:.1} meeting per cell)",
        count as f64 / secs,
        secs * 1e6 / count as f64,
        among as f64 / (passes * count) as f64,
        meets as f64 / (passes * count) as f64
    );
    let mut pieces = 0;
    let secs = best_of(|| {
        pieces = 0;
        for (site, neighbors, b) in &cells {
            let f = oracle.clip_facet(*site, neighbors[0], &neighbors[1..], *b, &mut scratch);
            pieces += f.pieces;
        }
    });
    println!(
        "clip_facet: {:.0} calls/s ({:.1} us/call, {:.2} pieces per facet)",
        count as f64 / secs,
        secs * 1e6 / count as f64,
        pieces as f64 / count as f64
    );
}

/// The shortest of five timed runs, in seconds of CPU time of this thread (the machine is
/// shared: wall time would count the time other processes hold the CPU; the minimum is the
/// least disturbed run). Falls back to wall time where `/proc` is missing.
fn best_of(mut run: impl FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let (wall, cpu) = (Instant::now(), cpu_seconds());
            run();
            match (cpu, cpu_seconds()) {
                (Some(a), Some(b)) if b > a => b - a,
                _ => wall.elapsed().as_secs_f64(),
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// User + system CPU time of the calling thread, from `/proc/thread-self/schedstat`
/// (nanoseconds on the CPU, first field).
fn cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Bounding box of `{ |x - site| <= |x - n| for all n } ∩ bounds` by brute force over plane
/// triples.
fn cell_box(site: DVec3, neighbors: &[DVec3], bounds: Aabb) -> Option<Aabb> {
    let mut planes: Vec<(DVec3, f64)> = neighbors
        .iter()
        .map(|&n| (n - site, (n - site).dot((n + site) * 0.5)))
        .collect();
    for k in 0..3 {
        let mut e = DVec3::ZERO;
        e[k] = 1.0;
        planes.push((e, bounds.max[k]));
        planes.push((-e, -bounds.min[k]));
    }
    let tol = 1e-9 * bounds.diagonal();
    let mut b = Aabb::EMPTY;
    for i in 0..planes.len() {
        for j in i + 1..planes.len() {
            for k in j + 1..planes.len() {
                let m = glam::DMat3::from_cols(planes[i].0, planes[j].0, planes[k].0).transpose();
                if m.determinant().abs() < 1e-30 {
                    continue;
                }
                let x = m.inverse() * DVec3::new(planes[i].1, planes[j].1, planes[k].1);
                if x.is_finite() && planes.iter().all(|(n, c)| n.dot(x) <= c + tol * n.length()) {
                    b = b.include(x);
                }
            }
        }
    }
    (!b.is_empty()).then_some(b)
}
