//! Inputs whose vertices cluster: marching tetrahedra of a smooth implicit surface puts several
//! vertices within a tiny distance of a grid point whenever the surface passes close to one,
//! joined by edges thousands of times shorter than the grid's and carrying the grid's
//! interpolation error. G's local resolution (`refine::sizing::resolution`, the floor of the
//! sizing field and of the pole criterion) must not follow those edges down: with the plain mean
//! edge length as the floor, the two blobs below ended unconverged at the default λ (samples
//! left bad at the size floor, after 2.4× the samples the run now converges with).

mod common;

use common::{oracle, remesh_checked};
use delaunay_remesh::refine::sizing::{resolution, vertex_edge_length};
use delaunay_remesh::refine::Params;
use delaunay_remesh::surface::Surface;
use std::collections::HashMap;
use std::fmt::Write;

/// Two metaballs, `f < 0` inside.
fn two_blobs(p: [f64; 3]) -> f64 {
    let ball = |c: [f64; 3], r: f64| {
        let d2: f64 = (0..3).map(|i| (p[i] - c[i]).powi(2)).sum();
        r * r / (d2 + 1e-12)
    };
    1.0 - ball([-0.5, 0.0, 0.0], 0.45) - ball([0.45, 0.1, 0.05], 0.35)
}

/// Marching tetrahedra of `f` on an `n³` grid over `[lo, hi]³` (each cube split into the six
/// Kuhn tetrahedra around its main diagonal, which match across cubes), as OBJ text: welded by
/// grid edge, triangles facing from `f < 0` to `f > 0`.
fn marching_tetrahedra(f: impl Fn([f64; 3]) -> f64, lo: f64, hi: f64, n: usize) -> String {
    let at = |i: usize| lo + (hi - lo) * i as f64 / n as f64;
    let point = |g: [usize; 3]| [at(g[0]), at(g[1]), at(g[2])];
    // The 1e-9 keeps grid points off the surface, so every crossing is strictly inside an edge.
    let value = |g: [usize; 3]| f(point(g)) + 1e-9;
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut on_edge: HashMap<([usize; 3], [usize; 3]), u32> = HashMap::new();
    let mut crossing = |a: [usize; 3], b: [usize; 3]| -> u32 {
        let key = if a < b { (a, b) } else { (b, a) };
        *on_edge.entry(key).or_insert_with(|| {
            let (fa, fb) = (value(a), value(b));
            let t = fa / (fa - fb);
            let (pa, pb) = (point(a), point(b));
            positions.push([0, 1, 2].map(|i| pa[i] + t * (pb[i] - pa[i])));
            (positions.len() - 1) as u32
        })
    };
    let mut triangles: Vec<([u32; 3], [usize; 3], [usize; 3])> = Vec::new();
    let axes = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                for order in axes {
                    let mut g = [i, j, k];
                    let mut tet = vec![g];
                    for axis in order {
                        g[axis] += 1;
                        tet.push(g);
                    }
                    let (inside, outside): (Vec<_>, Vec<_>) =
                        tet.iter().partition(|&&q| value(q) < 0.0);
                    match inside.len() {
                        1 | 3 => {
                            let (apex, rest) = if inside.len() == 1 {
                                (inside[0], &outside)
                            } else {
                                (outside[0], &inside)
                            };
                            let v = [0, 1, 2].map(|m| crossing(apex, rest[m]));
                            let (pin, pout) = if inside.len() == 1 {
                                (apex, rest[0])
                            } else {
                                (rest[0], apex)
                            };
                            triangles.push((v, pin, pout));
                        }
                        2 => {
                            let (i0, i1, o0, o1) = (inside[0], inside[1], outside[0], outside[1]);
                            let q = [
                                crossing(i0, o0),
                                crossing(i0, o1),
                                crossing(i1, o1),
                                crossing(i1, o0),
                            ];
                            triangles.push(([q[0], q[1], q[2]], i0, o0));
                            triangles.push(([q[0], q[2], q[3]], i0, o0));
                        }
                        _ => {}
                    }
                }
            }
        }
    }
    let mut obj = String::new();
    for p in &positions {
        writeln!(obj, "v {:?} {:?} {:?}", p[0], p[1], p[2]).unwrap();
    }
    for (v, pin, pout) in triangles {
        let [a, b, c] = v.map(|x| positions[x as usize]);
        let sub = |x: [f64; 3], y: [f64; 3]| [0, 1, 2].map(|m| x[m] - y[m]);
        let (u, w) = (sub(b, a), sub(c, a));
        let normal = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        let out: f64 = (0..3)
            .map(|m| normal[m] * (pout[m] as f64 - pin[m] as f64))
            .sum();
        let [a, b, c] = if out > 0.0 { v } else { [v[0], v[2], v[1]] };
        writeln!(obj, "f {} {} {}", a + 1, b + 1, c + 1).unwrap();
    }
    obj
}

/// `max_u (e(u) − ½ d_G(u, v))` by a Bellman–Ford relaxation to a fixpoint from every vertex
/// at once (no heap, no order): the brute force the Dijkstra pass must agree with.
fn brute_resolution(s: &Surface) -> Vec<f64> {
    let mut rho = vertex_edge_length(s);
    loop {
        let mut changed = false;
        for &[a, b] in &s.edges {
            let half = 0.5 * (s.positions[a as usize] - s.positions[b as usize]).length();
            for (x, y) in [(a, b), (b, a)] {
                let lifted = rho[x as usize] - half;
                if lifted > rho[y as usize] {
                    rho[y as usize] = lifted;
                    changed = true;
                }
            }
        }
        if !changed {
            return rho;
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_resolution_is_the_half_lipschitz_envelope_of_the_edge_lengths() {
    let g = oracle(&marching_tetrahedra(two_blobs, -1.3, 1.3, 14));
    let s = g.surface();
    let e = vertex_edge_length(s);
    let rho = resolution(s);
    let brute = brute_resolution(s);
    for v in 0..rho.len() {
        assert!(rho[v] >= e[v], "below the edge length at {v}");
        assert!(
            (rho[v] - brute[v]).abs() <= 1e-12 * brute[v],
            "vertex {v}: {} vs brute force {}",
            rho[v],
            brute[v]
        );
    }
    for &[a, b] in &s.edges {
        let d = (s.positions[a as usize] - s.positions[b as usize]).length();
        assert!((rho[a as usize] - rho[b as usize]).abs() <= 0.5 * d * (1.0 + 1e-12));
    }
    // The grid leaves clusters: some vertices are lifted far above their own edges.
    let lifted = (0..rho.len()).filter(|&v| rho[v] > 4.0 * e[v]).count();
    assert!(lifted > 0, "no clustered vertex in the fixture");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn a_marching_tetrahedra_blob_converges_at_the_default_lambda() {
    let g = oracle(&marching_tetrahedra(two_blobs, -1.3, 1.3, 24));
    let s = g.surface();
    let diag = s.bbox.diagonal();
    let e = vertex_edge_length(s);
    let tiny = e.iter().filter(|&&x| x < 1e-3 * diag).count();
    assert!(tiny > 0, "the fixture has no clustered vertices");
    let out = remesh_checked(&g, &Params::default());
    let r = &out.report;
    assert!(r.converged, "not converged: {:?}", r.skipped);
    assert!(r.topology.preserved);
    assert_eq!(r.skipped.left_bad, 0);
}

/// `obj` with every vertex moved onto `f = 0` by Newton steps along the gradient (central
/// differences): the same connectivity, clusters included, without the grid's interpolation
/// error.
fn projected(obj: &str, f: impl Fn([f64; 3]) -> f64) -> String {
    let mut out = String::new();
    for line in obj.lines() {
        let Some(rest) = line.strip_prefix("v ") else {
            writeln!(out, "{line}").unwrap();
            continue;
        };
        let c: Vec<f64> = rest
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let mut p = [c[0], c[1], c[2]];
        for _ in 0..30 {
            let h = 1e-6;
            let g = [0, 1, 2].map(|i| {
                let (mut a, mut b) = (p, p);
                a[i] += h;
                b[i] -= h;
                (f(a) - f(b)) / (2.0 * h)
            });
            let g2: f64 = g.iter().map(|x| x * x).sum();
            let step = f(p) / g2;
            p = [0, 1, 2].map(|i| p[i] - step * g[i]);
        }
        writeln!(out, "v {:?} {:?} {:?}", p[0], p[1], p[2]).unwrap();
    }
    out
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn the_sizing_field_does_not_follow_the_grid_noise() {
    use delaunay_remesh::refine::sizing::SizingField;
    for n in [24, 40] {
        let obj = marching_tetrahedra(two_blobs, -1.3, 1.3, n);
        let (noisy, clean) = (oracle(&obj), oracle(&projected(&obj, two_blobs)));
        let field = |g: &delaunay_remesh::surface::SurfaceOracle| {
            let f = SizingField::from_surface(g.surface());
            let mut sorted = f.vertex.clone();
            sorted.sort_by(f64::total_cmp);
            (
                f.inverse_square_integral(g.surface()),
                sorted[sorted.len() / 2],
            )
        };
        let ((i_noisy, m_noisy), (i_clean, m_clean)) = (field(&noisy), field(&clean));
        eprintln!("n {n}: integral {i_noisy} vs {i_clean}, median {m_noisy} vs {m_clean}");
        // The count at a given λ is proportional to the integral. Without the separation of
        // the field's sample (`refine::sizing`, step 1) the noisy field asked for 14× (n 24)
        // and 25× (n 40) the clean one's vertices, its median 0.26× and 0.20× the clean one's;
        // with it 6× and 7×, median 0.46× and 0.43×.
        assert!(i_noisy < 10.0 * i_clean, "n {n}: {i_noisy} vs {i_clean}");
        assert!(
            m_noisy > 0.35 * m_clean,
            "n {n}: median {m_noisy} vs {m_clean}"
        );
    }
}
