//! Refinement of a hole's patch to the density of the mesh around it (Liepa 2003, §4).
//!
//! Every boundary vertex `v` gets the scale `σ(v)`, the mean length of its mesh edges. A patch
//! triangle `(i, j, k)` with centroid `c` and `σ(c) = (σ_i + σ_j + σ_k) / 3` is split into
//! three at `c` when, for each corner `m`, `√2 · |c − v_m| > σ(c)` and `√2 · |c − v_m| > σ_m`;
//! the new vertex gets `σ(c)`. After each split the triangle's old edges are *relaxed*, and
//! after each round of splits every interior edge of the patch is, until none changes. Relaxing
//! edge `ab` between triangles `abc` and `bad` swaps it for `cd` when the angles opposite it add
//! up to more than π (the Delaunay criterion of a pair of triangles), unless `cd` already is an
//! edge or the swap would fold the pair. Rounds stop when nothing splits; fixed bounds on the
//! rounds, the relaxation passes and the added vertices keep the work finite on any input.
//!
//! These are quality choices on a patch that is valid whatever they decide (each split and
//! swap keeps it a manifold disc bounded by the hole), so plain floating point decides them;
//! the patch then meets validation's checks like the rest of the input.

use super::fair::MeshRings;
use super::loops::Hole;
use crate::geom::DVec3;
use crate::input::topology::Topology;
use std::collections::HashMap;

/// Liepa's density factor `α = √2`.
pub const DENSITY_FACTOR: f64 = std::f64::consts::SQRT_2;
/// Most rounds of splitting.
const MAX_ROUNDS: usize = 64;
/// Most relaxation passes after a round.
const MAX_RELAX_PASSES: usize = 32;
/// Most vertices added to one hole.
pub const MAX_ADDED_VERTICES: usize = 200_000;

/// A patch being refined: the positions of the whole mesh (new vertices appended) and the
/// patch's triangles with their directed edges.
pub struct Patch<'a> {
    /// All positions; the patch's new vertices are `base..`.
    pub positions: Vec<DVec3>,
    /// The patch's triangles.
    pub triangles: Vec<[u32; 3]>,
    /// The first new vertex.
    pub base: u32,
    sigma_boundary: HashMap<u32, f64>,
    sigma_new: Vec<f64>,
    edge: HashMap<(u32, u32), usize>,
    topology: &'a Topology,
}

impl<'a> Patch<'a> {
    /// A patch over `triangles` (oriented, bounded by `hole`).
    pub fn new(
        positions: Vec<DVec3>,
        triangles: Vec<[u32; 3]>,
        hole: &Hole,
        topology: &'a Topology,
        rings: &MeshRings,
    ) -> Patch<'a> {
        let sigma_boundary = hole
            .vertices
            .iter()
            .map(|&v| {
                let p = positions[v as usize];
                let ring = rings.neighbours(v);
                let sum: f64 = ring
                    .iter()
                    .map(|&w| p.distance(positions[w as usize]))
                    .sum();
                (v, sum / ring.len().max(1) as f64)
            })
            .collect();
        let mut edge = HashMap::with_capacity(triangles.len() * 3);
        for (t, tri) in triangles.iter().enumerate() {
            for s in 0..3 {
                edge.insert((tri[s], tri[(s + 1) % 3]), t);
            }
        }
        Patch {
            base: positions.len() as u32,
            positions,
            triangles,
            sigma_boundary,
            sigma_new: Vec::new(),
            edge,
            topology,
        }
    }

    fn sigma(&self, v: u32) -> f64 {
        if v >= self.base {
            self.sigma_new[(v - self.base) as usize]
        } else {
            self.sigma_boundary[&v]
        }
    }

    fn p(&self, v: u32) -> DVec3 {
        self.positions[v as usize]
    }

    /// Splits and relaxes until the density rule holds (see the module docs).
    pub fn refine(&mut self) {
        for _ in 0..MAX_ROUNDS {
            let mut split = false;
            let count = self.triangles.len();
            for t in 0..count {
                if self.sigma_new.len() >= MAX_ADDED_VERTICES {
                    break;
                }
                split |= self.split_if_large(t);
            }
            if !split {
                break;
            }
            for _ in 0..MAX_RELAX_PASSES {
                // In triangle order (not the hash map's), so that a run is reproducible.
                let mut swapped = false;
                for t in 0..self.triangles.len() {
                    for s in 0..3 {
                        let tri = self.triangles[t];
                        let (a, b) = (tri[s], tri[(s + 1) % 3]);
                        if a < b {
                            swapped |= self.relax(a, b);
                        }
                    }
                }
                if !swapped {
                    break;
                }
            }
        }
    }

    fn split_if_large(&mut self, t: usize) -> bool {
        let [i, j, k] = self.triangles[t];
        let c = (self.p(i) + self.p(j) + self.p(k)) / 3.0;
        let sigma_c = (self.sigma(i) + self.sigma(j) + self.sigma(k)) / 3.0;
        let large = [i, j, k].iter().all(|&m| {
            let d = DENSITY_FACTOR * c.distance(self.p(m));
            d > sigma_c && d > self.sigma(m)
        });
        if !large {
            return false;
        }
        let v = self.positions.len() as u32;
        self.positions.push(c);
        self.sigma_new.push(sigma_c);
        let (t1, t2) = (self.triangles.len(), self.triangles.len() + 1);
        self.set(t, [i, j, v]);
        self.triangles.push([j, k, v]);
        self.set(t1, [j, k, v]);
        self.triangles.push([k, i, v]);
        self.set(t2, [k, i, v]);
        for (a, b) in [(i, j), (j, k), (k, i)] {
            self.relax(a, b);
        }
        true
    }

    /// Stores triangle `t` and its directed edges.
    fn set(&mut self, t: usize, tri: [u32; 3]) {
        self.triangles[t] = tri;
        for s in 0..3 {
            self.edge.insert((tri[s], tri[(s + 1) % 3]), t);
        }
    }

    fn third(&self, t: usize, a: u32, b: u32) -> u32 {
        let tri = self.triangles[t];
        *tri.iter()
            .find(|&&v| v != a && v != b)
            .expect("a triangle has a third corner")
    }

    fn is_edge(&self, c: u32, d: u32) -> bool {
        if self.edge.contains_key(&(c, d)) || self.edge.contains_key(&(d, c)) {
            return true;
        }
        c < self.base
            && d < self.base
            && self
                .topology
                .edges
                .binary_search(&[c.min(d), c.max(d)])
                .is_ok()
    }

    /// Swaps the interior edge `ab` when the pair of triangles is not Delaunay.
    fn relax(&mut self, a: u32, b: u32) -> bool {
        let (Some(&t1), Some(&t2)) = (self.edge.get(&(a, b)), self.edge.get(&(b, a))) else {
            return false;
        };
        let (c, d) = (self.third(t1, a, b), self.third(t2, b, a));
        if c == d || self.is_edge(c, d) {
            return false;
        }
        let angle = |apex: u32| {
            let (u, v) = (self.p(a) - self.p(apex), self.p(b) - self.p(apex));
            u.angle_between(v)
        };
        if angle(c) + angle(d) <= std::f64::consts::PI + 1e-9 {
            return false;
        }
        let normal = |x: u32, y: u32, z: u32| (self.p(y) - self.p(x)).cross(self.p(z) - self.p(x));
        let before = normal(a, b, c) + normal(b, a, d);
        let (n1, n2) = (normal(c, a, d), normal(d, b, c));
        if n1.dot(n2) <= 0.0 || n1.dot(before) <= 0.0 || n2.dot(before) <= 0.0 {
            return false;
        }
        self.edge.remove(&(a, b));
        self.edge.remove(&(b, a));
        self.set(t1, [c, a, d]);
        self.set(t2, [d, b, c]);
        true
    }
}
