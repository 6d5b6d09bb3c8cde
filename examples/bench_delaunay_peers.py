#!/usr/bin/env python3
"""Side-by-side Delaunay throughput: this crate's bench_delaunay (native release build) against
CGAL's C++ Delaunay_triangulation_3 (examples/bench_delaunay_cgal.cpp, built here with g++ -O3
when CGAL's headers are installed: Debian libcgal-dev), CGAL's Python bindings (pip `cgal`,
range insert with spatial sort) and scipy.spatial.Delaunay (Qhull), each on N uniform random
points in the unit cube, run in turns in one invocation so that they see the same machine load;
each figure is the best of R rounds (the machine is shared: the best run is the least disturbed).

    python3 examples/bench_delaunay_peers.py [N ...] [--rounds R]   (default: 100000 1000000, R 3)

Needs `cargo build --release --example bench_delaunay` first (CARGO_TARGET_DIR respected);
peers that are not installed are skipped (scipy runs once: it is slow). Prints a Markdown table.
"""
import json
import os
import random
import subprocess
import sys
import time


HERE = os.path.dirname(os.path.abspath(__file__))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(HERE, "..", "target"))


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    r = json.loads(out.strip().splitlines()[-1])
    if not r.get("valid", True):
        raise RuntimeError(f"{cmd[0]} built an invalid triangulation")
    return r["seconds"], r["finite_tetrahedra"], r.get("bytes_per_vertex")


def ours(n):
    return run_json([os.path.join(TARGET, "release", "examples", "bench_delaunay"), str(n)])


def cgal_cpp(n):
    exe = os.path.join(TARGET, "bench_delaunay_cgal")
    if not os.path.exists(exe):
        if not os.path.exists("/usr/include/CGAL/Delaunay_triangulation_3.h"):
            raise ImportError("CGAL headers not installed")
        src = os.path.join(HERE, "bench_delaunay_cgal.cpp")
        subprocess.run(["g++", "-O3", "-DNDEBUG", "-DCGAL_NDEBUG", "-o", exe, src, "-lgmp", "-lmpfr"], check=True)
    return run_json([exe, str(n)])


def points(n):
    rnd = random.Random(1)
    return [(rnd.random(), rnd.random(), rnd.random()) for _ in range(n)]


def cgal(n):
    from CGAL.CGAL_Kernel import Point_3
    from CGAL.CGAL_Triangulation_3 import Delaunay_triangulation_3

    pts = [Point_3(x, y, z) for x, y, z in points(n)]
    start = time.perf_counter()
    t = Delaunay_triangulation_3()
    t.insert(pts)
    return time.perf_counter() - start, t.number_of_finite_cells(), None


def scipy(n):
    import numpy as np
    from scipy.spatial import Delaunay

    pts = np.array(points(n))
    start = time.perf_counter()
    d = Delaunay(pts)
    return time.perf_counter() - start, len(d.simplices), None


def main():
    args = sys.argv[1:]
    rounds = 3
    if "--rounds" in args:
        i = args.index("--rounds")
        rounds = int(args[i + 1])
        del args[i : i + 2]
    sizes = [int(a) for a in args] or [100_000, 1_000_000]
    peers = [
        ("delaunay-remesh", ours, rounds),
        ("CGAL C++ (g++ -O3)", cgal_cpp, rounds),
        ("CGAL (Python)", cgal, rounds),
        ("scipy (Qhull)", scipy, 1),
    ]
    print(f"| points | implementation | seconds (best of runs) | points/s | finite tets | time vs ours |")
    print("|---:|---|---:|---:|---:|---:|")
    for n in sizes:
        best = {}
        for r in range(rounds):
            for name, f, times in peers:
                if r >= times or best.get(name, 0) is None:
                    continue
                try:
                    s, tets, _ = f(n)
                except ImportError:
                    best[name] = None
                    continue
                if name not in best or s < best[name][0]:
                    best[name] = (s, tets)
        base = best["delaunay-remesh"][0]
        for name, _, times in peers:
            if best.get(name):
                s, tets = best[name]
                runs = min(times, rounds)
                print(f"| {n} | {name} | {s:.2f} ({runs}) | {n / s:,.0f} | {tets} | {s / base:.2f}x |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
