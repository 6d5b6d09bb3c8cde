//! The exported functions, one per crate entry point (see the module docs of `wasm`).
use super::arrays::{
    check_face_layout, flat_positions, object, polygon_mesh, positions_from_flat, to_plain,
    u32_array,
};
use super::error::{js_error, obj_error};
use crate::features::{self, FeatureOptions, UserEdge, DEFAULT_FEATURE_ANGLE};
use crate::geom::DVec3;
use crate::input::obj::{parse_obj_bytes, write_obj};
use crate::input::ValidateOptions;
use js_sys::{Float64Array, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

/// Reads OBJ text (UTF-8 bytes): `{ positions: Float64Array, faceIndices: Uint32Array,
/// faceSizes: Uint32Array, faceLines: Uint32Array, featureEdges: Uint32Array,
/// featureEdgeLines: Uint32Array }` (polygons kept, indices 0-based; the `l` lines as vertex
/// pairs with the line of each), or an `"ObjSyntax"` error naming the line.
#[wasm_bindgen(js_name = parseObj)]
pub fn parse_obj(bytes: &[u8]) -> Result<JsValue, JsValue> {
    let parsed = parse_obj_bytes(bytes).map_err(|e| obj_error(&e))?;
    let mesh = &parsed.mesh;
    let (feature_edges, feature_edge_lines) = obj_line_pairs(&parsed.lines);
    Ok(object(&[
        ("positions", flat_positions(&mesh.positions).into()),
        ("faceIndices", u32_array(&mesh.face_indices)),
        ("faceSizes", u32_array(&mesh.face_sizes)),
        ("faceLines", u32_array(&parsed.face_lines)),
        ("featureEdges", feature_edges),
        ("featureEdgeLines", feature_edge_lines),
    ]))
}

/// OBJ text of a polygon mesh in flat buffers (0-based indices in, 1-based out).
#[wasm_bindgen(js_name = writeObj)]
pub fn write_obj_text(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
) -> Result<String, JsValue> {
    let positions = positions_from_flat(positions)?;
    check_face_layout(face_indices, face_sizes)?;
    Ok(write_obj(&positions, face_indices, face_sizes))
}

/// What `remesh info` reports about a mesh, remeshable or not, as a plain object (the
/// camelCase fields of `MeshInfo`). `face_lines` (OBJ line of each face) improves messages.
///
/// `features` holds the feature figures (`FeatureSummary`: `featureAngle`, `featureEdges`,
/// `sharpEdges`, ..., `problems`) and the feature graph in input vertex ids: `edges`
/// (`Uint32Array` of pairs), `edgeKinds` (`Uint8Array`, bits 1 sharp, 2 boundary,
/// 4 non-manifold, 8 user), `polylineVertices` / `polylineSizes` (`Uint32Array`s),
/// `polylineClosed` (`Uint8Array`, 1 for a loop without corners), `cornerVertices`; and the
/// protecting balls (`features::protect` with its defaults): `protectingBalls` (count, `null`
/// when protection failed, `protectionProblem` says why), `ballCentres` (`Float64Array` of
/// `x, y, z`) and `ballRadii` (`Float64Array`).
/// `feature_angle` defaults to 60°; `feature_edges` are flat vertex pairs (0-based) with the
/// OBJ line of each pair in `feature_edge_lines`. Errors: `"InvalidFeatureAngle"`,
/// `"InvalidFeatureEdges"` (an odd number of ids, or lines not one per pair).
#[wasm_bindgen(js_name = inspect)]
#[allow(clippy::too_many_arguments)] // positional, as wasm-bindgen exports are; js/api.js names them
pub fn inspect(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
    face_lines: Option<Vec<u32>>,
    weld: bool,
    feature_angle: Option<f64>,
    feature_edges: Option<Vec<u32>>,
    feature_edge_lines: Option<Vec<u32>>,
) -> Result<JsValue, JsValue> {
    let mesh = polygon_mesh(positions, face_indices, face_sizes)?;
    let user_edges = user_edges(feature_edges.as_deref(), feature_edge_lines.as_deref())?;
    let options = FeatureOptions {
        angle: feature_angle.unwrap_or(DEFAULT_FEATURE_ANGLE),
    };
    let (info, features, summary, protection) = features::inspect_protected(
        &mesh,
        face_lines.as_deref(),
        &user_edges,
        &ValidateOptions { weld },
        &options,
    )
    .map_err(|e| js_error(e.code(), &e.to_string()))?;
    let result = to_plain(&info)?;
    let graph = to_plain(&summary)?;
    let edges: Vec<u32> = features.edges.iter().flat_map(|e| e.ends).collect();
    let kinds: Vec<u8> = features.edges.iter().map(|e| e.kinds).collect();
    let chain: Vec<u32> = features
        .polylines
        .iter()
        .flat_map(|p| p.vertices.clone())
        .collect();
    let sizes: Vec<u32> = features
        .polylines
        .iter()
        .map(|p| p.vertices.len() as u32)
        .collect();
    let closed: Vec<u8> = features.polylines.iter().map(|p| p.closed as u8).collect();
    for (key, value) in [
        ("edges", u32_array(&edges)),
        ("edgeKinds", Uint8Array::from(&kinds[..]).into()),
        ("polylineVertices", u32_array(&chain)),
        ("polylineSizes", u32_array(&sizes)),
        ("polylineClosed", Uint8Array::from(&closed[..]).into()),
        ("cornerVertices", u32_array(&features.corners)),
    ] {
        let _ = Reflect::set(&graph, &key.into(), &value);
    }
    let balls = protection.map(|p| p.balls).unwrap_or_default();
    let centres: Vec<DVec3> = balls.iter().map(|b| b.centre).collect();
    let radii: Vec<f64> = balls.iter().map(|b| b.radius).collect();
    for (key, value) in [
        ("ballCentres", JsValue::from(flat_positions(&centres))),
        ("ballRadii", Float64Array::from(&radii[..]).into()),
    ] {
        let _ = Reflect::set(&graph, &key.into(), &value);
    }
    let _ = Reflect::set(&result, &"features".into(), &graph);
    Ok(result)
}

/// User feature edges from flat pairs and their optional OBJ lines (`inspect`, `remesh`).
pub(super) fn user_edges(
    pairs: Option<&[u32]>,
    lines: Option<&[u32]>,
) -> Result<Vec<UserEdge>, JsValue> {
    let pairs = pairs.unwrap_or(&[]);
    if pairs.len() % 2 != 0 || lines.is_some_and(|l| l.len() * 2 != pairs.len()) {
        let message = format!(
            "featureEdges must be flat vertex pairs ({} ids is odd) with at most one line per \
             pair",
            pairs.len()
        );
        return Err(js_error("InvalidFeatureEdges", &message));
    }
    let mut edges = UserEdge::from_pairs(pairs);
    if let Some(lines) = lines {
        edges
            .iter_mut()
            .zip(lines)
            .for_each(|(e, &l)| e.line = Some(l));
    }
    Ok(edges)
}

/// The `l` lines of OBJ as flat vertex pairs and the line of each pair (`parseObj`,
/// `parseMesh`: `featureEdges`, `featureEdgeLines`).
pub(super) fn obj_line_pairs(lines: &[crate::input::obj::ObjLine]) -> (JsValue, JsValue) {
    let edges = UserEdge::from_obj_lines(lines);
    let pairs: Vec<u32> = edges.iter().flat_map(|e| e.ends).collect();
    let at: Vec<u32> = edges.iter().map(|e| e.line.unwrap_or(0)).collect();
    (u32_array(&pairs), u32_array(&at))
}
