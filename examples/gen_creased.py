#!/usr/bin/env python3
"""Creased test models for the peer benchmark (issue 14): CAD-like solids made by CSG, closed,
oriented, manifold, with sharp creases; every dimension drawn from a seed, so no one tunes for
one shape.

usage: python3 examples/gen_creased.py KIND OUT.obj [--seed N] [--size S] [--segments K]

KIND:
  bracket  a plate with a cylindrical boss on top and three through holes (one of them through
           the boss), 90-degree creases along the plate's edges and every circular rim;
  gear     a spur gear, 24 trapezoidal teeth (count set by --teeth), a bore with a keyway;
           creases at every tooth tip and root and around the faces;
  tee      two cylinders of unequal radii crossing at a right angle, axes offset: a crease
           curve that is not planar, whose dihedral angle varies along it (parts of it fall
           below a 60-degree feature angle), plus the four 90-degree cap rims;
  block    a box with filleted vertical edges (smooth quarter cylinders) and sharp top and
           bottom rims, with a blind cylindrical pocket in its top: creases next to smooth
           curved patches.

Every model is scaled so that its bounding box's longest side is --size (default 100) and then
moved by a seeded offset, so coordinates are not round numbers. Circles have --segments facets
(default 96: a 3.75-degree turn between neighbouring facets, far below any feature angle).
Built with manifold3d (PyPI: `pip install manifold3d`, for the benchmark only), whose Boolean
operations return a closed oriented 2-manifold. Nothing here is written to the repository: write
the models to /tmp.
"""
import argparse
import math
import random
import sys


def _manifold():
    try:
        import manifold3d
    except ImportError:
        sys.exit("gen_creased.py needs manifold3d (pip install manifold3d)")
    return manifold3d


def cylinder(m, height, radius, segments):
    return m.Manifold.cylinder(height, radius, radius, segments)


def bracket(m, rng, segments):
    length = rng.uniform(80, 120)
    width = rng.uniform(40, 60)
    thick = rng.uniform(6, 12)
    plate = m.Manifold.cube([length, width, thick])
    # The boss sits over the plate's first third, its height a few plate thicknesses.
    bx, by = rng.uniform(0.22, 0.32) * length, rng.uniform(0.4, 0.6) * width
    br = rng.uniform(0.18, 0.24) * width
    bh = rng.uniform(1.5, 3.0) * thick
    boss = cylinder(m, bh, br, segments).translate([bx, by, thick - 0.5])
    solid = plate + boss
    # Three through holes: one through the boss, two in the plate's free part.
    holes = [(bx, by, rng.uniform(0.4, 0.6) * br)]
    for fx in (rng.uniform(0.6, 0.7), rng.uniform(0.82, 0.9)):
        fy = rng.uniform(0.3, 0.7)
        holes.append((fx * length, fy * width, rng.uniform(0.08, 0.14) * width))
    for hx, hy, hr in holes:
        solid = solid - cylinder(m, 4 * (thick + bh), hr, segments).translate(
            [hx, hy, -(thick + bh)])
    return solid


def gear(m, rng, segments, teeth):
    tip = rng.uniform(45, 55)
    depth = rng.uniform(0.08, 0.12) * tip
    root = tip - depth
    thick = rng.uniform(0.2, 0.35) * tip
    # Trapezoidal teeth: at the root a tooth spans `root_share` of its pitch, at the tip less.
    root_share = rng.uniform(0.5, 0.6)
    tip_share = rng.uniform(0.28, 0.38) * root_share / 0.55
    pitch = 2 * math.pi / teeth
    ring = []
    per_gap = max(2, segments // teeth // 2)
    for t in range(teeth):
        a0 = t * pitch
        r0 = a0 - 0.5 * root_share * pitch
        ring.append((root * math.cos(r0), root * math.sin(r0)))
        for a in (a0 - 0.5 * tip_share * pitch, a0 + 0.5 * tip_share * pitch):
            ring.append((tip * math.cos(a), tip * math.sin(a)))
        r1 = a0 + 0.5 * root_share * pitch
        # The root between teeth follows the root circle.
        gap = pitch * (1 - root_share)
        for k in range(per_gap + 1):
            a = r1 + gap * k / per_gap
            ring.append((root * math.cos(a), root * math.sin(a)))
        ring.pop()  # the next tooth starts at the gap's end
    body = m.CrossSection([ring]).extrude(thick)
    bore = rng.uniform(0.18, 0.26) * tip
    key = m.Manifold.cube([0.5 * bore, 0.4 * bore, 4 * thick]).translate(
        [0.7 * bore, -0.2 * bore, -thick])
    cut = cylinder(m, 4 * thick, bore, segments).translate([0, 0, -thick]) + key
    return (body - cut).rotate([0, 0, rng.uniform(0, 360 / teeth)])


def tee(m, rng, segments):
    r1 = rng.uniform(18, 22)
    r2 = rng.uniform(0.55, 0.8) * r1
    l1 = rng.uniform(5, 7) * r1
    l2 = rng.uniform(2.5, 3.5) * r1
    main = cylinder(m, l1, r1, segments).rotate([0, 90, 0]).translate([-0.5 * l1, 0, 0])
    off = rng.uniform(0.1, 0.3) * (r1 - r2)
    branch = cylinder(m, l2, r2, segments).rotate([-90, 0, 0]).translate(
        [rng.uniform(-0.2, 0.2) * l1, 0, off])
    return main + branch


def block(m, rng, segments):
    length, width = rng.uniform(80, 110), rng.uniform(50, 70)
    height = rng.uniform(25, 40)
    fillet = rng.uniform(0.12, 0.2) * width
    quarter = max(4, segments // 4)
    corners = [(length - fillet, width - fillet, 0), (fillet, width - fillet, 90),
               (fillet, fillet, 180), (length - fillet, fillet, 270)]
    ring = []
    for cx, cy, start in corners:
        for k in range(quarter + 1):
            a = math.radians(start + 90.0 * k / quarter)
            ring.append((cx + fillet * math.cos(a), cy + fillet * math.sin(a)))
    body = m.CrossSection([ring]).extrude(height)
    pr = rng.uniform(0.18, 0.26) * width
    pocket = cylinder(m, height, pr, segments).translate(
        [rng.uniform(0.35, 0.65) * length, rng.uniform(0.4, 0.6) * width,
         height * rng.uniform(0.35, 0.6)])
    return body - pocket


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("kind", choices=["bracket", "gear", "tee", "block"])
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--size", type=float, default=100.0)
    ap.add_argument("--segments", type=int, default=96)
    ap.add_argument("--teeth", type=int, default=24)
    args = ap.parse_args()
    m = _manifold()
    rng = random.Random(args.seed)
    if args.kind == "bracket":
        solid = bracket(m, rng, args.segments)
    elif args.kind == "gear":
        solid = gear(m, rng, args.segments, args.teeth)
    elif args.kind == "tee":
        solid = tee(m, rng, args.segments)
    else:
        solid = block(m, rng, args.segments)
    lo, hi = solid.bounding_box()[:3], solid.bounding_box()[3:]
    scale = args.size / max(h - l for l, h in zip(lo, hi))
    offset = [rng.uniform(-0.5, 0.5) * args.size for _ in range(3)]
    solid = solid.translate([-l for l in lo]).scale([scale] * 3).translate(offset)
    if solid.status() != m.Error.NoError or solid.genus() < 0:
        sys.exit("CSG failed: %s" % solid.status())
    mesh = solid.to_mesh64()
    verts, tris = mesh.vert_properties, mesh.tri_verts
    with open(args.out, "w") as f:
        f.write("# gen_creased.py %s --seed %d --size %g --segments %d (genus %d)\n"
                % (args.kind, args.seed, args.size, args.segments, solid.genus()))
        f.writelines("v %.17g %.17g %.17g\n" % (v[0], v[1], v[2]) for v in verts)
        f.writelines("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1) for t in tris)
    print("%s: %d vertices, %d triangles, genus %d" % (args.out, len(verts), len(tris),
                                                      solid.genus()))


if __name__ == "__main__":
    main()
