"""Independent readers for `boil export` output (Python standard library only).

Usage: check_export.py DIR FRAMES NX NZ WIDTH LENGTH DEPTH FPS

NX x NZ is a box's vertex grid; NZ = 0 means a round pot's disc of NX rings
(1 + 3 NX (NX + 1) vertices, 6 NX^2 triangles, inside the circle of
diameter WIDTH).

Parses every OBJ, binary PLY (surface and bubble points) and the USDA layer
without using boil's own code, and checks counts, frame numbers, bounds and
that the formats agree with each other. Exits non-zero with a message on the
first failure; prints a one-line summary otherwise.
"""

import json
import math
import os
import re
import struct
import sys


def fail(msg):
    print(f"check_export: {msg}", file=sys.stderr)
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def read_obj(path):
    v, vn, f = [], [], []
    with open(path) as fh:
        for line in fh:
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            if parts[0] == "v":
                v.append(tuple(map(float, parts[1:4])))
            elif parts[0] == "vn":
                vn.append(tuple(map(float, parts[1:4])))
            elif parts[0] == "f":
                corners = [p.split("//") for p in parts[1:]]
                check(all(len(c) == 2 and c[0] == c[1] for c in corners), f"{path}: face {line!r} is not v//vn")
                f.append(tuple(int(c[0]) for c in corners))
    return v, vn, f


PLY_TYPES = {"float": "f", "uchar": "B", "int": "i", "uint": "I", "char": "b", "short": "h", "ushort": "H", "double": "d"}


def read_ply(path):
    """Returns {element: [row tuples]} with list properties as tuples."""
    with open(path, "rb") as fh:
        data = fh.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    check(header[0] == "ply" and header[1] == "format binary_little_endian 1.0", f"{path}: not binary LE PLY")
    elements = []
    for line in header[2:]:
        p = line.split()
        if p[0] == "element":
            elements.append((p[1], int(p[2]), []))
        elif p[0] == "property":
            elements[-1][2].append(p[1:])
    out, pos = {}, end
    for name, count, props in elements:
        rows = []
        for _ in range(count):
            row = []
            for prop in props:
                if prop[0] == "list":
                    n = struct.unpack_from("<" + PLY_TYPES[prop[1]], data, pos)[0]
                    pos += struct.calcsize(PLY_TYPES[prop[1]])
                    fmt = "<%d%s" % (n, PLY_TYPES[prop[2]])
                    row.append(struct.unpack_from(fmt, data, pos))
                    pos += struct.calcsize(fmt)
                else:
                    fmt = "<" + PLY_TYPES[prop[0]]
                    row.append(struct.unpack_from(fmt, data, pos)[0])
                    pos += struct.calcsize(fmt)
            rows.append(tuple(row))
        out[name] = (rows, [p[-1] for p in props])
    check(pos == len(data), f"{path}: {len(data) - pos} bytes after the last element")
    return out


def read_usda_samples(text, decl):
    """The time samples of attribute `decl` (e.g. 'point3f[] points') in the
    prim block that follows `prim`, as {time: raw value text}."""
    start = text.index(decl + ".timeSamples = {")
    body_start = text.index("{", start) + 1
    body_end = text.index("\n        }", body_start)
    samples = {}
    for line in text[body_start:body_end].strip().splitlines():
        t, _, value = line.strip().partition(": ")
        samples[float(t)] = value.rstrip(",")
    return samples


def tuples(value):
    return [tuple(map(float, m)) for m in re.findall(r"\(([^,()]+), ([^,()]+), ([^,()]+)\)", value)]


def numbers(value):
    inner = value.strip()[1:-1].strip()
    return [float(x) for x in inner.split(",")] if inner else []


def main():
    d, frames, nx, nz = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    width, length, depth, fps = map(float, sys.argv[5:9])
    manifest = json.load(open(os.path.join(d, "export.json")))
    check(manifest["frames"] == frames, f"export.json frames {manifest['frames']} != {frames}")
    round_pot = nz == 0
    if round_pot:
        nverts, ntris = 1 + 3 * nx * (nx + 1), 6 * nx * nx
        surface = manifest["surface"]
        check(surface["shape"] == "disc" and surface["rings"] == nx, f"export.json surface {surface}, want a disc of {nx} rings")
        check(manifest["container"]["shape"] == "round", f"export.json container {manifest['container']}")
    else:
        nverts, ntris = nx * nz, 2 * (nx - 1) * (nz - 1)

    def in_pot(p, what):
        check(0 <= p[0] <= width and 0 <= p[2] <= length, f"{what}: {p} outside the pot")
        if round_pot:
            r = math.hypot(p[0] - width / 2, p[2] - length / 2)
            check(r <= width / 2 * (1 + 1e-5), f"{what}: {p} outside the round pot ({r} m from its axis)")

    bubble_counts = []
    for k in range(frames):
        obj = os.path.join(d, "obj", f"surface_{k:06d}.obj")
        v, vn, f = read_obj(obj)
        check(len(v) == nverts and len(vn) == nverts, f"{obj}: {len(v)} v / {len(vn)} vn, want {nverts}")
        check(len(f) == ntris, f"{obj}: {len(f)} faces, want {ntris}")
        check(min(min(t) for t in f) == 1 and max(max(t) for t in f) == nverts, f"{obj}: face indices out of range")
        for p in v:
            in_pot(p, obj)
            check(abs(p[1] - depth) < 0.03, f"{obj}: surface height {p[1]} far from the water depth {depth}")
        for n in vn:
            check(abs(math.sqrt(sum(c * c for c in n)) - 1) < 1e-4 and n[1] > 0, f"{obj}: bad normal {n}")

        ply = read_ply(os.path.join(d, "ply", f"surface_{k:06d}.ply"))
        rows, names = ply["vertex"]
        check(names == ["x", "y", "z", "nx", "ny", "nz"], f"surface PLY properties {names}")
        check(len(rows) == nverts and len(ply["face"][0]) == ntris, "surface PLY counts")
        for a, b in zip(rows, v):
            check(all(abs(a[i] - b[i]) < 1e-6 for i in range(3)), f"frame {k}: PLY and OBJ vertices differ: {a} {b}")
        check(all(len(r[0]) == 3 and max(r[0]) < nverts for r in ply["face"][0]), "PLY faces")

        pts = read_ply(os.path.join(d, "points", f"bubbles_{k:06d}.ply"))
        rows, names = pts["vertex"]
        check(names == ["x", "y", "z", "radius", "phase", "size", "id"], f"points PLY properties {names}")
        for r in rows:
            in_pot(r, f"bubble in frame {k}")
            check(0 <= r[1] < depth and 0 < r[3] < 0.05 and r[4] in (0, 1) and r[5] >= 1, f"bad bubble {r}")
            if r[4] == 0:
                check(r[1] == 0.0, f"attached bubble off the floor: {r}")
        bubble_counts.append(len(rows))

    text = open(os.path.join(d, "boil.usda")).read()
    check(text.startswith("#usda 1.0"), "USDA header")
    check(re.search(r"upAxis = \"Y\"", text) and re.search(r"metersPerUnit = 1\b", text), "USDA units")
    tcps = float(re.search(r"timeCodesPerSecond = ([0-9.]+)", text).group(1))
    check(abs(tcps - fps) < 1e-9, f"timeCodesPerSecond {tcps} != {fps}")
    check(int(re.search(r"endTimeCode = (\d+)", text).group(1)) == frames - 1, "endTimeCode")
    counts = numbers(re.search(r"int\[\] faceVertexCounts = (\[[^\]]*\])", text).group(1))
    indices = numbers(re.search(r"int\[\] faceVertexIndices = (\[[^\]]*\])", text).group(1))
    check(len(counts) == ntris and set(counts) == {3} and len(indices) == 3 * ntris, "USDA topology")
    check(max(indices) == nverts - 1, "USDA indices range")
    mesh_pts = read_usda_samples(text, "point3f[] points")
    check(sorted(mesh_pts) == [float(k) for k in range(frames)], f"mesh samples at {sorted(mesh_pts)}")
    first_obj = read_obj(os.path.join(d, "obj", "surface_000000.obj"))[0]
    usd0 = tuples(mesh_pts[0.0])
    check(len(usd0) == nverts, f"USDA mesh points per sample {len(usd0)}")
    check(all(abs(a[i] - b[i]) < 1e-6 for a, b in zip(usd0, first_obj) for i in range(3)), "USDA and OBJ differ")
    bubble_part = text[text.index('def Points "Bubbles"'):]
    b_pts = read_usda_samples(bubble_part, "point3f[] points")
    widths = read_usda_samples(bubble_part, "float[] widths")
    ids = read_usda_samples(bubble_part, "int64[] ids")
    phase = read_usda_samples(bubble_part, "int[] primvars:phase")
    for k in range(frames):
        n = len(tuples(b_pts[float(k)]))
        check(n == bubble_counts[k], f"frame {k}: USDA has {n} bubbles, PLY {bubble_counts[k]}")
        check(len(numbers(widths[float(k)])) == n and len(numbers(ids[float(k)])) == n, f"frame {k}: widths/ids")
        check(len(numbers(phase[float(k)])) == n, f"frame {k}: phase")
        check(all(w > 0 for w in numbers(widths[float(k)])), f"frame {k}: non-positive width")
    print(f"check_export: {frames} frames, {nverts} vertices, bubbles per frame {bubble_counts}: ok")


if __name__ == "__main__":
    main()
