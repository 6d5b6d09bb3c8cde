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

/// The working frame of a run on `mesh` (`geom::frame`): that of the vertices its faces use.
/// Validation drops the others, and an unused vertex far away would coarsen the grid for the
/// rest (a fuzz find: a tetrahedron with an isolated vertex at 1e11 snapped to one point).
pub fn working_frame(mesh: &PolygonMesh) -> crate::geom::frame::Frame {
    let mut used = vec![false; mesh.positions.len()];
    for &v in &mesh.face_indices {
        if let Some(u) = used.get_mut(v as usize) {
            *u = true;
        }
    }
    let points: Vec<_> = mesh
        .positions
        .iter()
        .zip(&used)
        .filter_map(|(&p, &u)| u.then_some(p))
        .collect();
    crate::geom::frame::Frame::of(&points)
}

/// `mesh` in the working frame `frame` (a copy of its positions; the faces are shared by
/// value).
pub fn in_frame<'a>(
    mesh: &'a PolygonMesh,
    frame: &crate::geom::frame::Frame,
) -> std::borrow::Cow<'a, PolygonMesh> {
    if frame.is_identity() {
        return std::borrow::Cow::Borrowed(mesh);
    }
    std::borrow::Cow::Owned(PolygonMesh {
        positions: mesh.positions.iter().map(|&p| frame.to_work(p)).collect(),
        face_indices: mesh.face_indices.clone(),
        face_sizes: mesh.face_sizes.clone(),
    })
}
