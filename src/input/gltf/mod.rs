//! glTF 2.0 reading (Khronos, *glTF 2.0 Specification*): the JSON form with its buffers
//! embedded as base64 `data:` URIs, and the binary GLB container (§4.4: a 12-byte header
//! `glTF`, version 2, length; a JSON chunk; an optional BIN chunk).
//!
//! What is read: every primitive of every mesh that the default scene (`scene`, else the
//! first) reaches through its node tree, in world coordinates. A node's transform is its
//! `matrix` (column-major) or `T · R · S` from `translation`, `rotation` (a unit quaternion)
//! and `scale`, composed from the root down. A transform with a negative determinant mirrors
//! the mesh, which would turn it inside out, so its triangles are flipped (§3.7.4).
//! Triangles, triangle strips and fans are read (strip and fan triangles per §3.7.2.1);
//! points and lines are skipped with a note. Positions may be floats or (normalised)
//! integers (`KHR_mesh_quantization`), and sparse accessors are applied.
//!
//! What is refused, clearly: buffers in other files (`GltfExternalData`: the page and the
//! package get only one file), and Draco or meshopt compression (`GltfUnsupported`). Each
//! primitive has its own vertices, as in the file; welding in validation joins primitives
//! that share positions. Materials, normals, UVs, skins and animations are ignored.

mod accessor;
mod scene;

use super::format::{Format, ReadMesh};
use super::read_error::{fail, Place, ReadError, ReadErrorKind};
use serde_json::Value;

/// Reads glTF JSON (buffers embedded as `data:` URIs).
pub fn read_gltf(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    read_document(bytes, None, Format::Gltf).map_err(|e| with_format(e, Format::Gltf))
}

/// Reads a GLB file.
pub fn read_glb(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let bad = |offset: u64, message: String| {
        fail(
            ReadErrorKind::GlbBadMagic,
            Format::Glb,
            Place::Byte(offset),
            message,
        )
    };
    let truncated = |offset: u64, message: String| {
        fail(
            ReadErrorKind::GlbTruncated,
            Format::Glb,
            Place::Byte(offset),
            message,
        )
    };
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    if !bytes.starts_with(b"glTF") {
        return Err(bad(
            0,
            "a GLB file starts with the magic bytes \"glTF\"".into(),
        ));
    }
    let (Some(version), Some(length)) = (word(4), word(8)) else {
        return Err(truncated(
            bytes.len() as u64,
            "the file ends inside the 12-byte header".into(),
        ));
    };
    if version != 2 {
        return Err(bad(
            4,
            format!("GLB version {version}; only glTF 2.0 is read"),
        ));
    }
    if length as u64 > bytes.len() as u64 {
        return Err(truncated(
            bytes.len() as u64,
            format!(
                "the header says {length} bytes, the file has {}",
                bytes.len()
            ),
        ));
    }
    // The chunks are read within the length the header declares, their headers included.
    let bytes = &bytes[..length as usize];
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let mut chunks = Vec::new();
    let mut at = 12usize;
    while at < bytes.len() {
        let (Some(chunk_length), Some(chunk_type)) = (word(at), word(at + 4)) else {
            return Err(truncated(
                at as u64,
                "the file ends inside a chunk header".into(),
            ));
        };
        let start = at + 8;
        let Some(data) = start
            .checked_add(chunk_length as usize)
            .and_then(|end| bytes.get(start..end))
        else {
            return Err(truncated(
                at as u64,
                format!(
                    "a chunk of {chunk_length} bytes at byte {at} goes beyond the {} bytes of the file",
                    bytes.len()
                ),
            ));
        };
        chunks.push((at, chunk_type, data));
        at = start + data.len();
    }
    const JSON: u32 = 0x4E4F_534A;
    const BIN: u32 = 0x004E_4942;
    let Some(&(_, JSON, json)) = chunks.first() else {
        return Err(bad(
            12,
            "the first chunk of a GLB file must be its JSON".into(),
        ));
    };
    let bin = chunks
        .get(1)
        .filter(|(_, kind, _)| *kind == BIN)
        .map(|(_, _, data)| *data);
    read_document(json, bin, Format::Glb).map_err(|e| with_format(e, Format::Glb))
}

fn with_format(mut e: ReadError, format: Format) -> ReadError {
    e.format = Some(format);
    e
}

/// The compression extensions whose data this reader cannot decode.
const COMPRESSION: [&str; 3] = [
    "KHR_draco_mesh_compression",
    "EXT_meshopt_compression",
    "KHR_meshopt_compression",
];

fn read_document(json: &[u8], bin: Option<&[u8]>, format: Format) -> Result<ReadMesh, ReadError> {
    let root: Value = serde_json::from_slice(json).map_err(|e| {
        fail(
            ReadErrorKind::GltfJson,
            format,
            Place::Line(e.line() as u32),
            format!("not valid JSON (column {}): {e}", e.column()),
        )
    })?;
    if !root.is_object() {
        return Err(invalid("the document", "is not a JSON object".into()));
    }
    let version = root
        .get("asset")
        .and_then(|a| a.get("version"))
        .and_then(Value::as_str)
        .ok_or_else(|| invalid("asset", "has no version".into()))?;
    if !version.starts_with("2.") {
        return Err(fail(
            ReadErrorKind::GltfUnsupported,
            format,
            Place::Object("asset.version".into()),
            format!("glTF version {version}; only 2.x is read"),
        ));
    }
    for required in root
        .get("extensionsRequired")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        if let Some(name) = required.as_str().filter(|n| COMPRESSION.contains(n)) {
            return Err(fail(
                ReadErrorKind::GltfUnsupported,
                format,
                Place::Object("extensionsRequired".into()),
                format!(
                    "the meshes are compressed with {name}, which this reader does not decode; \
                     export without compression"
                ),
            ));
        }
    }
    let json = Json { root: &root };
    let buffers = accessor::Buffers::new(&json, bin)?;
    scene::read_scene(&json, &buffers)
}

/// The parsed JSON with typed getters that name the object in their errors.
pub(super) struct Json<'a> {
    root: &'a Value,
}

impl<'a> Json<'a> {
    /// The top-level array `name` (empty when absent).
    pub(super) fn array(&self, name: &str) -> &'a [Value] {
        self.root
            .get(name)
            .and_then(Value::as_array)
            .map_or(&[], Vec::as_slice)
    }

    /// A non-negative integer field, `None` when absent.
    pub(super) fn usize_field(
        &self,
        object: &Value,
        name: &str,
        place: &str,
    ) -> Result<Option<usize>, ReadError> {
        match object.get(name) {
            None => Ok(None),
            Some(value) => value
                .as_u64()
                .and_then(|v| usize::try_from(v).ok())
                .map(Some)
                .ok_or_else(|| {
                    invalid(
                        place,
                        format!("{name} is not a non-negative integer (or too large)"),
                    )
                }),
        }
    }

    pub(super) fn root(&self) -> &'a Value {
        self.root
    }
}

/// `GltfInvalid` at `place` (the format is set by the caller).
pub(super) fn invalid(place: &str, message: String) -> ReadError {
    fail(
        ReadErrorKind::GltfInvalid,
        Format::Gltf,
        Place::Object(place.to_string()),
        message,
    )
}
