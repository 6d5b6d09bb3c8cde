//! Shared helpers of the Delaunay tests: a seeded PRNG, point-set generators, brute-force
//! views of a tetrahedralization.
#![allow(dead_code)]

use delaunay_remesh::delaunay::{Delaunay, TetId, VertexId, INFINITE};
use delaunay_remesh::geom::DVec3;
use std::collections::{BTreeMap, BTreeSet};

/// splitmix64: small, deterministic, good enough for test data.
pub struct Rng(pub u64);

impl Rng {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [0, n).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// Uniform in the cube [-1, 1]^3.
    pub fn in_cube(&mut self) -> DVec3 {
        DVec3::new(self.unit(), self.unit(), self.unit()) * 2.0 - 1.0
    }
    /// Random point on the unit sphere (not exactly on it in floating point).
    pub fn on_sphere(&mut self) -> DVec3 {
        loop {
            let p = self.in_cube();
            if p.length_squared() > 1e-3 && p.length_squared() <= 1.0 {
                return p.normalize();
            }
        }
    }
    /// Shuffles `v` in place.
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i + 1));
        }
    }
}

/// Random points in [-1, 1]^3.
pub fn cube(seed: u64, n: usize) -> Vec<DVec3> {
    let mut r = Rng(seed);
    (0..n).map(|_| r.in_cube()).collect()
}

/// Integer lattice points `0..k` per axis (many coplanar and cospherical ties), shuffled.
pub fn lattice(seed: u64, k: usize) -> Vec<DVec3> {
    let mut p = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                p.push(DVec3::new(i as f64, j as f64, l as f64));
            }
        }
    }
    Rng(seed).shuffle(&mut p);
    p
}

/// 24 exactly cospherical points: the signed permutations of (0, 1, 2), all with |p|² = 5.
pub fn cospherical(seed: u64) -> Vec<DVec3> {
    let mut p = Vec::new();
    let perms = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let base = [0.0, 1.0, 2.0];
    for perm in perms {
        for s in 0..8 {
            let mut c = [0.0; 3];
            for a in 0..3 {
                let sign = if s >> a & 1 == 1 { -1.0 } else { 1.0 };
                c[a] = sign * base[perm[a]];
            }
            let q = DVec3::from(c);
            if !p.contains(&(q + DVec3::ZERO)) {
                p.push(q + DVec3::ZERO);
            }
        }
    }
    Rng(seed).shuffle(&mut p);
    p
}

/// Random points on `planes` parallel planes z = 0, 1, ... (exactly coplanar layers).
pub fn planes(seed: u64, n: usize, planes: usize) -> Vec<DVec3> {
    let mut r = Rng(seed);
    (0..n)
        .map(|_| DVec3::new(r.unit(), r.unit(), r.below(planes) as f64))
        .collect()
}

/// Tight clusters around a few centres (widely varying scales).
pub fn clustered(seed: u64, n: usize) -> Vec<DVec3> {
    let mut r = Rng(seed);
    let centres: Vec<DVec3> = (0..5).map(|_| r.in_cube()).collect();
    (0..n)
        .map(|i| centres[i % 5] + r.in_cube() * 10f64.powi(-(1 + (i % 4) as i32 * 2)))
        .collect()
}

/// Sorted vertex quadruple of each alive tet, by slot.
pub fn tet_sets(dt: &Delaunay) -> BTreeMap<TetId, [VertexId; 4]> {
    dt.tets()
        .map(|t| {
            let mut v = dt.tet_vertices(t);
            v.sort_unstable();
            (t, v)
        })
        .collect()
}

/// The tets as sets of positions' bit patterns (INFINITE as a marker), independent of ids.
pub fn geometric_tets(dt: &Delaunay) -> BTreeSet<Vec<[u64; 3]>> {
    dt.tets()
        .map(|t| {
            let mut v: Vec<[u64; 3]> = dt
                .tet_vertices(t)
                .iter()
                .map(|&u| {
                    if u == INFINITE {
                        [u64::MAX; 3]
                    } else {
                        let p = dt.position(u);
                        [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]
                    }
                })
                .collect();
            v.sort_unstable();
            v
        })
        .collect()
}

/// Builds one point at a time, checking after every `batch` insertions; returns the ids.
pub fn build_one_by_one(points: &[DVec3], batch: usize) -> (Delaunay, Vec<Option<VertexId>>) {
    let mut dt = Delaunay::new();
    let mut ids = Vec::new();
    for (i, &p) in points.iter().enumerate() {
        ids.push(dt.insert(p, None).ok().map(|r| r.vertex));
        if (i + 1) % batch == 0 {
            dt.check()
                .unwrap_or_else(|e| panic!("after {} points: {e}", i + 1));
        }
    }
    dt.check().unwrap();
    (dt, ids)
}
