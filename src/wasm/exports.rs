//! The exported functions, one per crate entry point (see the module docs of `wasm`).
use super::arrays::{
    check_face_layout, flat_positions, object, polygon_mesh, positions_from_flat, to_plain,
    u32_array,
};
use super::error::obj_error;
use crate::input::obj::{parse_obj_bytes, write_obj};
use crate::input::{inspect as inspect_mesh, ValidateOptions};
use wasm_bindgen::prelude::*;

/// Reads OBJ text (UTF-8 bytes): `{ positions: Float64Array, faceIndices: Uint32Array,
/// faceSizes: Uint32Array, faceLines: Uint32Array }` (polygons kept, indices 0-based), or an
/// `"ObjSyntax"` error naming the line.
#[wasm_bindgen(js_name = parseObj)]
pub fn parse_obj(bytes: &[u8]) -> Result<JsValue, JsValue> {
    let parsed = parse_obj_bytes(bytes).map_err(|e| obj_error(&e))?;
    let mesh = &parsed.mesh;
    Ok(object(&[
        ("positions", flat_positions(&mesh.positions).into()),
        ("faceIndices", u32_array(&mesh.face_indices)),
        ("faceSizes", u32_array(&mesh.face_sizes)),
        ("faceLines", u32_array(&parsed.face_lines)),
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
#[wasm_bindgen(js_name = inspect)]
pub fn inspect(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
    face_lines: Option<Vec<u32>>,
    weld: bool,
) -> Result<JsValue, JsValue> {
    let mesh = polygon_mesh(positions, face_indices, face_sizes)?;
    let info = inspect_mesh(&mesh, face_lines.as_deref(), &ValidateOptions { weld });
    to_plain(&info)
}
