//! Triangulation of one input polygon, for the geometric queries on G.
//!
//! * A triangle is kept as it is.
//! * A quad is split along its shorter diagonal, unless that split folds over (one of its two
//!   triangles faces against the polygon's normal, as at the reflex corner of a concave quad)
//!   and the other one does not.
//! * A larger polygon is ear-clipped (Meisters, *Polygons have ears*, 1975) in its best-fit
//!   plane: the plane through the centroid orthogonal to the Newell normal (Newell's method,
//!   see Sutherland, Sproull, Schumacker 1974). Ears are decided with the exact `orient2d` on the
//!   projected points. When no ear exists (a self-intersecting or degenerate polygon), the
//!   remainder is fanned from its first vertex.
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
    let plane = project_to_plane(positions, face);
    let Some(points) = plane else {
        fan(face, out);
        return;
    };
    // `left[i]` are the polygon positions (0..n) still to be triangulated, in order.
    let mut left: Vec<usize> = (0..face.len()).collect();
    let mut at = 0usize;
    let mut since_last_ear = 0usize;
    while left.len() > 3 {
        let m = left.len();
        let (i, j, k) = (left[(at + m - 1) % m], left[at % m], left[(at + 1) % m]);
        if is_ear(&points, &left, i, j, k) {
            out.push([face[i], face[j], face[k]]);
            left.remove(at % m);
            since_last_ear = 0;
            at %= m - 1;
        } else {
            at = (at + 1) % m;
            since_last_ear += 1;
            if since_last_ear > m {
                let rest: Vec<u32> = left.iter().map(|&i| face[i]).collect();
                fan(&rest, out);
                return;
            }
        }
    }
    out.push([face[left[0]], face[left[1]], face[left[2]]]);
}

/// Corner `j` between `i` and `k` is an ear when it turns left (counter-clockwise in the plane
/// oriented by the Newell normal) and no other remaining corner lies in the closed triangle.
fn is_ear(points: &[[f64; 2]], left: &[usize], i: usize, j: usize, k: usize) -> bool {
    let (a, b, c) = (points[i], points[j], points[k]);
    if orient2d(a, b, c) != Sign::Positive {
        return false;
    }
    left.iter()
        .filter(|&&q| q != i && q != j && q != k)
        .all(|&q| {
            let p = points[q];
            let inside = orient2d(a, b, p) != Sign::Negative
                && orient2d(b, c, p) != Sign::Negative
                && orient2d(c, a, p) != Sign::Negative;
            !inside
        })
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
