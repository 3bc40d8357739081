# SPDX-License-Identifier: MIT
"""ReVolver virtual platform for Python (docs/python.md).

Driver level: revolver.Device mirrors the C driver (docs/driver-api.md) one call to one method.
Scene level: revolver.Scene reads a scene as `revolver render` does and renders it to a numpy
image and the report's dict; revolver.reference and revolver.compare give the ground truth and
the error. Sweeps over Dask: revolver.sweep.
"""

__version__ = "0.2.0"

from ._errors import DriverError, Error, SceneError
from ._revolver import (
    API_VERSION,
    STATUS_NAMES,
    Device,
    DramLayout,
    FrameInfo,
    LutIndex,
    Memory,
    Mode,
    Model,
    Normals,
    Plane,
    Precision,
    Projection,
    Raytrace,
    Sampling,
    Scene,
    Section,
    Timing,
    View,
    Volume,
    Weighting,
    check_lut,
    check_mode,
    compare,
    default_scene,
    read_exr,
    reference,
    status_str,
    write_png,
)

__all__ = [
    "API_VERSION", "STATUS_NAMES", "Device", "DramLayout", "DriverError", "Error", "FrameInfo",
    "LutIndex", "Memory", "Mode", "Model", "Normals", "Plane", "Precision", "Projection", "Raytrace",
    "Sampling", "Scene", "SceneError", "Section", "Timing", "View", "Volume", "Weighting",
    "check_lut", "check_mode", "compare", "default_scene", "read_exr", "reference", "status_str",
    "write_png",
]
