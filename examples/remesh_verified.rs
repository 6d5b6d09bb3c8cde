//! Remeshes one model and checks the result with `refine::verify` (the invariant checker the
//! tests use), whether or not the run converged; prints one line of figures and the verdict.
//!
//! ```text
//! cargo run --release --example remesh_verified -- MESH.obj [--lambda L] [--cap-relative F]
//! ```
//! `--cap-relative F` sets `maxRadius` to `F` times the bounding-box diagonal of the model (the
//! dense runs of issue 11 use 1/350 ≈ 0.00286 to 1/500 = 0.002). Exit status 1 when `verify`
//! fails.

use delaunay_remesh::geom::Aabb;
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::{remesh, verify_remeshed, Params};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: remesh_verified MESH.obj [--lambda L] [--cap-relative F]");
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("readable mesh");
    let mesh = parse_obj_bytes(&bytes).expect("valid OBJ").mesh;
    let diag = Aabb::from_points(mesh.positions.iter().copied()).diagonal();
    let mut params = Params::default();
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        let value: f64 = it.next().and_then(|v| v.parse().ok()).expect("a number");
        match flag.as_str() {
            "--lambda" => params.lambda = value,
            "--cap-relative" => params.max_radius = Some(value * diag),
            "--max-vertices" => params.max_vertices = value as usize,
            other => panic!("unknown option {other}"),
        }
    }
    let out = remesh(&mesh, &params, &mut |_| true).expect("remeshable");
    let r = &out.report;
    let t = &r.topology.output;
    println!(
        "{path}: {} vertices, {} samples, {:.1} s; converged {} ({}), preserved {}; closed {} \
         manifold {} oriented {} χ {}; min angle {:.2}°, max ρ {:.4}, below 30° {:.4}, \
         Hausdorff {:?}; too close {}, below floor {}, left bad {:?}",
        r.output_vertices,
        r.samples,
        r.phase_seconds.total,
        r.converged,
        r.stop_reason,
        r.topology.preserved,
        t.closed,
        t.manifold,
        t.oriented,
        t.euler,
        r.quality.min_angle_deg,
        r.quality.max_radius_edge,
        r.quality.below30_fraction,
        r.quality.hausdorff_relative,
        r.skipped.too_close,
        r.skipped.below_size_floor,
        r.skipped.left_bad_by_test,
    );
    match verify_remeshed(&mesh, &params, &out) {
        Ok(()) => println!("verify: ok"),
        Err(e) => {
            println!("verify: FAILED: {e}");
            std::process::exit(1);
        }
    }
}
