//! The command line shared by the model examples (`remesh_verified`, `remesh_invariance`):
//! `MESH.obj [--lambda L] [--cap-relative F] [--distance-relative F] [--max-vertices N]
//! [--features]`, where `--cap-relative F` sets `maxRadius` to `F` times the model's
//! bounding-box diagonal, `--distance-relative F` sets `maxDistanceRelative` and `--features`
//! turns feature protection on; flags it does not know are left to the example (`extra`).

use delaunay_remesh::geom::Aabb;
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::Params;

/// The model's path, the parsed mesh and the parameters the flags ask for; prints the usage
/// line for `example` and exits with status 2 when no model is given.
#[allow(dead_code)] // each example uses one of `parse` and `parse_with`
pub fn parse(example: &str) -> (String, PolygonMesh, Params) {
    let (path, mesh, params, _) = parse_with(example, &[]);
    (path, mesh, params)
}

/// [`parse`], also reading the numeric flags named in `extra` (returned by name, in order).
pub fn parse_with(
    example: &str,
    extra: &[&str],
) -> (String, PolygonMesh, Params, Vec<(String, f64)>) {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        let more: String = extra.iter().map(|f| format!(" [{f} N]")).collect();
        eprintln!(
            "usage: {example} MESH.obj [--lambda L] [--cap-relative F] [--distance-relative F] \
             [--max-vertices N] [--features]{more}"
        );
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("readable mesh");
    let mesh = parse_obj_bytes(&bytes).expect("valid OBJ").mesh;
    let diag = Aabb::from_points(mesh.positions.iter().copied()).diagonal();
    let mut params = Params::default();
    let mut extras = Vec::new();
    let mut it = args[1..].iter();
    while let Some(flag) = it.next() {
        if flag == "--features" {
            params.features = true;
            continue;
        }
        let value: f64 = it.next().and_then(|v| v.parse().ok()).expect("a number");
        match flag.as_str() {
            "--lambda" => params.lambda = value,
            "--cap-relative" => params.max_radius = Some(value * diag),
            "--distance-relative" => params.max_distance_relative = Some(value),
            "--max-vertices" => params.max_vertices = value as usize,
            other if extra.contains(&other) => extras.push((other.to_string(), value)),
            other => panic!("unknown option {other}"),
        }
    }
    (path.clone(), mesh, params, extras)
}
