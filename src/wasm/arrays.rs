//! Conversions between JavaScript's flat typed arrays and the crate's types.
//!
//! Positions are flat `x, y, z` triples (`Float64Array`); polygons are flat vertex indices
//! (`Uint32Array`) with one size per face, the layout of [`PolygonMesh`].
use super::error::js_error;
use crate::geom::DVec3;
use crate::input::polygons::layout_is_consistent;
use crate::input::PolygonMesh;
use js_sys::{Float64Array, Object, Reflect, Uint32Array};
use wasm_bindgen::JsValue;

/// Positions from flat `x, y, z` triples; error `"VertexLayout"` when the length is not a
/// multiple of 3.
pub fn positions_from_flat(flat: &[f64]) -> Result<Vec<DVec3>, JsValue> {
    if flat.len() % 3 != 0 {
        let message = format!(
            "vertex positions must be flat x, y, z triples: {} numbers is not a multiple of 3",
            flat.len()
        );
        return Err(js_error("VertexLayout", &message));
    }
    Ok(flat
        .chunks_exact(3)
        .map(|p| DVec3::new(p[0], p[1], p[2]))
        .collect())
}

/// A polygon mesh from flat buffers. The face layout (sizes adding up to the indices) is
/// checked by validation (`"FaceLayout"`), so that `inspect` can report it too.
pub fn polygon_mesh(
    positions: &[f64],
    face_indices: &[u32],
    face_sizes: &[u32],
) -> Result<PolygonMesh, JsValue> {
    Ok(PolygonMesh {
        positions: positions_from_flat(positions)?,
        face_indices: face_indices.to_vec(),
        face_sizes: face_sizes.to_vec(),
    })
}

/// Error `"FaceLayout"` when the face sizes do not add up to the number of face indices: the
/// writers take a layout as given, so `writeObj` and `writeMesh` check it first (validation
/// reports it for `inspect` and `remesh`).
pub fn check_face_layout(face_indices: &[u32], face_sizes: &[u32]) -> Result<(), JsValue> {
    if layout_is_consistent(face_indices, face_sizes) {
        return Ok(());
    }
    let total: u64 = face_sizes.iter().map(|&s| s as u64).sum();
    let message = format!(
        "the face sizes add up to {total}, but there are {} face indices",
        face_indices.len()
    );
    Err(js_error("FaceLayout", &message))
}

/// Flat `x, y, z` triples as a `Float64Array`.
pub fn flat_positions(positions: &[DVec3]) -> Float64Array {
    let flat: Vec<f64> = positions.iter().flat_map(|p| p.to_array()).collect();
    Float64Array::from(&flat[..])
}

/// A plain object `{ key: value, ... }`.
pub fn object(fields: &[(&str, JsValue)]) -> JsValue {
    let object = Object::new();
    for (key, value) in fields {
        // Setting a property on a fresh plain object cannot fail.
        let _ = Reflect::set(&object, &(*key).into(), value);
    }
    object.into()
}

/// A `Uint32Array` copy of `values`.
pub fn u32_array(values: &[u32]) -> JsValue {
    Uint32Array::from(values).into()
}

/// A serde value as a plain JS object, exactly as its JSON would read (`remesh info --json`):
/// maps as objects with string keys (JS object keys are strings, so the integer keys of a
/// histogram become `"3"`, `"4"`), `None` as `null`. Going through `serde_json::Value` does
/// that key conversion; the records are small. Error code `"Internal"` if it fails (a bug).
pub fn to_plain<T: serde::Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    let internal = |e: &dyn std::fmt::Display| {
        js_error(
            "Internal",
            &format!("could not convert a result to JS: {e}"),
        )
    };
    let json = serde_json::to_value(value).map_err(|e| internal(&e))?;
    let serializer = serde_wasm_bindgen::Serializer::json_compatible();
    serde::Serialize::serialize(&json, &serializer).map_err(|e| internal(&e))
}
