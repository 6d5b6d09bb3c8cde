//! The typed errors of reading a mesh file: a stable code, the file, the format and the place
//! (a line, a byte offset or a glTF object), and what is wrong there.
//!
//! Reading only checks syntax and structure; whether the polygons make a closed surface is
//! decided afterwards by `input::validate` (with its own `InputError` codes).

use super::format::Format;
use std::fmt;

/// What went wrong, as a stable machine-readable code (`ReadError::code`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReadErrorKind {
    /// Neither the content nor the extension says which format this is.
    UnknownFormat,
    /// An OBJ line that cannot be read.
    ObjSyntax,
    /// A binary STL shorter than its header and triangle count say.
    StlTruncated,
    /// An ASCII STL statement that cannot be read.
    StlSyntax,
    /// A PLY header that cannot be read (or asks for what is not supported).
    PlyHeader,
    /// A PLY element that cannot be read.
    PlyData,
    /// A PLY file that ends before its elements do.
    PlyTruncated,
    /// An OFF header line that cannot be read (or a variant that is not supported).
    OffHeader,
    /// An OFF vertex or face line that cannot be read.
    OffSyntax,
    /// An OFF file whose vertex or face lines do not match the counts of its header.
    OffCountMismatch,
    /// glTF JSON that does not parse.
    GltfJson,
    /// glTF JSON that parses but breaks the glTF 2.0 schema (a missing or bad field).
    GltfInvalid,
    /// A glTF buffer in another file (only embedded `data:` buffers and GLB are read).
    GltfExternalData,
    /// A glTF feature that is not supported (Draco or meshopt compression, glTF 1.0).
    GltfUnsupported,
    /// A file said to be GLB that does not start with `glTF`, or has a bad version/chunk.
    GlbBadMagic,
    /// A GLB file shorter than its header and chunks say.
    GlbTruncated,
}

impl ReadErrorKind {
    /// The stable code (part of the JavaScript API and the CLI messages).
    pub fn code(self) -> &'static str {
        match self {
            ReadErrorKind::UnknownFormat => "UnknownFormat",
            ReadErrorKind::ObjSyntax => "ObjSyntax",
            ReadErrorKind::StlTruncated => "StlTruncated",
            ReadErrorKind::StlSyntax => "StlSyntax",
            ReadErrorKind::PlyHeader => "PlyHeader",
            ReadErrorKind::PlyData => "PlyData",
            ReadErrorKind::PlyTruncated => "PlyTruncated",
            ReadErrorKind::OffHeader => "OffHeader",
            ReadErrorKind::OffSyntax => "OffSyntax",
            ReadErrorKind::OffCountMismatch => "OffCountMismatch",
            ReadErrorKind::GltfJson => "GltfJson",
            ReadErrorKind::GltfInvalid => "GltfInvalid",
            ReadErrorKind::GltfExternalData => "GltfExternalData",
            ReadErrorKind::GltfUnsupported => "GltfUnsupported",
            ReadErrorKind::GlbBadMagic => "GlbBadMagic",
            ReadErrorKind::GlbTruncated => "GlbTruncated",
        }
    }
}

/// Where in the file the problem is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// The file as a whole.
    File,
    /// A 1-based line of a text file.
    Line(u32),
    /// A 0-based byte offset of a binary file.
    Byte(u64),
    /// A glTF object, e.g. `accessors[2]` or `meshes[0].primitives[1]`.
    Object(String),
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::File => Ok(()),
            Place::Line(line) => write!(f, "line {line}: "),
            Place::Byte(offset) => write!(f, "byte {offset}: "),
            Place::Object(name) => write!(f, "{name}: "),
        }
    }
}

/// A file that cannot be read: its code, file name, format, place and message.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadError {
    /// What went wrong.
    pub kind: ReadErrorKind,
    /// The file name as given (may be empty).
    pub file: String,
    /// The format it was read as (`None` when it could not be told).
    pub format: Option<Format>,
    /// Where.
    pub place: Place,
    /// What is wrong there, e.g. `ends after 95 of 192 triangles`.
    pub message: String,
}

impl ReadError {
    /// The stable code, e.g. `"StlTruncated"`.
    pub fn code(&self) -> &'static str {
        self.kind.code()
    }

    /// The 1-based line, when the place is one.
    pub fn line(&self) -> Option<u32> {
        match self.place {
            Place::Line(line) => Some(line),
            _ => None,
        }
    }

    /// The byte offset, when the place is one.
    pub fn byte_offset(&self) -> Option<u64> {
        match self.place {
            Place::Byte(offset) => Some(offset),
            _ => None,
        }
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = if self.file.is_empty() {
            "input"
        } else {
            &self.file
        };
        write!(f, "{file}: ")?;
        if let Some(format) = self.format {
            write!(f, "{}: ", format.name())?;
        }
        write!(f, "{}{} [{}]", self.place, self.message, self.code())
    }
}

impl std::error::Error for ReadError {}

/// A `ReadError` without the file name (the entry point `read_mesh` fills it in).
pub(crate) fn fail(
    kind: ReadErrorKind,
    format: Format,
    place: Place,
    message: String,
) -> ReadError {
    ReadError {
        kind,
        file: String::new(),
        format: Some(format),
        place,
        message,
    }
}
