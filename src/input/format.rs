//! The one entry point for mesh files: [`read_mesh`] tells the format (by content first, then
//! by extension, unless the caller names it) and runs its reader; [`Format`] names the formats.
//!
//! Content beats the extension because files are often misnamed (`.stl` files that are really
//! ASCII or binary, a `.gltf` that is a GLB). The tests are magic numbers where a format has
//! one (`glTF` for GLB, `ply` for PLY, `OFF`/`COFF`/`NOFF` for OFF, a JSON object with an
//! `asset` for glTF) and, for binary STL, the size: an 80-byte header, a triangle count `n`
//! and exactly `84 + 50 n` bytes. The word `solid` proves nothing (many binary STL headers
//! start with it), so an ASCII STL is recognised by `solid` *and* a `facet` keyword. OBJ has no
//! signature; text with a `v` statement is OBJ when no signature matched. Only then does the
//! extension decide (a truncated binary STL has neither signature nor size).

use super::read_error::{ReadError, ReadErrorKind};
use super::{gltf, obj, off, ply, stl, PolygonMesh};

/// A mesh file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// Wavefront OBJ (text).
    Obj,
    /// STL, binary or ASCII.
    Stl,
    /// PLY, ASCII or binary (little or big endian).
    Ply,
    /// OFF (and its COFF, NOFF, ... variants; text).
    Off,
    /// glTF 2.0 JSON, with embedded (`data:` URI) buffers.
    Gltf,
    /// glTF 2.0 binary container.
    Glb,
}

impl Format {
    /// Every format, in the order of the docs.
    pub const ALL: [Format; 6] = [
        Format::Obj,
        Format::Stl,
        Format::Ply,
        Format::Off,
        Format::Gltf,
        Format::Glb,
    ];

    /// Display name, e.g. `"STL"`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "OBJ",
            Format::Stl => "STL",
            Format::Ply => "PLY",
            Format::Off => "OFF",
            Format::Gltf => "glTF",
            Format::Glb => "GLB",
        }
    }

    /// The lower-case name used by `--format`, the JS API and file extensions (`"stl"`).
    pub fn id(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Stl => "stl",
            Format::Ply => "ply",
            Format::Off => "off",
            Format::Gltf => "gltf",
            Format::Glb => "glb",
        }
    }

    /// The format named `name` (case-insensitive id, e.g. `"PLY"`), if any.
    pub fn from_id(name: &str) -> Option<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.id().eq_ignore_ascii_case(name))
    }

    /// The format a file name's extension says, if any.
    pub fn from_path(path: &str) -> Option<Format> {
        let (_, extension) = path.rsplit_once('.')?;
        if extension.contains(['/', '\\']) {
            return None;
        }
        Format::from_id(extension)
    }

    /// True for the formats `write_mesh` can write.
    pub fn writable(self) -> bool {
        !matches!(self, Format::Gltf | Format::Glb)
    }
}

/// A mesh as read from a file: polygons, where each face is in the file when known, and notes
/// on what was read or skipped.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadMesh {
    /// Positions and polygons (0-based indices).
    pub mesh: PolygonMesh,
    /// The 1-based line of each face, for text formats that have one face per line.
    pub face_lines: Option<Vec<u32>>,
    /// What was read, e.g. `"binary STL, 192 triangles; 576 corners welded to 96 vertices"`,
    /// and what was skipped (extra PLY properties, glTF point primitives, ...).
    pub notes: Vec<String>,
    /// The polylines of OBJ `l` statements, with their lines: the user's feature edges
    /// (`crate::features`). Empty for the other formats.
    pub obj_lines: Vec<obj::ObjLine>,
}

/// Reads a mesh file. `name` is the file name (used for the extension and in errors; may be
/// empty); `format`, when given, overrides detection.
pub fn read_mesh(
    bytes: &[u8],
    name: &str,
    format: Option<Format>,
) -> Result<(Format, ReadMesh), ReadError> {
    let format = match format.or_else(|| detect(bytes, name)) {
        Some(format) => format,
        None => {
            return Err(ReadError {
                kind: ReadErrorKind::UnknownFormat,
                file: name.to_string(),
                format: None,
                place: super::read_error::Place::File,
                message: "not a mesh file this program reads (OBJ, STL, PLY, OFF, glTF, GLB): \
                          neither the content nor the extension tells the format"
                    .into(),
            })
        }
    };
    let read = match format {
        Format::Obj => read_obj(bytes),
        Format::Stl => stl::read_stl(bytes),
        Format::Ply => ply::read_ply(bytes),
        Format::Off => off::read_off(bytes),
        Format::Gltf => gltf::read_gltf(bytes),
        Format::Glb => gltf::read_glb(bytes),
    };
    read.map(|mesh| (format, mesh)).map_err(|mut e| {
        e.file = name.to_string();
        e
    })
}

fn read_obj(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let parsed = obj::parse_obj_bytes(bytes).map_err(|e| {
        super::read_error::fail(
            ReadErrorKind::ObjSyntax,
            Format::Obj,
            super::read_error::Place::Line(e.line),
            e.message,
        )
    })?;
    let mut notes = vec![format!(
        "OBJ, {} vertices, {} faces",
        parsed.mesh.positions.len(),
        parsed.mesh.face_count()
    )];
    if !parsed.lines.is_empty() {
        let edges: usize = parsed.lines.iter().map(|l| l.vertices.len() - 1).sum();
        notes.push(format!(
            "{} line elements (l) with {edges} edges, kept as feature edges",
            parsed.lines.len()
        ));
    }
    Ok(ReadMesh {
        mesh: parsed.mesh,
        face_lines: Some(parsed.face_lines),
        notes,
        obj_lines: parsed.lines,
    })
}

/// The format of `bytes`: by content (a signature, else OBJ for text with a vertex
/// statement), then by the extension of `name`.
pub fn detect(bytes: &[u8], name: &str) -> Option<Format> {
    sniff(bytes)
        .or_else(|| looks_like_obj(bytes).then_some(Format::Obj))
        .or_else(|| Format::from_path(name))
}

/// The format the content proves, if any.
pub fn sniff(bytes: &[u8]) -> Option<Format> {
    if bytes.starts_with(b"glTF") {
        return Some(Format::Glb);
    }
    if stl::is_binary_stl(bytes) {
        return Some(Format::Stl);
    }
    let text = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let head = &text[..text.len().min(4096)];
    let first_word = first_word(head);
    if first_word == b"ply" {
        return Some(Format::Ply);
    }
    if off::is_off_keyword(first_word) {
        return Some(Format::Off);
    }
    if first_word.starts_with(b"{") && contains(head, b"\"asset\"") {
        return Some(Format::Gltf);
    }
    if first_word.eq_ignore_ascii_case(b"solid") && contains(head, b"facet") {
        return Some(Format::Stl);
    }
    None
}

/// The first white-space separated word of `text` (after leading white space).
fn first_word(text: &[u8]) -> &[u8] {
    let start = text
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .unwrap_or(text.len());
    let rest = &text[start..];
    let end = rest
        .iter()
        .position(|b| b.is_ascii_whitespace())
        .unwrap_or(rest.len());
    &rest[..end]
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

/// Text (no control bytes but white space) whose first 64 KiB have a line starting with `v `
/// (an OBJ vertex).
fn looks_like_obj(bytes: &[u8]) -> bool {
    let head = &bytes[..bytes.len().min(1 << 16)];
    let text = head.iter().all(|&b| b >= 0x20 || b.is_ascii_whitespace());
    text && head.split(|&b| b == b'\n').any(|line| {
        let line = line.trim_ascii_start();
        line.starts_with(b"v ") || line.starts_with(b"v\t")
    })
}
