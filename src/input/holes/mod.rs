//! Hole filling: closing every boundary loop of an open mesh with a patch that blends into the
//! surface, after P. Liepa, *Filling Holes in Meshes*, Eurographics Symposium on Geometry
//! Processing (SGP) 2003.
//!
//! Scanned models are open (the Stanford bunny as scanned has 5 holes, 223 boundary edges);
//! the remesher needs a closed surface. [`fill_holes`] runs before validation and returns a
//! polygon mesh with the patches appended, which then goes through the normal validation
//! (`input::validate`) like any other input. Each hole goes through Liepa's three steps:
//!
//! 1. [`loops`]: the boundary loops, walked from the boundary edges of the welded, oriented
//!    triangles (`input::check`). A loop must be simple (each vertex once, `HoleNotSimple`) and
//!    not longer than [`HOLE_EDGES_LIMIT`] or the caller's `max_hole_edges` (`HoleTooLarge`).
//! 2. [`triangulate`]: a minimum-weight triangulation of the loop by dynamic programming
//!    (Liepa §3, after Barequet–Sharir), O(n³) time and O(n²) memory, with the weight
//!    (largest dihedral angle, then total area) compared lexicographically. Triangles of zero
//!    area and diagonals that are already edges of the mesh are excluded; a loop with no
//!    admissible triangulation is `HoleNoPatch`.
//! 3. [`refine`]: the patch is refined until its triangles match the density of the
//!    surrounding mesh (Liepa §4: a triangle is split at its centroid when the centroid is
//!    farther than `σ/√2` from each corner, σ the local edge length), with Delaunay edge
//!    swaps after each round; then [`fair`]: the new vertices are moved so that the
//!    bi-Laplacian (thin-plate energy, scale-dependent umbrella operator) vanishes on them,
//!    with the boundary and its first ring of mesh vertices fixed, solved by conjugate
//!    gradients with a work bound.
//!
//! A component that the patches would close into a sheet enclosing no volume (a flat disc,
//! a single triangle) is `HoleEnclosesNothing`. A closed input is returned unchanged (`None`).
//! Combinatorial decisions (which loop, which triangulation, which swap) never change the
//! mesh outside the holes; the patch then meets the normal validation checks.

pub mod fair;
mod hole_error;
pub mod loops;
pub mod refine;
pub mod triangulate;

pub use hole_error::HoleError;

use super::check::{check, Mode};
use super::input_error::InputError;
use super::validate::ValidateOptions;
use super::PolygonMesh;
use crate::geom::DVec3;
use serde::Serialize;

/// Longest hole filled (boundary edges), whatever `max_hole_edges` says: the triangulation is
/// O(n³) (a 1000-edge hole takes seconds).
pub const HOLE_EDGES_LIMIT: usize = 1000;

/// Choices of hole filling.
#[derive(Clone, Debug, Default)]
pub struct FillOptions {
    /// Weld exactly coincident vertices first (as validation does).
    pub weld: bool,
    /// Refuse holes with more boundary edges than this (`HoleTooLarge`); at most
    /// [`HOLE_EDGES_LIMIT`].
    pub max_hole_edges: Option<usize>,
}

/// What was done to one hole (JSON field names are camelCase and stable).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct HoleFilled {
    /// Boundary edges of the hole.
    pub boundary_edges: usize,
    /// The centroid of the hole's boundary vertices.
    pub position: [f64; 3],
    /// Area of the patch.
    pub area: f64,
    /// Vertices added inside the hole by refinement.
    pub added_vertices: usize,
    /// Triangles of the patch.
    pub added_triangles: usize,
    /// Largest angle (degrees) between the normals of two triangles across an edge of the
    /// patch, its boundary edges included (0 = flat continuation).
    pub max_dihedral_deg: f64,
    /// Whether the fairing solve reached its tolerance within its work bound (when false the
    /// patch is closed and valid but less smooth).
    pub fairing_converged: bool,
}

/// The input with its holes closed.
#[derive(Clone, Debug)]
pub struct Filled {
    /// The input's vertices and faces, then the new vertices and the patch triangles.
    pub mesh: PolygonMesh,
    /// One entry per hole, in the order of the loops' first boundary edge.
    pub holes: Vec<HoleFilled>,
}

/// Closes every boundary loop of `mesh` (see the module docs). `Ok(None)` when the mesh has no
/// boundary edges (nothing to fill: the input stays exactly as it is). When the mesh has
/// problems other than holes (a non-manifold edge, a zero-area face, ...), the first of them
/// is returned, as validation would.
pub fn fill_holes(mesh: &PolygonMesh, opts: &FillOptions) -> Result<Option<Filled>, InputError> {
    let checked = check(
        mesh,
        None,
        &ValidateOptions { weld: opts.weld },
        Mode::AllProblems,
        false,
    );
    if checked.topology.boundary_edges.is_empty() {
        return Ok(None);
    }
    let limit = opts
        .max_hole_edges
        .unwrap_or(HOLE_EDGES_LIMIT)
        .min(HOLE_EDGES_LIMIT);
    // A non-simple loop also shows as a non-manifold vertex: name it as the hole problem.
    let holes = loops::boundary_loops(&mesh.positions, &checked.triangles, &checked.topology)?;
    // Crossings of the open mesh are left to the validation of the closed one, which finds
    // them again (with those of the patches), so that the holes' own problems come first.
    let after_filling = ["BoundaryEdges", "SelfIntersection", "TooManyOverlaps"];
    if let Some(other) = checked
        .problems
        .into_iter()
        .find(|p| !after_filling.contains(&p.code()))
    {
        return Err(other);
    }
    for hole in &holes {
        if hole.vertices.len() > limit {
            return Err(HoleError::TooLarge {
                edges: hole.vertices.len(),
                limit,
                position: loops::centroid(&mesh.positions, &hole.vertices).to_array(),
            }
            .into());
        }
    }
    let mut positions = mesh.positions.clone();
    let mut patches = Vec::with_capacity(holes.len());
    let rings = fair::MeshRings::of(&checked.topology, &positions, &holes);
    for hole in &holes {
        patches.push(fill_one(&mut positions, hole, &checked.topology, &rings)?);
    }
    loops::check_encloses_something(
        &positions,
        &checked.triangles,
        &checked.topology,
        &holes,
        &patches,
    )?;
    let mut out = PolygonMesh {
        positions,
        face_indices: mesh.face_indices.clone(),
        face_sizes: mesh.face_sizes.clone(),
    };
    let mut report = Vec::with_capacity(holes.len());
    for (patch, filled) in patches {
        for tri in &patch {
            out.face_indices.extend_from_slice(tri);
            out.face_sizes.push(3);
        }
        report.push(filled);
    }
    Ok(Some(Filled {
        mesh: out,
        holes: report,
    }))
}

/// Triangulates, refines and fairs one hole; appends its new vertices to `positions`.
fn fill_one(
    positions: &mut Vec<DVec3>,
    hole: &loops::Hole,
    topology: &super::topology::Topology,
    rings: &fair::MeshRings,
) -> Result<(Vec<[u32; 3]>, HoleFilled), InputError> {
    let n = hole.vertices.len();
    let position = loops::centroid(positions, &hole.vertices);
    let corners: Vec<DVec3> = hole
        .vertices
        .iter()
        .map(|&v| positions[v as usize])
        .collect();
    let outside: Vec<Option<DVec3>> = hole
        .outside
        .iter()
        .map(|&o| Some(positions[o as usize]))
        .collect();
    let is_mesh_edge = |i: usize, k: usize| {
        let (a, b) = (hole.vertices[i], hole.vertices[k]);
        topology.edges.binary_search(&[a.min(b), a.max(b)]).is_ok()
    };
    let best = triangulate::min_weight_triangulation(
        &corners,
        &outside,
        &is_mesh_edge,
        triangulate::Objective::AngleThenArea,
    )
    .ok_or(HoleError::NoPatch {
        edges: n,
        position: position.to_array(),
    })?;
    let triangles: Vec<[u32; 3]> = best
        .triangles
        .iter()
        .map(|t| t.map(|i| hole.vertices[i]))
        .collect();
    let base = positions.len() as u32;
    let mut patch = refine::Patch::new(std::mem::take(positions), triangles, hole, topology, rings);
    patch.refine();
    let refine::Patch {
        triangles,
        positions: refined,
        ..
    } = patch;
    *positions = refined;
    let fairing_converged = fair::fair(positions, &triangles, base, hole, rings);
    let corners_of = |t: &[u32; 3]| t.map(|v| positions[v as usize]);
    let area = triangles
        .iter()
        .map(|t| {
            let [a, b, c] = corners_of(t);
            0.5 * (b - a).cross(c - a).length()
        })
        .sum();
    let max_dihedral = loops::max_dihedral_deg(positions, &triangles, hole);
    Ok((
        triangles.clone(),
        HoleFilled {
            boundary_edges: n,
            position: position.to_array(),
            area,
            added_vertices: positions.len() - base as usize,
            added_triangles: triangles.len(),
            max_dihedral_deg: max_dihedral,
            fairing_converged,
        },
    ))
}

/// Holes `inspect` sees: the number of boundary loops, and whether `fill_holes` would take
/// them (every loop simple and within [`HOLE_EDGES_LIMIT`], and no other problem). The patch
/// itself is not computed, so a rare `HoleNoPatch` or `HoleEnclosesNothing` is not foreseen.
pub(crate) fn would_close(checked: &super::check::Checked, positions: &[DVec3]) -> bool {
    let only_holes = !checked.problems.is_empty()
        && checked.problems.iter().all(|p| p.code() == "BoundaryEdges");
    only_holes
        && loops::boundary_loops(positions, &checked.triangles, &checked.topology)
            .is_ok_and(|holes| holes.iter().all(|h| h.vertices.len() <= HOLE_EDGES_LIMIT))
}
