//! The geometric oracle on the input surface G: the validated triangle surface (`Surface`), its
//! BVH, and the queries the refinement asks of it — segment and ray hits (dual Voronoi edges),
//! and clips of G by Voronoi cells and facets. Reading and repairing the user's mesh lives in
//! [`crate::input`]; this module only answers questions about a surface already known to be
//! valid.

pub mod mesh;

// Queries on G: BVH, intersections, clipping by Voronoi cells and facets.
pub mod bvh_build;
pub mod bvh_grid;
pub mod bvh_queries;
pub mod bvh_validation;
mod cell_boundary;
pub mod clip_cell;
pub mod clip_facet;
mod coplanar;
pub mod halfspace;
mod hit_kind;
pub mod intersect;
pub mod oracle;
pub mod patch_pieces;

pub use mesh::Surface;
pub use oracle::{CellClip, ClipScratch, FacetClip, Feature, Hit, HitKind, SurfaceOracle};
pub use patch_pieces::{PatchPiece, PatchTable};
