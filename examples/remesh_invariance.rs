//! Translation and scale invariance of one model (issue 11, item 3): remeshes it as given, then
//! moved and scaled, and prints the vertex count and relative Hausdorff distance of each run
//! against the first, with `converged`, `preserved` and the verdict of `verify_remeshed`.
//!
//! ```text
//! cargo run --release --example remesh_invariance -- MESH.obj [--lambda L] [--cap-relative F]
//! ```
//! `--cap-relative F` sets `maxRadius` to `F` times the model's bounding-box diagonal (scaled
//! with the model). Exit status 1 when a run is off by more than 1 % in vertices or 5 % in
//! Hausdorff distance, or fails verification.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::{remesh, verify_remeshed, Params};

#[path = "common/model_args.rs"]
mod model_args;

fn main() {
    let (path, mesh, params) = model_args::parse("remesh_invariance");
    type Move = (&'static str, f64, DVec3);
    let moves: [Move; 7] = [
        ("as given", 1.0, DVec3::ZERO),
        ("moved by (1e6, 1e6, 0)", 1.0, DVec3::new(1e6, 1e6, 0.0)),
        (
            "moved by (1234567.89, -0.3, 42)",
            1.0,
            DVec3::new(1234567.89, -0.3, 42.0),
        ),
        ("scaled by 1e-3", 1e-3, DVec3::ZERO),
        ("scaled by 1e3", 1e3, DVec3::ZERO),
        ("scaled by 0.3", 0.3, DVec3::ZERO),
        ("scaled by 1 + 2^-50", 1.0 + 2f64.powi(-50), DVec3::ZERO),
    ];
    let mut base = None;
    let mut worst = (0.0f64, 0.0f64);
    let mut failed = false;
    for (what, s, t) in moves {
        let m = PolygonMesh {
            positions: mesh.positions.iter().map(|&p| p * s + t).collect(),
            ..mesh.clone()
        };
        let p = Params {
            max_radius: params.max_radius.map(|r| r * s),
            ..params.clone()
        };
        let out = remesh(&m, &p, &mut |_| true).expect("remeshable");
        let r = &out.report;
        let n = r.output_vertices as f64;
        let h = r.quality.hausdorff_relative.unwrap_or(f64::NAN);
        let (n0, h0) = *base.get_or_insert((n, h));
        let (dn, dh) = (100.0 * (n / n0 - 1.0), 100.0 * (h / h0 - 1.0));
        worst = (worst.0.max(dn.abs()), worst.1.max(dh.abs()));
        let verdict = match verify_remeshed(&m, &p, &out) {
            Ok(()) => "ok".to_string(),
            Err(e) => {
                failed = true;
                format!("FAILED: {e}")
            }
        };
        failed |= dn.abs() > 1.0 || dh.abs() > 5.0 || !r.converged || !r.topology.preserved;
        println!(
            "{path} | {what} | {} V ({dn:+.2} %) | Hausdorff {h:.6} ({dh:+.2} %) | converged {} \
             preserved {} | verify {verdict}",
            r.output_vertices, r.converged, r.topology.preserved
        );
    }
    println!(
        "{path}: worst {:.2} % vertices, {:.2} % Hausdorff",
        worst.0, worst.1
    );
    if failed {
        std::process::exit(1);
    }
}
