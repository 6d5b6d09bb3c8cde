//! STL reading, binary and ASCII (the *StereoLithography Interface Specification*, 3D Systems
//! 1988/1989).
//!
//! Binary STL is an 80-byte header, a little-endian `u32` triangle count `n` and `n` records of
//! 50 bytes (a normal, three corners as `f32` triples, a 2-byte attribute). It is told from
//! ASCII by its size, `84 + 50 n`, not by the word `solid`: many binary exporters start the
//! header with `solid`. ASCII STL is `solid name`, then `facet normal nx ny nz / outer loop /
//! vertex x y z (three or more) / endloop / endfacet` blocks, then `endsolid`; several solids
//! in one file are read one after the other.
//!
//! STL stores every triangle with its own corners, so the corners are welded here, exactly
//! (bit-identical coordinates, `-0` equal to `0`; the rule of `input::weld`): without it every
//! STL would read as a soup of open triangles. Normals are ignored (the orientation comes from
//! the winding, which validation makes consistent and outward anyway).

use super::format::{Format, ReadMesh};
use super::read_error::{fail, Place, ReadError, ReadErrorKind};
use super::text::{float, shown, words, Lines};
use super::weld::weld_exact;
use super::PolygonMesh;
use crate::geom::DVec3;

const HEADER: usize = 80;
const RECORD: u64 = 50;

/// True when `bytes` has exactly the size of a binary STL with the count in its header.
pub fn is_binary_stl(bytes: &[u8]) -> bool {
    bytes.len() >= HEADER + 4 && binary_size(bytes) == Some(bytes.len() as u64)
}

/// `84 + 50 n` for the count `n` in the header.
fn binary_size(bytes: &[u8]) -> Option<u64> {
    let count = u32::from_le_bytes(bytes.get(HEADER..HEADER + 4)?.try_into().ok()?);
    Some(HEADER as u64 + 4 + RECORD * count as u64)
}

/// Reads binary or ASCII STL (see the module docs).
pub fn read_stl(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let text = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let starts_solid = text
        .trim_ascii_start()
        .get(..5)
        .is_some_and(|w| w.eq_ignore_ascii_case(b"solid"));
    if !is_binary_stl(bytes) && starts_solid && is_text(text) {
        read_ascii(text)
    } else {
        read_binary(bytes)
    }
}

/// No NUL or other control bytes but white space in the first kilobytes.
fn is_text(bytes: &[u8]) -> bool {
    bytes[..bytes.len().min(4096)]
        .iter()
        .all(|&b| b >= 0x20 || b.is_ascii_whitespace())
}

fn read_binary(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let truncated = |offset: u64, message: String| {
        fail(
            ReadErrorKind::StlTruncated,
            Format::Stl,
            Place::Byte(offset),
            message,
        )
    };
    let Some(size) = binary_size(bytes) else {
        return Err(truncated(
            bytes.len() as u64,
            format!(
                "binary STL needs an 84-byte header with the triangle count, the file has {} bytes",
                bytes.len()
            ),
        ));
    };
    let count = (size - 84) / RECORD;
    let len = bytes.len() as u64;
    if len < size {
        let complete = (len - 84) / RECORD;
        if !plausible_binary(bytes, size, complete) {
            return Err(ReadError {
                kind: ReadErrorKind::UnknownFormat,
                file: String::new(),
                format: None,
                place: Place::File,
                message: format!(
                    "not an STL file: not ASCII STL (no `solid` text), and as binary STL its \
                     header announces {count} triangles ({size} bytes) but the file has {len} \
                     bytes and its first records are not triangles"
                ),
            });
        }
        return Err(truncated(
            84 + complete * RECORD,
            format!(
                "binary STL ends after {complete} of the {count} triangles its header announces \
                 ({len} bytes, {size} expected)"
            ),
        ));
    }
    let mut corners = Vec::with_capacity(count as usize * 3);
    for record in bytes[84..size as usize].chunks_exact(RECORD as usize) {
        for corner in 0..3 {
            let at = 12 + 12 * corner;
            let c = |k: usize| {
                let b = &record[at + 4 * k..at + 4 * k + 4];
                f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64
            };
            corners.push(DVec3::new(c(0), c(1), c(2)));
        }
    }
    let mut notes = vec![format!("binary STL, {count} triangles")];
    if len > size {
        notes.push(format!(
            "{} bytes after the last triangle ignored",
            len - size
        ));
    }
    Ok(welded(corners, vec![3; count as usize], None, notes))
}

/// Whether a binary STL shorter than its header says (`size` bytes, `complete` records present)
/// looks like a truncated STL rather than other bytes: a count at most 100 times what the
/// file holds and finite coordinates in the complete records. Random bytes announce about
/// 2^31 triangles and hold a NaN or infinity in one of every 128 floats.
fn plausible_binary(bytes: &[u8], size: u64, complete: u64) -> bool {
    let len = bytes.len() as u64;
    let finite = bytes[84..(84 + complete * RECORD) as usize]
        .chunks_exact(RECORD as usize)
        .all(|r| {
            r[..48]
                .chunks_exact(4)
                .all(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]).is_finite())
        });
    size <= len.saturating_mul(100) && finite
}

/// The ASCII reader: a small state machine over the keywords.
fn read_ascii(text: &[u8]) -> Result<ReadMesh, ReadError> {
    let mut corners = Vec::new();
    let mut sizes = Vec::new();
    let mut face_lines = Vec::new();
    let mut state = Ascii::Outside;
    let mut in_loop = 0u32;
    let mut lines = Lines::new(text);
    for (line, raw) in lines.by_ref() {
        let syntax = |message: String| {
            fail(
                ReadErrorKind::StlSyntax,
                Format::Stl,
                Place::Line(line),
                message,
            )
        };
        let mut w = words(raw);
        let Some(keyword) = w.next() else { continue };
        let keyword = keyword.to_ascii_lowercase();
        let expected = |want: &str| syntax(format!("expected {want}, found {:?}", shown(&keyword)));
        state = match (state, keyword.as_slice()) {
            (Ascii::Outside, b"solid") => Ascii::Solid,
            (Ascii::Solid, b"endsolid") => Ascii::Outside,
            (Ascii::Solid, b"facet") => {
                face_lines.push(line);
                Ascii::Facet
            }
            (Ascii::Facet, b"outer") => {
                in_loop = 0;
                Ascii::Loop
            }
            (Ascii::Loop, b"vertex") => {
                let mut c = [0.0; 3];
                for (k, value) in c.iter_mut().enumerate() {
                    let word = w
                        .next()
                        .ok_or_else(|| syntax(format!("vertex has {k} coordinates, not 3")))?;
                    *value = float(word, "vertex coordinates").map_err(&syntax)?;
                }
                corners.push(DVec3::from_array(c));
                in_loop += 1;
                Ascii::Loop
            }
            (Ascii::Loop, b"endloop") => {
                if in_loop < 3 {
                    return Err(syntax(format!(
                        "a facet loop needs at least 3 vertices, this one has {in_loop}"
                    )));
                }
                sizes.push(in_loop);
                Ascii::EndLoop
            }
            (Ascii::EndLoop, b"endfacet") => Ascii::Solid,
            (Ascii::Outside, _) => return Err(expected("solid")),
            (Ascii::Solid, _) => return Err(expected("facet or endsolid")),
            (Ascii::Facet, _) => return Err(expected("outer loop")),
            (Ascii::Loop, _) => return Err(expected("vertex or endloop")),
            (Ascii::EndLoop, _) => return Err(expected("endfacet")),
        };
    }
    if state != Ascii::Outside {
        return Err(fail(
            ReadErrorKind::StlSyntax,
            Format::Stl,
            Place::Line(lines.line()),
            "the file ends inside a solid (no endsolid)".into(),
        ));
    }
    let notes = vec![format!("ASCII STL, {} facets", sizes.len())];
    Ok(welded(corners, sizes, Some(face_lines), notes))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ascii {
    Outside,
    Solid,
    Facet,
    Loop,
    EndLoop,
}

/// The mesh of the corners, welded exactly, with a note on the welding.
fn welded(
    corners: Vec<DVec3>,
    face_sizes: Vec<u32>,
    face_lines: Option<Vec<u32>>,
    mut notes: Vec<String>,
) -> ReadMesh {
    let (representative, _) = weld_exact(&corners);
    let mut new_id = vec![u32::MAX; corners.len()];
    let mut positions = Vec::new();
    let mut face_indices = Vec::with_capacity(corners.len());
    for &first in &representative {
        let first = first as usize;
        if new_id[first] == u32::MAX {
            new_id[first] = positions.len() as u32;
            positions.push(corners[first]);
        }
        face_indices.push(new_id[first]);
    }
    notes.push(format!(
        "{} corners welded exactly to {} vertices",
        corners.len(),
        positions.len()
    ));
    ReadMesh {
        mesh: PolygonMesh {
            positions,
            face_indices,
            face_sizes,
        },
        face_lines,
        notes,
        ..ReadMesh::default()
    }
}
