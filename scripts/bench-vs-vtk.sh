#!/usr/bin/env bash
# The virtual platform against VTK (docs/results.md, "Performance against VTK"): installs VTK
# and numpy from PyPI into their own virtual environment (build/venv-vtk, once), Mesa's EGL for
# offscreen rendering on the CPU (llvmpipe) with apt-get when missing, then renders the benchmark
# scenes with VTK's vtkFixedPointVolumeRayCastMapper and with the machine (scripts/bench_vtk.py),
# writes docs/perf-vs-vtk.csv, docs/images/perf-vs-vtk.png, docs/images/perf-vs-vtk-views.png and
# the table in docs/results.md, and prints the table. Needs a build (scripts/run-main.sh); the real
# heads after scripts/get-real-data.sh (skipped without). About 10 minutes; arguments go to
# bench_vtk.py (e.g. --scenes blobs-in-shell-256).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/host/revolver ] || { echo "bench-vs-vtk: build first (scripts/run-main.sh)" >&2; exit 1; }

# Debian packages, installed only when missing.
apt_install() {
    local missing=() p
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    ((${#missing[@]} > 0)) || return 0
    local sudo_cmd=()
    if [ "$(id -u)" != 0 ]; then sudo_cmd=(sudo); fi
    "${sudo_cmd[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}
# EGL on Mesa's software rasteriser, for VTK's offscreen window.
apt_install libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1
bash scripts/ensure-matplotlib.sh

venv=build/venv-vtk
if ! "$venv/bin/python" -c "import vtk, numpy" 2>/dev/null; then
    python=$(command -v python3.11 || command -v python3)
    # Debian's own Python makes virtual environments only with its venv package.
    "$python" -c "import ensurepip" 2>/dev/null || apt_install python3-venv
    rm -rf "$venv"
    "$python" -m venv "$venv"
    "$venv/bin/pip" install -q --upgrade pip
    "$venv/bin/pip" install -q vtk numpy
fi

# The PyPI wheel picks its window at run time; without an X display it is EGL, which Mesa serves
# from llvmpipe. Saying so up front spares the failed X connection and its warning.
export VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow
table=$("$venv/bin/python" scripts/bench_vtk.py "$@")
/usr/bin/python3 scripts/plot_vs_vtk.py docs/perf-vs-vtk.csv build/bench-vtk docs/images docs/results.md
echo "$table"
