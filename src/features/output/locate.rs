//! Where each output vertex lies on G: the polylines it is on with its arc-length parameters,
//! the patches of G it touches, and which output vertex is at each corner (see the module docs
//! of `features::output`; "on" is "within `ε`").

use super::{Ground, OutputFailure, OutputFailureKind, OUTPUT_TOLERANCE};
use crate::features::patch_labels;
use crate::features::protect::index::Index;
use crate::geom::construct::point_triangle_distance;
use crate::geom::{Aabb, DVec3};
use crate::input::topology::Topology;

/// A place on a polyline: its index and the arc length from its first vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Loc {
    pub poly: u32,
    pub s: f64,
}

/// Distance from `p` to the segment `ab` and the parameter `t ∈ [0, 1]` of the nearest point.
pub fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> (f64, f64) {
    let d = b - a;
    let len2 = d.length_squared();
    let t = match len2 > 0.0 {
        true => ((p - a).dot(d) / len2).clamp(0.0, 1.0),
        false => 0.0,
    };
    ((p - (a + t * d)).length(), t)
}

/// Distance from `p` to the triangle `abc`, also at G's slivers, where
/// `point_triangle_distance` (Ericson's closest point) rounds by more than the tolerance:
///
/// - on an edge: a ball centre exactly on a rim edge of `gen_creased.py block --seed 7` read
///   1.03e-9 of the diagonal off the bottom triangle of aspect 5 000 it is on, and a converged
///   output "straddled" the rim;
/// - inside: a sample inside the 2e-5 thick side face of `tests/data/bad/cube_and_thin_plate.obj`
///   (aspect 5e4 in the working frame) read 1.0025e-9 off when the corner the closest point is
///   built from is the far one, and `refine::verify` called it off G.
///
/// So the least of that, the distances to the three edges (which lie in the triangle) and,
/// when `p` projects inside the triangle (the three edge tests on the side of the normal), the
/// distance to the triangle's plane: `|(p − a)·n| / |n|` rounds by about `ε |p − a|`, whatever
/// the triangle's shape, where the closest point `a + v ab + w ac` rounds by `ε |ab|` in the
/// direction the sliver is thin in.
pub fn triangle_distance(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let d = point_triangle_distance(p, a, b, c);
    if d == 0.0 {
        return d;
    }
    let mut d = d
        .min(segment_distance(p, a, b).0)
        .min(segment_distance(p, b, c).0)
        .min(segment_distance(p, c, a).0);
    let n = (b - a).cross(c - a);
    let len = n.length();
    let inside = |u: DVec3, v: DVec3| n.dot((v - u).cross(p - u)) >= 0.0;
    if len > 0.0 && inside(a, b) && inside(b, c) && inside(c, a) {
        d = d.min((p - a).dot(n).abs() / len);
    }
    d
}

/// The places of every output vertex (see the module docs).
pub struct Located {
    /// `ε`: `OUTPUT_TOLERANCE` times G's diagonal.
    pub tol: f64,
    /// The diagonal of G's bounding box.
    pub diagonal: f64,
    /// Per polyline, the arc length at each of its vertices (one more entry for a closed one:
    /// its length back at the first vertex).
    pub arc: Vec<Vec<f64>>,
    /// Per polyline, true when every edge of it is a boundary edge of G.
    pub boundary: Vec<bool>,
    loc_start: Vec<u32>,
    locs: Vec<Loc>,
    patch_start: Vec<u32>,
    patch_sets: Vec<u32>,
    /// Patch of each triangle of G.
    pub patch: Vec<u32>,
    /// Number of patches of G.
    pub patch_count: usize,
    /// The output vertex nearest each corner of G and its distance.
    pub corner_vertex: Vec<(u32, f64)>,
    triangle_index: Index,
    positions: Vec<DVec3>,
    ground_positions: Vec<DVec3>,
    corners: Vec<u32>,
}

impl Located {
    /// Locates every vertex of `positions` used by `triangles` on G (a vertex of no triangle
    /// is no part of the output: it is on nothing and at no corner).
    pub fn new(ground: &Ground, positions: &[DVec3], triangles: &[[u32; 3]]) -> Located {
        let mut used = vec![false; positions.len()];
        for t in triangles {
            for &v in t {
                used[v as usize] = true;
            }
        }
        let f = ground.features;
        let gp = ground.positions;
        let diagonal = Aabb::from_points(gp.iter().copied()).diagonal();
        let tol = match diagonal > 0.0 {
            true => OUTPUT_TOLERANCE * diagonal,
            false => f64::MIN_POSITIVE,
        };
        // Arc lengths and the feature segments.
        let mut arc = Vec::with_capacity(f.polylines.len());
        let mut boundary = Vec::with_capacity(f.polylines.len());
        let mut segments: Vec<(u32, u32)> = Vec::new();
        let mut boxes = Vec::new();
        for (p, line) in f.polylines.iter().enumerate() {
            let v = &line.vertices;
            let mut lengths = vec![0.0];
            let mut all_boundary = true;
            for k in 0..line.edge_count() {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                let (pa, pb) = (gp[a as usize], gp[b as usize]);
                lengths.push(lengths[k] + (pb - pa).length());
                segments.push((p as u32, k as u32));
                boxes.push(Aabb::from_points([pa, pb]));
                let key = [a.min(b), a.max(b)];
                let kinds = f
                    .edges
                    .binary_search_by(|e| e.ends.cmp(&key))
                    .map_or(0, |i| f.edges[i].kinds);
                all_boundary &= kinds & crate::features::kind::BOUNDARY != 0;
            }
            arc.push(lengths);
            boundary.push(all_boundary);
        }
        let segment_index = Index::build(&boxes, &[]);
        let topology = Topology::of(ground.triangles, gp.len());
        let (patch, patch_count) = patch_labels(ground.triangles, &topology, f);
        let tri_boxes: Vec<Aabb> = ground
            .triangles
            .iter()
            .map(|t| Aabb::from_points(t.map(|v| gp[v as usize])))
            .collect();
        let triangle_index = Index::build(&tri_boxes, &[]);
        // A range query: `nearest` visits every item whose box is within the limit as long as
        // the closure admits none (returns `None`).
        let reach = 2.0 * tol;
        let (mut loc_start, mut locs) = (vec![0u32], Vec::new());
        let (mut patch_start, mut patch_sets) = (vec![0u32], Vec::new());
        for (&q, &used) in positions.iter().zip(&used) {
            if !used {
                loc_start.push(locs.len() as u32);
                patch_start.push(patch_sets.len() as u32);
                continue;
            }
            let first = locs.len();
            segment_index.nearest(q, reach, &[], &mut |i| {
                let (p, k) = segments[i];
                let line = &f.polylines[p as usize];
                let v = &line.vertices;
                let (a, b) = (v[k as usize], v[(k as usize + 1) % v.len()]);
                let (d, t) = segment_distance(q, gp[a as usize], gp[b as usize]);
                if d <= tol {
                    let lengths = &arc[p as usize];
                    let (s0, s1) = (lengths[k as usize], lengths[k as usize + 1]);
                    locs.push(Loc {
                        poly: p,
                        s: s0 + t * (s1 - s0),
                    });
                }
                None
            });
            // One place per stretch of a polyline (a vertex of it is on two segments).
            let mine = &mut locs[first..];
            mine.sort_by(|x, y| x.poly.cmp(&y.poly).then(x.s.total_cmp(&y.s)));
            let mut kept = first;
            for i in first..locs.len() {
                let x = locs[i];
                if kept > first && locs[kept - 1].poly == x.poly && x.s - locs[kept - 1].s <= tol {
                    continue;
                }
                locs[kept] = x;
                kept += 1;
            }
            locs.truncate(kept);
            loc_start.push(locs.len() as u32);
            let first = patch_sets.len();
            triangle_index.nearest(q, reach, &[], &mut |t| {
                let [a, b, c] = ground.triangles[t].map(|v| gp[v as usize]);
                if triangle_distance(q, a, b, c) <= tol {
                    patch_sets.push(patch[t]);
                }
                None
            });
            patch_sets[first..].sort_unstable();
            let mut kept = first;
            for i in first..patch_sets.len() {
                if kept == first || patch_sets[kept - 1] != patch_sets[i] {
                    patch_sets[kept] = patch_sets[i];
                    kept += 1;
                }
            }
            patch_sets.truncate(kept);
            patch_start.push(patch_sets.len() as u32);
        }
        // Unused vertices get empty boxes, which no search reaches.
        let vertex_boxes: Vec<Aabb> = positions
            .iter()
            .zip(&used)
            .map(|(&p, &u)| match u {
                true => Aabb::from_points([p]),
                false => Aabb::EMPTY,
            })
            .collect();
        let vertex_index = Index::build(&vertex_boxes, &[]);
        let corner_vertex = f
            .corners
            .iter()
            .map(|&c| {
                let pc = gp[c as usize];
                let mut best = (u32::MAX, f64::INFINITY);
                vertex_index.nearest(pc, f64::INFINITY, &[], &mut |i| {
                    if !used[i] {
                        return None;
                    }
                    let d = (positions[i] - pc).length();
                    if d < best.1 || (d == best.1 && (i as u32) < best.0) {
                        best = (i as u32, d);
                    }
                    Some(d)
                });
                best
            })
            .collect();
        Located {
            tol,
            diagonal,
            arc,
            boundary,
            loc_start,
            locs,
            patch_start,
            patch_sets,
            patch,
            patch_count,
            corner_vertex,
            triangle_index,
            positions: positions.to_vec(),
            ground_positions: gp.to_vec(),
            corners: f.corners.clone(),
        }
    }

    /// The places of output vertex `v` on polylines, by polyline then parameter.
    pub fn locs(&self, v: u32) -> &[Loc] {
        let v = v as usize;
        &self.locs[self.loc_start[v] as usize..self.loc_start[v + 1] as usize]
    }

    /// Whether output vertex `v` is on the feature graph.
    pub fn on_feature(&self, v: u32) -> bool {
        !self.locs(v).is_empty()
    }

    /// The patches of G within `ε` of output vertex `v`, sorted.
    pub fn patches(&self, v: u32) -> &[u32] {
        let v = v as usize;
        &self.patch_sets[self.patch_start[v] as usize..self.patch_start[v + 1] as usize]
    }

    /// Output vertices on the feature graph.
    pub fn feature_vertex_count(&self) -> usize {
        (0..self.positions.len() as u32)
            .filter(|&v| self.on_feature(v))
            .count()
    }

    /// The output vertex at corner `c` (index into `features.corners`).
    pub fn at_corner(&self, c: usize) -> u32 {
        self.corner_vertex[c].0
    }

    /// `CornerMissing` for the first corner with no output vertex within `ε`.
    pub fn check_corners(&self) -> Result<(), OutputFailure> {
        let Some(c) = self.corner_vertex.iter().position(|&(_, d)| d > self.tol) else {
            return Ok(());
        };
        let (v, d) = self.corner_vertex[c];
        let at = self.ground_positions[self.corners[c] as usize];
        let nearest = match v {
            u32::MAX => "the output has no vertex".to_string(),
            _ => format!(
                "the nearest output vertex, {v}, is {:.3e} of the diagonal away",
                d / self.diagonal
            ),
        };
        let mut f = OutputFailure::new(
            OutputFailureKind::CornerMissing,
            format!(
                "corner {c} of G (vertex {}) at {at} is no output vertex: {nearest}",
                self.corners[c]
            ),
        );
        f.corner = Some(c as u32);
        f.position = Some(at);
        f.vertex = (v != u32::MAX).then_some(v);
        Err(f)
    }

    /// Among the patches `candidates` (sorted), the one with a triangle of G nearest to `p`.
    pub fn nearest_patch(&self, ground: &Ground, p: DVec3, candidates: &[u32]) -> u32 {
        let mut best = (f64::INFINITY, u32::MAX);
        let gp = ground.positions;
        self.triangle_index
            .nearest(p, f64::INFINITY, &[], &mut |t| {
                let label = self.patch[t];
                if candidates.binary_search(&label).is_err() {
                    return None;
                }
                let [a, b, c] = ground.triangles[t].map(|v| gp[v as usize]);
                let d = triangle_distance(p, a, b, c);
                if (d, label) < best {
                    best = (d, label);
                }
                Some(d)
            });
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_on_a_sliver_edge_is_on_the_triangle() {
        // The bottom triangle at a rim of `gen_creased.py block --seed 7` in the working
        // frame (aspect 5 000) and a ball centre on its rim edge (`y`, `z` those of the
        // edge): `point_triangle_distance` reads it 1.03e-9 off, above the tolerance.
        let y = 0.24130442598834634;
        let z = -0.15822686697356403;
        let (a, b) = (
            DVec3::new(-0.34762399340979755, y, z),
            DVec3::new(0.34762399340979755, y, z),
        );
        let c = DVec3::new(0.35159459989517927, 0.24117444176226854, z);
        let p = DVec3::new(-0.1915030510510609, y, z);
        assert!(point_triangle_distance(p, a, b, c) > super::super::OUTPUT_TOLERANCE);
        assert_eq!(triangle_distance(p, a, b, c), 0.0);
        // Off the triangle it is the distance still.
        let q = DVec3::new(-0.1915030510510609, y, z + 0.25);
        assert!((triangle_distance(q, a, b, c) - 0.25).abs() < 1e-15);
    }

    #[test]
    fn a_point_inside_a_sliver_is_on_the_triangle() {
        // Half of the 2e-5 thick side face of `tests/data/bad/cube_and_thin_plate.obj` in the
        // working frame (aspect 5e4) and an output vertex inside it, on its plane exactly:
        // built from its far corner, the closest point rounds 1.0025e-9 away.
        let (x0, x1, y) = (0.15075567224994302, 0.4522670169826597, 0.15075567224994302);
        let (z0, z1) = (-0.15075567224994302, -0.15074964216910303);
        let (a, b, c) = (
            DVec3::new(x0, y, z0),
            DVec3::new(x1, y, z1),
            DVec3::new(x1, y, z0),
        );
        let p = DVec3::new(0.4145780989664444, y, -0.15075265720950085);
        assert!(point_triangle_distance(p, a, b, c) > super::super::OUTPUT_TOLERANCE);
        assert_eq!(triangle_distance(p, a, b, c), 0.0);
        // Off the plane, inside: the plane distance; outside: the edge's.
        let q = DVec3::new(0.4145780989664444, y + 0.125, -0.15075265720950085);
        assert!((triangle_distance(q, a, b, c) - 0.125).abs() < 1e-15);
        let r = DVec3::new(x1 + 0.5, y, z0);
        assert!((triangle_distance(r, a, b, c) - 0.5).abs() < 1e-15);
    }
}
