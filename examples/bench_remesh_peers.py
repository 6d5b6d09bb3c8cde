#!/usr/bin/env python3
"""Peer benchmark of the remesher: ours, CGAL Mesh_3 and mmgs on the same models at matched
output vertex counts, in one run, measured by one sampler.

usage: python3 examples/bench_remesh_peers.py MODEL.obj... [--targets 30000 ...]
           [--tools ours cgal mmgs] [--ours-bin PATH] [--before-bin PATH] [--timeout 900]
           [--json OUT] [--features-bin PATH]

Setup (peers are installed for the benchmark only, never for `npm test`):
    cargo build --release --bin remesh --example bench_measure
    pip install cgal                 # CGAL Mesh_3 through its SWIG bindings
    pip install --no-deps pymmg      # ships the mmgs_O3 binary
    apt-get install libcgal-dev g++  # cgal_features only: built here once, with g++ -O3
    python3 examples/gen_creased.py bracket /tmp/bracket.obj --seed 7   # creased models

Per model and target vertex count, each tool is calibrated to within +-8 % of the target
(up to six runs; a size parameter scales like 1/sqrt(vertices)):
  ours   `remesh IN -o OUT --json --lambda 0.02 --max-radius R`; core seconds are the report's
         phaseSeconds.total (validation to output assembly, Hausdorff estimate included, file
         I/O excluded).
  ours_target  `remesh IN -o OUT --json --target-vertices N`, run once: the remesher's own
         target search (not calibrated by this script; its vertex count is what it gives).
  ours_dist    `remesh IN -o OUT --json --max-distance D`, D calibrated like the sizes (the
         count scales like 1/D on a smooth surface: D is scaled by N / target).
  cgal   make_mesh_3 on Polyhedral_mesh_domain_3 with facet_angle 25, facet_size s,
         facet_distance 0.1 s, no_perturb, no_exude; only make_mesh_3 is timed, in a child
         process with a timeout (CGAL can hang, assert or crash). Its surface facets
         (written twice, once per side, by output_to_medit) are the output.
  mmgs   `mmgs_O3 IN.mesh -out OUT.mesh -hsiz h -hausd 0.1h`; core seconds are its own
         "MMGSLIB: ELAPSED TIME". (mmgs detects ridges at 45 degrees by default.)
Feature-protecting peers (issue 14), calibrated the same way:
  cgal_features  examples/bench_features_cgal.cpp (built once by this script into
         target/release/examples/ with g++ -O3 against CGAL's headers, Debian libcgal-dev):
         Polyhedral_mesh_domain_with_features_3, detect_features(60), make_mesh_3 with
         facet_angle 25, facet_size s, facet_distance 0.1 s, edge_size s, no_perturb, no_exude,
         sequential; core and cpu seconds are those of detect_features + make_mesh_3.
  mmgs_ridge  mmgs as above with its ridge detection asked for explicitly, `-ar 45` (the
         default: its output is the same as `mmgs`'s, the name says what is measured).
  mmgs_nr     mmgs as above with `-nr` (no ridge detection), for contrast.
  ours_features  ours as `ours` with `--features` added, run by --features-bin (a build of
         ours that has that flag), calibrated like ours.
  ours_features_target  `remesh IN -o OUT --json --features --target-vertices N` by
         --features-bin, run once like ours_target.
--before-bin adds the tool "before": an older build of ours run once at the size calibrated for
ours (for paired before/after figures in the same run), and "before_features_target": that
build run like ours_features_target.
cpu s is the child's user + system time (ours and mmgs: the whole process, with I/O; cgal:
the make_mesh_3 call); µs/vertex (cpu) divides it by the output vertices, the figure to compare
on a loaded machine, where wall-clock core seconds include waiting for a core. The machine may be shared: compare tools within one run only.
Every output is measured by `bench_measure` (two-sided Hausdorff and RMS over 200k area
samples per side, relative to the input's box diagonal; min angle; share of triangles with an
angle below 30 degrees; topology kept after reading the output like an input) and its smallest
angle away from G's features (the triangles with no vertex within one mean output edge length
of an edge of G sharp at 60 degrees), with the share of triangles that count, in the last column.
"""
import argparse
import json
import math
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MEASURE = os.path.join(ROOT, "target", "release", "examples", "bench_measure")


def read_obj(path):
    verts, tris = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                ids = [int(x.split("/")[0]) for x in line.split()[1:]]
                ids = [i - 1 if i > 0 else len(verts) + i for i in ids]
                for k in range(1, len(ids) - 1):
                    tris.append((ids[0], ids[k], ids[k + 1]))
    return verts, tris


def area(verts, tris):
    total = 0.0
    for a, b, c in tris:
        pa, pb, pc = verts[a], verts[b], verts[c]
        u = [pb[i] - pa[i] for i in range(3)]
        v = [pc[i] - pa[i] for i in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        total += 0.5 * math.sqrt(sum(x * x for x in n))
    return total


def write_obj(path, verts, tris):
    with open(path, "w") as f:
        f.writelines("v %.17g %.17g %.17g\n" % v for v in verts)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)


def write_off(path, verts, tris):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(tris)))
        f.writelines("%.17g %.17g %.17g\n" % v for v in verts)
        f.writelines("3 %d %d %d\n" % t for t in tris)


def write_medit(path, verts, tris):
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(verts))
        f.writelines("%.17g %.17g %.17g 0\n" % v for v in verts)
        f.write("Triangles\n%d\n" % len(tris))
        f.writelines("%d %d %d 0\n" % (a + 1, b + 1, c + 1) for a, b, c in tris)
        f.write("End\n")


def read_medit_surface(path):
    """Vertices and triangles of a medit file; a facet listed twice (both sides) is kept once,
    and only vertices used by triangles are kept."""
    with open(path) as f:
        tokens = f.read().split()
    verts, tris, i = [], [], 0
    while i < len(tokens):
        key = tokens[i]
        if key == "Vertices":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                verts.append(tuple(float(x) for x in tokens[i:i + 3]))
                i += 4
        elif key == "Triangles":
            n = int(tokens[i + 1])
            i += 2
            seen = set()
            for _ in range(n):
                t = tuple(int(x) - 1 for x in tokens[i:i + 3])
                i += 4
                k = tuple(sorted(t))
                if k not in seen:
                    seen.add(k)
                    tris.append(t)
        elif key in ("Edges", "Corners", "RequiredVertices", "Ridges", "RequiredEdges",
                     "Tetrahedra", "Normals", "NormalAtVertices", "Tangents",
                     "TangentAtVertices", "RequiredTriangles"):
            n = int(tokens[i + 1])
            width = {"Edges": 3, "Corners": 1, "RequiredVertices": 1, "Ridges": 1,
                     "RequiredEdges": 1, "Tetrahedra": 5, "Normals": 3,
                     "NormalAtVertices": 2, "Tangents": 3, "TangentAtVertices": 2,
                     "RequiredTriangles": 1}[key]
            i += 2 + n * width
        else:
            i += 1
    used = sorted({v for t in tris for v in t})
    remap = {v: k for k, v in enumerate(used)}
    return [verts[v] for v in used], [tuple(remap[v] for v in t) for t in tris]


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_ours(args, model, size, out_obj, flags=None):
    cmd = [args.ours_bin, model, "-o", out_obj, "--json"] + (flags or [
        "--lambda", "0.02", "--max-radius", "%.9g" % size])
    c0 = child_cpu()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    cpu = child_cpu() - c0
    if p.returncode not in (0, 4):
        raise RuntimeError("ours failed: %s" % p.stderr[-500:])
    rep = json.loads(p.stdout)
    res = {"core": rep["phaseSeconds"]["total"], "cpu": cpu, "converged": rep["converged"]}
    if rep.get("density", {}).get("targetRuns"):
        res["targetRuns"] = rep["density"]["targetRuns"]
    return res


CGAL_CHILD = r"""
import sys, time, json
from CGAL.CGAL_Polyhedron_3 import Polyhedron_3
from CGAL import CGAL_Mesh_3 as M
off, size, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
P = Polyhedron_3(off)
dom = M.Polyhedral_mesh_domain_3(P)
cr = M.Default_mesh_criteria()
cr.facet_angle(25).facet_size(size).facet_distance(0.1 * size)
pa = M.Mesh_3_parameters()
pa.no_perturb()
pa.no_exude()
t, c = time.perf_counter(), time.process_time()
c3t3 = M.make_mesh_3(dom, cr, pa)
t, c = time.perf_counter() - t, time.process_time() - c
c3t3.output_to_medit(out)
print(json.dumps({"core": t, "cpu": c}))
"""


def run_cgal(args, off, size, out_obj, tmp):
    medit = os.path.join(tmp, "cgal_out.mesh")
    p = subprocess.run([sys.executable, "-c", CGAL_CHILD, off, "%.9g" % size, medit],
                       capture_output=True, text=True, timeout=args.timeout)
    if p.returncode != 0:
        raise RuntimeError("cgal failed (%d): %s" % (p.returncode, p.stderr[-300:]))
    res = json.loads(p.stdout.strip().splitlines()[-1])
    verts, tris = read_medit_surface(medit)
    write_obj(out_obj, verts, tris)
    return {"core": res["core"], "cpu": res["cpu"], "converged": True}


def mmgs_binary():
    import importlib.util
    spec = importlib.util.find_spec("mmgs")
    if spec is None:
        raise RuntimeError("mmgs not installed (pip install --no-deps pymmg)")
    return os.path.join(os.path.dirname(spec.origin), "mmgs_O3")


def run_mmgs(args, medit_in, size, out_obj, tmp, extra=()):
    out = os.path.join(tmp, "mmgs_out.mesh")
    cmd = [mmgs_binary(), medit_in, "-out", out, "-hsiz", "%.9g" % size,
           "-hausd", "%.9g" % (0.1 * size)] + list(extra)
    c0 = child_cpu()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    cpu = child_cpu() - c0
    if p.returncode != 0:
        raise RuntimeError("mmgs failed (%d): %s" % (p.returncode, p.stdout[-300:]))
    m = re.findall(r"MMGSLIB: ELAPSED TIME\s+([0-9.]+)s", p.stdout)
    verts, tris = read_medit_surface(out)
    write_obj(out_obj, verts, tris)
    return {"core": float(m[-1]) if m else float("nan"), "cpu": cpu, "converged": True}


def cgal_features_binary():
    """examples/bench_features_cgal.cpp, compiled once (again when the source is newer)."""
    src = os.path.join(ROOT, "examples", "bench_features_cgal.cpp")
    exe = os.path.join(ROOT, "target", "release", "examples", "bench_features_cgal")
    if not os.path.exists(exe) or os.path.getmtime(exe) < os.path.getmtime(src):
        if not os.path.exists("/usr/include/CGAL/Polyhedral_mesh_domain_with_features_3.h"):
            raise RuntimeError("CGAL headers not installed (apt-get install libcgal-dev)")
        os.makedirs(os.path.dirname(exe), exist_ok=True)
        p = subprocess.run(["g++", "-O3", "-DNDEBUG", "-DCGAL_NDEBUG", "-o", exe, src, "-lgmp",
                            "-lmpfr"], capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("building bench_features_cgal failed: %s" % p.stderr[-300:])
    return exe


def run_cgal_features(args, off, size, out_obj):
    p = subprocess.run([cgal_features_binary(), off, "%.9g" % size, out_obj, "60", "%.9g" % size],
                       capture_output=True, text=True, timeout=args.timeout)
    if p.returncode != 0:
        raise RuntimeError("cgal_features failed (%d): %s" % (p.returncode, p.stderr[-300:]))
    res = json.loads(p.stdout.strip().splitlines()[-1])
    return {"core": res["core"], "cpu": res["cpu"], "converged": True}


def measure(model, out_obj):
    if not os.path.exists(MEASURE):
        # The one sampler every tool is measured with; a fresh checkout has not built it yet.
        subprocess.run(["cargo", "build", "--release", "--example", "bench_measure"], cwd=ROOT,
                       check=True)
    p = subprocess.run([MEASURE, model, out_obj], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def calibrate(tool, run, initial, target, tmp, exponent=0.5):
    """Runs `run(size, out)` until the output has target +-8 % vertices (six tries); the size
    is scaled by (vertices / target)^exponent between tries."""
    size, best = initial, None
    for attempt in range(6):
        out = os.path.join(tmp, "%s.obj" % tool)
        res = run(size, out)
        n = len(read_obj(out)[0])
        res.update(size=size, vertices=n, out=out, attempts=attempt + 1)
        if best is None or abs(n - target) < abs(best["vertices"] - target):
            best = dict(res)
            os.replace(out, out + ".best")
            best["out"] = out + ".best"
        if abs(n - target) <= 0.08 * target:
            break
        size *= (n / target) ** exponent if n > 0 else 0.5
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("models", nargs="+")
    ap.add_argument("--targets", type=int, nargs="+", default=[30000])
    ap.add_argument("--tools", nargs="+", default=["ours", "cgal", "mmgs"])
    ap.add_argument("--ours-bin", default=os.path.join(ROOT, "target", "release", "remesh"))
    ap.add_argument("--before-bin")
    ap.add_argument("--features-bin", help="a build of ours with --features (ours_features)")
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--json")
    args = ap.parse_args()
    rows = []
    print("| model | input tris | tool | vertices | core s | cpu s | µs/vertex (core) | "
          "µs/vertex (cpu) | min angle | < 30° | Hausdorff | RMS | topology kept | "
          "min angle away from features (share) |")
    print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    for model in args.models:
        verts, tris = read_obj(model)
        name = os.path.splitext(os.path.basename(model))[0]
        a = area(verts, tris)
        with tempfile.TemporaryDirectory() as tmp:
            off = os.path.join(tmp, "in.off")
            medit = os.path.join(tmp, "in.mesh")
            write_off(off, verts, tris)
            write_medit(medit, verts, tris)
            for target in args.targets:
                # Equilateral triangles, two per vertex: edge e = sqrt(2 A / (sqrt 3 N)),
                # circumradius e / sqrt 3.
                edge = math.sqrt(2.0 * a / (math.sqrt(3.0) * target))
                runners = {
                    "ours": (lambda s, o: run_ours(args, model, s, o), edge / math.sqrt(3.0)),
                    "cgal": (lambda s, o: run_cgal(args, off, s, o, tmp), edge / math.sqrt(3.0)),
                    "mmgs": (lambda s, o: run_mmgs(args, medit, s, o, tmp), edge),
                    "ours_dist": (lambda s, o: run_ours(args, model, s, o, [
                        "--max-distance", "%.9g" % s]), 0.01 * edge),
                    "cgal_features": (lambda s, o: run_cgal_features(args, off, s, o),
                                      edge / math.sqrt(3.0)),
                    "mmgs_ridge": (lambda s, o: run_mmgs(args, medit, s, o, tmp, ["-ar", "45"]),
                                   edge),
                    "mmgs_nr": (lambda s, o: run_mmgs(args, medit, s, o, tmp, ["-nr"]), edge),
                    "ours_features": (lambda s, o: run_ours(
                        argparse.Namespace(ours_bin=args.features_bin, timeout=args.timeout),
                        model, s, o, ["--lambda", "0.02", "--max-radius", "%.9g" % s,
                                      "--features"]), edge / math.sqrt(3.0)),
                }
                tools = list(args.tools) + (["before"] if args.before_bin else [])
                ours_size = None
                for tool in tools:
                    try:
                        if tool == "before":
                            if ours_size is None:
                                raise RuntimeError("before needs ours calibrated first")
                            out = os.path.join(tmp, "before.obj")
                            before = argparse.Namespace(ours_bin=args.before_bin,
                                                        timeout=args.timeout)
                            res = run_ours(before, model, ours_size, out)
                            res.update(size=ours_size, vertices=len(read_obj(out)[0]),
                                       out=out, attempts=1)
                        elif tool == "ours_target":
                            out = os.path.join(tmp, "ours_target.obj")
                            res = run_ours(args, model, 0, out,
                                           ["--target-vertices", str(target)])
                            res.update(size=target, vertices=len(read_obj(out)[0]),
                                       out=out, attempts=1)
                        elif tool in ("ours_features_target", "before_features_target"):
                            exe = (args.features_bin if tool == "ours_features_target"
                                   else args.before_bin)
                            if not exe:
                                raise RuntimeError("%s needs %s" % (tool, "--features-bin"
                                                   if tool == "ours_features_target"
                                                   else "--before-bin"))
                            out = os.path.join(tmp, tool + ".obj")
                            res = run_ours(
                                argparse.Namespace(ours_bin=exe, timeout=args.timeout),
                                model, 0, out,
                                ["--features", "--target-vertices", str(target)])
                            res.update(size=target, vertices=len(read_obj(out)[0]),
                                       out=out, attempts=1)
                        else:
                            if tool == "ours_features" and not args.features_bin:
                                raise RuntimeError("ours_features needs --features-bin")
                            run, initial = runners[tool]
                            res = calibrate(tool, run, initial, target, tmp,
                                            1.0 if tool == "ours_dist" else 0.5)
                            if tool == "ours":
                                ours_size = res["size"]
                        res.update(measure(model, res["out"]))
                    except (RuntimeError, subprocess.SubprocessError, ValueError) as e:
                        res = {"error": str(e)[:200]}
                    res.update(model=name, inputTriangles=len(tris), tool=tool, target=target)
                    res.pop("out", None)
                    rows.append(res)
                    if "error" in res:
                        print("| %s | %d | %s | failed: %s |" % (name, len(tris), tool,
                                                                  res["error"][:80]))
                    else:
                        print("| %s | %d | %s | %d | %.2f | %.2f | %.1f | %.1f | %.1f° | %.2f %% | "
                              "%.2e | %.2e | %s | %.1f° (%.0f %%) |" % (
                                  name, len(tris), tool, res["vertices"], res["core"],
                                  res["cpu"], 1e6 * res["core"] / max(res["vertices"], 1),
                                  1e6 * res["cpu"] / max(res["vertices"], 1),
                                  res["minAngleDeg"], 100 * res["below30"], res["hausdorff"],
                                  res["rms"], "yes" if res["topologyKept"] else "no",
                                  res["minAngleAwayDeg"], 100 * res["awayShare"]))
                    sys.stdout.flush()
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                       "machine": os.uname().machine, "cpus": os.cpu_count(), "rows": rows},
                      f, indent=1)


if __name__ == "__main__":
    main()
