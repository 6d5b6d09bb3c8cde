//! The command line shared by the model examples (`remesh_verified`, `remesh_invariance`):
//! `MESH.obj [--lambda L] [--cap-relative F] [--max-vertices N] [--features]`, where
//! `--cap-relative F` sets `maxRadius` to `F` times the model's bounding-box diagonal and
//! `--features` turns feature protection on.

use delaunay_remesh::geom::Aabb;
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::PolygonMesh;
use delaunay_remesh::Params;

/// The model's path, the parsed mesh and the parameters the flags ask for; prints the usage
/// line for `example` and exits with status 2 when no model is given.
pub fn parse(example: &str) -> (String, PolygonMesh, Params) {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!(
            "usage: {example} MESH.obj [--lambda L] [--cap-relative F] [--max-vertices N] [--features]"
        );
        std::process::exit(2);
    };
    let bytes = std::fs::read(path).expect("readable mesh");
    let mesh = parse_obj_bytes(&bytes).expect("valid OBJ").mesh;
    let diag = Aabb::from_points(mesh.positions.iter().copied()).diagonal();
    let mut params = Params::default();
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
            "--max-vertices" => params.max_vertices = value as usize,
            other => panic!("unknown option {other}"),
        }
    }
    (path.clone(), mesh, params)
}
