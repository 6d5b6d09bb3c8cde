//! The format exports: `parseMesh` (any input format, through `input::read_mesh`) and
//! `writeMesh` (OBJ, STL, PLY, OFF bytes, through `input::write_mesh`).
use super::arrays::{check_face_layout, flat_positions, object, positions_from_flat, u32_array};
use super::error::{js_error, read_error};
use crate::input::{read_mesh, write_mesh, Format};
use js_sys::{Array, Uint8Array};
use wasm_bindgen::prelude::*;

/// The format named `name` (`"stl"`, case-insensitive); error `"InvalidOptions"` otherwise.
fn format_named(name: &str) -> Result<Format, JsValue> {
    Format::from_id(name).ok_or_else(|| {
        js_error(
            "InvalidOptions",
            &format!("unknown format {name:?}: obj, stl, ply, off, gltf or glb"),
        )
    })
}

/// Reads a mesh file of any format: `{ positions: Float64Array, faceIndices: Uint32Array,
/// faceSizes: Uint32Array, faceLines: Uint32Array | undefined, format: "stl" | ...,
/// notes: string[], featureEdges: Uint32Array, featureEdgeLines: Uint32Array }` (the OBJ
/// `l` lines as vertex pairs with the line of each; empty for other formats). `format` overrides detection (by content, then by the extension of
/// `name`). Errors carry the codes of `ReadErrorKind` and the place (`line`, `byteOffset` or
/// `object`).
#[wasm_bindgen(js_name = parseMesh)]
pub fn parse_mesh(
    bytes: &[u8],
    format: Option<String>,
    name: Option<String>,
) -> Result<JsValue, JsValue> {
    let format = format.as_deref().map(format_named).transpose()?;
    let name = name.unwrap_or_default();
    let (format, read) = read_mesh(bytes, &name, format).map_err(|e| read_error(&e))?;
    let mesh = &read.mesh;
    let notes: Array = read.notes.iter().map(|n| JsValue::from_str(n)).collect();
    let (feature_edges, feature_edge_lines) = super::exports::obj_line_pairs(&read.obj_lines);
    Ok(object(&[
        ("positions", flat_positions(&mesh.positions).into()),
        ("faceIndices", u32_array(&mesh.face_indices)),
        ("faceSizes", u32_array(&mesh.face_sizes)),
        (
            "faceLines",
            read.face_lines
                .as_deref()
                .map_or(JsValue::UNDEFINED, u32_array),
        ),
        ("format", format.id().into()),
        ("notes", notes.into()),
        ("featureEdges", feature_edges),
        ("featureEdgeLines", feature_edge_lines),
    ]))
}

/// The bytes of a polygon mesh in flat buffers as `format` (`"obj"`, `"stl"` (binary),
/// `"ply"` (binary), `"off"`); `"UnsupportedFormat"` for glTF/GLB.
#[wasm_bindgen(js_name = writeMesh)]
pub fn write_mesh_bytes(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
    format: &str,
) -> Result<Uint8Array, JsValue> {
    let format = format_named(format)?;
    let positions = positions_from_flat(positions)?;
    check_face_layout(face_indices, face_sizes)?;
    let bytes = write_mesh(format, &positions, face_indices, face_sizes)
        .map_err(|message| js_error("UnsupportedFormat", &message))?;
    Ok(Uint8Array::from(&bytes[..]))
}
