//! Liepa's minimum-weight triangulation (`input::holes::triangulate`) against a brute force
//! over every triangulation of small polygons: what the dynamic program guarantees, and how
//! often its lexicographic (angle, then area) weight finds the true optimum.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::holes::triangulate::{
    min_weight_triangulation, weight_of, Objective, Weight,
};

/// xorshift64*: a fixed, dependency-free random sequence.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A hole: a wobbly loop around the z axis, and outside each edge a mesh triangle leaning
/// outwards and randomly up or down.
fn random_hole(rng: &mut Rng, n: usize) -> (Vec<DVec3>, Vec<Option<DVec3>>) {
    let corners: Vec<DVec3> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * (i as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = rng.range(0.6, 1.4);
            DVec3::new(r * a.cos(), r * a.sin(), rng.range(-0.5, 0.5))
        })
        .collect();
    let outside = (0..n)
        .map(|i| {
            let mid = 0.5 * (corners[i] + corners[(i + 1) % n]);
            let out = DVec3::new(mid.x, mid.y, 0.0).normalize();
            Some(mid + 0.5 * out + DVec3::new(0.0, 0.0, rng.range(-0.6, 0.6)))
        })
        .collect();
    (corners, outside)
}

/// Every triangulation of the polygon `i..=k` (triangles `(i, m, k)`, `i < m < k`).
fn all_triangulations(i: usize, k: usize) -> Vec<Vec<[usize; 3]>> {
    if k - i < 2 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for m in i + 1..k {
        for left in all_triangulations(i, m) {
            for right in all_triangulations(m, k) {
                let mut t = vec![[i, m, k]];
                t.extend_from_slice(&left);
                t.extend_from_slice(&right);
                out.push(t);
            }
        }
    }
    out
}

/// The best weight over all admissible triangulations.
fn brute_force(
    corners: &[DVec3],
    outside: &[Option<DVec3>],
    is_mesh_edge: &dyn Fn(usize, usize) -> bool,
    objective: Objective,
) -> Option<Weight> {
    let n = corners.len();
    all_triangulations(0, n - 1)
        .iter()
        .filter_map(|t| weight_of(corners, outside, is_mesh_edge, t))
        .fold(None, |best: Option<Weight>, w| match best {
            Some(b) if !w.better(&b, objective) => Some(b),
            _ => Some(w),
        })
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

/// A valid triangulation: n − 2 triangles `(i, m, k)` with `i < m < k` whose edges are the
/// polygon's edges once each and n − 3 diagonals twice each.
fn assert_triangulates(n: usize, triangles: &[[usize; 3]]) {
    assert_eq!(triangles.len(), n - 2);
    let mut uses = std::collections::HashMap::new();
    for t in triangles {
        assert!(t[0] < t[1] && t[1] < t[2] && t[2] < n, "{t:?}");
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[0], t[2])] {
            *uses.entry((a, b)).or_insert(0) += 1;
        }
    }
    for (&(a, b), &count) in &uses {
        let side = b == a + 1 || (a == 0 && b == n - 1);
        assert_eq!(count, if side { 1 } else { 2 }, "edge {a}-{b}");
    }
    assert_eq!(uses.len(), n + n - 3);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn area_is_exact_and_the_reported_weight_is_the_true_one() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let none = |_: usize, _: usize| false;
    for n in 3..=8 {
        for _ in 0..40 {
            let (corners, outside) = random_hole(&mut rng, n);
            for objective in [Objective::Area, Objective::AngleThenArea] {
                let dp = min_weight_triangulation(&corners, &outside, &none, objective)
                    .expect("a patch");
                assert_triangulates(n, &dp.triangles);
                let truth = weight_of(&corners, &outside, &none, &dp.triangles).unwrap();
                assert!(
                    close(dp.weight.area, truth.area),
                    "{:?} {truth:?}",
                    dp.weight
                );
                assert!(
                    close(dp.weight.bend, truth.bend),
                    "{:?} {truth:?}",
                    dp.weight
                );
                let best = brute_force(&corners, &outside, &none, objective).unwrap();
                match objective {
                    Objective::Area => assert!(close(dp.weight.area, best.area)),
                    Objective::AngleThenArea => {
                        // Never better than the optimum (which would mean a broken weight).
                        assert!(dp.weight.bend >= best.bend - 1e-12);
                        if n <= 4 {
                            // Sub-problems of 3 corners have one triangulation: exact.
                            assert!(
                                close(dp.weight.bend, best.bend)
                                    && close(dp.weight.area, best.area)
                            );
                        }
                    }
                }
            }
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn forbidden_diagonals_are_avoided_and_none_only_when_nothing_is_left() {
    let mut rng = Rng(42);
    let (mut found, mut empty) = (0, 0);
    for n in 4..=8 {
        for _ in 0..40 {
            let (corners, outside) = random_hole(&mut rng, n);
            let forbidden: Vec<bool> = (0..n * n).map(|_| rng.next() < 0.35).collect();
            let is_mesh_edge = |i: usize, k: usize| forbidden[i * n + k];
            let dp = min_weight_triangulation(&corners, &outside, &is_mesh_edge, Objective::Area);
            let best = brute_force(&corners, &outside, &is_mesh_edge, Objective::Area);
            match (dp, best) {
                (Some(dp), Some(best)) => {
                    found += 1;
                    assert!(weight_of(&corners, &outside, &is_mesh_edge, &dp.triangles).is_some());
                    assert!(close(dp.weight.area, best.area));
                }
                (None, None) => empty += 1,
                (dp, best) => panic!("dp {dp:?} vs brute force {best:?}"),
            }
        }
    }
    assert!(
        found > 0 && empty > 0,
        "both cases occur: {found} / {empty}"
    );
}

/// Zero-area triangles are never used: collinear corners have no patch.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn collinear_corners_have_no_patch() {
    let corners = [0.0, 1.0, 2.0].map(|x| DVec3::new(x, 0.0, 0.0));
    let none = |_: usize, _: usize| false;
    assert!(min_weight_triangulation(&corners, &[None; 3], &none, Objective::Area).is_none());
}

/// How often the lexicographic program finds the optimum of the angle term (printed for the
/// notes); what is asserted is only that it never claims better than the optimum.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn angle_term_agreement_with_brute_force() {
    let mut rng = Rng(7);
    let none = |_: usize, _: usize| false;
    for n in 5..=8 {
        let (mut exact, mut worst_gap, trials) = (0, 0.0f64, 100);
        for _ in 0..trials {
            let (corners, outside) = random_hole(&mut rng, n);
            let dp = min_weight_triangulation(&corners, &outside, &none, Objective::AngleThenArea)
                .unwrap();
            let best = brute_force(&corners, &outside, &none, Objective::AngleThenArea).unwrap();
            let gap = dp.weight.max_angle_deg() - best.max_angle_deg();
            assert!(gap >= -1e-9);
            exact += usize::from(gap <= 1e-9);
            worst_gap = worst_gap.max(gap);
        }
        println!("n = {n}: angle optimum found in {exact}/{trials}, worst {worst_gap:.2}° off");
    }
}
