//! Benchmark of the remesher: one JSON line per run with sizes, time per phase, throughput and
//! quality, so runs can be compared side by side.
//!
//! ```text
//! cargo run --release --example bench_remesh -- MESH.obj [--lambda L ...] [--max-radius R ...]
//! ```
//! Several `--lambda` / `--max-radius` values run one after another on the same surface; the
//! size cap makes the output size grow by a known factor (halving R roughly quadruples it),
//! which is how the near-linear scaling of the incremental refinement is measured.

use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::{remesh, Params};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: bench_remesh MESH.obj [--lambda L]... [--max-radius R]...");
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("readable mesh");
    let mesh = parse_obj_bytes(&bytes).expect("valid OBJ").mesh;
    let mut runs: Vec<Params> = Vec::new();
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        let value: f64 = it.next().and_then(|v| v.parse().ok()).expect("a number");
        runs.push(match flag.as_str() {
            "--lambda" => Params {
                lambda: value,
                ..Params::default()
            },
            "--max-radius" => Params {
                lambda: 0.2,
                max_radius: Some(value),
                ..Params::default()
            },
            other => panic!("unknown option {other}"),
        });
    }
    if runs.is_empty() {
        runs.push(Params::default());
    }
    for params in runs {
        let out = remesh(&mesh, &params, &mut |_| true).expect("remeshable");
        let r = &out.report;
        let s = &r.phase_seconds;
        println!(
            "{{\"mesh\":{:?},\"lambda\":{},\"maxRadius\":{},\"outputVertices\":{},\"outputTriangles\":{},\
             \"seconds\":{:.3},\"manifold\":{:.3},\"topology\":{:.3},\"geometry\":{:.3},\
             \"verticesPerSecond\":{:.0},\"converged\":{},\"preserved\":{},\"minAngleDeg\":{:.2},\
             \"maxRadiusEdge\":{:.4},\"below30\":{:.4},\"hausdorffRelative\":{:.5}}}",
            path,
            params.lambda,
            params.max_radius.map_or("null".into(), |m| m.to_string()),
            r.output_vertices,
            r.output_triangles,
            s.total,
            s.manifold,
            s.topology,
            s.geometry,
            r.samples as f64 / s.total,
            r.converged,
            r.topology.preserved,
            r.quality.min_angle_deg,
            r.quality.max_radius_edge,
            r.quality.below30_fraction,
            r.quality.hausdorff_relative.unwrap_or(f64::NAN)
        );
    }
}
