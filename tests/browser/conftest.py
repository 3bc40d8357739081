# SPDX-License-Identifier: MIT
"""The viewer's tests: `revolver serve` on a free loopback port (the default scene), and
Debian's chromium driven by Playwright, launched by its path (nothing downloads a browser)."""
import json
import os
import re
import signal
import subprocess
import urllib.error
import urllib.request

import pytest

REVOLVER = os.environ.get("RV_REVOLVER_EXE", "build/host/revolver")
CHROMIUM = os.environ.get("RV_CHROMIUM", "/usr/bin/chromium")


class Server:
    def __init__(self, url, process):
        self.url, self.process = url, process

    def request(self, path, body=None, headers=None):
        """(HTTP status, JSON) of GET path, or of POST path with the JSON body."""
        data = None if body is None else (body if isinstance(body, bytes) else json.dumps(body).encode())
        req = urllib.request.Request(self.url + path.lstrip("/"), data=data,
                                     headers={"Content-Type": "application/json", **(headers or {})})
        try:
            with urllib.request.urlopen(req, timeout=120) as r:
                return r.status, json.loads(r.read())
        except urllib.error.HTTPError as e:
            body = e.read()
            try:
                return e.code, json.loads(body)
            except ValueError:
                return e.code, body.decode(errors="replace")


@pytest.fixture(scope="session")
def server():
    p = subprocess.Popen([REVOLVER, "serve", "--listen", "127.0.0.1:0", "--size", "512"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    m = re.search(r"http://127\.0\.0\.1:\d+/", line)
    assert m, f"no address in {line!r}; stderr: {p.stderr.read() if p.poll() is not None else ''}"
    yield Server(m.group(0), p)
    p.send_signal(signal.SIGINT)
    assert p.wait(timeout=60) == 0, "Ctrl-C stops the server cleanly"


@pytest.fixture(scope="session")
def browser():
    from playwright.sync_api import sync_playwright
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=["--no-sandbox"])
        yield b
        b.close()


class Page:
    """A page of the viewer with its console errors and failed requests recorded."""

    def __init__(self, browser, url):
        self.page = browser.new_page(viewport={"width": 1200, "height": 900})
        self.errors, self.failed = [], []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.failed.append(r.url))
        self.page.goto(url)
        self.settle(1)

    def settle(self, frames, timeout=60000):
        """Waits until `frames` frames were shown and no render is in flight or pending."""
        self.page.wait_for_function(
            f"window.viewer && window.viewer.frames >= {frames} && !window.viewer.inFlight"
            " && window.viewer.pending === null", timeout=timeout)
        return self.frames()

    def frames(self):
        return self.page.evaluate("window.viewer.frames")

    def image(self):
        return self.page.evaluate("document.getElementById('frame').src")

    def lit_pixels(self):
        """Pixels of the frame that differ from its corner (the background)."""
        return self.page.evaluate("""() => {
            const img = document.getElementById('frame');
            const c = document.createElement('canvas');
            c.width = img.naturalWidth; c.height = img.naturalHeight;
            const g = c.getContext('2d'); g.drawImage(img, 0, 0);
            const d = g.getImageData(0, 0, c.width, c.height).data;
            let n = 0;
            for (let i = 0; i < d.length; i += 4)
                if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 12) n++;
            return n;
        }""")


@pytest.fixture
def page(browser, server):
    p = Page(browser, server.url)
    yield p
    p.page.close()
