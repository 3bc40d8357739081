# SPDX-License-Identifier: MIT
"""A sweep's specification (docs/python.md, "Sweeps"): scenes, the axes whose product is swept,
the measures; checked here, every problem a SpecError naming the key. The tasks it expands to,
each with a key that identifies its result (the result cache's)."""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import os
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._errors import Error

#: What a task can measure: the device's figures, the simulator's, and the error against the
#: reference (those need the spec's "reference").
FRAME_MEASURES = (
    "simulated_ms", "wall_seconds", "rays", "samples", "computed_samples", "bank_conflicts",
    "conflicts_per_ray", "stall_cycles", "machine_cycle_ns",
)
ERROR_MEASURES = ("rmse", "psnr_db", "max_abs", "reference_wall_seconds")
MEASURES = FRAME_MEASURES + ERROR_MEASURES
#: Axes that change only the machine's datapath, not what the reference renders: a task's
#: reference is made without them (so the tasks that differ only in them share one).
DATAPATH_KEYS = ("model", "datapath.opacity_correction", "datapath.precision", "vmu.memory",
                 "vmu.sampling", "vmu.count_bank_loads", "timing.dram_access_ns",
                 "timing.dram_page_ns", "timing.layout")
SPEC_KEYS = ("name", "scenes", "axes", "measures", "reference", "threads", "output")


class SpecError(Error, ValueError):
    """A sweep specification that cannot run; the message names the key."""


def set_key(doc: dict, key: str, value: Any) -> None:
    """Sets a dotted scene key ("camera.width") in a scene dict; "size" sets width and height."""
    if key == "size":
        set_key(doc, "camera.width", value)
        set_key(doc, "camera.height", value)
        return
    parts = key.split(".")
    at = doc
    for p in parts[:-1]:
        child = at.get(p)
        if not isinstance(child, dict):
            child = {}
            at[p] = child
        at = child
    at[parts[-1]] = value


def column_of(key: str) -> str:
    """A swept key's column in the results: its last part ("datapath.precision" -> "precision")."""
    return key.split(".")[-1]


@dataclass
class SceneEntry:
    name: str
    doc: dict  # the scene's keys, its volume section included
    base_dir: str
    labels: dict = field(default_factory=dict)


@dataclass
class Task:
    index: int
    scene: int  # into Spec.scenes
    values: dict  # swept key -> value
    doc: dict  # the scene with the values set
    reference_doc: dict | None  # what the reference renders (None: no error measures)
    key: str  # identifies the result: the scene, the values, the measures, the reference


@dataclass
class Spec:
    name: str
    scenes: list[SceneEntry]
    axes: dict  # key -> list of values, in the order given
    measures: list[str]
    reference: dict | None  # {"step": s, "set": {key: value}} or None
    threads: int | None
    output: str | None

    def tasks(self) -> list[Task]:
        out = []
        keys = list(self.axes)
        for si, entry in enumerate(self.scenes):
            for combo in itertools.product(*(self.axes[k] for k in keys)):
                values = dict(zip(keys, combo))
                doc = copy.deepcopy(entry.doc)
                for k, v in values.items():
                    set_key(doc, k, v)
                ref_doc = None
                if self.reference is not None:
                    ref_doc = copy.deepcopy(entry.doc)
                    for k, v in values.items():
                        if k not in DATAPATH_KEYS:
                            set_key(ref_doc, k, v)
                    for k, v in self.reference.get("set", {}).items():
                        set_key(ref_doc, k, v)
                ident = {"scene": doc, "base_dir": entry.base_dir, "measures": self.measures,
                         "reference": ref_doc, "step": (self.reference or {}).get("step")}
                key = hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()[:20]
                out.append(Task(len(out), si, values, doc, ref_doc, key))
        return out


def _require(cond: bool, message: str) -> None:
    if not cond:
        raise SpecError(message)


def load_spec(source: str | os.PathLike | dict) -> Spec:
    """A spec from a JSON file (scene paths relative to it) or a dict."""
    base_dir = "."
    if isinstance(source, dict):
        doc, origin = source, "spec"
    else:
        origin = str(source)
        try:
            with open(source, encoding="utf-8") as f:
                doc = json.load(f)
        except OSError as e:
            raise SpecError(f"{origin}: cannot read: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise SpecError(f"{origin}: not JSON: {e}") from None
        base_dir = os.path.dirname(os.path.abspath(source))
    _require(isinstance(doc, dict), f"{origin}: a JSON object is needed")
    for k in sorted(set(doc) - set(SPEC_KEYS)):
        raise SpecError(f"{origin}: unknown key {k!r} (known: {', '.join(SPEC_KEYS)})")
    scenes = doc.get("scenes")
    _require(isinstance(scenes, list) and scenes, f"{origin}: scenes: a non-empty list is needed")
    entries = [_scene_entry(s, i, base_dir, origin) for i, s in enumerate(scenes)]
    axes = doc.get("axes", {})
    _require(isinstance(axes, dict), f"{origin}: axes: an object of key: [values] is needed")
    for k, v in axes.items():
        _require(isinstance(v, list) and v, f"{origin}: axes.{k}: a non-empty list is needed")
    columns = [column_of(k) for k in axes]
    _require(len(set(columns)) == len(columns), f"{origin}: axes: two keys end in the same name")
    measures = doc.get("measures", ["simulated_ms", "wall_seconds", "rays", "samples"])
    _require(isinstance(measures, list) and measures, f"{origin}: measures: a list is needed")
    for m in measures:
        _require(m in MEASURES, f"{origin}: measures: unknown {m!r} (known: {', '.join(MEASURES)})")
    reference = doc.get("reference")
    if reference is not None:
        _require(isinstance(reference, dict), f"{origin}: reference: an object is needed")
        for k in sorted(set(reference) - {"step", "set"}):
            raise SpecError(f"{origin}: reference: unknown key {k!r} (known: step, set)")
        step = reference.get("step", 0.125)
        _require(isinstance(step, (int, float)) and 1e-3 <= step <= 1.0,
                 f"{origin}: reference.step: a number in [0.001, 1] is needed")
        reference = {"step": float(step), "set": dict(reference.get("set", {"model": "continuous"}))}
    for m in sorted(set(measures) & set(ERROR_MEASURES) if reference is None else set()):
        raise SpecError(f"{origin}: measures: {m} needs a \"reference\" (e.g. {{\"step\": 0.125}})")
    threads = doc.get("threads")
    _require(threads is None or (isinstance(threads, int) and threads >= 1),
             f"{origin}: threads: an integer >= 1 is needed")
    output = doc.get("output")
    _require(output is None or isinstance(output, str), f"{origin}: output: a path is needed")
    if output is not None and not os.path.isabs(output):
        output = os.path.join(base_dir, output)
    return Spec(doc.get("name", "sweep"), entries, axes, measures, reference, threads, output)


def _scene_entry(s: Any, i: int, base_dir: str, origin: str) -> SceneEntry:
    where = f"{origin}: scenes[{i}]"
    _require(isinstance(s, dict), f"{where}: an object is needed")
    for k in sorted(set(s) - {"name", "scene", "set", "labels"}):
        raise SpecError(f"{where}: unknown key {k!r} (known: name, scene, set, labels)")
    scene = s.get("scene", "default")
    scene_dir = base_dir
    if scene == "default":
        from . import default_scene
        doc = default_scene()
    elif isinstance(scene, dict):
        doc = copy.deepcopy(scene)
    elif isinstance(scene, str):
        path = scene if os.path.isabs(scene) else os.path.join(base_dir, scene)
        try:
            with open(path, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            raise SpecError(f"{where}.scene: cannot read {path}: {e}") from None
        scene_dir = os.path.dirname(os.path.abspath(path))
    else:
        raise SpecError(f"{where}.scene: \"default\", a scene file or a scene object is needed")
    sets = s.get("set", {})
    _require(isinstance(sets, dict), f"{where}.set: an object of key: value is needed")
    for k, v in sets.items():
        set_key(doc, k, v)
    name = s.get("name", doc.get("name", f"scene{i}"))
    doc["name"] = name
    labels = s.get("labels", {})
    _require(isinstance(labels, dict), f"{where}.labels: an object is needed")
    return SceneEntry(name, doc, scene_dir, labels)


def speed_vs_error_spec(side: int = 128, image: int = 256, step: float = 0.125) -> dict:
    """The spec of `revolver bench speed-vs-error --side SIDE --image IMAGE --step STEP`: the
    same scenes (the default scene with each phantom), the same configurations in the same order,
    the same measures."""
    c = np.float32(side) / np.float32(2)  # the CLI's float arithmetic, for the same camera bits
    eye = [float(c + np.float32(1.2) * np.float32(side)), float(c - np.float32(1.4) * np.float32(side)),
           float(c + np.float32(0.6) * np.float32(side))]
    scenes = []
    for name in ("shepp-logan", "radial-ball"):
        sets = {"volume": {"phantom": name, "dims": [side, side, side]}, "size": image,
                "camera.eye": eye, "camera.center": [float(c)] * 3}
        if name == "radial-ball":  # translucent shells: opacity rises with the value
            sets["lut.points"] = [[0, 0, 0, 0, 0, 1], [128, 0.9, 0.7, 0.4, 0.01, 1],
                                  [255, 1, 0.95, 0.8, 0.15, 1]]
        scenes.append({"name": name, "scene": "default", "set": sets,
                       "labels": {"side": side, "image": image}})
    return {
        "name": "speed-vs-error",
        "scenes": scenes,
        "axes": {"model": ["discrete", "continuous"],
                 "datapath.opacity_correction": [False, True],
                 "datapath.precision": ["float", "fixed16", "fixed12", "fixed8"]},
        "measures": ["simulated_ms", "wall_seconds", "rmse", "psnr_db", "max_abs",
                     "reference_wall_seconds"],
        "reference": {"step": step, "set": {"model": "continuous"}},
    }
