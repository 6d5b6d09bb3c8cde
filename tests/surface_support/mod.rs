//! Shared helpers of the `surface_*` tests: procedural closed surfaces, a deterministic PRNG,
//! random points on G and an independent inside/outside test (generalized winding number).
#![allow(dead_code)]

use delaunay_remesh::geom::{Aabb, DVec3};
use delaunay_remesh::surface::{Feature, HitKind, Surface, SurfaceOracle};
use glam::DMat3;

/// splitmix64: a small deterministic PRNG (fixed seeds in the test names).
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    pub fn in_box(&mut self, lo: DVec3, hi: DVec3) -> DVec3 {
        DVec3::new(
            self.range(lo.x, hi.x),
            self.range(lo.y, hi.y),
            self.range(lo.z, hi.z),
        )
    }
    /// A direction uniform on the sphere.
    pub fn direction(&mut self) -> DVec3 {
        loop {
            let v = self.in_box(DVec3::splat(-1.0), DVec3::ONE);
            let l = v.length();
            if l > 1e-3 && l <= 1.0 {
                return v / l;
            }
        }
    }
}

/// A surface from raw triangles (one polygon per triangle), checked.
pub fn surface(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Surface {
    let n = triangles.len();
    let s = Surface::from_oriented_triangles(positions, triangles, (0..n as u32).collect(), n);
    s.check().expect("test surface is valid");
    s
}

/// A UV sphere with `rings` latitude bands and `segments` longitudes, outward oriented.
pub fn uv_sphere(
    center: DVec3,
    radius: f64,
    rings: u32,
    segments: u32,
) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut pos = vec![center + DVec3::new(0.0, 0.0, radius)];
    for i in 1..rings {
        let th = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let ph = std::f64::consts::TAU * j as f64 / segments as f64;
            pos.push(
                center + radius * DVec3::new(th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()),
            );
        }
    }
    pos.push(center - DVec3::new(0.0, 0.0, radius));
    let south = pos.len() as u32 - 1;
    let ring = |i: u32, j: u32| 1 + (i - 1) * segments + j % segments;
    let mut tris = Vec::new();
    for j in 0..segments {
        tris.push([0, ring(1, j), ring(1, j + 1)]);
        tris.push([south, ring(rings - 1, j + 1), ring(rings - 1, j)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let (a, b, c, d) = (
                ring(i, j),
                ring(i, j + 1),
                ring(i + 1, j),
                ring(i + 1, j + 1),
            );
            tris.push([a, c, d]);
            tris.push([a, d, b]);
        }
    }
    (pos, tris)
}

/// A torus around the z axis (major radius `big`, minor `small`), outward oriented.
pub fn torus(center: DVec3, big: f64, small: f64, nu: u32, nv: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut pos = Vec::new();
    for i in 0..nu {
        let u = std::f64::consts::TAU * i as f64 / nu as f64;
        for j in 0..nv {
            let v = std::f64::consts::TAU * j as f64 / nv as f64;
            let r = big + small * v.cos();
            pos.push(center + DVec3::new(r * u.cos(), r * u.sin(), small * v.sin()));
        }
    }
    let id = |i: u32, j: u32| (i % nu) * nv + j % nv;
    let mut tris = Vec::new();
    for i in 0..nu {
        for j in 0..nv {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1));
            tris.push([a, b, d]);
            tris.push([a, d, c]);
        }
    }
    (pos, tris)
}

/// The axis-aligned box `[0, n]^3` with unit grid quads split into two triangles: many
/// coplanar triangles, exact coordinates, flat edges and convex ridges.
pub fn grid_cube(n: u32) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut pos: Vec<DVec3> = Vec::new();
    let mut index = std::collections::HashMap::new();
    let mut id = |p: [i64; 3], pos: &mut Vec<DVec3>| {
        *index.entry(p).or_insert_with(|| {
            pos.push(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64));
            pos.len() as u32 - 1
        })
    };
    let n = n as i64;
    let mut tris = Vec::new();
    // For each axis and each side, a grid of quads with outward orientation.
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for side in [0, n] {
            for i in 0..n {
                for j in 0..n {
                    let corner = |di: i64, dj: i64| {
                        let mut p = [0i64; 3];
                        p[axis] = side;
                        p[u] = i + di;
                        p[v] = j + dj;
                        p
                    };
                    let q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
                    let q = q.map(|p| id(p, &mut pos));
                    // (u, v, axis) is right-handed: u x v = +axis, outward at side n.
                    if side == n {
                        tris.push([q[0], q[1], q[2]]);
                        tris.push([q[0], q[2], q[3]]);
                    } else {
                        tris.push([q[0], q[2], q[1]]);
                        tris.push([q[0], q[3], q[2]]);
                    }
                }
            }
        }
    }
    (pos, tris)
}

/// Concatenates meshes into one vertex/triangle list.
pub fn concat(parts: Vec<(Vec<DVec3>, Vec<[u32; 3]>)>) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let (mut pos, mut tris) = (Vec::new(), Vec::new());
    for (p, t) in parts {
        let base = pos.len() as u32;
        pos.extend(p);
        tris.extend(
            t.into_iter()
                .map(|[a, b, c]| [a + base, b + base, c + base]),
        );
    }
    (pos, tris)
}

/// The named test surfaces.
pub fn test_surfaces() -> Vec<(&'static str, SurfaceOracle)> {
    let mk = |(p, t)| SurfaceOracle::new(surface(p, t));
    vec![
        (
            "sphere",
            mk(uv_sphere(DVec3::new(0.1, -0.2, 0.3), 1.0, 16, 24)),
        ),
        ("torus", mk(torus(DVec3::ZERO, 1.0, 0.3, 40, 16))),
        ("thin_torus", mk(torus(DVec3::ZERO, 1.0, 0.04, 48, 8))),
        (
            "two_spheres",
            mk(concat(vec![
                uv_sphere(DVec3::ZERO, 1.0, 12, 16),
                uv_sphere(DVec3::new(2.5, 0.0, 0.0), 0.5, 8, 12),
            ])),
        ),
        ("grid_cube", mk(grid_cube(4))),
    ]
}

/// A random point on G (random triangle, random barycentrics), with its triangle.
pub fn point_on(oracle: &SurfaceOracle, rng: &mut Rng) -> (DVec3, u32) {
    let s = oracle.surface();
    let t = rng.below(s.triangles.len());
    let [a, b, c] = s.corners(t);
    let (mut u, mut v) = (rng.unit(), rng.unit());
    if u + v > 1.0 {
        (u, v) = (1.0 - u, 1.0 - v);
    }
    (a + u * (b - a) + v * (c - a), t as u32)
}

/// Generalized winding number of G around `x` (sum of signed solid angles / 4π): about 1
/// inside, 0 outside. Independent of the BVH and of the exact predicates.
pub fn winding_number(s: &Surface, x: DVec3) -> f64 {
    let mut total = 0.0;
    for t in 0..s.triangles.len() {
        let [a, b, c] = s.corners(t).map(|p| p - x);
        let (la, lb, lc) = (a.length(), b.length(), c.length());
        let num = a.dot(b.cross(c));
        let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        total += 2.0 * num.atan2(den);
    }
    total / (4.0 * std::f64::consts::PI)
}

/// Planes `n · x <= c` of a convex cell: the bisectors of `site` against `others` and the six
/// faces of `bounds`.
fn cell_planes(site: DVec3, others: &[DVec3], bounds: Aabb) -> Vec<(DVec3, f64)> {
    let mut planes: Vec<(DVec3, f64)> = others
        .iter()
        .map(|&n| (n - site, (n - site).dot((n + site) * 0.5)))
        .collect();
    for k in 0..3 {
        let mut e = DVec3::ZERO;
        e[k] = 1.0;
        planes.push((e, bounds.max[k]));
        planes.push((-e, -bounds.min[k]));
    }
    planes
}

/// The bounding box of the convex cell `{ |x - site| <= |x - n| } ∩ bounds`, by brute force
/// over all triples of planes (slightly enlarged), or `None` when the cell is empty.
pub fn brute_cell_box(site: DVec3, others: &[DVec3], bounds: Aabb) -> Option<Aabb> {
    let planes = cell_planes(site, others, bounds);
    let scale = bounds.diagonal();
    let mut b = Aabb::EMPTY;
    for i in 0..planes.len() {
        for j in i + 1..planes.len() {
            for k in j + 1..planes.len() {
                let m = DMat3::from_cols(planes[i].0, planes[j].0, planes[k].0).transpose();
                if m.determinant().abs()
                    < 1e-12
                        * m.to_cols_array()
                            .iter()
                            .map(|x| x.abs())
                            .fold(0.0, f64::max)
                            .powi(3)
                {
                    continue;
                }
                let x = m.inverse() * DVec3::new(planes[i].1, planes[j].1, planes[k].1);
                if planes
                    .iter()
                    .all(|(n, c)| n.dot(x) <= c + 1e-9 * scale * n.length())
                {
                    b = b.include(x);
                }
            }
        }
    }
    (!b.is_empty()).then(|| b.expand(1e-6 * scale))
}

/// Checks the kind of the hit at a vertex of G on lines through it: the segment from a random
/// point `x` to a vertex `v` ends with a hit at `v`, and the number of crossings up to and
/// including it has the parity of (side of `x`) != (side just beyond `v`), both sides from the
/// generalized winding number (independent of the exact predicates).
pub fn check_lines_through_vertices(name: &str, o: &SurfaceOracle, rng: &mut Rng, count: usize) {
    let s = o.surface();
    let diag = s.bbox.diagonal();
    let (mut checked, mut touches) = (0, 0);
    for i in 0..count {
        let v = rng.below(s.positions.len());
        let end = s.positions[v];
        let x = end + rng.direction() * rng.range(0.02, 0.2) * diag;
        let mut h = Vec::new();
        o.segment_hits(x, end, &mut h);
        let last = h.last().expect("the vertex itself");
        assert_eq!(
            (last.t, last.feature, last.point),
            (1.0, Feature::Vertex(v as u32), end),
            "{name} {i}"
        );
        let beyond = end + (end - x) * 1e-5;
        let (wx, wy) = (winding_number(s, x), winding_number(s, beyond));
        if (wx - wx.round()).abs() > 0.1 || (wy - wy.round()).abs() > 0.1 {
            continue;
        }
        let crossings = h.iter().filter(|h| h.kind == HitKind::Crossing).count();
        assert_eq!(
            crossings % 2 == 1,
            wx.round() != wy.round(),
            "{name} {i}: {x} -> vertex {v}: {h:?}"
        );
        touches += (last.kind == HitKind::Touch) as usize;
        checked += 1;
    }
    assert!(checked > count / 2, "{name}: only {checked} lines checked");
    assert!(
        touches > 0 && touches < checked,
        "{name}: {touches} touches of {checked}"
    );
}
