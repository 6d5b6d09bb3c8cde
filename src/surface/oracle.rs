//! [`SurfaceOracle`]: everything the refinement asks of the input surface G, built once.
//!
//! In CGAL's Surface_mesher the input surface is an "oracle" that answers intersection
//! queries; this is the same idea for the tests of Dey, Li and Ray (IMR 2005, section 2):
//!
//! - VEdge: all intersections of a Voronoi edge (segment or ray) with G, each classified as a
//!   crossing or a tangential touch ([`SurfaceOracle::segment_hits`], [`SurfaceOracle::ray_hits`],
//!   in `intersect.rs`);
//! - Disk and VCell: `W = G ∩ V_q` for a convex Voronoi cell, its point furthest from `q` and the
//!   counts `#v`, `#e`, `#g` ([`SurfaceOracle::clip_cell`], in `clip_cell.rs`);
//! - FCycle: `F ∩ G` for a Voronoi facet, its closed cycles and furthest crossing
//!   ([`SurfaceOracle::clip_facet`], in `clip_facet.rs`).
//!
//! The oracle is immutable after [`SurfaceOracle::new`] and `Sync`; per-call buffers live in a
//! caller-owned [`ClipScratch`] (or the caller's output vector), so the hot loop does not
//! allocate.

use super::bvh_build::Bvh;
use crate::geom::{Aabb, DVec3};
use crate::surface::Surface;

/// Where on G a hit lies: inside a triangle, on an edge, or at a vertex (ids of [`Surface`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Feature {
    /// The relative interior of triangle `id`.
    Face(u32),
    /// The relative interior of edge `id` (index into `Surface::edges`).
    Edge(u32),
    /// Vertex `id`.
    Vertex(u32),
}

impl Feature {
    /// A total order key (kind, id), used to sort ties deterministically.
    #[inline]
    pub fn key(self) -> (u8, u32) {
        match self {
            Feature::Face(t) => (0, t),
            Feature::Edge(e) => (1, e),
            Feature::Vertex(v) => (2, v),
        }
    }
}

/// How the query meets G at a hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum HitKind {
    /// The line of the query passes from one side of G to the other here (transversal).
    Crossing,
    /// Tangential contact: the line grazes a ridge or vertex without crossing, or runs inside a
    /// plane of G (an overlap interval is reported as one `Touch` hit at its midpoint).
    Touch,
}

/// One intersection of a segment or ray with G.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Parameter along the query (`[0, 1]` for segments, the ray parameter for rays).
    pub t: f64,
    /// The intersection point (on G).
    pub point: DVec3,
    /// A triangle of G containing the point (for normals); canonical for the feature.
    pub triangle: u32,
    /// The feature of G containing the point.
    pub feature: Feature,
    /// Crossing or touch.
    pub kind: HitKind,
}

/// The answer of [`SurfaceOracle::clip_cell`]: `W = G ∩ V` for a convex cell `V`.
#[derive(Clone, Debug, Default)]
pub struct CellClip {
    /// True when `W` is empty.
    pub empty: bool,
    /// The point of `W` furthest from the site, and a triangle containing it.
    pub furthest: Option<(DVec3, u32)>,
    /// Distance from the site to `furthest` (0 when empty).
    pub furthest_dist: f64,
    /// `#v`: vertices of G inside `V` (closed). On an open G only interior vertices count,
    /// and `#e` counts only interior edges: then `#v − #e + #g` is still `χ(W)` (each
    /// crossing of a boundary edge with `∂V` ends one arc of `G ∩ ∂V` instead of two, which
    /// cancels the boundary vertices and edges: `χ = v − e + g + c_∂/2` over all of them).
    pub vertices: usize,
    /// `#e`: edges of G meeting `V`.
    pub edges: usize,
    /// `#g`: triangles of G meeting `V`.
    pub triangles: usize,
    /// Connected components of `W`.
    pub components: usize,
    /// Boundary cycles of `W` (closed curves of `G ∩ ∂V`), a diagnostic: exact for generic
    /// positions, an upper bound where a Voronoi edge passes through an edge or vertex of G.
    /// Counted by [`SurfaceOracle::clip_cell`] and [`SurfaceOracle::clip_cell_brute`] only:
    /// `None` from the refinement's variants (`clip_cell_among`, `clip_cell_tracked`), whose
    /// callers never read it (it was a fifth of a clip's time).
    pub boundary_cycles: Option<usize>,
    /// Feature protection (`ClipScratch::patch_table` set): `W` cut into patches, one entry
    /// per patch of G meeting `V`, sorted by patch (`patch_pieces`); empty otherwise.
    pub patches: Vec<super::patch_pieces::PatchPiece>,
    /// Feature protection: the most pieces into which `V` cuts one feature polyline, and
    /// that polyline (`(0, u32::MAX)` when none meets `V`, or without a patch table).
    pub polyline_pieces: (u32, u32),
}

impl CellClip {
    /// `#v - #e + #g`, the Euler characteristic of `W` (paper section 2.2, VCell).
    pub fn euler(&self) -> i64 {
        self.vertices as i64 - self.edges as i64 + self.triangles as i64
    }
}

/// The answer of [`SurfaceOracle::clip_facet`]: `F ∩ G` for a Voronoi facet `F`.
#[derive(Clone, Debug, Default)]
pub struct FacetClip {
    /// True when `F ∩ G` is empty.
    pub empty: bool,
    /// Connected components of `F ∩ G` (polylines or closed cycles).
    pub pieces: usize,
    /// How many pieces are closed cycles.
    pub cycles: usize,
    /// The point of `F ∩ G` furthest from `q`, and a triangle containing it.
    pub furthest: Option<(DVec3, u32)>,
    /// The point furthest from `q` among the crossings of G's edges with `F` that lie on a
    /// cycle (FCycle, paper section 2.2), and a triangle containing it.
    pub furthest_on_cycle: Option<(DVec3, u32)>,
    /// Feature protection (`ClipScratch::patch_table` set): the closed cycles of `F ∩ σ`
    /// over the patches `σ` of G (`patch_pieces`), and the crossing furthest from `q` on one
    /// of them with its triangle; 0 and `None` otherwise.
    pub patch_cycles: usize,
    /// See `patch_cycles`.
    pub furthest_on_patch_cycle: Option<(DVec3, u32)>,
}

/// Reusable buffers for the clipping queries; `Default` and cheap to keep per thread.
#[derive(Clone, Debug, Default)]
pub struct ClipScratch {
    pub(crate) planes: Vec<super::halfspace::HalfSpace>,
    pub(crate) cut_planes: Vec<super::halfspace::HalfSpace>,
    pub(crate) values: Vec<[f64; 3]>,
    pub(crate) cut_index: Vec<usize>,
    pub(crate) boundary: super::cell_boundary::BoundaryGraph,
    pub(crate) candidates: Vec<u32>,
    pub(crate) poly: Vec<DVec3>,
    pub(crate) poly_next: Vec<DVec3>,
    pub(crate) poly_values: Vec<f64>,
    pub(crate) edge_state: Vec<(u32, u32)>,
    pub(crate) segments: Vec<super::clip_facet::FacetSegment>,
    pub(crate) facet_nodes: Vec<(u32, DVec3)>,
    pub(crate) parent: Vec<u32>,
    pub(crate) flags: Vec<u8>,
    pub(crate) cache: super::halfspace::PlaneCache,
    pub(crate) index: super::halfspace::StampedIndex,
    /// Whether the current cell clip counts boundary cycles.
    pub(crate) count_cycles: bool,
    /// Sorted triangle ids the next BVH clip leaves out of its candidates (then it describes
    /// the rest only; cleared by it): `refine::state::Refiner::recheck_listed_cells` asks
    /// whether any triangle beyond a cell's list meets it.
    pub(crate) skip: Vec<u32>,
    /// Power weights of the next clip's sites, for a power cell or facet (feature
    /// protection, `delaunay::power_dual`): empty for a Voronoi clip (every weight 0); else
    /// the site's weight first, then one per neighbour in order (`clip_facet`: `q`, `p`, then
    /// the others). Set by the caller before each clip; the planes become power bisectors
    /// ([`super::halfspace::HalfSpace::power_bisector`]).
    pub weights: Vec<f64>,
    /// Feature protection: the patches of G, when the clips should also cut `W` and `F ∩ G`
    /// into patches (`CellClip::patches`, `FacetClip::patch_cycles`; `patch_pieces`).
    pub patch_table: Option<std::sync::Arc<super::patch_pieces::PatchTable>>,
    /// Per triangle meeting the last cell, `(id, corners in | edges meeting << 3)`, recorded
    /// for `patch_pieces` when `patch_table` is set.
    pub(crate) records: Vec<(u32, u8)>,
}

/// Everything the refinement asks of G. Built once; immutable; `Sync`.
#[derive(Clone, Debug)]
pub struct SurfaceOracle {
    /// The surface G.
    pub surface: Surface,
    pub(crate) bvh: Bvh,
    pub(crate) bounds: Aabb,
    /// For each vertex, the smallest triangle id containing it (canonical triangle of a vertex).
    pub(crate) vertex_triangle: Vec<u32>,
    /// For each vertex, whether it is on the boundary of an open G (feature protection,
    /// `input::validate::validate_open`); all false for a closed G.
    pub(crate) boundary_vertex: Vec<bool>,
}

impl SurfaceOracle {
    /// Builds the BVH (`O(n log n)`) and the per-vertex tables.
    pub fn new(surface: Surface) -> SurfaceOracle {
        let bvh = Bvh::build(&surface);
        let mut vertex_triangle = vec![u32::MAX; surface.positions.len()];
        for (t, tri) in surface.triangles.iter().enumerate() {
            for &v in tri {
                let slot = &mut vertex_triangle[v as usize];
                *slot = (*slot).min(t as u32);
            }
        }
        let mut boundary_vertex = vec![false; surface.positions.len()];
        for (e, t) in surface.edges.iter().zip(&surface.edge_triangles) {
            if t[1] == u32::MAX {
                for &v in e {
                    boundary_vertex[v as usize] = true;
                }
            }
        }
        let diagonal = surface.bbox.diagonal();
        let bounds = surface.bbox.expand(0.01 * diagonal + f64::MIN_POSITIVE);
        SurfaceOracle {
            surface,
            bvh,
            bounds,
            vertex_triangle,
            boundary_vertex,
        }
    }

    /// The surface G.
    pub fn surface(&self) -> &Surface {
        &self.surface
    }

    /// The bounding box of G enlarged by 1% of its diagonal on every side. Voronoi rays and
    /// unbounded cells and facets are cut there; G lies strictly inside it.
    pub fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// The BVH over G's triangles (for diagnostics and validation).
    pub fn bvh(&self) -> &Bvh {
        &self.bvh
    }

    /// The canonical triangle of an edge (the first of its two triangles).
    #[inline]
    pub(crate) fn edge_triangle(&self, e: u32) -> u32 {
        self.surface.edge_triangles[e as usize][0]
    }
}
