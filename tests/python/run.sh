#!/usr/bin/env bash
# CTest's entry to the Python package's tests: pytest from build/venv-python
# (scripts/ensure-python-venv.sh) against the build's own package ($1: build/python, so a
# rebuild is what is tested) and the built revolver ($2), whose outputs the package must match.
# The test exists only when CMake found build/venv-python (REVOLVER_PYTHON): a missing
# environment or module is then a failure, not a skip, so CI cannot pass without the suite.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
python="$here/../../build/venv-python/bin/python"
[ -x "$python" ] || { echo "python tests: no build/venv-python (scripts/ensure-python-venv.sh)"; exit 1; }
ls "$1"/revolver/_revolver*.so > /dev/null 2>&1 || { echo "python tests: no module in $1"; exit 1; }
export PYTHONPATH="$1" RV_REVOLVER_EXE="$2"
exec "$python" -m pytest -q -p no:cacheprovider "$here"
