#!/usr/bin/env bash
# Install the peer tools that bench/ and tests/reference/ compare pymesh against, into a
# virtual environment OUTSIDE the git clone (in the user's cache by default), so that a fresh
# clone (CI) reuses the same environment instead of downloading everything again.
#
#   PY=$(scripts/install-peers.sh | tail -1)     # the venv's python is the last stdout line
#
# Environment:
#   PYMESH_PEERS_VENV   where the venv lives (default: ~/.cache/pymesh/peers-venv, outside every clone)
#   PYMESH_PYTHON       the interpreter that creates the venv (default: python3)
#
# Idempotent: the pin list's hash is stored in a marker file inside the venv; when it matches
# and the venv's python still imports the packages, nothing is installed and nothing but the
# path is printed. Everything else (progress, pip output) goes to stderr.
# Pins: the known-good versions from shared/reference/peers.md (PyPI, Python 3.11).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
venv="${PYMESH_PEERS_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/pymesh/peers-venv}"
base_python="${PYMESH_PYTHON:-python3}"

# The peers themselves, then their dependencies pinned to the versions of peers.md's good
# install (meshio needs rich, which needs markdown-it-py/mdurl/Pygments).
pins="numpy==2.4.6
meshio==5.3.5
trimesh==5.2.4
pymeshlab==2025.7.post1
libigl==2.6.3
manifold3d==3.5.5
scipy==1.17.1
pyclipper==1.4.0
shapely==2.2.0
triangle==20250106
rich==15.0.0
markdown-it-py==4.3.0
mdurl==0.1.2
Pygments==2.21.0"

# The hash covers the pins and the base interpreter's version (a venv is tied to it).
py_version="$("$base_python" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
want_hash="$(printf '%s\npython %s\n' "$pins" "$py_version" | sha256sum | cut -d' ' -f1)"
marker="$venv/.pymesh-peers-pins.sha256"
vpy="$venv/bin/python"

log() { printf 'install-peers: %s\n' "$*" >&2; }

imports_ok() {
    "$vpy" -c 'import numpy, meshio, trimesh, pymeshlab, igl, manifold3d, scipy, pyclipper, shapely, triangle' >/dev/null 2>&1
}

if [[ -x "$vpy" && -f "$marker" && "$(cat "$marker")" == "$want_hash" ]] && imports_ok; then
    printf '%s\n' "$vpy"
    exit 0
fi

if [[ ! -x "$vpy" ]] || ! "$vpy" -c 'import sys' >/dev/null 2>&1; then
    log "creating virtual environment at $venv"
    rm -rf "$venv"
    "$base_python" -m venv "$venv"
else
    log "updating virtual environment at $venv"
fi
rm -f "$marker"

reqs="$(mktemp)"
trap 'rm -f "$reqs"' EXIT
printf '%s\n' "$pins" >"$reqs"

log "installing pinned peers (numpy, meshio, trimesh, pymeshlab, libigl, manifold3d, scipy, pyclipper, shapely, triangle) ..."
"$vpy" -m pip install --quiet --disable-pip-version-check --no-input -r "$reqs" >&2

if ! "$vpy" -c 'import numpy, meshio, trimesh, pymeshlab, igl, manifold3d, scipy, pyclipper, shapely, triangle; pymeshlab.MeshSet(); manifold3d.Manifold.cube()' >&2; then
    log "error: the peers were installed but do not import"
    exit 2
fi
printf '%s\n' "$want_hash" >"$marker"
log "ok: $("$vpy" -c 'import importlib.metadata as m; print(", ".join(n + " " + m.version(n) for n in ("numpy", "meshio", "trimesh", "pymeshlab", "libigl", "manifold3d", "scipy", "pyclipper", "shapely", "triangle")))' 2>/dev/null)"
printf '%s\n' "$vpy"
