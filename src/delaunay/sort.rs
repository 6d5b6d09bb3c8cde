//! Spatial sort for bulk insertion: biased randomized insertion order (BRIO) with each round in
//! Hilbert-curve order.
//!
//! BRIO (Amenta, Choi, Rote, *Incremental constructions con BRIO*, 2003) keeps the expected
//! cost of randomized incremental construction while giving locality: the points are shuffled,
//! split into rounds of geometrically growing size (each round 7 times the points before it,
//! CGAL's `spatial_sort` ratio 1/8), and each round is sorted along a Hilbert curve, so that
//! consecutive insertions are close and each walk from the previous insertion is short.
//!
//! Hilbert keys: coordinates are quantised to a 2^16 grid over the bounding box and mapped to
//! their position along the curve by Skilling's transpose algorithm (*Programming the Hilbert
//! curve*, AIP Conf. Proc. 707, 2004).

use glam::DVec3;

/// Bits per axis of the Hilbert grid.
const BITS: u32 = 16;
/// Rounds smaller than this are not split further.
const SMALLEST_ROUND: usize = 256;

/// Indices of the finite points of `points` in BRIO order with Hilbert-sorted rounds;
/// non-finite points are left out. Deterministic (fixed shuffle seed).
pub fn spatial_order(points: &[DVec3]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len())
        .filter(|&i| points[i].is_finite())
        .collect();
    shuffle(&mut order, 0x5eed_1234_abcd_9876);
    let (lo, hi) = bounds(points, &order);
    let scale = DVec3::splat(((1u32 << BITS) - 1) as f64) / (hi - lo).max(DVec3::splat(1e-300));
    let mut keyed: Vec<(u64, usize)> = order
        .iter()
        .map(|&i| {
            let q = ((points[i] - lo) * scale).clamp(DVec3::ZERO, DVec3::splat(65535.0));
            (hilbert_key([q.x as u32, q.y as u32, q.z as u32]), i)
        })
        .collect();
    let mut end = keyed.len();
    while end > 0 {
        let start = if end > SMALLEST_ROUND { end / 8 } else { 0 };
        keyed[start..end].sort_unstable();
        end = start;
    }
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// Bounding box of the selected points.
fn bounds(points: &[DVec3], order: &[usize]) -> (DVec3, DVec3) {
    order.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &i| (lo.min(points[i]), hi.max(points[i])),
    )
}

/// Fisher–Yates shuffle driven by splitmix64.
fn shuffle(v: &mut [usize], mut state: u64) {
    for i in (1..v.len()).rev() {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        v.swap(i, (z % (i as u64 + 1)) as usize);
    }
}

/// Position of the grid cell `x` along the 3D Hilbert curve of order `BITS` (Skilling).
fn hilbert_key(mut x: [u32; 3]) -> u64 {
    let top = 1u32 << (BITS - 1);
    // Inverse undo of the rotations and reflections.
    let mut q = top;
    while q > 1 {
        let p = q - 1;
        for i in 0..3 {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    // Gray encode.
    x[1] ^= x[0];
    x[2] ^= x[1];
    let mut t = 0;
    q = top;
    while q > 1 {
        if x[2] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    x.iter_mut().for_each(|c| *c ^= t);
    // Interleave the transposed bits, most significant first.
    let mut key = 0u64;
    for b in (0..BITS).rev() {
        for c in x {
            key = (key << 1) | ((c >> b) & 1) as u64;
        }
    }
    key
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hilbert_neighbours_along_the_curve_are_grid_neighbours() {
        // On a small sub-grid the curve visits all cells, each step to an adjacent cell.
        let n = 1u32 << BITS;
        let step = n / 4;
        let mut cells: Vec<(u64, [u32; 3])> = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..4 {
                    let c = [i * step, j * step, k * step];
                    cells.push((hilbert_key(c), c));
                }
            }
        }
        cells.sort_unstable();
        for w in cells.windows(2) {
            let d: u32 = (0..3).map(|a| w[0].1[a].abs_diff(w[1].1[a])).sum();
            assert_eq!(d, step, "{:?} -> {:?}", w[0].1, w[1].1);
        }
    }

    #[test]
    fn order_is_a_permutation_of_the_finite_points() {
        let mut pts: Vec<DVec3> = (0..1000)
            .map(|i| DVec3::new(i as f64 % 7.0, (i * 13 % 11) as f64, (i % 5) as f64))
            .collect();
        pts[3] = DVec3::NAN;
        let mut o = spatial_order(&pts);
        o.sort_unstable();
        let expected: Vec<usize> = (0..1000).filter(|&i| i != 3).collect();
        assert_eq!(o, expected);
    }
}
