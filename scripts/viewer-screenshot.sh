#!/usr/bin/env bash
# The viewer's screenshot in docs/images/viewer.png (docs/viewer.md, README): `revolver serve`
# on the CT head (scripts/get-real-data.sh first), the page in Debian's chromium (Playwright,
# build/venv-browser), after its first full frame.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/host/revolver ] || { echo "viewer-screenshot: build first (scripts/run-main.sh)" >&2; exit 1; }
[ -f out/data/cranium.nhdr ] || { echo "viewer-screenshot: run scripts/get-real-data.sh first" >&2; exit 1; }
bash scripts/ensure-browser-venv.sh
build/venv-browser/bin/python - <<'PY'
import re, signal, subprocess
from playwright.sync_api import sync_playwright
server = subprocess.Popen(["build/host/revolver", "serve", "host/examples/scenes/ct-head-skin.json",
                           "--listen", "127.0.0.1:0"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
url = re.search(r"http://\S+/", server.stdout.readline()).group(0)
try:
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=["--no-sandbox"])
        page = b.new_page(viewport={"width": 1140, "height": 900})
        page.goto(url)
        page.wait_for_function("window.viewer && window.viewer.frames >= 1 && !window.viewer.inFlight", timeout=120000)
        page.screenshot(path="docs/images/viewer.png", full_page=True)
        b.close()
finally:
    server.send_signal(signal.SIGINT)
    server.wait(timeout=60)
print("docs/images/viewer.png")
PY
