//! The `remesh` command-line program: a thin pipeline of load, check, report (and, later,
//! remesh and save), after geogram's `vorpalite`.
//!
//! ```text
//! remesh info INPUT.obj [--json] [--no-weld]
//! remesh INPUT.obj -o OUTPUT.obj [--lambda L] [--max-vertices N]
//!        [--phase manifold|topology|geometry] [--json]
//! ```
//!
//! Exit codes: 0 success (for `info`: remeshable), 1 read but not remeshable, 2 unreadable
//! input or bad usage, 3 not implemented yet. See `docs/cli.md`.

use delaunay_remesh::obj::{parse_obj_bytes, ObjMesh};
use delaunay_remesh::surface::{inspect, ValidateOptions};
use std::process::ExitCode;

const USAGE: &str = "\
usage:
  remesh info INPUT.obj [--json] [--no-weld]
      describe the mesh: counts, topology, bounding box and every problem found;
      exit 0 when it can be remeshed, 1 when not, 2 when it cannot be read
  remesh INPUT.obj -o OUTPUT.obj [--lambda L] [--max-vertices N]
         [--phase manifold|topology|geometry] [--json]
      remesh INPUT.obj by Delaunay refinement and write OUTPUT.obj
  remesh --help
      print this text

options:
  --json      print the report as JSON (field names in docs/cli.md)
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

// ---------------------------------------------------------------------------------------
// NOT IMPLEMENTED YET (the lead's part): the remeshing command. Parsing of its arguments is
// in place; `run_remesh` prints a notice and exits 3 until the refinement lands.
// ---------------------------------------------------------------------------------------

/// Arguments of `remesh INPUT.obj -o OUTPUT.obj ...`.
#[derive(Debug)]
#[allow(dead_code)] // read by the remeshing pipeline once it exists
struct RemeshArgs {
    input: String,
    output: String,
    lambda: Option<f64>,
    max_vertices: Option<usize>,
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

/// `remesh INPUT.obj -o OUTPUT.obj ...`: NOT IMPLEMENTED YET, exits 3.
fn run_remesh(args: &[String]) -> ExitCode {
    let _args = match parse_remesh_args(args) {
        Ok(a) => a,
        Err(message) => return usage_error(&message),
    };
    eprintln!("remesh: remeshing is not implemented yet");
    ExitCode::from(3)
}
