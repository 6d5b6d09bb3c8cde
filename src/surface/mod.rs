//! The input surface G: validation, triangulation of polygons, adjacency, components, and the
//! queries the refinement asks of it.

pub mod mesh;

pub use mesh::Surface;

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
