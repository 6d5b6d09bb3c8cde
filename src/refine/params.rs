//! Parameters of a remeshing run, with their defaults and validation.

use serde::{Deserialize, Serialize};

/// The phases of the algorithm, in the order they run (Dey–Li–Ray sections 2.1, 2.2 and 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Phase {
    /// MfldRecov: VEdge and Disk; the output is a 2-manifold.
    Manifold,
    /// TopoRecov: VEdge, Disk, FCycle, VCell; the output is homeomorphic to G.
    Topology,
    /// GeomRecov: the radius-edge and pole-ratio criteria, topology restored after each insertion.
    Geometry,
}

impl Phase {
    /// The lower-case name used by the CLI and JavaScript (`"manifold"`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Phase::Manifold => "manifold",
            Phase::Topology => "topology",
            Phase::Geometry => "geometry",
        }
    }

    /// Parses [`Phase::name`].
    pub fn from_name(s: &str) -> Option<Phase> {
        match s {
            "manifold" => Some(Phase::Manifold),
            "topology" => Some(Phase::Topology),
            "geometry" => Some(Phase::Geometry),
            _ => None,
        }
    }
}

/// What a run may do. `Params::default()` is the paper's setting (`λ = 0.02`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Params {
    /// The density parameter λ: triangles end with radius-edge ratio at most `1 + 8λ` and
    /// circumradius at most `12λ h_q`. Accepted range `[0.001, 1]`; default `0.02` (the paper's).
    pub lambda: f64,
    /// Hard bound on the number of samples; the run stops (not converged) when reached.
    /// Default 1,000,000; at least 8.
    pub max_vertices: usize,
    /// Optional absolute cap on the circumradius of output triangles (a uniform size bound on top
    /// of the graded one).
    pub max_radius: Option<f64>,
    /// Stop after this phase (the paper's intermediate meshes). Default: geometry (all).
    pub stop_after: Phase,
    /// Weld exactly coincident input vertices before validation. Default true.
    pub weld: bool,
    /// Size floor, as a fraction of G's bounding-box diagonal: a bad element smaller than this
    /// (a refinement point this close to its sample, or a triangle of smaller circumradius) is left
    /// as it is and the run reports that it did not converge. Default `1e-4`; range `(0, 0.1]`.
    pub size_floor: f64,
    /// Resolution floor of the pole criterion, as a fraction of the local edge length of G:
    /// triangles smaller than this are not refined for `r(t) / h_q` (see `refine::geometry`).
    /// Default `0.5`; range `[0, 10]`.
    pub resolution_floor: f64,
    /// Optional time limit in seconds: refinement stops when it is reached and the run returns
    /// the mesh so far (not converged, `stopReason: "time limit"`), like `max_vertices`. The
    /// clock is read every few dozen steps, so a run may go on a few milliseconds past it.
    pub max_seconds: Option<f64>,
    /// Close every hole of an open input before validation (`input::holes`, Liepa 2003).
    /// Default false: an open input is refused with `BoundaryEdges`.
    pub fill_holes: bool,
    /// With `fill_holes`: refuse holes of more boundary edges than this (`HoleTooLarge`).
    /// Range `[3, 1000]`; default none (1000).
    pub max_hole_edges: Option<usize>,
    /// Size scale `s` of the density criteria: triangles end with `r(t) ≤ 12λ·s·h_q` and
    /// `r(t) ≤ 12λ·s·H(q)` (`H` the sizing field of `refine::sizing`). Default 1; a target vertex
    /// count chooses it (`refine::target`). Range `[0.01, 100]`.
    pub size_scale: f64,
    /// Optional bound on the distance of T from G, absolute: a restricted triangle is refined
    /// while its deviation from G (see `refine::deviation`) exceeds it.
    pub max_distance: Option<f64>,
    /// The same bound as a fraction of G's bounding-box diagonal; with both, the smaller wins.
    pub max_distance_relative: Option<f64>,
    /// Optional target vertex count: a distance bound (capped by `max_distance` if given) and a
    /// loose size scale are chosen (by converged runs, each continuing the last where it can, see `refine::target`) so the converged output
    /// has about this many vertices, spent where G bends. Range `[8, max_vertices]`.
    pub target_vertices: Option<usize>,
    /// Feature protection (issue 14, `refine::protection`): detect G's sharp edges (normals at
    /// least `feature_angle` apart), boundary and non-manifold edges, protect them with
    /// balls inserted as weighted points, and refine in the power diagram, so that creases
    /// and corners are kept. Default false (the unweighted run, unchanged).
    pub features: bool,
    /// The dihedral angle, in degrees, at which an edge of G is sharp (with `features`).
    /// Range `[0, 180]`; default 60 (`features::DEFAULT_FEATURE_ANGLE`).
    pub feature_angle: f64,
    /// User feature edges (issue 14; JS `featureEdges`, the OBJ's `l` lines in the CLI),
    /// protected with the detected ones and chained with them (`features::detect`); only with
    /// `features` (`InvalidFeatureEdges` otherwise). At [`crate::remesh`] and
    /// [`crate::verify_remeshed`] the ends are 0-based vertex ids of the mesh as given: each
    /// pair must be an edge of the validated surface (`FeatureEdgeIndex`,
    /// `FeatureEdgeCollapsed`, `FeatureEdgeNotOnSurface`, naming the edge and its OBJ line),
    /// and the run sees them mapped to the surface's ids. `refine` (a run on a
    /// `Surface`: `remesh_surface`, `verify`) reads them as ids of that surface. Not in the
    /// serde form: the wasm layer reads `featureEdges` as flat pairs. Default none.
    #[serde(skip)]
    pub feature_edges: Vec<crate::features::UserEdge>,
    /// Internal (not an option): the distance bound the protecting balls are sized for when it
    /// is not the run's own, set by a target search so that all its steps share the balls of
    /// its final aim (`refine::deviation::ball_distance`). Working units.
    #[serde(skip)]
    pub ball_distance: Option<f64>,
    /// Internal (not an option): the size scale the protecting balls are sized at when it is
    /// not the run's own, set by a target search so that all its steps, those of the size
    /// scale too, share the balls of its distance steps (`refine::target`, "With feature
    /// protection").
    #[serde(skip)]
    pub ball_scale: Option<f64>,
}

/// Memory per sample of a run, in bytes: the Delaunay tetrahedralization (about 6.5 tetrahedra
/// per vertex with their neighbours, circumcentre cache and dual table), queues and output.
/// Measured as the growth of the peak resident size over a run divided by its samples, spot
/// with `maxRadius` 0.01 and 0.005: natively 1,120 B (39,620 samples); in Node through the
/// npm package 2,512 B at 39,620 samples and 1,346 B at 159,894 (the fixed part fades). 1,600
/// leaves 20 % on the largest measured run for vectors caught doubling.
pub const BYTES_PER_SAMPLE: u64 = 1600;

/// The memory a wasm32 module can address.
pub const WASM32_MEMORY: u64 = 4 << 30;

/// The largest `max_vertices` accepted: 50,000,000 natively, and on wasm32 what fits in its
/// 4 GiB at [`BYTES_PER_SAMPLE`] (2,684,354).
pub fn max_vertices_limit() -> usize {
    if cfg!(target_arch = "wasm32") {
        (WASM32_MEMORY / BYTES_PER_SAMPLE) as usize
    } else {
        50_000_000
    }
}

impl Default for Params {
    fn default() -> Params {
        Params {
            lambda: 0.02,
            max_vertices: 1_000_000,
            max_radius: None,
            stop_after: Phase::Geometry,
            weld: true,
            size_floor: crate::input::DEFAULT_SIZE_FLOOR,
            resolution_floor: 0.5,
            max_seconds: None,
            fill_holes: false,
            max_hole_edges: None,
            size_scale: 1.0,
            max_distance: None,
            max_distance_relative: None,
            target_vertices: None,
            features: false,
            feature_angle: crate::features::DEFAULT_FEATURE_ANGLE,
            feature_edges: Vec::new(),
            ball_distance: None,
            ball_scale: None,
        }
    }
}

/// A parameter outside its accepted range.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Stable code: `"InvalidLambda"`, `"InvalidMaxVertices"`, `"InvalidMaxRadius"`,
    /// `"InvalidSizeFloor"`, `"InvalidResolutionFloor"`, `"InvalidMaxSeconds"`,
    /// `"InvalidMaxHoleEdges"`, `"InvalidSizeScale"`, `"InvalidMaxDistance"` or
    /// `"InvalidTargetVertices"`, `"InvalidFeatureAngle"`, `"InvalidFeatureEdges"`.
    pub code: &'static str,
    /// What is wrong, naming the value.
    pub message: String,
}

impl Params {
    /// Checks every field against its documented range.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |code, message: String| Err(ParamError { code, message });
        if !(self.lambda.is_finite() && (0.001..=1.0).contains(&self.lambda)) {
            return err(
                "InvalidLambda",
                format!("lambda must be a number in [0.001, 1], got {}", self.lambda),
            );
        }
        if self.max_vertices < 8 {
            return err(
                "InvalidMaxVertices",
                format!("maxVertices must be at least 8, got {}", self.max_vertices),
            );
        }
        let limit = max_vertices_limit();
        if self.max_vertices > limit {
            let gb = |n: usize| n as f64 * BYTES_PER_SAMPLE as f64 / 1e9;
            let place = if cfg!(target_arch = "wasm32") {
                "a wasm32 module can address 4 GiB"
            } else {
                "this is the native limit"
            };
            return err(
                "InvalidMaxVertices",
                format!(
                    "maxVertices {} would need about {:.1} GB ({BYTES_PER_SAMPLE} bytes per \
                     sample); at most {limit} ({:.1} GB) is accepted: {place}",
                    self.max_vertices,
                    gb(self.max_vertices),
                    gb(limit)
                ),
            );
        }
        if let Some(t) = self.max_seconds {
            if !(t.is_finite() && t > 0.0) {
                return err(
                    "InvalidMaxSeconds",
                    format!("maxSeconds must be a positive number, got {t}"),
                );
            }
        }
        if let Some(r) = self.max_radius {
            if !(r.is_finite() && r > 0.0) {
                return err(
                    "InvalidMaxRadius",
                    format!("maxRadius must be a positive number, got {r}"),
                );
            }
        }
        if !(self.size_floor.is_finite() && self.size_floor > 0.0 && self.size_floor <= 0.1) {
            return err(
                "InvalidSizeFloor",
                format!("sizeFloor must be in (0, 0.1], got {}", self.size_floor),
            );
        }
        if !(self.resolution_floor.is_finite() && (0.0..=10.0).contains(&self.resolution_floor)) {
            return err(
                "InvalidResolutionFloor",
                format!(
                    "resolutionFloor must be in [0, 10], got {}",
                    self.resolution_floor
                ),
            );
        }
        if let Some(n) = self.max_hole_edges {
            if !(3..=crate::input::holes::HOLE_EDGES_LIMIT).contains(&n) {
                return err(
                    "InvalidMaxHoleEdges",
                    format!("maxHoleEdges must be between 3 and 1000, got {n}"),
                );
            }
        }
        if !(self.size_scale.is_finite() && (0.01..=100.0).contains(&self.size_scale)) {
            return err(
                "InvalidSizeScale",
                format!("sizeScale must be in [0.01, 100], got {}", self.size_scale),
            );
        }
        for (name, v) in [
            ("maxDistance", self.max_distance),
            ("maxDistanceRelative", self.max_distance_relative),
        ] {
            if let Some(d) = v {
                if !(d.is_finite() && d > 0.0) {
                    return err(
                        "InvalidMaxDistance",
                        format!("{name} must be a positive number, got {d}"),
                    );
                }
            }
        }
        if let Some(n) = self.target_vertices {
            if n < 8 || n > self.max_vertices {
                return err(
                    "InvalidTargetVertices",
                    format!(
                        "targetVertices must be between 8 and maxVertices ({}), got {n}",
                        self.max_vertices
                    ),
                );
            }
        }
        let angle = crate::features::FeatureOptions {
            angle: self.feature_angle,
        };
        if let Err(e) = angle.validate() {
            return err("InvalidFeatureAngle", e.message);
        }
        if !self.features && !self.feature_edges.is_empty() {
            return err(
                "InvalidFeatureEdges",
                format!(
                    "{} feature edges given, but features are off: they are protected only \
                     with feature protection (features: 'auto', --features)",
                    self.feature_edges.len()
                ),
            );
        }
        Ok(())
    }

    /// The absolute distance bound for a model of bounding-box diagonal `diag`: the smaller of
    /// `max_distance` and `max_distance_relative · diag`, if either is set.
    pub fn distance_bound(&self, diag: f64) -> Option<f64> {
        let rel = self.max_distance_relative.map(|f| f * diag);
        match (self.max_distance, rel) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// Which control sets the density: `"targetVertices"`, `"maxDistance"` or `"lambda"`.
    pub fn control(&self) -> &'static str {
        if self.target_vertices.is_some() {
            "targetVertices"
        } else if self.max_distance.is_some() || self.max_distance_relative.is_some() {
            "maxDistance"
        } else {
            "lambda"
        }
    }

    /// The radius-edge bound `1 + 8λ` (GeomRecov step 3(i)).
    pub fn radius_edge_bound(&self) -> f64 {
        1.0 + 8.0 * self.lambda
    }

    /// The pole-ratio bound `12λ·s` on `r(t) / h_q` (GeomRecov step 3(ii); `s` the size scale,
    /// 1 by default) and on `r(t) / H(q)` (the sizing field).
    pub fn pole_ratio_bound(&self) -> f64 {
        12.0 * self.lambda * self.size_scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert!(Params::default().validate().is_ok());
        let bad = |p: Params| p.validate().unwrap_err().code;
        for l in [0.0, -1.0, f64::NAN, 2.0, f64::INFINITY] {
            assert_eq!(
                bad(Params {
                    lambda: l,
                    ..Params::default()
                }),
                "InvalidLambda"
            );
        }
        assert_eq!(
            bad(Params {
                max_vertices: 3,
                ..Params::default()
            }),
            "InvalidMaxVertices"
        );
        assert_eq!(
            bad(Params {
                max_radius: Some(0.0),
                ..Params::default()
            }),
            "InvalidMaxRadius"
        );
        assert_eq!(
            bad(Params {
                size_floor: 0.0,
                ..Params::default()
            }),
            "InvalidSizeFloor"
        );
        let over = bad(Params {
            max_vertices: max_vertices_limit() + 1,
            ..Params::default()
        });
        assert_eq!(over, "InvalidMaxVertices");
        for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                bad(Params {
                    max_seconds: Some(t),
                    ..Params::default()
                }),
                "InvalidMaxSeconds"
            );
        }
        assert_eq!(
            bad(Params {
                size_scale: 0.0,
                ..Params::default()
            }),
            "InvalidSizeScale"
        );
        for d in [0.0, -1.0, f64::NAN] {
            assert_eq!(
                bad(Params {
                    max_distance_relative: Some(d),
                    ..Params::default()
                }),
                "InvalidMaxDistance"
            );
        }
        for n in [3, 2_000_000] {
            assert_eq!(
                bad(Params {
                    target_vertices: Some(n),
                    ..Params::default()
                }),
                "InvalidTargetVertices"
            );
        }
        let edge = crate::features::UserEdge {
            ends: [0, 1],
            line: None,
        };
        assert_eq!(
            bad(Params {
                feature_edges: vec![edge],
                ..Params::default()
            }),
            "InvalidFeatureEdges"
        );
        let protected = Params {
            features: true,
            feature_edges: vec![edge],
            ..Params::default()
        };
        assert!(protected.validate().is_ok());
        let both = Params {
            max_distance: Some(0.5),
            max_distance_relative: Some(0.01),
            ..Params::default()
        };
        assert_eq!(both.distance_bound(10.0), Some(0.1));
        assert_eq!(both.control(), "maxDistance");
        assert_eq!(Params::default().distance_bound(10.0), None);
        assert_eq!(Params::default().control(), "lambda");
        assert!((Params::default().radius_edge_bound() - 1.16).abs() < 1e-12);
        assert_eq!(Phase::from_name("topology"), Some(Phase::Topology));
    }
}
