//! The power predicates of weighted points (`geom::power`) against an exact brute force: the
//! 5×5 lifted determinant in big integers (every `f64` is an integer times a power of two),
//! on random, nearly degenerate and exactly degenerate inputs (cospherical, coplanar,
//! orthogonal weighted spheres, equal weights, huge and tiny weights); with weights zero
//! against `insphere` and against the Delaunay core's perturbed tetrahedralization.

use delaunay_remesh::delaunay::{Delaunay, INFINITE};
use delaunay_remesh::geom::power::{
    power_compare, power_test, power_test_double_word, power_test_exact, power_test_perturbed,
    WeightedPoint,
};
use delaunay_remesh::geom::predicates::{insphere, orient3d, Sign};
use delaunay_remesh::geom::DVec3;
use num_bigint::BigInt;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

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
    fn int(&mut self, n: i64) -> f64 {
        (self.next() * (2 * n + 1) as f64).floor() - n as f64
    }
}

/// `x = m · 2^e` exactly, `m` an integer.
fn decompose(x: f64) -> (i64, i32) {
    if x == 0.0 {
        return (0, 0);
    }
    let bits = x.to_bits();
    let sign = if bits >> 63 == 1 { -1 } else { 1 };
    let exponent = ((bits >> 52) & 0x7ff) as i32;
    let fraction = (bits & ((1 << 52) - 1)) as i64;
    match exponent {
        0 => (sign * fraction, -1074),
        _ => (sign * (fraction | (1 << 52)), exponent - 1075),
    }
}

/// `x · 2^shift` as an integer (`shift` large enough).
fn scaled(x: f64, shift: i32) -> BigInt {
    let (m, e) = decompose(x);
    assert!(e + shift >= 0 || m == 0, "shift too small");
    BigInt::from(m) << (e + shift).max(0) as usize
}

/// The scale `2^s` making every coordinate an integer and every weight (scaled by `2^2s`,
/// as squared lengths are) one too.
fn shift_for(points: &[WeightedPoint]) -> i32 {
    let low = |x: f64| if x == 0.0 { 0 } else { -decompose(x).1 };
    let mut s = 0;
    for p in points {
        for c in p.position.to_array() {
            s = s.max(low(c));
        }
        s = s.max((low(p.weight) + 1) / 2);
    }
    s
}

fn sign(x: &BigInt) -> Sign {
    match x.sign() {
        num_bigint::Sign::Plus => Sign::Positive,
        num_bigint::Sign::Minus => Sign::Negative,
        num_bigint::Sign::NoSign => Sign::Zero,
    }
}

/// The determinant of a 4×4 integer matrix by its 24 permutations.
fn det4(m: &[[BigInt; 4]; 4]) -> BigInt {
    let mut total = BigInt::from(0);
    let mut perm = [0usize, 1, 2, 3];
    // Heap's algorithm over the 24 permutations, tracking the parity.
    fn visit(
        k: usize,
        perm: &mut [usize; 4],
        odd: bool,
        m: &[[BigInt; 4]; 4],
        total: &mut BigInt,
    ) -> bool {
        if k == 1 {
            let mut term = BigInt::from(1);
            for (row, &col) in perm.iter().enumerate() {
                term *= &m[row][col];
            }
            if odd {
                *total -= term;
            } else {
                *total += term;
            }
            return odd;
        }
        let mut odd = visit(k - 1, perm, odd, m, total);
        for i in 0..k - 1 {
            if k % 2 == 0 {
                perm.swap(i, k - 1);
            } else {
                perm.swap(0, k - 1);
            }
            odd = visit(k - 1, perm, !odd, m, total);
        }
        odd
    }
    visit(4, &mut perm, false, m, &mut total);
    total
}

/// The power test by brute force: the 5×5 determinant of rows `(x, y, z, |p|² − w, 1)`
/// (expanded along the last column after subtracting `e`'s row), in exact integers.
fn brute_power(t: [WeightedPoint; 4], e: WeightedPoint) -> Sign {
    let all = [t[0], t[1], t[2], t[3], e];
    let s = shift_for(&all);
    let lift = |p: &WeightedPoint| {
        let [x, y, z] = p.position.to_array().map(|c| scaled(c, s));
        let (x, y, z) = (x.clone(), y.clone(), z.clone());
        (
            x.clone(),
            y.clone(),
            z.clone(),
            &x * &x + &y * &y + &z * &z - scaled(p.weight, 2 * s),
        )
    };
    let (ex, ey, ez, el) = lift(&e);
    let rows: Vec<[BigInt; 4]> = t
        .iter()
        .map(|p| {
            let (x, y, z, l) = lift(p);
            [x - &ex, y - &ey, z - &ez, l - &el]
        })
        .collect();
    sign(&det4(&[
        rows[0].clone(),
        rows[1].clone(),
        rows[2].clone(),
        rows[3].clone(),
    ]))
}

/// `(|x − p|² − w_p) − (|x − q|² − w_q)` by brute force.
fn brute_compare(p: WeightedPoint, q: WeightedPoint, x: DVec3) -> Sign {
    let s = shift_for(&[p, q, WeightedPoint::unweighted(x)]);
    let power = |a: WeightedPoint| {
        let d: Vec<BigInt> = (0..3)
            .map(|k| scaled(x.to_array()[k], s) - scaled(a.position.to_array()[k], s))
            .collect();
        d.iter().map(|c| c * c).sum::<BigInt>() - scaled(a.weight, 2 * s)
    };
    sign(&(power(p) - power(q)))
}

fn wp(p: DVec3, w: f64) -> WeightedPoint {
    WeightedPoint::new(p, w)
}

/// Checks one case every way: filtered = exact = brute force, the double-word stage where it
/// answers; with zero weights = insphere.
fn check(t: [WeightedPoint; 4], e: WeightedPoint) -> Sign {
    let expected = brute_power(t, e);
    if let Some(s) = power_test_double_word(t[0], t[1], t[2], t[3], e) {
        assert_eq!(s, expected, "double word {t:?} {e:?}");
    }
    let filtered = power_test(t[0], t[1], t[2], t[3], e);
    assert_eq!(filtered, expected, "filtered {t:?} {e:?}");
    assert_eq!(
        power_test_exact(t[0], t[1], t[2], t[3], e),
        expected,
        "exact {t:?} {e:?}"
    );
    if t.iter().chain([&e]).all(|p| p.weight == 0.0) {
        let p = t.map(|q| q.position);
        assert_eq!(insphere(p[0], p[1], p[2], p[3], e.position), expected);
    }
    expected
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn random_and_nearly_degenerate_inputs_agree_with_the_brute_force() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut signs = [0usize; 3];
    for round in 0..3000 {
        let mut p: Vec<DVec3> = (0..5)
            .map(|_| DVec3::new(rng.next(), rng.next(), rng.next()))
            .collect();
        if round % 3 == 0 {
            // On the unit sphere up to rounding: the filter must defer.
            p.iter_mut().for_each(|q| *q = (*q - 0.5).normalize());
        }
        let scale = match round % 5 {
            // Far from 1, both ways, and a point offset by far less than an ulp of the others.
            4 => {
                let s = 2f64.powi(rng.int(150) as i32);
                p.iter_mut().for_each(|q| *q *= s);
                p[4] += DVec3::splat(s * 1e-25);
                s * s
            }
            _ => 1.0,
        };
        let w: Vec<f64> = (0..5)
            .map(|k| match round % 4 {
                0 => 0.0,
                1 => rng.range(-0.1, 0.1),
                2 => rng.range(-1.0, 1.0) * 1e-12 * (k as f64),
                _ => rng.range(0.0, 2.0),
            } * scale)
            .collect();
        let t = [
            wp(p[0], w[0]),
            wp(p[1], w[1]),
            wp(p[2], w[2]),
            wp(p[3], w[3]),
        ];
        let s = check(t, wp(p[4], w[4]));
        signs[match s {
            Sign::Negative => 0,
            Sign::Zero => 1,
            Sign::Positive => 2,
        }] += 1;
    }
    // Both signs occur often; the test is not one-sided.
    assert!(signs[0] > 500 && signs[2] > 500, "{signs:?}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn exactly_degenerate_inputs_agree_with_the_brute_force() {
    let mut rng = Rng(42);
    let mut zeros = 0;
    for round in 0..1500 {
        // Integer positions; weights that put all five lifted points on the hyperplane
        // `L = αx + βy + γz + δ` (orthogonal weighted spheres: an exact zero), then nudged.
        let p: Vec<DVec3> = (0..5)
            .map(|_| DVec3::new(rng.int(6), rng.int(6), rng.int(6)))
            .collect();
        let (al, be, ga, de) = (rng.int(5), rng.int(5), rng.int(5), rng.int(20));
        let mut w: Vec<f64> = p
            .iter()
            .map(|q| q.length_squared() - (al * q.x + be * q.y + ga * q.z + de))
            .collect();
        match round % 5 {
            0 => {}
            1 => w[4] += 2f64.powi(-60), // a tiny nudge decides
            2 => w[rng.int(1) as usize + 1] -= 2f64.powi(-60),
            3 => w.iter_mut().for_each(|x| *x += 1e12), // equal shift: same sign
            _ => w.iter_mut().for_each(|x| *x = x.round() * 0.5),
        }
        let t = [
            wp(p[0], w[0]),
            wp(p[1], w[1]),
            wp(p[2], w[2]),
            wp(p[3], w[3]),
        ];
        let s = check(t, wp(p[4], w[4]));
        if round % 5 == 0 || round % 5 == 3 {
            assert_eq!(s, Sign::Zero, "orthogonal by construction");
        }
        zeros += usize::from(s == Sign::Zero);
    }
    assert!(zeros >= 600, "{zeros}");
    // Cospherical unweighted points (integer points on the sphere of radius 5) with a tiny
    // weight on e: the weight alone decides, as the lift says.
    let sphere = [
        DVec3::new(3.0, 4.0, 0.0),
        DVec3::new(0.0, 3.0, 4.0),
        DVec3::new(-5.0, 0.0, 0.0),
        DVec3::new(0.0, 0.0, -5.0),
        DVec3::new(4.0, -3.0, 0.0),
    ];
    let mut t = sphere[..4].iter().map(|&q| wp(q, 0.0)).collect::<Vec<_>>();
    if orient3d(t[0].position, t[1].position, t[2].position, t[3].position) != Sign::Positive {
        t.swap(0, 1);
    }
    let t = [t[0], t[1], t[2], t[3]];
    assert_eq!(check(t, wp(sphere[4], 0.0)), Sign::Zero);
    assert_eq!(check(t, wp(sphere[4], 1e-300)), Sign::Positive);
    assert_eq!(check(t, wp(sphere[4], -1e-300)), Sign::Negative);
    assert_eq!(check(t, wp(sphere[4], 1e100)), Sign::Positive);
    assert_eq!(check(t, wp(sphere[4], -1e100)), Sign::Negative);
    // A huge weight on a vertex pushes the orthosphere out: e conflicts.
    let mut heavy = t;
    heavy[2].weight = 1e120;
    assert_eq!(check(heavy, wp(sphere[4], 0.0)), Sign::Positive);
    heavy[2].weight = -1e120;
    assert_eq!(check(heavy, wp(sphere[4], 0.0)), Sign::Negative);
    // Coplanar a, b, c, d (a flat tetrahedron): the test is still exact.
    let flat = [0.0, 1.0, 2.0, 3.0].map(|k| wp(DVec3::new(k, k * k, 0.0), k));
    for z in [-1.0, 0.0, 1e-200, 1.0] {
        check(flat, wp(DVec3::new(0.5, 0.25, z), 0.125));
    }
}

/// The double-word stage decides the nearly degenerate cases the `f64` filter cannot (five
/// points on one sphere up to their rounding, weights zero or equal, or weighted spheres
/// orthogonal up to a rounding of the weights), always as the brute force does (`check`), and
/// leaves exact ties to the exact path.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_double_word_stage_decides_near_ties_and_leaves_exact_ones() {
    let mut rng = Rng(0x5eed);
    let mut decided = 0;
    let rounds = 600;
    for round in 0..rounds {
        let centre = DVec3::new(rng.next(), rng.next(), rng.next());
        let radius = rng.range(0.01, 1.0);
        let p: Vec<DVec3> = (0..5)
            .map(|_| {
                let v = DVec3::new(rng.next(), rng.next(), rng.next()) - 0.5;
                centre + v.normalize() * radius
            })
            .collect();
        // Weights: none, one equal weight, or `|p − c|² − r²` (each sphere orthogonal to the
        // sphere of centre c and radius r, up to rounding: the lifted points are coplanar).
        let w: Vec<f64> = p
            .iter()
            .map(|&q| match round % 3 {
                0 => 0.0,
                1 => 0.25,
                _ => (q - centre).length_squared() - 0.5 * radius * radius,
            })
            .collect();
        let t = [0, 1, 2, 3].map(|k| wp(p[k], w[k]));
        let e = wp(p[4], w[4]);
        check(t, e);
        decided += power_test_double_word(t[0], t[1], t[2], t[3], e).is_some() as usize;
    }
    assert!(decided > rounds * 95 / 100, "{decided} of {rounds}");
    // Exact ties: the corners of a cube are cospherical, and so are integer points with
    // weights on one hyperplane of the lift.
    let cube = [DVec3::ZERO, DVec3::Y, DVec3::X, DVec3::Z].map(|p| wp(p, 0.0));
    let corner = wp(DVec3::ONE, 0.0);
    assert_eq!(check(cube, corner), Sign::Zero);
    assert_eq!(
        power_test_double_word(cube[0], cube[1], cube[2], cube[3], corner),
        None
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_sign_means_negative_power_to_the_orthosphere() {
    // Solve for the orthosphere (centre z, squared radius R²) of well-shaped tetrahedra in
    // f64; e conflicts iff |z − e|² − w_e < R², which the exact test must say when the
    // margin is large.
    let mut rng = Rng(7);
    let mut tested = 0;
    for _ in 0..500 {
        let p: Vec<DVec3> = (0..5)
            .map(|_| DVec3::new(rng.next(), rng.next(), rng.next()))
            .collect();
        let w: Vec<f64> = (0..5).map(|_| rng.range(-0.05, 0.05)).collect();
        if orient3d(p[0], p[1], p[2], p[3]) != Sign::Positive {
            continue;
        }
        // 2 (p_i − p_0)·z = |p_i|² − w_i − |p_0|² + w_0, i = 1..3.
        let row = |i: usize| 2.0 * (p[i] - p[0]);
        let rhs = |i: usize| p[i].length_squared() - w[i] - p[0].length_squared() + w[0];
        let m = glam::DMat3::from_cols(row(1), row(2), row(3)).transpose();
        if m.determinant().abs() < 1e-3 {
            continue;
        }
        let z = m.inverse() * DVec3::new(rhs(1), rhs(2), rhs(3));
        let r2 = (z - p[0]).length_squared() - w[0];
        let power = (z - p[4]).length_squared() - w[4] - r2;
        if power.abs() < 1e-6 {
            continue;
        }
        let t = [
            wp(p[0], w[0]),
            wp(p[1], w[1]),
            wp(p[2], w[2]),
            wp(p[3], w[3]),
        ];
        let expected = if power < 0.0 {
            Sign::Positive
        } else {
            Sign::Negative
        };
        assert_eq!(power_test(t[0], t[1], t[2], t[3], wp(p[4], w[4])), expected);
        tested += 1;
    }
    assert!(tested > 100, "{tested}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn power_compare_agrees_with_the_brute_force() {
    let mut rng = Rng(3);
    let mut zeros = 0;
    for round in 0..3000 {
        let (p, q) = match round % 3 {
            0 => (
                DVec3::new(rng.next(), rng.next(), rng.next()),
                DVec3::new(rng.next(), rng.next(), rng.next()),
            ),
            _ => (
                DVec3::new(rng.int(4), rng.int(4), rng.int(4)),
                DVec3::new(rng.int(4), rng.int(4), rng.int(4)),
            ),
        };
        let x = match round % 3 {
            // On the (unweighted) bisector of lattice points, exactly: their midpoint.
            1 => (p + q) * 0.5,
            // Near the bisector of random points, up to rounding: the filter must defer.
            0 => {
                let side = (q - p).normalize().any_orthonormal_vector() * rng.range(-3.0, 3.0);
                (p + q) * 0.5 + side
            }
            _ => DVec3::new(rng.int(4), rng.next(), rng.int(4) * 0.25),
        };
        let (wp_, wq) = match round % 4 {
            _ if round % 3 == 0 && round % 2 == 0 => (0.0, 0.0),
            0 => (0.0, 0.0),
            1 => (1.0, 1.0),
            2 => (rng.int(8), rng.int(8)),
            _ => (rng.range(-1e-20, 1e-20), 1e30 * rng.int(1)),
        };
        let (a, b) = (wp(p, wp_), wp(q, wq));
        let expected = brute_compare(a, b, x);
        assert_eq!(power_compare(a, b, x), expected, "{a:?} {b:?} {x:?}");
        assert_eq!(power_compare(b, a, x), expected.flip());
        zeros += usize::from(expected == Sign::Zero);
    }
    assert!(zeros > 200, "{zeros}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn with_zero_weights_the_perturbed_test_is_the_delaunay_cores() {
    // A 4×4×4 lattice: cospherical everywhere, every tie broken by the perturbation. The
    // Delaunay core's tetrahedra are exactly those that the perturbed power test (weights 0)
    // finds empty of every other vertex.
    let mut points = Vec::new();
    for x in 0..4 {
        for y in 0..4 {
            for z in 0..4 {
                points.push(DVec3::new(x as f64, y as f64, z as f64));
            }
        }
    }
    let (dt, _) = Delaunay::from_points(&points);
    dt.check().unwrap();
    let mut finite = 0;
    for t in dt.tets() {
        let v = dt.tet_vertices(t);
        if v.contains(&INFINITE) {
            continue;
        }
        finite += 1;
        let tet = v.map(|u| WeightedPoint::unweighted(dt.position(u)));
        for u in 1..=dt.num_vertices() as u32 {
            if v.contains(&u) {
                continue;
            }
            let e = WeightedPoint::unweighted(dt.position(u));
            assert_eq!(
                power_test_perturbed(tet, e),
                Sign::Negative,
                "tet {v:?} vertex {u}"
            );
            // The same with every weight shifted by one constant: only differences count.
            let shifted = tet.map(|p| wp(p.position, 3.5));
            assert_eq!(
                power_test_perturbed(shifted, wp(e.position, 3.5)),
                Sign::Negative
            );
        }
    }
    // 27 unit cubes, each cut into at least 5 tetrahedra.
    assert!(finite >= 27 * 5, "{finite}");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_perturbed_test_is_never_zero_and_alternates() {
    let mut rng = Rng(11);
    for round in 0..2000 {
        // Lattice points with orthogonal-by-construction weights: exact ties everywhere.
        let p: Vec<DVec3> = (0..5)
            .map(|_| DVec3::new(rng.int(2), rng.int(2), rng.int(2)))
            .collect();
        if (1..5).any(|i| p[..i].contains(&p[i])) || orient3d(p[0], p[1], p[2], p[3]) == Sign::Zero
        {
            continue;
        }
        let w: Vec<f64> = match round % 2 {
            0 => vec![0.0; 5],
            _ => p
                .iter()
                .map(|q| q.length_squared() - q.x - 2.0 * q.z)
                .collect(),
        };
        let t = [
            wp(p[0], w[0]),
            wp(p[1], w[1]),
            wp(p[2], w[2]),
            wp(p[3], w[3]),
        ];
        let e = wp(p[4], w[4]);
        let s = power_test_perturbed(t, e);
        assert_ne!(s, Sign::Zero, "{p:?}");
        // An odd permutation of the tetrahedron flips the sign (the perturbed determinant is
        // alternating), so its meaning does not depend on the vertex order.
        assert_eq!(power_test_perturbed([t[1], t[0], t[2], t[3]], e), s.flip());
        assert_eq!(power_test_perturbed([t[0], t[2], t[3], t[1]], e), s);
    }
    // A repeated position with the same weight is the only zero; with another weight the
    // heavier one wins, exactly.
    let a = [DVec3::ZERO, DVec3::Y, DVec3::X, DVec3::Z].map(WeightedPoint::unweighted);
    assert_eq!(
        orient3d(a[0].position, a[1].position, a[2].position, a[3].position),
        Sign::Positive
    );
    assert_eq!(power_test_perturbed(a, wp(DVec3::X, 0.0)), Sign::Zero);
    assert_eq!(power_test_perturbed(a, wp(DVec3::X, 0.5)), Sign::Positive);
    assert_eq!(power_test_perturbed(a, wp(DVec3::X, -0.5)), Sign::Negative);
}

/// The edges of the documented range (`geom::power`): coordinates down to 2^-162 with all 53
/// bits, weights down to 2^-376; coordinates up to 1e60, weights up to 1e120. Random values
/// there, nearly and exactly degenerate, agree with the brute force.
#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_range_edges_agree_with_the_brute_force() {
    let mut rng = Rng(0x5eed_0f7a_9e00);
    // Cube corners (cospherical) scaled into the range, with full-precision offsets.
    let corners = [DVec3::ZERO, DVec3::Y, DVec3::X, DVec3::Z, DVec3::ONE];
    for (unit, weight_unit) in [(2f64.powi(-162), 2f64.powi(-376)), (1e59, 1e119)] {
        for round in 0..200 {
            let full = |rng: &mut Rng| 1.0 + rng.next();
            let p: Vec<DVec3> = corners
                .iter()
                .map(|&c| match round % 2 {
                    // Exactly cospherical: the lattice scaled by `unit` (the weights decide).
                    0 => c * unit,
                    _ => (c + DVec3::new(full(&mut rng), full(&mut rng), full(&mut rng))) * unit,
                })
                .collect();
            let w: Vec<f64> = (0..5)
                .map(|_| match rng.int(2) {
                    0.0 => 0.0,
                    s => s * full(&mut rng) * weight_unit,
                })
                .collect();
            let t = [0, 1, 2, 3].map(|i| wp(p[i], w[i]));
            check(t, wp(p[4], w[4]));
        }
    }
}
