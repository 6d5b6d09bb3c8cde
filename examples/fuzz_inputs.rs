//! A property loop over parse → validate → remesh: mutates the inputs of the bad-input corpus
//! (`tests/data/bad/`; half the cases move vertices of its accepted inputs, the rest edit any
//! file's lines, tokens and bytes), and reports every case that panics, is accepted
//! but cannot be remeshed, converges with a broken output, gives an output that
//! `verify_remeshed` rejects (converged or not: the report must tell the truth about any
//! output), or runs too long. A third of the cases run with feature protection. Not part of
//! CI: run it for a few minutes (a dev build keeps the debug assertions: `cargo run --example
//! fuzz_inputs`) and freeze its finds into the corpus.
//!
//! ```text
//! cargo run --release --example fuzz_inputs -- SEED N DIR
//! ```
//!
//! Runs `N` cases from `SEED`; writes each find to `DIR/find_SEED_CASE_KIND.obj`. Before a case
//! runs it is written to `DIR/current.obj`, so a case that aborts the process (an allocation
//! failure, a stack overflow) is left there. Remeshing uses `maxVertices` 300 and
//! `maxSeconds` 10, so no accepted case may take long.
//!
//! `cargo run --release --example fuzz_inputs -- --time FILE.obj` times validation of one file
//! instead (the self-intersection search separately).

use delaunay_remesh::input::crossing::{find_crossings, Budget};
use delaunay_remesh::input::obj::parse_obj_bytes;
use delaunay_remesh::input::{inspect, validate, ValidateOptions};
use delaunay_remesh::{remesh, verify_remeshed, Params};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// SplitMix64: small, seedable, good enough to pick mutations.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const NUMBERS: &[&str] = &[
    "0",
    "1",
    "-1",
    "0.5",
    "1e300",
    "-1e300",
    "1e-300",
    "nan",
    "inf",
    "1e40",
    "1e39",
    "3",
    "2",
    "99999999999",
    "-3",
    "1e-12",
    "1.0000000000000002",
    "0.9999999999999999",
];

/// One random edit of OBJ text (see the module docs).
fn mutate(text: &[u8], rng: &mut Rng, geometric: bool) -> Vec<u8> {
    let s = String::from_utf8_lossy(text);
    let mut lines: Vec<String> = s.lines().map(String::from).collect();
    if lines.is_empty() {
        lines.push("v 0 0 0".into());
    }
    let n = lines.len();
    // Geometric mutations keep the faces, so the input usually stays a closed manifold and
    // the remesher, not only validation, gets exercised.
    let kind = if geometric {
        [5, 7, 7, 7, 10][rng.below(5)]
    } else {
        rng.below(10)
    };
    match kind {
        10 => {
            // Replace a coordinate by a number of the list (huge, tiny, NaN, ...).
            let k = rng.below(n);
            if lines[k].starts_with("v ") {
                let mut tokens: Vec<String> =
                    lines[k].split_whitespace().map(String::from).collect();
                if tokens.len() >= 4 {
                    tokens[1 + rng.below(3)] = NUMBERS[rng.below(NUMBERS.len())].into();
                    lines[k] = tokens.join(" ");
                }
            }
        }
        0 => {
            lines.remove(rng.below(n));
        }
        1 => {
            let l = lines[rng.below(n)].clone();
            lines.insert(rng.below(n + 1), l);
        }
        2 => lines.swap(rng.below(n), rng.below(n)),
        3 | 4 => {
            // Replace one token of a line by a number: a coordinate or an index.
            let k = rng.below(n);
            let mut tokens: Vec<String> = lines[k].split_whitespace().map(String::from).collect();
            if tokens.len() > 1 {
                let t = 1 + rng.below(tokens.len() - 1);
                tokens[t] = NUMBERS[rng.below(NUMBERS.len())].into();
                lines[k] = tokens.join(" ");
            }
        }
        5 => {
            // Move a vertex onto another (welding then makes pillows and pinches).
            let verts: Vec<usize> = (0..n).filter(|&i| lines[i].starts_with("v ")).collect();
            if verts.len() >= 2 {
                let (a, b) = (verts[rng.below(verts.len())], verts[rng.below(verts.len())]);
                lines[a] = lines[b].clone();
            }
        }
        6 => {
            // Reverse or rotate a face.
            let k = rng.below(n);
            if lines[k].starts_with("f ") {
                let mut tokens: Vec<&str> = lines[k].split_whitespace().skip(1).collect();
                tokens.reverse();
                lines[k] = format!("f {}", tokens.join(" "));
            }
        }
        7 => {
            // Perturb a coordinate slightly.
            let k = rng.below(n);
            if lines[k].starts_with("v ") {
                let mut tokens: Vec<String> =
                    lines[k].split_whitespace().map(String::from).collect();
                if tokens.len() >= 4 {
                    let t = 1 + rng.below(3);
                    let x: f64 = tokens[t].parse().unwrap_or(0.0);
                    let d = [1e-9, 0.01, 0.3, -0.5, 1.5, -1e-13][rng.below(6)];
                    tokens[t] = format!("{}", x + d);
                    lines[k] = tokens.join(" ");
                }
            }
        }
        8 => {
            // Merge two faces' lines into one polygon, or split a line's tokens.
            let k = rng.below(n);
            let j = rng.below(n);
            if lines[k].starts_with("f ") && lines[j].starts_with("f ") && k != j {
                let extra: Vec<String> = lines[j]
                    .split_whitespace()
                    .skip(1)
                    .map(String::from)
                    .collect();
                let cut = rng.below(extra.len() + 1);
                lines[k] = format!("{} {}", lines[k], extra[..cut].join(" "));
            }
        }
        _ => {
            let mut bytes = lines.join("\n").into_bytes();
            if !bytes.is_empty() {
                let at = rng.below(bytes.len());
                bytes[at] = rng.next() as u8;
            }
            return bytes;
        }
    }
    let crlf = rng.below(20) == 0;
    let end = if crlf { "\r\n" } else { "\n" };
    (lines.join(end) + end).into_bytes()
}

/// What one case did.
enum Verdict {
    Fine,
    Find(&'static str, String),
}

fn run_case(bytes: &[u8], lambda: f64, features: bool) -> Verdict {
    let Ok(obj) = parse_obj_bytes(bytes) else {
        return Verdict::Fine;
    };
    let opts = ValidateOptions::default();
    if validate(&obj.mesh, Some(&obj.face_lines), &opts).is_err() {
        return Verdict::Fine;
    }
    // Valid as given but not on the working grid: `remesh info` says so, and `remesh` must
    // refuse with its code (`tests/bad_inputs.rs`).
    let info = inspect(&obj.mesh, Some(&obj.face_lines), &opts);
    if !info.remeshable {
        let code = info.problems.first().map(|p| p.code.as_str());
        return match remesh(&obj.mesh, &Params::default(), &mut |_| true) {
            Err(e) if Some(e.code()) == code => Verdict::Fine,
            other => Verdict::Find(
                "info_and_remesh_disagree",
                format!(
                    "info: {:?}, remesh: {:?}",
                    code,
                    other.err().map(|e| e.to_string())
                ),
            ),
        };
    }
    let params = Params {
        lambda,
        max_vertices: 300,
        max_seconds: Some(10.0),
        features,
        ..Params::default()
    };
    match remesh(&obj.mesh, &params, &mut |_| true) {
        // The one refusal that depends on the run's parameters (its size floor), made by
        // `remesh`, not `validate` (as `tests/bad_inputs.rs` takes it).
        Err(e) if e.code() == "ThinComponent" => Verdict::Fine,
        // With features, the protection's refusals (`remesh info` names them on its
        // protection line): they depend on the setting, not on whether G is remeshable.
        Err(e) if features && e.code().starts_with("Protection") => Verdict::Fine,
        Err(e) => Verdict::Find("accepted_not_remeshed", e.to_string()),
        Ok(out) => {
            let r = &out.report;
            // A run stopped by its budget may not have reached a restricted triangle yet.
            let stopped = r.stop_reason == "max vertices reached" || r.stop_reason == "time limit";
            if out.triangles.is_empty() && !stopped {
                return Verdict::Find("empty_output", r.stop_reason.clone());
            }
            if r.converged && !r.topology.preserved {
                return Verdict::Find("converged_broken", format!("{:?}", r.topology));
            }
            match verify_remeshed(&obj.mesh, &params, &out) {
                Ok(()) => Verdict::Fine,
                Err(e) => Verdict::Find("verify_failed", e),
            }
        }
    }
}

/// The corpus files, and whether each is accepted (`ok` in `expected.txt`).
fn seeds() -> Vec<(String, Vec<u8>, bool)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad");
    let mut out = Vec::new();
    let expected = std::fs::read_to_string(root.join("expected.txt")).expect("expected.txt");
    for line in expected.lines().filter(|l| !l.starts_with('#')) {
        let mut it = line.split_whitespace();
        if let (Some(name), Some(code)) = (it.next(), it.next()) {
            let bytes = std::fs::read(root.join(name)).expect("a corpus file");
            out.push((name.to_string(), bytes, code == "ok"));
        }
    }
    out
}

fn time_file(path: &str) {
    let bytes = std::fs::read(path).expect("read the file");
    let obj = parse_obj_bytes(&bytes).expect("an OBJ file");
    let opts = ValidateOptions::default();
    let start = Instant::now();
    let v = validate(&obj.mesh, Some(&obj.face_lines), &opts);
    let all = start.elapsed().as_secs_f64();
    println!(
        "validate: {:.3} s ({})",
        all,
        v.as_ref().map_or_else(|e| e.to_string(), |_| "ok".into())
    );
    if let Ok(v) = v {
        let s = &v.surface;
        let start = Instant::now();
        let found = find_crossings(
            &s.positions,
            &s.triangles,
            Budget::for_triangles(s.triangles.len()),
        );
        println!(
            "self-intersection search: {:.3} s over {} triangles, {} box pairs, {} crossings",
            start.elapsed().as_secs_f64(),
            s.triangles.len(),
            found.examined,
            found.pairs.len()
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--time") {
        time_file(&args[1]);
        return;
    }
    let [seed, n, dir] = &args[..] else {
        eprintln!("usage: fuzz_inputs SEED N DIR | fuzz_inputs --time FILE.obj");
        std::process::exit(2);
    };
    let seed: u64 = seed.parse().expect("SEED");
    let n: usize = n.parse().expect("N");
    let dir = PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("DIR");
    std::panic::set_hook(Box::new(|_| {}));
    let pool = seeds();
    let mut rng = Rng(seed);
    let (mut finds, mut accepted, start) = (0usize, 0usize, Instant::now());
    for case in 0..n {
        let geometric = rng.below(2) == 0;
        // Geometric mutations start from accepted inputs, the others from any.
        let from: Vec<&(String, Vec<u8>, bool)> =
            pool.iter().filter(|s| s.2 || !geometric).collect();
        let (name, base, _) = from[rng.below(from.len())];
        let mut bytes = base.clone();
        for _ in 0..1 + rng.below(4) {
            bytes = mutate(&bytes, &mut rng, geometric);
        }
        let lambda = [0.02, 0.05, 0.1, 0.3][rng.below(4)];
        let features = rng.below(3) == 0;
        std::fs::write(dir.join("current.obj"), &bytes).expect("write current.obj");
        let t = Instant::now();
        let verdict = std::panic::catch_unwind(|| run_case(&bytes, lambda, features))
            .unwrap_or_else(|p| {
                let msg = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                Verdict::Find("panic", msg)
            });
        let secs = t.elapsed().as_secs_f64();
        let verdict = match verdict {
            Verdict::Fine if secs > 20.0 => Verdict::Find("slow", format!("{secs:.1} s")),
            v => v,
        };
        if let Ok(obj) = parse_obj_bytes(&bytes) {
            accepted += validate(&obj.mesh, None, &ValidateOptions::default()).is_ok() as usize;
        }
        if (case + 1) % 2000 == 0 {
            println!(
                "{} cases, {accepted} accepted and remeshed, {finds} finds, {:.1} s",
                case + 1,
                start.elapsed().as_secs_f64()
            );
        }
        if let Verdict::Find(kind, message) = verdict {
            finds += 1;
            let file = dir.join(format!("find_{seed}_{case}_{kind}.obj"));
            std::fs::write(&file, &bytes).expect("write the find");
            let with = if features { ", features" } else { "" };
            println!(
                "{}: {kind} (from {name}, λ {lambda}{with}): {message}",
                file.display()
            );
        }
    }
    let _ = std::fs::remove_file(dir.join("current.obj"));
    println!(
        "{n} cases, {accepted} accepted and remeshed, {finds} finds, {:.1} s",
        start.elapsed().as_secs_f64()
    );
}
