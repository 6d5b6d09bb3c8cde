//! The `remesh` command-line program: a thin pipeline of load, check, report (and, later,
//! remesh and save), after geogram's `vorpalite`.
//!
//! ```text
//! remesh info INPUT.obj [--json] [--no-weld]
//! remesh INPUT.obj -o OUTPUT.obj [--lambda L] [--max-vertices N] [--max-radius R]
//!        [--phase manifold|topology|geometry] [--json]
//! ```
//!
//! Exit codes: 0 success (for `info`: remeshable), 1 read but not remeshable, 2 unreadable
//! input or bad usage, 4 written but refinement did not converge. See `docs/cli.md`.

use delaunay_remesh::input::obj::{parse_obj_bytes, write_obj_triangles, ObjMesh};
use delaunay_remesh::input::{inspect, ValidateOptions};
use delaunay_remesh::{remesh, Error, Params, Phase, Report};
use std::process::ExitCode;

const USAGE: &str = "\
usage:
  remesh info INPUT.obj [--json] [--no-weld]
      describe the mesh: counts, topology, bounding box and every problem found;
      exit 0 when it can be remeshed, 1 when not, 2 when it cannot be read
  remesh INPUT.obj -o OUTPUT.obj [--lambda L] [--max-vertices N]
         [--max-radius R] [--phase manifold|topology|geometry] [--json]
      remesh INPUT.obj by Delaunay refinement and write OUTPUT.obj
  remesh --help
      print this text

options:
  --json      print the report as JSON (field names in docs/cli.md)
  --max-radius R  cap every output triangle's circumradius at R (input units)
  --no-weld   keep exactly coincident vertices apart (default: weld them)
";

/// Exit code for unreadable input and bad usage.
const EXIT_USAGE: u8 = 2;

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

/// `remesh info INPUT.obj [--json] [--no-weld]`.
fn run_info(args: &[String]) -> ExitCode {
    let (mut input, mut json, mut weld) = (None, false, true);
    for arg in args {
        match arg.as_str() {
            "--json" => json = true,
            "--no-weld" => weld = false,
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
        return usage_error("info needs an INPUT.obj");
    };
    let obj = match load(input) {
        Ok(obj) => obj,
        Err(message) => {
            eprintln!("remesh: {message}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
    let info = inspect(&obj.mesh, Some(&obj.face_lines), &ValidateOptions { weld });
    if json {
        match serde_json::to_string_pretty(&info) {
            Ok(text) => println!("{text}"),
            Err(e) => eprintln!("remesh: cannot write JSON: {e}"),
        }
    } else {
        println!("{input}");
        print!("{info}");
    }
    if info.remeshable {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Reads and parses an OBJ file; the error names the file (and the line).
fn load(path: &str) -> Result<ObjMesh, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {path}: {e}"))?;
    parse_obj_bytes(&bytes).map_err(|e| format!("{path}: {e}"))
}

/// Arguments of `remesh INPUT.obj -o OUTPUT.obj ...`.
#[derive(Debug)]
struct RemeshArgs {
    input: String,
    output: String,
    lambda: Option<f64>,
    max_vertices: Option<usize>,
    max_radius: Option<f64>,
    phase: Option<String>,
    json: bool,
    weld: bool,
}

fn parse_remesh_args(args: &[String]) -> Result<RemeshArgs, String> {
    let mut parsed = RemeshArgs {
        input: String::new(),
        output: String::new(),
        lambda: None,
        max_vertices: None,
        max_radius: None,
        phase: None,
        json: false,
        weld: true,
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
            "--max-radius" => {
                parsed.max_radius = Some(number(&value("--max-radius")?, "--max-radius")?)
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
            flag if flag.starts_with('-') => return Err(format!("unknown option {flag}")),
            path if parsed.input.is_empty() => parsed.input = path.to_string(),
            extra => return Err(format!("unexpected argument {extra}")),
        }
    }
    if parsed.input.is_empty() || parsed.output.is_empty() {
        return Err("remeshing needs INPUT.obj and -o OUTPUT.obj".into());
    }
    Ok(parsed)
}

fn number<T: std::str::FromStr>(text: &str, name: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("{name}: bad number {text:?}"))
}

/// `remesh INPUT.obj -o OUTPUT.obj ...`: load, remesh, save, report. Exit 0 when converged,
/// 4 when the mesh was written but refinement did not converge, 1 for an input that cannot be
/// remeshed, 2 for bad usage or unreadable input.
fn run_remesh(args: &[String]) -> ExitCode {
    let args = match parse_remesh_args(args) {
        Ok(a) => a,
        Err(message) => return usage_error(&message),
    };
    let obj = match load(&args.input) {
        Ok(obj) => obj,
        Err(message) => {
            eprintln!("remesh: {message}");
            return ExitCode::from(EXIT_USAGE);
        }
    };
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
        max_radius: args.max_radius.or(defaults.max_radius),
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
    let out = match result {
        Ok(out) => out,
        Err(e @ Error::InvalidParameter { .. }) => return usage_error(&e.to_string()),
        Err(Error::Input(e)) => {
            // Name the OBJ line of the face when the error is about one.
            eprintln!("remesh: {}: {e}", args.input);
            return ExitCode::from(1);
        }
    };
    let text = write_obj_triangles(&out.positions, &out.triangles);
    if let Err(e) = std::fs::write(&args.output, text) {
        eprintln!("remesh: cannot write {}: {e}", args.output);
        return ExitCode::from(EXIT_USAGE);
    }
    let r = &out.report;
    if args.json {
        match serde_json::to_string_pretty(r) {
            Ok(text) => println!("{text}"),
            Err(e) => eprintln!("remesh: cannot write JSON: {e}"),
        }
    } else {
        print_report(&args.input, &args.output, r);
    }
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

fn print_report(input: &str, output: &str, r: &Report) {
    let q = &r.quality;
    let t = &r.topology;
    println!("{input} -> {output}");
    println!(
        "  input   {} vertices, {} triangles, {} components, euler {}",
        r.input_vertices, r.input_triangles, t.input.components, t.input.euler
    );
    println!(
        "  output  {} vertices, {} triangles, {} components, euler {}, closed {}, manifold {}, topology preserved {}",
        r.output_vertices,
        r.output_triangles,
        t.output.components,
        t.output.euler,
        t.output.closed,
        t.output.manifold,
        t.preserved
    );
    println!(
        "  quality min angle {:.2}°, max angle {:.2}°, max radius-edge {:.4} (bound {:.4}), max r/h {:.4} (bound {:.4}), {:.2}% below 30°, Hausdorff {}",
        q.min_angle_deg,
        q.max_angle_deg,
        q.max_radius_edge,
        1.0 + 8.0 * r.lambda,
        q.max_pole_ratio,
        12.0 * r.lambda,
        100.0 * q.below30_fraction,
        q.hausdorff_relative
            .map_or("not measured".into(), |h| format!("{:.3}% of the diagonal", 100.0 * h))
    );
    let i = &r.insertions;
    println!(
        "  inserted initial {}, VEdge {}, Disk {}, FCycle {}, VCell {}, radius-edge {}, pole ratio {}, size cap {}",
        i.initial, i.vedge, i.disk, i.fcycle, i.vcell, i.radius_edge, i.pole_ratio, i.max_radius
    );
    let s = &r.phase_seconds;
    println!(
        "  seconds setup {:.3}, manifold {:.3}, topology {:.3}, geometry {:.3}, output {:.3}, total {:.3}",
        s.setup, s.manifold, s.topology, s.geometry, s.output, s.total
    );
    println!(
        "  {} ({})",
        if r.converged {
            "converged"
        } else {
            "NOT converged"
        },
        r.stop_reason
    );
    if r.skipped.left_bad > 0 {
        println!(
            "  left bad at {} samples: {:?}, e.g. at {:?}",
            r.skipped.left_bad, r.skipped.left_bad_by_test, r.skipped.example
        );
    }
}
