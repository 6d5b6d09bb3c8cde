//! Translation and scale invariance of one model (issue 11, item 3): remeshes it as given, then
//! moved and scaled, and prints the vertex count and relative Hausdorff distance of each run
//! against the first, with `converged`, `preserved` and the verdict of `verify_remeshed`.
//!
//! ```text
//! cargo run --release --example remesh_invariance -- MESH.obj [--lambda L] [--cap-relative F]
//!     [--distance-relative F] [--features] [--cells N]
//! ```
//! `--cap-relative F` sets `maxRadius` to `F` times the model's bounding-box diagonal (scaled
//! with the model), `--distance-relative F` sets `maxDistanceRelative`.
//!
//! A copy moved by `t` holds `fl(x + t)`: another model, the rounding `fl(x + t) - t` moved
//! exactly, and the working frame is exactly invariant under exact moves (`geom::frame`). So
//! each move is also run in place on that rounding, and the two runs must be the same bit for
//! bit (triangles and working positions): what a move changes is only the input's rounding.
//!
//! `--cells N` measures what that rounding alone does: `N` models in place, each coordinate
//! drawn within 0.49 ulp (at 1e6) of the moved copy's, moved back, so that **every one of them,
//! moved by (1e6, 1e6, 0), is the same file** as the model moved. Their runs in place are the
//! references the issue compares with; when their Hausdorff distances spread by more than a
//! factor `1.05 / 0.95`, no run on that one moved file (whatever its frame) can be within ±5 %
//! of each, and the line says so.
//!
//! Exit status 1 when a run is off by more than 1 % in vertices or 5 % in Hausdorff distance,
//! fails verification, or differs from the run of its rounding in place.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::{remesh, verify_remeshed, Params, Remeshed};

#[path = "common/model_args.rs"]
mod model_args;

/// A deterministic uniform draw in `[-1, 1)` (splitmix64).
fn draw(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

fn with_positions(mesh: &PolygonMesh, f: impl Fn(DVec3) -> DVec3) -> PolygonMesh {
    PolygonMesh {
        positions: mesh.positions.iter().map(|&p| f(p)).collect(),
        ..mesh.clone()
    }
}

fn main() {
    let (path, mesh, params, extra) = model_args::parse_with("remesh_invariance", &["--cells"]);
    let cells = extra
        .iter()
        .find(|e| e.0 == "--cells")
        .map_or(0, |e| e.1 as u64);
    let run = |m: &PolygonMesh, s: f64| -> (Params, Remeshed) {
        let p = Params {
            max_radius: params.max_radius.map(|r| r * s),
            ..params.clone()
        };
        let out = remesh(m, &p, &mut |_| true).expect("remeshable");
        (p, out)
    };
    let figures = |out: &Remeshed| {
        (
            out.report.output_vertices as f64,
            out.report.quality.hausdorff_relative.unwrap_or(f64::NAN),
        )
    };
    type Move = (&'static str, f64, DVec3);
    let far = DVec3::new(1e6, 1e6, 0.0);
    let moves: [Move; 7] = [
        ("as given", 1.0, DVec3::ZERO),
        ("moved by (1e6, 1e6, 0)", 1.0, far),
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
        let m = with_positions(&mesh, |p| p * s + t);
        let (p, out) = run(&m, s);
        let r = &out.report;
        let (n, h) = figures(&out);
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
        // A move: the run of its rounding in place must be this one.
        let rounding = if t != DVec3::ZERO {
            let back = with_positions(&m, |p| p - t);
            let (_, b) = run(&back, s);
            let same = b.triangles == out.triangles && b.working_positions == out.working_positions;
            failed |= !same;
            match same {
                true => " | its rounding in place: the same run".to_string(),
                false => " | its rounding in place: ANOTHER RUN".to_string(),
            }
        } else {
            String::new()
        };
        println!(
            "{path} | {what} | {} V ({dn:+.2} %) | Hausdorff {h:.6} ({dh:+.2} %) | converged {} \
             preserved {} | verify {verdict}{rounding}",
            r.output_vertices, r.converged, r.topology.preserved
        );
    }
    println!(
        "{path}: worst {:.2} % vertices, {:.2} % Hausdorff",
        worst.0, worst.1
    );
    if cells > 0 {
        let moved: Vec<DVec3> = mesh.positions.iter().map(|&p| p + far).collect();
        // The model as given is one of them (its moved copy is the moved copy).
        let (n0, h0) = base.unwrap();
        let mut spread = (n0, n0, h0, h0);
        for k in 0..cells {
            let mut state = 0x5eed_0000 + k;
            // Within 0.49 ulp of the moved copy's coordinate, moved back (exact at 1e6).
            let mut cell = |x: f64, t: f64| {
                let ulp = f64::from_bits(x.to_bits() + 1) - x;
                (x - t) + 0.49 * ulp * draw(&mut state)
            };
            let positions: Vec<DVec3> = moved
                .iter()
                .zip(&mesh.positions)
                .map(|(m, p)| DVec3::new(cell(m.x, far.x), cell(m.y, far.y), p.z))
                .collect();
            let inside = positions.iter().zip(&moved).all(|(&q, &m)| q + far == m);
            assert!(inside, "each model of the cell, moved, is the moved copy");
            let m = PolygonMesh {
                positions,
                ..mesh.clone()
            };
            let (_, out) = run(&m, 1.0);
            let (n, h) = figures(&out);
            spread = (
                spread.0.min(n),
                spread.1.max(n),
                spread.2.min(h),
                spread.3.max(h),
            );
            println!(
                "{path} | in place, sharing the moved copy's file, {k} | {n} V ({:+.2} %) | \
                 Hausdorff {h:.6} ({:+.2} %)",
                100.0 * (n / n0 - 1.0),
                100.0 * (h / h0 - 1.0)
            );
        }
        let fits = |lo: f64, hi: f64, tol: f64| hi / lo <= (1.0 + tol) / (1.0 - tol);
        println!(
            "{path}: {} inputs with one moved copy (the model and {cells} more): {:.0}..{:.0} V, \
             Hausdorff {:.6}..{:.6} (x{:.3}); one run on the moved file {} be within ±1 % in \
             vertices of all of them, and {} be within ±5 % in Hausdorff distance",
            cells + 1,
            spread.0,
            spread.1,
            spread.2,
            spread.3,
            spread.3 / spread.2,
            if fits(spread.0, spread.1, 0.01) {
                "can"
            } else {
                "cannot"
            },
            if fits(spread.2, spread.3, 0.05) {
                "can"
            } else {
                "cannot"
            },
        );
    }
    if failed {
        std::process::exit(1);
    }
}
