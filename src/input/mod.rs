//! The user's mesh, from bytes to a valid [`Surface`](crate::surface::Surface): file formats
//! (`obj`), polygons as read, exact welding, triangulation of polygons, orientation, the
//! validation checks with their typed errors, and the `info` report; and, when asked, hole
//! filling (`holes`, Liepa 2003), which closes an open mesh before validation. This is the first stage of
//! the pipeline `read → repair/validate → oracle → refine → write` (see ARCHITECTURE.md); the
//! oracle in [`crate::surface`] never sees an invalid mesh.

pub mod obj;

mod check;
pub mod holes;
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
