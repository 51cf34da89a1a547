#!/usr/bin/env python3
"""Reference check: pymesh triangulate against scipy.spatial.Voronoi/Delaunay (qhull) and the
`triangle` package (Shewchuk's Triangle, PyMesh's engine).

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_triangle.py [--pymesh PATH] [--corpus DIR] [-v]

Cases:
  - Voronoi of random point sets (200, 2000 points): pymesh's voronoi_vertices must match
    scipy.spatial.Voronoi's vertices within 1e-12 (as sets, nearest match), and the finite
    Voronoi edges (pairs of vertices) must be the same set; the number of infinite rays equals
    scipy's ridges with a -1.
  - Delaunay of the same points: same number of triangles as scipy.spatial.Delaunay and as
    triangle.delaunay (random points have no cocircular quadruples).
  - Quality meshes (corpus A.poly and square_circle_hole.poly, a generated disk with a hole)
    at 20 and 30 degrees with an area bound: both pymesh and Triangle ('pq<angle>a<area>')
    must conform to every segment and reach the angle; pymesh's minimum angle is reported
    beside Triangle's, and the areas must agree (1e-9 relative).
Prints a table and exactly `triangle: N passed, M failed, K skipped`; with no scipy/triangle
or no pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_boolean import find_pymesh  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))


def run(exe, args):
    r = subprocess.run([exe] + args, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError("pymesh %s: %s" % (" ".join(args), r.stderr.strip()))
    return json.loads(r.stdout) if "--report" in args else None


def read_node_ele(path):
    """A TetGen/Triangle .node + .ele pair pymesh wrote (0- or 1-based)."""
    import numpy as np

    def rows(p):
        with open(p) as fh:
            return [l.split("#")[0].split() for l in fh if l.split("#")[0].split()]
    nr = rows(path)
    n = int(nr[0][0])
    V = np.array([[float(r[1]), float(r[2])] for r in nr[1:1 + n]])
    base = int(nr[1][0])
    er = rows(path[:-5] + ".ele")
    m = int(er[0][0])
    F = np.array([[int(r[1]) - base, int(r[2]) - base, int(r[3]) - base] for r in er[1:1 + m]])
    return V, F


def min_angle(V, F):
    import numpy as np
    P = V[F]
    best = 180.0
    for k in range(3):
        a, b, c = P[:, k], P[:, (k + 1) % 3], P[:, (k + 2) % 3]
        u, v = b - a, c - a
        cr = np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0])
        ang = np.degrees(np.arctan2(cr, (u * v).sum(1)))
        best = min(best, float(ang.min()))
    return best


def area(V, F):
    import numpy as np
    P = V[F]
    u, v = P[:, 1] - P[:, 0], P[:, 2] - P[:, 0]
    return float(np.abs(u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]).sum() / 2)


def conforms(V, F, pts, segs):
    import numpy as np
    edges = set()
    for f in F:
        for k in range(3):
            a, b = int(f[k]), int(f[(k + 1) % 3])
            edges.add((min(a, b), max(a, b)))
    for s in segs:
        a, b = pts[s[0]], pts[s[1]]
        d = b - a
        l2 = float(d @ d)
        t = ((V - a) @ d) / l2
        off = np.abs((V[:, 0] - a[0]) * d[1] - (V[:, 1] - a[1]) * d[0]) / math.sqrt(l2)
        on = np.where((off <= 1e-9 * math.sqrt(l2)) & (t > -1e-12) & (t < 1 + 1e-12))[0]
        on = on[np.argsort(t[on])]
        if len(on) < 2:
            return False
        for x, y in zip(on[:-1], on[1:]):
            if (min(x, y), max(x, y)) not in edges:
                return False
    return True


def write_node(path, P):
    with open(path, "w") as fh:
        fh.write("%d 2 0 0\n" % len(P))
        for i, (x, y) in enumerate(P):
            fh.write("%d %r %r\n" % (i + 1, float(x), float(y)))


def write_poly(path, P, S, H):
    with open(path, "w") as fh:
        fh.write("%d 2 0 0\n" % len(P))
        for i, (x, y) in enumerate(P):
            fh.write("%d %r %r\n" % (i + 1, float(x), float(y)))
        fh.write("%d 0\n" % len(S))
        for i, (a, b) in enumerate(S):
            fh.write("%d %d %d\n" % (i + 1, a + 1, b + 1))
        fh.write("%d\n" % len(H))
        for i, (x, y) in enumerate(H):
            fh.write("%d %r %r\n" % (i + 1, x, y))


def read_poly(path):
    """Points, segments (0-based) and holes of a .poly (no sibling .node)."""
    import numpy as np
    rows = []
    with open(path) as fh:
        for line in fh:
            line = line.split("#")[0].split()
            if line:
                rows.append(line)
    n = int(rows[0][0])
    P = np.array([[float(r[1]), float(r[2])] for r in rows[1:1 + n]])
    base = min(int(r[0]) for r in rows[1:1 + n])
    k = 1 + n
    m = int(rows[k][0])
    S = np.array([[int(r[1]) - base, int(r[2]) - base] for r in rows[k + 1:k + 1 + m]])
    k += 1 + m
    h = int(rows[k][0])
    H = np.array([[float(r[1]), float(r[2])] for r in rows[k + 1:k + 1 + h]]).reshape(-1, 2)
    return P, S, H


def voronoi_case(exe, n, seed, tmp):
    import numpy as np
    from scipy.spatial import Delaunay, Voronoi
    import triangle as tr
    rng = np.random.default_rng(seed)
    P = rng.random((n, 2))
    node = os.path.join(tmp, "p%d.node" % n)
    write_node(node, P)
    out, vj = os.path.join(tmp, "p.ply"), os.path.join(tmp, "v.json")
    rep = run(exe, ["triangulate", node, "-o", out, "--min-angle", "0", "--voronoi", vj, "--report", "-"])
    with open(vj) as fh:
        v = json.load(fh)
    mv = np.array(v["voronoi_vertices"])
    ref = Voronoi(P)
    problems = []
    if len(mv) != len(ref.vertices):
        problems.append("%d Voronoi vertices, scipy %d" % (len(mv), len(ref.vertices)))
    # Nearest match of each of ours in scipy's.
    from scipy.spatial import cKDTree
    d, idx = cKDTree(ref.vertices).query(mv)
    scale = max(1.0, float(np.abs(ref.vertices).max()))
    worst = float((d / np.maximum(1.0, np.abs(mv).max(1))).max()) if len(d) else 0.0
    if worst > 1e-12:
        problems.append("vertex mismatch %.1e" % worst)
    ours = set()
    rays = 0
    for a, b in v["voronoi_edges"]:
        if b < 0:
            rays += 1
        else:
            x, y = int(idx[a]), int(idx[b])
            ours.add((min(x, y), max(x, y)))
    theirs = set()
    ref_rays = 0
    for a, b in ref.ridge_vertices:
        if a < 0 or b < 0:
            ref_rays += 1
        else:
            theirs.add((min(a, b), max(a, b)))
    if ours != theirs:
        problems.append("finite edges differ (%d vs %d, %d common)" % (len(ours), len(theirs), len(ours & theirs)))
    if rays != ref_rays:
        problems.append("%d rays, scipy %d" % (rays, ref_rays))
    nd = len(Delaunay(P).simplices)
    nt = len(tr.delaunay(P))
    if not (rep["num_faces"] == nd == nt):
        problems.append("Delaunay triangles %d, scipy %d, triangle %d" % (rep["num_faces"], nd, nt))
    return problems, "%d pts: %d Voronoi vertices, %d finite edges, %d rays (scale %.1g)" % (n, len(mv), len(ours), rays, scale)


def quality_case(exe, poly, angle, max_area, tmp):
    import triangle as tr
    P, S, H = read_poly(poly)
    out = os.path.join(tmp, "q.node")
    rep = run(exe, ["triangulate", poly, "-o", out, "--min-angle", str(angle), "--max-area", repr(max_area), "--report", "-"])
    V, F = read_node_ele(out)
    problems = []
    if not conforms(V, F, P, S):
        problems.append("pymesh does not conform")
    ours = min_angle(V, F)
    if ours < angle and not rep["small_input_angles"]:
        problems.append("pymesh min angle %.3f < %g" % (ours, angle))
    d = {"vertices": P, "segments": S}
    if len(H):
        d["holes"] = H
    t = tr.triangulate(d, "pq%ga%.12fQ" % (angle, max_area))
    TV, TF = t["vertices"], t["triangles"]
    if not conforms(TV, TF, P, S):
        problems.append("Triangle does not conform")
    theirs = min_angle(TV, TF)
    a1, a2 = area(V, F), area(TV, TF)
    if abs(a1 - a2) > 1e-9 * a2:
        problems.append("area %.12g vs Triangle %.12g" % (a1, a2))
    return problems, "%s %g°: pymesh %d tris min %.2f°, Triangle %d tris min %.2f°" % (
        os.path.basename(poly), angle, len(F), ours, len(TF), theirs)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pymesh")
    ap.add_argument("--corpus", default=os.path.join(REPO, "..", "shared", "corpus"))
    ap.add_argument("-v", action="store_true")
    a = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import scipy.spatial  # noqa: F401
        import triangle  # noqa: F401
    except ImportError as e:
        print("skipped: %s" % e)
        return 0
    exe = find_pymesh(a.pymesh)
    if not exe:
        print("skipped: no pymesh binary")
        return 0
    passed = failed = skipped = 0
    with tempfile.TemporaryDirectory() as tmp:
        import numpy as np
        cases = [lambda n=n, s=s: voronoi_case(exe, n, s, tmp) for n, s in ((200, 1), (2000, 2))]
        # A disk with an off-centre hole.
        t = np.linspace(0, 2 * np.pi, 96, endpoint=False)
        outer = np.column_stack([np.cos(t), np.sin(t)])
        inner = np.column_stack([0.3 + 0.3 * np.cos(t[::2]), 0.1 + 0.3 * np.sin(t[::2])])
        P = np.vstack([outer, inner])
        S = [(i, (i + 1) % 96) for i in range(96)] + [(96 + i, 96 + (i + 1) % 48) for i in range(48)]
        disk = os.path.join(tmp, "disk.poly")
        write_poly(disk, P, S, [(0.3, 0.1)])
        polys = [disk]
        corp = os.path.join(a.corpus, "planar_2d")
        for name in ("A.poly", "square_circle_hole.poly"):
            path = os.path.join(corp, name)
            if os.path.exists(path):
                polys.append(path)
            else:
                skipped += 1
                print("skip %s: corpus not found" % name)
        for poly in polys:
            for angle in (20, 30):
                P, _, _ = read_poly(poly)
                span = float((P.max(0) - P.min(0)).prod())
                cases.append(lambda poly=poly, angle=angle, ma=span / 2000: quality_case(exe, poly, angle, ma, tmp))
        for case in cases:
            try:
                problems, text = case()
            except Exception as e:  # a failure of either side is a failed case
                problems, text = [str(e)], "error"
            ok = not problems
            passed += ok
            failed += not ok
            print("%-4s %s%s" % ("ok" if ok else "FAIL", text, "" if ok else "  -- " + "; ".join(problems)))
    print("triangle: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
