//! What the CLI tests share (native only: they spawn the `remesh` binary): running it, the
//! path of a fixture, a scratch file per test binary, and its output as text.
//!
//! Every remeshing command a test runs also gets `--verify`, so every output the CLI tests
//! make goes through the invariant checker (`verify_remeshed`), converged or not: a broken
//! output or a report that claims more than it delivers exits 3, which no test expects.
#![allow(dead_code)] // each test binary uses some of these

use std::process::{Command, Output};

/// Runs `remesh` with `args`, plus `--verify` when it remeshes (`-o` with a value, no
/// `info`).
pub fn remesh(args: &[&str]) -> Output {
    let output = args.iter().position(|a| *a == "-o");
    let remeshing = args.first() != Some(&"info") && output.is_some_and(|i| i + 1 < args.len());
    Command::new(env!("CARGO_BIN_EXE_remesh"))
        .args(args)
        .args(remeshing.then_some("--verify"))
        .output()
        .expect("the binary runs")
}

/// The path of `tests/data/{name}`.
pub fn data(name: &str) -> String {
    format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// A path for `name` in a scratch folder of this test binary, under cargo's
/// `target/tmp` (reused by the next run, removed by `cargo clean`; nothing is left in /tmp).
pub fn temp(name: &str) -> String {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("remesh-{}", env!("CARGO_CRATE_NAME")));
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
