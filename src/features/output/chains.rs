//! The chain of output edges along each polyline of G (check 2 of `features::output`): a walk
//! from the output vertex at the polyline's first corner (a closed loop: from its output
//! vertex of least arc length), each step to the output neighbour on the polyline with the
//! least parameter ahead, until the polyline's end; then every output vertex on the polyline
//! must have been visited.

use super::locate::{segment_distance, Located};
use super::{Ground, OutputFailure, OutputFailureKind};
use crate::geom::DVec3;

/// The chains of every polyline.
pub struct Chains {
    /// Chain edges `[lo, hi]` with their polyline, sorted.
    pub edges: Vec<([u32; 2], u32)>,
    /// See [`super::OutputCheck::max_chord_deviation`].
    pub max_chord_deviation: f64,
}

impl Chains {
    /// The polyline whose chain has the output edge `ends`, if any.
    pub fn polyline_of(&self, ends: [u32; 2]) -> Option<u32> {
        let key = [ends[0].min(ends[1]), ends[0].max(ends[1])];
        let i = self.edges.partition_point(|e| e.0 < key);
        self.edges.get(i).filter(|e| e.0 == key).map(|e| e.1)
    }

    /// Finds every chain, or the first polyline without one.
    pub fn find(
        ground: &Ground,
        located: &Located,
        positions: &[DVec3],
        triangles: &[[u32; 3]],
    ) -> Result<Chains, OutputFailure> {
        let n = positions.len();
        let neighbours = adjacency(n, triangles);
        let neighbours_of = |v: u32| {
            &neighbours.1[neighbours.0[v as usize] as usize..neighbours.0[v as usize + 1] as usize]
        };
        let f = ground.features;
        let mut on_polyline: Vec<Vec<(u32, f64)>> = vec![Vec::new(); f.polylines.len()];
        for v in 0..n as u32 {
            for l in located.locs(v) {
                on_polyline[l.poly as usize].push((v, l.s));
            }
        }
        let tol = located.tol;
        let mut chains = Chains {
            edges: Vec::new(),
            max_chord_deviation: 0.0,
        };
        let mut visited = vec![u32::MAX; n];
        for (p, line) in f.polylines.iter().enumerate() {
            let length = *located.arc[p].last().unwrap_or(&0.0);
            let fail = |kind, v: Option<u32>, message: String| {
                let mut failure = OutputFailure::new(kind, message);
                failure.polyline = Some(p as u32);
                failure.vertex = v;
                failure.position = v.map(|v| positions[v as usize]);
                failure
            };
            let corner_of = |g: u32| f.corners.binary_search(&g).ok();
            let (w0, s0) = match line.closed {
                false => {
                    let c = corner_of(line.vertices[0]).unwrap_or(0);
                    (located.at_corner(c), 0.0)
                }
                true => match on_polyline[p]
                    .iter()
                    .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
                {
                    Some(&(v, s)) => (v, s),
                    None => {
                        return Err(fail(
                            OutputFailureKind::PolylineMissing,
                            None,
                            format!(
                                "closed polyline {p} of G (from vertex {}, {} edges) has no \
                                 output vertex on it",
                                line.vertices[0],
                                line.edge_count()
                            ),
                        ))
                    }
                },
            };
            let stamp = p as u32;
            visited[w0 as usize] = stamp;
            let (mut cur, mut cur_s, mut steps) = (w0, s0, 0usize);
            while cur_s < length - tol {
                let ahead = neighbours_of(cur)
                    .iter()
                    .flat_map(|&u| {
                        located
                            .locs(u)
                            .iter()
                            .filter(|l| l.poly == stamp && l.s > cur_s + tol)
                            .map(move |l| (l.s, u))
                    })
                    .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                let Some((s, next)) = ahead else {
                    if line.closed && steps >= 2 && neighbours_of(cur).contains(&w0) {
                        let end = length + s0;
                        chains.add(ground, located, p, (cur, cur_s), (w0, end), positions);
                        break;
                    }
                    return Err(fail(
                        OutputFailureKind::PolylineBroken,
                        Some(cur),
                        format!(
                            "the chain of polyline {p} of G (vertices {} to {}) stops at output \
                             vertex {cur} at {}, {:.1}% along it: no output edge goes on along \
                             the polyline",
                            line.vertices[0],
                            line.vertices[line.vertices.len() - 1],
                            positions[cur as usize],
                            100.0 * cur_s / length.max(f64::MIN_POSITIVE)
                        ),
                    ));
                };
                chains.add(ground, located, p, (cur, cur_s), (next, s), positions);
                visited[next as usize] = stamp;
                (cur, cur_s, steps) = (next, s, steps + 1);
            }
            if !line.closed {
                let end = line.vertices[line.vertices.len() - 1];
                let c = corner_of(end).unwrap_or(0);
                if cur != located.at_corner(c) {
                    return Err(fail(
                        OutputFailureKind::PolylineBroken,
                        Some(cur),
                        format!(
                            "the chain of polyline {p} of G ends at output vertex {cur}, not at \
                             the output vertex {} of its end corner (vertex {end})",
                            located.at_corner(c)
                        ),
                    ));
                }
            }
            if let Some(&(v, s)) = on_polyline[p]
                .iter()
                .find(|x| visited[x.0 as usize] != stamp)
            {
                return Err(fail(
                    OutputFailureKind::VertexOffChain,
                    Some(v),
                    format!(
                        "output vertex {v} at {} is on polyline {p} of G, {:.1}% along it, but \
                         not on its chain (an output edge passes it by)",
                        positions[v as usize],
                        100.0 * s / length.max(f64::MIN_POSITIVE)
                    ),
                ));
            }
        }
        chains.edges.sort_unstable();
        Ok(chains)
    }

    /// Records the chain edge from `a` to `b` (parameters increasing; `b`'s beyond the length
    /// on a loop's closing edge) and the distance of the polyline's vertices between them to
    /// it.
    fn add(
        &mut self,
        ground: &Ground,
        located: &Located,
        p: usize,
        (a, sa): (u32, f64),
        (b, sb): (u32, f64),
        positions: &[DVec3],
    ) {
        self.edges.push(([a.min(b), a.max(b)], p as u32));
        let arc = &located.arc[p];
        let line = &ground.features.polylines[p];
        let m = line.vertices.len();
        let length = arc[arc.len() - 1];
        let (pa, pb) = (positions[a as usize], positions[b as usize]);
        let tol = located.tol;
        let mut worst = 0.0f64;
        // Vertex k of the polyline is at arc[k] (k = m on a loop: its first vertex again); on
        // the closing edge of a loop, the parameters past the length wrap around.
        let mut visit = |lo: f64, hi: f64| {
            let first = arc.partition_point(|&x| x <= lo + tol);
            for (k, &x) in arc.iter().enumerate().skip(first) {
                if x >= hi - tol {
                    break;
                }
                let g = ground.positions[line.vertices[k % m] as usize];
                worst = worst.max(segment_distance(g, pa, pb).0);
            }
        };
        // `visit(lo, hi)` measures the vertices strictly inside `(lo + ε, hi − ε)`.
        match sb > length {
            false => visit(sa, sb),
            true => {
                // Up to and with the first vertex at the length, then on from it.
                visit(sa, length + 2.0 * tol);
                visit(0.0, sb - length);
            }
        }
        self.max_chord_deviation = self
            .max_chord_deviation
            .max(worst / located.diagonal.max(f64::MIN_POSITIVE));
    }
}

/// The neighbours of every output vertex through triangle edges, in CSR form (sorted, no
/// repeats): `(start, list)`.
pub fn adjacency(n: usize, triangles: &[[u32; 3]]) -> (Vec<u32>, Vec<u32>) {
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(6 * triangles.len());
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            pairs.push((a, b));
            pairs.push((b, a));
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let mut start = vec![0u32; n + 1];
    for &(a, _) in &pairs {
        start[a as usize + 1] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    (start, pairs.into_iter().map(|x| x.1).collect())
}
