# SPDX-License-Identifier: MIT
"""The Python package's tests (docs/python.md): the package in build/python (run.sh sets
PYTHONPATH) against the built revolver program, whose images and messages it must match."""
import json
import os
import subprocess

import numpy as np
import pytest

REVOLVER = os.environ.get("RV_REVOLVER_EXE", "build/host/revolver")


class Cli:
    """The revolver program: run(args) -> CompletedProcess; render(scene) -> the EXR's image."""

    def __init__(self, tmp):
        self.tmp = tmp

    def run(self, *args, check=True):
        p = subprocess.run([REVOLVER, *map(str, args)], capture_output=True, text=True,
                           env={**os.environ, "SC_COPYRIGHT_MESSAGE": "DISABLE"})
        if check and p.returncode != 0:
            raise AssertionError(f"revolver {' '.join(map(str, args))}: {p.stderr}")
        return p

    def render(self, scene_path, *extra):
        import revolver
        out = self.tmp / "cli.exr"
        report = self.tmp / "cli-report.json"
        self.run("render", scene_path, "-o", out, "--report", report, *extra)
        return revolver.read_exr(str(out)), json.loads(report.read_text())


@pytest.fixture
def cli(tmp_path):
    return Cli(tmp_path)


def write_scene(folder, doc, name="scene.json"):
    path = folder / name
    path.write_text(json.dumps(doc))
    return path


def small_volume(n=(24, 20, 16), dtype=np.uint8):
    """A volume [x, y, z] with structure along every axis (non-cubic: axis mix-ups show)."""
    x, y, z = np.meshgrid(*(np.arange(k) for k in n), indexing="ij")
    r = np.sqrt((x - n[0] / 2) ** 2 + (y - n[1] / 2.5) ** 2 + (z - n[2] / 1.8) ** 2)
    v = np.clip(220 - 14 * r + 3 * x, 0, 255)
    return np.asfortranarray(v.astype(dtype))


SMALL_SCENE = {
    "name": "small",
    "model": "continuous",
    "lut": {"points": [[0, 0, 0, 0, 0], [60, 0.2, 0.4, 0.9, 0.02], [200, 1, 0.8, 0.5, 0.3],
                       [255, 1, 1, 1, 0.6]]},
    "camera": {"projection": "perspective", "eye": [70, -40, 50], "center": [12, 10, 8],
               "up": [0, 0, 1], "fov_deg": 30, "width": 48, "height": 40},
    "background": [0.02, 0.02, 0.02],
}
