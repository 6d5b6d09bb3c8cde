//! Feature protection on patches of scans (`refine::protection`), where the features are
//! noise rather than design, two fixtures cut from the scans:
//!
//! * **The floor** ("The floor" of `refine::protection`): a sharp polyline whose balls would
//!   have to be smaller than the size floor is left unprotected, since the refinement inserts
//!   nothing below the floor and would leave every ball on it bad. `bunny_fin.obj` is a patch
//!   of the Stanford bunny scan around one of its two *fins* (a loop of three sharp edges, two
//!   of them about 3·10⁻⁵ of the bunny's diagonal apart over their length: a fold of the scan).
//!   With a size floor of 10⁻³ the protection without a floor puts 388 balls on it, down to
//!   well below the floor, and leaves 314 ball centres bad with the topology broken (one
//!   boundary loop becomes two); with the floor the fin's 3 edges are left out, the run
//!   converges with the topology kept, and `verify` recomputes all of it from G and the report
//!   (the unprotected edges, the shrink levels) and refuses reports that lie about them.
//! * **A patch meeting a corner twice** (`protection::fans_ok`): `bunny_corner.obj`, cut from
//!   the small bunny around a vertex where four sharp edges (at 30°) meet and one patch lies
//!   in two of the four wedges between them. Its restricted facets there form two fans, which
//!   the one-fan-per-patch test refused for ever (2 ball centres left bad); counted per sector
//!   of G the run converges.
//!
//! * **A shrunk run** (`driver::run_round` with shrink levels, what a round of shrinking
//!   makes, on a cube): it converges and `verify` recomputes its balls from the reported
//!   levels and refuses other levels.
//!
//! Runs natively and in Chromium.

use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj;
use delaunay_remesh::input::validate::validate;
use delaunay_remesh::input::{PolygonMesh, ValidateOptions};
use delaunay_remesh::refine::driver::run_round;
use delaunay_remesh::refine::sizing::SizingField;
use delaunay_remesh::refine::verify::verify;
use delaunay_remesh::refine::{finish_run, Params, Remeshed, Report, Unfinished};
use delaunay_remesh::surface::SurfaceOracle;
use delaunay_remesh::{remesh, verify_remeshed};
use std::sync::Arc;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test;

fn fin() -> PolygonMesh {
    parse_obj(include_str!("data/bunny_fin.obj"))
        .expect("parses")
        .mesh
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_patch_in_two_wedges_at_a_corner_has_two_fans_there_and_the_run_converges() {
    let mesh = parse_obj(include_str!("data/bunny_corner.obj"))
        .expect("parses")
        .mesh;
    let params = Params {
        features: true,
        feature_angle: 30.0,
        ..Params::default()
    };
    let out = remesh(&mesh, &params, &mut |_| true).expect("remeshes");
    let r = &out.report;
    assert!(
        r.converged,
        "{} ({:?})",
        r.stop_reason, r.skipped.left_bad_by_test
    );
    assert!(
        r.topology.preserved,
        "{:?}",
        r.topology.output.per_component
    );
    let f = r.features.as_ref().expect("feature report");
    assert_eq!(f.broken_fans, 0);
    assert!(f.figures.corners > 0 && f.figures.sharp_edges > 0, "{f:?}");
    verify_remeshed(&mesh, &params, &out).unwrap_or_else(|e| panic!("verify: {e}"));
}

fn params() -> Params {
    Params {
        features: true,
        size_floor: 1e-3,
        ..Params::default()
    }
}

fn run() -> (PolygonMesh, Remeshed) {
    let mesh = fin();
    let out = remesh(&mesh, &params(), &mut |_| true).expect("remeshes");
    (mesh, out)
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_fin_thinner_than_the_floor_is_left_unprotected_and_the_run_converges() {
    let (mesh, out) = run();
    let r = &out.report;
    assert!(
        r.converged,
        "{} ({:?})",
        r.stop_reason, r.skipped.left_bad_by_test
    );
    assert!(
        r.topology.preserved,
        "{:?}",
        r.topology.output.per_component
    );
    let c = &r.topology.output.per_component;
    assert_eq!((c.len(), c[0].euler, c[0].boundary_loops), (1, 1, 1));
    let f = r.features.as_ref().expect("feature report");
    // The fin's three sharp edges are out; the boundary loop (56 edges) is protected.
    assert_eq!(f.unprotected_edges, 3);
    assert_eq!((f.figures.sharp_edges, f.figures.boundary_edges), (0, 56));
    assert_eq!(f.broken_fans, 0);
    assert_eq!(f.shrink_rounds, 1);
    assert!(f.shrink_levels.is_empty());
    verify_remeshed(&mesh, &params(), &out).unwrap_or_else(|e| panic!("verify: {e}"));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn verify_recomputes_the_unprotected_edges_and_the_shrink_levels() {
    let (mesh, out) = run();
    let lie = |edit: &dyn Fn(&mut Remeshed)| {
        let mut claimed = out.clone();
        edit(&mut claimed);
        verify_remeshed(&mesh, &params(), &claimed).expect_err("a lie is caught")
    };
    let features = |o: &mut Remeshed| o.report.features.as_mut().unwrap().clone();
    let e = lie(&|o| {
        let mut f = features(o);
        f.unprotected_edges = 0;
        o.report.features = Some(f);
    });
    assert!(e.contains("unprotected"), "{e}");
    // A shrunk polyline moves its balls: their centres are no output vertices.
    let e = lie(&|o| {
        let mut f = features(o);
        f.shrink_levels = vec![[0, 1]];
        o.report.features = Some(f);
    });
    assert!(e.contains("no output vertex"), "{e}");
    for bad in [
        vec![[0, 0]],
        vec![[0, 99]],
        vec![[0, 1], [0, 2]],
        vec![[1000, 1]],
    ] {
        let e = lie(&|o| {
            let mut f = features(o);
            f.shrink_levels = bad.clone();
            o.report.features = Some(f);
        });
        assert!(e.contains("shrink"), "{bad:?}: {e}");
    }
}

/// A unit cube with `n × n` quads per face, as triangles.
fn cube(n: u32) -> PolygonMesh {
    let mut positions: Vec<DVec3> = Vec::new();
    let mut faces = Vec::new();
    let mut vertex = |p: DVec3| match positions.iter().position(|&q| q == p) {
        Some(i) => i as u32,
        None => {
            positions.push(p);
            (positions.len() - 1) as u32
        }
    };
    let f = |i: u32| i as f64 / n as f64;
    for axis in 0..3 {
        for side in [0.0, 1.0] {
            let at = |i: u32, j: u32| {
                let (u, v) = match side == 0.0 {
                    true => (f(j), f(i)),
                    false => (f(i), f(j)),
                };
                let mut p = [0.0; 3];
                p[axis] = side;
                p[(axis + 1) % 3] = u;
                p[(axis + 2) % 3] = v;
                DVec3::new(p[0], p[1], p[2])
            };
            for i in 0..n {
                for j in 0..n {
                    let q =
                        [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)].map(&mut vertex);
                    faces.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
                }
            }
        }
    }
    PolygonMesh {
        positions,
        face_sizes: vec![3; faces.len() / 3],
        face_indices: faces,
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test)]
fn a_shrunk_run_is_verified_from_its_shrink_levels() {
    // A run with polylines 0 and 1 of a cube shrunk once and twice (`driver::run_round`, what
    // a round of shrinking makes): it converges, reports its levels, and verify recomputes
    // the shrunk balls from them; without them, or with others, the centres are wrong.
    let mesh = cube(4);
    let v = validate(&mesh, None, &ValidateOptions { weld: true }).expect("valid");
    let g = SurfaceOracle::new(v.surface);
    let p = Params {
        features: true,
        ..Params::default()
    };
    let sizing = Arc::new(SizingField::from_surface(g.surface()));
    let run = |shrink: &[u8]| {
        let mut report = Report::default();
        let refiner = run_round(&g, &p, &sizing, shrink, &mut |_| true, &mut report);
        let start = delaunay_remesh::clock::now();
        finish_run(
            Unfinished {
                refiner,
                report,
                start,
            },
            &p,
            &sizing,
        )
    };
    let plain = run(&[]);
    let shrunk = run(&[1, 2]);
    for out in [&plain, &shrunk] {
        assert!(out.report.converged, "{}", out.report.stop_reason);
        verify(&g, &p, out).unwrap_or_else(|e| panic!("verify: {e}"));
    }
    let (a, b) = (
        plain.report.features.as_ref(),
        shrunk.report.features.as_ref(),
    );
    let (a, b) = (a.expect("features"), b.expect("features"));
    assert_eq!(b.shrink_levels, vec![[0, 1], [1, 2]]);
    assert!(b.protecting_balls > a.protecting_balls);
    for levels in [
        vec![],
        vec![[0, 1]],
        vec![[0, 1], [1, 1]],
        vec![[0, 2], [1, 2]],
    ] {
        let mut lie = shrunk.clone();
        lie.report.features.as_mut().unwrap().shrink_levels = levels.clone();
        let e = verify(&g, &p, &lie).expect_err("wrong levels are caught");
        assert!(
            e.contains("no output vertex") || e.contains("protecting balls"),
            "{levels:?}: {e}"
        );
    }
}
