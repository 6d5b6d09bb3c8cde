//! Errors as JavaScript sees them: an `Error` object with a stable `code` property next to
//! its readable `message` (and `line` for OBJ syntax errors).
//!
//! Codes of this layer, next to the crate's own (`InputError::code`, `Error::code`):
//! `"VertexLayout"` (positions not a multiple of 3 long), `"ObjSyntax"` (unreadable OBJ
//! line), `"InvalidOptions"` (options that do not deserialise, an unknown format name),
//! `"UnsupportedFormat"` (writing glTF). Read errors of `parseMesh` carry the codes of
//! `input::ReadErrorKind`. The JS wrapper adds
//! `"InvalidVertices"`, `"InvalidFaces"` for inputs of a shape it does not know.
use js_sys::Reflect;
use wasm_bindgen::JsValue;

/// A JavaScript `Error` with `message` and a `code` property.
pub fn js_error(code: &str, message: &str) -> JsValue {
    let error = js_sys::Error::new(message);
    // Setting a property on a fresh Error object cannot fail.
    let _ = Reflect::set(&error, &"code".into(), &code.into());
    error.into()
}

/// An OBJ syntax error: code `"ObjSyntax"`, the message naming the line, and `line` (1-based).
pub fn obj_error(error: &crate::input::obj::ObjError) -> JsValue {
    let js = js_error("ObjSyntax", &error.to_string());
    let _ = Reflect::set(&js, &"line".into(), &error.line.into());
    js
}

/// An input validation error: its stable code and message.
pub fn input_error(error: &crate::input::InputError) -> JsValue {
    js_error(error.code(), &error.to_string())
}

/// A file read error: its stable code (`"StlTruncated"`, ...), the message naming file, format
/// and place, and the place as `line`, `byteOffset` or `object`, with `format` and `file`.
pub fn read_error(error: &crate::input::ReadError) -> JsValue {
    use crate::input::Place;
    let js = js_error(error.code(), &error.to_string());
    let set = |key: &str, value: JsValue| {
        let _ = Reflect::set(&js, &key.into(), &value);
    };
    match &error.place {
        Place::File => {}
        Place::Line(line) => set("line", (*line).into()),
        Place::Byte(offset) => set("byteOffset", (*offset as f64).into()),
        Place::Object(name) => set("object", name.as_str().into()),
    }
    if let Some(format) = error.format {
        set("format", format.id().into());
    }
    set("file", error.file.as_str().into());
    js
}
