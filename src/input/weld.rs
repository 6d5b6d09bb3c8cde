//! Welding of exactly coincident vertices.
//!
//! Texture seams and per-face normals make exporters repeat a vertex once per seam side; the
//! copies have bit-identical coordinates, and without welding a closed model reads as open.
//! Only exact equality is merged (`-0.0` equals `0.0`): a tolerance would need a scale and can
//! join vertices that are meant to be apart, such as the two sides of a thin slit.

use crate::geom::DVec3;

/// For each vertex, the first vertex (in input order) at exactly the same position, and the
/// number of vertices that were merged into an earlier one. One sort of `(bits, index)` keys
/// (no hashing): each run of equal bits starts at its first vertex.
pub fn weld_exact(positions: &[DVec3]) -> (Vec<u32>, usize) {
    let mut keyed: Vec<([u64; 3], u32)> = positions
        .iter()
        .enumerate()
        .map(|(i, p)| ([bits(p.x), bits(p.y), bits(p.z)], i as u32))
        .collect();
    keyed.sort_unstable();
    let mut representative = vec![0u32; positions.len()];
    let mut welded = 0usize;
    for run in keyed.chunk_by(|a, b| a.0 == b.0) {
        let first = run[0].1;
        welded += run.len() - 1;
        for &(_, i) in run {
            representative[i as usize] = first;
        }
    }
    (representative, welded)
}

/// The identity map (welding off).
pub fn no_weld(vertex_count: usize) -> Vec<u32> {
    (0..vertex_count as u32).collect()
}

/// Bit pattern of `x` with `-0.0` folded onto `0.0`, so that equal numbers have equal keys.
fn bits(x: f64) -> u64 {
    if x == 0.0 {
        0
    } else {
        x.to_bits()
    }
}
