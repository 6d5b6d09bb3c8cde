//! Fairing of a hole's patch: the new vertices move so that the patch minimises a discrete
//! thin-plate energy, blending into the surface around it (Liepa 2003, §5).
//!
//! With the umbrella operator `U(v) = Σ_{w ∈ N(v)} w_vw (x_w − x_v)` and the scale-dependent
//! weights `w_vw = 1 / |x_v − x_w|` (Desbrun et al. 1999, one of the two umbrellas Liepa
//! discusses; measured on the refined patch before fairing), `L = −U` is a weighted graph
//! Laplacian `D − W`: symmetric positive semi-definite. The fair patch solves `U²(v) = 0` at
//! every new vertex `v`, with the boundary vertices and their first ring of mesh vertices fixed
//! (`U²` at a new vertex reaches two rings out). Restricted to the unknown vertices `I`,
//! `(L²)_{II}` is symmetric positive definite as soon as every part of the patch touches the
//! boundary (`xᵀL²x = |Lx|²` vanishes only for constants, which the fixed boundary excludes),
//! so the three coordinates are solved by conjugate gradients, starting from the refined flat
//! patch. The solve stops at a relative residual of `1e-9` or after a work bound (matrix
//! entries times iterations); [`fair`] says whether it converged.
//!
//! Why not uniform weights (`w = 1`): next to an anisotropic mesh (long thin triangles around
//! the hole, as on a UV sphere's polar cap) the far end of the long edges dominates the
//! umbrella at the boundary and the uniform solution folds the patch (a 160° dihedral angle on
//! a 200-edge polar hole; 36° with these weights, and the patch's area then matches the cap's).

use super::loops::Hole;
use crate::geom::DVec3;
use crate::input::topology::Topology;
use std::collections::HashMap;

/// Relative residual at which conjugate gradients stop.
const TOLERANCE: f64 = 1e-9;
/// Work bound of one solve: matrix-vector products times their nonzero entries.
const WORK_BOUND: usize = 300_000_000;

/// The mesh neighbours of every hole's boundary vertices (the fairing's fixed ring, and the
/// density scale of `refine`).
pub struct MeshRings {
    neighbours: HashMap<u32, Vec<u32>>,
}

impl MeshRings {
    /// Collects the mesh neighbours of the boundary vertices of `holes` in one pass over the
    /// edges.
    pub fn of(topology: &Topology, _positions: &[DVec3], holes: &[Hole]) -> MeshRings {
        let mut neighbours: HashMap<u32, Vec<u32>> = holes
            .iter()
            .flat_map(|h| h.vertices.iter().map(|&v| (v, Vec::new())))
            .collect();
        for &[a, b] in &topology.edges {
            if let Some(ring) = neighbours.get_mut(&a) {
                ring.push(b);
            }
            if let Some(ring) = neighbours.get_mut(&b) {
                ring.push(a);
            }
        }
        MeshRings { neighbours }
    }

    /// The mesh neighbours of boundary vertex `v` (empty for another vertex).
    pub fn neighbours(&self, v: u32) -> &[u32] {
        self.neighbours.get(&v).map_or(&[], Vec::as_slice)
    }
}

/// The bi-Laplacian system of one patch in local numbering: boundary vertices `0..nb`, new
/// vertices `nb..`.
struct System {
    nb: usize,
    /// Patch neighbours of each local vertex (local ids) with the edge weights.
    patch: Vec<Vec<(usize, f64)>>,
    /// Sum of the edge weights at each local vertex, in the whole mesh with the patch.
    degree: Vec<f64>,
}

impl System {
    /// `y = L z` on all local vertices for `z` given on the new vertices (zero elsewhere).
    fn laplacian_of_unknowns(&self, z: &[DVec3], y: &mut [DVec3]) {
        let nb = self.nb;
        for (v, out) in y.iter_mut().enumerate() {
            let own = if v >= nb {
                self.degree[v] * z[v - nb]
            } else {
                DVec3::ZERO
            };
            let sum: DVec3 = self.patch[v]
                .iter()
                .filter(|&&(w, _)| w >= nb)
                .map(|&(w, weight)| weight * z[w - nb])
                .sum();
            *out = own - sum;
        }
    }

    /// `(L y)` on the new vertices for `y` given on all local vertices.
    fn laplacian_on_unknowns(&self, y: &[DVec3], out: &mut [DVec3]) {
        let nb = self.nb;
        for (u, o) in out.iter_mut().enumerate() {
            let v = u + nb;
            let sum: DVec3 = self.patch[v].iter().map(|&(w, weight)| weight * y[w]).sum();
            *o = self.degree[v] * y[v] - sum;
        }
    }
}

/// Moves the new vertices `base..` of `patch` (see the module docs); true when the solve
/// converged.
pub fn fair(
    positions: &mut [DVec3],
    patch: &[[u32; 3]],
    base: u32,
    hole: &Hole,
    rings: &MeshRings,
) -> bool {
    let unknowns = positions.len() - base as usize;
    if unknowns == 0 {
        return true;
    }
    let nb = hole.vertices.len();
    let local_of_boundary: HashMap<u32, usize> = hole
        .vertices
        .iter()
        .enumerate()
        .map(|(i, &v)| (v, i))
        .collect();
    let local = |v: u32| {
        if v >= base {
            nb + (v - base) as usize
        } else {
            local_of_boundary[&v]
        }
    };
    let global = |l: usize| {
        if l >= nb {
            base + (l - nb) as u32
        } else {
            hole.vertices[l]
        }
    };
    let weight = |a: u32, b: u32| edge_weight(positions[a as usize], positions[b as usize]);
    let count = nb + unknowns;
    let mut patch_nbrs: Vec<Vec<(usize, f64)>> = vec![Vec::new(); count];
    for t in patch {
        for s in 0..3 {
            let (a, b) = (t[s], t[(s + 1) % 3]);
            let w = weight(a, b);
            patch_nbrs[local(a)].push((local(b), w));
            patch_nbrs[local(b)].push((local(a), w));
        }
    }
    for nbrs in &mut patch_nbrs {
        nbrs.sort_unstable_by_key(|&(w, _)| w);
        nbrs.dedup_by_key(|&mut (w, _)| w);
    }
    // Boundary vertices: their mesh ring is fixed; patch neighbours on the boundary that are
    // not mesh neighbours (the patch's diagonals) are fixed too.
    let mut degree = vec![0.0; count];
    let mut fixed_sum = vec![DVec3::ZERO; nb];
    for (i, &v) in hole.vertices.iter().enumerate() {
        let ring = rings.neighbours(v);
        let mut deg: f64 = ring.iter().map(|&w| weight(v, w)).sum();
        let mut sum: DVec3 = ring
            .iter()
            .map(|&w| weight(v, w) * positions[w as usize])
            .sum();
        for &(w, wt) in &patch_nbrs[i] {
            if w >= nb {
                deg += wt;
            } else if !ring.contains(&global(w)) {
                deg += wt;
                sum += wt * positions[global(w) as usize];
            }
        }
        degree[i] = deg;
        fixed_sum[i] = sum;
    }
    for u in nb..count {
        degree[u] = patch_nbrs[u].iter().map(|&(_, w)| w).sum();
    }
    let system = System {
        nb,
        patch: patch_nbrs,
        degree,
    };
    // Right-hand side: −(L² x̃) on the unknowns, x̃ the known positions with zeros inside.
    let mut lx = vec![DVec3::ZERO; count];
    for (i, &v) in hole.vertices.iter().enumerate() {
        lx[i] = system.degree[i] * positions[v as usize] - fixed_sum[i];
    }
    for (u, out) in lx.iter_mut().enumerate().skip(nb) {
        let sum: DVec3 = system.patch[u]
            .iter()
            .filter(|&&(w, _)| w < nb)
            .map(|&(w, weight)| weight * positions[global(w) as usize])
            .sum();
        *out = -sum;
    }
    let mut rhs = vec![DVec3::ZERO; unknowns];
    system.laplacian_on_unknowns(&lx, &mut rhs);
    rhs.iter_mut().for_each(|r| *r = -*r);
    let mut x: Vec<DVec3> = positions[base as usize..].to_vec();
    let nonzeros: usize = system.patch.iter().map(|n| n.len() + 1).sum::<usize>() * 2;
    let max_iterations = (WORK_BOUND / nonzeros.max(1)).min(20 * unknowns + 100);
    let converged = conjugate_gradients(&system, &rhs, &mut x, max_iterations);
    positions[base as usize..].copy_from_slice(&x);
    converged
}

/// The weight of edge `ab`: `1 / |a − b|` (the scale-dependent umbrella), so that a long edge
/// of an anisotropic mesh pulls less than a short one.
fn edge_weight(a: DVec3, b: DVec3) -> f64 {
    1.0 / a.distance(b).max(f64::MIN_POSITIVE)
}

/// Componentwise dot product of two vectors of `DVec3`.
fn dot(a: &[DVec3], b: &[DVec3]) -> DVec3 {
    a.iter().zip(b).map(|(x, y)| *x * *y).sum()
}

/// Solves `(L²)_{II} x = rhs` for the three coordinates at once (each coordinate its own CG).
fn conjugate_gradients(
    system: &System,
    rhs: &[DVec3],
    x: &mut [DVec3],
    max_iterations: usize,
) -> bool {
    let n = x.len();
    let mut y = vec![DVec3::ZERO; n + system.nb];
    let mut apply = |z: &[DVec3], out: &mut [DVec3]| {
        system.laplacian_of_unknowns(z, &mut y);
        system.laplacian_on_unknowns(&y, out);
    };
    let mut ap = vec![DVec3::ZERO; n];
    apply(x, &mut ap);
    let mut r: Vec<DVec3> = rhs.iter().zip(&ap).map(|(b, a)| *b - *a).collect();
    let mut p = r.clone();
    let mut rr = dot(&r, &r);
    // One scale for the three coordinates: a flat hole has a zero right-hand side in one.
    let scale = dot(rhs, rhs)
        .max(dot(&ap, &ap))
        .max_element()
        .max(f64::MIN_POSITIVE);
    let done = |rr: DVec3| rr.max_element() <= TOLERANCE * TOLERANCE * scale;
    for _ in 0..max_iterations {
        if done(rr) {
            return true;
        }
        apply(&p, &mut ap);
        let pap = dot(&p, &ap);
        // A component that already converged has rr = 0: leave it (alpha 0).
        let alpha = DVec3::select(pap.cmpgt(DVec3::ZERO), rr / pap, DVec3::ZERO);
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        let rr_new = dot(&r, &r);
        let beta = DVec3::select(rr.cmpgt(DVec3::ZERO), rr_new / rr, DVec3::ZERO);
        for i in 0..n {
            p[i] = r[i] + beta * p[i];
        }
        rr = rr_new;
    }
    done(rr)
}
