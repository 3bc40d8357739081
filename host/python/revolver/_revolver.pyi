# SPDX-License-Identifier: MIT
"""Type stubs of the extension module (host/python/src); docs/python.md explains the API."""
from __future__ import annotations

import enum
import os
from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

API_VERSION: int
STATUS_NAMES: list[str]

Vec3 = Sequence[float]

# The enums are pybind11 enums: .name, .value and int(x), compared by identity; not ints.

class Projection(enum.Enum):
    PARALLEL = 0
    PERSPECTIVE = 1

class Model(enum.Enum):
    DISCRETE = 0
    CONTINUOUS = 1

class LutIndex(enum.Enum):
    VALUE = 0
    DIFFERENCE = 1

class Sampling(enum.Enum):
    PRINCIPAL = 0
    EQUAL_STEP = 1

class Memory(enum.Enum):
    TRIPLE = 0
    SKEWED = 1
    SLICES = 2

class Precision(enum.Enum):
    FLOAT = 0
    FIXED8 = 1
    FIXED12 = 2
    FIXED16 = 3

class Weighting(enum.Enum):
    FRESNEL = 0
    FIXED = 1

class Normals(enum.Enum):
    PARALLEL_RAYS = 0
    GRADIENT = 1

class DramLayout(enum.Enum):
    PAGE_PAIRS = 0
    RANDOM = 1
    PAGE_ROW = 2

class View:
    """rv_view, made with RV_VIEW_INIT's values."""
    projection: Projection
    eye: Vec3
    center: Vec3
    up: Vec3
    fov_deg: float
    view_height: float
    width: int
    height: int
    background: Vec3
    def __init__(self) -> None: ...

class Mode:
    """rv_mode, made with RV_MODE_INIT's values."""
    model: Model
    lut_index: LutIndex
    depth_gradient_shading: int
    shading_ambient: float
    shading_diffuse: float
    sampling: Sampling
    memory: Memory
    count_bank_loads: int
    opacity_correction: int
    precision: Precision
    raytrace: int
    gradient_shading: int
    shading_specular: float
    shading_shininess: float
    light: Vec3
    def __init__(self) -> None: ...

class Timing:
    dram_access_ps: int
    dram_page_ps: int
    layout: DramLayout
    def __init__(self) -> None: ...

class Raytrace:
    delta: float
    max_bounces: int
    skip: int
    weighting: Weighting
    reflect: float
    transmit: float
    normals: Normals
    supersample: int
    def __init__(self) -> None: ...

class Plane:
    point: Vec3
    normal: Vec3
    def __init__(self, point: Vec3 = ..., normal: Vec3 = ...) -> None: ...

class Section:
    enabled: int
    over_volume: int
    plane: Plane
    def __init__(self) -> None: ...

class FrameInfo:
    simulated_ns: int
    rays: int
    samples: int
    machine_cycle_ps: int
    parameter_load_ns: int
    pipeline_fill_ns: int
    bank_conflicts: int
    stall_cycles: int
    width: int
    height: int

class Device:
    """A virtual platform with the driver opened on it; one method per C driver call."""
    def __init__(self, nodes: int = 512, threads: int = 0, exhaustive: bool = False,
                 early_termination: float = 0.0) -> None: ...
    def close(self) -> None: ...
    def __enter__(self) -> Device: ...
    def __exit__(self, *args: Any) -> None: ...
    def reset(self) -> None: ...
    def set_upload_verify(self, on: bool) -> None: ...
    def inject_fault(self, spec: str) -> None: ...
    def fault_fired(self) -> bool: ...
    def upload_volume(self, voxels: npt.ArrayLike, spacing: Vec3 | None = None) -> None: ...
    def load_lut(self, entries: npt.ArrayLike) -> None: ...
    def set_view(self, view: View) -> None: ...
    def set_mode(self, mode: Mode) -> None: ...
    def set_spacing(self, spacing: Vec3) -> None: ...
    def set_cut_planes(self, planes: Sequence[Plane]) -> None: ...
    def set_section(self, section: Section) -> None: ...
    def set_timing(self, timing: Timing) -> None: ...
    def set_raytrace(self, raytrace: Raytrace) -> None: ...
    def render_start(self) -> None: ...
    def wait(self, timeout_us: int = 60000000) -> None: ...
    def read_frame(self) -> npt.NDArray[np.float32]: ...
    def frame_info_get(self) -> FrameInfo: ...
    def render(self, timeout_us: int = 60000000) -> npt.NDArray[np.float32]: ...
    def device_error(self) -> int: ...
    @property
    def time_ps(self) -> int: ...
    def stats_get(self) -> dict[str, int]: ...
    def trace_start(self) -> None: ...
    def trace_stop(self) -> None: ...
    def trace_set_filter(self, target: str | None = None, initiator: str | None = None,
                         address_lo: int = 0, address_hi: int = 0) -> None: ...
    def trace_count(self) -> int: ...
    def trace_events(self) -> list[dict[str, Any]]: ...
    def trace_write(self, path: str) -> None: ...
    def transaction_counts(self) -> dict[str, int]: ...

class Volume:
    """A volume as the machine takes it (picklable)."""
    @property
    def dims(self) -> list[int]: ...
    @property
    def voxels(self) -> npt.NDArray[np.uint8] | npt.NDArray[np.uint16]: ...
    @property
    def spacing(self) -> list[float]: ...
    @property
    def value_offset(self) -> int: ...
    @property
    def slope(self) -> float: ...
    @property
    def intercept(self) -> float: ...
    @property
    def format(self) -> str: ...
    @property
    def file_type(self) -> str: ...

class Scene:
    """A scene as `revolver render` reads it, loaded and ready to render."""
    def __init__(self, source: str | os.PathLike[str] | dict[str, Any] | None = None, *,
                 volume: npt.ArrayLike | Volume | None = None, spacing: Vec3 | None = None,
                 base_dir: str | os.PathLike[str] | None = None, model: str | None = None,
                 projection: str | None = None, size: int | None = None, view: str | None = None,
                 fit: bool = False) -> None: ...
    def render(self, threads: int = 0, exhaustive: bool = False,
               early_termination: float = 0.0) -> tuple[npt.NDArray[np.float32], dict[str, Any]]: ...
    @property
    def name(self) -> str: ...
    @property
    def model(self) -> str: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def spacing(self) -> list[float]: ...
    @property
    def volume(self) -> Volume: ...
    @property
    def lut(self) -> npt.NDArray[np.float32]: ...
    @property
    def view(self) -> View: ...
    @property
    def mode(self) -> Mode: ...
    @property
    def timing(self) -> Timing: ...
    @property
    def section(self) -> Section: ...
    @property
    def raytrace(self) -> Raytrace: ...
    @property
    def cut_planes(self) -> list[Plane]: ...

def reference(scene: Scene, step: float = 0.125) -> npt.NDArray[np.float32]: ...
def compare(a: npt.ArrayLike | str | os.PathLike[str],
            b: npt.ArrayLike | str | os.PathLike[str]) -> dict[str, Any]: ...
def read_exr(path: str | os.PathLike[str]) -> npt.NDArray[np.float32]: ...
def write_png(path: str | os.PathLike[str], image: npt.ArrayLike | str) -> None: ...
def check_lut(entries: npt.ArrayLike) -> None: ...
def check_mode(mode: Mode, section: Section | None = None) -> None: ...
def status_str(code: int) -> str: ...
def default_scene() -> dict[str, Any]: ...
