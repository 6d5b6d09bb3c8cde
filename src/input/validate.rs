//! Input validation: from a polygon mesh as read to the closed, oriented triangle mesh
//! [`Surface`] the remesher needs, or a typed [`InputError`] that says what is wrong and where.
//!
//! The checks run once, here at the boundary, in the order of `input::check`; the first
//! problem found is returned (`input::inspect` reports all of them instead). Exactly
//! coincident vertices are welded first unless [`ValidateOptions::weld`] is off; vertices no
//! face uses are dropped; polygons are triangulated (`input::triangulate`); each component
//! is oriented consistently and then outward (`input::orient`). Last, what the remesher
//! cannot take although it is a closed oriented manifold: flat or too thin components and
//! self-intersections (`input::crossing`); see `input::check` for the order and tolerances.

use super::check::{check, Checked, Mode};
use super::input_error::InputError;
use super::PolygonMesh;
use crate::surface::Surface;

/// Choices of validation.
#[derive(Clone, Debug)]
pub struct ValidateOptions {
    /// Merge exactly coincident vertices before checking (default true): texture seams make
    /// exporters repeat vertices, which would otherwise read as boundary edges.
    pub weld: bool,
}

impl Default for ValidateOptions {
    fn default() -> Self {
        ValidateOptions { weld: true }
    }
}

/// A validated input and what validation changed to get it.
#[derive(Clone, Debug)]
pub struct Validated {
    /// Closed, oriented (positive volume per component), triangulated.
    pub surface: Surface,
    /// Exactly coincident vertices merged into an earlier one.
    pub welded_vertices: usize,
    /// Faces dropped because welding merged their corners to fewer than three (zero-area
    /// slivers between copies of one point; see `input::check`).
    pub collapsed_faces: usize,
    /// Vertices no face uses (dropped).
    pub unused_vertices: usize,
    /// Input faces whose orientation was reversed.
    pub reoriented_faces: usize,
    /// Components in which some face was reversed.
    pub reoriented_components: usize,
    /// For each vertex of `surface`, the 0-based input vertex it came from.
    pub input_vertex: Vec<u32>,
    /// Seconds the self-intersection check took (`input::crossing`; part of the run's
    /// timings).
    pub self_crossing_seconds: f64,
}

/// Checks `mesh` and builds its [`Surface`], or returns the first problem found.
/// `face_lines[f]` is the OBJ line of face `f`, used in messages when given.
pub fn validate(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    opts: &ValidateOptions,
) -> Result<Validated, InputError> {
    validate_checked(
        mesh,
        check(mesh, face_lines, opts, Mode::FirstProblem, false),
    )
}

/// As [`validate`], but an open G (boundary edges, each used by one triangle) is accepted:
/// every other check is the same (manifold edges and vertices, orientable, not flat, no
/// self-intersection). Feature protection keeps G's boundary loops as feature polylines
/// (`features::detect`), so the remesher takes an open surface only with features on.
/// The surface's `edge_triangles` then hold `u32::MAX` as the second triangle of a
/// boundary edge.
pub fn validate_open(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    opts: &ValidateOptions,
) -> Result<Validated, InputError> {
    validate_checked(
        mesh,
        check(mesh, face_lines, opts, Mode::FirstProblem, true),
    )
}

fn validate_checked(mesh: &PolygonMesh, mut checked: Checked) -> Result<Validated, InputError> {
    if !checked.problems.is_empty() {
        return Err(checked.problems.swap_remove(0));
    }
    Ok(build(mesh, checked))
}

/// Renumbers the used vertices densely (in input order) and builds the surface.
fn build(mesh: &PolygonMesh, checked: Checked) -> Validated {
    let mut new_id = vec![u32::MAX; mesh.positions.len()];
    let mut positions = Vec::new();
    let mut input_vertex = Vec::new();
    for (v, _) in checked.used.iter().enumerate().filter(|(_, &used)| used) {
        new_id[v] = positions.len() as u32;
        positions.push(mesh.positions[v]);
        input_vertex.push(v as u32);
    }
    let triangles = checked
        .triangles
        .iter()
        .map(|tri| tri.map(|v| new_id[v as usize]))
        .collect();
    let surface = Surface::from_oriented_triangles(
        positions,
        triangles,
        checked.triangle_polygon,
        mesh.face_count(),
    );
    Validated {
        surface,
        welded_vertices: checked.welded,
        collapsed_faces: checked.collapsed,
        unused_vertices: checked.unused,
        reoriented_faces: checked.reoriented_faces,
        reoriented_components: checked.reoriented_components,
        input_vertex,
        self_crossing_seconds: checked.crossing_seconds,
    }
}
