//! The duals of nearly flat tetrahedra against brute force.
//!
//! Once the sample is finer than G's facets, many samples lie in one plane of G (up to the
//! rounding of their coordinates), and the Delaunay tetrahedra between them are nearly flat
//! with huge, ill-conditioned circumcenters. A facet in that plane is restricted exactly when it
//! is a Delaunay triangle of the plane: when the ball around its circumcircle is empty. Here a
//! rotated cube is sampled densely on its faces (the rotation rounds the samples off the faces'
//! planes) and every facet of the tetrahedralization whose three corners lie on one face is
//! checked against that brute-force answer: restricted with exactly one transversal crossing,
//! or not restricted at all.

use delaunay_remesh::delaunay::Delaunay;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::{validate, PolygonMesh, ValidateOptions};
use delaunay_remesh::restricted::DualTable;
use delaunay_remesh::surface::SurfaceOracle;

struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A cube of side 2 centred at `offset`, rotated about an irrational axis.
fn rotated_cube(offset: DVec3) -> (Vec<DVec3>, [[usize; 4]; 6]) {
    let axis = DVec3::new(1.0, 2.0_f64.sqrt(), 3.0_f64.sqrt()).normalize();
    let rot = glam::DQuat::from_axis_angle(axis, 0.7);
    let corners: Vec<DVec3> = (0..8)
        .map(|i| {
            let p = DVec3::new(
                if i & 1 == 0 { -1.0 } else { 1.0 },
                if i & 2 == 0 { -1.0 } else { 1.0 },
                if i & 4 == 0 { -1.0 } else { 1.0 },
            );
            rot * p + offset
        })
        .collect();
    // Outward quads.
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    (corners, faces)
}

fn check_face_duals(offset: DVec3, per_face: usize, seed: u64) {
    let (corners, faces) = rotated_cube(offset);
    let mesh = PolygonMesh {
        positions: corners.clone(),
        face_indices: faces.iter().flatten().map(|&v| v as u32).collect(),
        face_sizes: vec![4; 6],
    };
    let surface = validate(&mesh, None, &ValidateOptions { weld: true })
        .expect("the cube is valid")
        .surface;
    let oracle = SurfaceOracle::new(surface);
    // Samples: the corners, then points of each face (off its plane by the rounding only).
    let mut points = corners.clone();
    let mut face_of = vec![usize::MAX; 8];
    let mut rng = Lcg(seed);
    for (f, q) in faces.iter().enumerate() {
        let (p0, e1, e2) = (
            corners[q[0]],
            corners[q[1]] - corners[q[0]],
            corners[q[3]] - corners[q[0]],
        );
        for _ in 0..per_face {
            let (u, v) = (0.01 + 0.98 * rng.next(), 0.01 + 0.98 * rng.next());
            points.push(p0 + u * e1 + v * e2);
            face_of.push(f);
        }
    }
    let (dt, ids) = Delaunay::from_points(&points);
    let mut index = vec![usize::MAX; dt.num_vertices() + 1];
    for (i, id) in ids.iter().enumerate() {
        index[*id.as_ref().expect("distinct points") as usize] = i;
    }
    let tets: Vec<_> = dt.tets().collect();
    let mut table = DualTable::new();
    table.add_created(&dt, &oracle, &tets);

    let (mut checked, mut restricted, mut flat_apexes) = (0, 0, 0);
    for &t in &tets {
        let nbrs = dt.tet_neighbors(t);
        for (i, &n) in nbrs.iter().enumerate() {
            if n < t {
                continue;
            }
            let f = dt.facet_vertices(t, i);
            if f.contains(&0) {
                continue;
            }
            let p = f.map(|v| index[v as usize]);
            let face = face_of[p[0]];
            if face == usize::MAX || p.iter().any(|&k| face_of[k] != face) {
                continue;
            }
            let [a, b, c] = p.map(|k| points[k]);
            let center = delaunay_remesh::geom::construct::tri_circumcenter(a, b, c);
            let r2 = (a - center).length_squared();
            // Only triangles well inside the face and small: their true dual crosses this face
            // once or misses G.
            let q = faces[face];
            let (p0, e1, e2) = (
                corners[q[0]],
                corners[q[1]] - corners[q[0]],
                corners[q[3]] - corners[q[0]],
            );
            let (u, v) = (
                (center - p0).dot(e1) / e1.length_squared(),
                (center - p0).dot(e2) / e2.length_squared(),
            );
            if !(0.1..=0.9).contains(&u) || !(0.1..=0.9).contains(&v) || r2 > 0.04 {
                continue;
            }
            // Brute force: is the ball around the circumcircle empty? Skip near ties.
            let nearest = points
                .iter()
                .enumerate()
                .filter(|(k, _)| !p.contains(k))
                .map(|(_, x)| (*x - center).length_squared())
                .fold(f64::INFINITY, f64::min);
            if (nearest - r2).abs() <= 1e-6 * r2 {
                continue;
            }
            let expected = nearest > r2;
            let got = table.get(t, i);
            assert_eq!(
                got.is_some(),
                expected,
                "facet {p:?} on face {face}: restricted {:?}, brute force says {expected} \
                 (nearest other sample at {}, r² {r2})",
                got,
                nearest
            );
            if let Some(h) = got {
                assert!(
                    h.is_simple(),
                    "facet {p:?}: its dual meets G {} times (touch {})",
                    h.crossings,
                    h.touch
                );
                restricted += 1;
            }
            // Count the facets with a nearly flat tetrahedron on a side.
            let apex = dt.tet_vertices(t)[i];
            if apex != 0 {
                let d = points[index[apex as usize]];
                let n = (b - a).cross(c - a).normalize();
                if (d - a).dot(n).abs() < 1e-9 {
                    flat_apexes += 1;
                }
            }
            checked += 1;
        }
    }
    assert!(
        checked > 4 * per_face && restricted > per_face && flat_apexes > per_face,
        "checked {checked}, restricted {restricted}, with a flat apex {flat_apexes}"
    );
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn flat_tetrahedra_on_a_face_have_the_planar_delaunay_duals() {
    check_face_duals(DVec3::ZERO, 400, 1);
    check_face_duals(DVec3::new(0.3, -0.2, 0.1), 400, 2);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn flat_tetrahedra_far_from_the_origin() {
    check_face_duals(DVec3::new(1000.0, 0.0, -250.0), 300, 3);
}
