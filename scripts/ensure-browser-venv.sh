#!/usr/bin/env bash
# The viewer's browser tests (tests/browser): Playwright for Python and pytest from PyPI in their
# own virtual environment, build/venv-browser. Playwright drives Debian's chromium (.ci/deps.sh),
# launched by its path: no browser is downloaded. Idempotent: nothing to do once installed.
set -euo pipefail
cd "$(dirname "$0")/.."
venv=build/venv-browser
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import playwright, pytest" 2> /dev/null; then
    exit 0
fi
mkdir -p build
python3 -m venv "$venv" 2> /dev/null || {
    echo "browser venv: python3 -m venv failed; installing python3-venv" >&2
    sudo_cmd=()
    if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q python3-venv
    python3 -m venv "$venv"
}
PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 "$venv/bin/pip" install -q "playwright>=1.40" "pytest>=7"
