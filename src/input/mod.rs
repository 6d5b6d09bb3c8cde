//! The user's mesh, from bytes to a valid [`Surface`](crate::surface::Surface): file formats
//! (`format::read_mesh` over the readers `obj`, `stl`, `ply`, `off`, `gltf`, and the writers
//! in `write`), polygons as read, exact welding, triangulation of polygons, orientation, the
//! validation checks with their typed errors (self-intersections in `crossing`), and the
//! `info` report; and, when asked, hole filling (`holes`, Liepa 2003), which closes an open
//! mesh before validation. This is the first stage of
//! the pipeline `read → repair/validate → oracle → refine → write` (see ARCHITECTURE.md); the
//! oracle in [`crate::surface`] never sees an invalid mesh.

pub mod format;
pub mod gltf;
pub mod obj;
pub mod off;
pub mod ply;
pub mod read_error;
pub mod stl;
mod text;
pub mod write;

mod check;
pub mod crossing;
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

pub use check::DEFAULT_SIZE_FLOOR;
pub use check::ZERO_AREA_RELATIVE;
pub(crate) use check::{coordinate_range, thin_component};
pub use format::{read_mesh, Format, ReadMesh};
pub use info::{inspect, MeshInfo};
pub use input_error::{FacePlace, InputError};
pub use polygons::PolygonMesh;
pub use read_error::{Place, ReadError, ReadErrorKind};
pub use validate::{validate, ValidateOptions, Validated};
pub use write::write_mesh;
