//! The boundary loops of an oriented triangle mesh, and the figures of a filled hole.
//!
//! Each boundary edge is used by one triangle, which traverses it `a → b`; the patch must
//! traverse it `b → a` to be oriented like its neighbour. Following these reversed edges from
//! vertex to vertex walks each hole once. On a manifold boundary every boundary vertex has
//! exactly one reversed edge out and one in; a vertex with two (two holes touching, or a hole
//! pinched at a vertex) makes the loop non-simple, `HoleNotSimple`.

use super::HoleError;
use crate::geom::DVec3;
use crate::input::input_error::InputError;
use crate::input::topology::Topology;
use std::collections::HashMap;

/// One hole: its boundary walked in the patch's direction.
#[derive(Clone, Debug)]
pub struct Hole {
    /// Boundary vertices (input ids, welded): the patch traverses `vertices[i] → vertices[i+1]`.
    pub vertices: Vec<u32>,
    /// For each boundary edge `vertices[i] → vertices[i+1]`, the third corner of the mesh
    /// triangle on its other side (which traverses it `vertices[i+1] → vertices[i]`).
    pub outside: Vec<u32>,
    /// Connected component of the mesh the hole belongs to.
    pub component: u32,
}

/// The holes of `triangles` (oriented consistently per component), in the order of their
/// first boundary edge in `topology.boundary_edges`.
pub fn boundary_loops(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    topology: &Topology,
) -> Result<Vec<Hole>, InputError> {
    let not_simple = |v: u32| {
        InputError::from(HoleError::NotSimple {
            vertex: v as usize + 1,
            position: positions[v as usize].to_array(),
        })
    };
    // vertex -> (next vertex along the patch's direction, outside corner, component)
    let mut next: HashMap<u32, (u32, u32, u32)> = HashMap::new();
    let mut has_incoming: HashMap<u32, ()> = HashMap::new();
    let mut starts = Vec::with_capacity(topology.boundary_edges.len());
    for &e in &topology.boundary_edges {
        let u = topology.uses_of(e as usize)[0];
        let tri = triangles[u.triangle as usize];
        let s = u.slot as usize;
        let (a, b, c) = (tri[s], tri[(s + 1) % 3], tri[(s + 2) % 3]);
        let component = topology.triangle_component[u.triangle as usize];
        if next.insert(b, (a, c, component)).is_some() {
            return Err(not_simple(b));
        }
        if has_incoming.insert(a, ()).is_some() {
            return Err(not_simple(a));
        }
        starts.push(b);
    }
    let mut visited: HashMap<u32, ()> = HashMap::new();
    let mut holes = Vec::new();
    for &start in &starts {
        if visited.contains_key(&start) {
            continue;
        }
        let mut hole = Hole {
            vertices: Vec::new(),
            outside: Vec::new(),
            component: next[&start].2,
        };
        let mut v = start;
        loop {
            let Some(&(w, outside, _)) = next.get(&v) else {
                return Err(not_simple(v));
            };
            if visited.insert(v, ()).is_some() {
                return Err(not_simple(v));
            }
            hole.vertices.push(v);
            hole.outside.push(outside);
            v = w;
            if v == start {
                break;
            }
        }
        holes.push(hole);
    }
    Ok(holes)
}

/// The centroid of some vertices.
pub fn centroid(positions: &[DVec3], vertices: &[u32]) -> DVec3 {
    let sum: DVec3 = vertices.iter().map(|&v| positions[v as usize]).sum();
    sum / vertices.len().max(1) as f64
}

/// Largest angle in degrees between the normals of two triangles across an edge of `patch`,
/// its boundary edges (against the mesh triangle outside) included.
pub fn max_dihedral_deg(positions: &[DVec3], patch: &[[u32; 3]], hole: &Hole) -> f64 {
    let p = |v: u32| positions[v as usize];
    let normal = |t: [u32; 3]| {
        (p(t[1]) - p(t[0]))
            .cross(p(t[2]) - p(t[0]))
            .normalize_or_zero()
    };
    let mut normal_of_edge: HashMap<(u32, u32), DVec3> = HashMap::new();
    for &t in patch {
        let n = normal(t);
        for s in 0..3 {
            normal_of_edge.insert((t[s], t[(s + 1) % 3]), n);
        }
    }
    let n = hole.vertices.len();
    for i in 0..n {
        let (a, b) = (hole.vertices[i], hole.vertices[(i + 1) % n]);
        normal_of_edge.insert((b, a), normal([b, a, hole.outside[i]]));
    }
    let mut max_cos_gap = 0.0f64;
    for (&(a, b), &n1) in &normal_of_edge {
        if let Some(&n2) = normal_of_edge.get(&(b, a)) {
            max_cos_gap = max_cos_gap.max(1.0 - n1.dot(n2).clamp(-1.0, 1.0));
        }
    }
    (1.0 - max_cos_gap).acos().to_degrees()
}

/// Relative size below which a closed component's volume counts as none (see
/// [`check_encloses_something`]).
pub const FLAT_VOLUME_RELATIVE: f64 = 1e-10;

/// `HoleEnclosesNothing` when a component that received patches closes into a sheet with
/// `|volume| <= FLAT_VOLUME_RELATIVE · d³`, `d` the diagonal of its box.
pub fn check_encloses_something(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    topology: &Topology,
    holes: &[Hole],
    patches: &[(Vec<[u32; 3]>, super::HoleFilled)],
) -> Result<(), InputError> {
    let mut patched: HashMap<u32, usize> = HashMap::new(); // component -> first hole
    for (h, hole) in holes.iter().enumerate() {
        patched.entry(hole.component).or_insert(h);
    }
    let mut volume = vec![0.0f64; topology.component_count];
    let mut lo = vec![DVec3::splat(f64::INFINITY); topology.component_count];
    let mut hi = vec![DVec3::splat(f64::NEG_INFINITY); topology.component_count];
    let reference: Vec<DVec3> = holes
        .iter()
        .map(|h| positions[h.vertices[0] as usize])
        .collect();
    let mut add = |c: usize, t: &[u32; 3], origin: DVec3| {
        let [a, b, d] = t.map(|v| positions[v as usize] - origin);
        volume[c] += a.dot(b.cross(d)) / 6.0;
        for q in [a, b, d] {
            lo[c] = lo[c].min(q);
            hi[c] = hi[c].max(q);
        }
    };
    for (t, tri) in triangles.iter().enumerate() {
        let c = topology.triangle_component[t];
        if let Some(&h) = patched.get(&c) {
            add(c as usize, tri, reference[h]);
        }
    }
    for (hole, (patch, _)) in holes.iter().zip(patches) {
        let origin = reference[patched[&hole.component]];
        for tri in patch {
            add(hole.component as usize, tri, origin);
        }
    }
    let mut components: Vec<(&u32, &usize)> = patched.iter().collect();
    components.sort_unstable_by_key(|&(_, &h)| h);
    for (&c, &h) in components {
        let d = (hi[c as usize] - lo[c as usize]).length();
        if volume[c as usize].abs() <= FLAT_VOLUME_RELATIVE * d * d * d {
            let hole = &holes[h];
            return Err(HoleError::EnclosesNothing {
                edges: hole.vertices.len(),
                position: centroid(positions, &hole.vertices).to_array(),
            }
            .into());
        }
    }
    Ok(())
}
