//! Random and randomly damaged inputs: validation never panics, `validate` and `inspect`
//! agree (same verdict, same first problem), and whatever `validate` accepts is a sound
//! `Surface` (closed, consistently oriented, positive volume per component).

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::{inspect, validate, PolygonMesh, ValidateOptions};

fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

fn below(state: &mut u64, n: u64) -> u64 {
    splitmix(state) % n
}

/// Checks the agreement of `validate` and `inspect` on `mesh`, both welding and not.
fn assert_consistent(mesh: &PolygonMesh) -> bool {
    let mut accepted = false;
    for weld in [true, false] {
        let opts = ValidateOptions { weld };
        let info = inspect(mesh, None, &opts);
        match validate(mesh, None, &opts) {
            Ok(v) => {
                assert!(
                    info.remeshable && info.problems.is_empty(),
                    "{:?}",
                    info.problems
                );
                v.surface.check().expect("accepted surfaces are sound");
                let s = &v.surface;
                assert_eq!(s.triangles.len(), info.triangles);
                assert_eq!(s.component_count, info.components);
                assert_eq!(s.euler_characteristic(), info.euler_characteristic);
                // Volumes about one point per component (a pillow of two triangles has 0).
                let mut volume = vec![0.0; s.component_count];
                let mut origin = vec![None; s.component_count];
                for t in 0..s.triangles.len() {
                    let [a, b, c] = s.corners(t);
                    let comp = s.triangle_component[t] as usize;
                    let o = *origin[comp].get_or_insert(a);
                    volume[comp] += (a - o).dot((b - o).cross(c - o));
                }
                assert!(volume.iter().all(|&v| v >= 0.0), "{volume:?}");
                accepted = true;
            }
            Err(e) => {
                assert!(!info.remeshable);
                assert_eq!(info.problems[0].code, e.code());
                // `inspect` knows whether hole filling would close an open surface and says so;
                // the validation error gives the neutral ending. The rest is the same text.
                let head = |m: &str| m.split(" (hole filling").next().unwrap_or("").to_string();
                assert_eq!(head(&info.problems[0].message), head(&e.to_string()));
            }
        }
    }
    accepted
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn random_soups_never_panic_seed_5() {
    let mut s = 5u64;
    for _ in 0..400 {
        let vertex_count = below(&mut s, 8) as usize;
        let positions = (0..vertex_count)
            .map(|_| {
                let mut c = || match below(&mut s, 20) {
                    0 => f64::NAN,
                    1 => f64::INFINITY,
                    k => (k % 3) as f64,
                };
                DVec3::new(c(), c(), c())
            })
            .collect();
        let face_count = below(&mut s, 8) as usize;
        let mut mesh = PolygonMesh {
            positions,
            ..Default::default()
        };
        for _ in 0..face_count {
            let size = below(&mut s, 6) as u32;
            mesh.face_sizes.push(size);
            for _ in 0..size {
                mesh.face_indices
                    .push(below(&mut s, vertex_count as u64 + 2) as u32);
            }
        }
        if below(&mut s, 10) == 0 {
            mesh.face_indices.pop();
        }
        assert_consistent(&mesh);
    }
}

/// Damages a closed mesh in one random way.
fn damage(mesh: &mut PolygonMesh, s: &mut u64) {
    let faces = mesh.face_count();
    let starts: Vec<usize> = mesh
        .face_sizes
        .iter()
        .scan(0usize, |at, &n| {
            let start = *at;
            *at += n as usize;
            Some(start)
        })
        .collect();
    let f = below(s, faces as u64) as usize;
    let (start, size) = (starts[f], mesh.face_sizes[f] as usize);
    match below(s, 6) {
        0 => mesh.face_indices[start..start + size].reverse(),
        1 => {
            mesh.face_indices.drain(start..start + size);
            mesh.face_sizes.remove(f);
        }
        2 => {
            let copy: Vec<u32> = mesh.face_indices[start..start + size].to_vec();
            mesh.face_indices.extend(copy);
            mesh.face_sizes.push(size as u32);
        }
        3 => {
            let v = below(s, mesh.positions.len() as u64) as usize;
            mesh.positions[v] = mesh.positions[(v + 1) % mesh.positions.len()];
        }
        4 => mesh.face_indices[start] = mesh.face_indices[start + 1],
        _ => {
            let v = mesh.face_indices[start] as usize;
            mesh.positions.push(mesh.positions[v]);
            mesh.face_indices[start] = mesh.positions.len() as u32 - 1;
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn damaged_closed_meshes_are_refused_or_repaired_consistently_seed_9() {
    let base = parse_obj(include_str!("data/spot_quadrangulated.obj"))
        .unwrap()
        .mesh;
    let mut s = 9u64;
    let mut accepted = 0;
    for round in 0..60 {
        let mut mesh = base.clone();
        for _ in 0..=round % 3 {
            damage(&mut mesh, &mut s);
        }
        accepted += usize::from(assert_consistent(&mesh));
    }
    // Flips and split vertices are repaired (reoriented, welded); the rest is refused.
    assert!(accepted > 5 && accepted < 60, "{accepted}");
}
