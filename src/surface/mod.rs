//! The input surface G: validation, triangulation of polygons, adjacency, components, and the
//! queries the refinement asks of it.

pub mod mesh;

// Queries on G (issue 4): BVH, intersections, clipping by Voronoi cells and facets.
pub mod bvh_build;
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

pub use mesh::Surface;
pub use oracle::{CellClip, ClipScratch, FacetClip, Feature, Hit, HitKind, SurfaceOracle};

// OBJ-facing input layer: polygons as read, triangulation, checks, report (foundation).
mod check;
pub mod info;
mod info_report;
pub mod input_error;
pub mod orient;
pub mod polygons;
pub mod topology;
pub mod triangulate;
pub mod validate;
pub mod weld;

pub use check::ZERO_AREA_RELATIVE;
pub use info::{inspect, MeshInfo};
pub use input_error::{FacePlace, InputError};
pub use polygons::PolygonMesh;
pub use validate::{validate, ValidateOptions, Validated};
