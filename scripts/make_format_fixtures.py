#!/usr/bin/env python3
"""Writes the small fixtures of tests/data/formats/: one closed torus (10 x 6 quads, genus 1,
60 vertices, 60 quads = 120 triangles) in every format variant the readers take, and a few
broken files. Deterministic; run from the repository root:

    python3 scripts/make_format_fixtures.py

Positions are rounded to float32 so that every format (STL stores float32) holds exactly the
same numbers; text formats print them in Python's shortest round-trip form.
"""
import base64
import json
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "formats")
NU, NV, R, RR = 10, 6, 1.0, 0.4


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def torus():
    pos = []
    for i in range(NU):
        u = 2 * math.pi * i / NU
        for j in range(NV):
            v = 2 * math.pi * j / NV
            pos.append(tuple(f32(c) for c in (
                (R + RR * math.cos(v)) * math.cos(u),
                (R + RR * math.cos(v)) * math.sin(u),
                RR * math.sin(v),
            )))
    quads = []
    for i in range(NU):
        for j in range(NV):
            a = i * NV + j
            b = ((i + 1) % NU) * NV + j
            c = ((i + 1) % NU) * NV + (j + 1) % NV
            d = i * NV + (j + 1) % NV
            quads.append((a, b, c, d))  # outward
    return pos, quads


def triangles(quads):
    return [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]


def num(x):
    return repr(float(x))


def write(name, data):
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def normal(p, t):
    a, b, c = (p[i] for i in t)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / length for x in n]


def stl_binary(p, tris, header=b"solid torus (binary, despite the word solid)"):
    out = header.ljust(80, b" ") + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", *normal(p, t))
        for i in t:
            out += struct.pack("<3f", *p[i])
        out += b"\0\0"
    return out


def stl_ascii(p, tris):
    lines = ["solid torus"]
    for t in tris:
        lines.append("  facet normal %s" % " ".join("%.4g" % x for x in normal(p, t)))
        lines.append("    outer loop")
        for i in t:
            lines.append("      vertex " + " ".join(num(c) for c in p[i]))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid torus")
    return "\n".join(lines) + "\n"


def ply_ascii(p, quads):
    head = ["ply", "format ascii 1.0", "comment torus with normals (ignored)",
            "element vertex %d" % len(p), "property float x", "property float y",
            "property float z", "property float nx", "property float ny", "property float nz",
            "element face %d" % len(quads), "property list uchar int vertex_indices",
            "end_header"]
    body = ["%s 0 0 1" % " ".join(num(c) for c in v) for v in p]
    body += ["4 " + " ".join(map(str, q)) for q in quads]
    return "\r\n".join(head + body) + "\r\n"  # CRLF on purpose


def ply_binary(p, quads, big):
    e = ">" if big else "<"
    if big:
        head = ("ply\nformat binary_big_endian 1.0\nelement vertex %d\nproperty double x\n"
                "property double y\nproperty double z\nelement face %d\n"
                "property list uchar uint vertex_indices\nelement edge 1\n"
                "property int vertex1\nproperty int vertex2\nend_header\n") % (len(p), len(quads))
        body = b"".join(struct.pack(e + "3d", *v) for v in p)
        body += b"".join(struct.pack(e + "B4I", 4, *q) for q in quads)
        body += struct.pack(e + "2i", 0, 1)
    else:
        head = ("ply\nformat binary_little_endian 1.0\ncomment colours and flags are ignored\n"
                "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                "element face %d\nproperty uchar flags\nproperty list uchar int vertex_indices\n"
                "end_header\n") % (len(p), len(quads))
        body = b"".join(struct.pack(e + "3f3B", *v, 200, 100, 50) for v in p)
        body += b"".join(struct.pack(e + "BB4i", 7, 4, *q) for q in quads)
    return head.encode() + body


def off(p, quads, colour):
    lines = ["COFF" if colour else "OFF", "# torus", "%d %d 0" % (len(p), len(quads))]
    for v in p:
        lines.append(" ".join(num(c) for c in v) + (" 0.8 0.4 0.2 1" if colour else ""))
    for q in quads:
        lines.append("4 " + " ".join(map(str, q)) + (" 255 0 0" if colour else ""))
    return "\n".join(lines) + "\n"


def gltf_parts(p, tris):
    """The binary buffer (positions f32, then indices u16, 4-byte aligned) and the JSON."""
    positions = b"".join(struct.pack("<3f", *v) for v in p)
    indices = b"".join(struct.pack("<3H", *t) for t in tris)
    indices += b"\0" * (-len(indices) % 4)
    points = struct.pack("<H", 0) + b"\0\0"
    buf = positions + indices + points
    lo = [min(v[k] for v in p) for k in range(3)]
    hi = [max(v[k] for v in p) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "scripts/make_format_fixtures.py"},
        "buffers": [{"byteLength": len(buf)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": 6 * len(tris),
             "target": 34963},
            {"buffer": 0, "byteOffset": len(positions) + len(indices), "byteLength": 2},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(p), "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5123, "count": 3 * len(tris), "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5123, "count": 1, "type": "SCALAR"},
        ],
        "meshes": [{"primitives": [
            {"attributes": {"POSITION": 0}, "indices": 1},
            {"attributes": {"POSITION": 0}, "indices": 2, "mode": 0},  # a point: skipped
        ]}],
        "scene": 0,
        "scenes": [{"nodes": [0]}],
    }
    return buf, doc


def gltf(p, tris):
    buf, doc = gltf_parts(p, tris)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(buf).decode()
    # Root: translate and scale; child: a quarter turn about z, with the mesh.
    doc["nodes"] = [
        {"name": "root", "translation": [10.0, 0.0, -2.0], "scale": [2.0, 2.0, 2.0], "children": [1]},
        {"name": "torus", "rotation": [0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)], "mesh": 0},
    ]
    return json.dumps(doc, indent=1)


def glb(p, tris):
    buf, doc = gltf_parts(p, tris)
    # A mirroring matrix (x -> -x, column-major): the reader must flip the triangles.
    doc["nodes"] = [{"name": "mirrored", "mesh": 0,
                     "matrix": [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}]
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(buf), 0x004E4942) + buf
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def main():
    os.makedirs(OUT, exist_ok=True)
    p, quads = torus()
    tris = triangles(quads)
    obj = "# torus 10 x 6 quads, float32 positions\n"
    obj += "".join("v %s\n" % " ".join(num(c) for c in v) for v in p)
    obj += "".join("f %s\n" % " ".join(str(i + 1) for i in q) for q in quads)
    write("torus.obj", obj)
    write("torus_binary.stl", stl_binary(p, tris))
    write("torus_ascii.stl", stl_ascii(p, tris))
    write("torus_ascii.ply", ply_ascii(p, quads))
    write("torus_le.ply", ply_binary(p, quads, big=False))
    write("torus_be.ply", ply_binary(p, quads, big=True))
    write("torus.off", off(p, quads, colour=False))
    write("torus_colour.off", off(p, quads, colour=True))
    write("torus_nodes.gltf", gltf(p, tris))
    write("torus_mirrored.glb", glb(p, tris))
    # Broken files.
    whole = stl_binary(p, tris[:12], header=b"binary torus piece")
    write("broken_truncated.stl", whole[: 84 + 50 * 10 + 20])  # ends inside triangle 11
    write("broken_format.ply", ply_ascii(p, quads[:4]).replace("format ascii 1.0", "format text 1.0"))
    lines = off(p, quads, colour=False).splitlines()
    write("broken_count.off", "\n".join(lines[:-5]) + "\n")  # 5 faces missing
    good_glb = glb(p, tris[:4])
    write("broken_magic.glb", b"gLTF" + good_glb[4:])
    _, doc = gltf_parts(p, tris)
    doc["buffers"][0]["uri"] = "torus.bin"
    doc["nodes"] = [{"mesh": 0}]
    write("broken_external.gltf", json.dumps(doc, indent=1))


if __name__ == "__main__":
    main()
