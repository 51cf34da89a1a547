#!/usr/bin/env python3
"""Side-by-side benchmarks: the pymesh binary against the peer libraries, same workloads, one run.

    PY=$(scripts/install-peers.sh | tail -1)
    $PY bench/run.py [--quick] [--only PATTERN] [--pymesh PATH] [--runs N] [--list]

Every workload's inputs are generated first, outside the timer, into bench/out/ (gitignored;
inputs are cached there between runs). Then pymesh (a subprocess of the binary, so its times
include process start-up: see the `startup` row) and each installed peer (an in-process Python
call) are timed: one warm-up, then the best of 3 runs; a warm-up over 1 s is followed by one timed
run only, and one over 8 s is the only sample. The table gives pymesh/peer ratios (< 1: pymesh is
faster). Results also go to bench/out/results.json.

Adding a workload: call `register(Workload(...))` with a `prepare` (makes inputs, returns a dict),
a `pymesh` argv builder and a `peers` dict of callables; see the registrations at the bottom.
"""

import argparse
import contextlib
import datetime
import fnmatch
import importlib
import importlib.metadata
import io
import json
import math
import os
import platform
import shutil
import itertools
import subprocess
import sys
import time
import warnings
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
OUT = os.path.join(HERE, "out")
INPUTS = os.path.join(OUT, "inputs")
WORK = os.path.join(OUT, "work")
PEER_MODULES = ("trimesh", "meshio", "pymeshlab", "libigl", "manifold3d", "scipy")
INPUT_VERSION = "1"  # bump when the generated inputs change, to invalidate the cache
FULL = False         # --full: also the peers a workload runs only then (Workload.full_only)
PYMESH_TIMEOUT = 600.0  # --timeout: a pymesh run still going after this many seconds is killed


# ----------------------------------------------------------------------------------------------
# Registry
# ----------------------------------------------------------------------------------------------

@dataclass
class Workload:
    name: str                                   # "group/variant", matched by --only
    prepare: Callable[[], dict]                 # makes inputs (untimed); returns a dict `p` with
                                                # at least "size" (text); optionally "bytes"
    pymesh: Callable[[dict], List[str]]         # p -> argv after the binary
    peers: Dict[str, Callable[[dict], object]]  # peer name -> callable(p), timed in-process
    quick: bool = True                          # part of --quick runs
    mbps: Optional[str] = None                  # "input" or "output": MB/s from that file's size
    note: str = ""
    cleanup: Optional[Callable[[dict], None]] = None  # after each sample (e.g. remove outputs)
    requires: Dict[str, str] = field(default_factory=dict)  # peer name -> module it needs
    elem_rate: Optional[str] = None             # e.g. "tet": also report p["elems"]/s ("Mtet/s")
    target: Optional[tuple] = None              # (MB/s, label, stated?) that pymesh should reach
    check_input: Optional[str] = None           # who wrote the input ("meshio"): a pymesh failure
                                                # on it is recorded in the row's note
    verify: Optional[Callable[[dict], Optional[str]]] = None  # p -> problem with pymesh's output
    report_time: Optional[str] = None           # time pymesh by this key of its report's
                                                # "timings" (file p["report"]), not the wall time
    full_only: Dict[str, str] = field(default_factory=dict)  # peer -> why it runs only with --full
    mem_target: Optional[float] = None          # pymesh peak RSS <= this x p["input_bytes"]
    rate_target: Optional[tuple] = None         # (elements/s, label) that pymesh should reach


WORKLOADS: List[Workload] = []


def register(w: Workload) -> Workload:
    WORKLOADS.append(w)
    return w


def peer_module(peer):
    """The Python module behind a peer column ('trimesh-weld' is trimesh, 'libigl' is igl)."""
    base = peer.split("-")[0]
    return {"libigl": "igl"}.get(base, base)


# ----------------------------------------------------------------------------------------------
# Inputs
# ----------------------------------------------------------------------------------------------

def quiet():
    """Silence the peers' warnings and prints (meshio's int64->int32 cast, STL overflow)."""
    stack = contextlib.ExitStack()
    stack.enter_context(warnings.catch_warnings())
    warnings.simplefilter("ignore")
    stack.enter_context(contextlib.redirect_stdout(io.StringIO()))
    stack.enter_context(contextlib.redirect_stderr(io.StringIO()))  # meshio's "Warning: ..." lines
    return stack


def torus(nu, nv, R=1.0, r=0.4):
    """A closed, outward-oriented torus grid: nu*nv vertices, 2*nu*nv triangles."""
    import numpy as np
    u = 2 * np.pi * np.arange(nu) / nu
    v = 2 * np.pi * np.arange(nv) / nv
    uu, vv = np.meshgrid(u, v, indexing="ij")
    V = np.stack([(R + r * np.cos(vv)) * np.cos(uu), (R + r * np.cos(vv)) * np.sin(uu),
                  r * np.sin(vv)], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    F = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                        np.stack([a, c, d], -1).reshape(-1, 3)]).astype(np.int64)
    p0, p1, p2 = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    if np.einsum("ij,ij->i", p0, np.cross(p1, p2)).sum() < 0:
        F = F[:, [0, 2, 1]]
    return V, F


TORUS_FORMATS = {
    # key: (extension, meshio file_format, binary flag or None, label)
    "stl-binary": (".stl", "stl", True, "binary STL"),
    "ply-binary": (".ply", "ply", True, "binary PLY"),
    "ply-ascii": (".ply", "ply", False, "ASCII PLY"),
    "obj": (".obj", "obj", None, "OBJ"),
    "off": (".off", "off", None, "OFF"),
}
# Formats pymeshlab does not read; meshio reads and writes them (and trimesh reads them through
# meshio). key: (extension, meshio file_format, binary flag or None, label, pymesh write flags,
# binary encoding?)
MESHIO_FORMATS = {
    "msh22-binary": (".msh", "gmsh22", True, "MSH 2.2 binary", [], True),
    "msh22-ascii": (".msh", "gmsh22", False, "MSH 2.2 ASCII", ["--ascii"], False),
    "msh41-binary": (".msh", "gmsh", True, "MSH 4.1 binary", ["--msh-version", "4.1"], True),
    "msh41-ascii": (".msh", "gmsh", False, "MSH 4.1 ASCII", ["--msh-version", "4.1", "--ascii"], False),
    "medit-mesh": (".mesh", "medit", None, "MEDIT .mesh", [], False),
    "medit-meshb": (".meshb", "medit", None, "MEDIT .meshb", [], True),
    "tetgen": (".node", "tetgen", None, "TetGen .node/.ele", [], False),  # tets only
}
SURFACE_MESHIO_FORMATS = [f for f in MESHIO_FORMATS if f != "tetgen"]
VOLUME_FORMATS = list(MESHIO_FORMATS)


def format_spec(fmt):
    """(extension, meshio file_format, meshio binary flag) of a TORUS_FORMATS/MESHIO_FORMATS key."""
    spec = TORUS_FORMATS.get(fmt) or MESHIO_FORMATS[fmt]
    return spec[0], spec[1], spec[2]


def meshio_kw(fmt):
    _, mfmt, binary = format_spec(fmt)
    kw = {"file_format": mfmt}
    if binary is not None:
        kw["binary"] = binary
    return kw


def siblings(path):
    """The files a mesh path stands for: x.node is x.node + x.ele (+ x.face, which pymesh writes)."""
    if path.endswith(".node"):
        stem = path[:-len(".node")]
        return [path] + [stem + e for e in (".ele", ".face") if os.path.exists(stem + e)]
    return [path]


def file_bytes(path):
    return sum(os.path.getsize(f) for f in siblings(path) if os.path.exists(f))


TORUS_GRID = (1024, 512)   # 524,288 vertices, 1,048,576 triangles
_torus_cache = {}


def torus_file(fmt, grid=TORUS_GRID):
    """The ≥1M-triangle torus written in `fmt` by meshio (cached in bench/out/inputs)."""
    ext, mfmt, binary = format_spec(fmt)
    nu, nv = grid
    path = os.path.join(INPUTS, "torus_%dx%d_%s%s" % (nu, nv, fmt, ext))
    stamp = path + ".ok"
    want = "v%s %d %d %s" % (INPUT_VERSION, nu, nv, fmt)
    if os.path.exists(path) and os.path.exists(stamp) and open(stamp).read() == want:
        return path
    import meshio
    if grid not in _torus_cache:
        _torus_cache[grid] = torus(nu, nv)
    V, F = _torus_cache[grid]
    os.makedirs(INPUTS, exist_ok=True)
    log("  generating %s (%d triangles) ..." % (os.path.basename(path), len(F)))
    kw = {} if binary is None else {"binary": binary}
    with quiet():
        # int32 indices: meshio's PLY writer would cast (and warn) anyway.
        meshio.write(path + ".tmp" + ext, meshio.Mesh(V, [("triangle", F.astype("int32"))]),
                     file_format=mfmt, **kw)
    os.replace(path + ".tmp" + ext, path)
    with open(stamp, "w") as fh:
        fh.write(want)
    return path


# --- the ~1M-tet volume: pymesh generate box --num-samples 56 (6·56³ tets), then meshio's copies
BOX_N = 56                 # 57³ = 185,193 vertices, 6·56³ = 1,053,696 tets
PYMESH_EXE = None          # set by main(); the volume base is made with it when there is one


def box_tets(n):
    """numpy fallback for `pymesh generate box` (no binary): the unit cube, n³ cells, 6 Kuhn tets each."""
    import numpy as np
    g = np.linspace(0.0, 1.0, n + 1)
    V = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)
    i, j, k = [a.ravel() for a in np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")]
    corner = {b: ((i + (b & 1)) * (n + 1) + j + ((b >> 1) & 1)) * (n + 1) + k + ((b >> 2) & 1)
              for b in range(8)}
    T = []
    for perm in itertools.permutations(range(3)):
        path, cur = [0], 0
        for a in perm:
            cur |= 1 << a
            path.append(cur)
        T.append(np.stack([corner[b] for b in path], -1))
    T = np.concatenate(T)
    a, b, c, d = (V[T[:, m]] for m in range(4))
    neg = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) < 0
    T[neg] = T[neg][:, [0, 2, 1, 3]]
    return V, T


def volume_base():
    """The tet mesh as `pymesh generate box` writes it (MSH 2.2 binary, with a cell_index field)."""
    path = os.path.join(INPUTS, "box%d_generated.msh" % BOX_N)
    stamp = path + ".ok"
    want = "v%s box %d %s" % (INPUT_VERSION, BOX_N, "pymesh" if PYMESH_EXE else "numpy")
    if os.path.exists(path) and os.path.exists(stamp) and open(stamp).read() == want:
        return path
    os.makedirs(INPUTS, exist_ok=True)
    tmp = path + ".tmp.msh"
    if PYMESH_EXE:
        log("  generating %s: pymesh generate box --num-samples %d ..." % (os.path.basename(path), BOX_N))
        subprocess.run([PYMESH_EXE, "generate", "box", "--num-samples", str(BOX_N), "-o", tmp],
                       check=True, stdout=subprocess.DEVNULL)
    else:
        log("  generating %s with numpy (no pymesh binary) ..." % os.path.basename(path))
        import meshio
        V, T = box_tets(BOX_N)
        with quiet():
            meshio.write(tmp, meshio.Mesh(V, [("tetra", T.astype("int32"))]), file_format="gmsh22",
                         binary=True)
    os.replace(tmp, path)
    with open(stamp, "w") as fh:
        fh.write(want)
    return path


def volume_file(fmt):
    """The tet mesh re-written by meshio in `fmt` (points + tets only, int32 indices), cached."""
    ext = format_spec(fmt)[0]
    path = os.path.join(INPUTS, "box%d_%s%s" % (BOX_N, fmt, ext))
    stamp = path + ".ok"
    base = volume_base()
    want = "v%s box %d %s <- %s" % (INPUT_VERSION, BOX_N, fmt, open(base + ".ok").read())
    if all(os.path.exists(f) for f in siblings(path) + [stamp]) and open(stamp).read() == want \
            and (ext != ".node" or os.path.exists(path[:-5] + ".ele")):
        return path
    import meshio
    log("  generating %s (meshio, from %s) ..." % (os.path.basename(path), os.path.basename(base)))
    with quiet():
        m = meshio.read(base)
        m = meshio.Mesh(m.points, [("tetra", m.cells_dict["tetra"].astype("int32"))])
        if ext == ".node":  # meshio's tetgen writer takes the .node name and adds the .ele
            meshio.write(path, m, **meshio_kw(fmt))
        else:
            meshio.write(path + ".tmp" + ext, m, **meshio_kw(fmt))
            os.replace(path + ".tmp" + ext, path)
    with open(stamp, "w") as fh:
        fh.write(want)
    return path


def size_text(tris, nbytes=None, verts=None, unit="tri"):
    s = "%s %s" % (human_count(tris), unit)
    if verts is not None:
        s += ", %s vert" % human_count(verts)
    if nbytes is not None:
        s += ", %.1f MB" % (nbytes / 1e6)
    return s


def human_count(n):
    if n >= 1e6:
        return "%.2fM" % (n / 1e6)
    if n >= 1e4:
        return "%.0fk" % (n / 1e3)
    return str(n)


# ----------------------------------------------------------------------------------------------
# Timing
# ----------------------------------------------------------------------------------------------

class Failed(Exception):
    pass


def time_it(fn, max_runs, cleanup=None):
    """1 warm-up + best of max_runs (1 if the warm-up took > 1 s, none if > 8 s)."""
    samples = []
    t0 = time.perf_counter()
    r = fn()
    warm = float(r) if isinstance(r, Elapsed) else time.perf_counter() - t0
    if cleanup:
        cleanup()
    runs = 0 if warm > 8 else (1 if warm > 1 else max_runs)
    if runs == 0:
        samples = [warm]
    for _ in range(runs):
        t0 = time.perf_counter()
        r = fn()
        samples.append(float(r) if isinstance(r, Elapsed) else time.perf_counter() - t0)
        if cleanup:
            cleanup()
    return {"best": min(samples), "samples": samples, "warmup": warm}


# pymesh runs go through a small spawner process started before the harness grows. On Linux a
# child's ru_maxrss is at least its parent's peak RSS at the fork (exec records the old address
# space's high-water mark), so a pymesh spawned straight from this process, which holds the peers'
# meshes, would report the harness's peak, not its own. The spawner's own RSS (~10 MB) is the floor.
SPAWNER_SRC = r"""
import json, os, sys, time
d = os.path.join(os.environ.get("TMPDIR") or "/tmp", "pymesh-bench-spawn-%d" % os.getpid())
os.makedirs(d, exist_ok=True)
out, err = os.path.join(d, "stdout"), os.path.join(d, "stderr")
flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC
import signal, threading
for line in sys.stdin:
    job = json.loads(line)
    if job is None:
        break
    argv, timeout = job["argv"], job.get("timeout")
    acts = [(os.POSIX_SPAWN_OPEN, 0, os.devnull, os.O_RDONLY, 0),
            (os.POSIX_SPAWN_OPEN, 1, out, flags, 0o600), (os.POSIX_SPAWN_OPEN, 2, err, flags, 0o600)]
    try:
        t0 = time.perf_counter()
        pid = os.posix_spawn(argv[0], argv, os.environ, file_actions=acts)
        killed = []
        timer = None
        if timeout:
            def kill(pid=pid):
                killed.append(True)
                os.kill(pid, signal.SIGKILL)
            timer = threading.Timer(timeout, kill)
            timer.start()
        _, status, ru = os.wait4(pid, 0)
        t = time.perf_counter() - t0
        if timer:
            timer.cancel()
        msg = ""
        code = os.waitstatus_to_exitcode(status)
        if killed:
            msg = "killed after the %g s timeout (--timeout)" % timeout
        elif code != 0:
            for f in (err, out):
                lines = open(f, errors="replace").read().strip().splitlines()
                if lines:
                    msg = lines[-1][:200]
                    break
        res = {"t": t, "rss": ru.ru_maxrss * 1024, "code": code, "msg": msg}
    except OSError as e:
        res = {"t": None, "rss": None, "code": -1, "msg": "spawn failed: %s" % e}
    sys.stdout.write(json.dumps(res) + "\n")
    sys.stdout.flush()
for f in (out, err):
    if os.path.exists(f):
        os.remove(f)
os.rmdir(d)
"""
_spawner = None


def spawner():
    global _spawner
    if _spawner is None or _spawner.poll() is not None:
        _spawner = subprocess.Popen([sys.executable, "-S", "-c", SPAWNER_SRC], stdin=subprocess.PIPE,
                                    stdout=subprocess.PIPE, text=True, bufsize=1)
    return _spawner


def stop_spawner():
    global _spawner
    if _spawner is not None and _spawner.poll() is None:
        _spawner.stdin.write("null\n")
        _spawner.stdin.close()
        _spawner.wait()
    _spawner = None


class Elapsed(float):
    """A run's own duration, measured where it ran (the spawner): time_it uses it as the sample."""


def pymesh_call(exe, argv, rss=None):
    """A callable running `exe argv` to completion (through the spawner). It returns the run's wall
    time (spawn to wait4); each run's peak RSS in bytes (wait4's ru_maxrss of that one child) is
    appended to `rss`."""
    def run():
        sp = spawner()
        sp.stdin.write(json.dumps({"argv": [exe] + argv, "timeout": PYMESH_TIMEOUT}) + "\n")
        line = sp.stdout.readline()
        if not line:
            raise Failed("the spawner process died")
        res = json.loads(line)
        if rss is not None and res["rss"] is not None:
            rss.append(res["rss"])
        if res["code"] != 0:
            raise Failed("exit %d: %s" % (res["code"], res["msg"]))
        return Elapsed(res["t"])
    return run


def fmt_time(t):
    if t is None:
        return "-"
    if t >= 1:
        return "%.2f s" % t
    if t >= 1e-3:
        return "%.1f ms" % (t * 1e3)
    return "%.0f µs" % (t * 1e6)


# ----------------------------------------------------------------------------------------------
# Machine description
# ----------------------------------------------------------------------------------------------

def cpu_model():
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def loadavg():
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return None


def machine(exe):
    info = {
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "nproc": os.cpu_count(),
        "cpu": cpu_model(),
        "python": platform.python_version(),
        "platform": platform.platform(),
        "peers": {},
        "pymesh": None,
        "pymesh_path": exe,
        "loadavg_start": loadavg(),
    }
    try:
        with open("/proc/meminfo") as fh:
            kb = int(fh.readline().split()[1])
            info["memory_gib"] = round(kb / 2 ** 20, 1)
    except (OSError, ValueError, IndexError):
        pass
    for mod in ("numpy",) + PEER_MODULES:
        try:
            info["peers"][mod] = importlib.metadata.version(mod)
        except importlib.metadata.PackageNotFoundError:
            info["peers"][mod] = None
    if exe:
        try:
            p = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=30)
            info["pymesh"] = (p.stdout.strip() or p.stderr.strip()).splitlines()[0] if p.returncode == 0 else "error: exit %d" % p.returncode
        except (OSError, subprocess.TimeoutExpired, IndexError) as e:
            info["pymesh"] = "error: %s" % e
    return info


def find_pymesh(cli):
    for cand in (os.environ.get("PYMESH_BIN"), cli, os.path.join(REPO, "target", "release", "pymesh")):
        if cand:
            path = shutil.which(cand) or (cand if os.path.isfile(cand) else None)
            if path and os.access(path, os.X_OK):
                return os.path.abspath(path)
    return None


def log(msg):
    print(msg, file=sys.stderr, flush=True)


# ----------------------------------------------------------------------------------------------
# Workloads
# ----------------------------------------------------------------------------------------------

def _trimesh():
    import trimesh
    return trimesh


def _pymeshlab():
    import pymeshlab
    return pymeshlab


def _meshio():
    import meshio
    return meshio


def workdir(name):
    os.makedirs(WORK, exist_ok=True)
    return os.path.join(WORK, name)


def remove(*paths):
    for p in paths:
        for f in siblings(p):
            with contextlib.suppress(FileNotFoundError):
                os.remove(f)


# Throughput targets for pymesh (MB/s of the file read or written; process start-up included).
# The third field says whether the issue states the target for that format or the harness applies
# the nearest stated class by analogy (OFF, ASCII MSH, MEDIT and TetGen text, .meshb).
T_STL = (1000, "binary STL ≥ 1 GB/s", True)
T_BIN = (1500, "binary PLY/MSH ≥ 1.5 GB/s", True)
T_BIN_X = (1500, "binary (.meshb, as PLY/MSH) ≥ 1.5 GB/s", False)
T_TEXT_READ = (400, "OBJ/ASCII PLY read ≥ 400 MB/s", True)
T_TEXT_READ_X = (400, "text read (as OBJ/ASCII PLY) ≥ 400 MB/s", False)
T_TEXT_WRITE = (300, "text writer ≥ 300 MB/s", True)
MEMORY_TARGET = 2.0        # pymesh peak RSS ≤ 2 × (file size + mesh size) on the read rows


def target_for(fmt, write):
    if fmt == "stl-binary":
        return T_STL
    if fmt in ("ply-binary", "msh22-binary", "msh41-binary"):
        return T_BIN
    if fmt == "medit-meshb":
        return T_BIN_X
    if write:
        return T_TEXT_WRITE
    return T_TEXT_READ if fmt in ("obj", "ply-ascii") else T_TEXT_READ_X


def mesh_bytes(dim, verts, k, elems):
    """The in-memory mesh: float64 coordinates + int32 indices = 8·dim·V + 4·k·elements bytes."""
    return 8 * dim * verts + 4 * k * elems


# --- startup: what a pymesh subprocess costs before doing anything ---------------------------
register(Workload(
    name="startup/version",
    prepare=lambda: {"size": "-"},
    pymesh=lambda p: ["--version"],
    peers={},
    note="process start-up; included in every pymesh time below",
))


# --- generate icosphere ------------------------------------------------------------------------
def _pymeshlab_sphere(r):
    ms = _pymeshlab().MeshSet()
    ms.create_sphere(radius=1.0, subdiv=r)
    return ms


def add_generate(r, quick):
    tris = 20 * 4 ** r
    out = workdir("icosphere_r%d.ply" % r)
    peers = {"trimesh": lambda p: _trimesh().creation.icosphere(subdivisions=r, radius=1.0)}
    try:
        if hasattr(_pymeshlab().MeshSet, "create_sphere"):  # MeshLab's "Sphere" (icosahedron split)
            peers["pymeshlab"] = lambda p: _pymeshlab_sphere(r)
    except ImportError:
        peers["pymeshlab"] = lambda p: _pymeshlab_sphere(r)  # reported as missing ("-")
    register(Workload(
        name="generate/icosphere-r%d" % r,
        prepare=lambda: {"size": size_text(tris, verts=10 * 4 ** r + 2), "out": out},
        pymesh=lambda p: ["generate", "icosphere", "--radius", "1", "--center", "0", "0", "0",
                          "--refinement-order", str(r), "-o", p["out"]],
        peers=peers,
        quick=quick,
        note="pymesh also writes binary PLY; peers build in memory",
        cleanup=lambda p: remove(p["out"]),
    ))


for _r, _q in ((5, True), (7, True), (8, False)):
    add_generate(_r, _q)


# --- info on a 1M-triangle mesh ---------------------------------------------------------------
def _prep_file(fmt):
    def prep():
        path = torus_file(fmt)
        nu, nv = TORUS_GRID
        return {"size": size_text(2 * nu * nv, os.path.getsize(path), nu * nv), "path": path,
                "bytes": os.path.getsize(path), "verts": nu * nv, "elems": 2 * nu * nv, "dim": 3,
                "k": 3}
    return prep


def _trimesh_info(p):
    m = _trimesh().load(p["path"], process=False)
    return m.area, m.volume, m.is_watertight, m.euler_number


def _pymeshlab_info(p):
    ms = _pymeshlab().MeshSet()
    ms.load_new_mesh(p["path"])
    return ms.get_geometric_measures(), ms.get_topological_measures()


register(Workload(
    name="info/torus-1M-ply-binary",
    prepare=_prep_file("ply-binary"),
    pymesh=lambda p: ["info", p["path"]],
    peers={"trimesh": _trimesh_info, "pymeshlab": _pymeshlab_info},
    note="load + area, volume, watertight, euler (trimesh); + geometric & topological measures (pymeshlab)",
))


# --- read per format --------------------------------------------------------------------------
def _read_trimesh(p):
    return _trimesh().load(p["path"], process=False)


def _read_trimesh_weld(p):
    return _trimesh().load(p["path"])  # process=True: merges STL's per-facet vertices


def _read_meshio(p):
    with quiet():
        return _meshio().read(p["path"])


def _read_pymeshlab(p):
    ms = _pymeshlab().MeshSet()
    ms.load_new_mesh(p["path"])
    return ms


for _fmt in TORUS_FORMATS:
    _peers = {"trimesh": _read_trimesh, "meshio": _read_meshio, "pymeshlab": _read_pymeshlab}
    _note = "pymesh check FILE (read + validate); trimesh process=False"
    if _fmt == "stl-binary":
        # STL stores 3 vertices per facet: pymesh, meshio and pymeshlab weld equal vertices on
        # read; trimesh with process=False does not (3x the vertices), with process=True it does.
        _peers = {"trimesh": _read_trimesh, "trimesh-weld": _read_trimesh_weld,
                  "meshio": _read_meshio, "pymeshlab": _read_pymeshlab}
        _note = ("KEY ROW. pymesh, meshio, pymeshlab weld vertices; trimesh = process=False "
                 "(no weld), trimesh-weld = process=True")
    register(Workload(
        name="read/" + _fmt,
        prepare=_prep_file(_fmt),
        pymesh=lambda p: ["check", p["path"]],
        peers=_peers,
        mbps="input",
        note=_note,
        target=target_for(_fmt, write=False),
    ))


# --- write per format (convert from binary PLY) -----------------------------------------------
def add_convert(fmt):
    ext, _, binary, label = TORUS_FORMATS[fmt]

    def prep():
        src = torus_file("ply-binary")
        nu, nv = TORUS_GRID
        return {"size": size_text(2 * nu * nv, os.path.getsize(src), nu * nv), "src": src,
                "out": {t: workdir("convert_%s_%s%s" % (t, fmt, ext))
                        for t in ("pymesh", "trimesh", "meshio", "pymeshlab")}}

    def pm_argv(p):
        argv = ["convert", p["src"], "-o", p["out"]["pymesh"]]
        return argv + (["--ascii"] if binary is False else [])

    def tm(p):
        m = _trimesh().load(p["src"], process=False)
        if fmt == "ply-ascii":
            m.export(p["out"]["trimesh"], encoding="ascii")
        else:
            m.export(p["out"]["trimesh"])

    def mio(p):
        kw = {} if binary is None else {"binary": binary}
        with quiet():
            _meshio().write(p["out"]["meshio"], _meshio().read(p["src"]), **kw)

    def ml(p):
        ms = _pymeshlab().MeshSet()
        ms.load_new_mesh(p["src"])
        if binary is None:
            ms.save_current_mesh(p["out"]["pymeshlab"])
        else:
            ms.save_current_mesh(p["out"]["pymeshlab"], binary=binary)

    register(Workload(
        name="convert/ply-binary-to-" + fmt,
        prepare=prep,
        pymesh=pm_argv,
        peers={"trimesh": tm, "meshio": mio, "pymeshlab": ml},
        mbps="output",
        note="convert ply→%s: load binary PLY + write %s (every tool)" % (fmt, label),
        cleanup=lambda p: remove(*p["out"].values()),
        target=target_for(fmt, write=True),
    ))


for _fmt in TORUS_FORMATS:
    add_convert(_fmt)


# --- MSH 2.2/4.1, MEDIT .mesh/.meshb: the same torus, written by meshio ---------------------------
def meshio_reader(mfmt):
    """meshio's reader name for a writer name ("gmsh22" is a writer of the "gmsh" format)."""
    return "gmsh" if mfmt.startswith("gmsh") else mfmt


def _read_meshio_fmt(p):
    with quiet():
        return _meshio().read(p["path"], file_format=meshio_reader(p["mfmt"]))


def _read_trimesh_meshio(p):
    with quiet():  # trimesh hands these formats to meshio (after copying the file to a temp file)
        return _trimesh().load(p["path"], process=False)


def _verify_meshio(expect_cell, nverts, nelems):
    """Checks pymesh's output with meshio.read: the vertex and element counts must match."""
    def verify(p):
        out = p["out"]["pymesh"]
        if not os.path.exists(out):
            return "no output"
        try:
            with quiet():
                m = _meshio().read(out, file_format=meshio_reader(p["mfmt"]))
        except Exception as e:
            return "meshio cannot read pymesh's %s: %s" % (os.path.basename(out),
                                                           ("%s: %s" % (type(e).__name__, e)).splitlines()[0][:160])
        got = sum(len(c.data) for c in m.cells if c.type == expect_cell)
        if len(m.points) != nverts or got != nelems:
            return "meshio reads pymesh's output as %d vertices, %d %s (expected %d, %d)" % (
                len(m.points), got, expect_cell, nverts, nelems)
        return None
    return verify


# A row is left out of --quick when meshio's side of it takes several seconds (the text formats).
SLOW_WITH_MESHIO = ("msh22-ascii", "msh41-ascii", "medit-mesh", "tetgen")


def add_surface_meshio_format(fmt, write):
    ext, mfmt, binary, label, pm_flags, _ = MESHIO_FORMATS[fmt]
    nu, nv = TORUS_GRID

    def prep_read():
        path = torus_file(fmt)
        return {"size": size_text(2 * nu * nv, os.path.getsize(path), nu * nv), "path": path,
                "bytes": os.path.getsize(path), "mfmt": mfmt, "verts": nu * nv, "elems": 2 * nu * nv,
                "dim": 3, "k": 3}

    if not write:
        return register(Workload(
            name="read/" + fmt,
            prepare=prep_read,
            pymesh=lambda p: ["check", p["path"]],
            peers={"trimesh": _read_trimesh_meshio, "meshio": _read_meshio_fmt},
            quick=fmt not in SLOW_WITH_MESHIO,
            mbps="input",
            note="%s written by meshio; pymesh check vs meshio.read (trimesh = meshio underneath)" % label,
            target=target_for(fmt, write=False),
            check_input="meshio",
        ))

    def prep_write():
        src = torus_file("ply-binary")
        return {"size": size_text(2 * nu * nv, os.path.getsize(src), nu * nv), "src": src,
                "mfmt": mfmt,
                "out": {t: workdir("convert_%s_%s%s" % (t, fmt, ext)) for t in ("pymesh", "meshio")}}

    def mio(p):
        with quiet():
            _meshio().write(p["out"]["meshio"], _meshio().read(p["src"]), **meshio_kw(fmt))

    register(Workload(
        name="convert/ply-binary-to-" + fmt,
        prepare=prep_write,
        pymesh=lambda p: ["convert", p["src"], "-o", p["out"]["pymesh"]] + pm_flags,
        peers={"meshio": mio},
        quick=fmt not in SLOW_WITH_MESHIO,
        mbps="output",
        note="convert ply→%s: pymesh convert%s vs meshio.read(ply) + meshio.write(%s)" % (
            label, "".join(" " + f for f in pm_flags), ", ".join("%s=%r" % kv for kv in meshio_kw(fmt).items())),
        cleanup=lambda p: remove(*p["out"].values()),
        target=target_for(fmt, write=True),
        verify=_verify_meshio("triangle", nu * nv, 2 * nu * nv),
    ))


for _write in (False, True):
    for _fmt in SURFACE_MESHIO_FORMATS:
        add_surface_meshio_format(_fmt, _write)


# --- the ~1M-tet volume: read and write every volume format ----------------------------------
BOX_VERTS = (BOX_N + 1) ** 3
BOX_TETS = 6 * BOX_N ** 3


def add_volume_format(fmt, write):
    ext, mfmt, binary, label, pm_flags, _ = MESHIO_FORMATS[fmt]

    def prep_read():
        path = volume_file(fmt)
        nbytes = file_bytes(path)
        return {"size": size_text(BOX_TETS, nbytes, BOX_VERTS, unit="tet"), "path": path,
                "bytes": nbytes, "mfmt": mfmt, "verts": BOX_VERTS, "elems": BOX_TETS, "dim": 3,
                "k": 4}

    if not write:
        return register(Workload(
            name="vol-read/" + fmt,
            prepare=prep_read,
            pymesh=lambda p: ["check", p["path"]],
            peers={"meshio": _read_meshio_fmt},
            quick=fmt not in SLOW_WITH_MESHIO,
            mbps="input",
            elem_rate="tet",
            note=("%s of the box tets, written by meshio; pymesh check vs meshio.read%s; pymesh's "
                  "read also derives the 37,632 boundary triangles, meshio's does not") % (
                label, " (MB/s of .node + .ele)" if fmt == "tetgen" else ""),
            target=target_for(fmt, write=False),
            check_input="meshio",
        ))

    def prep_write():
        src = volume_file("msh22-binary")
        return {"size": size_text(BOX_TETS, os.path.getsize(src), BOX_VERTS, unit="tet"), "src": src,
                "mfmt": mfmt, "elems": BOX_TETS,
                "out": {t: workdir("vol_%s_%s%s" % (t, fmt, ext)) for t in ("pymesh", "meshio")}}

    def mio(p):
        with quiet():
            _meshio().write(p["out"]["meshio"], _meshio().read(p["src"]), **meshio_kw(fmt))

    register(Workload(
        name="vol-convert/msh22-binary-to-" + fmt,
        prepare=prep_write,
        pymesh=lambda p: ["convert", p["src"], "-o", p["out"]["pymesh"]] + pm_flags,
        peers={"meshio": mio},
        quick=fmt not in SLOW_WITH_MESHIO,
        mbps="output",
        elem_rate="tet",
        note="convert msh→%s (source: meshio's MSH 2.2 binary input): pymesh convert%s vs meshio.read + meshio.write(%s)%s" % (
            label, "".join(" " + f for f in pm_flags),
            ", ".join("%s=%r" % kv for kv in meshio_kw(fmt).items()),
            "; MB/s of all files written (pymesh also writes .face)" if fmt == "tetgen" else ""),
        cleanup=lambda p: remove(*p["out"].values()),
        target=target_for(fmt, write=True),
        verify=_verify_meshio("tetra", BOX_VERTS, BOX_TETS),
    ))


for _write in (False, True):
    for _fmt in VOLUME_FORMATS:
        add_volume_format(_fmt, _write)


# --- attributes (issue 4): curvatures and every vertex/face attribute of the 1M-face torus ------
CURVATURES = ["vertex_gaussian_curvature", "vertex_mean_curvature"]


def _prep_attr(name):
    def prep():
        path = torus_file("ply-binary")
        nu, nv = TORUS_GRID
        with quiet():
            m = _meshio().read(path)
        import numpy as np
        V = np.ascontiguousarray(m.points, dtype=float)
        F = np.ascontiguousarray(m.cells_dict["triangle"], dtype=np.int64)
        return {"size": size_text(2 * nu * nv, os.path.getsize(path), nu * nv), "path": path,
                "out": workdir("attr_%s.ply" % name), "report": workdir("attr_%s.json" % name),
                "V": V, "F": F}
    return prep


def _igl_curvatures(p):
    import igl
    import numpy as np
    V, F = p["V"], p["F"]
    M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_VORONOI)
    A = M.diagonal()
    K = igl.gaussian_curvature(V, F) / A
    HN = -(igl.cotmatrix(V, F) @ V) / A[:, None]
    H = 0.5 * np.linalg.norm(HN, axis=1)
    return K, H


def _igl_all(p):
    import igl
    import numpy as np
    V, F = p["V"], p["F"]
    K, H = _igl_curvatures(p)
    return (K, H, igl.doublearea(V, F), igl.per_face_normals(V, F, np.zeros(3)),
            igl.per_vertex_normals(V, F, igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA),
            igl.internal_angles(V, F), igl.edge_lengths(V, F), igl.barycenter(V, F),
            igl.vertex_triangle_adjacency(F, len(V)))


def _pymeshlab_curvatures(p):
    pml = _pymeshlab()
    ms = pml.MeshSet()
    ms.add_mesh(pml.Mesh(p["V"], p["F"].astype("int32")))
    out = []
    for kind in ("Gaussian Curvature", "Mean Curvature"):
        ms.compute_scalar_by_discrete_curvature_per_vertex(curvaturetype=kind)
        out.append(ms.current_mesh().vertex_scalar_array())
    return out


register(Workload(
    name="attribute/curvature-torus-1M",
    prepare=_prep_attr("curvature"),
    pymesh=lambda p: ["attribute", p["path"], "-o", p["out"], "--add", ",".join(CURVATURES),
                      "--timings", "--report", p["report"]],
    peers={"libigl": _igl_curvatures, "pymeshlab": _pymeshlab_curvatures},
    report_time="compute",
    note="Gaussian and mean curvature per vertex. pymesh: the compute phase of `attribute --add` "
         "(its report's timings.compute, like the peers' in-memory calls; the whole run also "
         "reads and writes the PLY); libigl: massmatrix(Voronoi), gaussian_curvature, cotmatrix; "
         "pymeshlab: compute_scalar_by_discrete_curvature_per_vertex twice",
    cleanup=lambda p: remove(p["out"]),
))

register(Workload(
    name="attribute/all-torus-1M",
    prepare=_prep_attr("all"),
    pymesh=lambda p: ["attribute", p["path"], "-o", p["out"], "--all", "--timings",
                      "--report", p["report"]],
    peers={"libigl": _igl_all},
    report_time="compute",
    note="every predefined attribute of a triangle surface (31). pymesh: the compute phase of "
         "`attribute --all` (its report's timings.compute; the run also reads the PLY and writes "
         "~0.4 GB of attributes, which this VM's page cache takes seconds to absorb); libigl: "
         "curvatures, double areas, face and vertex normals, internal angles, edge lengths, "
         "barycenters, vertex-face adjacency (in memory)",
    cleanup=lambda p: remove(p["out"]),
))


# ----------------------------------------------------------------------------------------------
# Cleanup and remeshing (issue 5): pymesh's compute phase (report timings.compute) against the
# peers' in-memory filters, on the 1M-triangle torus and a 2M-triangle soup.
# ----------------------------------------------------------------------------------------------

SOUP_GRID = (1024, 1024)   # 2,097,152 triangles, 6,291,456 soup vertices


def soup_file():
    """The torus of SOUP_GRID as a triangle soup (3 vertices per face), binary PLY."""
    nu, nv = SOUP_GRID
    path = os.path.join(INPUTS, "soup_%dx%d.ply" % (nu, nv))
    stamp = path + ".ok"
    want = "v%s soup %d %d" % (INPUT_VERSION, nu, nv)
    if os.path.exists(path) and os.path.exists(stamp) and open(stamp).read() == want:
        return path
    import numpy as np
    import meshio
    V, F = torus(nu, nv)
    S = V[F].reshape(-1, 3)
    SF = np.arange(len(S), dtype="int32").reshape(-1, 3)
    os.makedirs(INPUTS, exist_ok=True)
    log("  generating %s (%d triangles) ..." % (os.path.basename(path), len(F)))
    with quiet():
        meshio.write(path + ".tmp.ply", meshio.Mesh(S, [("triangle", SF)]), binary=True)
    os.replace(path + ".tmp.ply", path)
    with open(stamp, "w") as fh:
        fh.write(want)
    return path


def _prep_soup():
    path = soup_file()
    nu, nv = SOUP_GRID
    import numpy as np
    with quiet():
        m = _meshio().read(path)
    V = np.ascontiguousarray(m.points, dtype=float)
    F = np.ascontiguousarray(m.cells_dict["triangle"], dtype=np.int64)
    return {"size": size_text(2 * nu * nv, os.path.getsize(path), 6 * nu * nv), "path": path,
            "out": workdir("cleanup_soup.ply"), "report": workdir("cleanup_soup.json"),
            "V": V, "F": F, "elems": 2 * nu * nv}


def _prep_torus_op(name):
    def prep():
        p = _prep_attr(name)()
        nu, nv = TORUS_GRID
        p["out"] = workdir("cleanup_%s.ply" % name)
        p["report"] = workdir("cleanup_%s.json" % name)
        p["elems"] = 2 * nu * nv
        return p
    return prep


def _pml_filter(name, **kw):
    def run(p):
        pml = _pymeshlab()
        ms = pml.MeshSet()
        ms.add_mesh(pml.Mesh(p["V"], p["F"].astype("int32")))
        getattr(ms, name)(**{k: (v() if callable(v) else v) for k, v in kw.items()})
        return ms.current_mesh().face_number()
    return run


def _trimesh_merge(p):
    t = _trimesh().Trimesh(p["V"], p["F"], process=False)
    t.merge_vertices()
    return len(t.vertices)


def _igl_dedup(p):
    import igl
    return igl.remove_duplicate_vertices(p["V"], p["F"], 0.0)


def _igl_loop(p):
    import igl
    return igl.loop(p["V"], p["F"], 1)


def _pml_percentage(x):
    return lambda: _pymeshlab().PercentageValue(x)


def _cleanup_workload(name, prep, argv, peers, note, elem_rate="tri", target=None):
    register(Workload(
        name=name,
        prepare=prep,
        pymesh=lambda p, argv=argv: argv(p) + ["--timings", "--report", p["report"]],
        peers=peers,
        report_time="compute",
        elem_rate=elem_rate,
        note=note,
        target=target,
        cleanup=lambda p: remove(p["out"]),
    ))


_cleanup_workload(
    "cleanup/dedup-soup-2M", _prep_soup,
    lambda p: ["remove-duplicated-vertices", p["path"], "-o", p["out"], "--tol", "0"],
    {"pymeshlab": _pml_filter("meshing_remove_duplicate_vertices"), "trimesh": _trimesh_merge,
     "libigl": _igl_dedup},
    "exact vertex merging of a 2.1M-triangle soup (6.3M vertices -> 1.05M). pymesh: compute "
    "phase of remove-duplicated-vertices --tol 0 (parallel exact weld); peers in memory. "
    "Target 20 Mtri/s and <= 0.2x pymeshlab")
_cleanup_workload(
    "cleanup/remove-duplicated-faces-torus-1M", _prep_torus_op("dupfaces"),
    lambda p: ["remove-duplicated-faces", p["path"], "-o", p["out"]],
    {"pymeshlab": _pml_filter("meshing_remove_duplicate_faces")},
    "a pass over a clean 1M-face mesh (nothing to remove)")
_cleanup_workload(
    "cleanup/remove-isolated-torus-1M", _prep_torus_op("isolated"),
    lambda p: ["remove-isolated-vertices", p["path"], "-o", p["out"]],
    {"pymeshlab": _pml_filter("meshing_remove_unreferenced_vertices")},
    "a pass over a clean 1M-face mesh (nothing to remove)")
_cleanup_workload(
    "cleanup/collapse-torus-1M", _prep_torus_op("collapse"),
    lambda p: ["collapse", p["path"], "-o", p["out"], "--abs-threshold", "0.005"],
    {},
    "collapse_short_edges at 0.005 (about a third of the torus's edges are shorter); no peer "
    "has PyMesh's operation (quadric decimation is another algorithm). Target 5 Mfaces/s")
_cleanup_workload(
    "cleanup/split-torus-1M", _prep_torus_op("split"),
    lambda p: ["split", p["path"], "-o", p["out"], "--max-edge-length", "0.004"],
    {},
    "split_long_edges at 0.004 (most u-edges are longer). Target 5 Mfaces/s")
_cleanup_workload(
    "cleanup/degenerate-torus-1M", _prep_torus_op("degenerate"),
    lambda p: ["remove-degenerated-triangles", p["path"], "-o", p["out"]],
    {"pymeshlab": _pml_filter("meshing_remove_null_faces")},
    "a pass over a clean 1M-face mesh (exact collinearity test of every face). Target 5 Mfaces/s")
_cleanup_workload(
    "cleanup/obtuse-torus-1M", _prep_torus_op("obtuse"),
    lambda p: ["remove-obtuse-triangles", p["path"], "-o", p["out"], "--max-angle", "100"],
    {},
    "remove_obtuse_triangles above 100 degrees: no corner of the torus is that wide, so this "
    "times the exact check pass over every face. Target 5 Mfaces/s")
_cleanup_workload(
    "cleanup/loop-torus-1M", _prep_torus_op("loop"),
    lambda p: ["subdivide", p["path"], "-o", p["out"], "--method", "loop", "--order", "1"],
    {"pymeshlab": _pml_filter("meshing_surface_subdivision_loop", iterations=1,
                              threshold=_pml_percentage(0)),
     "libigl": _igl_loop},
    "one Loop step, 1M -> 4.2M faces; elements/s counts input faces (x4 for output faces). "
    "Target 20 M output faces/s")

REMESH_L = 0.005           # about the torus's mean edge length
REMESH_ITERATIONS = 5


def _prep_remesh():
    p = _prep_torus_op("remesh")()
    p["elems"] = p["elems"] * REMESH_ITERATIONS  # triangle-iterations
    return p


_cleanup_workload(
    "cleanup/remesh-torus-1M", _prep_remesh,
    lambda p: ["remesh", p["path"], "-o", p["out"], "--target-edge-length", str(REMESH_L),
               "--iterations", str(REMESH_ITERATIONS)],
    {"pymeshlab": _pml_filter("meshing_isotropic_explicit_remeshing",
                              iterations=REMESH_ITERATIONS,
                              targetlen=lambda: _pymeshlab().PureValue(REMESH_L))},
    "isotropic remeshing to L = %g, %d iterations; the rate counts triangle-iterations "
    "(1 / rate = time per triangle per iteration; target <= 2 us, i.e. >= 0.5 M/s)"
    % (REMESH_L, REMESH_ITERATIONS),
    elem_rate="tri-iter")

# ----------------------------------------------------------------------------------------------
# Booleans and self-intersections (issue 6): pymesh's exact arrangement engine (a subprocess:
# read, arrangement, write) against manifold3d, libigl's exact CGAL mesh_boolean (PyMesh's
# default engine) and pymeshlab's booleans (libigl+CGAL inside MeshLab), in memory.
# ----------------------------------------------------------------------------------------------

BOOL_OFFSET = (0.3, 0.2, 0.1)        # centre of the second icosphere (issue 6)
BOOL_ORDERS = (3, 4, 5, 6, 7, 8)     # 1,280 to 1,310,720 faces per operand
BOOL_PEER_MAX_ORDER = 6              # libigl/pymeshlab beyond this only with --full
MEMORY_TARGET_BOOLEAN = 10.0         # issue 6: memory <= 10x the input size
DETECT_TARGET = 1.5e6                # issue 6: self-intersection detection >= 1.5 M triangles/s


def _write_tri_ply(path, V, F):
    """A triangle surface as binary PLY with double coordinates (meshio), atomically."""
    import meshio
    tmp = path + ".tmp.ply"
    with quiet():
        meshio.write(tmp, meshio.Mesh(V, [("triangle", F.astype("int32"))]), binary=True)
    os.replace(tmp, path)


PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply_triangles(path):
    """(V, F) of a binary little-endian PLY of triangles with any extra scalar vertex/face
    properties (pymesh's boolean outputs carry face properties source and source_face after the
    index list, which meshio 5.3.5 cannot read: "buffer size must be a multiple of element
    size"). None if the file is not of that kind."""
    import numpy as np
    with open(path, "rb") as fh:
        if fh.readline().strip() != b"ply":
            return None
        elems, fmt = [], None
        while True:
            line = fh.readline()
            if not line:
                return None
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
            return None
        data = fh.read()
    off, V, F = 0, None, None
    for name, n, props in elems:
        fields = []
        for pr in props:
            if pr[0] == "list":   # only a list of exactly 3 indices per face is handled
                fields += [("_n", "<" + PLY_TYPES[pr[1]]), (pr[3], "<" + PLY_TYPES[pr[2]], (3,))]
            else:
                fields.append((pr[1], "<" + PLY_TYPES[pr[0]]))
        dt = np.dtype(fields)
        a = np.frombuffer(data, dtype=dt, count=n, offset=off)
        off += n * dt.itemsize
        if name == "vertex":
            V = np.column_stack([a["x"], a["y"], a["z"]]).astype(np.float64)
        elif name == "face":
            lst = [f[0] for f in fields if f[0] != "_n" and len(dt[f[0]].shape)]
            if n and not (a["_n"] == 3).all():
                return None
            F = np.ascontiguousarray(a[lst[0]], dtype=np.int64).reshape(-1, 3)
    if V is None:
        return None
    return np.ascontiguousarray(V), (F if F is not None else np.zeros((0, 3), np.int64))


def load_tri(path):
    """(V float64 (n,3), F int64 (m,3)) of a triangle file: binary PLY by read_ply_triangles,
    anything else (or a PLY it does not handle) by meshio."""
    import numpy as np
    if path.endswith(".ply"):
        got = read_ply_triangles(path)
        if got is not None:
            return got
    with quiet():
        m = _meshio().read(path)
    return (np.ascontiguousarray(m.points, dtype=np.float64),
            np.ascontiguousarray(m.cells_dict["triangle"], dtype=np.int64))


def tri_volume(V, F):
    """Signed enclosed volume, sum of det(v0, v1, v2) / 6 (divergence theorem)."""
    import numpy as np
    if len(F) == 0:
        return 0.0
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def edge_check(F):
    """(closed, edge-manifold & oriented) from directed edges: every directed edge once and its
    opposite once."""
    import numpy as np
    if len(F) == 0:
        return True, True
    d = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    key = d[:, 0] * (int(d.max()) + 1) + d[:, 1]
    rkey = d[:, 1] * (int(d.max()) + 1) + d[:, 0]
    uk, cnt = np.unique(key, return_counts=True)
    oriented_manifold = bool((cnt == 1).all())
    closed = bool(np.isin(rkey, uk).all())
    return closed, oriented_manifold


def _cached(path, want, make):
    """make(path) unless path's .ok stamp says `want`."""
    stamp = path + ".ok"
    if os.path.exists(path) and os.path.exists(stamp) and open(stamp).read() == want:
        return path
    os.makedirs(os.path.dirname(path), exist_ok=True)
    make(path)
    with open(stamp, "w") as fh:
        fh.write(want)
    return path


def icosphere_file(r, center=(0.0, 0.0, 0.0)):
    """`pymesh generate icosphere --radius 1 --center C --refinement-order r` (binary PLY), cached;
    without a binary, trimesh's icosphere (same counts, its own vertex placement) moved to C."""
    tag = "c%g_%g_%g" % tuple(center)
    path = os.path.join(INPUTS, "icosphere_r%d_%s.ply" % (r, tag))
    gen = "pymesh" if PYMESH_EXE else "trimesh"

    def make(path):
        log("  generating %s (%s, %d triangles) ..." % (os.path.basename(path), gen, 20 * 4 ** r))
        tmp = path + ".tmp.ply"
        if PYMESH_EXE:
            subprocess.run([PYMESH_EXE, "generate", "icosphere", "--radius", "1", "--center"]
                           + ["%r" % c for c in center] + ["--refinement-order", str(r), "-o", tmp],
                           check=True, stdout=subprocess.DEVNULL)
            os.replace(tmp, path)
        else:
            import numpy as np
            t = _trimesh().creation.icosphere(subdivisions=r, radius=1.0)
            _write_tri_ply(path, np.asarray(t.vertices) + np.asarray(center),
                           np.asarray(t.faces, dtype=np.int64))

    return _cached(path, "v%s icosphere %d %s %s" % (INPUT_VERSION, r, tag, gen), make)


def convex_fix(V, F):
    """Orient every triangle of a convex solid outward (its normal away from the centroid)."""
    import numpy as np
    F = F.copy()
    c = V.mean(axis=0)
    a, b, d = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    n = np.cross(b - a, d - a)
    flip = np.einsum("ij,ij->i", n, (a + b + d) / 3 - c) < 0
    F[flip] = F[flip][:, [0, 2, 1]]
    return F


def box_surface(lo, hi):
    """The 12 outward triangles of the box [lo, hi]."""
    import numpy as np
    V = np.array([[(hi if (b >> a) & 1 else lo)[a] for a in range(3)] for b in range(8)], dtype=float)
    quads = [(0, 2, 6, 4), (1, 5, 7, 3), (0, 4, 5, 1), (2, 3, 7, 6), (0, 1, 3, 2), (4, 6, 7, 5)]
    F = np.array([t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))], dtype=np.int64)
    return V, convex_fix(V, F)


def cylinder_surface(cx, cy, r, z0, z1, n):
    """A closed cylinder along z: n side quads (2 triangles each) and two centre-fan caps."""
    import numpy as np
    t = 2 * np.pi * np.arange(n) / n
    ring = np.stack([cx + r * np.cos(t), cy + r * np.sin(t)], -1)
    V = np.concatenate([np.column_stack([ring, np.full(n, z0)]), np.column_stack([ring, np.full(n, z1)]),
                        [[cx, cy, z0], [cx, cy, z1]]])
    i = np.arange(n)
    j = (i + 1) % n
    F = np.concatenate([np.stack([i, j, n + j], -1), np.stack([i, n + j, n + i], -1),
                        np.stack([np.full(n, 2 * n), j, i], -1),
                        np.stack([np.full(n, 2 * n + 1), n + i, n + j], -1)]).astype(np.int64)
    return V, convex_fix(V, F)


def mesh_bytes_of(*meshes):
    """In-memory size of triangle meshes: 8·3·V + 4·3·F bytes each."""
    return sum(mesh_bytes(3, len(V), 3, len(F)) for V, F in meshes)


# --- manifold3d / libigl / pymeshlab calls (timed in-process: arrays in, arrays out) -----------
def _manifold(V, F):
    import manifold3d
    import numpy as np
    return manifold3d.Manifold(manifold3d.Mesh64(vert_properties=V, tri_verts=F.astype(np.uint64)))


def _manifold_arrays(m):
    import numpy as np
    mesh = m.to_mesh64()
    return np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts)


def _mf_difference(p):
    return _manifold_arrays(_manifold(p["VA"], p["FA"]) - _manifold(p["VB"], p["FB"]))


def _igl_boolean(p, op):
    import igl.copyleft.cgal
    return igl.copyleft.cgal.mesh_boolean(p["VA"], p["FA"], p["VB"], p["FB"], op)


def _pml_boolean(p, filt):
    pml = _pymeshlab()
    ms = pml.MeshSet()
    ms.add_mesh(pml.Mesh(p["VA"], p["FA"].astype("int32")))
    ms.add_mesh(pml.Mesh(p["VB"], p["FB"].astype("int32")))
    getattr(ms, filt)(first_mesh=0, second_mesh=1)
    m = ms.current_mesh()
    return m.vertex_matrix(), m.face_matrix()


def _verify_solid(expect_volume=None, expect_label="", tol=1e-6):
    """Checks pymesh's output (the last timed run's file): closed, oriented and edge-manifold by
    directed edges, and its volume against `expect_volume(p)` (relative `tol`). Adds a summary to
    the row's note through p["info"]."""
    def verify(p):
        out = p["out"]
        if not os.path.exists(out):
            return "no output"
        V, F = load_tri(out)
        closed, om = edge_check(F)
        vol = tri_volume(V, F)
        msg = "pymesh output %s tri, %s, volume %.12g" % (
            human_count(len(F)), "closed+oriented+manifold" if closed and om else
            "NOT %s" % ("closed" if not closed else "oriented/edge-manifold"), vol)
        problem = None if closed and om else "pymesh's output is not a closed oriented manifold"
        if expect_volume is not None:
            ref = expect_volume(p)
            if ref is not None:
                rel = abs(vol - ref) / abs(ref) if ref else abs(vol)
                msg += ", |Δvol|/vol vs %s = %.1e" % (expect_label, rel)
                if rel > tol:
                    problem = ((problem + "; ") if problem else "") + \
                        "volume %.12g differs from %s %.12g by %.1e relative" % (vol, expect_label, ref, rel)
        p.setdefault("info", []).append(msg)
        return problem
    return verify


def _manifold_volume(fn):
    """A reference volume from manifold3d's result (None if manifold3d is missing or fails)."""
    def ref(p):
        try:
            V, F = fn(p)
        except Exception:
            return None
        return tri_volume(V, F)
    return ref


# --- boolean/icosphere-difference-r{3..8} -------------------------------------------------------
def add_icosphere_difference(r):
    tris = 20 * 4 ** r

    def prep():
        pa, pb = icosphere_file(r), icosphere_file(r, BOOL_OFFSET)
        VA, FA = load_tri(pa)
        VB, FB = load_tri(pb)
        return {"size": "2×" + size_text(tris), "A": pa, "B": pb, "VA": VA, "FA": FA, "VB": VB,
                "FB": FB, "out": workdir("boolean_difference_r%d.ply" % r),
                "input_bytes": mesh_bytes_of((VA, FA), (VB, FB)),
                "bytes": os.path.getsize(pa) + os.path.getsize(pb)}

    slow = {}
    if r > BOOL_PEER_MAX_ORDER:
        for peer in ("libigl", "pymeshlab"):
            slow[peer] = "exact CGAL booleans, ~%s at order 6: run only with --full" % (
                "6.5 s" if peer == "libigl" else "5 s")
    register(Workload(
        name="boolean/icosphere-difference-r%d" % r,
        prepare=prep,
        pymesh=lambda p: ["boolean", p["A"], p["B"], "--op", "difference", "-o", p["out"]],
        peers={"manifold3d": _mf_difference,
               "libigl": lambda p: _igl_boolean(p, "minus"),
               "pymeshlab": lambda p: _pml_boolean(p, "generate_boolean_difference")},
        full_only=slow,
        quick=r < 8,
        mem_target=MEMORY_TARGET_BOOLEAN,
        note="A − B, unit icospheres at 0 and (0.3, 0.2, 0.1), order %d (pymesh: read 2 PLY, "
             "arrangement, write PLY; manifold3d: Mesh64 → A − B → to_mesh64; libigl: "
             "copyleft.cgal.mesh_boolean 'minus'; pymeshlab: generate_boolean_difference)" % r,
        verify=_verify_solid(_manifold_volume(_mf_difference), "manifold3d"),
    ))


for _r in BOOL_ORDERS:
    add_icosphere_difference(_r)


# --- boolean/cube-union-243-cylinders -------------------------------------------------------------
CYL_GRID = (9, 27)        # 243 parallel cylinders along z through the cube [-1, 1]^3
CYL_RADIUS = 0.025        # the y spacing is 1.8/26 = 0.069: neighbours are 0.019 apart
CYL_SEGMENTS = 24
CYL_Z = (-1.5, 1.5)


def cylinders_tree():
    """bench/out/inputs/cyl243/: cube.ply, cyl_NNN.ply and tree.json {"union": [cube, cyl...]}."""
    d = os.path.join(INPUTS, "cyl243")
    nx, ny = CYL_GRID
    want = "v%s cyl %d %d %r %d %r" % (INPUT_VERSION, nx, ny, CYL_RADIUS, CYL_SEGMENTS, CYL_Z)

    def make(tree):
        import numpy as np
        log("  generating %s: a cube and %d cylinders of %d segments ..." % (d, nx * ny, CYL_SEGMENTS))
        _write_tri_ply(os.path.join(d, "cube.ply"), *box_surface((-1, -1, -1), (1, 1, 1)))
        leaves = [{"mesh": "cube.ply"}]
        k = 0
        for x in np.linspace(-0.9, 0.9, nx):
            for y in np.linspace(-0.9, 0.9, ny):
                name = "cyl_%03d.ply" % k
                _write_tri_ply(os.path.join(d, name),
                               *cylinder_surface(x, y, CYL_RADIUS, CYL_Z[0], CYL_Z[1], CYL_SEGMENTS))
                leaves.append({"mesh": name})
                k += 1
        with open(tree + ".tmp", "w") as fh:
            json.dump({"union": leaves}, fh)
        os.replace(tree + ".tmp", tree)

    return _cached(os.path.join(d, "tree.json"), want, make)


def leaves_of(tree_path):
    """The (V, F) of every leaf of a CSG tree file, in order of appearance."""
    d = os.path.dirname(tree_path)
    out = []

    def walk(node):
        if "mesh" in node:
            out.append(load_tri(os.path.join(d, node["mesh"])))
        else:
            for v in node.values():
                for child in v:
                    walk(child)
    with open(tree_path) as fh:
        walk(json.load(fh))
    return out


def concat(meshes):
    import numpy as np
    Vs, Fs, off = [], [], 0
    for V, F in meshes:
        Vs.append(V)
        Fs.append(F + off)
        off += len(V)
    return np.concatenate(Vs), np.concatenate(Fs)


def _prep_cylinders():
    tree = cylinders_tree()
    meshes = leaves_of(tree)
    nf = sum(len(F) for _, F in meshes)
    return {"size": "cube + %d cyl, %s tri" % (len(meshes) - 1, human_count(nf)), "tree": tree,
            "meshes": meshes, "out": workdir("boolean_cylinders.ply"),
            "input_bytes": mesh_bytes_of(*meshes)}


def _mf_batch_union(p):
    import manifold3d
    return _manifold_arrays(manifold3d.Manifold.batch_boolean(
        [_manifold(V, F) for V, F in p["meshes"]], manifold3d.OpType.Add))


def _igl_union_concat(p):
    """One mesh_boolean: the cube against all cylinders as one operand (they are disjoint, so
    the concatenation's winding number is 1 inside each, and its union is theirs)."""
    import igl.copyleft.cgal
    VB, FB = concat(p["meshes"][1:])
    VA, FA = p["meshes"][0]
    return igl.copyleft.cgal.mesh_boolean(VA, FA, VB, FB, "union")


def _igl_union_pairwise(p):
    import igl.copyleft.cgal
    V, F = p["meshes"][0]
    for VB, FB in p["meshes"][1:]:
        V, F, _ = igl.copyleft.cgal.mesh_boolean(V, F, VB, FB, "union")
    return V, F


register(Workload(
    name="boolean/cube-union-243-cylinders",
    prepare=_prep_cylinders,
    pymesh=lambda p: ["csg", p["tree"], "-o", p["out"]],
    peers={"manifold3d": _mf_batch_union, "libigl": _igl_union_concat,
           "libigl-pairwise": _igl_union_pairwise},
    full_only={"libigl-pairwise": "243 successive mesh_boolean unions: minutes; run only with --full"},
    mem_target=MEMORY_TARGET_BOOLEAN,
    note="cube [-1,1]^3 ∪ %d cylinders (a %d×%d grid along z, r = %g, %d segments, z in [%g, %g]). "
         "pymesh: one `csg` {\"union\": [cube, cyl...]} (reads %d PLY files); manifold3d: "
         "Manifold.batch_boolean(all, Add); libigl: one mesh_boolean(cube, all cylinders "
         "concatenated, 'union') (valid: they are disjoint); libigl-pairwise: 243 successive unions"
         % (CYL_GRID[0] * CYL_GRID[1], CYL_GRID[0], CYL_GRID[1], CYL_RADIUS, CYL_SEGMENTS,
            CYL_Z[0], CYL_Z[1], CYL_GRID[0] * CYL_GRID[1] + 1),
    verify=_verify_solid(_manifold_volume(_mf_batch_union), "manifold3d"),
))


# --- boolean/menger-sponge-3 ---------------------------------------------------------------------
MENGER_DEPTH = 3
MENGER_MARGIN = 0.25      # the bars stick out of the unit cube by this much at both ends


def menger_bars(depth):
    """The holes of a Menger sponge of the unit cube as square prisms through the whole cube: a
    point is removed iff, at some level k, two of its coordinates have ternary digit 1 there; for
    each level k = 1..depth and long axis a, the bars are (3i+1..3i+2)/3^k × (3j+1..3j+2)/3^k in
    the two other axes, i, j < 3^(k-1): 3·Σ 9^(k-1) bars (273 at depth 3)."""
    bars = []
    for k in range(1, depth + 1):
        n = 3 ** (k - 1)
        for a in range(3):
            b, c = [x for x in range(3) if x != a]
            for i in range(n):
                for j in range(n):
                    lo, hi = [0.0] * 3, [0.0] * 3
                    lo[a], hi[a] = -MENGER_MARGIN, 1 + MENGER_MARGIN
                    lo[b], hi[b] = (3 * i + 1) / 3 ** k, (3 * i + 2) / 3 ** k
                    lo[c], hi[c] = (3 * j + 1) / 3 ** k, (3 * j + 2) / 3 ** k
                    bars.append((tuple(lo), tuple(hi)))
    return bars


def menger_tree(depth=MENGER_DEPTH):
    d = os.path.join(INPUTS, "menger%d" % depth)
    want = "v%s menger %d %r" % (INPUT_VERSION, depth, MENGER_MARGIN)

    def make(tree):
        bars = menger_bars(depth)
        log("  generating %s: the unit cube and %d bars ..." % (d, len(bars)))
        _write_tri_ply(os.path.join(d, "cube.ply"), *box_surface((0, 0, 0), (1, 1, 1)))
        leaves = []
        for k, (lo, hi) in enumerate(bars):
            name = "bar_%03d.ply" % k
            _write_tri_ply(os.path.join(d, name), *box_surface(lo, hi))
            leaves.append({"mesh": name})
        with open(tree + ".tmp", "w") as fh:
            json.dump({"difference": [{"mesh": "cube.ply"}, {"union": leaves}]}, fh)
        os.replace(tree + ".tmp", tree)

    return _cached(os.path.join(d, "tree.json"), want, make)


def _prep_menger():
    tree = menger_tree()
    meshes = leaves_of(tree)
    return {"size": "cube − ∪ %d bars" % (len(meshes) - 1), "tree": tree, "meshes": meshes,
            "out": workdir("boolean_menger%d.ply" % MENGER_DEPTH), "input_bytes": mesh_bytes_of(*meshes)}


def _mf_menger(p):
    import manifold3d
    bars = manifold3d.Manifold.batch_boolean([_manifold(V, F) for V, F in p["meshes"][1:]],
                                             manifold3d.OpType.Add)
    return _manifold_arrays(_manifold(*p["meshes"][0]) - bars)


def _igl_menger(p):
    """One mesh_boolean: the cube minus all bars as one (self-intersecting) operand: libigl's
    winding-number semantics make that the union of the bars."""
    import igl.copyleft.cgal
    VB, FB = concat(p["meshes"][1:])
    VA, FA = p["meshes"][0]
    return igl.copyleft.cgal.mesh_boolean(VA, FA, VB, FB, "minus")


register(Workload(
    name="boolean/menger-sponge-3",
    prepare=_prep_menger,
    pymesh=lambda p: ["csg", p["tree"], "-o", p["out"]],
    peers={"manifold3d": _mf_menger, "libigl": _igl_menger},
    mem_target=MEMORY_TARGET_BOOLEAN,
    note="Menger sponge of depth %d: the unit cube minus the union of its %d square bars (per level "
         "k and axis, the prisms through the whole cube; many coplanar faces). pymesh: one `csg` "
         "{\"difference\": [cube, {\"union\": [bars...]}]}; manifold3d: cube − batch_boolean(bars, "
         "Add); libigl: one mesh_boolean(cube, bars concatenated, 'minus'). The volume is checked "
         "against (20/27)^%d" % (MENGER_DEPTH, len(menger_bars(MENGER_DEPTH)), MENGER_DEPTH),
    verify=_verify_solid(lambda p: (20.0 / 27.0) ** MENGER_DEPTH, "(20/27)^%d" % MENGER_DEPTH, tol=1e-12),
))


# --- solid/outer-hull-r6, solid/cells-r6 --------------------------------------------------------
SOLID_ORDER = 6


def _prep_solid(kind):
    def prep():
        import numpy as np
        pa, pb = icosphere_file(SOLID_ORDER), icosphere_file(SOLID_ORDER, BOOL_OFFSET)
        VA, FA = load_tri(pa)
        VB, FB = load_tri(pb)
        # One self-intersecting soup: both spheres in one mesh.
        V = np.vstack([VA, VB])
        F = np.vstack([FA, FB + len(VA)])
        path = workdir("solid_soup_r%d.ply" % SOLID_ORDER)
        if not os.path.exists(path):
            _write_tri_ply(path, V, F)
        return {"size": size_text(len(F), os.path.getsize(path), len(V)), "path": path, "V": V, "F": F,
                "elems": len(F), "out": workdir("solid_%s_r%d.ply" % (kind, SOLID_ORDER)),
                "input_bytes": mesh_bytes_of((V, F)), "bytes": os.path.getsize(path)}
    return prep


def _igl_outer_hull(p):
    import igl.copyleft.cgal
    return igl.copyleft.cgal.outer_hull(p["V"], p["F"])[1]


def _igl_cells(p):
    # PyMesh's partition_into_cells: resolve the intersections, then extract the cells.
    import igl.copyleft.cgal
    r = igl.copyleft.cgal.remesh_self_intersections(p["V"], p["F"])
    return igl.copyleft.cgal.extract_cells(r[0], r[1])[0]


def _union_volume(p):
    """The union's volume by manifold3d (None when it is missing or fails)."""
    try:
        VA, FA = load_tri(icosphere_file(SOLID_ORDER))
        VB, FB = load_tri(icosphere_file(SOLID_ORDER, BOOL_OFFSET))
        V, F = _manifold_arrays(_manifold(VA, FA) + _manifold(VB, FB))
    except Exception:
        return None
    return tri_volume(V, F)


def _verify_cells(p):
    import json as _json
    rep = p.get("report")
    if not rep or not os.path.exists(rep):
        return "no report"
    with open(rep) as fh:
        r = _json.load(fh)
    w = sorted(r["cell_winding_numbers"])
    p.setdefault("info", []).append("pymesh: %d cells, winding numbers %s" % (r["num_cells"], w))
    return None if w == [0, 1, 1, 2] else "expected 4 cells with winding numbers 0, 1, 1, 2"


register(Workload(
    name="solid/outer-hull-r%d" % SOLID_ORDER,
    prepare=_prep_solid("hull"),
    pymesh=lambda p: ["outer-hull", p["path"], "-o", p["out"]],
    peers={"libigl": _igl_outer_hull},
    elem_rate="tri",
    mem_target=MEMORY_TARGET_BOOLEAN,
    note="outer hull of a self-intersecting soup: two unit icospheres of order %d (at 0 and "
         "(0.3, 0.2, 0.1)) in one mesh. pymesh: outer-hull FILE (read, arrangement, cells, write); "
         "libigl: copyleft.cgal.outer_hull (in memory). The volume is checked against manifold3d's "
         "union (1e-6)" % SOLID_ORDER,
    verify=_verify_solid(_union_volume, "the union (manifold3d)", tol=1e-6),
))

register(Workload(
    name="solid/cells-r%d" % SOLID_ORDER,
    prepare=_prep_solid("cells"),
    pymesh=lambda p: ["cells", p["path"], "-o", p["out"], "--report", p.setdefault(
        "report", workdir("solid_cells_r%d.json" % SOLID_ORDER))],
    peers={"libigl": _igl_cells},
    elem_rate="tri",
    mem_target=MEMORY_TARGET_BOOLEAN,
    note="partition_into_cells of the same soup: 4 cells, winding numbers 0, 1, 1, 2. pymesh: "
         "cells FILE (read, arrangement, cells, write the resolved mesh with its attributes); "
         "libigl: copyleft.cgal.remesh_self_intersections + extract_cells (in memory)",
    verify=_verify_cells,
))


# --- planar/union-2x100k ------------------------------------------------------------------------
PLANAR_N = 100_000


def _wavy(n, cx, cy, waves, amp, phase):
    import numpy as np
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    r = 1.0 + amp * np.sin(waves * t + phase)
    return np.column_stack([cx + r * np.cos(t), cy + r * np.sin(t)])


def _write_loop_wire(path, P):
    n = len(P)
    with open(path, "w") as fh:
        fh.write("".join("v %r %r\n" % (float(x), float(y)) for x, y in P))
        fh.write("".join("l %d %d\n" % (i + 1, (i + 1) % n + 1) for i in range(n)))


def _prep_planar():
    A = _wavy(PLANAR_N, 0.0, 0.0, 397, 0.02, 0.0)
    B = _wavy(PLANAR_N, 0.5, 0.1, 613, 0.03, 0.7)
    pa, pb = workdir("planar_a_100k.wire"), workdir("planar_b_100k.wire")
    for path, P in ((pa, A), (pb, B)):
        if not os.path.exists(path):
            _write_loop_wire(path, P)
    m = 2.0 ** 50 / 2.0
    ints = [[(int(round(x * m)), int(round(y * m))) for x, y in P] for P in (A, B)]
    return {"size": "2×100k-vertex polygons", "A": pa, "B": pb, "PA": A, "PB": B, "IA": ints[0],
            "IB": ints[1], "scale": m, "out": workdir("planar_union.wire"),
            "bytes": os.path.getsize(pa) + os.path.getsize(pb)}


def _pyclipper_union(p):
    import pyclipper as pc
    c = pc.Pyclipper()
    c.AddPath(p["IA"], pc.PT_SUBJECT, True)
    c.AddPath(p["IB"], pc.PT_CLIP, True)
    sol = c.Execute(pc.CT_UNION, pc.PFT_NONZERO, pc.PFT_NONZERO)
    p["pyclipper_area"] = sum(pc.Area(s) for s in sol) / p["scale"] ** 2
    return sol


def _shapely_union(p):
    import shapely
    return shapely.union(shapely.Polygon(p["PA"]), shapely.Polygon(p["PB"]))


def _verify_planar(p):
    rep = p.get("report")
    if not rep or not os.path.exists(rep):
        return "no report"
    with open(rep) as fh:
        r = json.load(fh)
    ref = p.get("pyclipper_area")
    if ref is None:
        try:
            _pyclipper_union(p)
            ref = p["pyclipper_area"]
        except Exception:
            return None
    rel = abs(r["area"] - ref) / ref
    p.setdefault("info", []).append("pymesh area %.15g, pyclipper %.15g (rel %.1e), %d contours"
                                    % (r["area"], ref, rel, r["num_contours"]))
    return None if rel <= 1e-12 else "area differs from pyclipper's by %.1e relative" % rel


register(Workload(
    name="planar/union-2x100k",
    prepare=_prep_planar,
    pymesh=lambda p: ["boolean", p["A"], p["B"], "--op", "union", "--fill-rule", "non-zero", "-o", p["out"],
                      "--report", p.setdefault("report", workdir("planar_union.json"))],
    peers={"pyclipper": _pyclipper_union, "shapely": _shapely_union},
    note="union of two wavy closed 100k-vertex polygons (r = 1 + 0.02 sin 397t at 0, r = 1 + 0.03 "
         "sin(613t + 0.7) at (0.5, 0.1)). pymesh: boolean A.wire B.wire -o U.wire (read two text "
         "files, exact 2D engine, write the contours); pyclipper: AddPath ×2 + Execute(CT_UNION, "
         "non-zero) on integer coordinates at 2^49 (in memory); shapely: union of two Polygons "
         "(in memory). Area checked against pyclipper's (1e-12)",
    verify=_verify_planar,
))


# --- triangle/* (issue 8): Delaunay, CDT, quality refinement ---------------------------------------
TRI_POINTS = 1_000_000
TRI_SEGMENTS = 100_000
TRI_REFINE_AREA = 0.8 * math.pi / 1e6   # unit disk: ~1.9M triangles


def _tri_write_poly(path, P, S, H):
    with open(path, "w") as fh:
        fh.write("%d 2 0 0\n" % len(P))
        fh.write("".join("%d %r %r\n" % (i + 1, float(x), float(y)) for i, (x, y) in enumerate(P)))
        fh.write("%d 0\n" % len(S))
        fh.write("".join("%d %d %d\n" % (i + 1, a + 1, b + 1) for i, (a, b) in enumerate(S)))
        fh.write("%d\n" % len(H))
        fh.write("".join("%d %r %r\n" % (i + 1, x, y) for i, (x, y) in enumerate(H)))


def _prep_tri_points():
    import numpy as np
    P = np.random.default_rng(8).random((TRI_POINTS, 2))
    path = workdir("tri_points_1M.node")
    if not os.path.exists(path):
        with open(path, "w") as fh:
            fh.write("%d 2 0 0\n" % len(P))
            fh.write("".join("%d %r %r\n" % (i + 1, float(x), float(y)) for i, (x, y) in enumerate(P)))
    return {"size": "1M uniform points", "path": path, "P": P, "out": workdir("tri_delaunay.ply"),
            "elems": 2 * TRI_POINTS, "report": workdir("tri_delaunay.json")}


def _prep_tri_cdt():
    import numpy as np
    holes = [(-0.4, -0.4), (0.4, -0.4), (0.4, 0.4), (-0.4, 0.4)]
    n_hole = 5_000
    n_out = TRI_SEGMENTS - len(holes) * n_hole
    t = np.linspace(0, 2 * np.pi, n_out, endpoint=False)
    r = 1.0 + 0.02 * np.sin(397 * t)
    pts = [np.column_stack([r * np.cos(t), r * np.sin(t)])]
    segs = [(i, (i + 1) % n_out) for i in range(n_out)]
    th = np.linspace(0, 2 * np.pi, n_hole, endpoint=False)[::-1]
    for k, (cx, cy) in enumerate(holes):
        base = n_out + k * n_hole
        pts.append(np.column_stack([cx + 0.2 * np.cos(th), cy + 0.2 * np.sin(th)]))
        segs += [(base + i, base + (i + 1) % n_hole) for i in range(n_hole)]
    P, S = np.vstack(pts), np.array(segs)
    path = workdir("tri_cdt_100k.poly")
    if not os.path.exists(path):
        _tri_write_poly(path, P, S, holes)
    return {"size": "100k-segment polygon, 4 holes", "path": path, "P": P, "S": S, "H": np.array(holes),
            "out": workdir("tri_cdt.ply"), "report": workdir("tri_cdt.json")}


def _prep_tri_disk(angle):
    def prep():
        import numpy as np
        t = np.linspace(0, 2 * np.pi, 256, endpoint=False)
        P = np.column_stack([np.cos(t), np.sin(t)])
        S = np.array([(i, (i + 1) % 256) for i in range(256)])
        path = workdir("tri_disk.poly")
        if not os.path.exists(path):
            _tri_write_poly(path, P, S, [])
        return {"size": "unit disk, %g°, area ≤ %.2e" % (angle, TRI_REFINE_AREA), "path": path, "P": P,
                "S": S, "angle": angle, "out": workdir("tri_refine%d.ply" % angle), "elems": 1_900_000,
                "report": workdir("tri_refine%d.json" % angle)}
    return prep


def _tri_report_info(p):
    with open(p["report"]) as fh:
        r = json.load(fh)
    p.setdefault("info", []).append("pymesh: %d triangles, %d Steiner points, min angle %.2f°"
                                    % (r["num_faces"], r["num_steiner_points"], r["min_angle"]))
    if "angle" in p and r["min_angle"] < p["angle"]:
        return "min angle %.3f below %g" % (r["min_angle"], p["angle"])
    return None


def _triangle_delaunay(p):
    import triangle as tr
    return tr.triangulate({"vertices": p["P"]}, "Q")


def _scipy_delaunay(p):
    from scipy.spatial import Delaunay
    return Delaunay(p["P"])


def _triangle_cdt(p):
    import triangle as tr
    return tr.triangulate({"vertices": p["P"], "segments": p["S"], "holes": p["H"]}, "pQ")


def _triangle_refine(p):
    import triangle as tr
    return tr.triangulate({"vertices": p["P"], "segments": p["S"]}, "pq%ga%.12fQ" % (p["angle"], TRI_REFINE_AREA))


def _tri_argv(extra):
    return lambda p: ["triangulate", p["path"], "-o", p["out"], "--report", p["report"], "--timings"] + extra(p)


register(Workload(
    name="triangle/delaunay-1M",
    prepare=_prep_tri_points,
    pymesh=_tri_argv(lambda p: ["--min-angle", "0"]),
    peers={"triangle": _triangle_delaunay, "scipy": _scipy_delaunay},
    report_time="compute",
    elem_rate="tri",
    quick=False,
    note="Delaunay of 1M uniform points. pymesh: triangulate points.node --min-angle 0, its report's "
         "compute time (read and write excluded); triangle: triangulate(vertices, 'Q'); scipy: "
         "spatial.Delaunay (qhull). Target (issue 8): ≤ 0.6 × Triangle's time",
    verify=_tri_report_info,
))

register(Workload(
    name="triangle/cdt-100k",
    prepare=_prep_tri_cdt,
    pymesh=_tri_argv(lambda p: ["--min-angle", "0"]),
    peers={"triangle": _triangle_cdt},
    report_time="compute",
    quick=False,
    note="constrained Delaunay of a wavy 80k-vertex polygon with four 5k-vertex circular holes "
         "(seeds). pymesh: triangulate .poly --min-angle 0 (compute time); triangle: 'pQ' with "
         "holes. Target (issue 8): ≤ Triangle's time",
    verify=_tri_report_info,
))

for _angle in (20, 30):
    register(Workload(
        name="triangle/refine-%d" % _angle,
        prepare=_prep_tri_disk(_angle),
        pymesh=_tri_argv(lambda p: ["--min-angle", str(p["angle"]), "--max-area", repr(TRI_REFINE_AREA)]),
        peers={"triangle": _triangle_refine},
        report_time="compute",
        elem_rate="tri",
        quick=False,
        note="quality refinement of the unit disk (256-gon) to ~1.9M triangles. pymesh: triangulate "
             "--min-angle A --max-area a (compute time); triangle: 'pqAaaQ'. Target (issue 8): "
             "≥ 1 M tri/s at 30°",
        verify=_tri_report_info,
    ))


# --- tet/* (issue 9): 3D Delaunay --------------------------------------------------------------
TET_POINTS = 1_000_000


def _prep_tet_points():
    import numpy as np
    P = np.random.default_rng(9).random((TET_POINTS, 3))
    path = workdir("tet_points_1M.node")
    if not os.path.exists(path):
        with open(path, "w") as fh:
            fh.write("%d 3 0 0\n" % len(P))
            fh.write("".join("%d %r %r %r\n" % (i + 1, float(x), float(y), float(z))
                             for i, (x, y, z) in enumerate(P)))
    return {"size": "1M uniform points", "path": path, "P": P, "out": workdir("tet_delaunay.msh"),
            "elems": TET_POINTS, "report": workdir("tet_delaunay.json")}


def _igl_tetgen_points(p):
    import numpy as np
    import igl.copyleft.tetgen
    return igl.copyleft.tetgen.tetrahedralize(p["P"], np.zeros((0, 3), dtype=np.int64), flags="Q")[1]


def _tet_report_info(p):
    with open(p["report"]) as fh:
        r = json.load(fh)
    p.setdefault("info", []).append("pymesh: %d tets, volume %.12g (hull %.12g)"
                                    % (r["num_tets"], r["volume"], r["hull_volume"]))
    if abs(r["volume"] - r["hull_volume"]) > 1e-9 * r["hull_volume"]:
        return "tet volumes %r do not add up to the hull's %r" % (r["volume"], r["hull_volume"])
    return None


register(Workload(
    name="tet/delaunay-1M",
    prepare=_prep_tet_points,
    pymesh=lambda p: ["tetrahedralize", p["path"], "-o", p["out"], "--report", p["report"], "--timings"],
    peers={"libigl": _igl_tetgen_points, "scipy": lambda p: __import__("scipy.spatial").spatial.Delaunay(p["P"])},
    full_only={"scipy": "qhull takes ~60 s for 1M points here"},
    report_time="compute",
    elem_rate="pt",
    quick=False,
    note="Delaunay tetrahedralization of 1M uniform points. pymesh: tetrahedralize points.node, its "
         "report's compute time (read, quality statistics and write excluded); libigl: "
         "copyleft.tetgen.tetrahedralize(V, [], 'Q') (TetGen 1.6; the tetgen package segfaults on a "
         "point set); scipy: spatial.Delaunay (qhull, --full only). Target (issue 9): ≤ 1.0 s",
    verify=_tet_report_info,
))


# --- selfintersect/detect-icosphere-r8 ------------------------------------------------------------
def _prep_detect():
    path = icosphere_file(8)
    V, F = load_tri(path)
    return {"size": size_text(len(F), os.path.getsize(path), len(V)), "path": path, "V": V, "F": F,
            "elems": len(F), "pairs": workdir("selfintersect_r8.dmat")}


def _igl_detect(p):
    import igl.copyleft.cgal
    return igl.copyleft.cgal.remesh_self_intersections(p["V"], p["F"], detect_only=True)[2]


def _pml_detect(p):
    pml = _pymeshlab()
    ms = pml.MeshSet()
    ms.add_mesh(pml.Mesh(p["V"], p["F"].astype("int32")))
    ms.compute_selection_by_self_intersections_per_face()
    return ms.current_mesh().selected_face_number()


def _verify_no_pairs(p):
    """pymesh's --output .dmat (binary: "0 0", then "cols rows"): the icosphere is clean."""
    with open(p["pairs"], "rb") as fh:
        head = [fh.readline().split() for _ in range(2)]
    rows = int(head[1][1]) if head[0] == [b"0", b"0"] else int(head[0][1])
    p.setdefault("info", []).append("pymesh found %d intersecting pairs (expected 0)" % rows)
    return None if rows == 0 else "pymesh reports %d intersecting pairs on a clean icosphere" % rows


register(Workload(
    name="selfintersect/detect-icosphere-r8",
    prepare=_prep_detect,
    pymesh=lambda p: ["self-intersections", p["path"], "--output", p["pairs"]],
    peers={"libigl": _igl_detect, "pymeshlab": _pml_detect},
    elem_rate="tri",
    rate_target=(DETECT_TARGET, "self-intersection detection ≥ 1.5 M tri/s"),
    note="self-intersection detection on the clean 1.3M-face icosphere (0 pairs). pymesh: "
         "self-intersections FILE --output pairs.dmat (read + detect); libigl: "
         "copyleft.cgal.remesh_self_intersections(detect_only=True); pymeshlab: "
         "compute_selection_by_self_intersections_per_face",
    verify=_verify_no_pairs,
))

# ----------------------------------------------------------------------------------------------
# Convex hulls (issue 7): pymesh hull (a subprocess: read a binary .dmat of the points, exact
# hull, write a binary PLY) against scipy's qhull ConvexHull and trimesh.convex.convex_hull
# (qhull, plus trimesh's orientation fix), in memory, on the same points.
# ----------------------------------------------------------------------------------------------

HULL_N = 1_000_000
HULL_TARGETS = {"uniform": 0.15, "sphere": 2.0}   # issue 7: seconds for 1M points


def _write_dmat(path, P):
    """Binary libigl .dmat (`0 0`, `cols rows`, little-endian doubles, column-major), atomically."""
    import numpy as np
    tmp = path + ".tmp"
    with open(tmp, "wb") as fh:
        fh.write(b"0 0\n%d %d\n" % (P.shape[1], P.shape[0]))
        fh.write(np.asfortranarray(P, dtype="<f8").tobytes(order="F"))
    os.replace(tmp, path)


def hull_points(kind, n=HULL_N):
    """(path, P): n seeded points uniform in the unit cube, or on the unit sphere (normalised
    Gaussians: every point is a hull vertex), as a binary .dmat, cached."""
    import numpy as np
    path = os.path.join(INPUTS, "hull_%s_%d.dmat" % (kind, n))

    def make(path):
        log("  generating %s ..." % os.path.basename(path))
        rng = np.random.default_rng(7)
        if kind == "uniform":
            P = rng.random((n, 3))
        else:
            P = rng.normal(size=(n, 3))
            P /= np.linalg.norm(P, axis=1)[:, None]
        _write_dmat(path, P)

    _cached(path, "v%s hull %s %d" % (INPUT_VERSION, kind, n), make)
    with open(path, "rb") as fh:
        fh.readline()
        cols, rows = (int(x) for x in fh.readline().split())
        P = np.frombuffer(fh.read(), dtype="<f8").reshape(cols, rows).T.copy()
    return path, P


def _scipy_hull(p):
    import scipy.spatial
    h = scipy.spatial.ConvexHull(p["P"])
    return h.vertices, h.simplices


def _trimesh_hull(p):
    return _trimesh().convex.convex_hull(p["P"])


def _verify_hull(kind):
    """pymesh's report (the last run): the hull's counts, its compute time (the hull alone, from
    --timings: read and write excluded) and, for the sphere, every point a vertex."""
    def verify(p):
        with open(p["report"]) as fh:
            r = json.load(fh)
        t = r["timings"]
        V, F = load_tri(p["out"])
        closed, om = edge_check(F)
        p.setdefault("info", []).append(
            "pymesh hull V=%d F=%d %s; pymesh compute %.3f s (read %.3f, write %.3f, total %.3f)" % (
                r["num_vertices"], r["num_faces"],
                "closed+oriented" if closed and om else "NOT closed/oriented",
                t["compute"], t["read"], t["write"], t["total"]))
        if not (closed and om):
            return "pymesh's hull is not a closed oriented manifold"
        if kind == "sphere" and r["num_vertices"] != len(p["P"]):
            return "%d of %d points on the sphere are hull vertices" % (r["num_vertices"], len(p["P"]))
        return None
    return verify


def add_hull(kind):
    def prep():
        path, P = hull_points(kind)
        return {"size": "%s pts" % human_count(len(P)), "path": path, "P": P, "elems": len(P),
                "bytes": os.path.getsize(path), "out": workdir("hull_%s.ply" % kind),
                "report": workdir("hull_%s.json" % kind)}

    secs = HULL_TARGETS[kind]
    register(Workload(
        name="hull/%s-1M" % kind,
        prepare=prep,
        pymesh=lambda p: ["hull", p["path"], "-o", p["out"], "--timings", "--report", p["report"]],
        peers={"scipy": _scipy_hull, "trimesh": _trimesh_hull},
        elem_rate="pt",
        rate_target=(HULL_N / secs, "issue 7: 1M %s points ≤ %g s" % (kind, secs)),
        quick=kind == "uniform",
        note="convex hull of 1M points %s (seeded). pymesh: hull POINTS.dmat -o H.ply (read, exact "
             "hull, write; the note gives the compute time alone); scipy: spatial.ConvexHull(P) "
             "(qhull); trimesh: convex.convex_hull(P) (qhull + orientation)" % (
                 "uniform in the unit cube" if kind == "uniform" else
                 "on the unit sphere (all on the hull)"),
        verify=_verify_hull(kind),
    ))


for _kind in ("uniform", "sphere"):
    add_hull(_kind)


# ----------------------------------------------------------------------------------------------
# Wires (issue 10): pymesh inflate (Hart's joints and pipes, one closed mesh) of tiled lattices
# against manifold3d's batch union of one cylinder per strut and one sphere per node, the only
# other open route to a watertight lattice. The tiling is made (untimed) by `pymesh tile`.
# ----------------------------------------------------------------------------------------------
WIRE_CORPUS = os.environ.get("PYMESH_CORPUS", os.path.join(os.path.dirname(HERE), "..", "shared",
                                                               "corpus"))
WIRE_THICKNESS = 0.1      # on cells of size 1
WIRE_SIDES = 4            # pymesh --profile and manifold3d's cylinder/sphere segments
WIRE_TARGET = 100_000     # struts per second (issue 10)


def _wire_lattice(pattern, n):
    """`pymesh tile PATTERN --bbox 0 0 0 n n n --reps n n n` as a .wire, cached; (path, V, E)."""
    src = os.path.join(WIRE_CORPUS, "wire", pattern + ".wire")
    path = os.path.join(INPUTS, "wires_%s_%d.wire" % (pattern, n))
    exe = find_pymesh(None)

    def make(out):
        subprocess.run([exe, "tile", src, "-o", out, "--bbox", "0", "0", "0", str(n), str(n), str(n),
                        "--reps", str(n), str(n), str(n)], check=True, capture_output=True)
    _cached(path, "v%s wires %s %d" % (INPUT_VERSION, pattern, n), make)
    import numpy as np
    V, E = [], []
    with open(path) as fh:
        for line in fh:
            w = line.split()
            if w and w[0] == "v":
                V.append([float(x) for x in w[1:4]])
            elif w and w[0] == "l":
                E.append([int(w[1]) - 1, int(w[2]) - 1])
    return path, np.array(V), np.array(E, dtype=np.int64)


def _mf_lattice(p):
    """manifold3d: Manifold.batch_boolean(Add) of a cylinder per edge and a sphere per vertex."""
    import manifold3d as m3
    import numpy as np
    V, E, r = p["V"], p["E"], WIRE_THICKNESS / 2
    parts = [m3.Manifold.sphere(r, WIRE_SIDES).translate(tuple(v)) for v in V]
    for a, b in E:
        d = V[b] - V[a]
        h = float(np.linalg.norm(d))
        z = d / h
        x = np.cross(z, [1.0, 0.0, 0.0] if abs(z[0]) < 0.9 else [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        m = np.column_stack([x, y, z, V[a]])
        parts.append(m3.Manifold.cylinder(h, r, r, WIRE_SIDES).transform(m))
    return m3.Manifold.batch_boolean(parts, m3.OpType.Add).num_tri()


def _verify_wires(p):
    with open(p["report"]) as fh:
        r = json.load(fh)
    t = r["timings"]
    genus = len(p["E"]) - len(p["V"]) + 1
    p.setdefault("info", []).append(
        "pymesh %d struts -> %d faces, genus %s (E-V+1 = %d), %d short edges; inflate %.4f s "
        "(%.0f struts/s), total %.3f s" % (len(p["E"]), r["num_faces"], r["genus"], genus,
                                            r["num_short_edges"], t["inflate"], t["struts_per_second"],
                                            t["total"]))
    if not r["closed"]:
        return "pymesh's lattice is not closed"
    if r["genus"] != genus:
        return "genus %s, expected E - V + 1 = %d" % (r["genus"], genus)
    return None


def add_wires(pattern, n, quick, full_only=None):
    def prep():
        path, V, E = _wire_lattice(pattern, n)
        return {"size": "%s %d^3 (%s struts)" % (pattern, n, human_count(len(E))), "path": path,
                "V": V, "E": E, "elems": len(E), "bytes": os.path.getsize(path),
                "out": workdir("wires_%s_%d.ply" % (pattern, n)),
                "report": workdir("wires_%s_%d.json" % (pattern, n))}

    register(Workload(
        name="wires/%s-%dx%dx%d" % (pattern, n, n, n),
        prepare=prep,
        pymesh=lambda p: ["inflate", p["path"], "-o", p["out"], "-t", str(WIRE_THICKNESS),
                          "--profile", str(WIRE_SIDES), "--pipe-aspect", "0", "--timings",
                          "--report", p["report"]],
        peers={"manifold3d": _mf_lattice},
        elem_rate="strut",
        report_time="inflate",
        rate_target=(WIRE_TARGET, "issue 10: >= 100k struts/s"),
        quick=quick,
        full_only=full_only or {},
        note="inflate the %d^3 tiling of corpus wire/%s.wire (cells of size 1, thickness %g, square "
             "profile, one segment per pipe). pymesh: inflate LATTICE.wire -o M.ply (timed: the "
             "inflation alone, from --timings); manifold3d: batch_boolean(Add) of a %d-segment "
             "cylinder per strut and sphere per node, in memory. Target (issue 10): >= 100k "
             "struts/s; brick5 8^3 <= 20 ms" % (n, pattern, WIRE_THICKNESS, WIRE_SIDES),
        verify=_verify_wires,
    ))


add_wires("brick5", 8, True)
add_wires("diamond", 8, True)
add_wires("brick5", 30, False, {"manifold3d": "the union of 1.6M primitives takes minutes"})
# --- query/*: fast winding numbers, closest points, BVH build (issue 11) -----------------------
QUERY_N = 1_000_000
QUERY_MESHES = {"32k": (128, 128), "1M": TORUS_GRID}   # torus grids: 32,768 and 1,048,576 faces
QUERY_R, QUERY_r = 1.0, 0.4


def query_points(n=QUERY_N):
    """(path, Q): n seeded points uniform in [-1.5, 1.5]² × [-0.5, 0.5], a binary .dmat, cached."""
    import numpy as np
    path = os.path.join(INPUTS, "query_points_%d.dmat" % n)

    def make(path):
        log("  generating %s ..." % os.path.basename(path))
        rng = np.random.default_rng(11)
        Q = rng.random((n, 3)) * [3.0, 3.0, 1.0] - [1.5, 1.5, 0.5]
        _write_dmat(path, Q)

    _cached(path, "v%s query %d" % (INPUT_VERSION, n), make)
    with open(path, "rb") as fh:
        fh.readline()
        cols, rows = (int(x) for x in fh.readline().split())
        Q = np.frombuffer(fh.read(), dtype="<f8").reshape(cols, rows).T.copy()
    return path, Q


def _query_prep(label, what, n=QUERY_N):
    def prep():
        grid = QUERY_MESHES[label]
        mesh = torus_file("ply-binary", grid)
        if grid not in _torus_cache:
            _torus_cache[grid] = torus(*grid)
        V, F = _torus_cache[grid]
        qpath, Q = query_points(n)
        return {"size": "%s q vs %s F" % (human_count(len(Q)), human_count(len(F))),
                "mesh": mesh, "qpath": qpath, "V": V, "F": F, "Q": Q, "elems": len(Q),
                "out": workdir("query_%s_%s.npy" % (what, label)),
                "report": workdir("query_%s_%s.json" % (what, label))}
    return prep


def _torus_inside(Q):
    import numpy as np
    rho = np.hypot(Q[:, 0], Q[:, 1])
    return (rho - QUERY_R) ** 2 + Q[:, 2] ** 2 < QUERY_r ** 2


def _verify_winding(p):
    import numpy as np
    w = np.load(p["out"])
    agree = float(np.mean((w > 0.5) == _torus_inside(p["Q"])))
    with open(p["report"]) as fh:
        t = json.load(fh)["timings"]
    p.setdefault("info", []).append(
        "pymesh inside=%d agree with the smooth torus=%.5f; build %.3f s, total compute %.3f s "
        "(read %.3f)" % (int(np.sum(w > 0.5)), agree, t["build"], t["compute"], t["read"]))
    return None if agree > 0.999 else "inside test agrees with the torus at only %.4f" % agree


def _verify_distance(p):
    import numpy as np
    D = np.load(p["out"])
    Q = p["Q"]
    smooth = np.abs(np.hypot(np.hypot(Q[:, 0], Q[:, 1]) - QUERY_R, Q[:, 2]) - QUERY_r)
    d = np.sqrt(D[:, 0])
    dev = float(np.max(np.abs(d - smooth)))
    with open(p["report"]) as fh:
        t = json.load(fh)["timings"]
    p.setdefault("info", []).append(
        "pymesh mean=%.7f dev_smooth=%.1e; build %.3f s, total compute %.3f s" % (
            float(d.mean()), dev, t["build"], t["compute"]))
    return None if dev < 0.05 else "distances deviate from the smooth torus by %.3g" % dev


def _igl_fwn(p):
    import igl
    return igl.fast_winding_number(p["V"], p["F"], p["Q"])


def _trimesh_contains(p):
    return _trimesh().Trimesh(p["V"], p["F"], process=False).contains(p["Q"])


def _igl_closest(p):
    import igl
    return igl.point_mesh_squared_distance(p["Q"], p["V"], p["F"])


def _igl_aabb(p):
    import igl
    t = igl.AABB()
    t.init(p["V"], p["F"])
    return t


for _label in QUERY_MESHES:
    register(Workload(
        name="query/fwn-%s" % _label,
        prepare=_query_prep(_label, "fwn"),
        pymesh=lambda p: ["winding", p["mesh"], p["qpath"], "-o", p["out"], "--timings",
                          "--report", p["report"]],
        peers={"libigl": _igl_fwn, "trimesh": _trimesh_contains},
        report_time="compute",
        elem_rate="query",
        rate_target=(1e6, "issue 11: fast winding number ≥ 1 M queries/s"),
        quick=_label == "32k",
        note="1M uniform points in [-1.5,1.5]²×[-0.5,0.5] against a torus (R 1, r 0.4). pymesh: "
             "winding MESH Q.dmat -o W.npy (time: its report's compute = BVH build + order-2 "
             "expansions + queries; reading and writing excluded); libigl: fast_winding_number(V, "
             "F, Q) (precompute included); trimesh: Trimesh.contains(Q) (ray parity)",
        verify=_verify_winding,
    ))
    register(Workload(
        name="query/closest-%s" % _label,
        prepare=_query_prep(_label, "closest"),
        pymesh=lambda p: ["distance", p["mesh"], p["qpath"], "-o", p["out"], "--timings",
                          "--report", p["report"]],
        peers={"libigl": _igl_closest},
        report_time="compute",
        elem_rate="query",
        rate_target=(1e6, "issue 11: closest point ≥ 1 M queries/s"),
        quick=_label == "32k",
        note="the same queries and torus: squared distance, face and closest point. pymesh: "
             "distance MESH Q.dmat -o D.npy (report's compute: BVH build + queries); libigl: "
             "point_mesh_squared_distance(Q, V, F) (AABB build included); trimesh's "
             "proximity.closest_point is not run (9 s per 1e4 points on 82k faces)",
        verify=_verify_distance,
    ))


def _bvh_prep():
    base = _query_prep("1M", "bvh", n=1000)()
    base["elems"] = len(base["F"])
    base["size"] = "%s tri" % human_count(len(base["F"]))
    return base


register(Workload(
    name="query/bvh-build-1M",
    prepare=_bvh_prep,
    pymesh=lambda p: ["distance", p["mesh"], p["qpath"], "-o", p["out"], "--timings",
                      "--report", p["report"]],
    peers={"libigl": _igl_aabb},
    report_time="build",
    elem_rate="tri",
    rate_target=(10e6, "issue 11: BVH build ≥ 10 M tri/s"),
    note="BVH over the 1M-face torus. pymesh: the report's build time of `distance` (triangles "
         "gathered, Morton-sorted, tree and boxes); libigl: AABB().init(V, F)",
))


# ----------------------------------------------------------------------------------------------
# fem/*: FEM assembly (issue 12) and sparse solves
# ----------------------------------------------------------------------------------------------
# Assembly: the 1M-triangle torus (binary PLY) and the 1M-tet box (MSH 2.2 binary); pymesh is
# timed by its report's "assemble" timing (assembly alone; reading and writing excluded), libigl
# in-process (cotmatrix / massmatrix on arrays already in memory). Solves: the screened Poisson
# system (L + M) x = M·x₀ of a torus with ~100k and ~1M vertices (L the cotangent Laplacian, M the
# barycentric mass; SPD), written once as Matrix Market; pymesh timed by the report's "solve"
# timing, scipy's spsolve (SuperLU) and cg in-process.

FEM_ASSEMBLY_RATE = 20e6   # issue 12: ≥ 20 M non-zeros/s
FEM_POISSON_GRIDS = {"100k": (400, 250), "1M": (1000, 1000)}
_fem_cache = {}


def _fem_surface():
    if "surface" not in _fem_cache:
        path = torus_file("ply-binary")
        V, F = load_tri(path)
        _fem_cache["surface"] = (path, V, F)
    return _fem_cache["surface"]


def _fem_volume():
    if "volume" not in _fem_cache:
        import meshio
        import numpy as np
        path = volume_file("msh22-binary")
        with quiet():
            m = meshio.read(path)
        _fem_cache["volume"] = (path, np.asarray(m.points, dtype=float),
                                np.asarray(m.cells_dict["tetra"], dtype=np.int64))
    return _fem_cache["volume"]


def _verify_fem_assembly(p):
    with open(p["report"]) as fh:
        r = json.load(fh)
    t = r["timings"]
    p.setdefault("info", []).append(
        "pymesh %s: %dx%d, nnz %d, assembly %.3f s = %.1f M nnz/s (read %.2f s, write %.2f s)" % (
            r["type"], r["rows"], r["cols"], r["nnz"], t["assemble"], r["nnz"] / t["assemble"] / 1e6,
            t["read"], t["write"]))
    return None


def add_fem_assembly(kind, mesh):
    def prep():
        path, V, F = _fem_surface() if mesh == "surface" else _fem_volume()
        ext = "npz"
        return {"size": "%s %s" % (human_count(len(F)), "tri" if mesh == "surface" else "tet"),
                "path": path, "V": V, "F": F, "bytes": os.path.getsize(path),
                "out": workdir("fem_%s_%s.%s" % (kind, mesh, ext)),
                "report": workdir("fem_%s_%s.json" % (kind, mesh)), "elems": len(F)}

    def igl_lap(p):
        import igl
        return igl.cotmatrix(p["V"], p["F"])

    def igl_mass(p):
        import igl
        t = igl.MASSMATRIX_TYPE_VORONOI if mesh == "surface" else igl.MASSMATRIX_TYPE_BARYCENTRIC
        return igl.massmatrix(p["V"], p["F"], t)

    peers = {"laplacian": {"libigl": igl_lap},
             "mass": {"libigl": igl_mass},
             "stiffness": {}}[kind]
    pm_kind = {"laplacian": "laplacian", "stiffness": "stiffness",
               "mass": "voronoi_mass" if mesh == "surface" else "lumped_mass"}[kind]
    if kind == "stiffness" and mesh == "surface":
        return  # elasticity needs a solid: the tet box only
    register(Workload(
        name="fem/%s-%s" % (kind, mesh),
        prepare=prep,
        pymesh=lambda p: ["assemble", pm_kind, p["path"], "-o", p["out"], "--young", "1000",
                          "--poisson", "0.3", "--timings", "--report", p["report"]],
        peers=peers,
        report_time="assemble",
        elem_rate="tri" if mesh == "surface" else "tet",
        quick=kind == "laplacian",
        note="assemble %s on the %s (pymesh: `assemble %s`, timed by the report's assembly time; "
             "%s)" % (kind, "1M-triangle torus" if mesh == "surface" else "1M-tet box", pm_kind,
                      {"laplacian": "libigl: cotmatrix(V, F)",
                       "mass": "libigl: massmatrix(V, F, %s)" % (
                           "VORONOI" if mesh == "surface" else "BARYCENTRIC"),
                       "stiffness": "no peer assembles linear elasticity"}[kind]),
        verify=_verify_fem_assembly,
    ))


for _mesh in ("surface", "volume"):
    for _kind in ("laplacian", "mass", "stiffness"):
        add_fem_assembly(_kind, _mesh)


def fem_poisson(size):
    """(A.mtx path, b.txt path, A csr, b) of the screened Poisson system of a torus, cached."""
    import numpy as np
    import scipy.io
    import scipy.sparse as sp
    key = "poisson_" + size
    if key in _fem_cache:
        return _fem_cache[key]
    nu, nv = FEM_POISSON_GRIDS[size]
    a_path = os.path.join(INPUTS, "poisson_%s.mtx" % size)
    b_path = os.path.join(INPUTS, "poisson_%s_b.txt" % size)
    stamp = a_path + ".ok"
    want = "v%s poisson %d %d" % (INPUT_VERSION, nu, nv)
    if os.path.exists(a_path) and os.path.exists(b_path) and os.path.exists(stamp) \
            and open(stamp).read() == want:
        A = sp.csr_matrix(scipy.io.mmread(a_path))
        b = np.loadtxt(b_path)
    else:
        import igl
        os.makedirs(INPUTS, exist_ok=True)
        V, F = torus(nu, nv)
        log("  generating %s (%d vertices) ..." % (os.path.basename(a_path), len(V)))
        M = igl.massmatrix(V, F, igl.MASSMATRIX_TYPE_BARYCENTRIC)
        A = sp.csr_matrix(-igl.cotmatrix(V, F) + M)
        b = M @ V[:, 0]
        scipy.io.mmwrite(a_path + ".tmp.mtx", A, symmetry="symmetric")
        os.replace(a_path + ".tmp.mtx", a_path)
        np.savetxt(b_path, b, fmt="%.17g")
        with open(stamp, "w") as fh:
            fh.write(want)
    _fem_cache[key] = (a_path, b_path, A, b)
    return _fem_cache[key]


def _verify_fem_solve(p):
    import numpy as np
    with open(p["report"]) as fh:
        r = json.load(fh)
    x = np.loadtxt(p["out"])
    err = float(np.linalg.norm(p["A"] @ x - p["b"]) / np.linalg.norm(p["b"]))
    p.setdefault("info", []).append(
        "pymesh %s: n=%d nnz=%d, solve %.3f s (read %.2f s), residual %.1e (numpy check %.1e), "
        "%d iterations" % (r["solver"], r["rows"], r["nnz"], r["timings"]["solve"],
                           r["timings"]["read"], r["residual"], err, r["iterations"]))
    return None if err < 1e-8 else "residual %.1e" % err


def add_fem_solve(solver, size):
    def prep():
        a_path, b_path, A, b = fem_poisson(size)
        return {"size": "%s rows, %s nnz" % (human_count(A.shape[0]), human_count(A.nnz)),
                "A": A, "b": b, "a_path": a_path, "b_path": b_path, "bytes": os.path.getsize(a_path),
                "out": workdir("fem_x_%s_%s.txt" % (solver, size)),
                "report": workdir("fem_x_%s_%s.json" % (solver, size))}

    def spsolve(p):
        import scipy.sparse as sp
        import scipy.sparse.linalg as spl
        return spl.spsolve(sp.csc_matrix(p["A"]), p["b"])

    def cg(p):
        import scipy.sparse.linalg as spl
        x, info = spl.cg(p["A"], p["b"], rtol=1e-10, maxiter=20 * p["A"].shape[0])
        return x

    extra = [] if solver == "LLT" else ["--tolerance", "1e-10", "--preconditioner", "jacobi"]
    register(Workload(
        name="fem/%s-poisson-%s" % (solver.lower(), size),
        prepare=prep,
        pymesh=lambda p: ["solve", p["a_path"], p["b_path"], "-o", p["out"], "--solver", solver,
                          *extra, "--timings", "--report", p["report"]],
        peers={"scipy": spsolve} if solver == "LLT" else {"scipy": cg},
        report_time="solve",
        quick=size == "100k",
        note="screened Poisson (L + M) x = M·x₀ on a torus (%s vertices). pymesh: solve --solver %s "
             "(timed by the report's solve time; reading the .mtx excluded); scipy: %s" % (
                 size, solver, "sparse.linalg.spsolve (SuperLU, COLAMD)" if solver == "LLT" else
                 "sparse.linalg.cg(rtol=1e-10), unpreconditioned; pymesh CG with Jacobi"),
        verify=_verify_fem_solve,
    ))


for _size in ("100k", "1M"):
    for _solver in ("LLT", "CG"):
        add_fem_solve(_solver, _size)

# ----------------------------------------------------------------------------------------------
# Running and reporting
# ----------------------------------------------------------------------------------------------

def peer_available(peer):
    try:
        importlib.import_module(peer_module(peer))
        return True
    except Exception:
        return False


def run_workload(w, exe, runs, skip_pymesh=False):
    row = {"workload": w.name, "note": w.note, "pymesh": None, "peers": {}}
    p = w.prepare()
    row["size"] = p.get("size")
    row["bytes"] = p.get("bytes")
    cleanup = (lambda: w.cleanup(p)) if w.cleanup else None

    def mb_per_s(res, who):
        if not w.mbps or not res.get("best"):
            return
        path = None
        if w.mbps == "input":
            path = p.get("path")
        elif isinstance(p.get("out"), dict):
            path = p["out"].get(who)
        elif w.mbps == "output":
            path = p.get("out")
        if path and os.path.exists(path):
            # an input's "bytes" may cover several files (.node + .ele); outputs: all siblings
            res["bytes"] = p["bytes"] if w.mbps == "input" and p.get("bytes") else file_bytes(path)
            res["mb_per_s"] = res["bytes"] / 1e6 / res["best"]

    def measure(who, fn):
        # For MB/s of outputs, time without cleanup of the last sample: run the cleanup before
        # each sample instead, and leave the last output to be measured.
        try:
            if w.mbps == "output" and cleanup:
                cleanup()
                res = time_it(fn, runs, cleanup=None)
            else:
                res = time_it(fn, runs, cleanup=cleanup)
            mb_per_s(res, who)
            if w.elem_rate and p.get("elems"):
                res["elems_per_s"] = p["elems"] / res["best"]
                res["elem_unit"] = w.elem_rate
        except Exception as e:  # a failing tool gets "ERR", the run goes on
            res = {"best": None, "error": ("%s: %s" % (type(e).__name__, e)).splitlines()[0][:200]}
        return res

    if exe and not skip_pymesh:
        log("  pymesh %s" % " ".join(w.pymesh(p)))
        rss = []
        call = pymesh_call(exe, w.pymesh(p), rss)
        if w.report_time:
            def call(base=call, key=w.report_time):
                base()
                with open(p["report"]) as fh:
                    return Elapsed(json.load(fh)["timings"][key])
        row["pymesh"] = measure("pymesh", call)
        if rss:
            row["pymesh"]["peak_rss"] = max(rss)      # over the warm-up and every timed run
            row["pymesh"]["rss_samples"] = rss
        if row["pymesh"].get("error") and w.check_input:
            row["note"] += "; pymesh rejects %s's %s: %s" % (
                w.check_input, os.path.basename(p.get("path", "?")), row["pymesh"]["error"])
        if w.verify and not row["pymesh"].get("error"):
            try:
                problem = w.verify(p)
            except Exception as e:
                problem = "verify failed: %s: %s" % (type(e).__name__, e)
            row["pymesh"]["verified"] = problem is None
            if problem:
                row["note"] += "; " + problem
                row["pymesh"]["verify_problem"] = problem
        if p.get("info"):                 # what verify measured on pymesh's output
            row["note"] += "; " + "; ".join(p["info"])
            row["pymesh"]["checked"] = p["info"]
    if w.mbps == "input" and p.get("verts") is not None:
        mb = mesh_bytes(p["dim"], p["verts"], p["k"], p["elems"])
        row["memory"] = {"file_bytes": p["bytes"], "mesh_bytes": mb,
                         "budget_bytes": p["bytes"] + mb,
                         "peak_rss": (row["pymesh"] or {}).get("peak_rss")}
        if row["memory"]["peak_rss"]:
            row["memory"]["ratio"] = row["memory"]["peak_rss"] / row["memory"]["budget_bytes"]
    elif w.mem_target and p.get("input_bytes"):
        # against the operands' in-memory size. The column has a ~10 MB floor (the spawner), so a
        # small row is judged only when its RSS is beyond what that floor explains (≥ 100 MB) or
        # its budget is large (target × input ≥ 100 MB)
        rss = (row["pymesh"] or {}).get("peak_rss")
        row["memory"] = {"kind": "input", "mesh_bytes": p["input_bytes"],
                         "budget_bytes": p["input_bytes"], "peak_rss": rss, "target": w.mem_target,
                         "judged": w.mem_target * p["input_bytes"] >= 100e6 or (rss or 0) >= 100e6}
        if rss:
            row["memory"]["ratio"] = rss / p["input_bytes"]
    if w.rate_target:
        row["rate_target"] = {"per_s": w.rate_target[0], "label": w.rate_target[1]}
    if w.target:
        row["target"] = {"mb_per_s": w.target[0], "label": w.target[1], "stated": w.target[2]}
    skipped = []
    for peer, fn in w.peers.items():
        if not peer_available(peer):
            row["peers"][peer] = {"best": None, "missing": True}
            continue
        if peer in w.full_only and not FULL:
            row["peers"][peer] = {"best": None, "skipped": w.full_only[peer]}
            skipped.append("%s not run (%s)" % (peer, w.full_only[peer]))
            continue
        log("  %s" % peer)
        row["peers"][peer] = measure(peer, lambda fn=fn: fn(p))
    if skipped:
        row["note"] += "; " + "; ".join(skipped)
    if cleanup:
        cleanup()
    pm = (row["pymesh"] or {}).get("best")
    row["ratios"] = {peer: (pm / r["best"] if pm and r.get("best") else None)
                     for peer, r in row["peers"].items()}
    return row


def cell(res):
    if res is None:
        return "-"
    if res.get("missing") or res.get("skipped"):
        return "-"
    if res.get("error"):
        return "ERR"
    s = fmt_time(res["best"])
    if len(res.get("samples", [])) == 1:
        s += " (n=1)"
    if res.get("mb_per_s"):
        s += ", %.0f MB/s" % res["mb_per_s"]
    if res.get("elems_per_s"):
        s += ", %.2f M%s/s" % (res["elems_per_s"] / 1e6, res.get("elem_unit", "tet"))
    return s


def fmt_mb(n):
    return "-" if n is None else "%.1f MB" % (n / 1e6)


def render(head, body):
    widths = [max(len(x[i]) for x in [head] + body) for i in range(len(head))]
    out = ["| " + " | ".join(h.ljust(w) for h, w in zip(head, widths)) + " |",
           "|" + "|".join("-" * (w + 2) for w in widths) + "|"]
    for line in body:
        out.append("| " + " | ".join(c.ljust(w) for c, w in zip(line, widths)) + " |")
    return "\n".join(out)


def memory_table(rows):
    """Per read row: pymesh's peak RSS against file size + mesh size (8·dim·V + 4·k·elements)."""
    head = ["read row", "file", "mesh", "file+mesh", "pymesh peak RSS", "RSS/(file+mesh)",
            "≤ %g×" % MEMORY_TARGET]
    body = []
    for r in rows:
        m = r.get("memory")
        if not m or m.get("kind") == "input":
            continue
        q = m.get("ratio")
        body.append([r["workload"], fmt_mb(m["file_bytes"]), fmt_mb(m["mesh_bytes"]),
                     fmt_mb(m["budget_bytes"]), fmt_mb(m["peak_rss"]),
                     "%.2f" % q if q is not None else "-",
                     "-" if q is None else ("yes" if q <= MEMORY_TARGET else "NO")])
    return render(head, body) if body else ""


def input_memory_table(rows):
    """Per boolean row: pymesh's peak RSS against the operands' in-memory size."""
    head = ["row", "input meshes", "pymesh peak RSS", "RSS/input", "target", "ok"]
    body = []
    for r in rows:
        m = r.get("memory")
        if not m or m.get("kind") != "input":
            continue
        q = m.get("ratio")
        ok = "-" if q is None else (("yes" if q <= m["target"] else "NO") if m["judged"]
                                     else "(floor)")
        body.append([r["workload"], fmt_mb(m["mesh_bytes"]), fmt_mb(m["peak_rss"]),
                     "%.1f" % q if q is not None else "-", "≤ %g×" % m["target"], ok])
    return render(head, body) if body else ""


def target_misses(rows):
    """pymesh rows below their MB/s target, slower than a peer, or over the memory target."""
    out = []
    for r in rows:
        pm = r["pymesh"] or {}
        t = r.get("target")
        if t and pm.get("mb_per_s") is not None and pm["mb_per_s"] < t["mb_per_s"]:
            out.append("  %s: %.0f MB/s < %s%s" % (r["workload"], pm["mb_per_s"], t["label"],
                                                   "" if t["stated"] else " (*)"))
        if t and pm.get("error"):
            out.append("  %s: pymesh failed (%s)" % (r["workload"], pm["error"]))
        for peer, q in r["ratios"].items():
            if q is not None and q > 1:
                out.append("  %s: slower than %s (%s vs %s, ratio %.2f)" % (
                    r["workload"], peer, fmt_time(pm.get("best")), fmt_time(r["peers"][peer]["best"]), q))
        rt = r.get("rate_target")
        if rt and pm.get("elems_per_s") is not None and pm["elems_per_s"] < rt["per_s"]:
            out.append("  %s: %.2f M/s < %s" % (r["workload"], pm["elems_per_s"] / 1e6, rt["label"]))
        if (rt or r.get("memory", {}).get("kind") == "input") and pm.get("error"):
            out.append("  %s: pymesh failed (%s)" % (r["workload"], pm["error"]))
        if pm.get("verify_problem"):
            out.append("  %s: %s" % (r["workload"], pm["verify_problem"]))
        m = r.get("memory") or {}
        if m.get("kind") == "input":
            if m.get("ratio") is not None and m["judged"] and m["ratio"] > m["target"]:
                out.append("  %s: peak RSS %s = %.1f × the input meshes (%s) > %g×" % (
                    r["workload"], fmt_mb(m["peak_rss"]), m["ratio"], fmt_mb(m["mesh_bytes"]),
                    m["target"]))
        elif m.get("ratio") is not None and m["ratio"] > MEMORY_TARGET:
            out.append("  %s: peak RSS %s = %.2f × (file + mesh = %s) > %g×" % (
                r["workload"], fmt_mb(m["peak_rss"]), m["ratio"], fmt_mb(m["budget_bytes"]), MEMORY_TARGET))
    return out


def table(rows, peers):
    head = ["workload", "size", "pymesh", "pymesh RSS"] + peers + ["pymesh/" + p for p in peers]
    body = []
    for r in rows:
        line = [r["workload"], r["size"] or "-", cell(r["pymesh"]),
                fmt_mb((r["pymesh"] or {}).get("peak_rss"))]
        line += [cell(r["peers"].get(p)) for p in peers]
        for p in peers:
            q = r["ratios"].get(p)
            line.append("%.2f" % q if q is not None else "-")
        body.append(line)
    return render(head, body)


def boolean_summary(rows):
    """Closing lines for issue 6: pymesh/manifold3d at every icosphere order (target ≤ 1.0 from
    order 6, aim 0.6), the libigl and pymeshlab ratios where they ran, the other boolean rows and
    the detection rate."""
    def ratio(r, peer):
        q = r["ratios"].get(peer)
        return "%.2f" % q if q is not None else "-"

    def t(res):
        return "ERR" if res and res.get("error") else fmt_time((res or {}).get("best"))
    out = []
    ico = [r for r in rows if r["workload"].startswith("boolean/icosphere-difference-r")]
    if ico:
        out.append("boolean icosphere difference, ratio pymesh/peer (< 1: pymesh faster; issue 6: "
                   "pymesh/manifold3d ≤ 1.0 from order 6, aim 0.6):")
        for r in ico:
            order = r["workload"].rsplit("-r", 1)[1]
            out.append("  order %s (%s): pymesh %s, manifold3d %s → %s; libigl %s → %s; pymeshlab %s → %s" % (
                order, r["size"], t(r["pymesh"]), t(r["peers"].get("manifold3d")), ratio(r, "manifold3d"),
                t(r["peers"].get("libigl")), ratio(r, "libigl"), t(r["peers"].get("pymeshlab")),
                ratio(r, "pymeshlab")))
    for r in rows:
        if r["workload"] in ("boolean/cube-union-243-cylinders", "boolean/menger-sponge-3"):
            parts = ["%s %s → %s" % (peer, t(res), ratio(r, peer)) for peer, res in r["peers"].items()
                     if not res.get("missing") and not res.get("skipped")]
            out.append("%s: pymesh %s; %s" % (r["workload"], t(r["pymesh"]), "; ".join(parts)))
            for c in (r["pymesh"] or {}).get("checked", []):
                out.append("  " + c)
        if r["workload"].startswith("selfintersect/"):
            pm = r["pymesh"] or {}
            rate = pm.get("elems_per_s")
            out.append("%s (%s): pymesh %s = %s M tri/s (target ≥ %.1f M tri/s); %s" % (
                r["workload"], r["size"], t(pm), "%.2f" % (rate / 1e6) if rate else "-",
                DETECT_TARGET / 1e6, "; ".join("%s %s → %s" % (peer, t(res), ratio(r, peer))
                                               for peer, res in r["peers"].items())))
    return ("\n" + "\n".join(out) + "\n") if out else ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="skip the slow workloads (icosphere r8: generate, boolean)")
    ap.add_argument("--only", help="run workloads whose name contains PATTERN (or matches it as a glob)")
    ap.add_argument("--pymesh", help="pymesh binary (default: $PYMESH_BIN, else target/release/pymesh)")
    ap.add_argument("--runs", type=int, default=3, help="timed runs after the warm-up (default 3)")
    ap.add_argument("--no-pymesh", action="store_true", help="time the peers only")
    ap.add_argument("--full", action="store_true",
                    help="also run the slow peers some rows leave out (libigl/pymeshlab booleans "
                         "beyond icosphere order %d, libigl's pairwise cylinder unions)" % BOOL_PEER_MAX_ORDER)
    ap.add_argument("--timeout", type=float, default=600.0,
                    help="kill a pymesh run after this many seconds (default 600); the row shows ERR")
    ap.add_argument("--list", action="store_true", help="list the workloads and exit")
    ap.add_argument("--json", default=os.path.join(OUT, "results.json"), help="where to write results")
    args = ap.parse_args()
    global FULL, PYMESH_TIMEOUT
    FULL, PYMESH_TIMEOUT = args.full, args.timeout

    selected = []
    for w in WORKLOADS:
        if args.quick and not w.quick:
            continue
        if args.only and not (args.only in w.name or fnmatch.fnmatch(w.name, args.only)):
            continue
        selected.append(w)
    if args.list:
        for w in selected:
            print("%-32s %s" % (w.name, w.note))
        return 0
    if not selected:
        print("no workload matches", file=sys.stderr)
        return 2

    global PYMESH_EXE
    exe = None if args.no_pymesh else find_pymesh(args.pymesh)
    PYMESH_EXE = exe or find_pymesh(args.pymesh)  # the volume input is generated with it either way
    if exe is None and not args.no_pymesh:
        log("warning: no pymesh binary ($PYMESH_BIN, --pymesh or target/release/pymesh): "
            "timing the peers only")
    os.makedirs(OUT, exist_ok=True)
    info = machine(exe)
    order = ["trimesh", "trimesh-weld", "meshio", "pymeshlab"]
    peers = []
    for w in selected:
        for p in w.peers:
            if p not in peers:
                peers.append(p)
    peers.sort(key=lambda p: (order.index(p) if p in order else len(order), p))

    if exe:
        spawner()  # now, while this process is small (see SPAWNER_SRC)
    rows = []
    try:
        for w in selected:
            log("%s" % w.name)
            rows.append(run_workload(w, exe, args.runs))
    finally:
        stop_spawner()
    info["loadavg_end"] = loadavg()

    hdr = [
        "pymesh bench — %s" % info["date"],
        "machine: %s CPU(s), %s, %s GiB RAM; %s" % (info["nproc"], info["cpu"], info.get("memory_gib", "?"), info["platform"]),
        "python %s; %s" % (info["python"], ", ".join("%s %s" % (k, v or "missing") for k, v in info["peers"].items())),
        "pymesh: %s (%s)" % (info["pymesh"] or "not found", exe or "-"),
        "load average (1/5/15 min) at start %s, at end %s (%s CPUs; other work on the machine skews the times)" % (
            info["loadavg_start"], info["loadavg_end"], info["nproc"]),
        "timing: 1 warm-up + best of %d (1 run if the warm-up > 1 s; the warm-up alone if > 8 s; (n=1) marks one sample). "
        "pymesh = subprocess (start-up included), peers = in-process call. ratio = pymesh/peer: < 1 means pymesh is faster." % args.runs,
    ]
    text = "\n".join(hdr) + "\n\n" + table(rows, peers) + "\n"
    notes = [(r["workload"], r["note"]) for r in rows if r.get("note")]
    if notes:
        text += "\nnotes:\n" + "\n".join("  %s: %s" % n for n in notes) + "\n"
    mem = memory_table(rows)
    if mem:
        text += ("\npeak memory of pymesh on the read rows (ru_maxrss of the subprocess; mesh = "
                 "8·dim·V + 4·k·elements bytes; target ≤ %g×):\n" % MEMORY_TARGET) + mem + "\n"
    mem = input_memory_table(rows)
    if mem:
        text += ("\npeak memory of pymesh on the boolean rows against the operands' in-memory "
                 "size (8·3·V + 4·3·F per mesh); target ≤ %g×, judged where target × input or the "
                 "RSS is ≥ 100 MB, else the spawner's ~10 MB floor dominates, marked (floor):\n"
                 % MEMORY_TARGET_BOOLEAN) + mem + "\n"
    misses = target_misses(rows)
    if exe:
        text += ("\npymesh below target or slower than a peer ((*) = target class applied by analogy):\n"
                 + ("\n".join(misses) if misses else "  none") + "\n")
    errs = []
    for r in rows:
        for who, res in [("pymesh", r["pymesh"])] + list(r["peers"].items()):
            if res and res.get("error"):
                errs.append("  %s / %s: %s" % (r["workload"], who, res["error"]))
    if errs:
        text += "\nerrors:\n" + "\n".join(errs) + "\n"
    key = [r for r in rows if r["workload"] == "read/stl-binary"]
    if key:
        r = key[0]
        parts = []
        for peer in ("trimesh", "trimesh-weld", "meshio", "pymeshlab"):
            q = r["ratios"].get(peer)
            if q is not None:
                parts.append("pymesh/%s = %.2f" % (peer, q))
        text += "\nbinary STL read (%s): pymesh %s; %s\n" % (
            r["size"], cell(r["pymesh"]), "; ".join(parts) if parts else "no ratio (pymesh or peers missing)")
    text += boolean_summary(rows)
    print(text)
    with open(args.json, "w") as fh:
        json.dump({"machine": info, "runs": args.runs, "quick": args.quick, "rows": rows}, fh, indent=2)
    log("results: %s" % args.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
