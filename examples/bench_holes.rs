//! Times hole filling (`input::holes::fill_holes`) on OBJ files and prints each hole's figures.
//!
//! ```text
//! cargo run --release --example bench_holes -- FILE.obj [FILE.obj ...]
//! ```
//!
//! Per file: the median of 3 runs of `fill_holes` alone (loops, triangulation, refinement,
//! fairing; parsing excluded), then one line per hole.

use delaunay_remesh::input::holes::{fill_holes, FillOptions};
use delaunay_remesh::input::obj::parse_obj_bytes;
use std::time::Instant;

fn main() {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: bench_holes FILE.obj [FILE.obj ...]");
        std::process::exit(2);
    }
    let opts = FillOptions {
        weld: true,
        max_hole_edges: None,
    };
    for file in files {
        let bytes = std::fs::read(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
        let mesh = parse_obj_bytes(&bytes)
            .unwrap_or_else(|e| panic!("{file}: {e}"))
            .mesh;
        let mut seconds = Vec::new();
        let mut last = None;
        for _ in 0..3 {
            let start = Instant::now();
            let filled = fill_holes(&mesh, &opts);
            seconds.push(start.elapsed().as_secs_f64());
            last = Some(filled);
        }
        seconds.sort_by(f64::total_cmp);
        match last.expect("ran") {
            Err(e) => println!("{file}: {} {e}", e.code()),
            Ok(None) => println!("{file}: closed, nothing to fill ({:.3} s)", seconds[1]),
            Ok(Some(filled)) => {
                println!(
                    "{file}: {} holes filled in {:.3} s (median of 3)",
                    filled.holes.len(),
                    seconds[1]
                );
                for h in &filled.holes {
                    println!(
                        "  {} edges: area {:.4e}, {} vertices and {} triangles added, largest dihedral {:.1}°, fairing {}",
                        h.boundary_edges,
                        h.area,
                        h.added_vertices,
                        h.added_triangles,
                        h.max_dihedral_deg,
                        if h.fairing_converged { "converged" } else { "hit its work bound" }
                    );
                }
            }
        }
    }
}
