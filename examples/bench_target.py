#!/usr/bin/env python3
"""The target vertex count's accuracy and cost (issue 12, item 3): for every model and target N,
runs `remesh --target-vertices N --json --verify` and prints the output count, its distance from
N, convergence, the verifier's verdict, the steps of the search (`density.targetRuns`, `c` for a
step that continued the state before it) and the process's CPU seconds (user + system).

    python3 examples/bench_target.py [--remesh target/release/remesh] [--targets 5000,30000]
        MODEL.obj ...

Models can be any format `remesh` reads; `gen_surface.py` of the shared tools makes bumpy
spheres and tori. Compare two binaries by running the script once with each `--remesh`.
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile


def run(remesh, model, n, out, verify):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    cmd = [remesh, model, "-o", out, "--target-vertices", str(n), "--json"]
    proc = subprocess.run(cmd + ["--verify"] * verify, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    verified = "verify: ok" in proc.stderr if verify else None
    try:
        report = json.loads(proc.stdout)
    except json.JSONDecodeError:
        return None, cpu, verified, proc.stderr.strip().splitlines()[-1:]
    return report, cpu, verified, None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--remesh", default="target/release/remesh")
    ap.add_argument("--targets", default="5000,30000,100000")
    ap.add_argument("--no-verify", action="store_true",
                    help="skip the checker (its seconds count in the CPU column otherwise)")
    ap.add_argument("models", nargs="+")
    args = ap.parse_args()
    targets = [int(t) for t in args.targets.split(",")]
    out = os.path.join(tempfile.mkdtemp(), "out.obj")
    print(f"{'model':<22} {'N':>7} {'got':>7} {'err %':>6} {'conv':>5} {'verify':>6} "
          f"{'cpu s':>6}  steps")
    bad = 0
    for model in args.models:
        name = os.path.splitext(os.path.basename(model))[0]
        for n in targets:
            report, cpu, verified, err = run(args.remesh, model, n, out, not args.no_verify)
            if report is None:
                print(f"{name:<22} {n:>7} failed: {err}")
                bad += 1
                continue
            got = report["outputVertices"]
            d = report["density"]
            steps = " ".join(
                f"{k}{'c' if c else ''}" for k, c in zip(d["targetRuns"], d["targetContinued"])
            )
            error = 100.0 * (got / n - 1.0)
            ok = report["converged"] and verified is not False and abs(error) <= 5.0
            bad += not ok
            print(f"{name:<22} {n:>7} {got:>7} {error:>6.1f} {str(report['converged']):>5} "
                  f"{str(verified):>6} {cpu:>6.2f}  [{steps}]  {report['stopReason']}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
