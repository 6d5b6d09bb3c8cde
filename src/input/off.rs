//! OFF reading (Object File Format of Geomview; the format of the Princeton Shape Benchmark
//! and many geometry-processing test sets), with its `COFF`, `NOFF`, `CNOFF`, `STOFF`, ...
//! variants.
//!
//! ```text
//! OFF                       (the keyword; prefixes ST, C, N say each vertex line carries
//! V F E                      texture coordinates, a colour or a normal after x y z)
//! x y z [extra]             V vertex lines
//! n i1 ... in [colour]      F face lines, 0-based indices
//! ```
//!
//! The counts may follow the keyword on its line. `#` starts a comment; blank lines are
//! skipped. Each vertex and face is one line, as every writer does; what follows `x y z` on a
//! vertex line and the `n` indices on a face line (colours, normals) is ignored, which reads
//! every prefix variant alike. The 4-dimensional `4OFF`/`nOFF` and binary OFF are refused.

use super::format::{Format, ReadMesh};
use super::read_error::{fail, Place, ReadError, ReadErrorKind};
use super::text::{float, integer, shown, words, Lines};
use super::PolygonMesh;
use crate::geom::DVec3;

/// True for `OFF` with any of the prefixes `ST`, `C`, `N`, `4`, `n` (in that order).
pub fn is_off_keyword(word: &[u8]) -> bool {
    let Some(prefix) = word.strip_suffix(b"OFF") else {
        return false;
    };
    let mut rest = prefix;
    for p in [&b"ST"[..], b"C", b"N", b"4", b"n"] {
        rest = rest.strip_prefix(p).unwrap_or(rest);
    }
    rest.is_empty()
}

/// Reads OFF text (see the module docs).
pub fn read_off(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let err =
        |kind, line: u32, message: String| fail(kind, Format::Off, Place::Line(line), message);
    let mut lines = Lines::new(bytes).filter_map(|(line, raw)| {
        let raw = match raw.iter().position(|&b| b == b'#') {
            Some(i) => &raw[..i],
            None => raw,
        };
        (!raw.trim_ascii().is_empty()).then_some((line, raw))
    });
    let Some((line, header)) = lines.next() else {
        return Err(err(
            ReadErrorKind::OffHeader,
            1,
            "empty file: no OFF keyword".into(),
        ));
    };
    let mut w = words(header);
    let keyword = w.next().unwrap_or_default();
    if !is_off_keyword(keyword) {
        return Err(err(
            ReadErrorKind::OffHeader,
            line,
            format!(
                "expected the keyword OFF (or COFF, NOFF, ...), found {:?}",
                shown(keyword)
            ),
        ));
    }
    if keyword.contains(&b'4') || keyword.contains(&b'n') {
        return Err(err(
            ReadErrorKind::OffHeader,
            line,
            format!(
                "{} is a higher-dimensional OFF; only 3D is read",
                shown(keyword)
            ),
        ));
    }
    let mut counts: Vec<&[u8]> = w.collect();
    let mut counts_line = line;
    if counts
        .first()
        .is_some_and(|w| w.eq_ignore_ascii_case(b"BINARY"))
    {
        return Err(err(
            ReadErrorKind::OffHeader,
            line,
            "binary OFF is not supported".into(),
        ));
    }
    if counts.is_empty() {
        let Some((line, raw)) = lines.next() else {
            return Err(err(
                ReadErrorKind::OffHeader,
                line,
                "the file ends before the vertex and face counts".into(),
            ));
        };
        counts = words(raw).collect();
        counts_line = line;
    }
    if counts.len() < 2 {
        return Err(err(
            ReadErrorKind::OffHeader,
            counts_line,
            "expected the counts: vertices faces [edges]".into(),
        ));
    }
    let count = |word: &[u8], what: &str| -> Result<u64, ReadError> {
        integer(word, what)
            .ok()
            .and_then(|n| u64::try_from(n).ok())
            .ok_or_else(|| {
                err(
                    ReadErrorKind::OffHeader,
                    counts_line,
                    format!("bad {what} {:?}", shown(word)),
                )
            })
    };
    let vertex_count = count(counts[0], "vertex count")?;
    let face_count = count(counts[1], "face count")?;
    let mut last_line = counts_line;
    let mut positions = Vec::with_capacity(vertex_count.min(bytes.len() as u64 / 6) as usize);
    for k in 0..vertex_count {
        let Some((line, raw)) = lines.next() else {
            return Err(err(
                ReadErrorKind::OffCountMismatch,
                last_line,
                format!("the header announces {vertex_count} vertices, the file ends after {k}"),
            ));
        };
        last_line = line;
        let mut w = words(raw);
        let mut c = [0.0; 3];
        for (i, value) in c.iter_mut().enumerate() {
            let word = w.next().ok_or_else(|| {
                err(
                    ReadErrorKind::OffSyntax,
                    line,
                    format!("vertex {} has {i} coordinates, not 3", k + 1),
                )
            })?;
            *value = float(word, "vertex coordinates")
                .map_err(|m| err(ReadErrorKind::OffSyntax, line, m))?;
        }
        positions.push(DVec3::from_array(c));
    }
    let mut face_indices = Vec::new();
    let mut face_sizes = Vec::with_capacity(face_count.min(bytes.len() as u64 / 8) as usize);
    let mut face_lines = Vec::with_capacity(face_sizes.capacity());
    for k in 0..face_count {
        let Some((line, raw)) = lines.next() else {
            return Err(err(
                ReadErrorKind::OffCountMismatch,
                last_line,
                format!("the header announces {face_count} faces, the file ends after {k}"),
            ));
        };
        last_line = line;
        let syntax = |m: String| err(ReadErrorKind::OffSyntax, line, m);
        let mut w = words(raw);
        let n = integer(w.next().unwrap_or_default(), "the face size").map_err(syntax)?;
        let n = u32::try_from(n).map_err(|_| syntax(format!("bad face size {n}")))?;
        for i in 0..n {
            let word = w.next().ok_or_else(|| {
                syntax(format!("face {} announces {n} vertices but has {i}", k + 1))
            })?;
            let index = integer(word, "face indices").map_err(syntax)?;
            let index = u32::try_from(index)
                .map_err(|_| syntax(format!("vertex index {index} is not in 0..2^32")))?;
            face_indices.push(index);
        }
        face_sizes.push(n);
        face_lines.push(line);
    }
    if let Some((line, _)) = lines.next() {
        return Err(err(
            ReadErrorKind::OffCountMismatch,
            line,
            format!(
                "the header announces {vertex_count} vertices and {face_count} faces, \
                 but the file goes on"
            ),
        ));
    }
    let notes = vec![format!(
        "{} with {vertex_count} vertices and {face_count} faces",
        String::from_utf8_lossy(keyword)
    )];
    Ok(ReadMesh {
        mesh: PolygonMesh {
            positions,
            face_indices,
            face_sizes,
        },
        face_lines: Some(face_lines),
        notes,
        ..ReadMesh::default()
    })
}
