//! Times the phases outside the refinement that scale with the input (issue 10, item 5): the
//! self-crossing check (`input::crossing`) and the sizing field (`refine::sizing`), on one
//! closed, oriented OBJ, each `REPEAT` times (default 1), in CPU seconds of the thread (time
//! spent waiting for a core on a shared machine does not count).
//!
//! ```text
//! cargo run --release --example bench_phases -- MODEL.obj [REPEAT [crossing|sizing]]
//! ```
//! Prints the triangle count, the seconds of each phase (best of the repeats), the pairs the
//! self-join examined, and the sizing field's median and quartiles (so a change of the field
//! shows beside its cost).

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::crossing::{find_crossings, Budget};
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::refine::sizing::SizingField;
use delaunay_remesh::surface::Surface;

/// Seconds this thread has run on a CPU (`/proc/self/schedstat`, Linux): waiting for a core
/// on a shared machine does not count.
fn now() -> f64 {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").expect("Linux schedstat");
    let ns: f64 = text
        .split_whitespace()
        .next()
        .and_then(|x| x.parse().ok())
        .expect("a count");
    ns * 1e-9
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args
        .get(1)
        .expect("usage: bench_phases MODEL.obj [REPEAT [crossing|sizing]]");
    let repeat: usize = args.get(2).map_or(1, |r| r.parse().expect("a count"));
    let only = args.get(3).map_or("", |s| s.as_str());
    let mesh = parse_obj_bytes(&std::fs::read(path).expect("readable"))
        .expect("valid OBJ")
        .mesh;
    let mut tris = Vec::new();
    for f in mesh.faces() {
        for k in 1..f.len().saturating_sub(1) {
            tris.push([f[0], f[k], f[k + 1]]);
        }
    }
    let positions: Vec<DVec3> = mesh.positions.clone();
    println!("{path}: {} triangles", tris.len());
    let mut best = f64::INFINITY;
    let mut examined = 0;
    for _ in 0..if only == "sizing" { 0 } else { repeat } {
        let t0 = now();
        let found = find_crossings(&positions, &tris, Budget::for_triangles(tris.len()));
        best = best.min(now() - t0);
        examined = found.examined;
        assert!(found.pairs.is_empty(), "the model crosses itself");
    }
    println!("crossing {best:.4} s, {examined} pairs examined");
    let k = tris.len();
    let s = Surface::from_oriented_triangles(positions, tris, (0..k as u32).collect(), k);
    let mut best = f64::INFINITY;
    let mut field = None;
    if only == "crossing" {
        return;
    }
    for _ in 0..repeat {
        let t0 = now();
        let f = SizingField::from_surface(&s);
        best = best.min(now() - t0);
        field = Some(f);
    }
    let field = field.expect("one run");
    let integral = field.inverse_square_integral(&s);
    let mut h = field.vertex;
    h.sort_by(f64::total_cmp);
    let q = |x: f64| h[((h.len() - 1) as f64 * x) as usize];
    println!(
        "sizing {best:.4} s, H quartiles {:.4e} {:.4e} {:.4e}, integral {:.4e}",
        q(0.25),
        q(0.5),
        q(0.75),
        integral
    );
}
