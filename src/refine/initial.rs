//! The initial sample.
//!
//! The paper starts from one vertex of each component of G (MfldRecov step 1). A Delaunay
//! tetrahedralization of so few points is degenerate (fewer than four points, or all cells
//! unbounded), so we take a few well-separated vertices per component by farthest-point
//! sampling: the first is the vertex furthest from the component's centroid, each next one the
//! vertex furthest from those chosen so far. Points far apart keep the sparsity the termination
//! argument needs (section 6: the initial sample is trivially λ-sparse because its points are far
//! apart relative to the local feature size).

use crate::geom::predicates::{orient3d, Sign};
use crate::geom::DVec3;
use crate::surface::Surface;

/// How many vertices each component contributes.
pub const PER_COMPONENT: usize = 6;

/// Vertex ids of G chosen as the initial sample, component by component.
pub fn initial_sample(surface: &Surface) -> Vec<u32> {
    let mut by_component: Vec<Vec<u32>> = vec![Vec::new(); surface.component_count];
    for (v, &c) in surface.vertex_component.iter().enumerate() {
        by_component[c as usize].push(v as u32);
    }
    let mut chosen = Vec::new();
    for verts in &by_component {
        chosen.extend(farthest_points(&surface.positions, verts, PER_COMPONENT));
    }
    ensure_full_dimension(&surface.positions, &mut chosen);
    chosen
}

/// Farthest-point samples can all lie in one plane (the outer equator of a torus): then add the
/// vertex of G furthest from that plane, so that the tetrahedralization is three-dimensional
/// from the start. (A closed surface is never planar, so such a vertex exists.)
fn ensure_full_dimension(positions: &[DVec3], chosen: &mut Vec<u32>) {
    let p = |i: usize| positions[chosen[i] as usize];
    let Some(b) = (1..chosen.len()).find(|&i| p(i) != p(0)) else {
        return;
    };
    let Some(c) = (1..chosen.len()).find(|&i| (p(b) - p(0)).cross(p(i) - p(0)) != DVec3::ZERO)
    else {
        return;
    };
    let (a, b, c) = (p(0), p(b), p(c));
    let flat = chosen
        .iter()
        .all(|&v| orient3d(a, b, c, positions[v as usize]) == Sign::Zero);
    if !flat {
        return;
    }
    let n = (b - a).cross(c - a);
    let far = (0..positions.len())
        .max_by(|&x, &y| {
            let d = |v: usize| (positions[v] - a).dot(n).abs();
            d(x).total_cmp(&d(y))
        })
        .expect("non-empty");
    chosen.push(far as u32);
}

fn farthest_points(positions: &[DVec3], verts: &[u32], k: usize) -> Vec<u32> {
    if verts.is_empty() {
        return Vec::new();
    }
    let centroid = verts.iter().map(|&v| positions[v as usize]).sum::<DVec3>() / verts.len() as f64;
    let first = *verts
        .iter()
        .max_by(|&&a, &&b| {
            let d = |v: u32| (positions[v as usize] - centroid).length_squared();
            d(a).total_cmp(&d(b))
        })
        .expect("non-empty");
    let mut chosen = vec![first];
    let mut dist: Vec<f64> = verts
        .iter()
        .map(|&v| (positions[v as usize] - positions[first as usize]).length_squared())
        .collect();
    while chosen.len() < k.min(verts.len()) {
        let (i, &d) = dist
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .expect("non-empty");
        if d == 0.0 {
            break;
        }
        let next = verts[i];
        chosen.push(next);
        for (j, &v) in verts.iter().enumerate() {
            dist[j] =
                dist[j].min((positions[v as usize] - positions[next as usize]).length_squared());
        }
    }
    chosen
}
