#!/usr/bin/env bash
# The Python package's virtual environment, build/venv-python (docs/python.md): Debian's Python
# 3.11 with, from PyPI, what the package builds with (scikit-build-core, pybind11: the CMake
# build finds this pybind11) and what it and its tests use (numpy, pandas, pyarrow, Dask's
# distributed scheduler, nibabel, matplotlib, pytest). Idempotent: nothing to do once installed.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=build/venv-python
requirements=(
    "scikit-build-core>=0.10" "pybind11>=2.12" "numpy>=1.24" "pandas>=2" "pyarrow>=14"
    "dask[distributed]>=2024.1" "nibabel>=5" "matplotlib>=3.6" "pytest>=7"
)
if [ -x "$venv/bin/python" ] &&
    "$venv/bin/python" -c "import scikit_build_core, pybind11, numpy, pandas, pyarrow, distributed, nibabel, matplotlib, pytest" 2> /dev/null; then
    exit 0
fi
mkdir -p build
# Debian's own Python (python3-dev's headers build the module), whatever python3 the PATH has.
python=/usr/bin/python3
"$python" -m venv "$venv" 2> /dev/null || {
    echo "python venv: $python -m venv failed; installing python3-venv" >&2
    sudo_cmd=()
    if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q python3-venv
    "$python" -m venv "$venv"
}
"$venv/bin/pip" install -q "${requirements[@]}"
