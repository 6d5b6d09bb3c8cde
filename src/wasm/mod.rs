//! The JavaScript API: thin `#[wasm_bindgen]` exports over the crate's public Rust API.
//!
//! No algorithm lives here. Each export converts typed arrays to the Rust types, calls one
//! public function, and converts the result back; the npm package's wrapper (`js/api.js`)
//! normalises the input shapes JavaScript users pass and gives the friendly names. The layout
//! follows rapier.js: bulk data crosses as `Float64Array`/`Uint32Array` (flat `x, y, z`
//! positions; polygons as flat indices plus per-face sizes), small records as plain objects
//! with camelCase fields (serde-wasm-bindgen).
//!
//! Every failure reaches JavaScript as an `Error` with a stable `code` and a readable
//! `message` (see [`error`]), never as a bare wasm trap: input problems are returned as
//! errors, and the panic hook installed at start-up keeps the message of a panic (a bug) for
//! the wrapper, which turns the trap into an `Error` with code `"Panic"`.

pub mod arrays;
pub mod error;
mod exports;
mod formats;
mod remesh;

pub use exports::*;
pub use formats::*;
pub use remesh::remesh;

use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    /// The message of the last panic, kept for [`take_panic_message`].
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Runs once when the module is instantiated: makes panics print their message to the
/// console (console_error_panic_hook) and keeps it for the JS wrapper.
#[wasm_bindgen(start)]
fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        LAST_PANIC.with(|last| *last.borrow_mut() = Some(info.to_string()));
    }));
}

/// The crate version (`Cargo.toml`), e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// The message of the last panic since the previous call, if any. After a panic the wasm
/// instance traps (`RuntimeError: unreachable`); the JS wrapper calls this to turn the trap
/// into an `Error` with code `"Panic"` and this message.
#[wasm_bindgen(js_name = takePanicMessage)]
pub fn take_panic_message() -> Option<String> {
    LAST_PANIC.with(|last| last.borrow_mut().take())
}
