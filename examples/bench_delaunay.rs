//! Benchmark of the Delaunay tetrahedralization (not a test): builds N random points in the unit
//! cube and prints one JSON line.
//!
//! `cargo run --release --example bench_delaunay -- N [--seed S] [--order random|sorted]`
//!
//! `--order sorted` (default) times `Delaunay::from_points` (BRIO + Hilbert sort included);
//! `--order random` times one-by-one `insert` in the random input order (no sort, hint = the
//! previous insertion). The validator runs after timing; peak memory is the process's VmHWM.

use delaunay_remesh::delaunay::Delaunay;
use delaunay_remesh::geom::DVec3;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut n = 1_000_000usize;
    let mut seed = 1u64;
    let mut order = "sorted".to_string();
    let mut validate = true;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--seed" => {
                seed = args.get(i + 1).and_then(|s| s.parse().ok()).unwrap_or(seed);
                i += 1;
            }
            "--order" => {
                order = args.get(i + 1).cloned().unwrap_or(order);
                i += 1;
            }
            // For profiling the build alone.
            "--no-check" => validate = false,
            s => n = s.parse().unwrap_or(n),
        }
        i += 1;
    }
    let points = random_points(n, seed);
    let rss_before = peak_rss();
    let cpu_before = cpu_seconds();
    let start = Instant::now();
    let dt = match order.as_str() {
        "random" => {
            let mut dt = Delaunay::with_capacity(n);
            for &p in &points {
                let _ = dt.insert(p, None);
            }
            dt
        }
        _ => Delaunay::from_points(&points).0,
    };
    let seconds = start.elapsed().as_secs_f64();
    let cpu = match (cpu_seconds(), cpu_before) {
        (Some(a), Some(b)) => format!("{:.3}", a - b),
        _ => "null".into(),
    };
    let peak = peak_rss();
    let valid = if validate {
        dt.check().is_ok().to_string()
    } else {
        "null".into()
    };
    let per_vertex = match (peak, rss_before) {
        (Some(p), Some(b)) => format!("{:.1}", (p - b) as f64 / n as f64),
        _ => "null".into(),
    };
    println!(
        "{{\"points\":{n},\"seed\":{seed},\"order\":\"{order}\",\"seconds\":{seconds:.4},\"cpu_seconds\":{cpu},\
         \"points_per_s\":{:.0},\"tetrahedra\":{},\"finite_tetrahedra\":{},\
         \"peak_rss_bytes\":{},\"bytes_per_vertex\":{per_vertex},\"valid\":{valid}}}",
        n as f64 / seconds,
        dt.num_tets(),
        dt.num_finite_tets(),
        peak.map_or("null".into(), |p| p.to_string()),
    );
}

/// Uniform points in [0, 1)^3 from splitmix64.
fn random_points(n: usize, mut state: u64) -> Vec<DVec3> {
    let mut next = move || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| DVec3::new(next(), next(), next())).collect()
}

/// Peak resident set size in bytes (Linux `VmHWM`), if known.
fn peak_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// User + system CPU time of this process in seconds (Linux `/proc/self/stat`), if known; the
/// machine is shared, so wall time alone overstates the cost under load.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let after = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}
