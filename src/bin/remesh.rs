//! The `remesh` command-line program: a thin pipeline of load, check, report (and, later,
//! remesh and save), after geogram's `vorpalite`.
//!
//! ```text
//! remesh info INPUT [--json] [--no-weld] [--format F] [--feature-angle DEG] [--ignore-lines]
//! remesh INPUT -o OUTPUT [--lambda L] [--max-vertices N] [--max-seconds S]
//!        [--max-radius R] [--max-distance D | --max-distance-relative F]
//!        [--target-vertices N] [--size-floor F] [--resolution-floor F]
//!        [--phase manifold|topology|geometry] [--json] [--format F]
//!        [--fill-holes [--max-hole-edges N]] [--timings] [--verify]
//!        [--features [--feature-angle DEG] [--ignore-lines] | --no-features]
//! ```
//!
//! INPUT may be OBJ, STL, PLY, OFF, glTF or GLB (told by content, then extension, or by
//! `--format`); OUTPUT is OBJ, STL, PLY or OFF by its extension.
//!
//! Exit codes: 0 success (for `info`: remeshable), 1 read but not remeshable, 2 unreadable
//! input or bad usage, 3 `--verify` found the output wrong, 4 written but refinement did not
//! converge. See `docs/cli.md`.

use delaunay_remesh::features::{self, FeatureOptions, FeatureSummary, UserEdge};
use delaunay_remesh::input::{
    inspect, read_mesh, write_mesh, Format, PolygonMesh, ReadMesh, ValidateOptions,
};
use delaunay_remesh::{remesh, verify_remeshed, Error, Params, Phase, Report};
use std::process::ExitCode;

// `print!` and `println!` that end the program with status 141 (128 + SIGPIPE, what a shell
// shows for a program stopped by a closed pipe, as in `remesh info big.obj | head -1`) when
// stdout is closed, instead of the standard macros' panic.
macro_rules! print {
    ($($arg:tt)*) => { write_stdout(format_args!($($arg)*), false) };
}
macro_rules! println {
    ($($arg:tt)*) => { write_stdout(format_args!($($arg)*), true) };
}

fn write_stdout(text: std::fmt::Arguments, newline: bool) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let written = out.write_fmt(text).and_then(|()| match newline {
        true => out.write_all(b"\n"),
        false => Ok(()),
    });
    if let Err(e) = written {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("remesh: cannot write to stdout: {e}");
        std::process::exit(i32::from(EXIT_USAGE));
    }
}

const USAGE: &str = "\
usage:
  remesh info INPUT [--json] [--no-weld] [--format F] [--feature-angle DEG] [--ignore-lines]
      describe the mesh: counts, topology, bounding box and every problem found;
      features (sharp edges from DEG degrees, default 60; boundary edges; OBJ l lines);
      exit 0 when it can be remeshed, 1 when not, 2 when it cannot be read
  remesh INPUT -o OUTPUT [--lambda L] [--max-vertices N] [--max-seconds S]
         [--max-radius R] [--max-distance D | --max-distance-relative F]
         [--target-vertices N] [--size-floor F] [--resolution-floor F]
         [--phase manifold|topology|geometry] [--json] [--format F]
         [--fill-holes [--max-hole-edges N]] [--timings] [--verify]
         [--features [--feature-angle DEG] [--ignore-lines] | --no-features]
      remesh INPUT by Delaunay refinement and write OUTPUT (any input format below;
      the output format by the extension of OUTPUT)
  remesh --help
      print this text

options:
  --json      print the report as JSON (field names in docs/cli.md)
  --no-weld   keep exactly coincident vertices apart (default: weld them)
  --max-seconds S  stop refinement after S seconds and write the mesh so far (exit 4)
  --format F  read INPUT as F: obj, stl, ply, off, gltf or glb (default: told by the
              content, then by the extension)
  --fill-holes          close the holes of an open mesh first (Liepa's minimum-weight
                        patch, refined and faired), then remesh the closed result
  --max-hole-edges N    with --fill-holes: refuse holes of more than N edges (3..1000)
  --features  keep sharp edges and corners: protect them with balls (weighted points) and
              refine in the power diagram; --feature-angle DEG: edges whose normals are at
              least DEG apart are sharp (default 60); an OBJ's l lines are feature
              edges too (each an edge of the mesh), kept with the sharp ones
  --ignore-lines  with --features (and in info): leave the OBJ's l lines out
  --no-features   no feature protection (the default; the last of --features and
              --no-features wins)
  --timings   print the seconds of every step of the run, reading to writing, with its
              share of the total (the report's `timings`)
  --verify    check the output independently before exiting (the tests' invariant
              checker: the restricted Delaunay triangulation of the output's vertices,
              rebuilt from scratch, is the output; topology, radius-edge and pole bounds;
              the report tells the truth about it); exit 3 when a check fails

density and fidelity (remeshing):
  --lambda L                  density and quality: radius-edge ratio <= 1 + 8L, circumradius
                              <= 12L times the local feature size (default 0.02, range
                              [0.001, 1]; halving L gives about 4x the vertices)
  --target-vertices N         choose the density so the converged output has about N vertices
                              (runs refined further, L still bounds quality)
  --max-distance D            refine until every output triangle is within D of the input
                              (absolute, in the input's units)
  --max-distance-relative F   the same as a fraction of the bounding-box diagonal
  --max-radius R              cap on the circumradius of output triangles (absolute)
  --max-vertices N            stop (not converged) at N samples (default 1000000)
  --size-floor F              leave bad elements below F times the diagonal (default 1e-4)
  --resolution-floor F        the paper's pole criterion ignores triangles below F times G's
                              local edge length (default 0.5)

formats:
  input   .obj .stl (binary or ASCII) .ply (ASCII or binary) .off .gltf (embedded buffers) .glb
  output  .obj .stl (binary) .ply (binary) .off, chosen by the extension of OUTPUT
";

/// Exit code for unreadable input and bad usage.
const EXIT_USAGE: u8 = 2;
/// Exit code when `--verify` finds the output or the report wrong.
const EXIT_VERIFY: u8 = 3;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None => usage_error("missing arguments"),
        Some("--help" | "-h" | "help") => {
            print!("{USAGE}");
            ExitCode::SUCCESS
        }
        Some("info") => run_info(&args[1..]),
        Some(_) => run_remesh(&args),
    }
}

/// Prints `message` and the usage to stderr; exit code 2.
fn usage_error(message: &str) -> ExitCode {
    eprintln!("remesh: {message}\n\n{USAGE}");
    ExitCode::from(EXIT_USAGE)
}

/// `remesh info INPUT [--json] [--no-weld]`.
fn run_info(args: &[String]) -> ExitCode {
    let (mut input, mut json, mut weld, mut format) = (None, false, true, None);
    let mut feature_options = FeatureOptions::default();
    let mut ignore_lines = false;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--json" => json = true,
            "--feature-angle" => match feature_angle(it.next()) {
                Ok(angle) => feature_options.angle = angle,
                Err(message) => return usage_error(&message),
            },
            "--format" => match it.next().map(|f| input_format(f)) {
                Some(Ok(f)) => format = Some(f),
                Some(Err(message)) => return usage_error(&message),
                None => return usage_error("--format needs a value"),
            },
            "--no-weld" => weld = false,
            "--ignore-lines" => ignore_lines = true,
            "--help" | "-h" => {
                print!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            flag if flag.starts_with("--") => {
                return usage_error(&format!("unknown option {flag}"))
            }
            path if input.is_none() => input = Some(path),
            extra => return usage_error(&format!("unexpected argument {extra}")),
        }
    }
    let Some(input) = input else {
        return usage_error("info needs an INPUT");
    };
    let (format, obj) = match load(input, format) {
        Ok(obj) => obj,
        Err(message) => {
            eprintln!("remesh: {message}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let user_edges = match ignore_lines {
        true => Vec::new(),
        false => UserEdge::from_obj_lines(&obj.obj_lines),
    };
    let inspected = features::inspect(
        &obj.mesh,
        obj.face_lines.as_deref(),
        &user_edges,
        &ValidateOptions { weld },
        &feature_options,
    );
    let (info, _, features) = match inspected {
        Ok(inspected) => inspected,
        Err(e) => return usage_error(&e.to_string()),
    };
    if json {
        let report = InfoJson {
            format: format.id(),
            read_notes: &obj.notes,
            info: &info,
            features: &features,
        };
        match serde_json::to_string_pretty(&report) {
            Ok(text) => println!("{text}"),
            Err(e) => eprintln!("remesh: cannot write JSON: {e}"),
        }
    } else {
        println!("{input}");
        println!(
            "format:          {} ({})",
            format.name(),
            obj.notes.join("; ")
        );
        print!("{info}");
        print_features(&features);
    }
    if info.remeshable {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// `remesh info --json`: the format read and its notes, then the fields of `MeshInfo`.
#[derive(serde::Serialize)]
#[serde(rename_all = "camelCase")]
struct InfoJson<'a> {
    format: &'static str,
    read_notes: &'a [String],
    #[serde(flatten)]
    info: &'a delaunay_remesh::input::MeshInfo,
    features: &'a FeatureSummary,
}

/// The features lines of `remesh info`.
fn print_features(f: &FeatureSummary) {
    println!(
        "features:        {} edges ({} sharp at {}°, {} boundary, {} non-manifold, {} given)",
        f.feature_edges,
        f.sharp_edges,
        f.feature_angle,
        f.boundary_edges,
        f.non_manifold_edges,
        f.user_edges
    );
    println!(
        "polylines:       {} ({} closed), {} corners, {} boundary loops",
        f.polylines, f.closed_polylines, f.corners, f.boundary_loops
    );
    for p in &f.problems {
        println!("feature problem {}: {}", p.code, p.message);
    }
    if !f.problems.is_empty() {
        println!("                 (remesh --features refuses these l lines; --ignore-lines leaves them out)");
    }
    match (&f.protecting_balls, &f.protection_problem) {
        (Some(n), _) => println!("protection:      {n} protecting balls"),
        (None, Some(p)) => println!("protection:      none ({}: {})", p.code, p.message),
        (None, None) => {}
    }
}

/// The output format by the extension of `path`: OBJ without an extension; an error for an
/// extension that is not a writable format.
fn output_format(path: &str) -> Result<Format, String> {
    let file = path.rsplit(['/', '\\']).next().unwrap_or(path);
    if !file.contains('.') {
        return Ok(Format::Obj);
    }
    Format::from_path(file)
        .filter(|f| f.writable())
        .ok_or(format!(
            "cannot tell the output format of {path}: use the extension .obj, .stl, .ply or .off"
        ))
}

/// The `--format` value as an input format.
fn input_format(name: &str) -> Result<Format, String> {
    Format::from_id(name).ok_or(format!(
        "--format must be obj, stl, ply, off, gltf or glb, not {name}"
    ))
}

/// Reads a mesh file in any input format; the error names the file, the format and the place.
fn load(path: &str, format: Option<Format>) -> Result<(Format, ReadMesh), String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    read_mesh(&bytes, path, format).map_err(|e| e.to_string())
}

/// Arguments of `remesh INPUT -o OUTPUT ...`.
#[derive(Debug)]
struct RemeshArgs {
    input: String,
    output: String,
    lambda: Option<f64>,
    max_vertices: Option<usize>,
    max_seconds: Option<f64>,
    phase: Option<String>,
    json: bool,
    weld: bool,
    /// `--format`: how to read the input.
    format: Option<Format>,
    /// The output format, from the extension of `output`.
    output_format: Format,
    fill_holes: bool,
    max_hole_edges: Option<usize>,
    max_radius: Option<f64>,
    max_distance: Option<f64>,
    max_distance_relative: Option<f64>,
    target_vertices: Option<usize>,
    size_floor: Option<f64>,
    resolution_floor: Option<f64>,
    /// `--timings`: print the seconds per step.
    timings: bool,
    /// `--verify`: run `verify_remeshed` on the output.
    verify: bool,
    /// `--features`: protect sharp edges and corners (`Params::features`).
    features: bool,
    /// `--feature-angle DEG` (with `--features`).
    feature_angle: Option<f64>,
    /// `--ignore-lines`: the OBJ's `l` lines are not feature edges.
    ignore_lines: bool,
}

fn parse_remesh_args(args: &[String]) -> Result<RemeshArgs, String> {
    let mut parsed = RemeshArgs {
        input: String::new(),
        output: String::new(),
        lambda: None,
        max_vertices: None,
        max_seconds: None,
        phase: None,
        json: false,
        weld: true,
        format: None,
        output_format: Format::Obj,
        fill_holes: false,
        max_hole_edges: None,
        max_radius: None,
        max_distance: None,
        max_distance_relative: None,
        target_vertices: None,
        size_floor: None,
        resolution_floor: None,
        timings: false,
        verify: false,
        features: false,
        feature_angle: None,
        ignore_lines: false,
    };
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |name: &str| it.next().cloned().ok_or(format!("{name} needs a value"));
        match arg.as_str() {
            "-o" | "--output" => parsed.output = value("-o")?,
            "--lambda" => parsed.lambda = Some(number(&value("--lambda")?, "--lambda")?),
            "--max-vertices" => {
                parsed.max_vertices = Some(number(&value("--max-vertices")?, "--max-vertices")?)
            }
            "--max-seconds" => {
                parsed.max_seconds = Some(number(&value("--max-seconds")?, "--max-seconds")?)
            }
            "--phase" => {
                let phase = value("--phase")?;
                if !matches!(phase.as_str(), "manifold" | "topology" | "geometry") {
                    return Err(format!(
                        "--phase must be manifold, topology or geometry, not {phase}"
                    ));
                }
                parsed.phase = Some(phase);
            }
            "--json" => parsed.json = true,
            "--no-weld" => parsed.weld = false,
            "--format" => parsed.format = Some(input_format(&value("--format")?)?),
            "--fill-holes" => parsed.fill_holes = true,
            "--max-hole-edges" => {
                parsed.max_hole_edges =
                    Some(number(&value("--max-hole-edges")?, "--max-hole-edges")?)
            }
            name @ ("--max-radius"
            | "--max-distance"
            | "--max-distance-relative"
            | "--size-floor"
            | "--resolution-floor") => {
                let x = Some(number(&value(name)?, name)?);
                match name {
                    "--max-radius" => parsed.max_radius = x,
                    "--max-distance" => parsed.max_distance = x,
                    "--max-distance-relative" => parsed.max_distance_relative = x,
                    "--size-floor" => parsed.size_floor = x,
                    _ => parsed.resolution_floor = x,
                }
            }
            "--timings" => parsed.timings = true,
            "--verify" => parsed.verify = true,
            "--features" => parsed.features = true,
            "--no-features" => parsed.features = false,
            "--ignore-lines" => parsed.ignore_lines = true,
            "--feature-angle" => parsed.feature_angle = Some(feature_angle(it.next())?),
            "--target-vertices" => {
                parsed.target_vertices =
                    Some(number(&value("--target-vertices")?, "--target-vertices")?)
            }
            flag if flag.starts_with('-') => return Err(format!("unknown option {flag}")),
            path if parsed.input.is_empty() => parsed.input = path.to_string(),
            extra => return Err(format!("unexpected argument {extra}")),
        }
    }
    if parsed.max_hole_edges.is_some() && !parsed.fill_holes {
        return Err("--max-hole-edges needs --fill-holes".into());
    }
    if parsed.input.is_empty() || parsed.output.is_empty() {
        return Err("remeshing needs INPUT and -o OUTPUT".into());
    }
    parsed.output_format = output_format(&parsed.output)?;
    Ok(parsed)
}

/// The value of `--feature-angle` (`info` and remeshing share it).
fn feature_angle(text: Option<&String>) -> Result<f64, String> {
    match text.map(|a| a.parse::<f64>()) {
        Some(Ok(angle)) if FeatureOptions { angle }.validate().is_ok() => Ok(angle),
        Some(_) => Err("--feature-angle must be degrees in [0, 180]".into()),
        None => Err("--feature-angle needs a value".into()),
    }
}

fn number<T: std::str::FromStr>(text: &str, name: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("{name}: bad number {text:?}"))
}

/// `remesh INPUT -o OUTPUT ...`: load, remesh, save, report. Exit 0 when converged,
/// 4 when the mesh was written but refinement did not converge, 1 for an input that cannot be
/// remeshed, 2 for bad usage or unreadable input.
fn run_remesh(args: &[String]) -> ExitCode {
    let args = match parse_remesh_args(args) {
        Ok(a) => a,
        Err(message) => return usage_error(&message),
    };
    let read_start = std::time::Instant::now();
    let (_, obj) = match load(&args.input, args.format) {
        Ok(obj) => obj,
        Err(message) => {
            eprintln!("remesh: {message}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let read_seconds = read_start.elapsed().as_secs_f64();
    let defaults = Params::default();
    let params = Params {
        lambda: args.lambda.unwrap_or(defaults.lambda),
        max_vertices: args.max_vertices.unwrap_or(defaults.max_vertices),
        stop_after: args
            .phase
            .as_deref()
            .and_then(Phase::from_name)
            .unwrap_or(Phase::Geometry),
        weld: args.weld,
        max_seconds: args.max_seconds,
        fill_holes: args.fill_holes,
        max_hole_edges: args.max_hole_edges,
        max_radius: args.max_radius,
        max_distance: args.max_distance,
        max_distance_relative: args.max_distance_relative,
        target_vertices: args.target_vertices,
        size_floor: args.size_floor.unwrap_or(defaults.size_floor),
        resolution_floor: args.resolution_floor.unwrap_or(defaults.resolution_floor),
        features: args.features,
        feature_angle: args.feature_angle.unwrap_or(defaults.feature_angle),
        // With features, the OBJ's `l` lines are the user's feature edges.
        feature_edges: match args.features && !args.ignore_lines {
            true => UserEdge::from_obj_lines(&obj.obj_lines),
            false => Vec::new(),
        },
        ..defaults
    };
    let quiet = args.json;
    let mut last_print = 0usize;
    let result = remesh(&obj.mesh, &params, &mut |p| {
        if !quiet && p.vertices >= last_print + 10_000 {
            last_print = p.vertices;
            eprintln!("remesh: {} phase, {} samples", p.phase.name(), p.vertices);
        }
        true
    });
    let mut out = match result {
        Ok(out) => out,
        // A parameter out of range is bad usage; a protection the input's features cannot
        // have (`ProtectionFailed`, `ProtectionTooDense`, `HiddenVertex`, reported the same
        // way) exits 2 too, but the usage text would only hide the message.
        Err(e @ Error::InvalidParameter { .. }) if e.code().starts_with("Invalid") => {
            return usage_error(&format!("{e} [{}]", e.code()))
        }
        Err(e @ Error::InvalidParameter { .. }) => {
            eprintln!("remesh: {}: {e} [{}]", args.input, e.code());
            return ExitCode::from(2);
        }
        // An `l` line that is no edge of the mesh: named by its line, like a bad face.
        Err(e @ Error::Feature(_)) => {
            eprintln!("remesh: {}: {e} [{}]", args.input, e.code());
            return ExitCode::from(1);
        }
        Err(Error::Input(e)) => {
            // Name the OBJ line of the face when the error is about one: `remesh` validated
            // without the lines, so validate again with them (only on this error path, and
            // not after hole filling, which validated a patched copy).
            let opts = ValidateOptions { weld: args.weld };
            let e = match (&obj.face_lines, args.fill_holes) {
                (Some(lines), false) => match args.features {
                    // With features an open G is remeshed as it is (`validate_open`).
                    true => delaunay_remesh::input::validate::validate_open(
                        &obj.mesh,
                        Some(lines),
                        &opts,
                    ),
                    false => delaunay_remesh::input::validate(&obj.mesh, Some(lines), &opts),
                }
                .err()
                .unwrap_or(e),
                _ => e,
            };
            // An open surface: say whether --fill-holes would close it (`inspect` decides).
            let message = match e.code() {
                "BoundaryEdges" => {
                    let info = inspect(&obj.mesh, obj.face_lines.as_deref(), &opts);
                    e.message_knowing_fillable(info.fill_holes_would_close)
                }
                _ => e.to_string(),
            };
            // Every error ends with its stable code, as read errors do.
            eprintln!("remesh: {}: {message} [{}]", args.input, e.code());
            return ExitCode::from(1);
        }
    };
    let write_start = std::time::Instant::now();
    let flat: Vec<u32> = out.triangles.iter().flatten().copied().collect();
    let sizes = vec![3; out.triangles.len()];
    let bytes = match write_mesh(args.output_format, &out.positions, &flat, &sizes) {
        Ok(bytes) => bytes,
        Err(message) => return usage_error(&message),
    };
    if let Err(e) = std::fs::write(&args.output, bytes) {
        eprintln!("remesh: cannot write {}: {e}", args.output);
        return ExitCode::from(EXIT_USAGE);
    }
    out.report.timings.read = read_seconds;
    out.report.timings.write = write_start.elapsed().as_secs_f64();
    let r = &out.report;
    if args.json {
        match serde_json::to_string_pretty(r) {
            Ok(text) => println!("{text}"),
            Err(e) => eprintln!("remesh: cannot write JSON: {e}"),
        }
    } else {
        print_report(&args.input, &args.output, &obj.mesh, r);
    }
    if args.timings {
        print_timings(&r.timings, args.json);
    }
    if args.verify {
        let started = std::time::Instant::now();
        match verify_remeshed(&obj.mesh, &params, &out) {
            Ok(()) => eprintln!(
                "remesh: verify: ok ({:.2} s): {}",
                started.elapsed().as_secs_f64(),
                match (out.report.converged, out.report.features.is_some()) {
                    (true, false) => match params.stop_after {
                        Phase::Geometry =>
                            "recomputed from scratch, the output is the restricted Delaunay \
                             triangulation of its vertices with the paper's guarantees, and \
                             the report's figures are its own",
                        Phase::Topology =>
                            "recomputed from scratch, the output is the restricted Delaunay \
                             triangulation of its vertices, on G, with G's topology (no \
                             angle or size bounds: it stopped after --phase topology), and \
                             the report's figures are its own",
                        Phase::Manifold =>
                            "recomputed from scratch, the output is the restricted Delaunay \
                             triangulation of its vertices, on G, a 2-manifold (not \
                             necessarily of G's topology, and no angle or size bounds: it \
                             stopped after --phase manifold), and the report's figures are \
                             its own",
                    },
                    (true, true) =>
                        "recomputed from scratch (the protecting balls from G), the output \
                             is the restricted regular triangulation of its weighted vertices, \
                             keeps G's features per patch, meets the bounds (at the balls \
                             those the refinement holds them to), and the report's figures \
                             are its own",
                    (false, _) =>
                        "the report's figures are the output's own, its vertices lie on \
                              G, and it names what is left unfinished (no other guarantee)",
                }
            ),
            Err(message) => {
                eprintln!("remesh: verify FAILED: {message}");
                return ExitCode::from(EXIT_VERIFY);
            }
        }
    }
    let r = &out.report;
    if r.converged {
        ExitCode::SUCCESS
    } else {
        eprintln!(
            "remesh: warning: refinement did not converge ({}); the mesh was written anyway",
            r.stop_reason
        );
        ExitCode::from(4)
    }
}

fn print_report(input: &str, output: &str, read: &PolygonMesh, r: &Report) {
    let q = &r.quality;
    let t = &r.topology;
    println!("{input} -> {output}");
    // With --fill-holes the report's input is the filled mesh, the one remeshed: give the
    // file's own figures apart and say so.
    let filled = !r.holes_filled.is_empty();
    if filled {
        println!(
            "  read    {} vertices, {} faces",
            read.positions.len(),
            read.face_count()
        );
    }
    println!(
        "  input   {} vertices, {} triangles, {}, euler {}{}",
        r.input_vertices,
        r.input_triangles,
        plural(t.input.components, "component"),
        t.input.euler,
        if filled {
            " (holes filled: the mesh remeshed)"
        } else {
            ""
        }
    );
    for h in &r.holes_filled {
        let [x, y, z] = h.position;
        println!(
            "  hole    {} edges at ({x:.4}, {y:.4}, {z:.4}) filled: area {:.4e}, {} triangles, {} vertices added, largest dihedral angle {:.1}°, fairing {}",
            h.boundary_edges,
            h.area,
            h.added_triangles,
            h.added_vertices,
            h.max_dihedral_deg,
            if h.fairing_converged { "converged" } else { "stopped at its work bound" }
        );
    }
    println!(
        "  output  {} vertices, {} triangles, {}, euler {}, closed {}, manifold {}, topology preserved {}",
        r.output_vertices,
        r.output_triangles,
        plural(t.output.components, "component"),
        t.output.euler,
        t.output.closed,
        t.output.manifold,
        t.preserved
    );
    println!(
        "  quality min angle {:.2}°, max angle {:.2}°, max radius-edge {:.4} (bound {:.4}), max r/h {:.4} (bound {:.4}{}), {:.2}% below 30°, Hausdorff {}",
        q.min_angle_deg,
        q.max_angle_deg,
        q.max_radius_edge,
        1.0 + 8.0 * r.lambda,
        q.max_pole_ratio,
        r.density.size_bound,
        // The pole criterion's exemptions (`quality.exemptedByResolutionFloor`): without
        // them a 0 above would read as if every triangle had been measured.
        match q.exempted_by_resolution_floor {
            0 => String::new(),
            n => format!("; {n} triangles exempt by the resolution floor"),
        },
        100.0 * q.below30_fraction,
        q.hausdorff_relative
            .map_or("not measured".into(), |h| format!("{:.3}% of the diagonal", 100.0 * h))
    );
    if let Some(fr) = &r.features {
        let f = &fr.figures;
        let deg = |a: Option<f64>| a.map_or("none".into(), |a| format!("{a:.2}°"));
        println!(
            "  features {} edges at {}°{}, {} polylines, {} corners, {} patches, {} protecting balls; min angle at features {} ({} triangles), away {} ({} triangles, max radius-edge {:.4}); broken fans {}",
            f.feature_edges,
            f.feature_angle,
            match f.user_edges {
                0 => String::new(),
                n => format!(" ({n} given by l lines)"),
            },
            f.polylines,
            f.corners,
            f.patches,
            fr.protecting_balls,
            deg(f.min_angle_at_features_deg),
            f.triangles_at_features,
            deg(f.min_angle_away_deg),
            f.triangles_away,
            fr.max_radius_edge_away,
            fr.broken_fans
        );
        if fr.unprotected_edges > 0 || fr.shrink_rounds > 1 {
            println!(
                "  features {} sharp edges left unprotected (balls below the size floor); {} runs, shrunk polylines [polyline, level] {:?}",
                fr.unprotected_edges, fr.shrink_rounds, fr.shrink_levels
            );
        }
    }
    let i = &r.insertions;
    let total = i.initial
        + i.vedge
        + i.disk
        + i.fcycle
        + i.vcell
        + i.radius_edge
        + i.pole_ratio
        + i.max_radius
        + i.sizing
        + i.max_distance;
    println!(
        "  inserted {total} samples: initial {}, VEdge {}, Disk {}, FCycle {}, VCell {}, radius-edge {}, pole ratio {}, size cap {}, sizing {}, max distance {}",
        i.initial,
        i.vedge,
        i.disk,
        i.fcycle,
        i.vcell,
        i.radius_edge,
        i.pole_ratio,
        i.max_radius,
        i.sizing,
        i.max_distance
    );
    let d = &r.density;
    println!(
        "  density control {}, size scale {:.4}, max r/H {:.4} (bound {:.4}){}{}",
        d.control,
        d.size_scale,
        d.max_size_ratio,
        d.size_bound,
        d.max_distance.map_or(String::new(), |b| format!(
            ", max deviation {:.4e} (bound {b:.4e})",
            d.max_deviation.unwrap_or(0.0)
        )),
        d.target_vertices.map_or(String::new(), |n| format!(
            ", target {n} vertices, runs {:?} ({} continued{})",
            d.target_runs,
            d.target_continued.iter().filter(|&&c| c).count(),
            if d.target_fallback {
                ", by the size scale"
            } else {
                ""
            }
        ))
    );
    let s = &r.phase_seconds;
    println!(
        "  seconds setup {:.3}, manifold {:.3}, topology {:.3}, geometry {:.3}, output {:.3}, total {:.3}",
        s.setup, s.manifold, s.topology, s.geometry, s.output, s.total
    );
    // `stopReason` is `converged` exactly when the run converged through every phase.
    match (r.converged, r.stop_reason.as_str()) {
        (true, "converged") => println!("  converged"),
        (true, reason) => println!("  converged ({reason})"),
        (false, reason) => println!("  NOT converged ({reason})"),
    }
    if r.skipped.left_bad > 0 {
        println!(
            "  left bad at {} samples: {:?}, e.g. at {:?}",
            r.skipped.left_bad, r.skipped.left_bad_by_test, r.skipped.example
        );
    }
}

/// `--timings`: every step's seconds and share of the whole (reading and writing included),
/// on stdout, or on stderr after `--json` so that stdout stays one JSON document.
fn print_timings(t: &delaunay_remesh::refine::report::Timings, json: bool) {
    let whole = t.total + t.read + t.write;
    let mut text = format!("  timings (seconds, share of {whole:.3} s reading to writing)\n");
    for (name, secs) in t.steps() {
        let share = if whole > 0.0 {
            100.0 * secs / whole
        } else {
            0.0
        };
        text += &format!("    {name:<14} {secs:>9.4}  {share:>5.1} %\n");
    }
    match json {
        true => eprint!("{text}"),
        false => print!("{text}"),
    }
}

/// `1 component`, `2 components`.
fn plural(n: usize, what: &str) -> String {
    match n {
        1 => format!("1 {what}"),
        n => format!("{n} {what}s"),
    }
}
