//! Welding of exactly coincident vertices.
//!
//! Texture seams and per-face normals make exporters repeat a vertex once per seam side; the
//! copies have bit-identical coordinates, and without welding a closed model reads as open.
//! Only exact equality is merged (`-0.0` equals `0.0`): a tolerance would need a scale and can
//! join vertices that are meant to be apart, such as the two sides of a thin slit.

use crate::geom::DVec3;
use std::collections::HashMap;

/// For each vertex, the first vertex (in input order) at exactly the same position, and the
/// number of vertices that were merged into an earlier one.
pub fn weld_exact(positions: &[DVec3]) -> (Vec<u32>, usize) {
    let mut first_at: HashMap<[u64; 3], u32> = HashMap::with_capacity(positions.len());
    let mut representative = Vec::with_capacity(positions.len());
    let mut welded = 0usize;
    for (i, p) in positions.iter().enumerate() {
        let key = [bits(p.x), bits(p.y), bits(p.z)];
        let first = *first_at.entry(key).or_insert(i as u32);
        welded += usize::from(first != i as u32);
        representative.push(first);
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
