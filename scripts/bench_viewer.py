# SPDX-License-Identifier: MIT
"""The viewer's latency (docs/results.md, "The viewer's latency"): from a pointer move on the
frame to the new frame shown, while dragging (the preview: half the size) and after the release
(the full size), for the default scene and the CT head at 512 x 512 and 256 x 256.
Run by scripts/bench-viewer.sh (the browser venv's Python, a build)."""
import json
import re
import signal
import statistics
import subprocess
import sys

from playwright.sync_api import sync_playwright

REVOLVER = "build/host/revolver"
MOVES = 20

# In the page: pointer events on the frame, each move awaited until its frame is shown.
DRAG = """async ([moves, release]) => {
  const img = document.getElementById('frame'), r = img.getBoundingClientRect();
  const at = (type, dx) => img.dispatchEvent(new PointerEvent(type, {clientX: r.left + 200 + dx,
      clientY: r.top + 250, pointerId: 1, bubbles: true, isPrimary: true}));
  const idle = () => new Promise((done) => { const check = () =>
      (!window.viewer.inFlight && window.viewer.pending === null) ? done() : setTimeout(check, 1); check(); });
  const shown = (n) => new Promise((done) => { const check = () =>
      window.viewer.frames > n ? done() : setTimeout(check, 1); check(); });
  await idle();
  at('pointerdown', 0);
  const out = [];
  for (let i = 1; i <= moves; i++) {
    const n = window.viewer.frames, t0 = performance.now();
    at('pointermove', 4 * i);
    await shown(n); out.push(performance.now() - t0);
    await idle();
  }
  const n = window.viewer.frames, t0 = performance.now();
  at('pointerup', 4 * moves);
  await shown(n); await idle();
  return {moves: out, release: performance.now() - t0};
}"""


def run(scene, label, browser):
    args = [REVOLVER, "serve", "--listen", "127.0.0.1:0"] + ([scene] if scene else [])
    server = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    url = re.search(r"http://\S+/", server.stdout.readline()).group(0)
    rows = []
    try:
        page = browser.new_page(viewport={"width": 1200, "height": 900})
        page.goto(url)
        page.wait_for_function("window.viewer && window.viewer.frames >= 1 && !window.viewer.inFlight",
                               timeout=120000)
        for size in (512, 256):
            shown = page.evaluate("window.viewer.frames")
            page.select_option("#size", str(size))
            page.wait_for_function(f"window.viewer.frames > {shown} && !window.viewer.inFlight", timeout=120000)
            t = page.evaluate(DRAG, [MOVES, True])
            rows.append((label, size, size // 2, statistics.median(t["moves"]), t["release"]))
        page.close()
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=60)
    return rows


def main():
    scenes = [(None, "default (Shepp-Logan 256^3)"),
              ("host/examples/scenes/ct-head-skin.json", "CT head 256 x 256 x 108")]
    rows = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path="/usr/bin/chromium", headless=True,
                                     args=["--no-sandbox"])
        for scene, label in scenes:
            rows += run(scene, label, browser)
        browser.close()
    print("scene,size,preview,preview_median_ms,release_ms")
    for label, size, preview, median, release in rows:
        print(f"{label},{size},{preview},{median:.1f},{release:.1f}")
    json.dump(rows, sys.stderr)


if __name__ == "__main__":
    main()
