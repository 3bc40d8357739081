#!/usr/bin/env bash
# The viewer's latency (docs/results.md): pointer move to frame shown, in Debian's chromium driven
# by Playwright (build/venv-browser), for the default scene and the CT head (scripts/get-real-data.sh
# first), at 512 x 512 and 256 x 256. Needs a build (scripts/run-main.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/host/revolver ] || { echo "bench-viewer: build first (scripts/run-main.sh)" >&2; exit 1; }
[ -f out/data/cranium.nhdr ] || { echo "bench-viewer: run scripts/get-real-data.sh first" >&2; exit 1; }
bash scripts/ensure-browser-venv.sh
build/venv-browser/bin/python scripts/bench_viewer.py 2> /dev/null
