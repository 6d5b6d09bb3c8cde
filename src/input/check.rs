//! The checks of input validation, in their fixed order, shared by `validate` (which stops at
//! the first problem) and `inspect` (which goes on and reports every problem).
//!
//! Order: face buffer layout, empty mesh, non-finite coordinates, (welding), per face: index
//! out of range, fewer than 3 distinct vertices, zero area; (triangulation), non-manifold
//! edges, non-manifold vertices, boundary edges (unless an open G is allowed: `validate_open`,
//! for feature protection), non-orientable components; (orientation);
//! flat components (all vertices in one plane, exact `orient3d`), self-intersections
//! (`input::crossing`). Coordinate range (beyond ±1e40, or a model under 1e-40 across) is
//! checked with finiteness.
//! Faces with an index out of range or too few vertices are left out of everything after
//! the face checks; zero-area faces stay in (they still link their neighbours).
//!
//! Faces that welding collapses: a face with three or more distinct vertices as given that
//! has fewer than three after welding is a sliver between copies of one point (marching
//! cubes emits these where the surface passes through a grid point; `two_spheres.obj` has 32).
//! It has zero area and covers no point of G that its neighbours do not, so it is dropped and
//! counted (`Checked::collapsed`) rather than refused. Faces with fewer than three distinct
//! vertices as given are `TooFewVertices`.
//!
//! Zero area: a polygon's area is half the length of its Newell normal `N`; the polygon is
//! taken to have zero area when `|N| <= 1e-12 · L²`, `L` its longest side. For a triangle
//! this means a height below about `1e-12` of its longest side: exactly collinear corners and
//! rounding-level slivers, far below anything a mesher or scanner produces on purpose (the
//! skinniest marching-cubes triangles of the test meshes are many orders of magnitude above).

use super::crossing::{find_crossings, Budget};
use super::input_error::{
    FacePlace, InputError, RangeKind, COORDINATE_LIMIT, EXTENT_LIMIT, TINY_RELATIVE,
};
use super::orient::{orient, Orientation};
use super::topology::Topology;
use super::triangulate::{newell_normal, triangulate_polygon};
use super::validate::ValidateOptions;
use super::weld::{no_weld, weld_exact};
use super::PolygonMesh;
use crate::geom::predicates::{orient2d, orient3d, Sign};
use crate::geom::{Aabb, DVec3};
use std::collections::BTreeMap;

/// Relative threshold of the zero-area test (see the module docs).
pub const ZERO_AREA_RELATIVE: f64 = 1e-12;

/// Whether to stop at the first problem.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    FirstProblem,
    AllProblems,
}

/// Everything the checks computed. Vertex ids are input ids; welded vertices are replaced by
/// their representative (the first vertex at the same position).
#[derive(Default)]
pub(crate) struct Checked {
    pub problems: Vec<InputError>,
    pub welded: usize,
    /// Faces dropped because welding merged their corners (see the module docs).
    pub collapsed: usize,
    /// Representatives that no kept face uses.
    pub unused: usize,
    /// Whether each input vertex is a representative used by a kept face.
    pub used: Vec<bool>,
    /// Histogram of face sizes as given.
    pub polygon_sizes: BTreeMap<u32, usize>,
    /// Triangles of the kept faces, flipped as orientation decided (when it ran).
    pub triangles: Vec<[u32; 3]>,
    pub triangle_polygon: Vec<u32>,
    pub topology: Topology,
    pub reoriented_faces: usize,
    pub reoriented_components: usize,
    /// Seconds spent in the self-intersection check.
    pub crossing_seconds: f64,
}

struct Context<'a> {
    mesh: &'a PolygonMesh,
    face_lines: Option<&'a [u32]>,
    mode: Mode,
    /// Boundary edges are accepted (an open G for feature protection, `validate_open`).
    open: bool,
}

impl Context<'_> {
    fn place(&self, face: usize) -> FacePlace {
        let line = self.face_lines.and_then(|l| l.get(face).copied());
        FacePlace {
            face: face + 1,
            line,
        }
    }

    fn stop(&self, checked: &Checked) -> bool {
        self.mode == Mode::FirstProblem && !checked.problems.is_empty()
    }
}

/// Runs the checks (see the module docs).
pub(crate) fn check(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    opts: &ValidateOptions,
    mode: Mode,
    open: bool,
) -> Checked {
    let cx = Context {
        mesh,
        face_lines,
        mode,
        open,
    };
    let mut checked = Checked::default();
    check_buffers(&cx, &mut checked);
    if cx.stop(&checked) {
        return checked;
    }
    let representative = if opts.weld {
        let (map, welded) = weld_exact(&mesh.positions);
        checked.welded = welded;
        map
    } else {
        no_weld(mesh.positions.len())
    };
    check_faces(&cx, &representative, &mut checked);
    if cx.stop(&checked) {
        return checked;
    }
    checked.topology = Topology::of(&checked.triangles, mesh.positions.len());
    check_topology(&cx, &mut checked);
    if cx.stop(&checked) {
        return checked;
    }
    let orientation = orient(&mesh.positions, &checked.triangles, &checked.topology);
    apply_orientation(&cx, orientation, &mut checked);
    if cx.stop(&checked) {
        return checked;
    }
    if checked.problems.is_empty() {
        // Only a closed, oriented surface bounds a volume to speak of.
        check_flat_components(&cx, &mut checked);
    }
    if cx.stop(&checked) {
        return checked;
    }
    let start = crate::clock::now();
    check_crossings(&cx, &mut checked);
    checked.crossing_seconds = crate::clock::now() - start;
    checked
}

/// Components that bound no volume the remesher can see: all vertices in one plane (exact
/// `orient3d`), like the pillow `f 1 2 3` / `f 1 3 2`, or within [`THIN_RELATIVE`] of the
/// model's diagonal of a plane. A Delaunay tetrahedralization of samples on such a component
/// is flat (the refiner refuses samples within `1e-9` of the diagonal of each other), so no
/// Voronoi edge crosses it and refinement cannot start. The width is that of the narrower slab
/// of [`component_width`] (around a farthest-point triangle's plane, or normal to the
/// component's largest triangle): an upper bound on the component's width, so only truly thin
/// components are refused.
fn check_flat_components(cx: &Context, checked: &mut Checked) {
    let positions = &cx.mesh.positions;
    let topo = &checked.topology;
    let ComponentVertices {
        first,
        vertices,
        largest,
    } = component_vertices(
        &checked.triangles,
        &topo.triangle_component,
        topo.component_count,
        positions,
    );
    let diagonal = Aabb::from_points(
        checked
            .triangles
            .iter()
            .flatten()
            .map(|&v| positions[v as usize]),
    )
    .diagonal();
    let mut degenerate = (0..topo.component_count)
        .filter(|&c| first[c] != u32::MAX)
        .filter_map(|c| {
            let pts: Vec<DVec3> = vertices[c].iter().map(|&v| positions[v as usize]).collect();
            let width = component_width(&pts, largest[c]);
            (width <= THIN_RELATIVE * diagonal).then_some((c, width))
        });
    if let Some((c, width)) = degenerate.next() {
        let polygon = checked.triangle_polygon[first[c] as usize] as usize;
        checked.problems.push(InputError::DegenerateComponent {
            component: c + 1,
            at: cx.place(polygon),
            width,
            count: 1 + degenerate.count(),
        });
    }
}

/// `ThinComponent` for the first closed component of `surface` that lies within `size_floor`
/// of its diagonal of a plane (the slab of [`component_width`], an upper bound on its width):
/// the refinement leaves elements below `size_floor` of the diagonal bad, and separating the
/// two sides of such a component needs elements about as small as its width, so a run on it
/// cannot converge (measured on a 1 × 1 × t box: it converges at a floor of 0.99 of its
/// width, not at 1.13). `api::remesh` asks this with the run's size floor.
pub(crate) fn thin_component(
    surface: &crate::surface::Surface,
    size_floor: f64,
) -> Option<InputError> {
    thin_component_among(
        &surface.positions,
        &surface.triangles,
        &surface.triangle_component,
        surface.component_count,
        size_floor,
        |t| FacePlace {
            face: surface.triangle_polygon[t] as usize + 1,
            line: None,
        },
    )
}

/// [`thin_component`] on the result of the checks of a valid mesh (for `remesh info`, which
/// names the face's line).
pub(crate) fn thin_component_checked(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    checked: &Checked,
    size_floor: f64,
) -> Option<InputError> {
    thin_component_among(
        &mesh.positions,
        &checked.triangles,
        &checked.topology.triangle_component,
        checked.topology.component_count,
        size_floor,
        |t| {
            let face = checked.triangle_polygon[t] as usize;
            FacePlace {
                face: face + 1,
                line: face_lines.and_then(|l| l.get(face).copied()),
            }
        },
    )
}

fn thin_component_among(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    component: &[u32],
    count: usize,
    size_floor: f64,
    place: impl Fn(usize) -> FacePlace,
) -> Option<InputError> {
    let ComponentVertices {
        first,
        vertices,
        largest,
    } = component_vertices(triangles, component, count, positions);
    let diagonal =
        Aabb::from_points(triangles.iter().flatten().map(|&v| positions[v as usize])).diagonal();
    let mut thin = (0..count)
        .filter(|&c| first[c] != u32::MAX)
        .map(|c| {
            let pts: Vec<DVec3> = vertices[c].iter().map(|&v| positions[v as usize]).collect();
            (c, component_width(&pts, largest[c]) / diagonal)
        })
        .filter(|&(_, w)| w < size_floor);
    let (c, width) = thin.next()?;
    Some(InputError::ThinComponent {
        component: c + 1,
        at: place(first[c] as usize),
        width,
        size_floor,
        count: 1 + thin.count(),
    })
}

/// The components of a triangle mesh as the thinness tests see them (indexed by component).
struct ComponentVertices {
    /// The first triangle of each component (`u32::MAX` for none).
    first: Vec<u32>,
    /// The vertices of each component, each once, in order of first use.
    vertices: Vec<Vec<u32>>,
    /// The unit normal of each component's triangle of largest area (`None` when they all
    /// have zero area in `f64`).
    largest: Vec<Option<DVec3>>,
}

fn component_vertices(
    triangles: &[[u32; 3]],
    component: &[u32],
    count: usize,
    positions: &[DVec3],
) -> ComponentVertices {
    let mut first = vec![u32::MAX; count];
    let mut vertices: Vec<Vec<u32>> = vec![Vec::new(); count];
    let mut largest = vec![(0.0, None); count];
    let mut seen = vec![false; positions.len()];
    for (t, tri) in triangles.iter().enumerate() {
        let c = component[t] as usize;
        if first[c] == u32::MAX {
            first[c] = t as u32;
        }
        for &v in tri {
            if !std::mem::replace(&mut seen[v as usize], true) {
                vertices[c].push(v);
            }
        }
        let [a, b, d] = tri.map(|v| positions[v as usize]);
        let normal = (b - a).cross(d - a);
        let area = normal.length_squared();
        if area > largest[c].0 && area.is_finite() {
            largest[c] = (area, normal.try_normalize());
        }
    }
    ComponentVertices {
        first,
        vertices,
        largest: largest.into_iter().map(|(_, n)| n).collect(),
    }
}

/// The default size floor of a run (`refine::Params::size_floor`, relative to the diagonal),
/// here so that `remesh info` can warn of a `ThinComponent` at it without knowing `refine`.
pub const DEFAULT_SIZE_FLOOR: f64 = 1e-4;

/// Components thinner than this fraction of the model's diagonal are refused (see
/// `check_flat_components`): ten times the refiner's closeness tolerance.
pub const THIN_RELATIVE: f64 = 1e-8;

/// 0 when the points are exactly coplanar; otherwise the width of the narrower of two slabs
/// that contain them all: around the plane of a farthest-point triangle, and normal to
/// `normal` (the component's largest triangle: for a plate, one of its big faces, where the
/// farthest-point plane runs corner to corner and is up to twice as wide). Either is an
/// upper bound on the width.
fn component_width(pts: &[DVec3], normal: Option<DVec3>) -> f64 {
    let Some(&o) = pts.first() else {
        return 0.0;
    };
    let far = |key: &dyn Fn(DVec3) -> f64| {
        pts.iter()
            .copied()
            .max_by(|&a, &b| key(a).total_cmp(&key(b)))
            .unwrap_or(o)
    };
    let a = far(&|p| (p - o).length_squared());
    let b = far(&|p| (p - o).cross(a - o).length_squared());
    let exact_plane = pts
        .iter()
        .find(|&&p| !collinear(o, a, p))
        .map(|&c| (o, a, c));
    let Some((p0, p1, p2)) = exact_plane else {
        return 0.0;
    };
    if pts.iter().all(|&p| orient3d(p0, p1, p2, p) == Sign::Zero) {
        return 0.0;
    }
    let slab = |n: DVec3| {
        let (lo, hi) = pts
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &p| {
                let d = (p - o).dot(n);
                (lo.min(d), hi.max(d))
            });
        hi - lo
    };
    [(a - o).cross(b - o).try_normalize(), normal]
        .into_iter()
        .flatten()
        .map(slab)
        .fold(f64::INFINITY, f64::min)
}

/// Exactly collinear points: every coordinate projection of the three is degenerate.
fn collinear(a: DVec3, b: DVec3, c: DVec3) -> bool {
    let pr = |p: DVec3, k: usize| match k {
        0 => [p.y, p.z],
        1 => [p.z, p.x],
        _ => [p.x, p.y],
    };
    (0..3).all(|k| orient2d(pr(a, k), pr(b, k), pr(c, k)) == Sign::Zero)
}

/// Faces that cross or touch each other, or a polygon whose triangles do (`input::crossing`).
fn check_crossings(cx: &Context, checked: &mut Checked) {
    let triangles = &checked.triangles;
    let budget = Budget::for_triangles(triangles.len());
    let found = find_crossings(&cx.mesh.positions, triangles, budget);
    if found.pairs.is_empty() {
        if found.stopped {
            checked.problems.push(InputError::TooManyOverlaps {
                pairs: found.examined,
                triangles: triangles.len(),
            });
        }
        return;
    }
    let polygon = |t: u32| checked.triangle_polygon[t as usize];
    let mut faces: Vec<(u32, u32)> = found
        .pairs
        .iter()
        .map(|&(t, u)| {
            let (a, b) = (polygon(t), polygon(u));
            (a.min(b), a.max(b))
        })
        .collect();
    faces.sort_unstable();
    faces.dedup();
    let (a, b) = faces[0];
    checked.problems.push(InputError::SelfIntersection {
        at: cx.place(a as usize),
        other: cx.place(b as usize),
        count: faces.len(),
        at_least: found.stopped,
    });
}

/// Layout, emptiness, finiteness.
fn check_buffers(cx: &Context, checked: &mut Checked) {
    let mesh = cx.mesh;
    if !mesh.layout_is_consistent() {
        checked.problems.push(InputError::FaceLayout {
            sizes_total: mesh.face_sizes.iter().map(|&s| s as u64).sum(),
            indices: mesh.face_indices.len(),
        });
    }
    if mesh.positions.is_empty() || mesh.face_count() == 0 {
        checked.problems.push(InputError::Empty {
            vertices: mesh.positions.len(),
            faces: mesh.face_count(),
        });
    }
    let mut bad = mesh
        .positions
        .iter()
        .enumerate()
        .filter(|(_, p)| !p.is_finite());
    if let Some((first, _)) = bad.next() {
        checked.problems.push(InputError::NonFiniteCoordinate {
            vertex: first + 1,
            count: 1 + bad.count(),
        });
        return;
    }
    check_coordinate_range(cx, checked);
}

/// Coordinates beyond `COORDINATE_LIMIT`, a model under `EXTENT_LIMIT` across, nonzero
/// coordinates under `TINY_RELATIVE` of the diagonal.
fn check_coordinate_range(cx: &Context, checked: &mut Checked) {
    if let Some(problem) = coordinate_range(&cx.mesh.positions) {
        checked.problems.push(problem);
    }
}

/// `CoordinateRange` for finite positions with a coordinate beyond `COORDINATE_LIMIT`, a
/// model under `EXTENT_LIMIT` across, or a nonzero coordinate under `TINY_RELATIVE` of the
/// diagonal. `api::remesh` asks this of the user's coordinates before
/// it moves the model into its working frame (where every model is about one unit across), so
/// the limits are the user's.
pub(crate) fn coordinate_range(positions: &[DVec3]) -> Option<InputError> {
    let magnitude = |p: &DVec3| p.abs().max_element();
    let mut huge = positions
        .iter()
        .enumerate()
        .filter(|(_, p)| magnitude(p) > COORDINATE_LIMIT);
    if let Some((first, p)) = huge.next() {
        return Some(InputError::CoordinateRange {
            vertex: first + 1,
            value: magnitude(p),
            kind: RangeKind::TooLarge,
            count: 1 + huge.count(),
        });
    }
    if positions.is_empty() {
        return None;
    }
    let diagonal = Aabb::from_points(positions.iter().copied()).diagonal();
    if diagonal < EXTENT_LIMIT {
        return Some(InputError::CoordinateRange {
            vertex: 1,
            value: diagonal,
            kind: RangeKind::ModelTooSmall,
            count: 1,
        });
    }
    let smallest = |p: &DVec3| {
        p.to_array()
            .into_iter()
            .map(f64::abs)
            .filter(|&x| x > 0.0)
            .fold(f64::INFINITY, f64::min)
    };
    let mut tiny = positions
        .iter()
        .enumerate()
        .filter(|(_, p)| smallest(p) < TINY_RELATIVE * diagonal);
    tiny.next().map(|(first, p)| InputError::CoordinateRange {
        vertex: first + 1,
        value: smallest(p),
        kind: RangeKind::TooSmall,
        count: 1 + tiny.count(),
    })
}

/// The first occurrence and the number of occurrences of one kind of face problem.
#[derive(Default)]
struct Tally<T> {
    first: Option<T>,
    count: usize,
}

impl<T> Tally<T> {
    fn add(&mut self, what: impl FnOnce() -> T) {
        if self.first.is_none() {
            self.first = Some(what());
        }
        self.count += 1;
    }
}

/// Index range, distinct corners and area of each face; triangulates the kept ones.
fn check_faces(cx: &Context, representative: &[u32], checked: &mut Checked) {
    let positions = &cx.mesh.positions;
    let mut out_of_range = Tally::<(usize, u64)>::default();
    let mut too_few = Tally::<(usize, usize)>::default();
    let mut zero_area = Tally::<usize>::default();
    let mut corners = Vec::new();
    let mut triangles = Vec::new();
    checked.used = vec![false; positions.len()];
    for (f, face) in cx.mesh.faces().enumerate() {
        *checked.polygon_sizes.entry(face.len() as u32).or_default() += 1;
        if let Some(&bad) = face.iter().find(|&&v| v as usize >= positions.len()) {
            out_of_range.add(|| (f, bad as u64 + 1));
            continue;
        }
        distinct_corners(face, representative, &mut corners);
        if corners.len() < 3 {
            if collapsed_by_welding(face, representative) {
                checked.collapsed += 1;
            } else {
                too_few.add(|| (f, corners.len()));
            }
            continue;
        }
        if has_zero_area(positions, &corners) {
            zero_area.add(|| f);
        }
        triangles.clear();
        triangulate_polygon(positions, &corners, &mut triangles);
        for &tri in &triangles {
            // A corner repeated further apart than neighbours gives a degenerate triangle.
            if tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0] {
                checked.triangles.push(tri);
                checked.triangle_polygon.push(f as u32);
            }
        }
        for &v in &corners {
            checked.used[v as usize] = true;
        }
    }
    let is_representative = |v: usize| representative[v] as usize == v;
    checked.unused = (0..positions.len())
        .filter(|&v| is_representative(v) && !checked.used[v])
        .count();
    if let Some((f, index)) = out_of_range.first {
        checked.problems.push(InputError::IndexOutOfRange {
            at: cx.place(f),
            index,
            vertex_count: positions.len(),
            count: out_of_range.count,
        });
    }
    if let Some((f, distinct)) = too_few.first {
        let (at, count) = (cx.place(f), too_few.count);
        checked.problems.push(InputError::TooFewVertices {
            at,
            distinct,
            count,
        });
    }
    if checked.triangles.is_empty()
        && checked.collapsed > 0
        && out_of_range.count + too_few.count == 0
    {
        checked.problems.push(InputError::AllFacesCollapsed {
            faces: checked.collapsed,
        });
    }
    if let Some(f) = zero_area.first {
        let (at, count) = (cx.place(f), zero_area.count);
        checked
            .problems
            .push(InputError::ZeroAreaFace { at, count });
    }
}

/// True when `face` has three distinct vertices as given, so that only welding (merging
/// copies of one point) took it below three.
#[cold]
fn collapsed_by_welding(face: &[u32], representative: &[u32]) -> bool {
    let welded_somewhere = face.iter().any(|&v| representative[v as usize] != v);
    let mut as_given = Vec::with_capacity(face.len());
    distinct_corners(face, &no_weld(representative.len()), &mut as_given);
    welded_somewhere && as_given.len() >= 3
}

/// The face's corners mapped to their representatives, with cyclically consecutive repeats
/// removed (`a a b c` and `a b c a` are the triangle `a b c`).
fn distinct_corners(face: &[u32], representative: &[u32], out: &mut Vec<u32>) {
    out.clear();
    for &v in face {
        let r = representative[v as usize];
        if out.last() != Some(&r) {
            out.push(r);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
}

fn has_zero_area(positions: &[glam::DVec3], corners: &[u32]) -> bool {
    let n = corners.len();
    let longest_squared = (0..n)
        .map(|k| {
            let (a, b) = (corners[k], corners[(k + 1) % n]);
            positions[a as usize].distance_squared(positions[b as usize])
        })
        .fold(0.0, f64::max);
    newell_normal(positions, corners).length() <= ZERO_AREA_RELATIVE * longest_squared
}

/// Non-manifold edges and vertices, boundary edges.
fn check_topology(cx: &Context, checked: &mut Checked) {
    let topo = &checked.topology;
    let polygon_of = |t: u32| checked.triangle_polygon[t as usize] as usize;
    let mut problems = Vec::new();
    if let Some(&e) = topo.nonmanifold_edges.first() {
        let [a, b] = topo.edges[e as usize];
        let uses = topo.uses_of(e as usize);
        if let Some(flat) = flat_polygons_on_a_diagonal(cx, checked, e as usize) {
            checked.problems.push(flat);
            return;
        }
        problems.push(InputError::NonManifoldEdge {
            vertices: [a as usize + 1, b as usize + 1],
            faces: uses.len(),
            at: cx.place(polygon_of(uses[0].triangle)),
            count: topo.nonmanifold_edges.len(),
        });
    }
    if let Some(&(v, fans)) = topo.nonmanifold_vertices.first() {
        problems.push(InputError::NonManifoldVertex {
            vertex: v as usize + 1,
            fans: fans as usize,
            count: topo.nonmanifold_vertices.len(),
        });
    }
    if let Some(&e) = topo.boundary_edges.first().filter(|_| !cx.open) {
        let [a, b] = topo.edges[e as usize];
        problems.push(InputError::BoundaryEdges {
            edges: topo.boundary_edges.len(),
            loops: topo.loop_count,
            vertices: [a as usize + 1, b as usize + 1],
            at: cx.place(polygon_of(topo.uses_of(e as usize)[0].triangle)),
        });
    }
    checked.problems.extend(problems);
}

/// The quad pillow (`f 1 2 3 4` / `f 1 4 3 2`): polygons that make a closed manifold along
/// their sides but lie in one plane, so their triangulations meet along a diagonal (`e`, used by
/// more than two triangles). When every polygon at `e` has it as a diagonal, they are all the
/// polygons of their component and all their vertices lie in one plane (exact `orient3d`), the
/// real problem is the flat component: `DegenerateComponent`, not the edge the triangulation
/// made.
fn flat_polygons_on_a_diagonal(cx: &Context, checked: &Checked, e: usize) -> Option<InputError> {
    let topo = &checked.topology;
    let uses = topo.uses_of(e);
    let [a, b] = topo.edges[e];
    let mut polygons: Vec<u32> = uses
        .iter()
        .map(|u| checked.triangle_polygon[u.triangle as usize])
        .collect();
    polygons.sort_unstable();
    polygons.dedup();
    let component = topo.triangle_component[uses[0].triangle as usize];
    let mut points = Vec::new();
    let mut diagonal_uses = vec![0u32; polygons.len()];
    for (t, tri) in checked.triangles.iter().enumerate() {
        let p = checked.triangle_polygon[t];
        let Ok(k) = polygons.binary_search(&p) else {
            if topo.triangle_component[t] == component {
                return None;
            }
            continue;
        };
        let has = |v: u32| tri.contains(&v);
        if has(a) && has(b) {
            diagonal_uses[k] += 1;
        }
        points.extend(tri.map(|v| cx.mesh.positions[v as usize]));
    }
    // A side of a polygon is in one of its triangles, a diagonal in two.
    if diagonal_uses.iter().any(|&n| n < 2) {
        return None;
    }
    let o = points[0];
    let q = *points.iter().find(|&&p| p != o)?;
    let r = *points.iter().find(|&&p| !collinear(o, q, p))?;
    if !points.iter().all(|&p| orient3d(o, q, r, p) == Sign::Zero) {
        return None;
    }
    Some(InputError::DegenerateComponent {
        component: component as usize + 1,
        at: cx.place(polygons[0] as usize),
        width: 0.0,
        count: 1,
    })
}

/// Records non-orientable pieces and applies the flips.
fn apply_orientation(cx: &Context, orientation: Orientation, checked: &mut Checked) {
    if let Some(&t) = orientation.conflicts.first() {
        checked.problems.push(InputError::NonOrientable {
            component: checked.topology.triangle_component[t as usize] as usize + 1,
            at: cx.place(checked.triangle_polygon[t as usize] as usize),
            count: orientation.conflicts.len(),
        });
    }
    let mut polygon_flipped = vec![false; cx.mesh.face_count()];
    let mut component_flipped = vec![false; checked.topology.component_count];
    for (t, tri) in checked.triangles.iter_mut().enumerate() {
        if orientation.flip[t] {
            tri.swap(1, 2);
            polygon_flipped[checked.triangle_polygon[t] as usize] = true;
            component_flipped[checked.topology.triangle_component[t] as usize] = true;
        }
    }
    // The topology was built before the flips: its edge uses must name the flipped corners
    // (feature detection, hole loops and every later reader of `slot` rely on it).
    checked.topology.flip_triangles(&orientation.flip);
    checked.reoriented_faces = polygon_flipped.iter().filter(|&&f| f).count();
    checked.reoriented_components = component_flipped.iter().filter(|&&f| f).count();
}
