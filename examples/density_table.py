#!/usr/bin/env python3
"""The density figures of the README: vertex counts and Hausdorff distance per λ, the distance
bound against an independent Hausdorff measurement, and the accuracy of a target vertex count.

    cargo build --release --bin remesh --example hausdorff
    python3 examples/density_table.py [--models M.obj ...] [--lambdas 0.04 0.02 ...]
        [--distances 0.004 0.002 0.001] [--targets 1000 5000 20000 100000] [--json OUT]
        [--max-vertices N]

Every run is a whole `remesh --json` run of the release CLI; the Hausdorff distance is measured
by `examples/hausdorff.rs` (exact point–triangle distances, nothing of the crate), relative to the
input's bounding-box diagonal. Prints Markdown tables. An empty list (`--distances` alone)
skips that table. `--max-vertices N` is passed to every run (the default budget is 1,000,000
samples; fandisk at λ 0.0025 needs about 1.1 million).
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REMESH = os.path.join(ROOT, "target", "release", "remesh")
HAUSDORFF = os.path.join(ROOT, "target", "release", "examples", "hausdorff")
# The shared test meshes beside the repository (or beside its worktree), or $MESH_DIR.
SHARED = [os.environ.get("MESH_DIR", ""), os.path.join(ROOT, "..", "shared", "meshes"),
          os.path.join(ROOT, "..", "..", "shared", "meshes")]
DEFAULT_MODELS = ["bunny", "spot", "fandisk", "mc_genus2", "quad_torus", "two_spheres"]


def model_path(name):
    for d in [os.path.join(ROOT, "tests", "data")] + SHARED:
        p = os.path.join(d, name if name.endswith(".obj") else name + ".obj")
        if os.path.exists(p):
            return p
    return name


def run(model, flags, budget=None):
    if budget:
        flags = flags + ["--max-vertices", str(budget)]
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.obj")
        proc = subprocess.run([REMESH, model, "-o", out, "--json"] + flags,
                              capture_output=True, text=True)
        if proc.returncode not in (0, 4):
            raise SystemExit(f"remesh failed on {model} {flags}: {proc.stderr}")
        report = json.loads(proc.stdout)
        h = subprocess.run([HAUSDORFF, model, out], capture_output=True, text=True, check=True)
        return report, json.loads(h.stdout)


def status(r):
    ok = r["converged"] and r["topology"]["preserved"]
    return "yes" if ok else f"NO ({r['stopReason']})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--models", nargs="*", default=DEFAULT_MODELS)
    ap.add_argument("--lambdas", nargs="*", type=float, default=[0.04, 0.02, 0.01, 0.005, 0.0025])
    ap.add_argument("--distances", nargs="*", type=float, default=[0.004, 0.002, 0.001])
    ap.add_argument("--targets", nargs="*", type=int, default=[1000, 5000, 20000, 100000])
    ap.add_argument("--json", help="write every run's figures here")
    ap.add_argument("--max-vertices", type=int, help="passed to every run")
    a = ap.parse_args()
    rows = []
    if a.lambdas:
        print("| model | λ | vertices | × per halving | converged, topology kept | min angle | "
              "max r/H (bound) | Hausdorff % diag | RMS % diag | seconds |")
        print("|---|---:|---:|---:|---|---:|---:|---:|---:|---:|")
    for m in a.models if a.lambdas else []:
        prev = None
        for lam in a.lambdas:
            r, h = run(model_path(m), ["--lambda", str(lam)], a.max_vertices)
            n = r["outputVertices"]
            ratio = f"{n / prev:.2f}" if prev else ""
            prev = n
            d = r["density"]
            print(f"| {m} | {lam} | {n:,} | {ratio} | {status(r)} | "
                  f"{r['quality']['minAngleDeg']:.1f}° | {d['maxSizeRatio']:.3f} ({d['sizeBound']:.3f}) | "
                  f"{100 * h['hausdorffRelative']:.3f} | {100 * h['rmsRelative']:.4f} | "
                  f"{r['phaseSeconds']['total']:.1f} |", flush=True)
            rows.append({"kind": "lambda", "model": m, "lambda": lam, "report": r, "measured": h})
    if a.distances:
        print("\n| model | max distance (% diag) | vertices | converged, topology kept | "
              "max deviation ÷ bound | measured Hausdorff ÷ bound | seconds |")
        print("|---|---:|---:|---|---:|---:|---:|")
    for m in a.models if a.distances else []:
        for f in a.distances:
            r, h = run(model_path(m), ["--max-distance-relative", str(f)], a.max_vertices)
            d = r["density"]
            print(f"| {m} | {100 * f:g} | {r['outputVertices']:,} | {status(r)} | "
                  f"{d['maxDeviation'] / d['maxDistance']:.2f} | "
                  f"{h['hausdorffRelative'] / f:.2f} | {r['phaseSeconds']['total']:.1f} |", flush=True)
            rows.append({"kind": "distance", "model": m, "bound": f, "report": r, "measured": h})
    if a.targets:
        print("\n| model | target | vertices | off by | runs | converged, topology kept | "
              "Hausdorff % diag | seconds |")
        print("|---|---:|---:|---:|---|---|---:|---:|")
    for m in a.models if a.targets else []:
        for n in a.targets:
            r, h = run(model_path(m), ["--target-vertices", str(n)], a.max_vertices)
            got = r["outputVertices"]
            runs = " → ".join(f"{k:,}" for k in r["density"]["targetRuns"])
            print(f"| {m} | {n:,} | {got:,} | {100 * (got / n - 1):+.1f} % | {runs} | {status(r)} | "
                  f"{100 * h['hausdorffRelative']:.3f} | {r['phaseSeconds']['total']:.1f} |", flush=True)
            rows.append({"kind": "target", "model": m, "target": n, "report": r, "measured": h})
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f)


if __name__ == "__main__":
    sys.exit(main())
