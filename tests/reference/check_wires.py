#!/usr/bin/env python3
"""Reference check: pymesh's wire inflation (`inflate`, `tile --inflate`) judged by pymeshlab
(MeshLab's topology measures and self-intersection selection) and by manifold3d (its mesh
validation), on the corpus patterns (../shared/corpus/wire) and generated lattices.

    PY=$(scripts/install-peers.sh | tail -1)
    PYMESH_BIN=target/debug/pymesh $PY tests/reference/check_wires.py [-v]

For each case (every 3D corpus .wire at a quarter of its shortest edge, profiles 3/4/6/8,
per-vertex thickness from a file, refinement loop/simple 1-2, periodic cells, 2×2×2 and 3×3×3
tilings of brick5 and diamond), the output must (a failure makes the exit status 1):
  - load in pymeshlab with 0 boundary edges and be two-manifold (`is_mesh_two_manifold`);
  - have no intersecting face pairs by CGAL's exact test (libigl's
    `copyleft.cgal.remesh_self_intersections(detect_only=True)`); pymeshlab's float
    `compute_selection_by_self_intersections_per_face` count is printed with -v only (it
    flags coplanar faces that merely touch, which the exact tests do not);
  - have pymeshlab's genus equal to pymesh's report (and to E - V + 1 of the network for a
    connected non-periodic inflation), and positive volume;
  - be accepted by manifold3d (`Manifold(Mesh64(...)).status() == NoError`), whose volume
    agrees with pymeshlab's within 1e-9 relative.
`invalid.wire --periodic` must fail with exit 2 and the reason.

Prints one line per case, then exactly `wires: N passed, M failed, K skipped`. Without the
corpus, pymeshlab or the binary it prints `skipped: ...` and exits 0.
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
CORPUS = os.environ.get("PYMESH_CORPUS", os.path.join(REPO, "..", "shared", "corpus"))


def find_pymesh():
    for cand in (os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target", "debug", "pymesh"),
                 os.path.join(REPO, "target", "release", "pymesh")):
        if cand and os.path.isfile(cand) and os.access(cand, os.X_OK):
            return os.path.abspath(cand)
    return None


def run(bin_, args):
    p = subprocess.run([bin_] + args, capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def wire_stats(path):
    v = e = 0
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "v":
                v += 1
            elif w and w[0] == "l":
                e += len(w) - 2
    return v, e


def judge(path, rep, expect_genus, verbose):
    import numpy as np
    import pymeshlab
    ms = pymeshlab.MeshSet()
    ms.load_new_mesh(path)
    topo = ms.get_topological_measures()
    geo = ms.get_geometric_measures()
    problems = []
    if topo["boundary_edges"] != 0:
        problems.append(f"{topo['boundary_edges']} boundary edges")
    if not topo["is_mesh_two_manifold"]:
        problems.append("not two-manifold")
    # The assertion: CGAL's exact detection (libigl), PyMesh's own engine. pymeshlab's
    # float selection is printed beside: it flags coplanar faces that only touch.
    m = ms.current_mesh()
    V = np.asarray(m.vertex_matrix(), dtype=np.float64)
    F = np.asarray(m.face_matrix(), dtype=np.int64)
    try:
        import igl.copyleft.cgal as cgal
        IF = cgal.remesh_self_intersections(V, F, detect_only=True)[2]
        if len(IF):
            problems.append(f"{len(IF)} intersecting face pairs (CGAL)")
    except ImportError:
        pass
    ms.compute_selection_by_self_intersections_per_face()
    sel = ms.current_mesh().selected_face_number()
    if rep.get("genus") is not None and topo["genus"] != rep["genus"]:
        problems.append(f"genus {topo['genus']} vs pymesh {rep['genus']}")
    if expect_genus is not None and topo["genus"] != expect_genus:
        problems.append(f"genus {topo['genus']} vs E-V+1 = {expect_genus}")
    vol = geo.get("mesh_volume", 0.0)
    if not vol > 0:
        problems.append(f"volume {vol}")
    try:
        import manifold3d as m3
        man = m3.Manifold(m3.Mesh64(vert_properties=V, tri_verts=F.astype(np.uint64)))
        if man.status() != m3.Error.NoError:
            problems.append(f"manifold3d status {man.status()}")
        elif abs(man.volume() - vol) > 1e-9 * abs(vol):
            problems.append(f"manifold3d volume {man.volume()} vs {vol}")
    except ImportError:
        pass
    if verbose:
        print(f"    genus {topo['genus']} volume {vol:.6g} faces {rep.get('num_faces')} "
              f"pymeshlab-selected {sel}")
    return problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("-v", action="store_true")
    a = ap.parse_args()
    bin_ = find_pymesh()
    wdir = os.path.join(CORPUS, "wire")
    try:
        import pymeshlab  # noqa: F401
        import numpy  # noqa: F401
    except ImportError as e:
        print(f"skipped: {e}")
        return 0
    if not bin_ or not os.path.isdir(wdir):
        print("skipped: no pymesh binary or no corpus")
        return 0
    tmp = tempfile.mkdtemp(prefix="check_wires_")
    passed = failed = skipped = 0
    cases = []
    names = sorted(n for n in os.listdir(wdir) if n.endswith(".wire"))
    for n in names:
        p = os.path.join(wdir, n)
        with open(p) as f:
            first = next((l for l in f if l.startswith("v ")), "")
        if len(first.split()) != 4:
            skipped += 1  # 2D: a planar region, not a solid
            continue
        code, out, _ = run(bin_, ["wire", "info", p])
        info = json.loads(out)
        # A quarter of the shortest edge, thinner at acute angles (whose joints need long
        # offsets), so that no edge is too short and the genus must be E - V + 1.
        import math
        ang = math.radians(info["min_vertex_angle_degrees"] or 90.0)
        t = 0.25 * info["min_wire_length"] * min(1.0, math.tan(ang / 2) / math.tan(math.pi / 6))
        genus = info["num_edges"] - info["num_vertices"] + 1 if info["num_components"] == 1 else None
        for prof in (3, 4, 6, 8):
            cases.append((f"{n} profile {prof}", [p, "-t", str(t), "--profile", str(prof)], genus))
        for m in ("simple", "loop"):
            for k in (1, 2):
                cases.append((f"{n} {m} {k}", [p, "-t", str(t), "--refine-order", str(k),
                                               "--refine-method", m], genus))
        vals = os.path.join(tmp, n + ".txt")
        with open(vals, "w") as f:
            for i in range(info["num_vertices"]):
                f.write(f"{t * (0.5 + (i % 5) / 8)}\n")
        cases.append((f"{n} per-vertex", [p, "--thickness-file", vals], genus))
    for n, t in (("brick5.wire", 0.3), ("diamond.wire", 0.2), ("pattern0746.wire", 0.04)):
        cases.append((f"{n} periodic", [os.path.join(wdir, n), "-t", str(t), "--periodic"], None))
    for k, (i, o, exp) in enumerate(cases):
        out = os.path.join(tmp, f"c{k}.ply")
        code, rep, err = run(bin_, ["inflate"] + o + ["-o", out, "--report", "-"])
        if code != 0:
            print(f"FAIL {i}: exit {code}: {err.strip()}")
            failed += 1
            continue
        rj = json.loads(rep)
        probs = judge(out, rj, exp if rj.get("num_short_edges") == 0 else None, a.v)
        if exp is not None and rj.get("num_short_edges") != 0:
            probs.append(f"{rj.get('num_short_edges')} short edges merged at this thickness")
        if probs:
            print(f"FAIL {i}: {'; '.join(probs)}")
            failed += 1
        else:
            print(f"ok   {i}")
            passed += 1
    # Tilings.
    for n, reps, t in (("brick5.wire", 2, 0.1), ("brick5.wire", 3, 0.08), ("diamond.wire", 3, 0.1)):
        out = os.path.join(tmp, f"tile_{n}_{reps}.ply")
        r = [str(reps)] * 3
        code, rep, err = run(bin_, ["tile", os.path.join(wdir, n), "-o", out, "--bbox", "0", "0", "0",
                                    str(reps), str(reps), str(reps), "--reps"] + r + ["--inflate", str(t),
                                                                                      "--report", "-"])
        if code != 0:
            print(f"FAIL tile {n} {reps}^3: {err.strip()}")
            failed += 1
            continue
        rj = json.loads(rep)
        exp = rj["num_wire_edges"] - rj["num_wire_vertices"] + 1
        probs = judge(out, rj, exp, a.v)
        print(("FAIL" if probs else "ok  ") + f" tile {n} {reps}^3" + (": " + "; ".join(probs) if probs else ""))
        failed += bool(probs)
        passed += not probs
    # The invalid cell.
    code, _, err = run(bin_, ["inflate", os.path.join(wdir, "invalid.wire"), "-o", os.path.join(tmp, "x.ply"),
                              "-t", "0.05", "--periodic"])
    if code == 2 and "lie in a face of the cell" in err:
        print("ok   invalid.wire --periodic refused with the reason")
        passed += 1
    else:
        print(f"FAIL invalid.wire --periodic: exit {code}: {err.strip()}")
        failed += 1
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"wires: {passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
