#!/usr/bin/env bash
# CTest's entry to the viewer's tests: pytest from build/venv-browser (scripts/ensure-browser-venv.sh)
# against the built revolver ($1), with Debian's chromium. Exit 77 (skipped) when either is
# missing, as on a machine that has not run the README's test command.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
python="$here/../../build/venv-browser/bin/python"
[ -x "$python" ] || { echo "browser tests: no build/venv-browser (scripts/ensure-browser-venv.sh)"; exit 77; }
[ -x /usr/bin/chromium ] || { echo "browser tests: no /usr/bin/chromium (.ci/deps.sh)"; exit 77; }
export RV_REVOLVER_EXE="$1"
exec "$python" -m pytest -q -p no:cacheprovider "$here"
