//! # delaunay-remesh
//!
//! Remeshing of closed polygonal surfaces by Delaunay refinement, after T. K. Dey, G. Li and
//! T. Ray, *Polygonal Surface Remeshing with Delaunay Refinement*, 14th International Meshing
//! Roundtable, 2005. The input surface G is sampled by inserting points of G into a 3D Delaunay
//! tetrahedralization until the restricted Delaunay triangulation has G's topology (MfldRecov,
//! TopoRecov) and its triangles have radius-edge ratio at most `1 + 8λ` and size graded by the
//! local feature size (GeomRecov).
//!
//! See `ARCHITECTURE.md` for the module graph. Dependencies point one way:
//! `geom` ← `delaunay`, `geom` ← `input` → `surface`, {`delaunay`, `surface`} ← `restricted` ← `refine`;
//! `quality`, the CLI and the wasm layer use only public APIs.
#![warn(missing_docs)]

mod api;
pub mod clock;
pub mod delaunay;
pub mod features;
pub mod geom;
pub mod input;
pub mod quality;
pub mod refine;
pub mod restricted;
pub mod surface;

pub use api::{remesh, verify_remeshed, Error};
pub use refine::{Params, Phase, Progress, Remeshed, Report};

#[cfg(target_arch = "wasm32")]
pub mod wasm;
