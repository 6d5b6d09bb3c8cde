//! The input surface G: validation, triangulation of polygons, adjacency, components, and the
//! queries the refinement asks of it.

pub mod mesh;

// Queries on G (issue 4): BVH, intersections, clipping by Voronoi cells and facets.
pub mod bvh_build;
pub mod bvh_queries;
pub mod bvh_validation;
pub mod clip_cell;
pub mod clip_facet;
pub mod intersect;
pub mod oracle;

pub use mesh::Surface;
pub use oracle::{CellClip, ClipScratch, FacetClip, Feature, Hit, HitKind, SurfaceOracle};
