//! What the CLI tests share (native only: they spawn the `remesh` binary): running it, the
//! path of a fixture, a scratch file per test binary, and its output as text.
#![allow(dead_code)] // each test binary uses some of these

use std::process::{Command, Output};

/// Runs `remesh` with `args`.
pub fn remesh(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_remesh"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// The path of `tests/data/{name}`.
pub fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// A path for `name` in a scratch folder of this test binary and process.
pub fn temp(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!(
        "remesh-{}-{}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_string_lossy().into_owned()
}

/// Asserts that the program exited with `code`, showing its stderr otherwise.
pub fn assert_exit(o: &Output, code: i32) {
    assert_eq!(o.status.code(), Some(code), "{}", stderr(o));
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}
