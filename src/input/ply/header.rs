//! The PLY header: `ply`, `format`, `comment`/`obj_info`, `element NAME COUNT`,
//! `property TYPE NAME`, `property list COUNT_TYPE ITEM_TYPE NAME`, `end_header`.

use super::super::format::Format;
use super::super::read_error::{fail, Place, ReadError, ReadErrorKind};
use super::super::text::{integer, shown, words, Lines};

/// How the elements are stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Encoding {
    Ascii,
    LittleEndian,
    BigEndian,
}

/// A scalar type of the PLY specification (both the old and the sized names).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn from_name(name: &[u8]) -> Option<Scalar> {
        Some(match name {
            b"char" | b"int8" => Scalar::I8,
            b"uchar" | b"uint8" => Scalar::U8,
            b"short" | b"int16" => Scalar::I16,
            b"ushort" | b"uint16" => Scalar::U16,
            b"int" | b"int32" => Scalar::I32,
            b"uint" | b"uint32" => Scalar::U32,
            b"float" | b"float32" => Scalar::F32,
            b"double" | b"float64" => Scalar::F64,
            _ => return None,
        })
    }

    /// Size in bytes.
    pub(super) fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

/// A property: a scalar, or a list with its count type and item type.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Property {
    pub(super) name: String,
    pub(super) list_count: Option<Scalar>,
    pub(super) scalar: Scalar,
}

/// An element with its count and properties.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Element {
    pub(super) name: String,
    /// Number of instances (`u64`: a count need not fit in memory when nothing is stored).
    pub(super) count: u64,
    pub(super) properties: Vec<Property>,
    /// Header line of the `element` statement.
    pub(super) line: u32,
}

/// The header and where the data starts.
#[derive(Clone, Debug)]
pub(super) struct Header {
    pub(super) encoding: Encoding,
    pub(super) elements: Vec<Element>,
    /// Byte offset of the first data byte.
    pub(super) data_offset: usize,
    /// Number of the last header line (`end_header`).
    pub(super) lines: u32,
}

fn header_error(line: u32, message: String) -> ReadError {
    fail(
        ReadErrorKind::PlyHeader,
        Format::Ply,
        Place::Line(line),
        message,
    )
}

/// Parses the header at the start of `bytes`.
pub(super) fn parse_header(bytes: &[u8]) -> Result<Header, ReadError> {
    let mut lines = Lines::new(bytes);
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut first = true;
    while let Some((line, raw)) = lines.next() {
        let mut w = words(raw);
        let keyword = w.next().unwrap_or_default();
        if first {
            if keyword != b"ply" {
                return Err(header_error(
                    line,
                    "a PLY file starts with the line \"ply\"".into(),
                ));
            }
            first = false;
            continue;
        }
        match keyword {
            b"" | b"comment" | b"obj_info" => {}
            b"format" => {
                encoding = Some(match w.next().unwrap_or_default() {
                    b"ascii" => Encoding::Ascii,
                    b"binary_little_endian" => Encoding::LittleEndian,
                    b"binary_big_endian" => Encoding::BigEndian,
                    other => {
                        return Err(header_error(
                            line,
                            format!("unknown format {:?} (ascii, binary_little_endian or binary_big_endian)", shown(other)),
                        ))
                    }
                });
                let version = w.next().unwrap_or_default();
                if !version.starts_with(b"1") {
                    return Err(header_error(
                        line,
                        format!("unsupported PLY version {:?}", shown(version)),
                    ));
                }
            }
            b"element" => {
                let name = w
                    .next()
                    .ok_or_else(|| header_error(line, "element without a name".into()))?;
                let count = w
                    .next()
                    .and_then(|c| integer(c, "element count").ok())
                    .and_then(|c| u64::try_from(c).ok())
                    .ok_or_else(|| {
                        header_error(
                            line,
                            "element without a count (a non-negative integer)".into(),
                        )
                    })?;
                elements.push(Element {
                    name: shown(name),
                    count,
                    properties: Vec::new(),
                    line,
                });
            }
            b"property" => {
                let element = elements
                    .last_mut()
                    .ok_or_else(|| header_error(line, "property before any element".into()))?;
                let scalar = |word: Option<&[u8]>| {
                    let word = word.unwrap_or_default();
                    Scalar::from_name(word).ok_or_else(|| {
                        header_error(line, format!("unknown property type {:?}", shown(word)))
                    })
                };
                let first = w.next();
                let property = if first == Some(b"list") {
                    let count = scalar(w.next())?;
                    if matches!(count, Scalar::F32 | Scalar::F64) {
                        return Err(header_error(
                            line,
                            "a list count must be an integer type".into(),
                        ));
                    }
                    let item = scalar(w.next())?;
                    Property {
                        name: String::new(),
                        list_count: Some(count),
                        scalar: item,
                    }
                } else {
                    Property {
                        name: String::new(),
                        list_count: None,
                        scalar: scalar(first)?,
                    }
                };
                let name = w
                    .next()
                    .ok_or_else(|| header_error(line, "property without a name".into()))?;
                element.properties.push(Property {
                    name: shown(name),
                    ..property
                });
            }
            b"end_header" => {
                let encoding = encoding.ok_or_else(|| {
                    header_error(line, "end_header before any format line".into())
                })?;
                return Ok(Header {
                    encoding,
                    elements,
                    data_offset: lines.offset(),
                    lines: line,
                });
            }
            other => {
                return Err(header_error(
                    line,
                    format!("unknown header statement {:?}", shown(other)),
                ))
            }
        }
    }
    Err(header_error(
        lines.line().max(1),
        "the header has no end_header line".into(),
    ))
}
