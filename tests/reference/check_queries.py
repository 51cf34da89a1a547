#!/usr/bin/env python3
"""Reference check: pymesh's spatial queries against libigl and pymeshlab.

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_queries.py [--pymesh PATH] [--only SUBSTR] [-v]

Meshes: an icosphere (pymesh generate, order 4) and, when ../shared/corpus is present, the
corpus meshes spot, fertility, fandisk and armadillo (surface_clean/). Each is converted by
pymesh to binary PLY first, and both sides read that file, so vertices and faces are the same.
Queries (seeded): 3000 points uniform in the bounding box grown by 10 %, and 1000 points at
1e-3 of the diagonal from random vertices.

Assertions (a failure makes the exit status 1):
  - winding --exact agrees with libigl's winding_number to 1e-6 (absolute) at every query;
  - winding (fast, beta 2) classifies inside (> 1/2) like libigl's exact winding number at
    every query whose exact number is farther than 0.1 from 1/2; its largest difference
    from libigl's fast_winding_number is printed (both approximate);
  - distance: squared distances agree with libigl's point_mesh_squared_distance to 1e-12
    relative, or, for queries near the surface, within the rounding of a closest point's
    coordinates (|Δd²| ≤ 16 eps · diag · d; the count beyond 1e-12 is printed); where the faces differ, the distance from the query to libigl's face equals
    ours (a tie), and each closest point is at the reported squared distance;
  - slice: total section length agrees with pymeshlab's generate_polyline_from_planar_section
    to 1e-9 relative, for three axis planes through each mesh. MeshLab stores coordinates in
    float32, so the meshes of this case have float32-rounded vertices and the plane offsets
    are float32 numbers (both tools then see the same geometry).

Prints a table, then exactly `queries: N passed, M failed, K skipped`. Without numpy, igl or
the pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(REPO, "..", "shared", "corpus")
CORPUS_MESHES = ["surface_clean/spot_triangulated.obj", "surface_clean/fertility.off",
                 "surface_clean/fandisk.off", "surface_clean/armadillo.obj"]


def find_pymesh(cli):
    for cand in (cli, os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target", "release", "pymesh"),
                 os.path.join(REPO, "target", "debug", "pymesh")):
        if cand:
            path = shutil.which(cand) or (cand if os.path.isfile(cand) else None)
            if path and os.access(path, os.X_OK):
                return os.path.abspath(path)
    return None


def run(exe, args):
    r = subprocess.run([exe] + args, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise RuntimeError("pymesh %s: %s" % (" ".join(args), r.stderr.strip()))
    return r.stdout


def load_ply(path):
    import trimesh
    import numpy as np
    m = trimesh.load(path, process=False)
    return np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)


def write_xyz(path, Q):
    with open(path, "w") as fh:
        for q in Q:
            fh.write("%r %r %r\n" % (float(q[0]), float(q[1]), float(q[2])))


def write_ply(path, V, F):
    import numpy as np
    with open(path, "wb") as fh:
        fh.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n"
                  "property double y\nproperty double z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n" % (len(V), len(F))).encode())
        fh.write(np.ascontiguousarray(V, dtype="<f8").tobytes())
        rec = np.zeros(len(F), dtype=[("n", "u1"), ("i", "<i4", (3,))])
        rec["n"] = 3
        rec["i"] = F
        fh.write(rec.tobytes())


def queries(V, seed):
    import numpy as np
    rng = np.random.default_rng(seed)
    lo, hi = V.min(0), V.max(0)
    c, e = (lo + hi) / 2, (hi - lo) * 0.55
    diag = float(np.linalg.norm(hi - lo))
    A = c + (rng.random((3000, 3)) * 2 - 1) * e
    idx = rng.integers(0, len(V), 1000)
    d = rng.normal(size=(1000, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    B = V[idx] + 1e-3 * diag * d
    return np.vstack([A, B])


def point_tri_d2(p, a, b, c):
    """Squared distance from p to triangle abc by dense projection (float, for ties only)."""
    import numpy as np
    best = np.inf
    # Face region.
    n = np.cross(b - a, c - a)
    nn = n @ n
    if nn > 0:
        t = ((p - a) @ n) / nn
        q = p - t * n
        # barycentric
        v0, v1, v2 = b - a, c - a, q - a
        d00, d01, d11 = v0 @ v0, v0 @ v1, v1 @ v1
        d20, d21 = v2 @ v0, v2 @ v1
        den = d00 * d11 - d01 * d01
        if den > 0:
            v = (d11 * d20 - d01 * d21) / den
            w = (d00 * d21 - d01 * d20) / den
            if v >= 0 and w >= 0 and v + w <= 1:
                best = float((p - q) @ (p - q))
    for s, t in ((a, b), (b, c), (c, a)):
        e = t - s
        ee = e @ e
        u = 0.0 if ee == 0 else min(1.0, max(0.0, ((p - s) @ e) / ee))
        q = s + u * e
        best = min(best, float((p - q) @ (p - q)))
    return best


def check_mesh(exe, name, ply, tmp, verbose):
    import numpy as np
    import igl
    rows = []
    V, F = load_ply(ply)
    Q = queries(V, 7)
    qpath = os.path.join(tmp, "q.xyz")
    write_xyz(qpath, Q)
    # Winding numbers.
    ex = os.path.join(tmp, "we.npy")
    fa = os.path.join(tmp, "wf.npy")
    run(exe, ["winding", ply, qpath, "-o", ex, "--exact"])
    run(exe, ["winding", ply, qpath, "-o", fa])
    we, wf = np.load(ex), np.load(fa)
    ie = np.asarray(igl.winding_number(V, F, Q))
    ifast = np.asarray(igl.fast_winding_number(V, F, Q))
    err = float(np.max(np.abs(we - ie)))
    rows.append(("%s winding exact" % name, err <= 1e-6,
                 "max |pymesh - igl.winding_number| = %.2e (≤ 1e-6)" % err))
    far = np.abs(ie - 0.5) > 0.1
    agree = np.all((wf[far] > 0.5) == (ie[far] > 0.5))
    rows.append(("%s winding fast" % name, bool(agree),
                 "inside agrees at %d/%d queries off the surface; max |fast - igl fast| = %.2e, "
                 "max |fast - exact| = %.2e" % (int(np.sum((wf[far] > 0.5) == (ie[far] > 0.5))),
                                                 int(far.sum()), float(np.max(np.abs(wf - ifast))),
                                                 float(np.max(np.abs(wf - ie))))))
    # Distances.
    dp = os.path.join(tmp, "d.npy")
    run(exe, ["distance", ply, qpath, "-o", dp])
    D = np.load(dp)
    d2, fi, cp = D[:, 0], D[:, 1].astype(np.int64), D[:, 2:5]
    sd, sf, sc = igl.point_mesh_squared_distance(Q, V, F)
    sd = np.asarray(sd).ravel()
    sf = np.asarray(sf).ravel()
    rel = np.abs(d2 - sd) / np.maximum(sd, 1e-300)
    worst = float(np.max(rel))
    # Beyond 1e-12 relative only where the closest point's own rounding (a few ulps of the
    # coordinates, ~ eps * diag) moves d² by more: |Δd²| ≈ 2 d δ, for queries near the surface.
    diag = float(np.linalg.norm(V.max(0) - V.min(0)))
    bound = np.maximum(1e-12 * sd, 8 * 2.2e-16 * diag * np.sqrt(sd))
    beyond = int(np.sum(rel > 1e-12))
    ok = bool(np.all(np.abs(d2 - sd) <= bound))
    ties = 0
    bad_tie = 0
    for i in np.nonzero(fi != sf)[0]:
        ties += 1
        t = V[F[sf[i]]]
        other = point_tri_d2(Q[i], t[0], t[1], t[2])
        if abs(other - d2[i]) > 1e-9 * max(d2[i], 1e-300) + 1e-300:
            bad_tie += 1
    cpd = np.abs(np.sum((cp - Q) ** 2, axis=1) - d2) / np.maximum(d2, 1e-300)
    ok = ok and bad_tie == 0 and float(np.max(cpd)) <= 1e-9
    rows.append(("%s distance" % name, ok,
                 "max rel |d² - igl| = %.2e; %d of %d beyond 1e-12 rel, all within the rounding "
                 "bound 16 eps diag d: %s; %d different faces, all ties: %s; closest points at d²: "
                 "max rel %.1e" % (worst, beyond, len(Q), ok, ties, bad_tie == 0,
                                   float(np.max(cpd)))))
    return rows


def check_slices(exe, name, ply, tmp):
    import numpy as np
    import pymeshlab
    V, F = load_ply(ply)
    V32 = V.astype(np.float32).astype(np.float64)
    path = os.path.join(tmp, "f32.ply")
    write_ply(path, V32, F)
    rows = []
    lo, hi = V32.min(0), V32.max(0)
    for k, ax in enumerate(("X Axis", "Y Axis", "Z Axis")):
        h = float(np.float32(lo[k] + 0.4321 * (hi[k] - lo[k])))
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(vertex_matrix=V32, face_matrix=F.astype(np.int32)))
        ms.generate_polyline_from_planar_section(planeaxis=ax, planeoffset=h, relativeto="Origin")
        m = ms.current_mesh()
        E, P = m.edge_matrix(), m.vertex_matrix()
        ref = float(np.linalg.norm(P[E[:, 0]] - P[E[:, 1]], axis=1).sum())
        d = ["0", "0", "0"]
        d[k] = "1"
        out = os.path.join(tmp, "s.wire")
        import json
        r = json.loads(run(exe, ["slice", path, "--direction"] + d +
                           ["--heights", repr(h), "-o", out, "--report", "-"]))
        got = r["total_length"]
        s = r["slices"][0]
        rel = abs(got - ref) / ref if ref > 0 else abs(got)
        rows.append(("%s slice %s" % (name, ax[0]), rel <= 1e-9 and s["num_open"] == 0,
                     "length %.12g vs pymeshlab %.12g (rel %.1e ≤ 1e-9); %d loops, %d open" % (
                         got, ref, rel, s["num_loops"], s["num_open"])))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pymesh")
    ap.add_argument("--only")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args()
    try:
        import numpy  # noqa: F401
        import igl  # noqa: F401
        import trimesh  # noqa: F401
    except ImportError as e:
        print("skipped: %s" % e)
        print("queries: 0 passed, 0 failed, 1 skipped")
        return 0
    exe = find_pymesh(a.pymesh)
    if not exe:
        print("skipped: no pymesh binary")
        print("queries: 0 passed, 0 failed, 1 skipped")
        return 0
    try:
        import pymeshlab  # noqa: F401
        have_ml = True
    except ImportError:
        have_ml = False
    tmp = tempfile.mkdtemp(prefix="pymesh-queries-")
    rows, skipped = [], 0
    try:
        meshes = []
        ball = os.path.join(tmp, "ball.ply")
        run(exe, ["generate", "icosphere", "--refinement-order", "4", "-o", ball])
        meshes.append(("icosphere4", ball))
        if os.path.isfile(os.path.join(CORPUS, "MANIFEST.tsv")):
            for rel in CORPUS_MESHES:
                src = os.path.join(CORPUS, rel)
                if not os.path.isfile(src):
                    skipped += 1
                    continue
                name = os.path.splitext(os.path.basename(rel))[0]
                dst = os.path.join(tmp, name + ".ply")
                run(exe, ["convert", src, "-o", dst])
                meshes.append((name, dst))
        else:
            print("corpus not found at %s; corpus meshes skipped" % CORPUS)
            skipped += len(CORPUS_MESHES)
        for name, ply in meshes:
            if a.only and a.only not in name:
                continue
            rows += check_mesh(exe, name, ply, tmp, a.verbose)
            if have_ml:
                rows += check_slices(exe, name, ply, tmp)
            else:
                skipped += 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    w = max(len(r[0]) for r in rows) if rows else 10
    for n, ok, msg in rows:
        print("%-*s  %s  %s" % (w, n, "ok  " if ok else "FAIL", msg))
    passed = sum(1 for r in rows if r[1])
    failed = len(rows) - passed
    print("queries: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
