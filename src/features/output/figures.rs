//! The report's feature figures of an output (issue 14, item 3): G's feature counts and the
//! smallest angle of T's triangles at features and away from them (see the module docs of
//! `features::output` for "at").

use super::locate::Located;
use super::Ground;
use crate::features::kind;
use crate::geom::construct::tri_angles;
use crate::geom::DVec3;
use serde::Serialize;

/// Feature figures of a run with features on (the report's `features`, camelCase; absent
/// when features are off).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FeatureFigures {
    /// The `featureAngle` the features were detected at, in degrees.
    pub feature_angle: f64,
    /// Feature edges of G (every kind).
    pub feature_edges: usize,
    /// Of these, sharp edges.
    pub sharp_edges: usize,
    /// Of these, boundary edges.
    pub boundary_edges: usize,
    /// Of these, user feature edges (JS `featureEdges`, OBJ `l` lines).
    pub user_edges: usize,
    /// Polylines of G (corner to corner, or closed loops).
    pub polylines: usize,
    /// Corners of G.
    pub corners: usize,
    /// Boundary loops of G.
    pub boundary_loops: usize,
    /// Patches of G (components cut along the feature edges).
    pub patches: usize,
    /// Output vertices on the feature graph.
    pub feature_vertices: usize,
    /// Output triangles with a vertex on the feature graph.
    pub triangles_at_features: usize,
    /// The other output triangles.
    pub triangles_away: usize,
    /// The smallest angle of a triangle at features, degrees (`None` without one).
    pub min_angle_at_features_deg: Option<f64>,
    /// The smallest angle of a triangle away from features, degrees (`None` without one).
    pub min_angle_away_deg: Option<f64>,
}

impl FeatureFigures {
    /// The figures of the output `positions`, `triangles` on G, whose features were detected
    /// at `feature_angle` degrees. A triangle naming a vertex beyond `positions` is counted
    /// neither at features nor away (`check_output` calls it `BadOutputTriangle`).
    pub fn measure(
        ground: &Ground,
        feature_angle: f64,
        positions: &[DVec3],
        triangles: &[[u32; 3]],
    ) -> FeatureFigures {
        let located = Located::new(ground, positions, triangles);
        FeatureFigures::of(ground, feature_angle, &located, positions, triangles)
    }

    pub(super) fn of(
        ground: &Ground,
        feature_angle: f64,
        located: &Located,
        positions: &[DVec3],
        triangles: &[[u32; 3]],
    ) -> FeatureFigures {
        let f = ground.features;
        let mut figures = FeatureFigures {
            feature_angle,
            feature_edges: f.edges.len(),
            sharp_edges: f.count(kind::SHARP),
            boundary_edges: f.count(kind::BOUNDARY),
            user_edges: f.count(kind::USER),
            polylines: f.polylines.len(),
            corners: f.corners.len(),
            boundary_loops: f.boundary_loops,
            patches: located.patch_count,
            feature_vertices: located.feature_vertex_count(),
            ..FeatureFigures::default()
        };
        let n = positions.len();
        for t in triangles
            .iter()
            .filter(|t| t.iter().all(|&v| (v as usize) < n))
        {
            let smallest = tri_angles(
                positions[t[0] as usize],
                positions[t[1] as usize],
                positions[t[2] as usize],
            )
            .into_iter()
            .fold(f64::INFINITY, f64::min)
            .to_degrees();
            let (count, min) = match t.iter().any(|&v| located.on_feature(v)) {
                true => (
                    &mut figures.triangles_at_features,
                    &mut figures.min_angle_at_features_deg,
                ),
                false => (&mut figures.triangles_away, &mut figures.min_angle_away_deg),
            };
            *count += 1;
            *min = Some(min.map_or(smallest, |m| m.min(smallest)));
        }
        figures
    }
}
