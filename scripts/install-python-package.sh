#!/usr/bin/env bash
# Installs the Python package (host/python) into build/venv-python with pip, after the build
# (scripts/run-main.sh): scikit-build-core builds target revolver_python in build/ (already
# built: it only links and copies). Then `build/venv-python/bin/python -c "import revolver"`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-python-venv.sh
build/venv-python/bin/pip install -q --no-build-isolation ./host/python
