//! Extracting the output T: the restricted triangles, oriented like G, on their own vertex set.
//!
//! Each restricted facet is first oriented so that its normal agrees with the normal of G at
//! the point where its dual meets G. That guess is wrong for a tiny triangle near a crease of G
//! (the crossing lies on the other facet of the crease, whose normal points elsewhere): a dense
//! bunny came out closed, manifold and of genus 0, but not oriented. So T is then oriented the
//! way the input is ([`crate::input::orient`]): consistently across manifold edges, and outward
//! (positive signed volume) per component — the convention of G.

use super::report::{timed, Timings};
use super::state::Refiner;
use crate::clock;
use crate::delaunay::VertexId;
use crate::geom::DVec3;
use crate::input::orient::orient;
use crate::input::topology::Topology;

/// The restricted triangles of the current sample, re-indexed onto the samples they use, and
/// the sample id of each output vertex; the seconds of extraction and orientation are added
/// to `timings`.
pub fn extract(r: &Refiner, timings: &mut Timings) -> (Vec<DVec3>, Vec<[u32; 3]>, Vec<VertexId>) {
    let start = clock::now();
    let surface = r.oracle.surface();
    let mut index = vec![u32::MAX; r.dt.num_vertices() + 1];
    let mut samples = Vec::new();
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    // Only what is needed of each record (16 bytes instead of the whole record: this copy
    // is the output phase's largest), sorted for a deterministic output order regardless of
    // the pool's history.
    let mut records: Vec<([u32; 3], u32)> =
        r.duals.iter().map(|f| (f.vertices, f.triangle)).collect();
    records.sort_unstable_by_key(|f| f.0);
    triangles.reserve_exact(records.len());
    for (vertices, triangle) in records {
        let [a, b, c] = vertices;
        let (pa, pb, pc) = (r.position(a), r.position(b), r.position(c));
        let n = (pb - pa).cross(pc - pa);
        let g = surface.triangle_normal(triangle as usize);
        let tri = if n.dot(g) >= 0.0 {
            [a, b, c]
        } else {
            [a, c, b]
        };
        triangles.push(tri.map(|v| {
            let slot = &mut index[v as usize];
            if *slot == u32::MAX {
                *slot = positions.len() as u32;
                positions.push(r.position(v));
                samples.push(v);
            }
            *slot
        }));
    }
    timings.extract += clock::now() - start;
    timed(&mut timings.orient, || {
        orient_outward(&positions, &mut triangles)
    });
    (positions, triangles, samples)
}

/// Makes `triangles` consistently oriented across their manifold edges and outward per
/// component (positive signed volume), with the routine that orients the input.
pub fn orient_outward(positions: &[DVec3], triangles: &mut [[u32; 3]]) {
    let topo = Topology::of(triangles, positions.len());
    let o = orient(positions, triangles, &topo);
    for (t, f) in triangles.iter_mut().zip(o.flip) {
        if f {
            t.swap(1, 2);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quality::topology;

    #[test]
    fn a_flipped_triangle_and_an_inside_out_component_are_turned_outward() {
        // A tetrahedron with one face reversed, and a second one entirely inside out.
        let p = |x, y, z| DVec3::new(x, y, z);
        let mut positions = vec![p(0., 0., 0.), p(1., 0., 0.), p(0., 1., 0.), p(0., 0., 1.)];
        positions.extend(positions.clone().iter().map(|&x| x + DVec3::splat(5.0)));
        let good = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let mut tris: Vec<[u32; 3]> = good.to_vec();
        tris[2] = [0, 2, 3];
        tris.extend(good.iter().map(|t| [t[0] + 4, t[2] + 4, t[1] + 4]));
        assert!(!topology(8, &tris).oriented);
        orient_outward(&positions, &mut tris);
        let topo = topology(8, &tris);
        assert!(topo.oriented && topo.closed && topo.manifold);
        for comp in [0, 4] {
            let v: f64 = tris[comp..comp + 4]
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| positions[i as usize] - positions[comp]);
                    a.dot(b.cross(c))
                })
                .sum();
            assert!(v > 0.0, "component at {comp} has volume {v}");
        }
    }
}
