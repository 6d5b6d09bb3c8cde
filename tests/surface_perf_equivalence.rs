//! The fast paths of the surface queries against their reference versions, bit for bit:
//! cell clips from candidate lists (plane values cached per vertex of G, up to 64 planes; the
//! per-triangle evaluation beyond) against the brute-force clip, which evaluates every plane at
//! every triangle corner; and segment queries whose direction has zero or subnormal components
//! (the flat-axis cases of the BVH slab test) against the brute-force loop; and segment
//! traversals entered through the BVH's entry grid against the traversal from the root (the
//! same triangles in the same order), for segments from far below a grid cell to across G.

mod surface_support;

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::surface::{CellClip, ClipScratch, SurfaceOracle};
use surface_support::*;

/// Every field of two cell clips, compared exactly.
fn assert_same_cell(name: &str, fast: &CellClip, brute: &CellClip) {
    let f = |c: &CellClip| {
        (
            c.empty,
            c.furthest,
            c.furthest_dist.to_bits(),
            (c.vertices, c.edges, c.triangles),
            c.components,
        )
    };
    assert_eq!(f(fast), f(brute), "{name}");
    // The refinement's variants do not count boundary cycles; the brute force does.
    assert!(brute.boundary_cycles.is_some(), "{name}");
    if let Some(b) = fast.boundary_cycles {
        assert_eq!(Some(b), brute.boundary_cycles, "{name}");
    }
}

/// `count` neighbours around `site` within `radius` (some repeated, one equal to the site).
fn neighbours(
    rng: &mut Rng,
    o: &SurfaceOracle,
    site: DVec3,
    radius: f64,
    count: usize,
) -> Vec<DVec3> {
    let mut out: Vec<DVec3> = (0..count)
        .map(|_| {
            if rng.below(2) == 0 {
                site + rng.direction() * radius * rng.range(0.2, 1.0)
            } else {
                let (p, _) = point_on(o, rng);
                site + (p - site).clamp_length_max(radius)
            }
        })
        .collect();
    if count > 4 {
        out[1] = out[0];
        out[3] = site;
    }
    out
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cell_clips_among_candidates_equal_brute_force_seed_4242() {
    let mut rng = Rng(4242);
    let mut scratch = ClipScratch::default();
    let (mut meeting, mut again) = (Vec::new(), Vec::new());
    for (name, o) in test_surfaces() {
        let all: Vec<u32> = (0..o.surface().triangles.len() as u32).collect();
        let diag = o.surface().bbox.diagonal();
        for round in 0..150 {
            let (site, _) = point_on(&o, &mut rng);
            // Mostly refinement-like cells (15-25 planes), some beyond the 64-plane cache.
            let count = match round % 5 {
                0 => 70 + rng.below(30),
                _ => 3 + rng.below(25),
            };
            let radius = diag * rng.range(0.02, 0.3);
            let others = neighbours(&mut rng, &o, site, radius, count);
            let brute = o.clip_cell_brute(site, &others, &mut scratch);
            let fast = o.clip_cell_among(site, &others, &all, &mut scratch, &mut meeting);
            assert_same_cell(name, &fast, &brute);
            // The meeting triangles are a complete candidate list for the same cell...
            let again_clip = o.clip_cell_among(site, &others, &meeting, &mut scratch, &mut again);
            assert_same_cell(name, &again_clip, &brute);
            assert_eq!(meeting, again, "{name}");
            assert_eq!(meeting.len(), brute.triangles, "{name}");
            // ... and the same list as the BVH clip reports.
            let tracked = o.clip_cell_tracked(site, &others, o.bounds(), &mut scratch, &mut again);
            assert_same_cell(name, &tracked, &brute);
            assert_eq!(meeting, again, "{name}");
            assert_eq!(tracked.boundary_cycles, None, "{name}");
            // The BVH clip counts them, like the brute force.
            let counted = o.clip_cell(site, &others, o.bounds(), &mut scratch);
            assert_same_cell(name, &counted, &brute);
            assert_eq!(counted.boundary_cycles, brute.boundary_cycles, "{name}");
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn axis_aligned_and_subnormal_segments_equal_brute_force_seed_77() {
    let mut rng = Rng(77);
    let (mut fast, mut brute) = (Vec::new(), Vec::new());
    let mut checked = 0;
    for (name, o) in test_surfaces() {
        let s = o.surface();
        let reach = s.bbox.diagonal();
        for _ in 0..200 {
            // Through a vertex of G or a random point on it, along a coordinate axis, with the
            // other coordinates kept, nudged by one ulp, or moved by a subnormal amount.
            let through = if rng.below(2) == 0 {
                s.positions[rng.below(s.positions.len())]
            } else {
                point_on(&o, &mut rng).0
            };
            let axis = rng.below(3);
            let mut a = through;
            let mut b = through;
            a[axis] -= reach;
            b[axis] += reach;
            let other = (axis + 1 + rng.below(2)) % 3;
            match rng.below(4) {
                0 => {}
                1 => b[other] = f64::from_bits(b[other].to_bits() + 1),
                2 => b[other] += 5e-324,
                _ => a[other] -= 5e-324,
            }
            for (p, q) in [(a, b), (b, a)] {
                o.segment_hits(p, q, &mut fast);
                o.segment_hits_brute(p, q, &mut brute);
                assert_eq!(fast, brute, "{name}: {p:?} -> {q:?}");
                checked += (!fast.is_empty()) as usize;
            }
        }
    }
    assert!(checked > 100, "too few segments met G: {checked}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn entry_grid_traversals_equal_root_traversals_seed_91() {
    let mut rng = Rng(91);
    let (mut fast, mut root) = (Vec::new(), Vec::new());
    let (mut hits, mut misses) = (0, 0);
    for (name, o) in test_surfaces() {
        let s = o.surface();
        let diag = s.bbox.diagonal();
        let bounds = o.bounds();
        for k in 0..2000 {
            // Lengths from 1e-6 to 2 diagonals, near G or anywhere in its box, some ending
            // exactly on a vertex of G or outside the box.
            let len = diag * 10f64.powf(rng.range(-6.0, 0.3));
            let a = match k % 3 {
                0 => point_on(&o, &mut rng).0 + rng.direction() * len * rng.unit(),
                1 => rng.in_box(bounds.min, bounds.max),
                _ => s.positions[rng.below(s.positions.len())],
            };
            let b = a + rng.direction() * len;
            fast.clear();
            root.clear();
            o.bvh().for_each_on_segment(a, b, |i| fast.push(i));
            o.bvh()
                .for_each_on_segment_from_root(a, b, |i| root.push(i));
            assert_eq!(fast, root, "{name}: {a:?} -> {b:?}");
            if fast.is_empty() {
                misses += 1;
            } else {
                hits += 1;
            }
        }
    }
    assert!(hits > 1000 && misses > 1000, "{hits} near, {misses} away");
}
