//! Throughput of the bulk build, natively and in wasm: a benchmark, not part of the normal
//! suite (every test is `#[ignore]`d). The wasm figure is the one the issue asks for beside the
//! native `bench_delaunay` example:
//!
//! ```text
//! cargo test --release --target wasm32-unknown-unknown --test delaunay_throughput -- --include-ignored
//! cargo test --release --test delaunay_throughput -- --include-ignored --nocapture
//! ```
//!
//! Each prints one JSON line like the example's (`points`, `seconds`, `points_per_s`,
//! `tetrahedra`, `memory_bytes`, `valid`); in wasm `memory_bytes` is the size of the linear
//! memory after the build (it never shrinks, so it is the peak so far; run the small case
//! first, as the names sort), natively `null`.

mod delaunay_util;

use delaunay_remesh::delaunay::Delaunay;

/// Seconds since some fixed origin.
fn now() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        js_sys::Date::now() / 1000.0
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::time::{SystemTime, UNIX_EPOCH};
        SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0.0, |d| d.as_secs_f64())
    }
}

/// Linear memory size in wasm (its peak); unknown natively.
fn memory_bytes() -> Option<usize> {
    #[cfg(target_arch = "wasm32")]
    {
        Some(core::arch::wasm32::memory_size(0) * 65536)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        None
    }
}

fn print(line: &str) {
    #[cfg(target_arch = "wasm32")]
    wasm_bindgen_test::console_log!("{}", line);
    #[cfg(not(target_arch = "wasm32"))]
    println!("{line}");
}

fn run(n: usize) {
    let points = delaunay_util::cube(1, n);
    let start = now();
    let (dt, _) = Delaunay::from_points(&points);
    let seconds = now() - start;
    // Before the validator, whose edge set is large.
    let memory = memory_bytes();
    let valid = dt.check().is_ok();
    print(&format!(
        "{{\"target\":\"{}\",\"points\":{n},\"seconds\":{seconds:.3},\"points_per_s\":{:.0},\
         \"tetrahedra\":{},\"memory_bytes\":{},\"valid\":{valid}}}",
        if cfg!(target_arch = "wasm32") {
            "wasm32"
        } else {
            "native"
        },
        n as f64 / seconds,
        dt.num_tets(),
        memory.map_or("null".into(), |m| m.to_string()),
    ));
    assert!(valid);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[ignore = "benchmark: run with --include-ignored"]
fn throughput_0100k_seed_1() {
    run(100_000);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
#[ignore = "benchmark: run with --include-ignored"]
fn throughput_1000k_seed_1() {
    run(1_000_000);
}
