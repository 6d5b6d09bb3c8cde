//! Protecting balls on the feature graph (`features::protect`): every output of CSG-like
//! parts, fandisk, open and non-manifold surfaces, with a sizing function, passes the
//! brute-force checker; the checker catches deliberately broken protections; bad parameters
//! and degenerate features get their error codes. Runs natively and in Chromium.

use delaunay_remesh::features::{
    self, check_protection, protect, FeatureErrorKind, FeatureOptions, Features, Home, Place,
    ProtectParams, Protection, UserEdge, ViolationKind,
};
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::weld::weld_exact;
use delaunay_remesh::input::ValidateOptions;
use delaunay_remesh::refine::sizing::SizingField;
use delaunay_remesh::surface::Surface;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

/// A triangle mesh.
struct Mesh {
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Adds a quad `a b c d` (counter-clockwise seen from outside) as two triangles.
    fn quad(&mut self, [a, b, c, d]: [u32; 4]) {
        self.triangles.push([a, b, c]);
        self.triangles.push([a, c, d]);
    }

    fn features(&self) -> Features {
        features::detect(
            &self.positions,
            &self.triangles,
            &[],
            &FeatureOptions::default(),
        )
        .expect("detects")
    }
}

/// OBJ text fan-triangulated, coincident vertices welded when `weld`.
fn obj(text: &str, weld: bool) -> Mesh {
    let obj = parse_obj(text).expect("parses");
    let m = &obj.mesh;
    let ids: Vec<u32> = match weld {
        true => weld_exact(&m.positions).0,
        false => (0..m.positions.len() as u32).collect(),
    };
    let mut triangles = Vec::new();
    let mut at = 0usize;
    for &size in &m.face_sizes {
        let f: Vec<u32> = m.face_indices[at..at + size as usize]
            .iter()
            .map(|&v| ids[v as usize])
            .collect();
        for k in 1..f.len() - 1 {
            triangles.push([f[0], f[k], f[k + 1]]);
        }
        at += size as usize;
    }
    Mesh {
        positions: m.positions.clone(),
        triangles,
    }
}

/// A grid of `n × n` quads on the unit square in the plane `z = 0` (vertices row by row),
/// leaving out the quads for which `hole(i, j)` holds.
fn sheet(n: u32, hole: impl Fn(u32, u32) -> bool) -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    for j in 0..=n {
        for i in 0..=n {
            m.positions
                .push(DVec3::new(i as f64 / n as f64, j as f64 / n as f64, 0.0));
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            if !hole(i, j) {
                m.quad([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    m
}

/// A box `[0,a]×[0,b]×[0,c]` with `n` quads along each edge of each face, without its top
/// face when `open`. Vertices are shared through a map.
fn boxed(size: DVec3, n: u32, open: bool) -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    let mut ids = std::collections::BTreeMap::new();
    let mut vertex = |m: &mut Mesh, g: [u32; 3]| {
        *ids.entry(g).or_insert_with(|| {
            m.positions.push(DVec3::new(
                size.x * g[0] as f64 / n as f64,
                size.y * g[1] as f64 / n as f64,
                size.z * g[2] as f64 / n as f64,
            ));
            m.positions.len() as u32 - 1
        })
    };
    // Each face: fixed axis, its value (0 or n), and the two other axes in an order that
    // makes the quads face outwards.
    let faces: [(usize, u32, usize, usize); 6] = [
        (2, 0, 1, 0),
        (2, n, 0, 1),
        (1, 0, 0, 2),
        (1, n, 2, 0),
        (0, 0, 2, 1),
        (0, n, 1, 2),
    ];
    for (axis, value, u, v) in faces {
        if open && axis == 2 && value == n {
            continue;
        }
        for j in 0..n {
            for i in 0..n {
                let mut corner = |di: u32, dj: u32| {
                    let mut g = [0u32; 3];
                    g[axis] = value;
                    g[u] = i + di;
                    g[v] = j + dj;
                    vertex(&mut m, g)
                };
                let q = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
                m.quad(q);
            }
        }
    }
    m
}

/// A prism over the triangle `base` (in the plane z = 0) of height `h`, each side edge cut
/// into `n` pieces.
fn prism(base: [DVec3; 3], h: f64, n: u32) -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    // Vertices: around the base, each side cut into n, at z = 0 and z = h.
    let ring: Vec<DVec3> = (0..3)
        .flat_map(|k| {
            let (a, b) = (base[k], base[(k + 1) % 3]);
            (0..n).map(move |i| a + (b - a) * (i as f64 / n as f64))
        })
        .collect();
    let r = ring.len() as u32;
    for z in [0.0, h] {
        for p in &ring {
            m.positions.push(DVec3::new(p.x, p.y, z));
        }
    }
    let centroid = (base[0] + base[1] + base[2]) / 3.0;
    m.positions.push(centroid);
    m.positions.push(centroid + DVec3::new(0.0, 0.0, h));
    let (bottom, top) = (2 * r, 2 * r + 1);
    for i in 0..r {
        let j = (i + 1) % r;
        m.quad([i, j, r + j, r + i]);
        m.triangles.push([bottom, j, i]);
        m.triangles.push([top, r + i, r + j]);
    }
    m
}

/// A closed cylinder of radius 1 and height `h`, `k` sides, `rows` rows.
fn cylinder(k: u32, rows: u32, h: f64) -> Mesh {
    let mut m = Mesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    for row in 0..=rows {
        for i in 0..k {
            let a = std::f64::consts::TAU * i as f64 / k as f64;
            m.positions
                .push(DVec3::new(a.cos(), a.sin(), h * row as f64 / rows as f64));
        }
    }
    m.positions.push(DVec3::ZERO);
    m.positions.push(DVec3::new(0.0, 0.0, h));
    let (bottom, top) = (k * (rows + 1), k * (rows + 1) + 1);
    for row in 0..rows {
        for i in 0..k {
            let j = (i + 1) % k;
            m.quad([
                row * k + i,
                row * k + j,
                (row + 1) * k + j,
                (row + 1) * k + i,
            ]);
        }
    }
    for i in 0..k {
        let j = (i + 1) % k;
        m.triangles.push([bottom, j, i]);
        m.triangles.push([top, rows * k + i, rows * k + j]);
    }
    m
}

/// Protects `m` and checks the result; returns it with the features.
fn protected(
    m: &Mesh,
    params: &ProtectParams,
    sizing: Option<&dyn Fn(Place) -> f64>,
) -> (Protection, Features) {
    let f = m.features();
    let p = protect(&m.positions, &m.triangles, &f, params, sizing).expect("protects");
    if let Err(v) = check_protection(&p, &m.positions, &m.triangles, &f, sizing) {
        panic!("{v}");
    }
    (p, f)
}

fn corner_balls(p: &Protection) -> usize {
    p.balls
        .iter()
        .filter(|b| matches!(b.home, Home::Corner { .. }))
        .count()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_box_gets_a_ball_at_each_corner_and_chains_along_its_twelve_edges() {
    let m = boxed(DVec3::new(1.0, 2.0, 0.5), 4, false);
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!((f.corners.len(), f.polylines.len()), (8, 12));
    assert_eq!(corner_balls(&p), 8);
    // Every chain has a ball between its corners (corner balls are at most 0.45 × the edge).
    assert!(p.chains.iter().all(|c| c.len() >= 3), "{:?}", p.chains);
    // Radii are bounded by the shortest edge (0.5) times φ.
    assert!(p.balls.iter().all(|b| b.radius <= 0.45 * 0.5));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_balls_do_not_depend_on_the_order_of_the_triangles() {
    let m = cylinder(24, 3, 1.0);
    let (p, _) = protected(&m, &ProtectParams::default(), None);
    let mut shuffled = Mesh {
        positions: m.positions.clone(),
        triangles: m.triangles.clone(),
    };
    shuffled.triangles.reverse();
    for t in shuffled.triangles.iter_mut().step_by(3) {
        t.rotate_left(1);
    }
    let (q, _) = protected(&shuffled, &ProtectParams::default(), None);
    assert_eq!(p, q);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_max_radius_gives_more_smaller_balls() {
    let m = boxed(DVec3::ONE, 2, false);
    let (coarse, _) = protected(&m, &ProtectParams::default(), None);
    let fine_params = ProtectParams {
        max_radius: 0.02,
        ..ProtectParams::default()
    };
    let (fine, _) = protected(&m, &fine_params, None);
    assert!(fine.balls.iter().all(|b| b.radius <= 0.02));
    // 12 unit edges covered by balls of radius ≤ 0.02 overlapping by half the smaller: at
    // least 1 / (1.5 · 0.02) ≈ 33 balls an edge.
    assert!(fine.balls.len() >= 12 * 33, "{}", fine.balls.len());
    assert!(fine.balls.len() > 10 * coarse.balls.len());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_prism_with_a_20_degree_corner_grades_its_balls_into_the_corner() {
    let deg = 20f64.to_radians();
    let base = [
        DVec3::ZERO,
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(2.0 * deg.cos(), 2.0 * deg.sin(), 0.0) * 0.9,
    ];
    let m = prism(base, 1.0, 6);
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!((f.corners.len(), f.polylines.len()), (6, 9));
    // The balls next to the sharp corner are small against their distance to it.
    let apex = DVec3::ZERO;
    let near: Vec<_> = p
        .balls
        .iter()
        .filter(|b| !b.anchor && b.centre.z == 0.0 && (b.centre - apex).length() < 0.5)
        .collect();
    assert!(!near.is_empty());
    for b in near {
        let d = (b.centre - apex).length();
        assert!(b.radius < 0.45 * d * deg.sin() * 1.01, "{b:?}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_cylinder_protects_its_two_rims_as_loops() {
    let m = cylinder(48, 4, 1.5);
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!((f.corners.len(), f.polylines.len()), (0, 2));
    assert!(f.polylines.iter().all(|l| l.closed));
    // Two anchors per loop (its first vertex and the one half way round), and a cyclic chain.
    assert_eq!(p.balls.iter().filter(|b| b.anchor).count(), 4);
    for chain in &p.chains {
        assert!(chain.len() >= 6, "{chain:?}");
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_seam_given_by_the_user_turns_each_rim_into_a_polyline_from_a_corner_to_itself() {
    let (k, rows) = (32u32, 4u32);
    let m = cylinder(k, rows, 1.5);
    let seam: Vec<UserEdge> = (0..rows)
        .map(|row| UserEdge {
            ends: [row * k, (row + 1) * k],
            line: None,
        })
        .collect();
    let f = features::detect(
        &m.positions,
        &m.triangles,
        &seam,
        &FeatureOptions::default(),
    )
    .expect("detects");
    assert_eq!(f.corners, vec![0, rows * k]);
    let rims: Vec<_> = f
        .polylines
        .iter()
        .filter(|l| l.vertices[0] == l.vertices[l.vertices.len() - 1])
        .collect();
    assert_eq!(rims.len(), 2);
    let p = protect(
        &m.positions,
        &m.triangles,
        &f,
        &ProtectParams::default(),
        None,
    )
    .expect("protects");
    check_protection(&p, &m.positions, &m.triangles, &f, None).expect("valid");
    // The corner's ball is both ends of its rim's chain; the rim got a second anchor.
    assert_eq!(corner_balls(&p), 2);
    assert_eq!(p.balls.iter().filter(|b| b.anchor).count(), 4);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn an_open_box_protects_its_rim() {
    let m = boxed(DVec3::ONE, 3, true);
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!(f.boundary_loops, 1);
    assert_eq!((f.corners.len(), f.polylines.len()), (8, 12));
    assert_eq!(corner_balls(&p), 8);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_sheet_with_a_hole_protects_two_loops_with_anchors_at_their_turns() {
    let m = sheet(6, |i, j| (2..4).contains(&i) && (2..4).contains(&j));
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!(f.boundary_loops, 2);
    assert_eq!((f.corners.len(), f.polylines.len()), (0, 2));
    // The squares' eight 90° turns are anchors.
    assert_eq!(p.balls.iter().filter(|b| b.anchor).count(), 8);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_zero_length_boundary_edge_is_covered_by_its_neighbours() {
    let mut s = sheet(2, |_, _| false);
    s.positions[1] = s.positions[0];
    let (p, f) = protected(&s, &ProtectParams::default(), None);
    assert_eq!(f.polylines.len(), 1);
    assert!(p.chains[0].len() >= 4);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn fandisk_is_protected() {
    let m = obj(include_str!("data/fandisk.obj"), false);
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!(corner_balls(&p), f.corners.len());
    assert!(p.balls.len() > f.polylines.len() * 2);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_book_of_three_pages_protects_its_non_manifold_spine() {
    // Three 3 × 3 sheets sharing the edge x = z = 0 (the spine), at 0°, 120° and 240°.
    let mut m = Mesh {
        positions: Vec::new(),
        triangles: Vec::new(),
    };
    let n = 3u32;
    for j in 0..=n {
        m.positions.push(DVec3::new(0.0, j as f64 / n as f64, 0.0));
    }
    for page in 0..3 {
        let a = std::f64::consts::TAU * page as f64 / 3.0;
        let dir = DVec3::new(a.cos(), 0.0, a.sin());
        let base = m.positions.len() as u32;
        for j in 0..=n {
            for i in 1..=n {
                m.positions
                    .push(dir * (i as f64 / n as f64) + DVec3::new(0.0, j as f64 / n as f64, 0.0));
            }
        }
        let id = |i: u32, j: u32| match i {
            0 => j,
            _ => base + j * n + (i - 1),
        };
        for j in 0..n {
            for i in 0..n {
                m.quad([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    let (p, f) = protected(&m, &ProtectParams::default(), None);
    assert_eq!(f.count(features::kind::NON_MANIFOLD), n as usize);
    // The spine's two ends are corners where four feature polylines meet.
    assert_eq!(corner_balls(&p), f.corners.len());
    assert!(f.corners.contains(&0) && f.corners.contains(&n));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_sizing_function_bounds_every_radius() {
    let m = boxed(DVec3::ONE, 4, false);
    // Small near the origin, growing 1-Lipschitz away from it.
    let size = |p: Place| 0.01 + 0.2 * p.point.length();
    let (p, _) = protected(&m, &ProtectParams::default(), Some(&size));
    for b in &p.balls {
        assert!(b.radius <= 0.01 + 0.2 * b.centre.length());
    }
    // The place is on the edge of G it names.
    let f = m.features();
    let check = |place: Place| {
        let [a, b] = place.edge.map(|v| m.positions[v as usize]);
        assert!((a + (b - a) * place.t - place.point).length() < 1e-12);
        assert!(
            f.edges.iter().any(|e| e.ends
                == [
                    place.edge[0].min(place.edge[1]),
                    place.edge[0].max(place.edge[1])
                ])
                || place.edge[0] == place.edge[1]
        );
        1.0
    };
    protect(
        &m.positions,
        &m.triangles,
        &f,
        &ProtectParams::default(),
        Some(&check),
    )
    .expect("protects");
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn fandisk_follows_the_refinements_sizing_field() {
    // `H` of `refine::sizing` (a local feature size estimate from G's poles), read along the
    // edge of G a centre lies on; half of it bounds the radii.
    let m = obj(include_str!("data/fandisk.obj"), false);
    let surface = Surface::from_oriented_triangles(
        m.positions.clone(),
        m.triangles.clone(),
        (0..m.triangles.len() as u32).collect(),
        m.triangles.len(),
    );
    let h = SizingField::from_surface(&surface).vertex;
    let size = |p: Place| {
        let [a, b] = p.edge.map(|v| h[v as usize]);
        0.5 * (a + (b - a) * p.t)
    };
    let (sized, f) = protected(&m, &ProtectParams::default(), Some(&size));
    let (free, _) = protected(&m, &ProtectParams::default(), None);
    assert!(sized.balls.len() > free.balls.len());
    assert_eq!(corner_balls(&sized), f.corners.len());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_checker_catches_broken_protections() {
    let m = boxed(DVec3::ONE, 2, false);
    let params = ProtectParams {
        max_radius: 0.1,
        ..ProtectParams::default()
    };
    let (good, f) = protected(&m, &params, None);
    let check = |p: &Protection| {
        check_protection(p, &m.positions, &m.triangles, &f, None).map_err(|v| v.kind)
    };
    // A non-anchor ball in the middle of a chain.
    let chain = &good.chains[0];
    let k = chain.len() / 2;
    let (prev, mid, next) = (chain[k - 1], chain[k], chain[k + 1]);
    assert!(!good.balls[mid].anchor);
    let d = |i: usize, j: usize| (good.balls[i].centre - good.balls[j].centre).length();
    let mutate = |f: &dyn Fn(&mut Protection)| {
        let mut p = good.clone();
        f(&mut p);
        check(&p)
    };
    // Shrinking the overlap: the ball no longer reaches its neighbour.
    let gap = d(mid, next) - good.balls[next].radius;
    assert_eq!(
        mutate(&|p| p.balls[mid].radius = 0.99 * gap),
        Err(ViolationKind::Uncovered)
    );
    // Growing it past the neighbour's centre.
    let past = d(mid, next).max(d(mid, prev));
    assert_eq!(
        mutate(&|p| p.balls[mid].radius = 1.01 * past),
        Err(ViolationKind::ContainsCentre)
    );
    // Growing the neighbours until they meet each other (but contain no centre).
    let reach = 0.5 * d(prev, next) * 1.02;
    let r = mutate(&|p| {
        p.balls[prev].radius = reach;
        p.balls[next].radius = reach;
    });
    assert!(
        matches!(
            r,
            Err(ViolationKind::Overlap | ViolationKind::ContainsCentre)
        ),
        "{r:?}"
    );
    // The chain out of order.
    assert_eq!(
        mutate(&|p| p.chains[0].swap(k, k + 1)),
        Err(ViolationKind::Structure)
    );
    // A ball left out of the chains.
    assert_eq!(
        mutate(&|p| {
            p.chains[0].remove(k);
        }),
        Err(ViolationKind::Structure)
    );
    // A centre moved off its home.
    assert_eq!(
        mutate(&|p| p.balls[mid].centre.x += 1e-3),
        Err(ViolationKind::Structure)
    );
    // Claiming less room than there is: with φ → 1/1 the enlarged balls reach corners or
    // other edges.
    let r = mutate(&|p| p.params.separation = 0.05);
    assert!(
        matches!(
            r,
            Err(ViolationKind::NotOneArc | ViolationKind::ReachesPatch)
        ),
        "{r:?}"
    );
    assert_eq!(
        mutate(&|p| p.params.max_radius = 0.05),
        Err(ViolationKind::TooLarge)
    );
    // A sizing function the balls were not built with.
    let tight = |_: Place| 0.05;
    assert_eq!(
        check_protection(&good, &m.positions, &m.triangles, &f, Some(&tight)).map_err(|v| v.kind),
        Err(ViolationKind::TooLarge)
    );
    assert_eq!(
        mutate(&|p| {
            p.params.lipschitz = 1e-9;
            let r = p.balls[mid].radius;
            p.balls[mid].radius = r * 0.97;
        }),
        Err(ViolationKind::NotLipschitz)
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn the_checker_catches_a_ball_reaching_another_patch() {
    // A thin slab: a ball on a top edge that reached the bottom face breaks condition 5.
    let m = boxed(DVec3::new(1.0, 1.0, 0.05), 2, false);
    let (good, f) = protected(&m, &ProtectParams::default(), None);
    assert!(good.balls.iter().all(|b| b.radius < 0.05 * 0.45));
    let mut bad = good.clone();
    bad.params.separation = 0.45 * 0.02;
    let r = check_protection(&bad, &m.positions, &m.triangles, &f, None).map_err(|v| v.kind);
    assert!(
        matches!(
            r,
            Err(ViolationKind::NotOneArc | ViolationKind::ReachesPatch)
        ),
        "{r:?}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn bad_parameters_and_touching_features_are_errors() {
    let m = boxed(DVec3::ONE, 1, false);
    let f = m.features();
    for params in [
        ProtectParams {
            separation: 0.5,
            ..ProtectParams::default()
        },
        ProtectParams {
            max_radius: 0.0,
            ..ProtectParams::default()
        },
        ProtectParams {
            growth: f64::NAN,
            ..ProtectParams::default()
        },
        ProtectParams {
            kink_angle: 120.0,
            ..ProtectParams::default()
        },
    ] {
        let e = protect(&m.positions, &m.triangles, &f, &params, None).unwrap_err();
        assert_eq!(e.kind, FeatureErrorKind::InvalidProtectParams, "{e}");
        assert_eq!(e.code(), "InvalidProtectParams");
    }
    // Suzanne's feature polylines and sheets (its eyes' rims, its open boundary, the eyes
    // nearly tangent to the head) touch without sharing vertices: no ball fits there. Through
    // the `remesh info` path (welding on), which reports the problem instead of failing.
    let parsed = parse_obj(include_str!("data/suzanne.obj")).expect("parses");
    let (_, _, summary, protection) = features::inspect_protected(
        &parsed.mesh,
        Some(&parsed.face_lines),
        &[],
        &ValidateOptions { weld: true },
        &FeatureOptions::default(),
    )
    .expect("valid angle");
    assert!(protection.is_none() && summary.protecting_balls.is_none());
    let problem = summary.protection_problem.expect("a problem");
    assert_eq!(problem.code, "ProtectionFailed");
    assert!(
        problem.message.contains("feature polyline"),
        "{}",
        problem.message
    );
    // A budget of balls too small for a thin slab.
    let slab = boxed(DVec3::new(1.0, 1.0, 0.01), 1, false);
    let f = slab.features();
    let budget = ProtectParams {
        max_balls: 200,
        ..ProtectParams::default()
    };
    let e = protect(&slab.positions, &slab.triangles, &f, &budget, None).unwrap_err();
    assert_eq!(e.code(), "ProtectionTooDense", "{e}");
    // No features, no balls.
    let flat = sheet(1, |_, _| false);
    let mut none = flat.features();
    none.edges.clear();
    none.polylines.clear();
    none.corners.clear();
    let p = protect(
        &flat.positions,
        &flat.triangles,
        &none,
        &ProtectParams::default(),
        None,
    )
    .expect("protects");
    assert!(p.balls.is_empty() && p.chains.is_empty());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_shrunk_polyline_is_covered_again_by_balls_of_at_most_half_the_bound() {
    // DelPSC's ball shrinking (`protect_shrunk`): polyline 0 of a box at level 1, polyline 1
    // at level 2, the others as they were; every condition still holds (the checker), the
    // shrunk polylines' balls are at most 2^−level of the unshrunk bound and more numerous,
    // a polyline away from them is as it was.
    let m = boxed(DVec3::ONE, 2, false);
    let params = ProtectParams {
        max_radius: 0.2,
        ..ProtectParams::default()
    };
    let (plain, f) = protected(&m, &params, None);
    let shrunk =
        features::protect::protect_shrunk(&m.positions, &m.triangles, &f, &params, None, &[1, 2])
            .expect("protects");
    if let Err(v) = check_protection(&shrunk, &m.positions, &m.triangles, &f, None) {
        panic!("{v}");
    }
    // A polyline sharing no corner with the shrunk ones keeps its balls.
    let ends = |p: usize| {
        let v = &f.polylines[p].vertices;
        [v[0], v[v.len() - 1]]
    };
    let apart = (2..f.polylines.len())
        .find(|&p| {
            ends(p)
                .iter()
                .all(|c| !ends(0).contains(c) && !ends(1).contains(c))
        })
        .expect("a box has an edge opposite");
    for (p, level) in [(0, 1), (1, 2), (apart, 0)] {
        let largest = |q: &Protection| {
            q.chains[p]
                .iter()
                .map(|&b| q.balls[b].radius)
                .fold(0.0, f64::max)
        };
        let bound = 0.2 * features::protect::shrink_factor(level);
        assert!(
            largest(&shrunk) <= bound,
            "polyline {p}: {}",
            largest(&shrunk)
        );
        match level {
            0 => assert_eq!(shrunk.chains[p].len(), plain.chains[p].len()),
            _ => assert!(shrunk.chains[p].len() > plain.chains[p].len()),
        }
    }
    // Level 0 everywhere is `protect` exactly.
    let same =
        features::protect::protect_shrunk(&m.positions, &m.triangles, &f, &params, None, &[0; 12])
            .expect("protects");
    assert_eq!(same, plain);
}
