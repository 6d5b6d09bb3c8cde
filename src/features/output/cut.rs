//! The output cut along its chains, against G cut along its features (checks 3–5 of
//! `features::output`): output vertices on G, triangles on one patch, output patches matched
//! one to one with G's, the boundary kept, and each patch's Euler characteristic and boundary
//! loops.

use super::chains::Chains;
use super::locate::Located;
use super::{Ground, OutputFailure, OutputFailureKind};
use crate::geom::DVec3;
use crate::input::topology::{dense_labels, DisjointSets, Topology};

/// The patches common to `a` and `b` (both sorted).
fn common(a: &[u32], b: &[u32]) -> Vec<u32> {
    a.iter()
        .copied()
        .filter(|x| b.binary_search(x).is_ok())
        .collect()
}

fn centroid(positions: &[DVec3], t: [u32; 3]) -> DVec3 {
    t.iter().map(|&v| positions[v as usize]).sum::<DVec3>() / 3.0
}

/// Checks 3–5 (see the module docs).
pub fn check_patches(
    ground: &Ground,
    located: &Located,
    chains: &Chains,
    positions: &[DVec3],
    triangles: &[[u32; 3]],
) -> Result<(), OutputFailure> {
    let fail = |kind, message: String| OutputFailure::new(kind, message);
    // Output vertices on G.
    for t in triangles {
        if let Some(&v) = t.iter().find(|&&v| located.patches(v).is_empty()) {
            let mut f = fail(
                OutputFailureKind::VertexOffSurface,
                format!(
                    "output vertex {v} at {} is farther than the tolerance from every triangle \
                     of G",
                    positions[v as usize]
                ),
            );
            f.vertex = Some(v);
            f.position = Some(positions[v as usize]);
            return Err(f);
        }
    }
    // Each triangle on the closure of a patch.
    let mut candidates = Vec::with_capacity(triangles.len());
    for (k, t) in triangles.iter().enumerate() {
        let c = common(
            &common(located.patches(t[0]), located.patches(t[1])),
            located.patches(t[2]),
        );
        if c.is_empty() {
            let mut f = fail(
                OutputFailureKind::TriangleStraddles,
                format!(
                    "output triangle {k} {t:?} straddles a feature: its vertices touch the \
                     patches {:?}, {:?} and {:?} of G, none common to all three",
                    located.patches(t[0]),
                    located.patches(t[1]),
                    located.patches(t[2])
                ),
            );
            f.triangle = Some(k as u32);
            f.position = Some(centroid(positions, *t));
            return Err(f);
        }
        candidates.push(c);
    }
    // Output patches: T cut along its chain edges.
    let topology = Topology::of(triangles, positions.len());
    let mut sets = DisjointSets::new(triangles.len());
    for (e, &ends) in topology.edges.iter().enumerate() {
        if chains.polyline_of(ends).is_some() {
            continue;
        }
        let uses = topology.uses_of(e);
        for w in uses.windows(2) {
            sets.union(w[0].triangle, w[1].triangle);
        }
    }
    let (label, count) = dense_labels(&mut sets, triangles.len());
    let mut shared: Vec<Option<(Vec<u32>, usize)>> = vec![None; count];
    for (k, c) in candidates.iter().enumerate() {
        let slot = &mut shared[label[k] as usize];
        match slot {
            None => *slot = Some((c.clone(), k)),
            Some((s, first)) => {
                let both = common(s, c);
                if both.is_empty() {
                    let mut f = fail(
                        OutputFailureKind::PatchMixed,
                        format!(
                            "output triangles {first} and {k} are in one output patch (T cut \
                             along its chains) but on different patches of G ({:?} and {:?}): \
                             the output patch reaches across a feature",
                            s, c
                        ),
                    );
                    f.triangle = Some(k as u32);
                    f.position = Some(centroid(positions, triangles[k]));
                    return Err(f);
                }
                *s = both;
            }
        }
    }
    // Each output patch on one patch of G, one to one.
    let mut patch_of = Vec::with_capacity(count);
    let mut owner: Vec<Option<usize>> = vec![None; located.patch_count];
    for (o, slot) in shared.iter().enumerate() {
        let (c, first) = slot.as_ref().expect("every output patch has a triangle");
        let p = match c.len() {
            1 => c[0],
            _ => located.nearest_patch(ground, centroid(positions, triangles[*first]), c),
        };
        if let Some(other) = owner[p as usize] {
            let theirs = shared[other].as_ref().map_or(0, |s| s.1);
            let mut f = fail(
                OutputFailureKind::PatchSplit,
                format!(
                    "patch {p} of G has two output patches, with output triangles {theirs} and \
                     {first}: a chain cuts across it or the output misses a connection"
                ),
            );
            f.patch = Some(p);
            f.triangle = Some(*first as u32);
            f.position = Some(centroid(positions, triangles[*first]));
            return Err(f);
        }
        owner[p as usize] = Some(o);
        patch_of.push(p);
    }
    if let Some(p) = owner.iter().position(Option::is_none) {
        let t = located
            .patch
            .iter()
            .position(|&x| x as usize == p)
            .unwrap_or(0);
        let mut f = fail(
            OutputFailureKind::PatchMissing,
            format!(
                "patch {p} of G (with triangle {t}) has no output triangle on it alone: the \
                 output covers it by triangles that also lie on other patches, or not at all"
            ),
        );
        f.patch = Some(p as u32);
        f.position = ground
            .triangles
            .get(t)
            .map(|&tri| centroid(ground.positions, tri));
        return Err(f);
    }
    check_boundary(located, chains, &topology, positions)?;
    // Topology per patch.
    let out_members = members(located.patch_count, triangles.len(), |k| {
        patch_of[label[k] as usize]
    });
    let in_members = members(located.patch_count, ground.triangles.len(), |t| {
        located.patch[t]
    });
    let (mut in_local, mut out_local) = (
        vec![u32::MAX; ground.positions.len()],
        vec![u32::MAX; positions.len()],
    );
    for p in 0..located.patch_count {
        let g = patch_topology(ground.triangles, &mut in_local, &in_members[p]);
        let o = patch_topology(triangles, &mut out_local, &out_members[p]);
        if g != o {
            let first = out_members[p][0] as usize;
            let mut f = fail(
                OutputFailureKind::PatchTopology,
                format!(
                    "patch {p} of G has Euler characteristic {} and {} boundary loops, its \
                     output patch (triangle {first} and {} more) {} and {}",
                    g.0,
                    g.1,
                    out_members[p].len() - 1,
                    o.0,
                    o.1
                ),
            );
            f.patch = Some(p as u32);
            f.triangle = Some(first as u32);
            f.position = Some(centroid(positions, triangles[first]));
            return Err(f);
        }
    }
    Ok(())
}

/// Check 4: output boundary edges are the chain edges of G's boundary polylines.
fn check_boundary(
    located: &Located,
    chains: &Chains,
    topology: &Topology,
    positions: &[DVec3],
) -> Result<(), OutputFailure> {
    let mismatch = |ends: [u32; 2], message: String| {
        let mut f = OutputFailure::new(OutputFailureKind::BoundaryMismatch, message);
        f.vertex = Some(ends[0]);
        f.polyline = chains.polyline_of(ends);
        f.position = Some((positions[ends[0] as usize] + positions[ends[1] as usize]) / 2.0);
        f
    };
    for &e in &topology.boundary_edges {
        let ends = topology.edges[e as usize];
        let on_boundary = chains
            .polyline_of(ends)
            .is_some_and(|p| located.boundary[p as usize]);
        if !on_boundary {
            return Err(mismatch(
                ends,
                format!(
                    "output edge {ends:?} has one triangle but is no chain edge of a boundary \
                     polyline of G: the output has a boundary G has not"
                ),
            ));
        }
    }
    for &(ends, p) in &chains.edges {
        if !located.boundary[p as usize] {
            continue;
        }
        let uses = topology
            .edges
            .binary_search(&ends)
            .map_or(0, |e| topology.uses_of(e).len());
        if uses != 1 {
            return Err(mismatch(
                ends,
                format!(
                    "output edge {ends:?} is on boundary polyline {p} of G but has {uses} \
                     triangles, not one: the output does not keep G's boundary there"
                ),
            ));
        }
    }
    Ok(())
}

/// The members of each of `groups` groups among `0..n`, by `group_of`, in order.
fn members(groups: usize, n: usize, group_of: impl Fn(usize) -> u32) -> Vec<Vec<u32>> {
    let mut out = vec![Vec::new(); groups];
    for k in 0..n {
        out[group_of(k) as usize].push(k as u32);
    }
    out
}

/// Euler characteristic and boundary loops of the triangles `members` of `triangles`.
/// `local` is scratch of one entry per vertex, all `u32::MAX`, and left so.
fn patch_topology(triangles: &[[u32; 3]], local: &mut [u32], members: &[u32]) -> (i64, usize) {
    let mut used = 0u32;
    let sub: Vec<[u32; 3]> = members
        .iter()
        .map(|&k| {
            triangles[k as usize].map(|v| {
                if local[v as usize] == u32::MAX {
                    local[v as usize] = used;
                    used += 1;
                }
                local[v as usize]
            })
        })
        .collect();
    for &k in members {
        for v in triangles[k as usize] {
            local[v as usize] = u32::MAX;
        }
    }
    let topology = Topology::of(&sub, used as usize);
    let euler = used as i64 - topology.edges.len() as i64 + sub.len() as i64;
    (euler, topology.loop_count)
}
