//! The input surface G: validation, triangulation of polygons, adjacency, components, and the
//! queries the refinement asks of it.

pub mod mesh;

pub use mesh::Surface;
