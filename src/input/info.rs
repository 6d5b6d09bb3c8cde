//! `inspect`: everything `remesh info` reports about a polygon mesh, remeshable or not.
//!
//! The figures come from the same checks as `validate` (`input::check`), run to the end
//! instead of stopping at the first problem. Topology is that of the triangulated faces that
//! survive the face checks (faces with an index out of range or fewer than three distinct
//! vertices are left out; zero-area faces stay in): per component `χ = V - E + F` and
//! `genus = (2 - χ - b) / 2` with `b` its boundary loops (the genus of the closed surface
//! obtained by capping the holes; a half-integer or negative value means the component is not
//! a manifold surface). Totals are sums over components, except `eulerCharacteristic`, which
//! counts each vertex once even when components share it.

use super::check::{check, thin_component_checked, Checked, Mode, DEFAULT_SIZE_FLOOR};
use super::input_error::InputError;
use super::validate::ValidateOptions;
use super::PolygonMesh;
use crate::geom::Aabb;
use serde::Serialize;
use std::collections::BTreeMap;

/// What `remesh info` prints; field names (camelCase in JSON) are stable.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct MeshInfo {
    /// Vertices as read.
    pub vertices: usize,
    /// Vertices the triangulated surface uses (after welding).
    pub surface_vertices: usize,
    /// Faces (polygons) as read.
    pub polygons: usize,
    /// Triangles after triangulating the usable polygons.
    pub triangles: usize,
    /// Number of polygons of each size (JSON: object with the sizes as keys).
    pub polygon_sizes: BTreeMap<u32, usize>,
    /// Connected components (linked through shared edges).
    pub components: usize,
    /// `V - E + F` of the triangulated surface.
    pub euler_characteristic: i64,
    /// Sum of the components' genera.
    pub genus: f64,
    /// Figures of each component, in order of their first face.
    pub per_component: Vec<ComponentInfo>,
    /// Bounding box of the finite input vertices (`None` when there is none).
    pub bbox: Option<BoxInfo>,
    /// Length of the bounding box diagonal (0 without a box).
    pub diagonal: f64,
    /// Exactly coincident vertices merged (0 with welding off).
    pub welded_vertices: usize,
    /// Faces dropped because welding merged their corners.
    pub collapsed_faces: usize,
    /// Vertices no usable face uses.
    pub unused_vertices: usize,
    /// Faces whose orientation was reversed to make components consistent and outward.
    pub reoriented_faces: usize,
    /// Components in which some face was reversed.
    pub reoriented_components: usize,
    /// No boundary edges (and at least one face).
    pub closed: bool,
    /// No non-manifold edges or vertices.
    pub manifold: bool,
    /// Edges used by one triangle.
    pub boundary_edges: usize,
    /// Loops the boundary edges form.
    pub boundary_loops: usize,
    /// Edges used by three or more triangles.
    pub non_manifold_edges: usize,
    /// Vertices whose triangles form more than one fan.
    pub non_manifold_vertices: usize,
    /// True when `validate` accepts the mesh (no problems).
    pub remeshable: bool,
    /// Holes: boundary loops (the same as `boundary_loops`).
    pub holes: usize,
    /// True when the mesh is open and `--fill-holes` (`fillHoles`) would take it: holes are
    /// its only problem, each a simple loop of at most 1000 edges (see `input::holes`; the
    /// patches themselves are not computed here).
    pub fill_holes_would_close: bool,
    /// True when the mesh is open and its boundary is its only problem: feature protection
    /// (`--features` / `features: 'auto'`) remeshes it as it is, its boundary loops kept.
    pub remeshable_with_features: bool,
    /// Every problem found, one per kind, in validation order.
    pub problems: Vec<Problem>,
    /// For a remeshable mesh, what would still refuse a run at the default parameters: a
    /// `ThinComponent` at the default size floor (`remesh` checks it with the run's floor).
    pub warnings: Vec<Problem>,
}

/// Figures of one connected component.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ComponentInfo {
    /// Vertices of its triangles.
    pub vertices: usize,
    /// Edges of its triangles.
    pub edges: usize,
    /// Its triangles.
    pub triangles: usize,
    /// Its boundary loops.
    pub boundary_loops: usize,
    /// `V - E + F`.
    pub euler: i64,
    /// `(2 - euler - boundary_loops) / 2`.
    pub genus: f64,
    /// True when the component is a manifold orientable surface (no non-manifold edge or
    /// vertex in it, orientable), the only case where `genus` is a genus; the text report
    /// prints `—` otherwise. Not in the JSON, whose `genus` stays the formula's value.
    #[serde(skip)]
    pub genus_defined: bool,
}

/// An axis-aligned box as two corners.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BoxInfo {
    /// Lower corner `[x, y, z]`.
    pub min: [f64; 3],
    /// Upper corner `[x, y, z]`.
    pub max: [f64; 3],
}

/// One problem: the stable `InputError::code()` and the message.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Problem {
    /// Stable code, e.g. `"BoundaryEdges"`.
    pub code: String,
    /// What and where, e.g. `"open surface: 42 boundary edges in 4 loops, ..."`.
    pub message: String,
}

/// Describes `mesh` (see the module docs); never fails.
pub fn inspect(mesh: &PolygonMesh, face_lines: Option<&[u32]>, opts: &ValidateOptions) -> MeshInfo {
    inspect_with(mesh, face_lines, opts, |_, _| ()).0
}

/// [`inspect`], and `then` run on what the checks kept: the triangles of the usable faces
/// (welded to representative input ids) and their topology, for figures computed elsewhere
/// (`crate::features`) without running the checks twice.
pub(crate) fn inspect_with<T>(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    opts: &ValidateOptions,
    then: impl FnOnce(&[[u32; 3]], &super::topology::Topology) -> T,
) -> (MeshInfo, T) {
    let checked = check(mesh, face_lines, opts, Mode::AllProblems, false);
    let extra = then(&checked.triangles, &checked.topology);
    let mut info = describe(mesh, &checked);
    if checked.problems.is_empty() {
        // What a run validates: the mesh in its working frame (`api::remesh` refuses with
        // this when the mesh passes as given).
        let frame = super::working_frame(mesh);
        // (Through `validate`, not a second call of `check` here: the package's size.)
        let snapped = super::validate(&super::in_frame(mesh, &frame), face_lines, opts);
        if let Err(e) = snapped {
            let e = InputError::Snapped(Box::new(e));
            info.remeshable = false;
            info.problems.push(Problem {
                code: e.code().to_string(),
                message: e.to_string(),
            });
            return (info, extra);
        }
        let thin = thin_component_checked(mesh, face_lines, &checked, DEFAULT_SIZE_FLOOR);
        info.warnings.extend(thin.map(|p| Problem {
            code: p.code().to_string(),
            message: p.to_string(),
        }));
    }
    (info, extra)
}

/// The figures of [`MeshInfo`] from the checks' result.
fn describe(mesh: &PolygonMesh, checked: &Checked) -> MeshInfo {
    let per_component = component_figures(checked);
    let surface_vertices = count_used(&checked.triangles, mesh.positions.len());
    let topo = &checked.topology;
    let euler = surface_vertices as i64 - topo.edges.len() as i64 + checked.triangles.len() as i64;
    let bbox = Aabb::from_points(mesh.positions.iter().copied().filter(|p| p.is_finite()));
    let fillable = super::holes::would_close(checked, &mesh.positions);
    MeshInfo {
        vertices: mesh.positions.len(),
        surface_vertices,
        polygons: mesh.face_count(),
        triangles: checked.triangles.len(),
        polygon_sizes: checked.polygon_sizes.clone(),
        components: topo.component_count,
        euler_characteristic: euler,
        genus: per_component.iter().map(|c| c.genus).sum(),
        per_component,
        bbox: (!bbox.is_empty()).then(|| BoxInfo {
            min: bbox.min.to_array(),
            max: bbox.max.to_array(),
        }),
        diagonal: bbox.diagonal(),
        welded_vertices: checked.welded,
        collapsed_faces: checked.collapsed,
        unused_vertices: checked.unused,
        reoriented_faces: checked.reoriented_faces,
        reoriented_components: checked.reoriented_components,
        closed: topo.boundary_edges.is_empty() && !checked.triangles.is_empty(),
        manifold: topo.nonmanifold_edges.is_empty() && topo.nonmanifold_vertices.is_empty(),
        boundary_edges: topo.boundary_edges.len(),
        boundary_loops: topo.loop_count,
        non_manifold_edges: topo.nonmanifold_edges.len(),
        non_manifold_vertices: topo.nonmanifold_vertices.len(),
        remeshable: checked.problems.is_empty(),
        holes: topo.loop_count,
        fill_holes_would_close: fillable,
        remeshable_with_features: !checked.problems.is_empty()
            && checked.problems.iter().all(|p| p.code() == "BoundaryEdges"),
        warnings: Vec::new(),
        problems: checked
            .problems
            .iter()
            .map(|p| Problem {
                code: p.code().to_string(),
                message: p.message_knowing_fillable(fillable),
            })
            .collect(),
    }
}

fn count_used(triangles: &[[u32; 3]], vertex_count: usize) -> usize {
    let mut used = vec![false; vertex_count];
    triangles
        .iter()
        .flatten()
        .for_each(|&v| used[v as usize] = true);
    used.iter().filter(|&&u| u).count()
}

/// Vertices, edges, triangles and loops counted per component.
fn component_figures(checked: &Checked) -> Vec<ComponentInfo> {
    let topo = &checked.topology;
    let component_of_use = |e: usize| topo.triangle_component[topo.uses_of(e)[0].triangle as usize];
    let mut figures = vec![[0usize; 4]; topo.component_count]; // V, E, F, loops
    for &c in &topo.triangle_component {
        figures[c as usize][2] += 1;
    }
    for e in 0..topo.edges.len() {
        figures[component_of_use(e) as usize][1] += 1;
    }
    // A vertex shared by two components (they touch at a point) counts in both.
    let mut vertex_component: Vec<(u32, u32)> = checked
        .triangles
        .iter()
        .zip(&topo.triangle_component)
        .flat_map(|(tri, &c)| tri.map(|v| (c, v)))
        .collect();
    vertex_component.sort_unstable();
    vertex_component.dedup();
    for &(c, _) in &vertex_component {
        figures[c as usize][0] += 1;
    }
    let mut loop_component = vec![u32::MAX; topo.loop_count];
    for (i, &e) in topo.boundary_edges.iter().enumerate() {
        loop_component[topo.boundary_edge_loop[i] as usize] = component_of_use(e as usize);
    }
    for &c in &loop_component {
        figures[c as usize][3] += 1;
    }
    let defined = genus_defined(checked, &vertex_component);
    figures
        .iter()
        .zip(defined)
        .map(|(&[v, e, f, loops], genus_defined)| {
            let euler = v as i64 - e as i64 + f as i64;
            ComponentInfo {
                vertices: v,
                edges: e,
                triangles: f,
                boundary_loops: loops,
                euler,
                genus: (2 - euler - loops as i64) as f64 / 2.0,
                genus_defined,
            }
        })
        .collect()
}

/// Per component: no non-manifold edge or vertex in it and not non-orientable (when more than
/// one component is non-orientable, only the first is named, so then none counts as defined).
fn genus_defined(checked: &Checked, vertex_component: &[(u32, u32)]) -> Vec<bool> {
    let topo = &checked.topology;
    let mut defined = vec![true; topo.component_count];
    for &e in &topo.nonmanifold_edges {
        for u in topo.uses_of(e as usize) {
            defined[topo.triangle_component[u.triangle as usize] as usize] = false;
        }
    }
    let bad: std::collections::HashSet<u32> =
        topo.nonmanifold_vertices.iter().map(|&(v, _)| v).collect();
    for &(c, v) in vertex_component {
        if bad.contains(&v) {
            defined[c as usize] = false;
        }
    }
    for p in &checked.problems {
        if let InputError::NonOrientable {
            component, count, ..
        } = p
        {
            match count {
                1 => defined[component - 1] = false,
                _ => defined.iter_mut().for_each(|d| *d = false),
            }
        }
    }
    defined
}
