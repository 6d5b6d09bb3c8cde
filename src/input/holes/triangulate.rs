//! Minimum-weight triangulation of a hole's boundary polygon (Liepa 2003, §3, after Barequet
//! and Sharir's dynamic program for piecewise-linear interpolation between polygonal slices).
//!
//! The polygon `c_0 … c_{n-1}` is triangulated by triangles `(i, m, k)`, `i < m < k`, oriented
//! like the polygon. `W(i, k)`, the best triangulation of the sub-polygon `c_i … c_k`, is the
//! best over `m` of `W(i, m) ⊕ W(m, k) ⊕ w(i, m, k)`, `O(n³)` time and `O(n²)` memory. The
//! weight of a triangulation is the pair (largest dihedral angle, total area), compared
//! lexicographically: the angle between the normals of two triangles across an edge, the
//! boundary edges against the mesh triangle outside the hole included. The angle of the
//! triangle `(i, m, k)` is measured against the top triangles the sub-problems `(i, m)` and
//! `(m, k)` chose, which are its real neighbours in the result, so the weight the program
//! returns is the true weight of the triangulation it returns.
//!
//! What this guarantees: with [`Objective::Area`] the result is a minimum-area triangulation
//! (area is a sum over triangles, so optimal sub-problems compose). With the lexicographic
//! [`Objective::AngleThenArea`] it is Liepa's approximation: the best sub-triangulation of
//! `(i, m)` is chosen without knowing the triangle above it, so the global optimum of the
//! largest angle can be missed (`tests/holes_triangulate.rs` measures how often against a
//! brute force over all triangulations). Excluded: triangles of zero area (the test of
//! `input::check`) and diagonals that are already edges of the mesh (they would make a
//! non-manifold edge); `None` when no triangulation is left.

use crate::geom::DVec3;
use crate::input::ZERO_AREA_RELATIVE;

/// What to minimise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Objective {
    /// Largest dihedral angle, then total area (Liepa's weight).
    AngleThenArea,
    /// Total area only.
    Area,
}

/// The weight of a triangulation. `bend` is `1 - cos θ` of the largest dihedral angle `θ`
/// (monotone in θ, computed without `acos`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weight {
    /// `1 - cos θ_max`, in `[0, 2]`.
    pub bend: f64,
    /// Total area.
    pub area: f64,
}

impl Weight {
    const ZERO: Weight = Weight {
        bend: 0.0,
        area: 0.0,
    };

    /// The largest dihedral angle in degrees.
    pub fn max_angle_deg(&self) -> f64 {
        (1.0 - self.bend).clamp(-1.0, 1.0).acos().to_degrees()
    }

    /// Strictly better than `other` under `objective`.
    pub fn better(&self, other: &Weight, objective: Objective) -> bool {
        match objective {
            Objective::Area => self.area < other.area,
            Objective::AngleThenArea => {
                self.bend < other.bend || (self.bend == other.bend && self.area < other.area)
            }
        }
    }
}

/// A triangulation: triangles as polygon corner indices, and its weight.
#[derive(Clone, Debug)]
pub struct Triangulation {
    /// `(i, m, k)` with `i < m < k`, oriented like the polygon.
    pub triangles: Vec<[usize; 3]>,
    /// Its weight.
    pub weight: Weight,
}

/// The unit normal of `(a, b, c)`, or `None` when its area is zero by the test of
/// `input::check` (`|N| <= ZERO_AREA_RELATIVE · L²`).
fn unit_normal(a: DVec3, b: DVec3, c: DVec3) -> Option<(DVec3, f64)> {
    let n = (b - a).cross(c - a);
    let longest = (b - a)
        .length_squared()
        .max((c - b).length_squared())
        .max((a - c).length_squared());
    let len = n.length();
    (len > ZERO_AREA_RELATIVE * longest).then(|| (n / len, 0.5 * len))
}

/// `1 - cos` of the angle between two unit normals.
fn bend(n1: DVec3, n2: DVec3) -> f64 {
    1.0 - n1.dot(n2).clamp(-1.0, 1.0)
}

/// The normal of the mesh triangle outside boundary edge `i → i+1` (it traverses `i+1 → i`).
fn outside_normal(corners: &[DVec3], outside: &[Option<DVec3>], i: usize) -> Option<DVec3> {
    let n = corners.len();
    let o = outside[i]?;
    unit_normal(corners[(i + 1) % n], corners[i], o).map(|(normal, _)| normal)
}

/// A solved sub-problem `(i, k)`: its best weight and the normal of its top triangle (for a
/// polygon side `(i, i + 1)`, the normal of the mesh triangle outside it, when there is one).
#[derive(Clone, Copy)]
struct Cell {
    weight: Weight,
    normal: Option<DVec3>,
    solved: bool,
}

impl Cell {
    const NONE: Cell = Cell {
        weight: Weight::ZERO,
        normal: None,
        solved: false,
    };

    fn side(normal: Option<DVec3>) -> Cell {
        Cell {
            weight: Weight::ZERO,
            normal,
            solved: true,
        }
    }
}

/// The best triangulation of the polygon `corners` (see the module docs). `outside[i]` is the
/// third corner of the mesh triangle across edge `i → i+1` (`None`: no angle term there);
/// `is_mesh_edge(i, k)` says whether the diagonal `c_i c_k` already is an edge of the mesh.
pub fn min_weight_triangulation(
    corners: &[DVec3],
    outside: &[Option<DVec3>],
    is_mesh_edge: &dyn Fn(usize, usize) -> bool,
    objective: Objective,
) -> Option<Triangulation> {
    let n = corners.len();
    if n < 3 {
        return None;
    }
    // Sub-problem (i, k) is kept twice, in row i (read along m as (i, m)) and in column k
    // (read along m as (m, k)), so that the inner loop reads both contiguously.
    let at = |i: usize, k: usize| i * n + k;
    let mut row = vec![Cell::NONE; n * n];
    let mut col = vec![Cell::NONE; n * n];
    let mut apex = vec![u32::MAX; n * n];
    for i in 0..n - 1 {
        let side = Cell::side(outside_normal(corners, outside, i));
        row[at(i, i + 1)] = side;
        col[at(i + 1, i)] = side;
    }
    let closing = outside_normal(corners, outside, n - 1);
    for d in 2..n {
        for i in 0..n - d {
            let k = i + d;
            let whole = i == 0 && k == n - 1;
            if !whole && is_mesh_edge(i, k) {
                continue;
            }
            let (ci, ck) = (corners[i], corners[k]);
            let mut best: Option<(Weight, usize, DVec3)> = None;
            for m in i + 1..k {
                let (left, right) = (&row[at(i, m)], &col[at(k, m)]);
                if !(left.solved && right.solved) {
                    continue;
                }
                let Some((normal, area)) = unit_normal(ci, corners[m], ck) else {
                    continue;
                };
                let mut here = 0.0f64;
                for o in [left.normal, right.normal].into_iter().flatten() {
                    here = here.max(bend(normal, o));
                }
                if whole {
                    if let Some(o) = closing {
                        here = here.max(bend(normal, o));
                    }
                }
                let total = Weight {
                    bend: here.max(left.weight.bend).max(right.weight.bend),
                    area: left.weight.area + right.weight.area + area,
                };
                if best.map_or(true, |(b, _, _)| total.better(&b, objective)) {
                    best = Some((total, m, normal));
                }
            }
            if let Some((weight, m, normal)) = best {
                let cell = Cell {
                    weight,
                    normal: Some(normal),
                    solved: true,
                };
                row[at(i, k)] = cell;
                col[at(k, i)] = cell;
                apex[at(i, k)] = m as u32;
            }
        }
    }
    let last = row[at(0, n - 1)];
    if !last.solved {
        return None;
    }
    let total = last.weight;
    let mut triangles = Vec::with_capacity(n - 2);
    let mut stack = vec![(0usize, n - 1)];
    while let Some((i, k)) = stack.pop() {
        if k - i < 2 {
            continue;
        }
        let m = apex[at(i, k)] as usize;
        triangles.push([i, m, k]);
        stack.push((i, m));
        stack.push((m, k));
    }
    Some(Triangulation {
        triangles,
        weight: total,
    })
}

/// The weight of any triangulation of the polygon (same terms as the dynamic program), or
/// `None` when it has a zero-area triangle or a diagonal that is a mesh edge. Used to check
/// the dynamic program against brute force.
pub fn weight_of(
    corners: &[DVec3],
    outside: &[Option<DVec3>],
    is_mesh_edge: &dyn Fn(usize, usize) -> bool,
    triangles: &[[usize; 3]],
) -> Option<Weight> {
    let n = corners.len();
    let mut normal_of_edge = std::collections::HashMap::new();
    let mut w = Weight::ZERO;
    for t in triangles {
        let (normal, area) = unit_normal(corners[t[0]], corners[t[1]], corners[t[2]])?;
        w.area += area;
        for s in 0..3 {
            let (a, b) = (t[s], t[(s + 1) % 3]);
            let boundary = (a + 1) % n == b;
            if !boundary && (b + 1) % n != a && is_mesh_edge(a.min(b), a.max(b)) {
                return None;
            }
            normal_of_edge.insert((a, b), normal);
        }
    }
    for i in 0..n {
        if let Some(o) = outside_normal(corners, outside, i) {
            normal_of_edge.insert(((i + 1) % n, i), o);
        }
    }
    for (&(a, b), &n1) in &normal_of_edge {
        if let Some(&n2) = normal_of_edge.get(&(b, a)) {
            w.bend = w.bend.max(bend(n1, n2));
        }
    }
    Some(w)
}
