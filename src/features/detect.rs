//! Which edges are features: the sharp-edge test and the classification of every edge of G,
//! with the user's edges checked against G (see the module docs of `features`).

use super::error::{FeatureError, FeatureErrorKind};
use super::{chain, kind, FeatureEdge, FeatureOptions, Features, UserEdge, ANGLE_TIE_DEGREES};
use crate::geom::predicates::lex;
use crate::geom::DVec3;
use crate::input::topology::Topology;
use std::cmp::Ordering;

/// The sharp-edge test for one `featureAngle`, set up once (two trigonometric calls) and then
/// free of transcendental functions per edge.
#[derive(Clone, Copy, Debug)]
pub struct SharpTest {
    /// `β = 180° − featureAngle + tie` reaches 180°: every edge with an angle is sharp.
    all: bool,
    cos_beta: f64,
    sin_beta: f64,
}

impl SharpTest {
    /// The test for `angle` degrees (in `[0, 180]`, see [`FeatureOptions::validate`]).
    pub fn new(angle: f64) -> SharpTest {
        let beta = (180.0 - angle + ANGLE_TIE_DEGREES).to_radians();
        SharpTest {
            all: beta >= std::f64::consts::PI,
            cos_beta: beta.cos(),
            sin_beta: beta.sin(),
        }
    }

    /// Whether the edge `uv` of the triangles `u v w1` and `v u w2` (any orientation) is
    /// sharp: the angle between their normals is at least the threshold, up to the tie margin.
    /// False when either triangle has zero area (no normal) or a coordinate is not finite.
    pub fn edge(&self, u: DVec3, v: DVec3, w1: DVec3, w2: DVec3) -> bool {
        let (u, v) = match lex(u, v) {
            Ordering::Greater => (v, u),
            _ => (u, v),
        };
        let (mut e, mut a, mut b) = (v - u, w1 - u, w2 - u);
        // Scale to unit size first so that the products below neither overflow nor underflow.
        let size = e.abs().max(a.abs()).max(b.abs()).max_element();
        if !(size.is_finite() && size > 0.0) {
            return false;
        }
        e /= size;
        a /= size;
        b /= size;
        // m1, m2 are the half-planes' directions turned by 90° about e: their angle is the
        // dihedral angle φ; the normals' angle is θ = 180° − φ.
        let (m1, m2) = (e.cross(a), e.cross(b));
        if m1 == DVec3::ZERO || m2 == DVec3::ZERO {
            return false;
        }
        if self.all {
            return true;
        }
        let (s, c) = (m1.cross(m2).length(), m1.dot(m2));
        // θ ≥ α − tie ⟺ φ ≤ β ⟺ (c, s) within β of (1, 0) ⟺ s cos β − c sin β ≤ 0.
        s * self.cos_beta - c * self.sin_beta <= 0.0
    }
}

/// Whether the edge `uv` with opposite corners `w1`, `w2` is sharp at `angle` degrees.
pub fn is_sharp(angle: f64, u: DVec3, v: DVec3, w1: DVec3, w2: DVec3) -> bool {
    SharpTest::new(angle).edge(u, v, w1, w2)
}

/// The features of a triangle mesh (open or closed, manifold or not): `triangles` are vertex
/// ids into `positions`, `user_edges` ids of the same vertices. Errors: a bad angle, a
/// triangle naming a vertex beyond the count or repeating one (`FeatureTriangle`), and the
/// first bad user edge.
pub fn detect(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    user_edges: &[UserEdge],
    options: &FeatureOptions,
) -> Result<Features, FeatureError> {
    options.validate()?;
    let n = positions.len();
    if let Some(t) = triangles.iter().position(|t| {
        t.iter().any(|&v| v as usize >= n) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]
    }) {
        return Err(FeatureError {
            kind: FeatureErrorKind::FeatureTriangle,
            edge: None,
            line: None,
            message: format!(
                "triangle {} {:?} names a vertex beyond the {n} vertices or repeats one",
                t + 1,
                triangles[t]
            ),
        });
    }
    let topology = Topology::of(triangles, n);
    let identity: Vec<u32> = (0..n as u32).collect();
    let (features, mut problems) = detect_on(
        positions, triangles, &topology, user_edges, &identity, options,
    );
    match problems.is_empty() {
        true => Ok(features),
        false => Err(problems.swap_remove(0)),
    }
}

/// Detection on triangles whose topology is known. `representative` maps the user edges' ids
/// to the triangles' ids (welding; the identity without). Bad user edges are left out and
/// returned as problems, in their order; the angle must be valid.
pub fn detect_on(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    topology: &Topology,
    user_edges: &[UserEdge],
    representative: &[u32],
    options: &FeatureOptions,
) -> (Features, Vec<FeatureError>) {
    let test = SharpTest::new(options.angle);
    let mut kinds = vec![0u8; topology.edges.len()];
    for (e, k) in kinds.iter_mut().enumerate() {
        let uses = topology.uses_of(e);
        *k = match uses.len() {
            1 => kind::BOUNDARY,
            2 => {
                let [u, v] = topology.edges[e];
                let third = |i: usize| {
                    let t = triangles[uses[i].triangle as usize];
                    t[(uses[i].slot as usize + 2) % 3]
                };
                let p = |v: u32| positions[v as usize];
                match test.edge(p(u), p(v), p(third(0)), p(third(1))) {
                    true => kind::SHARP,
                    false => 0,
                }
            }
            _ => kind::NON_MANIFOLD,
        };
    }
    let mut problems = Vec::new();
    for (i, user) in user_edges.iter().enumerate() {
        match user_edge(topology, representative, i, user) {
            Ok(e) => kinds[e] |= kind::USER,
            Err(problem) => problems.push(problem),
        }
    }
    let edges: Vec<FeatureEdge> = topology
        .edges
        .iter()
        .zip(&kinds)
        .filter(|(_, &k)| k != 0)
        .map(|(&ends, &kinds)| FeatureEdge { ends, kinds })
        .collect();
    let (polylines, corners) = chain(&edges);
    let features = Features {
        edges,
        polylines,
        corners,
        boundary_loops: topology.loop_count,
    };
    (features, problems)
}

/// The user edges in the ids of `triangles` (a validated surface over `vertex_count`
/// vertices): `representative[v]` is the id there of input vertex `v` (welding and the
/// dropping of unused vertices; `u32::MAX` for a vertex on no triangle). Each edge is checked
/// as [`detect_on`] checks it (`remesh info` and the JS `inspect` give the same errors, naming
/// the input's vertex ids and the OBJ line); the first bad one is the error. The edges keep
/// their order and lines, so [`detect`] on `triangles` finds them again.
pub fn user_edges_on(
    triangles: &[[u32; 3]],
    vertex_count: usize,
    representative: &[u32],
    user_edges: &[UserEdge],
) -> Result<Vec<UserEdge>, FeatureError> {
    if user_edges.is_empty() {
        return Ok(Vec::new());
    }
    let topology = Topology::of(triangles, vertex_count);
    user_edges
        .iter()
        .enumerate()
        .map(|(i, user)| {
            let e = user_edge(&topology, representative, i, user)?;
            Ok(UserEdge {
                ends: topology.edges[e],
                line: user.line,
            })
        })
        .collect()
}

/// The edge of G a user edge names, or why it names none.
fn user_edge(
    topology: &Topology,
    representative: &[u32],
    index: usize,
    user: &UserEdge,
) -> Result<usize, FeatureError> {
    let fail = |kind, message: String| FeatureError {
        kind,
        edge: Some(index + 1),
        line: user.line,
        message: format!("{}: {message}", place(index, user.line)),
    };
    let [a, b] = user.ends;
    let n = representative.len();
    if let Some(&bad) = user.ends.iter().find(|&&v| v as usize >= n) {
        return Err(fail(
            FeatureErrorKind::FeatureEdgeIndex,
            format!("vertex {} is beyond the {n} vertices", bad as u64 + 1),
        ));
    }
    let (ra, rb) = (representative[a as usize], representative[b as usize]);
    if ra == u32::MAX || rb == u32::MAX {
        let lone = if ra == u32::MAX { a } else { b };
        return Err(fail(
            FeatureErrorKind::FeatureEdgeNotOnSurface,
            format!(
                "vertex {} is on no face of the (triangulated) surface",
                lone as u64 + 1
            ),
        ));
    }
    if ra == rb {
        return Err(fail(
            FeatureErrorKind::FeatureEdgeCollapsed,
            format!(
                "its ends {} and {} are the same vertex (after welding)",
                a as u64 + 1,
                b as u64 + 1
            ),
        ));
    }
    let key = [ra.min(rb), ra.max(rb)];
    topology.edges.binary_search(&key).map_err(|_| {
        fail(
            FeatureErrorKind::FeatureEdgeNotOnSurface,
            format!(
                "vertices {} and {} are not joined by an edge of the (triangulated) surface",
                a as u64 + 1,
                b as u64 + 1
            ),
        )
    })
}

/// `feature edge 3 (line 12)`, 1-based.
fn place(index: usize, line: Option<u32>) -> String {
    match line {
        Some(line) => format!("feature edge {} (line {line})", index + 1),
        None => format!("feature edge {}", index + 1),
    }
}
