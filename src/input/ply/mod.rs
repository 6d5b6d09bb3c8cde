//! PLY reading (Greg Turk's *The PLY Polygon File Format*, 1994), ASCII and binary little or
//! big endian.
//!
//! The `vertex` element gives the positions (properties `x`, `y`, `z`, of any numeric type);
//! the `face` element gives polygons of any size (the list property `vertex_indices`, or
//! `vertex_index` as some scanners write it). Every other property (normals, colours,
//! confidence, texture coordinates) and every other element (`edge`, `material`, ...) is read
//! past and named in a note. Errors name the header line, the data line (ASCII) or the byte
//! offset (binary). Indices beyond the vertex count are kept for validation to report, as for
//! OBJ; negative or non-integer indices are errors here.

mod header;

use super::format::{Format, ReadMesh};
use super::read_error::{fail, Place, ReadError, ReadErrorKind};
use super::text::{shown, words, Lines};
use super::PolygonMesh;
use crate::geom::DVec3;
use header::{parse_header, Element, Encoding, Scalar};

/// Reads a PLY file (see the module docs).
pub fn read_ply(bytes: &[u8]) -> Result<ReadMesh, ReadError> {
    let header = parse_header(bytes)?;
    let data = &bytes[header.data_offset..];
    let mut source = match header.encoding {
        Encoding::Ascii => Source::Ascii(AsciiSource {
            lines: Lines::new(data),
            words: Vec::new(),
            next: 0,
            line: header.lines,
            header_lines: header.lines,
            eof: false,
        }),
        Encoding::LittleEndian | Encoding::BigEndian => Source::Binary(BinarySource {
            data,
            at: 0,
            base: header.data_offset as u64,
            big_endian: header.encoding == Encoding::BigEndian,
        }),
    };
    let mut out = ReadMesh::default();
    let mut face_lines = Vec::new();
    let mut saw_vertex = false;
    let mut saw_face = false;
    let mut ignored = Vec::new();
    for element in &header.elements {
        match element.name.as_str() {
            "vertex" if !saw_vertex => {
                saw_vertex = true;
                read_vertices(element, &mut source, &mut out.mesh, &mut ignored)?;
            }
            "face" if !saw_face => {
                saw_face = true;
                read_faces(
                    element,
                    &mut source,
                    &mut out.mesh,
                    &mut face_lines,
                    &mut ignored,
                )?;
            }
            _ => {
                skip_element(element, &mut source)?;
                out.notes.push(format!(
                    "element {} ({}) ignored",
                    element.name, element.count
                ));
            }
        }
    }
    if !saw_vertex || !saw_face {
        let missing = if saw_vertex { "face" } else { "vertex" };
        return Err(fail(
            ReadErrorKind::PlyHeader,
            Format::Ply,
            Place::Line(header.lines),
            format!("the header declares no {missing} element"),
        ));
    }
    let encoding = match header.encoding {
        Encoding::Ascii => "ASCII",
        Encoding::LittleEndian => "binary little-endian",
        Encoding::BigEndian => "binary big-endian",
    };
    out.notes.insert(
        0,
        format!(
            "{encoding} PLY, {} vertices, {} faces",
            out.mesh.positions.len(),
            out.mesh.face_sizes.len()
        ),
    );
    if !ignored.is_empty() {
        out.notes
            .push(format!("properties ignored: {}", ignored.join(", ")));
    }
    if matches!(source, Source::Ascii(_)) {
        out.face_lines = Some(face_lines);
    }
    Ok(out)
}

fn read_vertices(
    element: &Element,
    source: &mut Source,
    mesh: &mut PolygonMesh,
    ignored: &mut Vec<String>,
) -> Result<(), ReadError> {
    let position_of = |name: &str| {
        element
            .properties
            .iter()
            .position(|p| p.name == name && p.list_count.is_none())
            .ok_or_else(|| {
                fail(
                    ReadErrorKind::PlyHeader,
                    Format::Ply,
                    Place::Line(element.line),
                    format!("the vertex element has no scalar property {name}"),
                )
            })
    };
    let xyz = [position_of("x")?, position_of("y")?, position_of("z")?];
    for (k, p) in element.properties.iter().enumerate() {
        if !xyz.contains(&k) {
            ignored.push(format!("vertex.{}", p.name));
        }
    }
    mesh.positions
        .reserve(element.count.min(source.remaining() as u64) as usize);
    for v in 0..element.count {
        source.start_item();
        let mut c = [0.0; 3];
        for (k, property) in element.properties.iter().enumerate() {
            let what = || format!("vertex {}", v + 1);
            if let Some(count_type) = property.list_count {
                let n = source.count(count_type, &what)?;
                for _ in 0..n {
                    source.value(property.scalar, &what)?;
                }
                continue;
            }
            let value = source.value(property.scalar, &what)?;
            if let Some(axis) = xyz.iter().position(|&i| i == k) {
                c[axis] = value;
            }
        }
        source.end_item(&|| format!("vertex {}", v + 1))?;
        mesh.positions.push(DVec3::from_array(c));
    }
    Ok(())
}

fn read_faces(
    element: &Element,
    source: &mut Source,
    mesh: &mut PolygonMesh,
    face_lines: &mut Vec<u32>,
    ignored: &mut Vec<String>,
) -> Result<(), ReadError> {
    let indices = element
        .properties
        .iter()
        .position(|p| {
            p.list_count.is_some() && (p.name == "vertex_indices" || p.name == "vertex_index")
        })
        .ok_or_else(|| {
            fail(
                ReadErrorKind::PlyHeader,
                Format::Ply,
                Place::Line(element.line),
                "the face element has no list property vertex_indices".into(),
            )
        })?;
    for (k, p) in element.properties.iter().enumerate() {
        if k != indices {
            ignored.push(format!("face.{}", p.name));
        }
    }
    mesh.face_sizes
        .reserve(element.count.min(source.remaining() as u64) as usize);
    for f in 0..element.count {
        let line = source.start_item();
        let what = || format!("face {}", f + 1);
        for (k, property) in element.properties.iter().enumerate() {
            let n = match property.list_count {
                Some(count_type) => source.count(count_type, &what)?,
                None => {
                    source.value(property.scalar, &what)?;
                    continue;
                }
            };
            for _ in 0..n {
                let place = source.place();
                let value = source.value(property.scalar, &what)?;
                if k != indices {
                    continue;
                }
                if !(value >= 0.0 && value <= u32::MAX as f64 && value.fract() == 0.0) {
                    return Err(fail(
                        ReadErrorKind::PlyData,
                        Format::Ply,
                        place,
                        format!(
                            "{} has the vertex index {value}, not an integer in 0..2^32",
                            what()
                        ),
                    ));
                }
                mesh.face_indices.push(value as u32);
            }
            if k == indices {
                mesh.face_sizes.push(n as u32);
            }
        }
        source.end_item(&what)?;
        face_lines.push(line);
    }
    Ok(())
}

fn skip_element(element: &Element, source: &mut Source) -> Result<(), ReadError> {
    if element.properties.is_empty() {
        // Nothing is stored (and a huge count must not make a long empty loop).
        return Ok(());
    }
    for i in 0..element.count {
        source.start_item();
        let what = || format!("{} {}", element.name, i + 1);
        for property in &element.properties {
            let n = match property.list_count {
                Some(count_type) => source.count(count_type, &what)?,
                None => 1,
            };
            for _ in 0..n {
                source.value(property.scalar, &what)?;
            }
        }
        source.end_item(&what)?;
    }
    Ok(())
}

/// Where the element values come from.
enum Source<'a> {
    Ascii(AsciiSource<'a>),
    Binary(BinarySource<'a>),
}

/// ASCII data: one element per line, white-space separated values.
struct AsciiSource<'a> {
    lines: Lines<'a>,
    words: Vec<&'a [u8]>,
    next: usize,
    /// Line number of `words`.
    line: u32,
    /// Lines before the data.
    header_lines: u32,
    /// No line was left for the current element.
    eof: bool,
}

/// Binary data: a cursor.
struct BinarySource<'a> {
    data: &'a [u8],
    at: usize,
    /// File offset of `data[0]`.
    base: u64,
    big_endian: bool,
}

impl Source<'_> {
    /// Upper bound of the items left (for reservations).
    fn remaining(&self) -> usize {
        match self {
            Source::Ascii(_) => 1 << 16,
            Source::Binary(b) => b.data.len() - b.at,
        }
    }

    /// Where the next value is.
    fn place(&self) -> Place {
        match self {
            Source::Ascii(a) => Place::Line(a.line),
            Source::Binary(b) => Place::Byte(b.base + b.at as u64),
        }
    }

    /// Starts an element: ASCII moves to its (next non-blank) line. Returns the line (0 for
    /// binary).
    fn start_item(&mut self) -> u32 {
        match self {
            Source::Ascii(a) => {
                a.words.clear();
                a.next = 0;
                for (line, raw) in a.lines.by_ref() {
                    let line = a.header_lines + line;
                    a.line = line;
                    a.words.extend(words(raw));
                    if !a.words.is_empty() {
                        return line;
                    }
                }
                a.eof = true;
                a.line = a.header_lines + a.lines.line();
                a.line
            }
            Source::Binary(_) => 0,
        }
    }

    /// Ends an element: ASCII checks nothing is left on its line.
    fn end_item(&mut self, what: &dyn Fn() -> String) -> Result<(), ReadError> {
        if let Source::Ascii(a) = self {
            if let Some(extra) = a.words.get(a.next) {
                return Err(fail(
                    ReadErrorKind::PlyData,
                    Format::Ply,
                    Place::Line(a.line),
                    format!(
                        "{} has an extra value {:?} at the end of its line",
                        what(),
                        shown(extra)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// A list count.
    fn count(&mut self, scalar: Scalar, what: &dyn Fn() -> String) -> Result<usize, ReadError> {
        let place = self.place();
        let n = self.value(scalar, what)?;
        if n >= 0.0 && n.fract() == 0.0 && n <= u32::MAX as f64 {
            Ok(n as usize)
        } else {
            Err(fail(
                ReadErrorKind::PlyData,
                Format::Ply,
                place,
                format!("{} has the list length {n}", what()),
            ))
        }
    }

    /// The next value, converted to `f64` (exact for every PLY type).
    fn value(&mut self, scalar: Scalar, what: &dyn Fn() -> String) -> Result<f64, ReadError> {
        match self {
            Source::Ascii(a) => {
                let Some(word) = a.words.get(a.next) else {
                    let (kind, message) = if a.eof {
                        (
                            ReadErrorKind::PlyTruncated,
                            format!("the file ends before {}", what()),
                        )
                    } else {
                        (
                            ReadErrorKind::PlyData,
                            format!("{} has too few values on its line", what()),
                        )
                    };
                    return Err(fail(kind, Format::Ply, Place::Line(a.line), message));
                };
                a.next += 1;
                std::str::from_utf8(word)
                    .ok()
                    .and_then(|s| s.parse::<f64>().ok())
                    .ok_or_else(|| {
                        fail(
                            ReadErrorKind::PlyData,
                            Format::Ply,
                            Place::Line(a.line),
                            format!("bad number {:?} in {}", shown(word), what()),
                        )
                    })
            }
            Source::Binary(b) => {
                let size = scalar.size();
                let Some(raw) = b.data.get(b.at..b.at + size) else {
                    return Err(fail(
                        ReadErrorKind::PlyTruncated,
                        Format::Ply,
                        Place::Byte(b.base + b.at as u64),
                        format!("the file ends inside {}", what()),
                    ));
                };
                b.at += size;
                let mut buf = [0u8; 8];
                buf[..size].copy_from_slice(raw);
                if b.big_endian {
                    buf[..size].reverse();
                }
                Ok(match scalar {
                    Scalar::I8 => buf[0] as i8 as f64,
                    Scalar::U8 => buf[0] as f64,
                    Scalar::I16 => i16::from_le_bytes([buf[0], buf[1]]) as f64,
                    Scalar::U16 => u16::from_le_bytes([buf[0], buf[1]]) as f64,
                    Scalar::I32 => i32::from_le_bytes([buf[0], buf[1], buf[2], buf[3]]) as f64,
                    Scalar::U32 => u32::from_le_bytes([buf[0], buf[1], buf[2], buf[3]]) as f64,
                    Scalar::F32 => f32::from_le_bytes([buf[0], buf[1], buf[2], buf[3]]) as f64,
                    Scalar::F64 => f64::from_le_bytes(buf),
                })
            }
        }
    }
}
