//! An independent Hausdorff distance between two triangle meshes, to check the crate's own
//! estimate (`report.quality.hausdorffRelative`) and the distance bound (`--max-distance`).
//!
//! ```text
//! cargo run --release --example hausdorff -- INPUT.obj OUTPUT.obj [--samples N] [--seed S]
//! ```
//! Prints one JSON line: `hausdorff` and `rms` (two-sided, absolute), both relative to INPUT's
//! bounding-box diagonal as well, and the two one-sided maxima.
//!
//! Nothing of the crate is used: its own OBJ reader (a quad split along its shorter diagonal,
//! the remesher's documented rule for G, other polygons fanned; a non-planar quad's two splits
//! are different surfaces, and measuring the other one stalls the distance at the quads' own
//! non-planarity: 0.35 % of the diagonal on `spot_quadrangulated.obj` at every density), its own
//! point–triangle distance (Ericson, *Real-Time Collision Detection* §5.1.5) and a uniform
//! grid searched in growing shells, so the distance of every probe to the other mesh is exact
//! up to rounding. Probes: every vertex, every edge midpoint and triangle centroid, and N
//! (default 200,000) area-weighted random points per mesh from a fixed-seed generator.

use std::collections::HashMap;

type V = [f64; 3];

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn axpy(p: V, s: f64, d: V) -> V {
    [p[0] + s * d[0], p[1] + s * d[1], p[2] + s * d[2]]
}
fn dist(a: V, b: V) -> f64 {
    dot(sub(a, b), sub(a, b)).sqrt()
}

/// Closest point of triangle abc to p (Ericson §5.1.5), returned as its distance.
fn point_triangle(p: V, a: V, b: V, c: V) -> f64 {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return dist(p, a);
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return dist(p, b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return dist(p, axpy(a, d1 / (d1 - d3), ab));
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return dist(p, c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return dist(p, axpy(a, d2 / (d2 - d6), ac));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return dist(p, axpy(b, w, sub(c, b)));
    }
    let den = 1.0 / (va + vb + vc);
    let (v, w) = (vb * den, vc * den);
    dist(p, axpy(axpy(a, v, ab), w, ac))
}

struct Mesh {
    pos: Vec<V>,
    tris: Vec<[usize; 3]>,
}

fn read_obj(path: &str) -> Mesh {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let (mut pos, mut tris) = (Vec::new(), Vec::new());
    for line in text.lines() {
        let mut w = line.split_whitespace();
        match w.next() {
            Some("v") => {
                let c: Vec<f64> = w.take(3).map(|x| x.parse().expect("number")).collect();
                pos.push([c[0], c[1], c[2]]);
            }
            Some("f") => {
                let ids: Vec<usize> = w
                    .map(|x| {
                        let i: i64 = x.split('/').next().unwrap().parse().expect("index");
                        if i < 0 {
                            (pos.len() as i64 + i) as usize
                        } else {
                            i as usize - 1
                        }
                    })
                    .collect();
                if let [a, b, c, d] = ids[..] {
                    if dist(pos[a], pos[c]) <= dist(pos[b], pos[d]) {
                        tris.extend([[a, b, c], [a, c, d]]);
                    } else {
                        tris.extend([[b, c, d], [b, d, a]]);
                    }
                    continue;
                }
                for k in 1..ids.len().saturating_sub(1) {
                    tris.push([ids[0], ids[k], ids[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Mesh { pos, tris }
}

/// A uniform grid of a mesh's triangles (by bounding box).
struct Grid<'a> {
    m: &'a Mesh,
    cell: f64,
    cells: HashMap<[i64; 3], Vec<u32>>,
    stamp: Vec<u32>,
    mark: u32,
}

impl<'a> Grid<'a> {
    fn new(m: &'a Mesh) -> Grid<'a> {
        let area: f64 = m.tris.iter().map(|&t| tri_area(m, t)).sum();
        let cell = 2.0 * (area / m.tris.len().max(1) as f64).sqrt().max(1e-300);
        let mut cells: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
        let key = |x: f64| (x / cell).floor() as i64;
        for (i, t) in m.tris.iter().enumerate() {
            let p = t.map(|v| m.pos[v]);
            let lo: Vec<i64> = (0..3)
                .map(|k| key(p[0][k].min(p[1][k]).min(p[2][k])))
                .collect();
            let hi: Vec<i64> = (0..3)
                .map(|k| key(p[0][k].max(p[1][k]).max(p[2][k])))
                .collect();
            for x in lo[0]..=hi[0] {
                for y in lo[1]..=hi[1] {
                    for z in lo[2]..=hi[2] {
                        cells.entry([x, y, z]).or_default().push(i as u32);
                    }
                }
            }
        }
        Grid {
            m,
            cell,
            cells,
            stamp: vec![0; m.tris.len()],
            mark: 0,
        }
    }

    /// Exact distance from p to the mesh: shells of cells around p's cell until the nearest
    /// triangle found is nearer than every unsearched cell.
    fn distance(&mut self, p: V) -> f64 {
        self.mark += 1;
        let c = p.map(|x| (x / self.cell).floor() as i64);
        let mut best = f64::INFINITY;
        for k in 0i64.. {
            for x in -k..=k {
                for y in -k..=k {
                    for z in -k..=k {
                        if x.abs().max(y.abs()).max(z.abs()) != k {
                            continue;
                        }
                        let Some(list) = self.cells.get(&[c[0] + x, c[1] + y, c[2] + z]) else {
                            continue;
                        };
                        for &t in list {
                            if self.stamp[t as usize] == self.mark {
                                continue;
                            }
                            self.stamp[t as usize] = self.mark;
                            let [a, b, cc] = self.m.tris[t as usize].map(|v| self.m.pos[v]);
                            best = best.min(point_triangle(p, a, b, cc));
                        }
                    }
                }
            }
            // Every point outside the searched cube is at least k cells away from p.
            if best <= k as f64 * self.cell || k > 1 << 20 {
                return best;
            }
        }
        best
    }
}

fn tri_area(m: &Mesh, t: [usize; 3]) -> f64 {
    let [a, b, c] = t.map(|v| m.pos[v]);
    0.5 * dot(cross(sub(b, a), sub(c, a)), cross(sub(b, a), sub(c, a))).sqrt()
}

/// Probes of `m`: vertices, edge midpoints, centroids and `n` random area-weighted points.
fn probes(m: &Mesh, n: usize, seed: u64) -> Vec<V> {
    let mut out = m.pos.clone();
    for &[a, b, c] in &m.tris {
        let [pa, pb, pc] = [a, b, c].map(|v| m.pos[v]);
        let mid = |p: V, q: V| {
            [
                0.5 * (p[0] + q[0]),
                0.5 * (p[1] + q[1]),
                0.5 * (p[2] + q[2]),
            ]
        };
        out.push(mid(pa, pb));
        out.push(mid(pb, pc));
        out.push(mid(pc, pa));
        out.push([0, 1, 2].map(|k| (pa[k] + pb[k] + pc[k]) / 3.0));
    }
    let mut cumulative = Vec::with_capacity(m.tris.len());
    let mut total = 0.0;
    for &t in &m.tris {
        total += tri_area(m, t);
        cumulative.push(total);
    }
    let mut state = seed | 1;
    let mut rand = move || {
        // xorshift64*
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..n {
        let x = rand() * total;
        let t = cumulative.partition_point(|&c| c < x).min(m.tris.len() - 1);
        let [a, b, c] = m.tris[t].map(|v| m.pos[v]);
        let (mut u, mut v) = (rand(), rand());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        out.push(axpy(axpy(a, u, sub(b, a)), v, sub(c, a)));
    }
    out
}

fn one_sided(from: &Mesh, to: &Mesh, n: usize, seed: u64) -> (f64, f64, usize) {
    let mut grid = Grid::new(to);
    let pts = probes(from, n, seed);
    let (mut worst, mut sq) = (0.0f64, 0.0f64);
    for &p in &pts {
        let d = grid.distance(p);
        worst = worst.max(d);
        sq += d * d;
    }
    (worst, sq, pts.len())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: hausdorff INPUT.obj OUTPUT.obj [--samples N] [--seed S]");
        std::process::exit(2);
    }
    let mut samples = 200_000usize;
    let mut seed = 12345u64;
    let mut it = args[2..].iter();
    while let Some(flag) = it.next() {
        let value = it.next().expect("a value");
        match flag.as_str() {
            "--samples" => samples = value.parse().expect("a count"),
            "--seed" => seed = value.parse().expect("a seed"),
            other => panic!("unknown option {other}"),
        }
    }
    let (g, t) = (read_obj(&args[0]), read_obj(&args[1]));
    let (lo, hi) = g.pos.iter().fold(
        ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
        |(lo, hi), p| {
            (
                [0, 1, 2].map(|k| lo[k].min(p[k])),
                [0, 1, 2].map(|k| hi[k].max(p[k])),
            )
        },
    );
    let diag = dist(lo, hi);
    let (gt, gsq, gn) = one_sided(&g, &t, samples, seed);
    let (tg, tsq, tn) = one_sided(&t, &g, samples, seed ^ 0x9e37_79b9);
    let h = gt.max(tg);
    let rms = ((gsq + tsq) / (gn + tn) as f64).sqrt();
    println!(
        "{{\"hausdorff\":{h},\"hausdorffRelative\":{},\"rms\":{rms},\"rmsRelative\":{},\"inputToOutput\":{gt},\"outputToInput\":{tg},\"diagonal\":{diag},\"probes\":{}}}",
        h / diag,
        rms / diag,
        gn + tn
    );
}
