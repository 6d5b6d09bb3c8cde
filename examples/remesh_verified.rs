//! Remeshes one model and checks the result with `refine::verify` (the invariant checker the
//! tests use), whether or not the run converged; prints one line of figures and the verdict.
//!
//! ```text
//! cargo run --release --example remesh_verified -- MESH.obj [--lambda L] [--cap-relative F]
//! ```
//! `--cap-relative F` sets `maxRadius` to `F` times the bounding-box diagonal of the model (the
//! dense runs of issue 11 use 1/350 ≈ 0.00286 to 1/500 = 0.002). Exit status 1 when `verify`
//! fails.

use delaunay_remesh::{remesh, verify_remeshed};

#[path = "common/model_args.rs"]
mod model_args;

fn main() {
    let (path, mesh, params) = model_args::parse("remesh_verified");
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
