#!/usr/bin/env python3
"""Reference check: pymesh's exact convex hull against scipy's qhull (`ConvexHull`), the engine
of PyMesh's `convex_hull` (engine "qhull"), and trimesh's `convex.convex_hull` (qhull too).

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_hull.py [--pymesh PATH] [--only SUBSTR] [-v] [--keep DIR]

Cases (generated, seeded): 3D uniform points in a cube (1e3, 1e4, 1e5), Gaussian points (1e4),
points on the unit sphere (2e3, 2e4: all on the hull), the cube's corners among 1e4 interior
points; 2D uniform points in a square (1e4) and on a circle (2e3).

For each case pymesh's output (`pymesh hull POINTS.dmat -o OUT.obj --report - --maps`) must
(assertions, a failure makes the exit status 1):
  - have the same vertex set as scipy's `ConvexHull(P).vertices` (input indices);
  - in 2D, list them in the same counter-clockwise cyclic order;
  - be closed, oriented and edge-manifold by directed edges (3D), with Euler characteristic 2;
  - enclose scipy's `ConvexHull.volume` (3D) or area (2D, scipy's `volume`) within 1e-9
    relative (pymesh's from its triangles by the divergence theorem);
  - contain every input point: for each face, max over the points of the signed distance is at
    most 1e-12 of the bounding box (a float check of pymesh's exact guarantee).
trimesh's hull vertex count is printed beside (informational: trimesh runs qhull with its own
options).

Informational case (no assertion): points with small integer coordinates (many coplanar
facets, points on edges, duplicates), where qhull merges facets within its tolerance: the
vertex sets are printed and compared.

Prints a table, then exactly `hull: N passed, M failed, K skipped`. With no numpy/scipy or no
pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import contextlib
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

REL_VOLUME = 1e-9
TIMEOUT = 600


def find_pymesh(cli):
    for cand in (cli, os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target", "release", "pymesh"),
                 os.path.join(REPO, "target", "debug", "pymesh")):
        if cand:
            path = shutil.which(cand) or (cand if os.path.isfile(cand) else None)
            if path and os.access(path, os.X_OK):
                return os.path.abspath(path)
    return None


def write_dmat(path, P):
    """Binary libigl .dmat: `0 0`, `cols rows`, little-endian doubles column-major."""
    import numpy as np
    with open(path, "wb") as fh:
        fh.write(b"0 0\n%d %d\n" % (P.shape[1], P.shape[0]))
        fh.write(np.asfortranarray(P, dtype="<f8").tobytes(order="F"))


def read_obj(path, dim):
    import numpy as np
    V, F = [], []
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                V.append([float(x) for x in w[1:1 + dim]])
            elif w[0] == "f":
                F.append([int(x.split("/")[0]) - 1 for x in w[1:]])
    return np.array(V, dtype=float).reshape(-1, dim), np.array(F, dtype=np.int64).reshape(-1, 3)


def cases():
    import numpy as np
    rng = np.random.default_rng(20261213)
    out = []
    for n in (1000, 10000, 100000):
        out.append(("uniform-%d" % n, rng.random((n, 3)), True))
    out.append(("gauss-10000", rng.normal(size=(10000, 3)), True))
    for n in (2000, 20000):
        S = rng.normal(size=(n, 3))
        out.append(("sphere-%d" % n, S / np.linalg.norm(S, axis=1)[:, None], True))
    C = np.array([[(b >> k) & 1 for k in range(3)] for b in range(8)], dtype=float)
    out.append(("cube-corners-in-10000", np.concatenate([0.01 + 0.98 * rng.random((5000, 3)), C,
                                                          0.01 + 0.98 * rng.random((5000, 3))]), True))
    out.append(("square-10000", rng.random((10000, 2)), True))
    t = rng.random(2000) * 2 * np.pi
    out.append(("circle-2000", np.column_stack([np.cos(t), np.sin(t)]), True))
    out.append(("integers-3000", rng.integers(0, 6, size=(3000, 3)).astype(float), False))
    return out


def signed_volume(V, F):
    import numpy as np
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def area_2d(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float((((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]) / 2).sum())


def edge_check(F):
    """(closed, oriented edge-manifold, #undirected edges) from directed edges."""
    d = [(int(f[i]), int(f[(i + 1) % 3])) for f in F for i in range(3)]
    s = set(d)
    return all((b, a) in s for a, b in d), len(s) == len(d), len(s) // 2


def cyclic_equal(a, b):
    if len(a) != len(b) or not a:
        return len(a) == len(b)
    k = b.index(a[0]) if a[0] in b else -1
    return k >= 0 and list(b[k:]) + list(b[:k]) == list(a)


def run_case(exe, tmp, name, P, strict, verbose):
    import numpy as np
    import scipy.spatial
    r = {"case": name, "n": len(P), "dim": P.shape[1], "problems": [], "notes": []}
    src = os.path.join(tmp, name + ".dmat")
    out = os.path.join(tmp, name + "_hull.obj")
    write_dmat(src, P)
    proc = subprocess.run([exe, "hull", src, "-o", out, "--report", "-", "--maps"],
                          capture_output=True, text=True, timeout=TIMEOUT)
    if proc.returncode != 0:
        r["problems"].append("pymesh failed: %s" % proc.stderr.strip())
        return r
    rep = json.loads(proc.stdout)
    mine = list(rep["source_vertex"])
    V, F = read_obj(out, P.shape[1])
    h = scipy.spatial.ConvexHull(P)
    ref = [int(i) for i in h.vertices]
    r["pymesh_v"], r["scipy_v"], r["faces"] = len(mine), len(ref), len(F)
    try:
        import trimesh
        r["trimesh_v"] = len(trimesh.convex.convex_hull(P).vertices) if P.shape[1] == 3 else "-"
    except Exception as e:  # trimesh missing or failing: informational only
        r["trimesh_v"] = "- (%s)" % type(e).__name__
    same = set(mine) == set(ref)
    r["same"] = same
    if not same:
        extra, missing = sorted(set(mine) - set(ref)), sorted(set(ref) - set(mine))
        msg = "vertex sets differ: %d only in pymesh %s, %d only in scipy %s" % (
            len(extra), extra[:8], len(missing), missing[:8])
        if {tuple(P[i]) for i in mine} == {tuple(P[i]) for i in ref}:
            msg += " — the same points: duplicates resolved to other indices (pymesh: the smallest)"
        (r["problems"] if strict else r["notes"]).append(msg)
    if P.shape[1] == 2:
        if same and not cyclic_equal(mine, ref):
            r["problems"].append("2D vertices not in scipy's counter-clockwise order")
        vol = area_2d(V, F)
    else:
        closed, om, ne = edge_check(F)
        chi = len(V) - ne + len(F)
        r["manifold"] = closed and om and chi == 2
        if not r["manifold"]:
            r["problems"].append("not closed/oriented/manifold (closed %s, oriented %s, χ %d)" % (closed, om, chi))
        vol = signed_volume(V, F)
    r["volume"], r["scipy_volume"] = vol, float(h.volume)
    rel = abs(vol - h.volume) / abs(h.volume)
    r["d_volume"] = rel
    if rel > REL_VOLUME:
        (r["problems"] if strict else r["notes"]).append("volume %.15g vs scipy %.15g (%.1e)" % (vol, h.volume, rel))
    if P.shape[1] == 3 and len(F):
        a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n, axis=1)[:, None]
        worst = max(float((P @ n[i] - n[i] @ a[i]).max()) for i in range(len(F)))
        diag = float(np.linalg.norm(P.max(0) - P.min(0)))
        r["outside"] = worst / diag
        if worst > 1e-12 * diag:
            r["problems"].append("a point is %.2e outside a face" % worst)
    if verbose:
        print("  %s: pymesh %d, scipy %d vertices" % (name, len(mine), len(ref)), flush=True)
    return r


def render(head, rows):
    w = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    line = lambda cells: "  ".join(str(c).ljust(k) for c, k in zip(cells, w))
    return "\n".join([line(head), line(["-" * k for k in w])] + [line(r) for r in rows])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pymesh", help="pymesh binary (default: $PYMESH_BIN, target/release, target/debug)")
    ap.add_argument("--only", help="only cases whose name contains SUBSTR")
    ap.add_argument("--keep", help="write the inputs and outputs into this directory and keep them")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import scipy.spatial  # noqa: F401
    except Exception as e:
        print("skipped: numpy/scipy not importable (%s); run scripts/install-peers.sh" % e)
        return 0
    exe = find_pymesh(args.pymesh)
    if not exe:
        print("skipped: no pymesh binary (--pymesh, $PYMESH_BIN, target/release, target/debug)")
        return 0
    print("pymesh: %s" % exe, flush=True)
    todo = [c for c in cases() if not args.only or args.only in c[0]]
    skipped = len(cases()) - len(todo)
    ctx = contextlib.nullcontext(args.keep) if args.keep else tempfile.TemporaryDirectory(prefix="check_hull_")
    with ctx as tmp:
        os.makedirs(tmp, exist_ok=True)
        rows = [run_case(exe, tmp, name, P, strict, args.verbose) for name, P, strict in todo]
    head = ["case", "points", "pymesh V", "scipy V", "trimesh V", "same set", "faces",
            "closed/oriented/χ=2", "Δ volume (≤1e-9)", "max outside/diag", "result"]
    body = []
    for r in rows:
        body.append([r["case"], r["n"], r.get("pymesh_v", "-"), r.get("scipy_v", "-"),
                     r.get("trimesh_v", "-"), {True: "yes", False: "NO"}.get(r.get("same"), "-"),
                     r.get("faces", "-"),
                     {True: "yes", False: "NO"}.get(r.get("manifold"), "-" if r["dim"] == 2 else "?"),
                     "%.1e" % r["d_volume"] if "d_volume" in r else "-",
                     "%.1e" % r["outside"] if "outside" in r else "-",
                     "FAIL" if r["problems"] else "ok"])
    print()
    print(render(head, body))
    print()
    for r in rows:
        for n in r["notes"]:
            print("note: %s: %s" % (r["case"], n))
        for p in r["problems"]:
            print("FAIL: %s: %s" % (r["case"], p))
    failed = sum(1 for r in rows if r["problems"])
    print("hull: %d passed, %d failed, %d skipped" % (len(rows) - failed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
