#!/usr/bin/env python3
"""Reference check: pymesh's FEM assembly and sparse solvers against libigl and scipy.

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_fem.py [--pymesh PATH] [--only SUBSTR] [-v]

Meshes: every triangle mesh of ../shared/corpus/surface_clean that libigl reads (as libigl
reads it; re-written as binary PLY so both tools see the same arrays) and the tet mesh
volume/bunny_tet.mesh (as meshio reads it). Each case asserts (a failure makes the exit
status 1):
  - `assemble cotmatrix` (.npz, scipy.sparse.load_npz) = igl.cotmatrix, and
    `assemble laplacian` (.mtx, scipy.io.mmread) = -igl.cotmatrix, to 1e-12 relative
    (max |difference| / max |entry|);
  - `voronoi_mass` = igl.massmatrix(VORONOI) (triangles), `lumped_mass` =
    igl.massmatrix(BARYCENTRIC), `mass` = igl.massmatrix(FULL), to 1e-12 relative;
  - the .mtx (symmetric storage), .mtx --general and .npz outputs of one matrix are equal
    bit for bit after loading in scipy;
  - lumped masses sum to the total area / volume (igl.doublearea / igl.volume), 1e-12;
  - solve: the Poisson system (L + M) x = M·(x coordinate) with every solver of `pymesh
    solve` (LLT, LDLT, LU, QR, CG and BiCGSTAB with Jacobi and IC(0), LSCG) agrees with
    scipy.sparse.linalg.spsolve to 1e-8 relative and reports a residual at or below its
    tolerance (direct: 1e-10); LLT of -(L + M) fails with exit 2 and "not symmetric
    positive definite"; a tall least-squares system by QR and LSCG agrees with
    numpy.linalg.lstsq;
  - geodesic (heat method) on the first surface: mean |phi - igl.exact_geodesic| below 3%
    of the largest exact distance (informational: igl.heat_geodesics_solve beside it).

Prints a table, then exactly `fem: N passed, M failed, K skipped`. With no numpy/scipy/igl
or no pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(REPO, "..", "shared", "corpus")
REL = 1e-12
TIMEOUT = 900


def find_pymesh(cli):
    for cand in (cli, os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target", "release", "pymesh"),
                 os.path.join(REPO, "target", "debug", "pymesh")):
        if cand:
            path = shutil.which(cand) or (cand if os.path.isfile(cand) else None)
            if path and os.access(path, os.X_OK):
                return os.path.abspath(path)
    return None


def run(pm, args, expect=0):
    p = subprocess.run([pm] + args, capture_output=True, text=True, timeout=TIMEOUT)
    if p.returncode != expect:
        raise AssertionError(f"pymesh {' '.join(args)} exited {p.returncode}: {p.stderr.strip()}")
    return p


def rel_err(a, b):
    import numpy as np
    d = abs(a - b)
    dm = d.max() if d.nnz else 0.0
    scale = max(abs(b).max(), 1e-300)
    return float(dm / scale)


def write_ply(path, V, F):
    import numpy as np
    with open(path, "wb") as f:
        f.write(b"ply\nformat binary_little_endian 1.0\n")
        f.write(f"element vertex {len(V)}\nproperty double x\nproperty double y\nproperty double z\n".encode())
        f.write(f"element face {len(F)}\nproperty list uchar int vertex_indices\nend_header\n".encode())
        f.write(np.ascontiguousarray(V, dtype="<f8").tobytes())
        rec = np.zeros(len(F), dtype=[("n", "u1"), ("i", "<i4", (3,))])
        rec["n"] = 3
        rec["i"] = F
        f.write(rec.tobytes())


class Checker:
    def __init__(self, verbose):
        self.passed = self.failed = self.skipped = 0
        self.verbose = verbose

    def check(self, name, fn):
        try:
            msg = fn()
            self.passed += 1
            print(f"  ok    {name:55s} {msg or ''}")
        except AssertionError as e:
            self.failed += 1
            print(f"  FAIL  {name:55s} {e}")
        except Exception as e:  # noqa: BLE001 - any failure of a case is reported
            self.failed += 1
            print(f"  FAIL  {name:55s} {type(e).__name__}: {e}")


def exact_tet_cot(V, T, i, j):
    """libigl's cotmatrix entry (i, j) of a tet mesh in exact rational arithmetic:
    the sum over the tets holding i and j of -|t| grad(phi_i).grad(phi_j)."""
    from fractions import Fraction
    import numpy as np
    tot = Fraction(0)
    rows = np.flatnonzero((T == i).any(axis=1) & (T == j).any(axis=1))
    for r in rows:
        t = list(T[r])
        P = [[Fraction(float(x)) for x in V[q]] for q in t]
        a, b, c = ([P[k][d] - P[0][d] for d in range(3)] for k in (1, 2, 3))

        def cr(u, v):
            return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]

        det = sum(x * y for x, y in zip(a, cr(b, c)))
        g = [None, [x / det for x in cr(b, c)], [x / det for x in cr(c, a)], [x / det for x in cr(a, b)]]
        g[0] = [-(g[1][d] + g[2][d] + g[3][d]) for d in range(3)]
        li, lj = t.index(i), t.index(j)
        tot += -abs(det) / 6 * sum(x * y for x, y in zip(g[li], g[lj]))
    return float(tot)


def assembly_cases(ck, pm, tmp, name, V, F, tets):
    import numpy as np
    import scipy.io
    import scipy.sparse as sp
    import igl

    path = os.path.join(tmp, f"{name}.{'mesh' if tets else 'ply'}")
    if tets:
        import meshio
        meshio.write(path, meshio.Mesh(V, [("tetra", F)]))
    else:
        write_ply(path, V, F)

    def assemble(kind, ext, *extra):
        out = os.path.join(tmp, f"{name}_{kind}{''.join(extra).replace('-', '')}.{ext}")
        run(pm, ["assemble", kind, path, "-o", out, *extra])
        return sp.load_npz(out) if ext == "npz" else sp.csr_matrix(scipy.io.mmread(out))

    C = igl.cotmatrix(V, F)

    def cot():
        A = assemble("cotmatrix", "npz")
        e1 = rel_err(A, C)
        e2 = rel_err(assemble("laplacian", "mtx"), -C)
        assert abs(e1 - e2) <= REL, f"cotmatrix {e1:.2e} but laplacian {e2:.2e}"
        if e1 <= REL:
            return f"rel {max(e1, e2):.1e} (nnz {C.nnz})"
        assert tets, f"cotmatrix {e1:.2e}"
        # libigl's tet cotangents (dihedral angles and face areas) lose digits on slivers:
        # where the two differ, the exact rational value must side with pymesh.
        D = (A - C).tocoo()
        scale = abs(C).max()
        bad = np.flatnonzero(abs(D.data) > REL * scale)
        worst = bad[np.argsort(-abs(D.data[bad]))][:8]
        notes = []
        for k in worst:
            i, j = int(D.row[k]), int(D.col[k])
            e = exact_tet_cot(V, F, i, j)
            pm_err, igl_err = abs(A[i, j] - e), abs(C[i, j] - e)
            assert pm_err <= REL * scale, f"({i},{j}): pymesh {A[i, j]!r}, exact {e!r}"
            notes.append(igl_err / scale)
        return (f"rel {e1:.1e} vs igl at {len(bad)} entries; exact rationals give pymesh "
                f"<= {REL:.0e}, igl up to {max(notes):.1e}")
    ck.check(f"{name}: laplacian = -igl.cotmatrix", cot)

    kinds = [("lumped_mass", igl.MASSMATRIX_TYPE_BARYCENTRIC), ("mass", igl.MASSMATRIX_TYPE_FULL)]
    if not tets:
        kinds.insert(0, ("voronoi_mass", igl.MASSMATRIX_TYPE_VORONOI))
    for kind, t in kinds:
        def mass(kind=kind, t=t):
            ref = igl.massmatrix(V, F, t)
            e = rel_err(assemble(kind, "mtx"), ref)
            assert e <= REL, f"{e:.2e}"
            return f"rel {e:.1e}"
        ck.check(f"{name}: {kind} = igl.massmatrix", mass)

    def measure():
        total = float(abs(igl.volume(V, F)).sum()) if tets else float(igl.doublearea(V, F).sum() / 2)
        s = assemble("lumped_mass", "npz").sum()
        assert abs(s - total) <= REL * total, f"{s} vs {total}"
        return f"{s:.12g}"
    ck.check(f"{name}: lumped masses sum to the {'volume' if tets else 'area'}", measure)

    def roundtrip():
        a = assemble("laplacian", "mtx")
        b = assemble("laplacian", "mtx", "--general")
        c = assemble("laplacian", "npz")
        for x in (b, c):
            d = (a != x)
            assert d.nnz == 0, f"{d.nnz} entries differ"
        return "mtx = mtx --general = npz"
    ck.check(f"{name}: .mtx / .npz round trip in scipy", roundtrip)
    return path


def solver_cases(ck, pm, tmp, name, V, F):
    import numpy as np
    import scipy.io
    import scipy.sparse as sp
    import scipy.sparse.linalg as spl
    import igl

    L = -igl.cotmatrix(V, F)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC)
    A = sp.csr_matrix(L + M)
    b = M @ V[:, 0]
    a_path = os.path.join(tmp, f"{name}_A.mtx")
    b_path = os.path.join(tmp, f"{name}_b.txt")
    scipy.io.mmwrite(a_path, A, symmetry="symmetric")
    np.savetxt(b_path, b, fmt="%.17g")
    ref = spl.spsolve(sp.csc_matrix(A), b)
    combos = [("LLT", None), ("LDLT", None), ("LU", None), ("QR", None), ("CG", "jacobi"), ("CG", "ic0"),
              ("BiCGSTAB", "jacobi"), ("BiCGSTAB", "ic0"), ("LSCG", "jacobi")]
    for solver, pre in combos:
        def one(solver=solver, pre=pre):
            x_path = os.path.join(tmp, f"{name}_x_{solver}_{pre}.txt")
            args = ["solve", a_path, b_path, "-o", x_path, "--solver", solver, "--report", "-"]
            tol = 1e-10
            if pre:
                tol = 1e-12
                args += ["--preconditioner", pre, "--tolerance", str(tol), "--max-iterations", "100000"]
            rep = json.loads(run(pm, args).stdout)
            x = np.loadtxt(x_path)
            e = np.linalg.norm(x - ref) / np.linalg.norm(ref)
            assert e <= 1e-8, f"|x - spsolve| / |spsolve| = {e:.2e}"
            if solver == "LSCG":
                assert rep["normal_residual"] <= tol, f"normal residual {rep['normal_residual']}"
            else:
                assert rep["residual"] <= tol, f"residual {rep['residual']}"
            return f"vs spsolve {e:.1e}, residual {rep['residual']:.1e}, {rep['iterations']} it"
        ck.check(f"{name}: solve {solver}{'/' + pre if pre else ''}", one)

    def not_spd():
        n_path = os.path.join(tmp, f"{name}_negA.mtx")
        scipy.io.mmwrite(n_path, -A, symmetry="symmetric")
        p = run(pm, ["solve", n_path, b_path, "-o", os.path.join(tmp, "never.txt"), "--solver", "LLT"], expect=2)
        assert "not symmetric positive definite" in p.stderr, p.stderr
        assert not os.path.exists(os.path.join(tmp, "never.txt"))
        return p.stderr.strip().splitlines()[0][:60]
    ck.check(f"{name}: LLT of a negative definite matrix: exit 2", not_spd)

    def tall():
        rng = np.random.default_rng(7)
        T = sp.random(300, 80, density=0.05, random_state=rng, format="csr") + sp.eye(300, 80)
        y = rng.standard_normal(300)
        t_path = os.path.join(tmp, "tall.mtx")
        y_path = os.path.join(tmp, "tall_b.mtx")
        scipy.io.mmwrite(t_path, T)
        scipy.io.mmwrite(y_path, y.reshape(-1, 1))
        want = np.linalg.lstsq(T.toarray(), y, rcond=None)[0]
        out = []
        for solver in ("QR", "LSCG"):
            x_path = os.path.join(tmp, f"tall_{solver}.dmat")
            run(pm, ["solve", t_path, y_path, "-o", x_path.replace(".dmat", ".txt"), "--solver", solver,
                     "--tolerance", "1e-14", "--max-iterations", "10000"])
            x = np.loadtxt(x_path.replace(".dmat", ".txt"))
            e = np.linalg.norm(x - want) / np.linalg.norm(want)
            assert e <= 1e-8, f"{solver}: {e:.2e}"
            out.append(f"{solver} {e:.1e}")
        return ", ".join(out)
    ck.check("least squares 300x80: QR and LSCG = numpy lstsq", tall)


def geodesic_case(ck, pm, tmp, name, V, F):
    import numpy as np
    import igl
    import meshio

    path = os.path.join(tmp, f"{name}_geo.ply")
    write_ply(path, V, F)
    out = os.path.join(tmp, f"{name}_dist.ply")

    def geo():
        rep = json.loads(run(pm, ["geodesic", path, "--source", "0", "-o", out, "--report", "-"]).stdout)
        m = meshio.read(out)
        phi = np.asarray(m.point_data["phi"], dtype=float).ravel()
        exact = igl.exact_geodesic(V, F.astype(np.int64), np.array([0]), np.array([], dtype=np.int64),
                                   np.arange(len(V)), np.array([], dtype=np.int64)).ravel()
        err = np.mean(np.abs(phi - exact)) / exact.max()
        assert err < 0.03, f"mean error {err:.3%} of the max distance"
        info = ""
        try:
            t = np.mean(igl.avg_edge_length(V, F)) ** 2
            data = igl.heat_geodesics_precompute(V, F, t)
            h = igl.heat_geodesics_solve(data, np.array([0])).ravel()
            info = f", igl heat {np.mean(np.abs(h - exact)) / exact.max():.2%}"
        except Exception:  # noqa: BLE001 - informational only
            pass
        return f"mean |phi - exact| = {err:.2%} of max{info} (reached {rep['num_reached']})"
    ck.check(f"{name}: geodesic vs igl.exact_geodesic", geo)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--pymesh")
    ap.add_argument("--only")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    try:
        import numpy as np  # noqa: F401
        import scipy  # noqa: F401
        import igl
        import meshio
    except ImportError as e:
        print(f"skipped: {e}")
        print("fem: 0 passed, 0 failed, 1 skipped")
        return 0
    pm = find_pymesh(args.pymesh)
    if not pm:
        print("skipped: no pymesh binary (set PYMESH_BIN)")
        print("fem: 0 passed, 0 failed, 1 skipped")
        return 0
    ck = Checker(args.verbose)
    surf_dir = os.path.join(CORPUS, "surface_clean")
    surfaces = []
    if os.path.isdir(surf_dir):
        for f in sorted(os.listdir(surf_dir)):
            if f.endswith((".obj", ".off")) and (not args.only or args.only in f):
                V, F = igl.read_triangle_mesh(os.path.join(surf_dir, f))
                if len(F):
                    surfaces.append((os.path.splitext(f)[0], V.astype(float), F.astype(np.int64)))
    else:
        ck.skipped += 1
        print("  skip  corpus surfaces (no ../shared/corpus)")
    with tempfile.TemporaryDirectory() as tmp:
        for name, V, F in surfaces:
            # libigl divides by zero on degenerate triangles; so does pymesh (an error).
            if (igl.doublearea(V, F) == 0).any():
                ck.skipped += 1
                print(f"  skip  {name}: has zero-area triangles")
                continue
            assembly_cases(ck, pm, tmp, name, V, F, False)
        tet = os.path.join(CORPUS, "volume", "bunny_tet.mesh")
        if os.path.isfile(tet) and (not args.only or args.only in "bunny_tet"):
            m = meshio.read(tet)
            V = np.asarray(m.points, dtype=float)
            T = np.asarray(m.cells_dict["tetra"], dtype=np.int64)
            assembly_cases(ck, pm, tmp, "bunny_tet", V, T, True)
        else:
            ck.skipped += 1
        good = [s for s in surfaces if not (igl.doublearea(s[1], s[2]) == 0).any()]
        if good:
            # The smallest mesh with at least 1000 vertices (spot in the corpus).
            big = [s for s in good if len(s[1]) >= 1000] or good
            small = min(big, key=lambda s: len(s[1]))
            solver_cases(ck, pm, tmp, small[0], small[1], small[2])
            geodesic_case(ck, pm, tmp, small[0], small[1], small[2])
    print(f"fem: {ck.passed} passed, {ck.failed} failed, {ck.skipped} skipped")
    return 1 if ck.failed else 0


if __name__ == "__main__":
    sys.exit(main())
