//! The OBJ reader: one pass over the lines, no allocation per token.

use super::{ObjError, ObjLine, ObjMesh};
use crate::geom::DVec3;
use std::borrow::Cow;

/// Reads OBJ text (see the module docs of `obj` for what is understood).
pub fn parse_obj(text: &str) -> Result<ObjMesh, ObjError> {
    parse_obj_bytes(text.as_bytes())
}

/// Reads OBJ bytes; a line that is not valid UTF-8 is an error naming that line.
pub fn parse_obj_bytes(bytes: &[u8]) -> Result<ObjMesh, ObjError> {
    let mut reader = Reader::default();
    // Some Windows tools start text files with a UTF-8 byte order mark.
    let bytes = bytes.strip_prefix(b"\xef\xbb\xbf").unwrap_or(bytes);
    let mut lines = LogicalLines {
        rest: bytes,
        next_line: 1,
    };
    while let Some((line, text)) = lines.next_line()? {
        reader
            .statement(line, &text)
            .map_err(|message| ObjError { line, message })?;
    }
    Ok(reader.obj)
}

/// Splits the input into logical lines: `\n` or `\r\n` ends a line, a trailing `\` joins the
/// next physical line to this one, `#` starts a comment.
struct LogicalLines<'a> {
    rest: &'a [u8],
    next_line: u32,
}

impl<'a> LogicalLines<'a> {
    /// The next logical line with the number of its first physical line.
    fn next_line(&mut self) -> Result<Option<(u32, Cow<'a, str>)>, ObjError> {
        if self.rest.is_empty() {
            return Ok(None);
        }
        let first = self.next_line;
        let text = self.physical_line()?;
        let Some(head) = text.strip_suffix('\\') else {
            return Ok(Some((first, Cow::Borrowed(strip_comment(text)))));
        };
        // A continued line: join the pieces with a space, as if the `\` and the line end were
        // white space.
        let mut joined = format!("{head} ");
        while !self.rest.is_empty() {
            let text = self.physical_line()?;
            match text.strip_suffix('\\') {
                Some(head) => {
                    joined.push_str(head);
                    joined.push(' ');
                }
                None => {
                    joined.push_str(text);
                    break;
                }
            }
        }
        Ok(Some((first, Cow::Owned(strip_comment(&joined).to_owned()))))
    }

    /// The next physical line without its line end, checked to be UTF-8.
    fn physical_line(&mut self) -> Result<&'a str, ObjError> {
        let line = self.next_line;
        let end = self.rest.iter().position(|&b| b == b'\n');
        let (raw, rest) = match end {
            Some(i) => (&self.rest[..i], &self.rest[i + 1..]),
            None => (self.rest, &self.rest[self.rest.len()..]),
        };
        self.rest = rest;
        self.next_line += 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        std::str::from_utf8(raw).map_err(|e| ObjError {
            line,
            message: format!(
                "not valid UTF-8 text (bad byte at column {})",
                e.valid_up_to() + 1
            ),
        })
    }
}

fn strip_comment(text: &str) -> &str {
    match text.find('#') {
        Some(i) => &text[..i],
        None => text,
    }
}

#[derive(Default)]
struct Reader {
    obj: ObjMesh,
}

impl Reader {
    /// Handles one logical line; the error is the message without the line number.
    fn statement(&mut self, line: u32, text: &str) -> Result<(), String> {
        let mut words = text.split_ascii_whitespace();
        let Some(keyword) = words.next() else {
            return Ok(());
        };
        match keyword {
            "v" => self.vertex(words),
            "f" | "fo" => self.face(line, words),
            "l" => self.polyline(line, words),
            // `vt`, `vn`, `o`, `g`, `s`, `usemtl`, `mtllib`, free-form geometry and
            // vendor extensions: nothing the surface needs.
            k if k.starts_with(|c: char| c.is_ascii_alphabetic()) => Ok(()),
            k => Err(format!(
                "unknown statement {:?} (expected a keyword such as v or f)",
                shorten(k)
            )),
        }
    }

    /// `v x y z [w]` or `v x y z r g b`: the first three numbers are the position.
    fn vertex<'t>(&mut self, words: impl Iterator<Item = &'t str>) -> Result<(), String> {
        let mut xyz = [0.0f64; 3];
        let mut count = 0usize;
        for word in words {
            let value: f64 = word
                .parse()
                .map_err(|_| format!("bad number {:?} in vertex coordinates", shorten(word)))?;
            if count < 3 {
                xyz[count] = value;
            }
            count += 1;
        }
        if count < 3 {
            return Err(format!(
                "too few coordinates: a vertex needs x y z, found {count}"
            ));
        }
        self.obj.mesh.positions.push(DVec3::from_array(xyz));
        Ok(())
    }

    /// `f a b c ...` with each corner `v`, `v/vt`, `v//vn` or `v/vt/vn`.
    fn face<'t>(&mut self, line: u32, words: impl Iterator<Item = &'t str>) -> Result<(), String> {
        let mesh = &mut self.obj.mesh;
        let start = mesh.face_indices.len();
        for word in words {
            match corner_index(word, mesh.positions.len()) {
                Ok(v) => mesh.face_indices.push(v),
                Err(e) => {
                    mesh.face_indices.truncate(start);
                    return Err(e);
                }
            }
        }
        let size = mesh.face_indices.len() - start;
        if size == 0 {
            return Err("face with no vertices".into());
        }
        mesh.face_sizes.push(size as u32);
        self.obj.face_lines.push(line);
        Ok(())
    }
}

impl Reader {
    /// `l a b ...` with each corner `v` or `v/vt`: a polyline of at least two vertices.
    fn polyline<'t>(
        &mut self,
        line: u32,
        words: impl Iterator<Item = &'t str>,
    ) -> Result<(), String> {
        let mut vertices = Vec::new();
        for word in words {
            if word.split('/').count() > 2 {
                return Err(format!(
                    "too many '/' in line element corner {:?} (l takes v or v/vt)",
                    shorten(word)
                ));
            }
            let positions = self.obj.mesh.positions.len();
            vertices.push(element_corner(word, positions, "line element")?);
        }
        if vertices.len() < 2 {
            return Err(format!(
                "line element with {} vertex: l needs at least two",
                vertices.len()
            ));
        }
        self.obj.lines.push(ObjLine { vertices, line });
        Ok(())
    }
}

/// The 0-based vertex id of one face corner, given the number of vertices read so far (which
/// relative indices count back from).
fn corner_index(word: &str, vertices_so_far: usize) -> Result<u32, String> {
    element_corner(word, vertices_so_far, "face")
}

/// The 0-based vertex id of one corner of an element (`"face"` or `"line element"`).
fn element_corner(word: &str, vertices_so_far: usize, element: &str) -> Result<u32, String> {
    let mut parts = word.split('/');
    let vertex = parts.next().unwrap_or("");
    if vertex.is_empty() {
        return Err(format!(
            "missing vertex index in {element} corner {:?}",
            shorten(word)
        ));
    }
    for (k, part) in parts.enumerate() {
        let what = if k == 0 { "texture" } else { "normal" };
        if k >= 2 {
            return Err(format!(
                "too many '/' in {element} corner {:?}",
                shorten(word)
            ));
        }
        if !part.is_empty() && part.parse::<i64>().is_err() {
            return Err(format!(
                "bad {what} index {:?} in {element} corner {:?}",
                shorten(part),
                shorten(word)
            ));
        }
    }
    let index: i64 = vertex
        .parse()
        .map_err(|_| format!("bad vertex index {:?} in {element}", shorten(vertex)))?;
    let resolved = match index {
        0 => {
            return Err(format!(
                "vertex index 0 in {element} (OBJ indices start at 1)"
            ))
        }
        i if i > 0 => i - 1,
        i => {
            let r = vertices_so_far as i64 + i;
            if r < 0 {
                return Err(format!(
                    "relative vertex index {i} reaches before the first vertex \
                     ({vertices_so_far} vertices so far)"
                ));
            }
            r
        }
    };
    u32::try_from(resolved).map_err(|_| format!("vertex index {index} is too large"))
}

/// A word cut to a readable length for error messages.
fn shorten(word: &str) -> Cow<'_, str> {
    const MAX: usize = 40;
    match word.char_indices().nth(MAX) {
        Some((i, _)) => Cow::Owned(format!("{}...", &word[..i])),
        None => Cow::Borrowed(word),
    }
}
