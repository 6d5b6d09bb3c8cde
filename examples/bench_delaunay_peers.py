#!/usr/bin/env python3
"""Side-by-side Delaunay throughput: this crate's bench_delaunay (native release build) against
CGAL's Python bindings (pip `cgal`, Delaunay_triangulation_3, range insert with spatial sort) and
scipy.spatial.Delaunay (Qhull), each on N uniform random points in the unit cube, run one after
the other in one invocation so that they see the same machine load.

    python3 examples/bench_delaunay_peers.py [N ...]      (default: 100000 1000000)

Needs `cargo build --release --example bench_delaunay` first (CARGO_TARGET_DIR respected);
peers that are not installed are skipped. Prints one Markdown table.
"""
import json
import os
import random
import subprocess
import sys
import time


def ours(n):
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(os.path.dirname(__file__), "..", "target"))
    exe = os.path.join(target, "release", "examples", "bench_delaunay")
    out = subprocess.run([exe, str(n)], check=True, capture_output=True, text=True).stdout
    r = json.loads(out.strip().splitlines()[-1])
    return r["seconds"], r["finite_tetrahedra"], r["bytes_per_vertex"]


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
    sizes = [int(a) for a in sys.argv[1:]] or [100_000, 1_000_000]
    print("| points | implementation | seconds | points/s | finite tets | ratio to ours |")
    print("|---:|---|---:|---:|---:|---:|")
    for n in sizes:
        base = None
        for name, f in [("delaunay-remesh", ours), ("CGAL (Python)", cgal), ("scipy (Qhull)", scipy)]:
            try:
                s, tets, _ = f(n)
            except ImportError:
                continue
            base = base or s
            print(f"| {n} | {name} | {s:.2f} | {n / s:,.0f} | {tets} | {s / base:.2f}x time |")
            sys.stdout.flush()


if __name__ == "__main__":
    main()
