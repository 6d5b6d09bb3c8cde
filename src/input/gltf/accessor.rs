//! glTF buffers, buffer views and accessors (glTF 2.0 specification, §3.6): from the JSON
//! objects to numbers, with every index and byte range checked so that a bad file is an error
//! naming the object, never an out-of-bounds read.

use super::{invalid, Json};
use crate::input::format::Format;
use crate::input::read_error::{fail, Place, ReadError, ReadErrorKind};
use base64::Engine;
use serde_json::Value;

/// The bytes of each buffer: `None` for one in another file (an error when it is used).
pub(super) struct Buffers {
    data: Vec<Result<Vec<u8>, String>>,
}

impl Buffers {
    /// Decodes the `data:` URI buffers; `glb_bin` is the BIN chunk of a GLB.
    pub(super) fn new(json: &Json, glb_bin: Option<&[u8]>) -> Result<Buffers, ReadError> {
        let mut data = Vec::new();
        for (i, buffer) in json.array("buffers").iter().enumerate() {
            let place = format!("buffers[{i}]");
            let length = json.usize_field(buffer, "byteLength", &place)?.unwrap_or(0);
            let bytes = match buffer.get("uri") {
                None => match (i, glb_bin) {
                    (0, Some(bin)) => Ok(bin.to_vec()),
                    _ => Err(format!(
                        "{place} has no uri and is not the binary chunk of a GLB file"
                    )),
                },
                Some(Value::String(uri)) => match decode_data_uri(uri) {
                    Some(Ok(bytes)) => Ok(bytes),
                    Some(Err(e)) => {
                        return Err(invalid(&place, format!("bad base64 in its data URI: {e}")))
                    }
                    None => Err(format!(
                        "the data is in another file ({:?}); only buffers embedded as base64 \
                         data: URIs or in a GLB are read, so convert the model to .glb",
                        uri.chars().take(60).collect::<String>()
                    )),
                },
                Some(_) => return Err(invalid(&place, "uri is not a string".into())),
            };
            if let Ok(bytes) = &bytes {
                if bytes.len() < length {
                    return Err(invalid(
                        &place,
                        format!("holds {} bytes, its byteLength is {length}", bytes.len()),
                    ));
                }
            }
            data.push(bytes);
        }
        Ok(Buffers { data })
    }

    fn get(&self, index: usize, place: &str) -> Result<&[u8], ReadError> {
        match self.data.get(index) {
            None => Err(invalid(place, format!("buffer {index} does not exist"))),
            Some(Ok(bytes)) => Ok(bytes),
            Some(Err(message)) => Err(fail(
                ReadErrorKind::GltfExternalData,
                Format::Gltf,
                Place::Object(format!("buffers[{index}]")),
                message.clone(),
            )),
        }
    }
}

/// The bytes of a `data:[...];base64,` URI; `None` for any other URI.
fn decode_data_uri(uri: &str) -> Option<Result<Vec<u8>, base64::DecodeError>> {
    let rest = uri.strip_prefix("data:")?;
    let (media, payload) = rest.split_once(',')?;
    if !media.ends_with(";base64") {
        return None;
    }
    Some(base64::engine::general_purpose::STANDARD.decode(payload.trim_end()))
}

/// Component types of the specification.
fn component_size(component_type: u64) -> Option<usize> {
    match component_type {
        5120 | 5121 => Some(1),
        5122 | 5123 => Some(2),
        5125 | 5126 => Some(4),
        _ => None,
    }
}

/// One component at `bytes[0..size]`, normalised to [-1, 1] / [0, 1] when asked (§3.11).
fn component(bytes: &[u8], component_type: u64, normalized: bool) -> f64 {
    let (value, max) = match component_type {
        5120 => (bytes[0] as i8 as f64, 127.0),
        5121 => (bytes[0] as f64, 255.0),
        5122 => (i16::from_le_bytes([bytes[0], bytes[1]]) as f64, 32767.0),
        5123 => (u16::from_le_bytes([bytes[0], bytes[1]]) as f64, 65535.0),
        5125 => (
            u32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as f64,
            u32::MAX as f64,
        ),
        _ => return f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as f64,
    };
    if normalized {
        (value / max).max(-1.0)
    } else {
        value
    }
}

/// Reads `count` elements of `components` numbers each from a buffer view, at `offset` in it,
/// checking the byte range. Returns them flat.
#[allow(clippy::too_many_arguments)]
fn read_elements(
    json: &Json,
    buffers: &Buffers,
    view_index: usize,
    offset: usize,
    count: usize,
    components: usize,
    component_type: u64,
    normalized: bool,
    place: &str,
) -> Result<Vec<f64>, ReadError> {
    let view_place = format!("bufferViews[{view_index}]");
    let view = json
        .array("bufferViews")
        .get(view_index)
        .ok_or_else(|| invalid(place, format!("buffer view {view_index} does not exist")))?;
    let buffer_index = json
        .usize_field(view, "buffer", &view_place)?
        .ok_or_else(|| invalid(&view_place, "has no buffer".into()))?;
    let buffer = buffers.get(buffer_index, &view_place)?;
    let view_offset = json
        .usize_field(view, "byteOffset", &view_place)?
        .unwrap_or(0);
    let view_length = json
        .usize_field(view, "byteLength", &view_place)?
        .ok_or_else(|| invalid(&view_place, "has no byteLength".into()))?;
    let view_bytes = view_offset
        .checked_add(view_length)
        .and_then(|end| buffer.get(view_offset..end))
        .ok_or_else(|| {
            invalid(
                &view_place,
                format!(
                    "bytes {view_offset}..{} are beyond its buffer of {} bytes",
                    view_offset as u64 + view_length as u64,
                    buffer.len()
                ),
            )
        })?;
    let size = component_size(component_type)
        .ok_or_else(|| invalid(place, format!("unknown componentType {component_type}")))?;
    let element = size * components;
    let stride = json
        .usize_field(view, "byteStride", &view_place)?
        .unwrap_or(element);
    if stride < element {
        return Err(invalid(
            &view_place,
            format!("byteStride {stride} is smaller than an element ({element} bytes)"),
        ));
    }
    if count == 0 {
        return Ok(Vec::new());
    }
    // In u128: a count and a stride from the file can overflow u64 (and usize on wasm32).
    let needed = (count as u128 - 1) * stride as u128 + element as u128 + offset as u128;
    if needed > view_bytes.len() as u128 {
        return Err(invalid(
            place,
            format!(
                "{count} elements need {needed} bytes of {view_place}, which has {}",
                view_bytes.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(count * components);
    for i in 0..count {
        let start = offset + i * stride;
        for c in 0..components {
            let at = start + c * size;
            out.push(component(
                &view_bytes[at..at + size],
                component_type,
                normalized,
            ));
        }
    }
    Ok(out)
}

/// The numbers of accessor `index`, flat, with its number of components per element, which
/// must be `components` (`type` `SCALAR` = 1, `VEC3` = 3). Sparse accessors are applied.
pub(super) fn read_accessor(
    json: &Json,
    buffers: &Buffers,
    index: usize,
    components: usize,
) -> Result<Vec<f64>, ReadError> {
    let place = format!("accessors[{index}]");
    let accessor = json
        .array("accessors")
        .get(index)
        .ok_or_else(|| invalid(&place, "does not exist".into()))?;
    let kind = accessor.get("type").and_then(Value::as_str).unwrap_or("");
    let expected = if components == 1 { "SCALAR" } else { "VEC3" };
    if kind != expected {
        return Err(invalid(
            &place,
            format!("type is {kind:?}, {expected} expected"),
        ));
    }
    let component_type = accessor
        .get("componentType")
        .and_then(Value::as_u64)
        .ok_or_else(|| invalid(&place, "has no componentType".into()))?;
    let normalized = accessor.get("normalized").and_then(Value::as_bool) == Some(true);
    let count = json
        .usize_field(accessor, "count", &place)?
        .ok_or_else(|| invalid(&place, "has no count".into()))?;
    let offset = json
        .usize_field(accessor, "byteOffset", &place)?
        .unwrap_or(0);
    let mut values = match json.usize_field(accessor, "bufferView", &place)? {
        Some(view) => read_elements(
            json,
            buffers,
            view,
            offset,
            count,
            components,
            component_type,
            normalized,
            &place,
        )?,
        None => {
            // No buffer view: all zeros (then sparse values), but not more than the file
            // could describe sparsely.
            if count > 1 << 20 {
                return Err(invalid(
                    &place,
                    format!("{count} elements without a bufferView"),
                ));
            }
            vec![0.0; count * components]
        }
    };
    if let Some(sparse) = accessor.get("sparse") {
        apply_sparse(
            json,
            buffers,
            sparse,
            &mut values,
            components,
            component_type,
            normalized,
            &place,
        )?;
    }
    Ok(values)
}

#[allow(clippy::too_many_arguments)]
fn apply_sparse(
    json: &Json,
    buffers: &Buffers,
    sparse: &Value,
    values: &mut [f64],
    components: usize,
    component_type: u64,
    normalized: bool,
    place: &str,
) -> Result<(), ReadError> {
    let place = format!("{place}.sparse");
    let count = json
        .usize_field(sparse, "count", &place)?
        .ok_or_else(|| invalid(&place, "has no count".into()))?;
    let part = |name: &str| {
        sparse
            .get(name)
            .ok_or_else(|| invalid(&place, format!("has no {name}")))
    };
    let (indices, new_values) = (part("indices")?, part("values")?);
    let view_of = |v: &Value, name: &str| {
        json.usize_field(v, "bufferView", &format!("{place}.{name}"))?
            .ok_or_else(|| invalid(&place, format!("{name} has no bufferView")))
    };
    let index_type = indices
        .get("componentType")
        .and_then(Value::as_u64)
        .unwrap_or(0);
    // §3.6.2.3: sparse indices are unsigned bytes, shorts or ints (never floats, whose
    // values would not be indices).
    if ![5121, 5123, 5125].contains(&index_type) {
        return Err(invalid(
            &place,
            format!("indices componentType {index_type} is not 5121, 5123 or 5125"),
        ));
    }
    let at = read_elements(
        json,
        buffers,
        view_of(indices, "indices")?,
        json.usize_field(indices, "byteOffset", &place)?
            .unwrap_or(0),
        count,
        1,
        index_type,
        false,
        &place,
    )?;
    let replacement = read_elements(
        json,
        buffers,
        view_of(new_values, "values")?,
        json.usize_field(new_values, "byteOffset", &place)?
            .unwrap_or(0),
        count,
        components,
        component_type,
        normalized,
        &place,
    )?;
    for (k, &i) in at.iter().enumerate() {
        let i = i as usize;
        let target = i
            .checked_mul(components)
            .and_then(|start| values.get_mut(start..start.checked_add(components)?))
            .ok_or_else(|| invalid(&place, format!("index {i} is beyond the accessor")))?;
        target.copy_from_slice(&replacement[k * components..(k + 1) * components]);
    }
    Ok(())
}
