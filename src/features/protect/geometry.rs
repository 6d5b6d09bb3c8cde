//! The geometry protection reads: feature segments along polylines, patches of G, the local
//! arc of a point and the distances that bound a ball there (see the module docs of
//! `protect`).

use super::index::Index;
use super::{Home, Place, ProtectParams};
use crate::features::patch_labels;
use crate::features::Features;
use crate::geom::aabb::Aabb;
use crate::geom::construct::point_triangle_distance;
use crate::geom::DVec3;
use crate::input::topology::Topology;

/// A point on a polyline: segment `seg` (from `vertices[seg]` to the next) at parameter `u`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Loc {
    pub poly: usize,
    pub seg: usize,
    pub u: f64,
}

/// A walk along a polyline from a point, towards increasing (`forward`) or decreasing segment
/// indices: the segments it covered, cyclically from `start`.
#[derive(Clone, Copy, Debug)]
pub struct Covered {
    pub poly: usize,
    pub start: usize,
    pub count: usize,
    pub forward: bool,
}

/// Everything protection and its checker read of G and its feature graph.
pub struct Geometry<'a> {
    pub positions: &'a [DVec3],
    pub triangles: &'a [[u32; 3]],
    pub features: &'a Features,
    /// `(polyline, segment)` of every feature segment, polyline by polyline.
    pub segments: Vec<(u32, u32)>,
    /// Patch (component of G cut along feature edges) of each triangle.
    pub patch: Vec<u32>,
    /// Patches next to each polyline's edges, sorted.
    pub poly_patches: Vec<Vec<u32>>,
    /// The vertices of the feature graph, sorted.
    patch_vertices: Vec<u32>,
    /// Patches of the triangles at each of them, sorted.
    vertex_patches: Vec<Vec<u32>>,
    /// For each corner, the polyline ends there: `(polyline, at_start)`.
    pub corner_ends: Vec<Vec<(usize, bool)>>,
    /// For each polyline, the vertex indices where it turns by more than the kink angle
    /// (sorted): they end local arcs as corners do.
    pub kinks: Vec<Vec<usize>>,
    /// Radii below this (`10⁻⁹` of the feature graph's bounding-box diagonal) count as none.
    pub tiny: f64,
    /// The diagonal of the feature graph's bounding box.
    pub diagonal: f64,
    segment_index: Index,
    triangle_index: Index,
}

impl<'a> Geometry<'a> {
    /// Sets up the segments, patches and indices.
    pub fn new(
        positions: &'a [DVec3],
        triangles: &'a [[u32; 3]],
        features: &'a Features,
        kink_angle: f64,
    ) -> Geometry<'a> {
        let mut segments = Vec::new();
        for (p, line) in features.polylines.iter().enumerate() {
            for k in 0..line.edge_count() {
                segments.push((p as u32, k as u32));
            }
        }
        let topology = Topology::of(triangles, positions.len());
        let (patch, _) = patch_labels(triangles, &topology, features);
        let mut poly_patches = Vec::new();
        for line in &features.polylines {
            let mut patches = Vec::new();
            let v = &line.vertices;
            for k in 0..line.edge_count() {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                let key = [a.min(b), a.max(b)];
                if let Ok(e) = topology.edges.binary_search(&key) {
                    patches.extend(
                        topology
                            .uses_of(e)
                            .iter()
                            .map(|u| patch[u.triangle as usize]),
                    );
                }
            }
            patches.sort_unstable();
            patches.dedup();
            poly_patches.push(patches);
        }
        let corners = &features.corners;
        let mut patch_vertices: Vec<u32> = features.edges.iter().flat_map(|e| e.ends).collect();
        patch_vertices.sort_unstable();
        patch_vertices.dedup();
        let mut vertex_patches = vec![Vec::new(); patch_vertices.len()];
        for (t, tri) in triangles.iter().enumerate() {
            for &v in tri {
                if let Ok(i) = patch_vertices.binary_search(&v) {
                    vertex_patches[i].push(patch[t]);
                }
            }
        }
        for list in &mut vertex_patches {
            list.sort_unstable();
            list.dedup();
        }
        let mut corner_ends = vec![Vec::new(); corners.len()];
        for (p, line) in features.polylines.iter().enumerate() {
            if line.closed {
                continue;
            }
            let v = &line.vertices;
            for (vertex, at_start) in [(v[0], true), (v[v.len() - 1], false)] {
                if let Ok(c) = corners.binary_search(&vertex) {
                    corner_ends[c].push((p, at_start));
                }
            }
        }
        let mut geometry = Geometry {
            positions,
            triangles,
            features,
            segments,
            patch,
            poly_patches,
            patch_vertices,
            vertex_patches,
            corner_ends,
            kinks: Vec::new(),
            tiny: 0.0,
            diagonal: 0.0,
            segment_index: Index::default(),
            triangle_index: Index::default(),
        };
        let boxes: Vec<Aabb> = geometry
            .segments
            .iter()
            .map(|&(p, k)| {
                let [a, b] = geometry.segment(p as usize, k as usize);
                Aabb::from_points([a, b])
            })
            .collect();
        geometry.segment_index = Index::build(&boxes, &[]);
        let all = boxes.iter().fold(Aabb::EMPTY, |a, b| a.union(*b));
        geometry.diagonal = match all.is_empty() {
            true => 0.0,
            false => all.diagonal(),
        };
        geometry.tiny = 1e-9 * geometry.diagonal;
        geometry.kinks = features
            .polylines
            .iter()
            .enumerate()
            .map(|(p, line)| {
                let inner = match line.closed {
                    true => 0..line.vertices.len(),
                    false => 1..line.vertices.len() - 1,
                };
                inner
                    .filter(|&i| geometry.turns(p, i, kink_angle) || geometry.pinched(p, i))
                    .collect()
            })
            .collect();
        let boxes: Vec<Aabb> = triangles
            .iter()
            .map(|t| Aabb::from_points(t.map(|v| positions[v as usize])))
            .collect();
        geometry.triangle_index = Index::build(&boxes, &geometry.patch);
        geometry
    }

    /// Whether polyline `p` turns at its vertex `i` by more than `angle` degrees.
    fn turns(&self, p: usize, i: usize, angle: f64) -> bool {
        let n = self.features.polylines[p].vertices.len();
        let prev = self.vpos(p, (i + n - 1) % n);
        let here = self.vpos(p, i);
        let next = self.vpos(p, (i + 1) % n);
        let (a, b) = (here - prev, next - here);
        let scale = a.length() * b.length();
        scale > 0.0 && a.dot(b) < angle.to_radians().cos() * scale
    }

    /// The patches around feature vertex `v` (none for another vertex).
    fn patches_at(&self, v: u32) -> &[u32] {
        match self.patch_vertices.binary_search(&v) {
            Ok(i) => &self.vertex_patches[i],
            Err(_) => &[],
        }
    }

    /// Whether triangles of a patch not next to polyline `p` meet at its vertex `i` (a
    /// non-manifold vertex where another sheet touches the polyline).
    fn pinched(&self, p: usize, i: usize) -> bool {
        let own = &self.poly_patches[p];
        self.patches_at(self.vertex(p, i))
            .iter()
            .any(|q| own.binary_search(q).is_err())
    }

    /// Whether vertex index `i` of polyline `p` is a kink (a sharp turn or a pinch).
    pub fn is_kink(&self, p: usize, i: usize) -> bool {
        let n = self.features.polylines[p].vertices.len();
        self.kinks[p].binary_search(&(i % n)).is_ok()
    }

    /// Number of segments of polyline `p`.
    pub fn seg_count(&self, p: usize) -> usize {
        self.features.polylines[p].edge_count()
    }

    /// Vertex id `i` (cyclic on loops) of polyline `p`.
    pub fn vertex(&self, p: usize, i: usize) -> u32 {
        let v = &self.features.polylines[p].vertices;
        v[i % v.len()]
    }

    /// Position of vertex `i` of polyline `p`.
    pub fn vpos(&self, p: usize, i: usize) -> DVec3 {
        self.positions[self.vertex(p, i) as usize]
    }

    /// The ends of segment `k` of polyline `p`.
    pub fn segment(&self, p: usize, k: usize) -> [DVec3; 2] {
        [self.vpos(p, k), self.vpos(p, k + 1)]
    }

    /// The point at `loc`.
    pub fn point(&self, loc: Loc) -> DVec3 {
        let [a, b] = self.segment(loc.poly, loc.seg);
        a + (b - a) * loc.u
    }

    /// Where a sizing function is read for a ball at `home`.
    pub fn place(&self, home: &Home) -> Place {
        match *home {
            Home::Corner { vertex } => Place {
                point: self.positions[vertex as usize],
                edge: [vertex, vertex],
                t: 0.0,
            },
            Home::Polyline {
                polyline,
                segment,
                u,
            } => {
                let loc = Loc {
                    poly: polyline,
                    seg: segment,
                    u,
                };
                Place {
                    point: self.point(loc),
                    edge: [
                        self.vertex(polyline, segment),
                        self.vertex(polyline, segment + 1),
                    ],
                    t: u,
                }
            }
        }
    }

    /// The centre of a ball at `home`.
    pub fn centre(&self, home: &Home) -> DVec3 {
        self.place(home).point
    }

    /// Walks from `x` (at `loc`) along its polyline while the distance to `x` grows (up to the
    /// first local maximum, always at a vertex since the distance is convex on a segment), or
    /// until it exceeds `cap`, or the polyline ends. Returns the covered segments, the distance
    /// to the end corner if the walk reached it, and the largest vertex distance seen.
    fn walk(&self, x: DVec3, loc: Loc, forward: bool, cap: f64) -> (Covered, Option<f64>, f64) {
        let p = loc.poly;
        let line = &self.features.polylines[p];
        let n = self.seg_count(p);
        let mut count = 1;
        let mut far = 0.0f64;
        // The vertex ahead of the current segment, as an index into the polyline's vertices.
        let mut seg = loc.seg;
        loop {
            let ahead = match forward {
                true => seg + 1,
                false => seg,
            };
            let va = self.vpos(p, ahead);
            let f = (va - x).length();
            far = far.max(f);
            let covered = Covered {
                poly: p,
                start: loc.seg,
                count,
                forward,
            };
            let at_end = (!line.closed && (ahead == 0 || ahead == n)) || self.is_kink(p, ahead);
            if at_end {
                return (covered, Some(f), far);
            }
            if f > cap || count >= n {
                return (covered, None, far);
            }
            let next_seg = match forward {
                true => (seg + 1) % n,
                false => (seg + n - 1) % n,
            };
            let beyond = match forward {
                true => self.vpos(p, next_seg + 1),
                false => self.vpos(p, next_seg),
            };
            if (va - x).dot(beyond - va) < 0.0 {
                return (covered, None, far);
            }
            seg = next_seg;
            count += 1;
        }
    }

    /// The walks of a ball centred at `home` (one per direction on a polyline, one per
    /// polyline end at a corner).
    pub fn walks_of(&self, home: &Home) -> Vec<(Loc, bool)> {
        match *home {
            Home::Polyline {
                polyline,
                segment,
                u,
            } => {
                let loc = Loc {
                    poly: polyline,
                    seg: segment,
                    u,
                };
                // At a vertex, each walk starts on the segment on its own side.
                let n = self.seg_count(polyline);
                let closed = self.features.polylines[polyline].closed;
                let forward = match u >= 1.0 && (closed || segment + 1 < n) {
                    true => Loc {
                        seg: (segment + 1) % n,
                        u: 0.0,
                        ..loc
                    },
                    false => loc,
                };
                let backward = match u <= 0.0 && (closed || segment > 0) {
                    true => Loc {
                        seg: (segment + n - 1) % n,
                        u: 1.0,
                        ..loc
                    },
                    false => loc,
                };
                vec![(forward, true), (backward, false)]
            }
            Home::Corner { vertex } => {
                let c = self.features.corners.binary_search(&vertex).unwrap_or(0);
                self.corner_ends
                    .get(c)
                    .map(|ends| {
                        ends.iter()
                            .map(|&(p, at_start)| {
                                let n = self.seg_count(p);
                                match at_start {
                                    true => (
                                        Loc {
                                            poly: p,
                                            seg: 0,
                                            u: 0.0,
                                        },
                                        true,
                                    ),
                                    false => (
                                        Loc {
                                            poly: p,
                                            seg: n - 1,
                                            u: 1.0,
                                        },
                                        false,
                                    ),
                                }
                            })
                            .collect()
                    })
                    .unwrap_or_default()
            }
        }
    }

    /// The patches a ball at `home` may meet: those around its corner; those next to its
    /// polyline, and around the vertex it is centred on, if it is.
    pub fn incident_patches(&self, home: &Home) -> Vec<u32> {
        let around = |v: u32| self.patches_at(v).to_vec();
        match *home {
            Home::Corner { vertex } => around(vertex),
            Home::Polyline {
                polyline,
                segment,
                u,
            } => {
                let mut list = self.poly_patches[polyline].clone();
                if u <= 0.0 {
                    list.extend(around(self.vertex(polyline, segment)));
                }
                if u >= 1.0 {
                    list.extend(around(self.vertex(polyline, segment + 1)));
                }
                list.sort_unstable();
                list.dedup();
                list
            }
        }
    }

    /// `D(x)`, capped at `cap`: the distance from the centre of a ball at `home` to the parts of
    /// the feature graph outside its local arcs (the end corners of those arcs included), to a
    /// whole loop it would swallow, and to the triangles of patches it is not incident to.
    pub fn clearance(&self, home: &Home, cap: f64) -> f64 {
        let x = self.centre(home);
        let mut bound = cap;
        let mut covered = Vec::new();
        for (loc, forward) in self.walks_of(home) {
            let (c, end, _) = self.walk(x, loc, forward, cap);
            if let Some(e) = end {
                bound = bound.min(e);
            }
            covered.push(c);
        }
        // A loop (closed, or from a corner back to it) covered whole by the walks.
        for (i, c) in covered.iter().enumerate() {
            let n = self.seg_count(c.poly);
            let total: usize = covered
                .iter()
                .filter(|d| d.poly == c.poly)
                .map(|d| d.count)
                .sum();
            let line = &self.features.polylines[c.poly];
            let is_loop = line.closed || line.vertices[0] == line.vertices[line.vertices.len() - 1];
            if is_loop && covered[..i].iter().all(|d| d.poly != c.poly) && total >= n {
                let far = (0..line.vertices.len())
                    .map(|k| (self.vpos(c.poly, k) - x).length())
                    .fold(0.0, f64::max);
                bound = bound.min(far);
            }
        }
        let excluded = |p: usize, k: usize| {
            covered.iter().any(|c| {
                if c.poly != p {
                    return false;
                }
                let n = self.seg_count(p);
                let offset = match c.forward {
                    true => (k + n - c.start % n) % n,
                    false => (c.start % n + n - k) % n,
                };
                offset < c.count
            })
        };
        bound = self.segment_index.nearest(x, bound, &[], &mut |i| {
            let (p, k) = self.segments[i];
            if excluded(p as usize, k as usize) {
                return None;
            }
            let [a, b] = self.segment(p as usize, k as usize);
            Some(point_segment_distance(x, a, b))
        });
        let incident = self.incident_patches(home);
        self.triangle_index.nearest(x, bound, &incident, &mut |t| {
            if incident.binary_search(&self.patch[t]).is_ok() {
                return None;
            }
            let [a, b, c] = self.triangles[t].map(|v| self.positions[v as usize]);
            Some(point_triangle_distance(x, a, b, c))
        })
    }

    /// The largest radius allowed at `home`: `min(maxRadius, sizing, φ·D)`, a hair below.
    pub fn radius_bound(
        &self,
        home: &Home,
        params: &ProtectParams,
        sizing: Option<&dyn Fn(Place) -> f64>,
    ) -> f64 {
        let mut r = params.max_radius;
        if let Some(size) = sizing {
            r = r.min(size(self.place(home)));
        }
        // No ball is wider than the feature graph's bounding box.
        let cap = match r.is_finite() {
            true => r / params.separation,
            false => self.diagonal,
        };
        let d = self.clearance(home, cap);
        r.min(params.separation * d) * (1.0 - 1e-9)
    }
}

/// Distance from `p` to the segment `ab`.
pub fn point_segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let d = b - a;
    let len2 = d.length_squared();
    let t = match len2 > 0.0 {
        true => ((p - a).dot(d) / len2).clamp(0.0, 1.0),
        false => 0.0,
    };
    (a + d * t - p).length()
}

/// The parameters `u` in `[0, 1]` with `|a + u(b − a) − c| < r`, as an open interval, if any.
pub fn ball_segment_interval(c: DVec3, r: f64, a: DVec3, b: DVec3) -> Option<(f64, f64)> {
    let d = b - a;
    let f = a - c;
    let qa = d.length_squared();
    let qb = 2.0 * f.dot(d);
    let qc = f.length_squared() - r * r;
    if qa == 0.0 {
        return (qc < 0.0).then_some((0.0, 1.0));
    }
    let disc = qb * qb - 4.0 * qa * qc;
    if disc <= 0.0 {
        return None;
    }
    let s = disc.sqrt();
    let (u0, u1) = ((-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa));
    let (lo, hi) = (u0.max(0.0), u1.min(1.0));
    (lo < hi).then_some((lo, hi))
}
