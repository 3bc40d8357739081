# SPDX-License-Identifier: MIT
"""A sweep's specification (docs/python.md, "Sweeps"): scenes, the axes whose product is swept,
the measures; checked here, every problem a SpecError naming the key. The tasks it expands to,
each with a key that identifies its result (the result cache's)."""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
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


def files_of(doc: Any, base_dir: str) -> list:
    """Each file a scene names (its volume, a LUT file: any string that is a path to one), with
    its size and modification time: a task's result is cached for these files as they are."""
    out = []

    def walk(x: Any) -> None:
        if isinstance(x, dict):
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)
        elif isinstance(x, str) and x:
            path = x if os.path.isabs(x) else os.path.join(base_dir, x)
            try:
                st = os.stat(path)
            except (OSError, ValueError):
                return
            out.append([x, st.st_size, st.st_mtime_ns])
    walk(doc)
    return out


def build_id() -> list:
    """The package's version and its extension module's size and time: a rebuilt platform may
    compute something else, so its results are not taken from an older build's cache."""
    from . import _revolver, __version__
    st = os.stat(_revolver.__file__)
    return [__version__, st.st_size, st.st_mtime_ns]


def column_of(key: str) -> str:
    """A swept key's column in the results: its last part ("datapath.precision" -> "precision")."""
    return key.split(".")[-1]


def is_linked(value: Any) -> bool:
    """An axis value that sets several keys together: {"set": {key: value}, "labels": {column:
    value}} (a view: an eye, a centre and an up vector, labelled by its angle)."""
    return isinstance(value, dict) and "set" in value


def apply_value(doc: dict, key: str, value: Any, columns: dict | None = None,
                skip: tuple = ()) -> None:
    """Sets an axis value in a scene dict (the keys in `skip` left out) and its columns."""
    if is_linked(value):
        for k, v in value["set"].items():
            if k not in skip:
                set_key(doc, k, v)
        if columns is not None:
            columns.update(value["labels"])
        return
    if key not in skip:
        set_key(doc, key, value)
    if columns is not None:
        columns[column_of(key)] = value


@dataclass
class SceneEntry:
    name: str
    doc: dict  # the scene's keys, its volume section included
    base_dir: str
    labels: dict = field(default_factory=dict)
    axes: dict = field(default_factory=dict)  # swept for this scene only, outside the spec's


@dataclass
class Task:
    index: int
    scene: int  # into Spec.scenes
    values: dict  # swept key -> value
    columns: dict  # the values' columns (a linked value's labels)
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
        for si, entry in enumerate(self.scenes):
            axes = {**entry.axes, **self.axes}
            keys = list(axes)
            for combo in itertools.product(*(axes[k] for k in keys)):
                values = dict(zip(keys, combo))
                doc = copy.deepcopy(entry.doc)
                columns: dict = {}
                for k, v in values.items():
                    apply_value(doc, k, v, columns)
                ref_doc = None
                if self.reference is not None:
                    ref_doc = copy.deepcopy(entry.doc)
                    for k, v in values.items():
                        apply_value(ref_doc, k, v, skip=DATAPATH_KEYS)
                    for k, v in self.reference.get("set", {}).items():
                        set_key(ref_doc, k, v)
                ident = {"scene": doc, "base_dir": entry.base_dir, "measures": self.measures,
                         "reference": ref_doc, "step": (self.reference or {}).get("step"),
                         "files": files_of(doc, entry.base_dir) + files_of(ref_doc, entry.base_dir),
                         "build": build_id()}
                key = hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()[:20]
                out.append(Task(len(out), si, values, columns, doc, ref_doc, key))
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
    axes = _axes(doc.get("axes", {}), f"{origin}: axes")
    for i, entry in enumerate(entries):
        where = f"{origin}: scenes[{i}].axes"
        for k in entry.axes:
            _require(k not in axes, f"{where}: {k!r} is also an axis of the spec")
        columns = _columns({**entry.axes, **axes}) + list(entry.labels)
        _require(len(set(columns)) == len(columns),
                 f"{where}: two axes or labels give the same column "
                 f"({', '.join(sorted({c for c in columns if columns.count(c) > 1}))})")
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


def _axes(axes: Any, where: str) -> dict:
    """Checks an "axes" object: each key a scene key (not the volume's: a volume is a scene of
    its own, loaded once), each list of plain values or all of linked ones with the same
    labels."""
    _require(isinstance(axes, dict), f"{where}: an object of key: [values] is needed")
    for k, v in axes.items():
        _require(isinstance(v, list) and v, f"{where}.{k}: a non-empty list is needed")
        keys = [k]
        linked = [is_linked(x) for x in v]
        if any(linked):
            _require(all(linked), f"{where}.{k}: either every value is {{\"set\": ...}} or none")
            labels = None
            for j, x in enumerate(v):
                _require(set(x) <= {"set", "labels"} and isinstance(x["set"], dict) and x["set"]
                         and isinstance(x.get("labels"), dict) and x["labels"],
                         f"{where}.{k}[{j}]: {{\"set\": {{key: value}}, \"labels\": "
                         f"{{column: value}}}} is needed, both non-empty")
                _require(labels is None or set(x["labels"]) == labels,
                         f"{where}.{k}[{j}]: labels: the same columns as {k}[0] are needed")
                labels = set(x["labels"])
                keys += list(x["set"])
        for key in keys[1:] if any(linked) else keys:
            _require(key != "volume" and not key.startswith("volume."),
                     f"{where}.{k}: {key}: a volume is swept as scenes, each loaded once")
    return axes


def _columns(axes: dict) -> list[str]:
    out = []
    for k, v in axes.items():
        out += list(v[0]["labels"]) if is_linked(v[0]) else [column_of(k)]
    return out


def _scene_entry(s: Any, i: int, base_dir: str, origin: str) -> SceneEntry:
    where = f"{origin}: scenes[{i}]"
    _require(isinstance(s, dict), f"{where}: an object is needed")
    for k in sorted(set(s) - {"name", "scene", "set", "labels", "axes"}):
        raise SpecError(f"{where}: unknown key {k!r} (known: name, scene, set, labels, axes)")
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
    axes = _axes(s.get("axes", {}), f"{where}.axes")
    return SceneEntry(name, doc, scene_dir, labels, axes)


def speed_vs_error_spec(side: int = 128, image: int = 256, step: float = 0.125) -> dict:
    """The spec of `revolver bench speed-vs-error --side SIDE --image IMAGE --step STEP`: the
    same scenes (the default scene with each phantom), the same configurations in the same order,
    the same measures."""
    c = np.float32(side) / np.float32(2)  # the CLI's float arithmetic, for the same camera bits
    eye = [float(c + np.float32(1.2) * np.float32(side)), float(c - np.float32(1.4) * np.float32(side)),
           float(c + np.float32(0.6) * np.float32(side))]
    scenes = []
    for name in ("shepp-logan", "radial-ball", "thin-band"):
        phantom = "radial-ball" if name == "thin-band" else name
        sets = {"volume": {"phantom": phantom, "dims": [side, side, side]}, "size": image,
                "camera.eye": eye, "camera.center": [float(c)] * 3}
        if name == "radial-ball":  # translucent shells: opacity rises with the value
            sets["lut.points"] = [[0, 0, 0, 0, 0, 1], [128, 0.9, 0.7, 0.4, 0.01, 1],
                                  [255, 1, 0.95, 0.8, 0.15, 1]]
        if name == "thin-band":  # the radial ramp opaque over 2 of 256 values: a thin shell
            sets["lut.points"] = [[0, 0, 0, 0, 0, 1], [199, 0, 0, 0, 0, 1], [200, 1, 0.8, 0.5, 0.9, 1],
                                  [201, 1, 0.8, 0.5, 0.9, 1], [202, 0, 0, 0, 0, 1], [255, 0, 0, 0, 0, 1]]
        scenes.append({"name": name, "scene": "default", "set": sets,
                       "labels": {"side": side, "image": image}})
    return {
        "name": "speed-vs-error",
        "scenes": scenes,
        "axes": {"datapath.classification": ["per-sample", "pre-integrated"],
                 "model": ["discrete", "continuous"],
                 "datapath.opacity_correction": [False, True],
                 "datapath.precision": ["float", "fixed16", "fixed12", "fixed8"]},
        "measures": ["simulated_ms", "wall_seconds", "rmse", "psnr_db", "max_abs",
                     "reference_wall_seconds"],
        "reference": {"step": step, "set": {"model": "continuous"}},
    }


def conflicts_spec(sizes: list[int] = (256, 512), step_deg: float = 10.0, image: int = 512,
                   model: str = "discrete") -> dict:
    """The spec of `revolver bench conflicts --sizes ... --step STEP --image IMAGE --model MODEL`
    (s.6.1): for each size, the radial ball seen in parallel projection along two sweeps of the
    view angle (a linked axis: each angle's eye, centre and up, computed as the CLI does), each
    under every memory organisation x sampling, with bank accounting on."""
    _require(sizes and all(isinstance(n, int) and 1 <= n <= 512 for n in sizes),
             "sizes: sides in 1..512 are needed")
    _require(0 < step_deg <= 90, "step: an angle step in (0, 90] degrees is needed")
    _require(1 <= image <= 4096, "image: a side in 1..4096 is needed")
    _require(model in ("discrete", "continuous"), "model: discrete or continuous")
    pi = 3.14159265358979323846
    f32 = np.float32
    scenes = []
    for n in sizes:
        views = []
        for sweep in ("about-z", "oblique"):
            angle = 0.0
            while angle <= 90.0 + 1e-9:  # the CLI's loop: the same additions, the same angles
                t, e = angle * pi / 180.0, 30.0 * pi / 180.0
                # about-z: the eye turns from +x to -y in the xy plane; oblique: 30 degrees above
                # it, turning from +x to +y (bench_commands.cpp, run_conflicts).
                d = ((math.cos(t), -math.sin(t), 0.0) if sweep == "about-z" else
                     (math.cos(t) * math.cos(e), math.sin(t) * math.cos(e), math.sin(e)))
                eye = [float(f32(n / 2.0 + 2.0 * n * x)) for x in d]
                centre = [float(f32(n) / f32(2))] * 3
                views.append({"set": {"camera.eye": eye, "camera.center": centre,
                                      "camera.up": [0.0, 0.0, 1.0]},
                              "labels": {"sweep": sweep, "angle_deg": round(angle, 1)}})
                angle += step_deg
        sets = {"volume": {"phantom": "radial-ball", "dims": [n, n, n]}, "model": model,
                "camera.projection": "parallel", "size": image,
                "camera.view_height": float(f32(1.8) * f32(n)),  # the cube's diagonal is 1.73 n
                "vmu.count_bank_loads": True}
        scenes.append({"name": "bank conflicts", "scene": "default", "set": sets,
                       "labels": {"size": n, "model": model}, "axes": {"view": views}})
    return {
        "name": "conflicts",
        "scenes": scenes,
        "axes": {"vmu.memory": ["triple", "skewed", "slices"],
                 "vmu.sampling": ["principal-axis", "equal-step"]},
        "measures": ["rays", "samples", "bank_conflicts", "conflicts_per_ray", "stall_cycles",
                     "simulated_ms"],
    }
