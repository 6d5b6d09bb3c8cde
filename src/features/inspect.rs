//! Features beside `input::inspect`: what `remesh info` and the JS `inspect` report.

use super::detect::detect_on;
use super::error::FeatureError;
use super::protect::{protect, ProtectParams, Protection};
use super::{kind, FeatureOptions, Features, UserEdge};
use crate::input::info::{inspect_with, Problem};
use crate::input::weld::{no_weld, weld_exact};
use crate::input::{MeshInfo, PolygonMesh, ValidateOptions};
use serde::Serialize;

/// The feature figures of `remesh info` (JSON `features`, camelCase).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FeatureSummary {
    /// The `featureAngle` used, in degrees.
    pub feature_angle: f64,
    /// Feature edges of every kind (an edge of several kinds counts once).
    pub feature_edges: usize,
    /// Edges whose normals' angle reaches `featureAngle`.
    pub sharp_edges: usize,
    /// Boundary edges (one triangle).
    pub boundary_edges: usize,
    /// Non-manifold edges (three or more triangles).
    pub non_manifold_edges: usize,
    /// User feature edges found on the surface.
    pub user_edges: usize,
    /// Chains of feature edges (corner to corner, or closed loops).
    pub polylines: usize,
    /// Of these, loops without corners.
    pub closed_polylines: usize,
    /// Vertices where a number of feature edges other than two meet.
    pub corners: usize,
    /// Boundary loops of the surface.
    pub boundary_loops: usize,
    /// Bad user edges, one entry per kind (the first named, with the count).
    pub problems: Vec<Problem>,
    /// Protecting balls `features::protect` places with its defaults (corners, sharp turns and
    /// along every polyline); `None` when protection failed (see `protection_problem`).
    pub protecting_balls: Option<usize>,
    /// Why protection failed (`ProtectionFailed`, `ProtectionTooDense`), if it did.
    pub protection_problem: Option<Problem>,
}

impl FeatureSummary {
    /// The figures of `features`, found at `angle`, with the user edges' problems.
    pub fn of(features: &Features, angle: f64, problems: &[FeatureError]) -> FeatureSummary {
        let mut summary: Vec<Problem> = Vec::new();
        for (i, p) in problems.iter().enumerate() {
            if problems[..i].iter().any(|q| q.kind == p.kind) {
                continue;
            }
            let count = problems.iter().filter(|q| q.kind == p.kind).count();
            let more = match count {
                1 => String::new(),
                _ => format!(" ({count} user edges like this)"),
            };
            summary.push(Problem {
                code: p.code().to_string(),
                message: format!("{p}{more}"),
            });
        }
        FeatureSummary {
            feature_angle: angle,
            feature_edges: features.edges.len(),
            sharp_edges: features.count(kind::SHARP),
            boundary_edges: features.count(kind::BOUNDARY),
            non_manifold_edges: features.count(kind::NON_MANIFOLD),
            user_edges: features.count(kind::USER),
            polylines: features.polylines.len(),
            closed_polylines: features.polylines.iter().filter(|p| p.closed).count(),
            corners: features.corners.len(),
            boundary_loops: features.boundary_loops,
            problems: summary,
            protecting_balls: None,
            protection_problem: None,
        }
    }
}

/// `input::inspect` and the features of the same triangles (one run of the checks). Vertex
/// ids in `Features` are input ids (welded vertices replaced by the first at their position).
/// Bad user edges are left out and reported in the summary; only a bad angle is an error.
pub fn inspect(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    user_edges: &[UserEdge],
    validate: &ValidateOptions,
    options: &FeatureOptions,
) -> Result<(MeshInfo, Features, FeatureSummary), FeatureError> {
    inspect_protected(mesh, face_lines, user_edges, validate, options)
        .map(|(info, features, summary, _)| (info, features, summary))
}

/// Balls `inspect` places at most, beyond four per feature edge (a thin part needs balls as
/// small as it is thin; counting them all would make `remesh info` slow).
pub const INFO_BALLS: usize = 10_000;

/// [`inspect`], and the protecting balls of the features (`features::protect` with its
/// defaults, at most [`INFO_BALLS`] + 4 per feature edge; `None` when it failed, the summary
/// says why: `ProtectionFailed` or `ProtectionTooDense`).
pub fn inspect_protected(
    mesh: &PolygonMesh,
    face_lines: Option<&[u32]>,
    user_edges: &[UserEdge],
    validate: &ValidateOptions,
    options: &FeatureOptions,
) -> Result<(MeshInfo, Features, FeatureSummary, Option<Protection>), FeatureError> {
    options.validate()?;
    let (info, (features, problems, protection)) =
        inspect_with(mesh, face_lines, validate, |tris, topo| {
            let representative = match validate.weld && !user_edges.is_empty() {
                true => weld_exact(&mesh.positions).0,
                false => no_weld(mesh.positions.len()),
            };
            let (features, problems) = detect_on(
                &mesh.positions,
                tris,
                topo,
                user_edges,
                &representative,
                options,
            );
            let params = ProtectParams {
                max_balls: INFO_BALLS + 4 * features.edges.len(),
                ..ProtectParams::default()
            };
            let protection = protect(&mesh.positions, tris, &features, &params, None);
            (features, problems, protection)
        });
    let mut summary = FeatureSummary::of(&features, options.angle, &problems);
    let protection = match protection {
        Ok(p) => {
            summary.protecting_balls = Some(p.balls.len());
            Some(p)
        }
        Err(e) => {
            summary.protection_problem = Some(Problem {
                code: e.code().to_string(),
                message: e.to_string(),
            });
            None
        }
    };
    Ok((info, features, summary, protection))
}
