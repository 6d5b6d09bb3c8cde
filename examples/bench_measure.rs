//! The one sampler of the peer benchmark (`bench_remesh_peers.py`): measures an output mesh
//! against its input the same way whichever tool made it, and prints one JSON line.
//!
//! ```text
//! cargo run --release --example bench_measure -- INPUT.obj OUTPUT.obj [SAMPLES]
//! ```
//! Distances: `SAMPLES` points (default 200,000) spread over each surface by area (a fixed
//! seed, plus every vertex), each measured to the other surface exactly by a nearest-triangle
//! BVH query; the maximum over both directions is the two-sided Hausdorff estimate, the root
//! mean square over both the RMS distance, both relative to the input's bounding-box diagonal.
//! Angles: `quality::quality` on the triangles the output file lists. Topology: the output is
//! read like a user's input (`input::validate`: welded, checked closed, manifold, free of
//! self-intersections, oriented) and its components and Euler characteristic compared with the
//! input's; an output that fails validation has not kept the topology (`invalid` names why).
//! Output coordinates below 1e-30 of the input's diagonal are read as 0 first (see `flush_tiny`).
//! Away from features (issue 14): `minAngleAwayDeg` is the smallest angle of the output
//! triangles none of whose vertices lies within one mean output edge length of a feature edge of
//! G (`features::detect` at 60°: sharp, boundary and non-manifold edges), `awayShare` the share
//! of triangles that count; a triangle that cuts across a crease has a vertex that close, so
//! what is left is the part of the mesh the features do not touch.

use delaunay_remesh::features::{detect, FeatureOptions};
use delaunay_remesh::geom::construct::point_triangle_distance;
use delaunay_remesh::geom::DVec3;
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::{validate, PolygonMesh, ValidateOptions};
use delaunay_remesh::quality::{quality, topology};
use delaunay_remesh::surface::{Surface, SurfaceOracle};

fn read(path: &str) -> PolygonMesh {
    let bytes = std::fs::read(path).expect("readable mesh");
    parse_obj_bytes(&bytes).expect("valid OBJ").mesh
}

/// The triangles of `mesh` over the vertices they use, its polygons split as the remesher splits
/// them (`input::triangulate::triangulate_polygon`: a quad along its shorter diagonal, larger
/// polygons ear-clipped). A fan would measure a non-planar quad's other half: on
/// `spot_quadrangulated.obj` the Hausdorff distance then stalls at 0.35 % of the diagonal, the
/// quads' own non-planarity, whatever the density.
fn triangles(mesh: &PolygonMesh) -> (Vec<DVec3>, Vec<[u32; 3]>) {
    let mut tris = Vec::new();
    for f in mesh.faces() {
        delaunay_remesh::input::triangulate::triangulate_polygon(&mesh.positions, f, &mut tris);
    }
    // Keep only the vertices the triangles use.
    let mut map = vec![u32::MAX; mesh.positions.len()];
    let mut positions = Vec::new();
    for t in tris.iter_mut() {
        for v in t.iter_mut() {
            if map[*v as usize] == u32::MAX {
                map[*v as usize] = positions.len() as u32;
                positions.push(mesh.positions[*v as usize]);
            }
            *v = map[*v as usize];
        }
    }
    (positions, tris)
}

fn oracle(positions: &[DVec3], tris: &[[u32; 3]]) -> SurfaceOracle {
    SurfaceOracle::new(Surface::from_oriented_triangles(
        positions.to_vec(),
        tris.to_vec(),
        (0..tris.len() as u32).collect(),
        tris.len(),
    ))
}

/// Area-weighted sample points of the mesh plus its vertices (xorshift, fixed seed).
fn samples(positions: &[DVec3], tris: &[[u32; 3]], count: usize) -> Vec<DVec3> {
    let areas: Vec<f64> = tris
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| positions[v as usize]);
            0.5 * (b - a).cross(c - a).length()
        })
        .collect();
    let total: f64 = areas.iter().sum();
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = positions.to_vec();
    for (t, area) in tris.iter().zip(&areas) {
        // Stratified: floor(expected) points plus one with the remaining probability.
        let expected = area / total.max(f64::MIN_POSITIVE) * count as f64;
        let n = expected.floor() as usize + usize::from(next() < expected.fract());
        let [a, b, c] = t.map(|v| positions[v as usize]);
        for _ in 0..n {
            let (mut u, mut v) = (next(), next());
            if u + v > 1.0 {
                (u, v) = (1.0 - u, 1.0 - v);
            }
            out.push(a + (b - a) * u + (c - a) * v);
        }
    }
    out
}

/// `(max, sum of squares, count)` of the distances from `points` to the surface of `target`.
fn distances(target: &SurfaceOracle, points: &[DVec3]) -> (f64, f64, usize) {
    let bvh = target.bvh();
    let (mut worst, mut sum2) = (0.0f64, 0.0f64);
    let mut previous: Option<usize> = None;
    for &p in points {
        let dist = |i: usize| {
            let [a, b, c] = bvh.leaf_corners[i];
            point_triangle_distance(p, a, b, c)
        };
        let seed = previous.map_or(f64::INFINITY, dist);
        let d = match bvh.nearest(p, seed, dist) {
            Some((d, i)) => {
                previous = Some(i);
                d
            }
            None => seed,
        };
        worst = worst.max(d);
        sum2 += d * d;
    }
    (worst, sum2, points.len())
}

/// Sets to zero the output coordinates below 1e-30 of the input's diagonal: a peer writes
/// rounding noise such as 1e-48 where a coordinate is 0 (mmgs on fandisk's symmetry plane), which
/// `validate` refuses as `CoordinateRange` (below the range the exact predicates take), although
/// it moves no vertex measurably.
fn flush_tiny(positions: &mut [DVec3], input: impl Iterator<Item = DVec3>) {
    let limit = 1e-30 * delaunay_remesh::geom::Aabb::from_points(input).diagonal();
    for p in positions.iter_mut() {
        *p = DVec3::from_array(p.to_array().map(|x| if x.abs() < limit { 0.0 } else { x }));
    }
}

/// Distance from `p` to the segment `ab`.
fn point_segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let e = b - a;
    let len2 = e.length_squared();
    let t = match len2 > 0.0 {
        true => ((p - a).dot(e) / len2).clamp(0.0, 1.0),
        false => 0.0,
    };
    (p - (a + e * t)).length()
}

/// `(smallest angle, share of triangles)` over the output triangles with no vertex within one
/// mean output edge length of a feature edge of G (see the module docs); the angle is 180 when
/// no triangle counts. Feature edges are cut into pieces no longer than that reach and hashed
/// into a grid of cells of that size, so each vertex looks at the pieces of its 27 cells.
fn away_from_features(
    gp: &[DVec3],
    gt: &[[u32; 3]],
    tp: &[DVec3],
    tt: &[[u32; 3]],
) -> (f64, f64, usize) {
    let features = detect(gp, gt, &[], &FeatureOptions::default()).expect("detectable features");
    let mut total = 0.0;
    for t in tt {
        for k in 0..3 {
            total += (tp[t[k] as usize] - tp[t[(k + 1) % 3] as usize]).length();
        }
    }
    let reach = total / (3 * tt.len()).max(1) as f64;
    let cell = |p: DVec3| (p / reach).floor().to_array().map(|x| x as i64);
    let mut grid: std::collections::HashMap<[i64; 3], Vec<(DVec3, DVec3)>> = Default::default();
    for e in &features.edges {
        let (a, b) = (gp[e.ends[0] as usize], gp[e.ends[1] as usize]);
        let pieces = ((b - a).length() / reach).ceil().max(1.0) as usize;
        for i in 0..pieces {
            let (pa, pb) = (
                a + (b - a) * (i as f64 / pieces as f64),
                a + (b - a) * ((i + 1) as f64 / pieces as f64),
            );
            grid.entry(cell(pa)).or_default().push((pa, pb));
        }
    }
    let near: Vec<bool> = tp
        .iter()
        .map(|&p| {
            let c = cell(p);
            // Pieces start within 2 cells of any point they come within `reach` of.
            (-2..=2).any(|dx| {
                (-2..=2).any(|dy| {
                    (-2..=2).any(|dz| {
                        grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz])
                            .is_some_and(|v| {
                                v.iter()
                                    .any(|&(a, b)| point_segment_distance(p, a, b) <= reach)
                            })
                    })
                })
            })
        })
        .collect();
    let away: Vec<[u32; 3]> = tt
        .iter()
        .filter(|t| t.iter().all(|&v| !near[v as usize]))
        .copied()
        .collect();
    let q = quality(tp, &away);
    let min = if away.is_empty() {
        180.0
    } else {
        q.min_angle_deg
    };
    (
        min,
        away.len() as f64 / tt.len().max(1) as f64,
        features.edges.len(),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 2 {
        eprintln!("usage: bench_measure INPUT.obj OUTPUT.obj [SAMPLES]");
        std::process::exit(2);
    }
    let count: usize = args.get(2).map_or(200_000, |s| s.parse().expect("a count"));
    let (gmesh, mut tmesh) = (read(&args[0]), read(&args[1]));
    flush_tiny(&mut tmesh.positions, gmesh.positions.iter().copied());
    let (gp, gt) = triangles(&gmesh);
    let (tp, tt) = triangles(&tmesh);
    let (g, t) = (oracle(&gp, &gt), oracle(&tp, &tt));
    let diag = g.surface().bbox.diagonal();
    let (m1, s1, n1) = distances(&t, &samples(&gp, &gt, count));
    let (m2, s2, n2) = distances(&g, &samples(&tp, &tt, count));
    let q = quality(&tp, &tt);
    let (away_min, away_share, feature_edges) = away_from_features(&gp, &gt, &tp, &tt);
    let opts = ValidateOptions::default();
    let gs = validate(&gmesh, None, &opts)
        .expect("a valid input")
        .surface;
    let ti = topology(gs.positions.len(), &gs.triangles);
    let (kept, euler, components, invalid) = match validate(&tmesh, None, &opts) {
        Ok(v) => {
            let to = topology(v.surface.positions.len(), &v.surface.triangles);
            (
                to.same_surface_as(&ti),
                to.euler,
                to.components,
                String::new(),
            )
        }
        Err(e) => (false, 0, 0, e.code().to_string()),
    };
    println!(
        "{{\"vertices\":{},\"triangles\":{},\"hausdorff\":{:.6e},\"rms\":{:.6e},\"minAngleDeg\":{:.3},\
         \"below30\":{:.5},\"topologyKept\":{},\"euler\":{},\"components\":{},\"invalid\":{:?},\
         \"minAngleAwayDeg\":{:.3},\"awayShare\":{:.5},\"featureEdges\":{}}}",
        tp.len(),
        tt.len(),
        m1.max(m2) / diag,
        ((s1 + s2) / (n1 + n2) as f64).sqrt() / diag,
        q.min_angle_deg,
        q.below30_fraction,
        kept,
        euler,
        components,
        invalid,
        away_min,
        away_share,
        feature_edges,
    );
}
