//! Exact incremental 3D Delaunay tetrahedralization with its Voronoi dual.
//!
//! Bowyer–Watson insertion (Bowyer 1981, Watson 1981) as in CGAL's `Delaunay_triangulation_3`
//! and geogram's `Delaunay_3d`:
//!
//! 1. *Locate*: a remembering stochastic visibility walk (Devillers, Pion, Teillaud, *Walking in
//!    a triangulation*, 2002) from a hint finds a tetrahedron containing the new point `p`, or a
//!    hull facet that sees `p`.
//! 2. *Cavity*: a search across faces collects the tetrahedra whose circumsphere contains `p`
//!    (exact `insphere` with symbolic perturbation, see [`perturb`](self)); it is connected and
//!    star-shaped from `p`.
//! 3. *Star*: each boundary facet of the cavity is joined to `p`; the new tetrahedra are glued
//!    to each other through a small hash of the boundary edges.
//!
//! An infinite vertex ([`INFINITE`], id 0) closes the hull: every hull facet carries a
//! tetrahedron with the infinite vertex, so the hull needs no special case, Voronoi edges of hull
//! facets are rays and Voronoi cells of hull vertices are unbounded. Finite tetrahedra are
//! positively oriented in the sense of [`crate::geom::predicates::orient3d`]; an infinite one is
//! oriented as if the infinite vertex were a point far beyond its hull facet.
//!
//! [`Delaunay::insert_apart`] refuses a point too close to an existing vertex without a
//! search: the nearest vertex is a vertex of the cavity, which is dug before anything changes.
//!
//! **Regular triangulations** (weighted Delaunay; issue 14's protecting balls, after
//! Cheng–Dey–Ramos 2007, Dey–Levine's DelPSC 2009 and CGAL's `Regular_triangulation_3`). A
//! weighted point `(p, w)` is the ball of centre `p` and squared radius `w` (squared length
//! units; negative weights are allowed); the *power distance* of `x` to it is
//! `π_p(x) = |x − p|² − w`, and the power cell of `p` is where `π_p` is smallest. The lifting
//! map `p ↦ (p, |p|² − w)` in R⁴ makes the regular triangulation the projection of the lower
//! convex hull of the lifted points, as the Delaunay one is of the lifted unweighted points:
//! four weighted points have one *orthosphere* (the sphere orthogonal to their four balls,
//! centre the power-diagram vertex, see [`Delaunay::orthocenter`]), whose lift is the
//! hyperplane through their lifts, and `(e, w_e)` *conflicts* with a tetrahedron when its
//! power to the orthosphere is below `w_e`, i.e. when its lift is below that hyperplane
//! (`geom::power::power_test`, exact). Insertion is the same Bowyer–Watson step with that test
//! ([`Delaunay::insert_weighted`], [`Delaunay::from_weighted_points`]), with two cases that
//! cannot happen without weights:
//!
//! * a point whose lift is above the lower hull at its position has an empty power cell: it
//!   is no vertex. It is **hidden**: the tetrahedron containing it is not in conflict (all
//!   tetrahedra whose closure holds it decide alike: their orthospheres meet a shared face's
//!   plane in the face's orthocircle, and the perturbation below does not depend on the
//!   vertex off that plane). It keeps a vertex id and its position and weight
//!   ([`Delaunay::is_hidden`], [`Insertion::vertex_hidden`]) but no tetrahedron, and stays
//!   hidden: later points only shrink power cells.
//! * the cavity can contain vertices in its interior: their lifts are above the new lower
//!   hull, so the new point makes them redundant. They are the cavity's vertices on none of
//!   its boundary facets, become hidden, and are reported in [`Insertion::hidden`].
//!
//! The cavity is still a topological ball star-shaped from the new point `p`: its
//! tetrahedra are the lower-hull facets visible from the lifted `p` (those whose hyperplane
//! it is below), a connected set whose boundary is a sphere made of the horizon ridges, and
//! the new lower hull is the cone from the lifted `p` to that horizon, which projects to the
//! star of `p` over the cavity's boundary facets; so the breadth-first search from the
//! located tetrahedron (in conflict, or `p` would be hidden) and the star step are the
//! unweighted ones. Hull facets keep their rule (beyond the plane: conflict; on it: the
//! finite tetrahedron across decides, whose orthosphere meets the plane in the facet's
//! orthocircle), so a point outside the hull is never hidden. Ties are broken by the same
//! symbolic perturbation of the lifts as without weights (see `perturb`; one implementation,
//! `geom::predicates::lifted_tie`, behind both `insphere_perturbed` and
//! `geom::power::power_test_perturbed`): it perturbs lifts, not weights' meaning, so a weight
//! `w` acts as `w − ε_p` and the triangulation is unique and order-independent. One position
//! with two weights is no duplicate: the exact power test keeps the heavier one. Weight 0
//! everywhere is the Delaunay triangulation: a triangulation becomes regular
//! ([`Delaunay::is_regular`]) at its first nonzero weight (or from the start,
//! [`Delaunay::regular`]), and until then the unweighted predicates run, with exactly today's
//! code; a regular one with all weights 0 decides every conflict as the Delaunay one does
//! (with weights 0 the power test is the in-sphere determinant term by term), so it has the
//! same tetrahedra in the same slots. [`Delaunay::insert_apart`] inserts weight-0 points
//! and measures Euclidean distances, also in a regular triangulation; the Voronoi queries of
//! `dual` and [`Delaunay::nearest_vertex`] are unweighted; `power_dual` has the
//! power-diagram vertices.
//!
//! Building from many points sorts them first (BRIO rounds, Amenta–Choi–Rote 2003, each in
//! Hilbert order) so that each walk is short.
//!
//! **Fewer than 3 dimensions.** Until four non-coplanar points have arrived, points are only
//! buffered (with duplicate detection): they get their vertex ids, no tetrahedra exist and
//! their insertion reports are empty. The point that first makes the set 3-dimensional builds
//! the structure from all buffered points; its report lists every alive tetrahedron as created
//! and every other finite vertex as boundary.
//!
//! **Limits.** Coordinates beyond ±[`MAX_COORDINATE`] (1e60) are rejected as
//! [`InsertError::NonFinite`]: beyond, the degree-5 in-sphere determinant overflows. Shewchuk's
//! predicates also need their products not to underflow, so point sets whose coordinate
//! differences are all below about 1e-60 are outside the exact range (not checked). Handles
//! are `u32`; tetrahedron slots must stay below 2^30 (corners pack a face index in 2 bits) and
//! vertex ids below 2^31 (the cavity mark uses the top bit), far beyond what memory allows.
//!
//! **Cost.** Random points in Hilbert/BRIO order: about 45 perturbed in-sphere tests and six
//! walk steps per insertion; nearly cospherical input (points rounded onto a sphere) or exact
//! lattices fall back to the exact predicates often and run 5-10 times slower.
//!
//! Module layout: `tds` (topology only), `perturb` (the tie-breaking predicates), `locate`,
//! `insert`, `dual` (Voronoi queries), `power_dual` (orthocentres: power-diagram vertices),
//! `check` (validators), `sort` (spatial sort).

mod check;
mod dual;
mod flat;
mod insert;
mod locate;
mod perturb;
mod power_dual;
mod sort;
mod tds;

pub use dual::{StarScratch, VoronoiEdge, LINEAR_LIMIT};
pub use insert::{MAX_COORDINATE, MAX_WEIGHT};
pub use power_dual::tet_orthocenter;
pub use sort::spatial_order;

use crate::geom::power::WeightedPoint;
use glam::DVec3;
use std::collections::HashMap;
use std::fmt;
use tds::Tds;

/// A vertex handle; 0 is the infinite vertex, finite vertices are `1..=num_vertices()`.
pub type VertexId = u32;
/// A tetrahedron handle: a slot index. Dead slots are reused by later insertions.
pub type TetId = u32;
/// The infinite vertex.
pub const INFINITE: VertexId = 0;
/// "No tetrahedron" (returned while the point set has fewer than 3 dimensions).
pub const NO_TET: TetId = u32::MAX;

/// Why a point was not inserted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InsertError {
    /// The point equals the existing vertex.
    Duplicate(VertexId),
    /// A coordinate is NaN, infinite, or beyond ±[`MAX_COORDINATE`], or a weight is NaN,
    /// infinite or beyond ±[`MAX_WEIGHT`] (where the exact predicates would overflow).
    NonFinite,
    /// [`Delaunay::insert_apart`]: the point is within the minimum distance of this vertex.
    TooClose(VertexId),
}

impl fmt::Display for InsertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InsertError::Duplicate(v) => write!(f, "point duplicates vertex {v}"),
            InsertError::TooClose(v) => write!(f, "point is too close to vertex {v}"),
            InsertError::NonFinite => write!(
                f,
                "point has a coordinate that is not finite or beyond ±{MAX_COORDINATE:e}, \
                 or a weight that is not finite or beyond ±{MAX_WEIGHT:e}"
            ),
        }
    }
}

impl std::error::Error for InsertError {}

/// What one insertion changed (reusable: see [`Delaunay::insert_into`]).
#[derive(Clone, Debug, Default)]
pub struct Insertion {
    /// The new vertex.
    pub vertex: VertexId,
    /// Weighted insertion: the new point is *hidden*: its power cell is empty (it has
    /// non-negative power to the orthosphere of the tetrahedron containing it), so it is no
    /// vertex of the regular triangulation. It is stored under the id `vertex`
    /// ([`Delaunay::is_hidden`], [`Delaunay::position`], [`Delaunay::weight`]); nothing else
    /// changed (the lists below are empty). Always false without weights.
    pub vertex_hidden: bool,
    /// Tetrahedra destroyed (their slots may be reused in `created`).
    pub removed: Vec<TetId>,
    /// Tetrahedra created, all incident to `vertex`.
    pub created: Vec<TetId>,
    /// Finite vertices on the cavity boundary, each once: exactly the old vertices whose
    /// Voronoi cell changed.
    pub boundary: Vec<VertexId>,
    /// Weighted insertion: the old vertices the new one made redundant (their power cells
    /// became empty), each once; they are now hidden ([`Delaunay::is_hidden`]). Always empty
    /// without weights.
    pub hidden: Vec<VertexId>,
}

impl Insertion {
    fn clear(&mut self) {
        self.vertex_hidden = false;
        self.removed.clear();
        self.created.clear();
        self.boundary.clear();
        self.hidden.clear();
    }
}

/// The Delaunay tetrahedralization of a growing point set, with its Voronoi dual.
#[derive(Clone, Debug)]
pub struct Delaunay {
    /// Positions by vertex id; entry 0 (the infinite vertex) is unused.
    points: Vec<DVec3>,
    /// Weights by vertex id, parallel to `points`, once the triangulation is regular
    /// ([`Delaunay::is_regular`]); empty while every weight is 0 (the Delaunay case, which
    /// then runs the unweighted predicates).
    weights: Vec<f64>,
    /// Number of hidden vertices (weighted points with an empty power cell).
    hidden: usize,
    /// Some alive tetrahedron incident to each vertex (`NO_TET` while buffered, and for
    /// hidden vertices once the set is 3-dimensional).
    vertex_tet: Vec<TetId>,
    tds: Tds,
    /// Points buffered while the set spans fewer than 3 dimensions (see the module doc).
    flat: Option<Flat>,
    /// Scratch buffers of insertion, reused.
    work: insert::Work,
    /// Where the next walk starts without a hint.
    last: TetId,
    /// State of the walk's random face choice.
    rng: u64,
}

/// The buffered points of a set of dimension < 3.
#[derive(Clone, Debug, Default)]
struct Flat {
    /// Exact coordinates and weight (bit patterns) of the buffered points, for duplicate
    /// detection (one position with two weights is no duplicate: one of them will be hidden).
    seen: HashMap<[u64; 4], VertexId>,
    /// Affinely independent buffered points found so far (at most 3).
    basis: Vec<VertexId>,
}

impl Default for Delaunay {
    fn default() -> Self {
        Self::new()
    }
}

impl Delaunay {
    /// An empty tetrahedralization.
    pub fn new() -> Self {
        Self::with_capacity(0)
    }

    /// An empty tetrahedralization with room for about `vertices` vertices.
    pub fn with_capacity(vertices: usize) -> Self {
        let mut points = Vec::with_capacity(vertices + 1);
        points.push(DVec3::ZERO);
        let mut vertex_tet = Vec::with_capacity(vertices + 1);
        vertex_tet.push(NO_TET);
        Delaunay {
            points,
            weights: Vec::new(),
            hidden: 0,
            vertex_tet,
            tds: Tds::with_capacity(vertices.saturating_mul(7)),
            flat: Some(Flat::default()),
            work: insert::Work::default(),
            last: NO_TET,
            rng: 0x9e37_79b9_7f4a_7c15,
        }
    }

    /// An empty regular triangulation: weighted from the start, so that every conflict is
    /// decided by the power predicates even while all weights are 0 (with all weights 0 it
    /// gives exactly the tetrahedra of [`Delaunay::new`]). A [`Delaunay::new`] one becomes
    /// regular by itself at its first nonzero weight.
    pub fn regular(vertices: usize) -> Self {
        let mut dt = Self::with_capacity(vertices);
        dt.weights = Vec::with_capacity(vertices + 1);
        dt.weights.push(0.0);
        dt
    }

    /// True when conflicts are decided by the power predicates (see [`Delaunay::regular`]).
    pub fn is_regular(&self) -> bool {
        !self.weights.is_empty()
    }

    /// Weight (squared radius) of vertex `v`; 0 for unweighted ones.
    pub fn weight(&self, v: VertexId) -> f64 {
        self.weights.get(v as usize).copied().unwrap_or(0.0)
    }

    /// Vertex `v` as a weighted point.
    pub fn weighted_point(&self, v: VertexId) -> WeightedPoint {
        WeightedPoint::new(self.position(v), self.weight(v))
    }

    /// True when `v` is a hidden vertex: a weighted point with an empty power cell, stored but
    /// in no tetrahedron (see [`Insertion::vertex_hidden`] and [`Insertion::hidden`]).
    pub fn is_hidden(&self, v: VertexId) -> bool {
        self.is_3d() && v != INFINITE && self.vertex_tet[v as usize] == NO_TET
    }

    /// Number of hidden vertices (counted in [`Delaunay::num_vertices`]).
    pub fn num_hidden(&self) -> usize {
        self.hidden
    }

    /// True once four non-coplanar points exist and the tetrahedra are built.
    pub fn is_3d(&self) -> bool {
        self.flat.is_none()
    }

    /// Number of finite vertices, hidden ones included.
    pub fn num_vertices(&self) -> usize {
        self.points.len() - 1
    }

    /// Number of alive tetrahedra, infinite ones included.
    pub fn num_tets(&self) -> usize {
        self.tds.alive
    }

    /// Number of alive tetrahedra without the infinite vertex.
    pub fn num_finite_tets(&self) -> usize {
        self.tds.alive - self.tds.infinite
    }

    /// Position of the finite vertex `v` (panics when `v` is out of range).
    pub fn position(&self, v: VertexId) -> DVec3 {
        debug_assert!(v != INFINITE, "the infinite vertex has no position");
        self.points[v as usize]
    }

    /// The four vertices of `t` (vertex `i` is opposite neighbour `i`).
    pub fn tet_vertices(&self, t: TetId) -> [VertexId; 4] {
        self.tds.v(t)
    }

    /// The four neighbours of `t`; neighbour `i` is opposite vertex `i`.
    pub fn tet_neighbors(&self, t: TetId) -> [TetId; 4] {
        self.tds.adj_of(t).map(|c| c >> 2)
    }

    /// False for dead slots and ids out of range.
    pub fn is_alive(&self, t: TetId) -> bool {
        self.tds.is_alive(t)
    }

    /// True when `t` has the infinite vertex.
    pub fn is_infinite(&self, t: TetId) -> bool {
        self.tds.v(t).contains(&INFINITE)
    }

    /// The alive tetrahedra, in increasing slot order.
    pub fn tets(&self) -> impl Iterator<Item = TetId> + '_ {
        self.tds.iter()
    }

    /// Some alive tetrahedron incident to `v` ([`NO_TET`] before the set is 3-dimensional).
    pub fn vertex_tet(&self, v: VertexId) -> TetId {
        self.vertex_tet[v as usize]
    }

    /// Index of the neighbour slot of `n = tet_neighbors(t)[i]` that points back to `t`.
    pub fn mirror_index(&self, t: TetId, i: usize) -> usize {
        (self.tds.corner(t, i) & 3) as usize
    }

    /// The facet of `t` opposite vertex `i`, ordered so that its normal `(b - a) × (c - a)`
    /// points out of `t` (away from vertex `i`).
    pub fn facet_vertices(&self, t: TetId, i: usize) -> [VertexId; 3] {
        self.tds.facet(t, i)
    }

    /// Positions of the four vertices of the finite tetrahedron `t`.
    #[inline]
    fn tet_points(&self, t: TetId) -> [DVec3; 4] {
        self.tds.v(t).map(|v| self.points[v as usize])
    }
}
