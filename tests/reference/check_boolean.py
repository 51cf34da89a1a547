#!/usr/bin/env python3
"""Reference check: pymesh's exact booleans and CSG trees against libigl's exact mesh_boolean
(PyMesh's default engine) and manifold3d.

    PY=$(scripts/install-peers.sh | tail -1)
    $PY tests/reference/check_boolean.py [--pymesh PATH] [--corpus DIR] [--only SUBSTR] [-v] [--keep DIR]

Cases:
  (a) the PyMesh CSG tutorial (ball ∩ box) − (x ∪ y ∪ z) on corpus boolean/csg_*.stl, one
      `pymesh csg` tree;
  (b) the corpus pairs ballA.off/ballB.off and Cray_left.obj/Cray_right.obj under union,
      intersection and difference (`pymesh boolean`);
  (c) unit icospheres at 0 and (0.3, 0.2, 0.1), refinement orders 3 and 4
      (`pymesh generate icosphere`), under all four operations.
(a) and (b) are skipped with a message when the corpus ($PYMESH_CORPUS, else ../shared/corpus
beside the clone) is absent.

For each case pymesh's output must (assertions, a failure makes the exit status 1):
  - be closed, oriented, edge- and vertex-manifold by `pymesh info --self-intersection -x`
    (union, intersection, difference; the symmetric difference is closed but, as libigl's
    "xor", non-manifold by design where the two parts meet: reported, not asserted);
  - have 0 self-intersections by the same report and by libigl's exact detector
    (`remesh_self_intersections(detect_only=True)`) (every operation);
  - enclose the volume of libigl's exact `igl.copyleft.cgal.mesh_boolean` output within 1e-9
    relative (signed volume, divergence theorem, computed here with numpy from each tool's
    arrays);
  - enclose manifold3d's volume within 1e-6 relative where manifold3d accepts the inputs (its
    status is NoError) and its tolerance can resolve the result: manifold3d snaps within a
    tolerance proportional to its inputs' bounding box, so its volume is good to about
    tolerance × area; where that bound exceeds 1e-7 × the volume (the Cray pair: a 1e38 box
    makes its tolerance 3.4e26, against a 2.5e4-sized left part) the difference is printed but
    not asserted.
Relative differences are |V - V_ref| / |V_ref|; against an empty reference (V_ref = 0) they are
|V| / (1e-12·(|V_A| + |V_B|)), at the operands' scale.

Informational (no assertion): libigl's outputs, rounded to doubles as its binding returns them,
are written as binary PLY and checked with `pymesh self-intersections` (exact), libigl's own
detector and a directed-edge count: how many are not valid (self-intersecting or not closed).

Prints a table, then `libigl outputs: ...` and exactly `boolean: N passed, M failed, K skipped`.
With no numpy/libigl or no pymesh binary it prints `skipped: ...` and exits 0.
"""

import argparse
import contextlib
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import warnings

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))

REL_LIBIGL = 1e-9       # issue 6: within 1e-9 relative of libigl's exact mesh_boolean
REL_MANIFOLD = 1e-6     # manifold3d's output is float64 but not exact (it snaps within its tolerance)
ICO_OFFSET = (0.3, 0.2, 0.1)
ICO_ORDERS = (3, 4)
OPS = ("union", "intersection", "difference", "symmetric-difference")
IGL_OP = {"union": "union", "intersection": "intersection", "difference": "minus",
          "symmetric-difference": "xor"}
TIMEOUT = 600           # seconds per pymesh command (the debug build in CI is slow)


def find_pymesh(cli):
    for cand in (cli, os.environ.get("PYMESH_BIN"), os.path.join(REPO, "target", "release", "pymesh"),
                 os.path.join(REPO, "target", "debug", "pymesh")):
        if cand:
            path = shutil.which(cand) or (cand if os.path.isfile(cand) else None)
            if path and os.access(path, os.X_OK):
                return os.path.abspath(path)
    return None


def quiet():
    stack = contextlib.ExitStack()
    stack.enter_context(warnings.catch_warnings())
    warnings.simplefilter("ignore")
    stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
    stack.enter_context(contextlib.redirect_stderr(io.StringIO()))
    return stack


# ----------------------------------------------------------------------------------------------
# Arrays: reading, writing, volume, edges
# ----------------------------------------------------------------------------------------------

PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply_triangles(path):
    """(V, F) of a binary little-endian triangle PLY with any extra scalar properties. pymesh's
    boolean outputs have face properties `source` and `source_face` after the index list, which
    meshio 5.3.5 cannot read ("buffer size must be a multiple of element size")."""
    import numpy as np
    with open(path, "rb") as fh:
        if fh.readline().strip() != b"ply":
            raise ValueError("%s: not a PLY file" % path)
        elems, fmt = [], None
        while True:
            line = fh.readline()
            if not line:
                raise ValueError("%s: no end_header" % path)
            w = line.decode("ascii", "replace").split()
            if not w or w[0] in ("comment", "obj_info"):
                continue
            if w[0] == "end_header":
                break
            if w[0] == "format":
                fmt = w[1]
            elif w[0] == "element":
                elems.append((w[1], int(w[2]), []))
            elif w[0] == "property":
                elems[-1][2].append(w[1:])
        if fmt != "binary_little_endian":
            raise ValueError("%s: %s PLY (only binary_little_endian is read here)" % (path, fmt))
        data = fh.read()
    off, V, F = 0, None, np.zeros((0, 3), np.int64)
    for name, n, props in elems:
        fields, lists = [], []
        for pr in props:
            if pr[0] == "list":
                fields += [("_n_" + pr[3], "<" + PLY_TYPES[pr[1]]), (pr[3], "<" + PLY_TYPES[pr[2]], (3,))]
                lists.append(pr[3])
            else:
                fields.append((pr[1], "<" + PLY_TYPES[pr[0]]))
        dt = np.dtype(fields)
        a = np.frombuffer(data, dtype=dt, count=n, offset=off)
        off += n * dt.itemsize
        if name == "vertex":
            V = np.column_stack([a["x"], a["y"], a["z"]]).astype(np.float64)
        elif name == "face":
            if n and not (a["_n_" + lists[0]] == 3).all():
                raise ValueError("%s: faces that are not triangles" % path)
            F = np.ascontiguousarray(a[lists[0]], dtype=np.int64).reshape(-1, 3)
    return np.ascontiguousarray(V), F


def write_ply(path, V, F):
    """Binary little-endian PLY, double coordinates, int indices."""
    import numpy as np
    V = np.ascontiguousarray(V, dtype="<f8")
    rec = np.zeros(len(F), dtype=[("n", "u1"), ("i", "<i4", (3,))])
    rec["n"] = 3
    rec["i"] = F
    with open(path, "wb") as fh:
        fh.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\n"
                  "property double y\nproperty double z\nelement face %d\n"
                  "property list uchar int vertex_indices\nend_header\n" % (len(V), len(F))).encode())
        fh.write(V.tobytes())
        fh.write(rec.tobytes())


def load_operand(path):
    """The arrays the peers get for an input file: binary PLY by the reader above, the rest by
    meshio (which welds STL corners with exactly equal coordinates, as pymesh does)."""
    import numpy as np
    if path.endswith(".ply"):
        return read_ply_triangles(path)
    import meshio
    with quiet():
        m = meshio.read(path)
    return (np.ascontiguousarray(m.points, dtype=np.float64),
            np.ascontiguousarray(m.cells_dict["triangle"], dtype=np.int64))


def volume(V, F):
    import numpy as np
    if len(F) == 0:
        return 0.0
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def area(V, F):
    import numpy as np
    if len(F) == 0:
        return 0.0
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.linalg.norm(np.cross(b - a, c - a), axis=1).sum() / 2)


def closed_by_edges(F):
    """Closed: every directed edge (a, b) has its opposite (b, a) among the faces' edges."""
    import numpy as np
    if len(F) == 0:
        return True
    d = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]).astype(np.int64)
    m = int(d.max()) + 1
    return bool(np.isin(d[:, 1] * m + d[:, 0], np.unique(d[:, 0] * m + d[:, 1])).all())


# ----------------------------------------------------------------------------------------------
# The tools
# ----------------------------------------------------------------------------------------------

class Pymesh:
    def __init__(self, exe):
        self.exe = exe

    def run(self, argv):
        p = subprocess.run([self.exe] + argv, capture_output=True, text=True, timeout=TIMEOUT)
        if p.returncode != 0:
            raise RuntimeError("pymesh %s: exit %d: %s" % (" ".join(argv[:1]), p.returncode,
                                                          (p.stderr.strip().splitlines() or ["?"])[-1]))
        return p.stdout

    def info(self, path):
        return json.loads(self.run(["info", path, "--self-intersection", "-x"]))

    def self_intersections(self, path):
        return json.loads(self.run(["self-intersections", path]))["num_self_intersections"]


def igl_boolean(operands, op):
    """libigl/CGAL on two operands, or on a CSG tree given as nested tuples (op, [children])."""
    import igl.copyleft.cgal
    A, B = operands
    VC, FC, _ = igl.copyleft.cgal.mesh_boolean(A[0], A[1], B[0], B[1], IGL_OP[op])
    return VC, FC


def is_op(node):
    """A tree node is (op, [children]); a leaf is (V, F)."""
    return isinstance(node, tuple) and isinstance(node[0], str)


def igl_tree(node):
    if not is_op(node):
        return node
    op, children = node
    meshes = [igl_tree(c) for c in children]
    acc = meshes[0]
    for m in meshes[1:]:   # libigl's binding has two operands: N-ary nodes are folded pairwise
        acc = igl_boolean((acc, m), op)
    return acc


def igl_self_intersections(V, F):
    """Intersecting face pairs by libigl's CGAL remesh_self_intersections(detect_only=True)."""
    import igl.copyleft.cgal
    if len(F) == 0:
        return 0
    return len(igl.copyleft.cgal.remesh_self_intersections(V, F, detect_only=True)[2])


def manifold_of(V, F):
    import manifold3d
    import numpy as np
    m = manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.ascontiguousarray(V, dtype=np.float64),
                                              tri_verts=np.ascontiguousarray(F, dtype=np.uint64)))
    return m


def manifold_op(a, b, op):
    if op == "union":
        return a + b
    if op == "intersection":
        return a ^ b
    if op == "difference":
        return a - b
    return (a - b) + (b - a)  # no symmetric difference in manifold3d


def manifold_eval(node):
    """(manifold3d result or None, why not) for operands or a tree; None when an input's status is
    not NoError (manifold3d rejects it)."""
    import manifold3d
    bad = []

    def ev(n):
        if is_op(n):
            op, children = n
            ms = [ev(c) for c in children]
            acc = ms[0]
            for m in ms[1:]:
                acc = manifold_op(acc, m, op)
            return acc
        m = manifold_of(*n)
        if m.status() != manifold3d.Error.NoError:
            bad.append(str(m.status()).split(".")[-1])
        return m
    res = ev(node)
    if bad:
        return None, "rejects an input (%s)" % ", ".join(sorted(set(bad)))
    if res.status() != manifold3d.Error.NoError:
        return None, "result status %s" % res.status()
    import numpy as np
    mesh = res.to_mesh64()
    return (np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts).astype(np.int64),
            res.get_tolerance()), None


# ----------------------------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------------------------

def rel(v, ref, scale):
    """|v - ref| / |ref|; for an empty reference (ref = 0), |v| at the operands' scale."""
    if ref != 0:
        return abs(v - ref) / abs(ref)
    return abs(v) / (1e-12 * scale) if v else 0.0


def fmt_rel(x):
    return "-" if x is None else ("0" if x == 0 else "%.1e" % x)


def run_case(pm, tmp, label, op, pymesh_argv, tree, leaf_arrays, have_manifold, verbose):
    """One case: pymesh's output checked and compared. Returns a row dict."""
    row = {"case": label, "op": op, "problems": [], "notes": []}
    out = os.path.join(tmp, label.replace("/", "_").replace(" ", "_") + "_" + op + ".ply")
    scale = sum(abs(volume(V, F)) for V, F in leaf_arrays)
    # pymesh
    try:
        pm.run(pymesh_argv + ["-o", out])
        info = pm.info(out)
        V, F = read_ply_triangles(out)
    except Exception as e:
        row["problems"].append("pymesh failed: %s" % e)
        return row
    row["faces"] = len(F)
    row["volume"] = vp = volume(V, F)
    flags = {k: info.get(k) for k in ("closed", "oriented", "edge_manifold", "vertex_manifold")}
    row["flags"] = flags
    row["self_int"] = info.get("num_self_intersections")
    if op != "symmetric-difference":
        for k, v in flags.items():
            if v is not True:
                row["problems"].append("pymesh output not %s" % k.replace("_", "-"))
    if row["self_int"] != 0:
        row["problems"].append("pymesh output has %s self-intersections" % row["self_int"])
    row["self_int_igl"] = igl_self_intersections(V, F)
    if row["self_int_igl"] != 0:
        row["problems"].append("pymesh output has %s self-intersecting pairs by libigl's "
                               "remesh_self_intersections" % row["self_int_igl"])
    # libigl (exact inside, rounded to doubles on return)
    try:
        VI, FI = igl_tree(tree)
        row["igl_faces"] = len(FI)
        row["igl_volume"] = vi = volume(VI, FI)
        row["d_igl"] = rel(vp, vi, scale)
        if row["d_igl"] > REL_LIBIGL:
            row["problems"].append("volume %.15g vs libigl %.15g: %.1e relative > %g" % (
                vp, vi, row["d_igl"], REL_LIBIGL))
        ipath = out[:-4] + "_libigl.ply"
        write_ply(ipath, VI, FI)
        row["igl_self_int"] = pm.self_intersections(ipath)
        row["igl_self_int_igl"] = igl_self_intersections(VI, FI)
        row["igl_closed"] = closed_by_edges(FI)
    except Exception as e:
        row["problems"].append("libigl failed: %s: %s" % (type(e).__name__, e))
    # manifold3d
    if have_manifold:
        try:
            res, why = manifold_eval(tree)
        except Exception as e:
            res, why = None, "raised %s: %s" % (type(e).__name__, e)
        if res is None:
            row["mf"] = why
        else:
            vm = volume(res[0], res[1])
            row["mf_volume"] = vm
            row["d_mf"] = rel(vp, vm, scale)
            # manifold3d merges and snaps within its tolerance (relative to the bounding box of
            # its inputs): its volume is only good to ~ tolerance × area. Where that bound alone
            # could exceed the criterion, the difference is reported, not asserted.
            bound = res[2] * area(V, F)
            row["mf_meaningful"] = bound <= 0.1 * REL_MANIFOLD * max(abs(vp), 1e-300)
            if not row["mf_meaningful"]:
                row["notes"].append("manifold3d's tolerance %.3g × area %.3g ≫ 1e-6 × volume: its "
                                    "result is not compared" % (res[2], area(V, F)))
            elif row["d_mf"] > REL_MANIFOLD:
                row["problems"].append("volume %.15g vs manifold3d %.15g: %.1e relative > %g" % (
                    vp, vm, row["d_mf"], REL_MANIFOLD))
    else:
        row["mf"] = "not installed"
    if verbose:
        print("  %s %s: pymesh %s tri vol %.15g; libigl %s vol %s; manifold3d %s" % (
            label, op, row.get("faces"), vp, row.get("igl_faces"), row.get("igl_volume"),
            row.get("mf_volume", row.get("mf"))), flush=True)
    return row


def leaf(path):
    return load_operand(path)


def cases(pm, tmp, corpus, only):
    """(label, op, pymesh argv without -o, tree for the peers, leaf arrays) for every case."""
    out, skipped = [], []
    cdir = os.path.join(corpus, "boolean") if corpus else None
    if not cdir or not os.path.isdir(cdir):
        skipped.append(("(a) CSG tutorial, (b) corpus pairs", "no corpus at %s" % (cdir or corpus)))
    else:
        names = ["csg_ball", "csg_box", "csg_x", "csg_y", "csg_z"]
        paths = {n: os.path.join(cdir, n + ".stl") for n in names}
        if all(os.path.exists(p) for p in paths.values()):
            tree_json = {"difference": [{"intersection": [{"mesh": paths["csg_ball"]},
                                                          {"mesh": paths["csg_box"]}]},
                                        {"union": [{"mesh": paths[n]} for n in ("csg_x", "csg_y", "csg_z")]}]}
            tpath = os.path.join(tmp, "csg_tutorial.json")
            with open(tpath, "w") as fh:
                json.dump(tree_json, fh)
            L = {n: leaf(p) for n, p in paths.items()}
            tree = ("difference", [("intersection", [L["csg_ball"], L["csg_box"]]),
                                   ("union", [L["csg_x"], L["csg_y"], L["csg_z"]])])
            out.append(("csg-tutorial", "(ball∩box)−(x∪y∪z)", ["csg", tpath], tree, list(L.values())))
        else:
            skipped.append(("(a) CSG tutorial", "csg_*.stl missing in %s" % cdir))
        for a, b in (("ballA.off", "ballB.off"), ("Cray_left.obj", "Cray_right.obj")):
            pa, pb = os.path.join(cdir, a), os.path.join(cdir, b)
            if not (os.path.exists(pa) and os.path.exists(pb)):
                skipped.append(("(b) %s/%s" % (a, b), "missing in %s" % cdir))
                continue
            A, B = leaf(pa), leaf(pb)
            for op in ("union", "intersection", "difference"):
                out.append(("%s/%s" % (a.split(".")[0], b.split(".")[0]), op,
                            ["boolean", pa, pb, "--op", op], (op, [A, B]), [A, B]))
    for r in ICO_ORDERS:
        pa = os.path.join(tmp, "ico%d_a.ply" % r)
        pb = os.path.join(tmp, "ico%d_b.ply" % r)
        pm.run(["generate", "icosphere", "--radius", "1", "--center", "0", "0", "0",
                "--refinement-order", str(r), "-o", pa])
        pm.run(["generate", "icosphere", "--radius", "1", "--center"] + ["%r" % c for c in ICO_OFFSET]
               + ["--refinement-order", str(r), "-o", pb])
        A, B = leaf(pa), leaf(pb)
        for op in OPS:
            out.append(("icosphere-r%d" % r, op, ["boolean", pa, pb, "--op", op], (op, [A, B]), [A, B]))
    if only:
        out = [c for c in out if only in c[0] + " " + c[1]]
    return out, skipped


def flag_text(row):
    f = row.get("flags")
    if not f:
        return "-"
    return "/".join("y" if f[k] else "n" for k in ("closed", "oriented", "edge_manifold", "vertex_manifold"))


def igl_valid_text(row):
    if "igl_self_int" not in row:
        return "-"
    bad = []
    if row["igl_self_int"] or row["igl_self_int_igl"]:
        bad.append("%d/%d self-int pairs" % (row["igl_self_int"], row["igl_self_int_igl"]))
    if not row["igl_closed"]:
        bad.append("not closed")
    return "INVALID: " + ", ".join(bad) if bad else "valid"


def render(head, body):
    widths = [max(len(x[i]) for x in [head] + body) for i in range(len(head))]
    lines = ["| " + " | ".join(h.ljust(w) for h, w in zip(head, widths)) + " |",
             "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
    lines += ["| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |" for r in body]
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pymesh", help="pymesh binary (default: $PYMESH_BIN, target/release, target/debug)")
    ap.add_argument("--corpus", help="corpus dir (default: $PYMESH_CORPUS, else ../shared/corpus beside the clone)")
    ap.add_argument("--only", help="only cases whose 'label op' contains SUBSTR")
    ap.add_argument("--keep", help="write the outputs into this directory and keep them")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()

    try:
        import numpy  # noqa: F401
        import igl.copyleft.cgal  # noqa: F401
    except Exception as e:
        print("skipped: numpy/libigl not importable (%s); run scripts/install-peers.sh" % e)
        return 0
    try:
        import manifold3d  # noqa: F401
        have_manifold = True
    except Exception:
        have_manifold = False
        print("note: manifold3d not importable: its column is '-'")
    exe = find_pymesh(args.pymesh)
    if not exe:
        print("skipped: no pymesh binary (--pymesh, $PYMESH_BIN, target/release, target/debug)")
        return 0
    corpus = args.corpus or os.environ.get("PYMESH_CORPUS") or os.path.join(os.path.dirname(REPO), "shared", "corpus")
    pm = Pymesh(exe)
    print("pymesh: %s; corpus: %s" % (exe, corpus if os.path.isdir(corpus) else "absent"), flush=True)

    ctx = contextlib.nullcontext(args.keep) if args.keep else tempfile.TemporaryDirectory(prefix="check_boolean_")
    with ctx as tmp:
        os.makedirs(tmp, exist_ok=True)
        todo, skipped = cases(pm, tmp, corpus, args.only)
        for what, why in skipped:
            print("skip %s: %s" % (what, why))
        rows = [run_case(pm, tmp, label, op, argv, tree, leaves, have_manifold, args.verbose)
                for label, op, argv, tree, leaves in todo]

    head = ["case", "op", "pymesh tri", "closed/oriented/e-manif/v-manif", "self-int pymesh/libigl",
            "pymesh volume", "Δ libigl (≤1e-9)", "Δ manifold3d (≤1e-6)", "libigl tri",
            "libigl output (pymesh's/libigl's detector)", "result"]
    body = []
    for r in rows:
        body.append([r["case"], r["op"], str(r.get("faces", "-")), flag_text(r),
                     "%s/%s" % (r.get("self_int", "-"), r.get("self_int_igl", "-")),
                     "%.12g" % r["volume"] if "volume" in r else "-",
                     fmt_rel(r.get("d_igl")),
                     (fmt_rel(r["d_mf"]) + ("" if r["mf_meaningful"] else " (tol, not asserted)"))
                     if "d_mf" in r else "- (%s)" % r.get("mf", "?"),
                     str(r.get("igl_faces", "-")), igl_valid_text(r),
                     "FAIL" if r["problems"] else "ok"])
    print()
    print(render(head, body))
    print()
    for r in rows:
        for n in r["notes"]:
            print("note: %s %s: %s" % (r["case"], r["op"], n))
        for p in r["problems"]:
            print("FAIL: %s %s: %s" % (r["case"], r["op"], p))
    checked = [r for r in rows if "igl_self_int" in r]
    si = sum(1 for r in checked if r["igl_self_int"])
    nc = sum(1 for r in checked if not r["igl_closed"])
    inval = sum(1 for r in checked if r["igl_self_int"] or r["igl_self_int_igl"] or not r["igl_closed"])
    si_igl = sum(1 for r in checked if r["igl_self_int_igl"])
    print("libigl outputs (exact, rounded to doubles): %d of %d not valid (%d self-intersecting by "
          "pymesh's exact detector, %d by libigl's own; %d not closed); informational" % (
              inval, len(checked), si, si_igl, nc))
    mf_rej = [r for r in rows if "d_mf" not in r]
    if mf_rej:
        print("manifold3d not compared on %d case(s): %s" % (len(mf_rej), "; ".join(
            "%s %s: %s" % (r["case"], r["op"], r.get("mf", "?")) for r in mf_rej)))
    failed = sum(1 for r in rows if r["problems"])
    print("boolean: %d passed, %d failed, %d skipped" % (len(rows) - failed, failed, len(skipped)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
