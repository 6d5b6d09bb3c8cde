//! The crate's front door: validate a polygon mesh, remesh it, report — the function the CLI and
//! the JavaScript layer call.

use crate::clock;
use crate::geom::frame::Frame;
use crate::geom::DVec3;
use crate::input::holes::{fill_holes, FillOptions};
use crate::input::PolygonMesh;
use crate::input::{validate, InputError, ValidateOptions};
use crate::quality::quality;
use crate::refine::report::{timed, Timings, ROUNDED_OUTPUT};
use crate::refine::{self, Params, Phase, Progress, Remeshed};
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
    /// A user feature edge (`Params::feature_edges`) is not an edge of the surface
    /// (`FeatureEdgeIndex`, `FeatureEdgeCollapsed`, `FeatureEdgeNotOnSurface`; the error names
    /// the edge and its OBJ line).
    Feature(crate::features::FeatureError),
}

impl Error {
    /// The stable error code (the input error's code, or the parameter's).
    pub fn code(&self) -> &'static str {
        match self {
            Error::Input(e) => e.code(),
            Error::InvalidParameter { code, .. } => code,
            Error::Feature(e) => e.code(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(e) => e.fmt(f),
            Error::InvalidParameter { message, .. } => f.write_str(message),
            Error::Feature(e) => e.fmt(f),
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
/// The work happens in a frame centred on the model's box, divided by its diagonal and
/// snapped to a grid of `2^-32` of it ([`crate::geom::frame`]), so the result depends neither
/// on the model's units (any scale gives the same run, barring a coordinate within a few ulps
/// of a half-step) nor, beyond the rounding of its input, on where it sits; `maxRadius` is
/// mapped into it and the output and the report's positions back. The guarantees (vertices
/// on G, the restricted Delaunay triangulation, the pole bound) are those of the working
/// positions, kept in [`Remeshed::working_positions`], on the snapped G; each delivered vertex
/// is their image by `w · D + c`, within about an ulp of its coordinates of it, and so within
/// `√3 · 2^-33 · D` plus that ulp of the user's G (`D` the diagonal; at 1e6 from the origin the
/// ulp is 1.2e-10). The report's shape figures are those of the output as delivered; should
/// the rounding of the way back break the radius-edge bound of a converged run (a model far
/// from the origin, whose coordinate grid is coarse), the run is reported as not converged,
/// with [`crate::refine::report::ROUNDED_OUTPUT`] as the stop reason.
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
    let mut timings = Timings::default();
    let (filled, frame, validated, feature_edges) = working_copy(mesh, params, &mut timings)?;
    let work_params = Params {
        feature_edges,
        ..params_in_frame(params, &frame)
    };
    let (welded, reoriented) = (validated.welded_vertices, validated.reoriented_components);
    let oracle = timed(&mut timings.bvh, || SurfaceOracle::new(validated.surface));
    let setup = clock::now() - start;
    let mut out = refine::remesh_surface(&oracle, &work_params, on_progress)?;
    out.report.welded_vertices = welded;
    out.report.reoriented_components = reoriented;
    out.report.holes_filled = filled.map(|f| f.holes).unwrap_or_default();
    out.report.phase_seconds.setup += setup;
    let t = &mut out.report.timings;
    (t.fill_holes, t.validate, t.self_crossing, t.bvh) = (
        timings.fill_holes,
        timings.validate,
        timings.self_crossing,
        timings.bvh,
    );
    let (mut deliver_seconds, quality_before) = (0.0, out.report.timings.quality);
    timed(&mut deliver_seconds, || deliver(&mut out, &frame, params));
    let r = &mut out.report;
    r.timings.deliver = deliver_seconds - (r.timings.quality - quality_before);
    r.phase_seconds.output += deliver_seconds;
    r.phase_seconds.total = clock::now() - start;
    r.timings.total = r.phase_seconds.total;
    Ok(out)
}

/// The surface a run works on: `mesh` with its holes filled when `params.fill_holes` asks (in
/// the user's coordinates, so the report's hole positions and areas are theirs), moved into the
/// working frame and validated, and the user feature edges in its vertex ids
/// ([`surface_feature_edges`]). `remesh` and `verify_remeshed` share it, so both see the same
/// G and the same edges.
#[allow(clippy::type_complexity)]
fn working_copy(
    mesh: &PolygonMesh,
    params: &Params,
    timings: &mut Timings,
) -> Result<
    (
        Option<crate::input::holes::Filled>,
        Frame,
        crate::input::Validated,
        Vec<crate::features::UserEdge>,
    ),
    Error,
> {
    let start = clock::now();
    let filled = if params.fill_holes {
        let opts = FillOptions {
            weld: params.weld,
            max_hole_edges: params.max_hole_edges,
        };
        timed(&mut timings.fill_holes, || fill_holes(mesh, &opts))?
    } else {
        None
    };
    let closed = filled.as_ref().map_or(mesh, |f| &f.mesh);
    if closed.positions.iter().all(|p| p.is_finite()) {
        if let Some(problem) = crate::input::coordinate_range(&closed.positions) {
            return Err(problem.into());
        }
    }
    let frame = crate::input::working_frame(closed);
    let work_mesh = crate::input::in_frame(closed, &frame);
    let opts = ValidateOptions { weld: params.weld };
    // With feature protection an open G is remeshed as it is: its boundary loops are
    // feature polylines (`input::validate::validate_open`).
    let validate = |m: &PolygonMesh, o: &ValidateOptions| match params.features {
        true => crate::input::validate::validate_open(m, None, o),
        false => validate(m, None, o),
    };
    let validated = match validate(&work_mesh, &opts) {
        Ok(v) => v,
        // The snap of the frame can merge points closer than a step (2^-32 of the diagonal):
        // an input that is bad as given gets the error the validator gives it (as `remesh
        // info` does).
        Err(snapped) => {
            let given = validate(closed, &opts).err();
            return Err(given
                .unwrap_or_else(|| InputError::Snapped(Box::new(snapped)))
                .into());
        }
    };
    timings.self_crossing = validated.self_crossing_seconds;
    timings.validate = clock::now() - start - timings.fill_holes - timings.self_crossing;
    if let Some(thin) = crate::input::thin_component(&validated.surface, params.size_floor) {
        return Err(thin.into());
    }
    let feature_edges = surface_feature_edges(&work_mesh, &validated, params)?;
    Ok((filled, frame, validated, feature_edges))
}

/// `params.feature_edges` (ids of the mesh as given; hole filling only appends vertices) in
/// the ids of the validated surface: through the exact welding validation did (on the same,
/// working-frame positions) and its dropping of unused vertices, each checked to be an edge of
/// the surface by the check `remesh info` runs (`features::user_edges_on`).
fn surface_feature_edges(
    mesh: &PolygonMesh,
    validated: &crate::input::Validated,
    params: &Params,
) -> Result<Vec<crate::features::UserEdge>, Error> {
    if params.feature_edges.is_empty() {
        return Ok(Vec::new());
    }
    let n = mesh.positions.len();
    let mut surface_id = vec![u32::MAX; n];
    for (s, &v) in validated.input_vertex.iter().enumerate() {
        surface_id[v as usize] = s as u32;
    }
    let welded = match params.weld {
        true => crate::input::weld::weld_exact(&mesh.positions).0,
        false => crate::input::weld::no_weld(n),
    };
    let representative: Vec<u32> = welded.iter().map(|&w| surface_id[w as usize]).collect();
    let surface = &validated.surface;
    crate::features::user_edges_on(
        &surface.triangles,
        surface.positions.len(),
        &representative,
        &params.feature_edges,
    )
    .map_err(Error::Feature)
}

/// `params` with its absolute lengths mapped into the working frame.
fn params_in_frame(params: &Params, frame: &Frame) -> Params {
    Params {
        max_radius: params.max_radius.map(|r| frame.length_to_work(r)),
        max_distance: params.max_distance.map(|d| frame.length_to_work(d)),
        ..params.clone()
    }
}

/// Maps the output and the report's positions back to the user's coordinates and measures the
/// shape figures on what is delivered (see [`remesh`]).
fn deliver(out: &mut Remeshed, frame: &Frame, params: &Params) {
    if frame.is_identity() {
        return;
    }
    if frame.rounds_back() {
        out.working_positions = Some(out.positions.clone());
    }
    for p in &mut out.positions {
        *p = frame.to_user(*p);
    }
    let back = |p: [f64; 3]| frame.to_user(DVec3::from_array(p)).to_array();
    let skipped = &mut out.report.skipped;
    skipped.example = skipped.example.map(back);
    for s in &mut skipped.left_bad_samples {
        s.position = back(s.position);
    }
    let density = &mut out.report.density;
    density.max_distance = density.max_distance.map(|d| frame.length_to_user(d));
    density.max_deviation = density.max_deviation.map(|d| frame.length_to_user(d));
    let mut shape_seconds = 0.0;
    timed(&mut shape_seconds, || remeasure_shape(out));
    out.report.timings.quality += shape_seconds;
    let r = &mut out.report;
    // With feature protection the bound holds away from the features only (the report's
    // `features`); triangles at them are measured in the working frame.
    let max_radius_edge = match &r.features {
        Some(f) => f.max_radius_edge_away,
        None => r.quality.max_radius_edge,
    };
    if r.converged
        && params.stop_after == Phase::Geometry
        && max_radius_edge > params.radius_edge_bound() * (1.0 + 1e-9)
    {
        r.converged = false;
        r.stop_reason = ROUNDED_OUTPUT.into();
    }
}

/// Replaces the report's shape figures (angles, radius-edge ratio, share below 30°) by those
/// of `out`'s positions as they now stand; the figures measured in the working frame only
/// (pole ratio, exemptions, Hausdorff estimate) stay.
fn remeasure_shape(out: &mut Remeshed) {
    let measured = quality(&out.positions, &out.triangles);
    let q = &mut out.report.quality;
    q.min_angle_deg = measured.min_angle_deg;
    q.max_angle_deg = measured.max_angle_deg;
    q.mean_min_angle_deg = measured.mean_min_angle_deg;
    q.max_radius_edge = measured.max_radius_edge;
    q.below30_fraction = measured.below30_fraction;
}

/// Checks a result of [`remesh`] on `mesh` with `params` against the guarantees of the
/// refinement ([`crate::refine::verify::verify`]): the input is validated again the same way,
/// in the same working frame, and the output is compared with the restricted triangulation
/// recomputed from scratch. `Err` names the first check that fails. Meant for tests and for
/// users who want proof of a result.
///
/// The report's shape figures are checked on the output as delivered. The other checks run in
/// the working frame, on [`Remeshed::working_positions`] (the delivered positions must be
/// exactly their image by the way back, see [`remesh`] for what that guarantees), or, for the
/// identity frame, on the delivered positions themselves, with the report's lengths
/// (`density.maxDistance`, `density.maxDeviation`, in the user's units) mapped into it.
pub fn verify_remeshed(mesh: &PolygonMesh, params: &Params, out: &Remeshed) -> Result<(), String> {
    let (_, frame, validated, feature_edges) = working_copy(mesh, params, &mut Timings::default())
        .map_err(|e| format!("the input does not validate: {e}"))?;
    let oracle = SurfaceOracle::new(validated.surface);
    let delivered = quality(&out.positions, &out.triangles);
    let rq = &out.report.quality;
    if (rq.min_angle_deg, rq.max_radius_edge, rq.below30_fraction)
        != (
            delivered.min_angle_deg,
            delivered.max_radius_edge,
            delivered.below30_fraction,
        )
    {
        return Err(format!(
            "the report's quality {rq:?} is not the delivered output's {delivered:?}"
        ));
    }
    let mut work = out.clone();
    match &out.working_positions {
        Some(w) => {
            if w.len() != out.positions.len() {
                return Err(format!(
                    "{} working positions for {} output vertices",
                    w.len(),
                    out.positions.len()
                ));
            }
            if let Some(v) = (0..w.len()).find(|&v| frame.to_user(w[v]) != out.positions[v]) {
                return Err(format!(
                    "output vertex {v} at {} is not its working position {} mapped back",
                    out.positions[v], w[v]
                ));
            }
            work.positions.clone_from(w);
        }
        None if frame.rounds_back() => {
            return Err("the frame rounds the output, but no working positions are kept".into())
        }
        None => {
            for p in &mut work.positions {
                *p = frame.to_work(*p);
            }
        }
    }
    remeasure_shape(&mut work);
    // The report's lengths are the user's (`deliver`); the checks compare them with lengths
    // measured in the working frame, where the run's bound was (a model whose diagonal is not
    // 1 was held to a bound `diagonal` times too loose or too tight before).
    let density = &mut work.report.density;
    density.max_distance = density.max_distance.map(|d| frame.length_to_work(d));
    density.max_deviation = density.max_deviation.map(|d| frame.length_to_work(d));
    let work_params = Params {
        feature_edges,
        ..params_in_frame(params, &frame)
    };
    refine::verify::verify(&oracle, &work_params, &work)
}
