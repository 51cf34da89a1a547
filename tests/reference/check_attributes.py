#!/usr/bin/env python3
"""Reference check: pymesh's predefined attributes against libigl and pymeshlab on corpus meshes.

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_attributes.py [--pymesh PATH] [--corpus DIR] [-v]

For each mesh of MESHES, `pymesh attribute FILE -o OUT.msh --add <ATTRS>` writes the mesh and its
attributes as Gmsh 2.2 ASCII (shortest round-trip decimals); meshio reads it back, so the
reference tools see exactly the vertices and triangles pymesh holds. Then, with the same
definitions (pymesh-anchor.md §6):

| pymesh attribute | libigl | tolerance |
|---|---|---|
| face_area | doublearea / 2 | 1e-9 relative |
| face_normal | per_face_normals | 1e-9 (unit vectors) |
| vertex_normal (area-weighted) | per_vertex_normals(..., AREA) | 1e-9 (unit vectors) |
| vertex_voronoi_area (mixed Voronoi, Meyer et al.) | diagonal of massmatrix(..., VORONOI) | 1e-9 relative |
| vertex_laplacian (Σ ½cot·(vᵢ−vⱼ)) | −cotmatrix · V | 1e-9 of the row's scale |
| vertex_gaussian_curvature (angle defect / Voronoi area) | gaussian_curvature / Voronoi area | 1e-9 of the row's scale |
| vertex_mean_curvature (½‖L‖/A, signed by L·n) | ½‖M⁻¹·cotmatrix·V‖, signed by the same rule | 1e-9 of the row's scale |

"Relative" is |a−b| ≤ 1e-9·|b|; "of the row's scale" is |a−b| ≤ 1e-9·(|b| + s) with s the
mean |b| over the mesh: the Laplacian and curvatures cancel to ~0 at flat vertices, where a
plain relative test is meaningless. Vertices that no face uses are skipped (their Voronoi area
is 0 and the curvatures undefined in both tools).

pymeshlab's discrete curvatures (`compute_scalar_by_discrete_curvature_per_vertex`, Meyer et al.,
the same formulas) are compared on interior vertices: their sign must agree wherever
|value| is above 1e-3 of the mesh's mean, and the median of |ours − theirs| / (|theirs| + mean
|theirs|) must be below 1e-4. MeshLab computes in float32, so bitwise agreement is not expected,
and near-flat vertices (CAD parts such as fandisk) have angle defects at float32 rounding level,
hence the mean in the denominator.

Prints one line per check and closes with `attributes: N passed, M failed, K skipped`; exits 1 if
any check failed. Skips (exit 0) when the corpus, the peers or the pymesh binary are missing.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

# Closed and open triangle meshes of the corpus (MANIFEST.tsv), small to large.
MESHES = [
    "surface_clean/spot_triangulated.obj",
    "surface_clean/fandisk.off",
    "surface_clean/bunny_closed.off",
    "surface_clean/fertility.off",
    "surface_clean/armadillo.obj",
    "surface_dirty/camelhead.off",
    "ply/fuze_texcoord.ply",
]

ATTRS = ["face_area", "face_normal", "vertex_normal", "vertex_voronoi_area", "vertex_laplacian",
         "vertex_gaussian_curvature", "vertex_mean_curvature"]

TOL = 1e-9

results = {"passed": 0, "failed": 0, "skipped": 0}


def report(ok, msg, verbose=True):
    if ok is None:
        results["skipped"] += 1
        print("skip " + msg)
    elif ok:
        results["passed"] += 1
        if verbose:
            print("ok " + msg)
    else:
        results["failed"] += 1
        print("FAIL: " + msg)


def find_pymesh(cli):
    for cand in [cli, os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target/release/pymesh"),
                 os.path.join(REPO, "target/debug/pymesh")]:
        if cand and os.path.isfile(cand) and os.access(cand, os.X_OK):
            return cand
    return None


def compare(np, name, got, want, scale_mode, mask=None):
    """Largest violation ratio |a-b| / allowed (≤ 1 passes), and where."""
    got = np.asarray(got, dtype=float).reshape(len(want), -1)
    want = np.asarray(want, dtype=float).reshape(len(want), -1)
    if mask is not None:
        got, want = got[mask], want[mask]
    if got.shape != want.shape:
        return float("inf"), "shape %s vs %s" % (got.shape, want.shape)
    err = np.abs(got - want)
    if scale_mode == "relative":
        allowed = TOL * np.abs(want)
    elif scale_mode == "unit":
        allowed = np.full_like(want, TOL)
    else:  # row scale
        s = np.mean(np.abs(want)) if want.size else 0.0
        allowed = TOL * (np.abs(want) + s)
    allowed = np.maximum(allowed, 1e-300)
    ratio = err / allowed
    if ratio.size == 0:
        return 0.0, "empty"
    i = int(np.argmax(ratio))
    r, c = divmod(i, ratio.shape[1])
    return float(ratio.flat[i]), "row %d: %.17g vs %.17g" % (r, got[r, c], want[r, c])


def check_mesh(np, igl, meshio, pymeshlab, exe, path, rel, verbose):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.msh")
        cmd = [exe, "attribute", path, "-o", out, "--ascii", "--add", ",".join(ATTRS)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            report(False, "%s: pymesh attribute failed: %s" % (rel, r.stderr.strip()))
            return
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            m = meshio.read(out)
    V = np.ascontiguousarray(m.points[:, :3], dtype=float)
    tris = [c.data for c in m.cells if c.type == "triangle"]
    if not tris:
        report(None, "%s: no triangles" % rel)
        return
    F = np.ascontiguousarray(np.vstack(tris), dtype=np.int64)
    pd, cd = m.point_data, {k: np.vstack(v) for k, v in m.cell_data.items()}
    missing = [a for a in ATTRS if a not in pd and a not in cd]
    if missing:
        report(False, "%s: attributes missing from the output: %s" % (rel, missing))
        return
    used = np.zeros(len(V), dtype=bool)
    used[F.ravel()] = True

    area = igl.doublearea(V, F) / 2.0
    fnorm = igl.per_face_normals(V, F, np.array([0.0, 0.0, 0.0]))
    vnorm = igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA)
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    A = M.diagonal()
    L = igl.cotmatrix(V, F)
    lap = -(L @ V)
    K = igl.gaussian_curvature(V, F)
    with np.errstate(divide="ignore", invalid="ignore"):
        gauss = K / A
        H = 0.5 * np.linalg.norm(lap, axis=1) / A
    H = np.where(np.einsum("ij,ij->i", lap, vnorm) < 0, -H, H)

    checks = [
        ("face_area", cd["face_area"], area, "relative", None),
        ("face_normal", cd["face_normal"], fnorm, "unit", None),
        ("vertex_normal", pd["vertex_normal"], vnorm, "unit", used),
        ("vertex_voronoi_area", pd["vertex_voronoi_area"], A, "relative", used),
        ("vertex_laplacian", pd["vertex_laplacian"], lap, "row", used),
        ("vertex_gaussian_curvature", pd["vertex_gaussian_curvature"], gauss, "row", used),
        ("vertex_mean_curvature", pd["vertex_mean_curvature"], H, "row", used),
    ]
    for name, got, want, mode, mask in checks:
        ratio, where = compare(np, name, got, want, mode, mask)
        report(ratio <= 1.0, "%s %s vs libigl: max error %.3g of the tolerance (%s)"
               % (rel, name, ratio, where), verbose)

    if pymeshlab is None:
        report(None, "%s: pymeshlab not installed" % rel)
        return
    # pymeshlab on the same vertices and triangles; interior vertices only.
    boundary = np.zeros(len(V), dtype=bool)
    edges = np.sort(np.vstack([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    uniq, counts = np.unique(edges, axis=0, return_counts=True)
    boundary[uniq[counts == 1].ravel()] = True
    interior = used & ~boundary
    for kind, ours in (("Gaussian Curvature", pd["vertex_gaussian_curvature"]),
                       ("Mean Curvature", pd["vertex_mean_curvature"])):
        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(V, F.astype(np.int32)))
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
        theirs = ms.current_mesh().vertex_scalar_array()
        ours = np.asarray(ours, dtype=float).ravel()
        o, t = ours[interior], theirs[interior]
        big = np.abs(t) > 1e-3 * np.mean(np.abs(t))
        sign_ok = np.mean(np.sign(o[big]) == np.sign(t[big])) if big.any() else 1.0
        scale = np.mean(np.abs(t)) if t.size else 0.0
        with np.errstate(divide="ignore", invalid="ignore"):
            relerr = (np.median(np.abs(o[big] - t[big]) / (np.abs(t[big]) + scale))
                      if big.any() else 0.0)
        report(sign_ok == 1.0 and relerr < 1e-4,
               "%s %s vs pymeshlab: signs agree on %.4f%% of %d vertices, median scaled "
               "difference %.2e" % (rel, kind, 100 * sign_ok, int(big.sum()), relerr), verbose)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pymesh")
    ap.add_argument("--corpus", default=os.environ.get(
        "PYMESH_CORPUS", os.path.join(REPO, "..", "shared", "corpus")))
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    exe = find_pymesh(args.pymesh)
    if exe is None:
        print("skipped: no pymesh binary (build it, or give --pymesh / PYMESH_BIN)")
        return 0
    if not os.path.isfile(os.path.join(args.corpus, "MANIFEST.tsv")):
        print("skipped: corpus not found at %s" % args.corpus)
        return 0
    try:
        import numpy as np
        import igl
        import meshio
    except ImportError as e:
        print("skipped: %s (run scripts/install-peers.sh)" % e)
        return 0
    try:
        import pymeshlab
    except ImportError:
        pymeshlab = None
    for rel in MESHES:
        path = os.path.join(args.corpus, rel)
        if not os.path.isfile(path):
            report(None, "%s: not in the corpus" % rel)
            continue
        check_mesh(np, igl, meshio, pymeshlab, exe, path, rel, args.verbose or True)
    print("attributes: %d passed, %d failed, %d skipped"
          % (results["passed"], results["failed"], results["skipped"]))
    return 1 if results["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
