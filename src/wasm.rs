//! The JavaScript API: thin `#[wasm_bindgen]` exports over the crate's public Rust API.
//!
//! No algorithm lives here. Each export converts typed arrays to the Rust types, calls one
//! public function, and converts the result back; the npm package's wrapper (`js/api.js`)
//! normalises the input shapes JavaScript users pass and gives the friendly names.
//!
//! Every failure reaches JavaScript as an `Error` with a stable `code` and a readable
//! `message`, never as a bare wasm trap: input problems are returned as errors, and the panic
//! hook installed at start-up prints the message of a panic (a bug) to the console.
use wasm_bindgen::prelude::*;

/// Runs once when the module is instantiated: makes panics print their message.
#[wasm_bindgen(start)]
fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version (`Cargo.toml`), e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
