//! Times the phases outside the refinement that scale with the input (issue 10, item 5):
//! validation (`input::validate`, which includes the self-crossing check), the self-crossing
//! check alone (`input::crossing`), the BVH (`SurfaceOracle::new`), the sizing field
//! (`refine::sizing`) and, given an output mesh, the Hausdorff estimate
//! (`refine::distance`), on one closed, oriented OBJ, each `REPEAT` times (default 1), in CPU
//! seconds of the process (all threads: with the `parallel` feature the pool's work counts)
//! and in wall seconds.
//!
//! ```text
//! cargo run --release --example bench_phases -- MODEL.obj [REPEAT [PHASE [OUTPUT.obj]]]
//! ```
//! `PHASE` is `all` (default) or one of `validate`, `crossing`, `bvh`, `sizing`,
//! `hausdorff`; `OUTPUT.obj` (a remeshed `MODEL.obj`, e.g. from `remesh MODEL.obj -o
//! OUTPUT.obj`) is the T of the Hausdorff estimate, which is skipped without it. Prints the
//! triangle count, per phase the best CPU and wall seconds of the repeats, the pairs the
//! self-join examined, the sizing field's quartiles and `∫1/H²`, and the estimate (so a change
//! of a result shows beside its cost).

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::crossing::{find_crossings, Budget};
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::validate::{validate, ValidateOptions};
use delaunay_remesh::refine::distance::hausdorff_relative;
use delaunay_remesh::refine::sizing::SizingField;
use delaunay_remesh::surface::{Surface, SurfaceOracle};
use std::time::Instant;

/// CPU seconds of this process, all threads (the sum of `/proc/self/task/*/schedstat`,
/// Linux, in nanoseconds; waiting for a core on a shared machine does not count).
fn cpu() -> f64 {
    let mut ns = 0.0;
    for task in std::fs::read_dir("/proc/self/task").expect("Linux /proc") {
        let path = task.expect("a task").path().join("schedstat");
        if let Ok(text) = std::fs::read_to_string(path) {
            ns += text
                .split_whitespace()
                .next()
                .and_then(|x| x.parse::<f64>().ok())
                .unwrap_or(0.0);
        }
    }
    ns * 1e-9
}

/// Runs `f` `repeat` times; prints the best CPU and wall seconds under `name` and returns
/// the last result.
fn time<T>(name: &str, repeat: usize, mut f: impl FnMut() -> T) -> T {
    let (mut best_cpu, mut best_wall) = (f64::INFINITY, f64::INFINITY);
    let mut out = None;
    for _ in 0..repeat.max(1) {
        let (c0, w0) = (cpu(), Instant::now());
        out = Some(f());
        best_cpu = best_cpu.min(cpu() - c0);
        best_wall = best_wall.min(w0.elapsed().as_secs_f64());
    }
    println!("{name:<10} cpu {best_cpu:.4} s  wall {best_wall:.4} s");
    out.expect("one run")
}

fn triangles_of(path: &str) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mesh = parse_obj_bytes(&std::fs::read(path).expect("readable"))
        .expect("valid OBJ")
        .mesh;
    let mut tris = Vec::new();
    for f in mesh.faces() {
        for k in 1..f.len().saturating_sub(1) {
            tris.push([f[0], f[k], f[k + 1]]);
        }
    }
    (mesh.positions.clone(), tris)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: bench_phases MODEL.obj [REPEAT [PHASE [OUTPUT.obj]]]";
    let path = args.get(1).expect(usage);
    let repeat: usize = args.get(2).map_or(1, |r| r.parse().expect("a count"));
    let only = args.get(3).map_or("all", |s| s.as_str());
    let run = |phase: &str| only == "all" || only == phase;
    let mesh = parse_obj_bytes(&std::fs::read(path).expect("readable"))
        .expect("valid OBJ")
        .mesh;
    let (positions, tris) = triangles_of(path);
    println!("{path}: {} triangles", tris.len());
    if run("validate") {
        let v = time("validate", repeat, || {
            validate(&mesh, None, &ValidateOptions::default()).expect("a valid mesh")
        });
        println!(
            "           of which self-crossing {:.3} s",
            v.self_crossing_seconds
        );
    }
    if run("crossing") {
        let found = time("crossing", repeat, || {
            find_crossings(&positions, &tris, Budget::for_triangles(tris.len()))
        });
        assert!(found.pairs.is_empty(), "the model crosses itself");
        println!("           {} pairs examined", found.examined);
    }
    let k = tris.len();
    let s = Surface::from_oriented_triangles(positions, tris, (0..k as u32).collect(), k);
    if run("sizing") {
        let field = time("sizing", repeat, || SizingField::from_surface(&s));
        let integral = field.inverse_square_integral(&s);
        let mut h = field.vertex;
        h.sort_by(f64::total_cmp);
        let q = |x: f64| h[((h.len() - 1) as f64 * x) as usize];
        println!(
            "           H quartiles {:.4e} {:.4e} {:.4e}, integral {:.4e}",
            q(0.25),
            q(0.5),
            q(0.75),
            integral
        );
    }
    if !(run("bvh") || run("hausdorff")) {
        return;
    }
    let oracle = time("bvh", repeat, || SurfaceOracle::new(s.clone()));
    if let (true, Some(out)) = (run("hausdorff"), args.get(4)) {
        let (t_positions, t_tris) = triangles_of(out);
        // No known triangle of G per output vertex here (the run has them): unseeded.
        let near = vec![u32::MAX; t_positions.len()];
        let d = time("hausdorff", repeat, || {
            hausdorff_relative(&oracle, &t_positions, &t_tris, &near)
        });
        println!("           {d:?} of the diagonal");
    }
}
