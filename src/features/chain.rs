//! Chaining feature edges into polylines between corners (see the module docs of `features`).

use super::{FeatureEdge, Polyline};

/// The polylines and corners of a set of feature edges (`ends` sorted `lo < hi`, no
/// duplicates). Every edge lands in exactly one polyline; corners are the vertices of degree
/// other than two, sorted. Open polylines are listed by corner, then by the corner's edges in
/// order; closed loops after them, each from its smallest vertex towards its smaller
/// neighbour.
pub fn chain(edges: &[FeatureEdge]) -> (Vec<Polyline>, Vec<u32>) {
    // Incidence in CSR form over the vertices that have feature edges.
    let mut vertices: Vec<u32> = edges.iter().flat_map(|e| e.ends).collect();
    vertices.sort_unstable();
    vertices.dedup();
    let slot = |v: u32| vertices.binary_search(&v).unwrap_or(usize::MAX);
    let mut start = vec![0usize; vertices.len() + 1];
    for e in edges {
        for v in e.ends {
            start[slot(v) + 1] += 1;
        }
    }
    for i in 0..vertices.len() {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut incident = vec![0u32; start[vertices.len()]];
    for (i, e) in edges.iter().enumerate() {
        for v in e.ends {
            let s = slot(v);
            incident[fill[s]] = i as u32;
            fill[s] += 1;
        }
    }
    let degree = |s: usize| start[s + 1] - start[s];
    let corners: Vec<u32> = (0..vertices.len())
        .filter(|&s| degree(s) != 2)
        .map(|s| vertices[s])
        .collect();
    let other = |e: u32, v: u32| {
        let [a, b] = edges[e as usize].ends;
        if a == v {
            b
        } else {
            a
        }
    };
    let mut used = vec![false; edges.len()];
    let mut polylines = Vec::new();
    // Walks from `from` along edge `first` until a corner, or back to `from` on a loop.
    let walk = |from: u32, first: u32, used: &mut Vec<bool>| {
        let mut chain = vec![from];
        let (mut v, mut e) = (from, first);
        loop {
            used[e as usize] = true;
            v = other(e, v);
            let s = slot(v);
            if degree(s) != 2 || v == from {
                if v != from || degree(s) != 2 {
                    chain.push(v);
                }
                return chain;
            }
            chain.push(v);
            let (e0, e1) = (incident[start[s]], incident[start[s] + 1]);
            e = if e0 == e { e1 } else { e0 };
        }
    };
    for &c in &corners {
        let s = slot(c);
        for &e in &incident[start[s]..start[s + 1]] {
            if !used[e as usize] {
                let vertices = walk(c, e, &mut used);
                polylines.push(Polyline {
                    vertices,
                    closed: false,
                });
            }
        }
    }
    // What is left are loops through vertices of degree two only; edges are sorted by their
    // ends, so the first unused one starts at its loop's smallest vertex.
    for i in 0..edges.len() {
        if used[i] {
            continue;
        }
        let v = edges[i].ends[0];
        let s = slot(v);
        let (e0, e1) = (incident[start[s]], incident[start[s] + 1]);
        let first = if other(e0, v) < other(e1, v) { e0 } else { e1 };
        let vertices = walk(v, first, &mut used);
        polylines.push(Polyline {
            vertices,
            closed: true,
        });
    }
    (polylines, corners)
}
