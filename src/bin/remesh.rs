//! Command-line program (in progress).
fn main() {}
