#!/usr/bin/env python3
"""Reference check: pymesh's outer hulls, layers and cells against libigl's exact
igl.copyleft.cgal.outer_hull, peel_outer_hull_layers and extract_cells (PyMesh's engine).

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_solid.py [--pymesh PATH] [--corpus DIR] [-v]

Cases (each a single mesh, several shells concatenated by `pymesh merge`):
  overlap    unit icospheres of order 3 at 0 and (0.3, 0.2, 0.1);
  nested     icospheres of radii 3, 2, 1 (order 2), one inside the other;
  lens       the overlap pair plus small spheres inside the lens, inside A only and outside;
  inverted   an icosphere with an inside-out smaller one inside, crossing a third;
  balls      corpus boolean/ballA.off + ballB.off (skipped without the corpus).

For each case (a failure makes the exit status 1):
  - `pymesh outer-hull` is closed, has 0 self-intersections (pymesh's exact detector) and
    encloses the volume of libigl's outer_hull within 1e-9 relative;
  - on the mesh resolved by `pymesh resolve-self-intersection` (libigl's layer and cell
    functions want resolved input): `pymesh cells` finds as many cells as libigl's
    extract_cells, and the two labellings of the faces' positive sides agree up to renaming
    the cells (one bijection for all faces); `pymesh outer-hull --all-layers` peels as many
    layers as peel_outer_hull_layers, with the same number of faces in each.
Prints a table and exactly `solid: N passed, M failed, K skipped`. With no numpy/libigl or no
pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import json
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from check_boolean import (Pymesh, closed_by_edges, find_pymesh, quiet,  # noqa: E402
                           read_ply_triangles, volume)

REPO = os.path.dirname(os.path.dirname(HERE))
REL = 1e-9


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pymesh")
    ap.add_argument("--corpus", default=os.environ.get("PYMESH_CORPUS",
                                                       os.path.join(REPO, "..", "shared", "corpus")))
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()
    try:
        import numpy as np
        with quiet():
            import igl.copyleft.cgal as cg
    except ImportError as e:
        print("skipped: %s" % e)
        return 0
    exe = find_pymesh(args.pymesh)
    if not exe:
        print("skipped: no pymesh binary")
        return 0
    pm = Pymesh(exe)
    tmp = tempfile.mkdtemp(prefix="pymesh-solid-")
    p = lambda name: os.path.join(tmp, name)  # noqa: E731

    def sphere(name, r, c, order):
        pm.run(["generate", "icosphere", "--radius", repr(r), "--center"] + [repr(x) for x in c]
               + ["--refinement-order", str(order), "-o", p(name)])
        return p(name)

    def flip(src, dst):
        V, F = read_ply_triangles(src)
        from check_boolean import write_ply
        write_ply(dst, V, F[:, [0, 2, 1]])
        return dst

    cases = []
    a = sphere("a.ply", 1.0, (0, 0, 0), 3)
    b = sphere("b.ply", 1.0, (0.3, 0.2, 0.1), 3)
    cases.append(("overlap", [a, b]))
    cases.append(("nested", [sphere("n%d.ply" % r, float(r), (0.05 * r, 0, 0), 2) for r in (3, 2, 1)]))
    cases.append(("lens", [a, b, sphere("l1.ply", 0.1, (0.2, 0.1, 0.05), 1),
                           sphere("l2.ply", 0.1, (-0.7, 0, 0), 1), sphere("l3.ply", 0.1, (3, 0, 0), 1)]))
    inner = flip(sphere("i.ply", 0.5, (0.1, 0, 0), 2), p("i_flipped.ply"))
    cases.append(("inverted", [sphere("o.ply", 1.5, (0, 0, 0), 2), inner,
                               sphere("x.ply", 0.4, (0.6, 0.3, 0), 2)]))
    balls = [os.path.join(args.corpus, "boolean", n) for n in ("ballA.off", "ballB.off")]
    skipped = 0
    if all(os.path.isfile(f) for f in balls):
        cases.append(("balls", balls))
    else:
        print("balls: skipped (no corpus at %s)" % args.corpus)
        skipped += 1

    rows, passed, failed = [], 0, 0
    for label, parts in cases:
        problems = []
        try:
            src = p(label + ".ply")
            pm.run(["merge"] + parts + ["-o", src])
            V, F = read_ply_triangles(src)
            # Outer hull vs libigl's.
            pm.run(["outer-hull", src, "-o", p(label + "_hull.ply")])
            HV, HF = read_ply_triangles(p(label + "_hull.ply"))
            with quiet():
                IV, IF, _, _ = cg.outer_hull(V, F)
            v_ours, v_igl = volume(HV, HF), volume(IV, IF)
            r = abs(v_ours - v_igl) / abs(v_igl)
            if r > REL:
                problems.append("hull volume %.17g vs libigl %.17g (rel %.1e)" % (v_ours, v_igl, r))
            if not closed_by_edges(HF):
                problems.append("hull not closed")
            n_si = pm.info(p(label + "_hull.ply"))["num_self_intersections"]
            if n_si:
                problems.append("hull has %d self-intersections" % n_si)
            # Cells and layers on the resolved mesh.
            res = p(label + "_resolved.ply")
            pm.run(["resolve-self-intersection", src, "-o", res])
            RV, RF = read_ply_triangles(res)
            rep = json.loads(pm.run(["cells", res, "-o", p(label + "_cells.ply"), "--maps", "--report", "-"]))
            with quiet():
                n_igl, cells_igl = cg.extract_cells(RV, RF)
            if rep["num_cells"] != n_igl:
                problems.append("%d cells, libigl %d" % (rep["num_cells"], n_igl))
            else:
                m = {}
                for f, c in zip(rep["source_face"], rep["cells"]):
                    if m.setdefault(c, int(cells_igl[f, 0])) != int(cells_igl[f, 0]):
                        problems.append("cell %d is two of libigl's cells" % c)
                        break
                if len(set(m.values())) != len(m):
                    problems.append("two cells are one of libigl's")
            lrep = json.loads(pm.run(["outer-hull", src, "-o", p(label + "_layer.ply"), "--all-layers",
                                      "--report", "-"]))
            ours = [e["num_faces"] for e in lrep["layers"]]
            with quiet():
                I, _, n_peels = cg.peel_outer_hull_layers(RV, RF)
            theirs = [int((I == k).sum()) for k in range(int(n_peels))]
            if ours != theirs:
                problems.append("layers %s, libigl %s" % (ours, theirs))
            row = (label, len(F), len(HF), "%.1e" % r, "%d/%d" % (rep["num_cells"], n_igl),
                   "%s / %s" % (ours, theirs))
        except Exception as e:  # a tool failing is a failed case, with its message
            problems.append(str(e))
            row = (label, "-", "-", "-", "-", "-")
        rows.append(row + ("ok" if not problems else "; ".join(problems),))
        if problems:
            failed += 1
        else:
            passed += 1
    head = ("case", "faces", "hull faces", "hull vol rel", "cells ours/igl", "layer faces ours / igl", "result")
    widths = [max(len(str(x[i])) for x in rows + [head]) for i in range(len(head))]
    for r in [head] + rows:
        print("  ".join(str(x).ljust(w) for x, w in zip(r, widths)))
    print("solid: %d passed, %d failed, %d skipped" % (passed, failed, skipped))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
