#!/usr/bin/env python3
"""Reference check: pymesh's exact 2D booleans against pyclipper (Clipper 6.4.2, PyMesh's 2D
engine).

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_planar.py [--pymesh PATH] [--corpus DIR] [-v]

Cases, each under union, intersection, difference and xor:
  - corpus planar_2d/clipper_input_1.ply with clipper_input_2.ply (PyMesh's Clipper test),
    and polygon_2d.obj with clipper_input_2.ply: every face is a path, non-zero fill;
  - generated: two rotated squares with crossings that are not doubles; a self-intersecting
    15-point star against a circle (non-zero and even-odd); a square with a square hole
    against a triangle (even-odd); two random self-intersecting 200-gons (non-zero, even-odd).
Generated polygons are written as .wire loops (one loop per polygon, in order).

pyclipper's XOR is taken as (A − B) + (B − A) (see clipper_area). pyclipper works on integers: coordinates are scaled by 2^s with the largest magnitude at
about 2^50 (Clipper 6 takes up to 2^62 with 128-bit products), so its rounding is ~1e-15 of
the size. pymesh's area (its report) must be within 1e-12 relative of pyclipper's (of the
operands' area when the result is empty), and pymesh's triangulated output must have the
same area. Prints a table and exactly `planar: N passed, M failed, K skipped`; with no
pyclipper or no pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_boolean import find_pymesh  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))
REL = 1e-12
OPS = ("union", "intersection", "difference", "symmetric-difference")


def read_ascii_ply_faces(path):
    """(points, faces) of an ASCII PLY with x, y[, z] and a face list."""
    with open(path) as fh:
        lines = fh.read().split("\n")
    i, nv, nf = 0, 0, 0
    while lines[i].strip() != "end_header":
        w = lines[i].split()
        if w[:2] == ["element", "vertex"]:
            nv = int(w[2])
        if w[:2] == ["element", "face"]:
            nf = int(w[2])
        i += 1
    i += 1
    pts = [tuple(float(x) for x in lines[i + k].split()[:2]) for k in range(nv)]
    faces = []
    for k in range(nf):
        w = lines[i + nv + k].split()
        faces.append([int(x) for x in w[1:1 + int(w[0])]])
    return pts, faces


def read_obj_faces(path):
    pts, faces = [], []
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                pts.append((float(w[1]), float(w[2])))
            elif w[0] == "f":
                faces.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    return pts, faces


def write_wire(path, polys):
    with open(path, "w") as fh:
        for poly in polys:
            for x, y in poly:
                fh.write("v %r %r\n" % (x, y))
        base = 1
        for poly in polys:
            n = len(poly)
            for i in range(n):
                fh.write("l %d %d\n" % (base + i, base + (i + 1) % n))
            base += n


def clipper_area(subj, clip, op, fill):
    """pyclipper's area of `subj op clip`. XOR is taken as (A − B) + (B − A): Clipper 6's
    CT_XOR decides each edge by its own operand's fill only, which is wrong where an operand
    overlaps itself (clipper_input_1's triangles do): there its XOR disagrees with its own
    union − intersection (2.727 against 2.539)."""
    if op == "symmetric-difference":
        d1, scale = clipper_area(subj, clip, "difference", fill)
        d2, _ = clipper_area(clip, subj, "difference", fill)
        return d1 + d2, scale
    import pyclipper as pc
    allpts = [p for poly in subj + clip for p in poly]
    m = max(max(abs(x), abs(y)) for x, y in allpts) or 1.0
    s = 2.0 ** (50 - math.ceil(math.log2(m)))
    scale = lambda poly: [(int(round(x * s)), int(round(y * s))) for x, y in poly]  # noqa: E731
    c = pc.Pyclipper()
    for poly in subj:
        if len(poly) >= 3:
            c.AddPath(scale(poly), pc.PT_SUBJECT, True)
    for poly in clip:
        if len(poly) >= 3:
            c.AddPath(scale(poly), pc.PT_CLIP, True)
    ct = {"union": pc.CT_UNION, "intersection": pc.CT_INTERSECTION, "difference": pc.CT_DIFFERENCE,
          "symmetric-difference": pc.CT_XOR}[op]
    ft = {"non-zero": pc.PFT_NONZERO, "even-odd": pc.PFT_EVENODD}[fill]
    sol = c.Execute(ct, ft, ft)
    return sum(pc.Area(p) for p in sol) / (s * s), sum(abs(poly_area(p)) for p in subj + clip)


def poly_area(p):
    return sum(p[i][0] * p[(i + 1) % len(p)][1] - p[(i + 1) % len(p)][0] * p[i][1]
               for i in range(len(p))) / 2.0


def tri_area(path):
    """Area of pymesh's 2D triangle PLY output (binary little endian, double x y)."""
    import numpy as np
    with open(path, "rb") as fh:
        head = []
        while True:
            line = fh.readline()
            head.append(line)
            if line.strip() == b"end_header":
                break
        nv = nf = 0
        props = []
        for line in head:
            w = line.split()
            if w[:2] == [b"element", b"vertex"]:
                nv = int(w[2])
            elif w[:2] == [b"element", b"face"]:
                nf = int(w[2])
            elif w[:1] == [b"property"] and nf == 0:
                props.append(w[2])
        data = fh.read()
    V = np.frombuffer(data, dtype="<f8", count=nv * len(props)).reshape(nv, len(props))[:, :2]
    rec = np.frombuffer(data, dtype=[("n", "u1"), ("i", "<i4", (3,))], count=nf, offset=nv * len(props) * 8)
    F = rec["i"]
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float((((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]) / 2).sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pymesh")
    ap.add_argument("--corpus", default=os.environ.get("PYMESH_CORPUS",
                                                       os.path.join(REPO, "..", "shared", "corpus")))
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import pyclipper  # noqa: F401
    except ImportError as e:
        print("skipped: %s" % e)
        return 0
    exe = find_pymesh(args.pymesh)
    if not exe:
        print("skipped: no pymesh binary")
        return 0
    tmp = tempfile.mkdtemp(prefix="pymesh-planar-")
    cases, skipped = [], 0
    d = os.path.join(args.corpus, "planar_2d")
    c1, c2, pg = (os.path.join(d, n) for n in ("clipper_input_1.ply", "clipper_input_2.ply", "polygon_2d.obj"))
    if all(os.path.isfile(f) for f in (c1, c2, pg)):
        p1, f1 = read_ascii_ply_faces(c1)
        p2, f2 = read_ascii_ply_faces(c2)
        p3, f3 = read_obj_faces(pg)
        polys = lambda p, f: [[p[i] for i in face] for face in f]  # noqa: E731
        cases.append(("clipper_input_1/2", c1, c2, polys(p1, f1), polys(p2, f2), "non-zero"))
        cases.append(("polygon_2d/clipper_input_2", pg, c2, polys(p3, f3), polys(p2, f2), "non-zero"))
    else:
        print("corpus cases: skipped (no corpus at %s)" % d)
        skipped += 1

    def gen(name, a, b, fill):
        tag = "".join(ch if ch.isalnum() else "_" for ch in name)
        pa, pb = os.path.join(tmp, tag + "_a.wire"), os.path.join(tmp, tag + "_b.wire")
        write_wire(pa, a)
        write_wire(pb, b)
        cases.append((name, pa, pb, a, b, fill))

    sq = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    t, (s, c) = 0.1234567890123, (math.sin(0.3), math.cos(0.3))
    gen("rotated squares", [sq], [[(t + c * x - s * y, t + s * x + c * y) for x, y in sq]], "non-zero")
    star = [(math.cos(2 * math.pi * 7 * i / 15), math.sin(2 * math.pi * 7 * i / 15)) for i in range(15)]
    circle = [(0.3 + 0.6 * math.cos(2 * math.pi * i / 64), 0.1 + 0.6 * math.sin(2 * math.pi * i / 64)) for i in range(64)]
    for fill in ("non-zero", "even-odd"):
        gen("star/circle " + fill, [star], [circle], fill)
    holed = [[(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)], [(1.0, 1.0), (3.0, 1.0), (3.0, 3.0), (1.0, 3.0)]]
    gen("holed square/triangle", holed, [[(-1.0, 2.0), (5.0, 1.5), (2.0, 4.5)]], "even-odd")
    rnd = random.Random(7)
    ra = [[(rnd.uniform(-1, 1), rnd.uniform(-1, 1)) for _ in range(200)]]
    rb = [[(rnd.uniform(-1, 1) + 0.2, rnd.uniform(-1, 1)) for _ in range(200)]]
    for fill in ("non-zero", "even-odd"):
        gen("random 200-gons " + fill, ra, rb, fill)

    rows, passed, failed = [], 0, 0
    for name, fa, fb, pa, pb, fill in cases:
        for op in OPS:
            problems = []
            out = os.path.join(tmp, "out.ply")
            p = subprocess.run([exe, "boolean", fa, fb, "--op", op, "--fill-rule", fill, "-o", out,
                                "--report", "-"], capture_output=True, text=True)
            if p.returncode != 0:
                problems.append("pymesh: %s" % p.stderr.strip())
                ours = float("nan")
                ref = tri = float("nan")
            else:
                rep = json.loads(p.stdout)
                ours = rep["area"]
                ref, scale = clipper_area(pa, pb, op, fill)
                rel = abs(ours - ref) / (abs(ref) if ref else scale)
                if rel > REL:
                    problems.append("area %.17g vs pyclipper %.17g (rel %.1e)" % (ours, ref, rel))
                tri = tri_area(out)
                if abs(tri - ours) > REL * max(abs(ours), scale * 1e-3):
                    problems.append("triangulation area %.17g vs contours %.17g" % (tri, ours))
            rows.append((name, op, fill, "%.15g" % ours, "%.15g" % ref,
                         "ok" if not problems else "; ".join(problems)))
            if problems:
                failed += 1
            else:
                passed += 1
    head = ("case", "op", "fill", "pymesh area", "pyclipper area", "result")
    widths = [max(len(str(r[i])) for r in rows + [head]) for i in range(len(head))]
    for r in [head] + rows:
        print("  ".join(str(x).ljust(w) for x, w in zip(r, widths)))
    print("planar: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
