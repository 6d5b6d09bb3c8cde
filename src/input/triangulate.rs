//! Triangulation of one input polygon, for the geometric queries on G.
//!
//! * A triangle is kept as it is.
//! * A quad is split along its shorter diagonal, unless that split folds over (one of its two
//!   triangles faces against the polygon's normal, as at the reflex corner of a concave quad)
//!   and the other one does not.
//! * A larger polygon is ear-clipped (Meisters, *Polygons have ears*, 1975) in its best-fit
//!   plane: the plane through the centroid orthogonal to the Newell normal (Newell's method,
//!   see Sutherland, Sproull, Schumacker 1974). Ears are decided with the exact `orient2d` on the
//!   projected points. After each ear the next corner is skipped, so ears are clipped at
//!   every other corner round the polygon: a convex `n`-gon becomes `log₂ n` rings of
//!   triangles, each local, instead of a fan of `n - 2` slivers from one corner (whose
//!   overlapping boxes would make the self-intersection check quadratic). When no ear exists
//!   (a self-intersecting or degenerate polygon), the remainder is fanned from its first
//!   vertex.
//!
//! Every polygon of `n` distinct corners gives `n - 2` triangles that use only its own corners,
//! so the Euler characteristic of the triangulation equals that of the polygon mesh. The
//! triangles keep the polygon's orientation (their normals agree with the Newell normal).

use crate::geom::predicates::{orient2d, Sign};
use crate::geom::DVec3;

/// The Newell normal of a polygon: twice its vector area, `Σ p_i × p_{i+1}` (taken relative to
/// the first corner, which leaves the sum unchanged and keeps it accurate far from the origin).
/// Its length is twice the area of a planar polygon and its direction follows the right-hand
/// rule around the corners.
pub fn newell_normal(positions: &[DVec3], face: &[u32]) -> DVec3 {
    let Some(&first) = face.first() else {
        return DVec3::ZERO;
    };
    let origin = positions[first as usize];
    let mut normal = DVec3::ZERO;
    for k in 1..face.len().saturating_sub(1) {
        let a = positions[face[k] as usize] - origin;
        let b = positions[face[k + 1] as usize] - origin;
        normal += a.cross(b);
    }
    normal
}

/// Appends the `face.len() - 2` triangles of polygon `face` (ids into `positions`, at least
/// three) to `out`, oriented like the polygon.
pub fn triangulate_polygon(positions: &[DVec3], face: &[u32], out: &mut Vec<[u32; 3]>) {
    match face.len() {
        0..=2 => {}
        3 => out.push([face[0], face[1], face[2]]),
        4 => out.extend(split_quad(positions, [face[0], face[1], face[2], face[3]])),
        _ => clip_ears(positions, face, out),
    }
}

/// The two triangles of quad `abcd`, along `ac` or `bd` (see the module docs).
fn split_quad(positions: &[DVec3], [a, b, c, d]: [u32; 4]) -> [[u32; 3]; 2] {
    let p = |v: u32| positions[v as usize];
    let normal = newell_normal(positions, &[a, b, c, d]);
    let along_ac = [[a, b, c], [a, c, d]];
    let along_bd = [[b, c, d], [b, d, a]];
    let folds = |split: &[[u32; 3]; 2]| {
        split.iter().any(|&[x, y, z]| {
            let n = (p(y) - p(x)).cross(p(z) - p(x));
            n.dot(normal) <= 0.0
        })
    };
    let ac_shorter = p(a).distance_squared(p(c)) <= p(b).distance_squared(p(d));
    let (short, long) = if ac_shorter {
        (along_ac, along_bd)
    } else {
        (along_bd, along_ac)
    };
    if folds(&short) && !folds(&long) {
        long
    } else {
        short
    }
}

/// Ear clipping in the best-fit plane, with a fan for what cannot be clipped.
fn clip_ears(positions: &[DVec3], face: &[u32], out: &mut Vec<[u32; 3]>) {
    let Some(points) = project_to_plane(positions, face) else {
        fan(face, out);
        return;
    };
    let mut clipper = EarClipper::new(points);
    let mut at = 0usize;
    let mut since_last_ear = 0usize;
    while clipper.remaining > 3 {
        if let Some([i, j, k]) = clipper.ear_at(at) {
            out.push([face[i], face[j], face[k]]);
            clipper.clip(j);
            since_last_ear = 0;
            // Skip a corner: clipping every other corner per round around the polygon keeps
            // the triangles local (a round halves the polygon), where always clipping the next
            // corner fans long slivers out of one vertex across a large convex cap.
            at = clipper.next[k];
        } else {
            at = clipper.next[at];
            since_last_ear += 1;
            if since_last_ear > clipper.remaining {
                let rest = clipper
                    .corners_from(at)
                    .map(|i| face[i])
                    .collect::<Vec<u32>>();
                fan(&rest, out);
                return;
            }
        }
    }
    let [i, j, k] = clipper.corner(at);
    out.push([face[i], face[j], face[k]]);
}

/// The state of ear clipping: the corners still to be triangulated (a doubly linked ring of
/// polygon positions) and which of them are not convex. Only non-convex corners can lie
/// inside an ear of a simple polygon (Eberly, *Triangulation by Ear Clipping*, 2002), so only
/// they are tested, which keeps convex and nearly convex polygons (caps of cylinders with
/// thousands of corners) near linear time.
struct EarClipper {
    points: Vec<[f64; 2]>,
    next: Vec<usize>,
    prev: Vec<usize>,
    remaining: usize,
    /// Whether the corner at a polygon position does not turn strictly left.
    non_convex: Vec<bool>,
    /// The remaining polygon positions with `non_convex` set.
    non_convex_list: Vec<usize>,
}

impl EarClipper {
    fn new(points: Vec<[f64; 2]>) -> EarClipper {
        let n = points.len();
        let mut clipper = EarClipper {
            points,
            next: (0..n).map(|i| (i + 1) % n).collect(),
            prev: (0..n).map(|i| (i + n - 1) % n).collect(),
            remaining: n,
            non_convex: vec![false; n],
            non_convex_list: Vec::new(),
        };
        for j in 0..n {
            clipper.non_convex[j] = !clipper.turns_left(j);
        }
        clipper.non_convex_list = (0..n).filter(|&j| clipper.non_convex[j]).collect();
        clipper
    }

    /// Corner `j` with its two remaining neighbours.
    fn corner(&self, j: usize) -> [usize; 3] {
        [self.prev[j], j, self.next[j]]
    }

    /// The remaining corners in order, starting at `j`.
    fn corners_from(&self, j: usize) -> impl Iterator<Item = usize> + '_ {
        std::iter::successors(Some(j), |&i| Some(self.next[i])).take(self.remaining)
    }

    fn turns_left(&self, j: usize) -> bool {
        let [i, j, k] = self.corner(j);
        orient2d(self.points[i], self.points[j], self.points[k]) == Sign::Positive
    }

    /// Corner `j` with its neighbours when it is an ear: it turns left (counter-clockwise in
    /// the plane oriented by the Newell normal) and no other remaining non-convex corner lies
    /// in the closed triangle.
    fn ear_at(&self, j: usize) -> Option<[usize; 3]> {
        let [i, j, k] = self.corner(j);
        if self.non_convex[j] {
            return None;
        }
        let (a, b, c) = (self.points[i], self.points[j], self.points[k]);
        let blocked = self.non_convex_list.iter().any(|&q| {
            let p = self.points[q];
            q != i
                && q != k
                && orient2d(a, b, p) != Sign::Negative
                && orient2d(b, c, p) != Sign::Negative
                && orient2d(c, a, p) != Sign::Negative
        });
        (!blocked).then_some([i, j, k])
    }

    /// Removes the ear at corner `j` and updates the convexity of its neighbours.
    fn clip(&mut self, j: usize) {
        let [i, _, k] = self.corner(j);
        self.next[i] = k;
        self.prev[k] = i;
        self.remaining -= 1;
        let mut changed = false;
        for q in [i, k] {
            let non_convex = !self.turns_left(q);
            if non_convex != self.non_convex[q] {
                self.non_convex[q] = non_convex;
                changed = true;
                if non_convex {
                    self.non_convex_list.push(q);
                }
            }
        }
        if changed {
            let flags = &self.non_convex;
            self.non_convex_list.retain(|&q| flags[q]);
        }
    }
}

/// The corners in coordinates `(u, v)` of the plane through the centroid orthogonal to the
/// Newell normal `n`, with `u × v = n` so that the polygon runs counter-clockwise. `None` when
/// the polygon has no area (no plane to speak of).
fn project_to_plane(positions: &[DVec3], face: &[u32]) -> Option<Vec<[f64; 2]>> {
    let normal = newell_normal(positions, face).try_normalize()?;
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    let centroid = face.iter().map(|&i| positions[i as usize]).sum::<DVec3>() / face.len() as f64;
    let points = face
        .iter()
        .map(|&i| {
            let d = positions[i as usize] - centroid;
            [d.dot(u), d.dot(v)]
        })
        .collect();
    Some(points)
}

fn fan(face: &[u32], out: &mut Vec<[u32; 3]>) {
    for k in 1..face.len().saturating_sub(1) {
        out.push([face[0], face[k], face[k + 1]]);
    }
}
