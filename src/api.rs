//! The crate's front door: validate a polygon mesh, remesh it, report — the function the CLI and
//! the JavaScript layer call.

use crate::input::holes::{fill_holes, FillOptions};
use crate::input::PolygonMesh;
use crate::input::{validate, InputError, ValidateOptions};
use crate::refine::{self, clock, Params, Progress, Remeshed};
use crate::surface::SurfaceOracle;
use std::fmt;

/// Everything that can go wrong before remeshing starts. (Running out of budget is not an
/// error: it is reported with `converged: false`.)
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The input mesh is not a closed, orientable 2-manifold (or not a mesh at all).
    Input(InputError),
    /// A parameter is outside its range.
    InvalidParameter {
        /// Stable code, e.g. `"InvalidLambda"`.
        code: &'static str,
        /// What is wrong.
        message: String,
    },
}

impl Error {
    /// The stable error code (the input error's code, or the parameter's).
    pub fn code(&self) -> &'static str {
        match self {
            Error::Input(e) => e.code(),
            Error::InvalidParameter { code, .. } => code,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(e) => e.fmt(f),
            Error::InvalidParameter { message, .. } => f.write_str(message),
        }
    }
}

impl std::error::Error for Error {}

impl From<InputError> for Error {
    fn from(e: InputError) -> Error {
        Error::Input(e)
    }
}

impl From<refine::ParamError> for Error {
    fn from(e: refine::ParamError) -> Error {
        Error::InvalidParameter {
            code: e.code,
            message: e.message,
        }
    }
}

/// Validates `mesh` (welding coincident vertices unless `params.weld` is false; closing its
/// holes first when `params.fill_holes`, see [`crate::input::holes`]), remeshes it by
/// Delaunay refinement and returns T with its report. See [`crate::refine`] for the guarantees
/// and limitations.
///
/// ```
/// use delaunay_remesh::{remesh, refine::Params, input::PolygonMesh, geom::DVec3};
/// // A cube as six quads.
/// let p = |x, y, z| DVec3::new(x, y, z);
/// let positions = vec![p(0., 0., 0.), p(1., 0., 0.), p(1., 1., 0.), p(0., 1., 0.),
///                      p(0., 0., 1.), p(1., 0., 1.), p(1., 1., 1.), p(0., 1., 1.)];
/// let face_indices = vec![0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3];
/// let mesh = PolygonMesh { positions, face_indices, face_sizes: vec![4; 6] };
/// let params = Params { lambda: 0.2, max_vertices: 5000, ..Params::default() };
/// let out = remesh(&mesh, &params, &mut |_| true).unwrap();
/// assert!(out.report.output_triangles > 0);
/// ```
pub fn remesh(
    mesh: &PolygonMesh,
    params: &Params,
    on_progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Remeshed, Error> {
    params.validate()?;
    let start = clock::now();
    let filled = if params.fill_holes {
        let opts = FillOptions {
            weld: params.weld,
            max_hole_edges: params.max_hole_edges,
        };
        fill_holes(mesh, &opts)?
    } else {
        None
    };
    let mesh = filled.as_ref().map_or(mesh, |f| &f.mesh);
    let validated = validate(mesh, None, &ValidateOptions { weld: params.weld })?;
    let (welded, reoriented) = (validated.welded_vertices, validated.reoriented_components);
    let oracle = SurfaceOracle::new(validated.surface);
    let setup = clock::now() - start;
    let mut out = refine::remesh_surface(&oracle, params, on_progress)?;
    out.report.welded_vertices = welded;
    out.report.reoriented_components = reoriented;
    out.report.holes_filled = filled.map(|f| f.holes).unwrap_or_default();
    out.report.phase_seconds.setup = setup;
    out.report.phase_seconds.total += setup;
    Ok(out)
}
