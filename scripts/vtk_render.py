"""VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) on a scene exported by `revolver export`,
drawn as the virtual platform draws it, and the small file writers the benchmark needs (EXR, PNG).
Used by scripts/bench_vtk.py; runs in the VTK virtual environment (scripts/bench-vs-vtk.sh).

Conventions matched (docs/coordinates.md):
- The project puts voxel i's value at world (i + 0.5) x spacing (the continuous model's grid) and
  gives it the cell [i, i + 1) x spacing (the discrete model), VTK puts it at origin + i x
  spacing. With linear interpolation the image data's origin is therefore half a voxel. With
  nearest, this mapper takes the voxel whose cell [origin + i s, origin + (i + 1) s) holds the
  sample (it truncates its fixed-point index; measured: a one-voxel column at i = 8 covers world
  [8, 9) with origin 0 and [8.5, 9.5) with origin s / 2), so there the origin is 0: the
  project's cells. The camera (eye, centre, up, vertical field of view or view height) is used
  as it is. (A half voxel wrong shows: nearest on the 256^3 blobs, RMSE 0.0092 with origin 0,
  0.0296 with s / 2.)
- The project's volume fills [0, n] x spacing: the continuous model repeats the edge values in
  the half-voxel rim outside the outer grid values, the discrete model's last cell ends at n.
  VTK's volume ends at its outer points, so it would lose that rim (half a voxel on each face
  with linear interpolation, the last cell with nearest) wherever the data touches a face (the
  CT head is cut by its bottom face: linear, VTK's RMSE 0.0194 without, 0.0066 with). So the
  volume is padded with its edge values (one voxel each side for linear, one at the far end
  for nearest) and cropped to [0, n] x spacing.
- The LUT's opacity is per voxel of index distance along the ray (a sample 1/|d_major| voxels
  long gets 1 - (1 - a)^(1/|d_major|) with the opacity correction). VTK's opacity is per
  `ScalarOpacityUnitDistance` of world distance: that unit is one voxel of index distance along
  the view direction (the spacing for a cubic voxel).
- Transparency alpha = 1 - opacity; RGB = sum of c a T + T background, A = 1 - T, as VTK's
  front-to-back compositing over its background gives (premultiplied, blended ONE,
  ONE_MINUS_SRC_ALPHA) with a background alpha of 0.
- The image is the mapper's own: its ray-cast image, 15-bit fixed point RGBA per pixel
  (premultiplied), read from memory and composited over the background here. The framebuffer
  holds the same image drawn as a texture, truncated to 8 bits and resampled (its edges land up
  to a pixel off): against the reference that alone tripled VTK's RMSE on the 256^3 blobs scene
  (0.0051 -> 0.0119), so it serves only as a check that the memory read is the frame shown.
  Row 0 is at the bottom in VTK, at the top here.
"""
import ctypes
import math
import struct
import time
import zlib

import numpy as np


def read_nrrd(path):
    """The raw NRRD `revolver export` writes: (array z, y, x; dims x, y, z)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"\n\n")
    fields = {}
    for line in data[:end].decode().splitlines()[1:]:
        if line.startswith("#") or ":" not in line:
            continue
        key, value = line.split(":", 1)
        fields[key.strip()] = value.strip()
    if fields.get("encoding") != "raw" or fields.get("endian", "little") != "little":
        raise ValueError(f"{path}: expected a raw little-endian NRRD (revolver export)")
    dtype = {"uchar": np.uint8, "ushort": "<u2", "short": "<i2"}[fields["type"]]
    dims = [int(s) for s in fields["sizes"].split()]
    voxels = np.frombuffer(data, dtype=dtype, offset=end + 2, count=dims[0] * dims[1] * dims[2])
    return voxels.reshape(dims[2], dims[1], dims[0]), dims


def knots(table):
    """Indices where a per-index table (rows) is not linear through its neighbours: the points of
    the piecewise-linear function that gives every entry back exactly (the first and last kept)."""
    second = np.abs(table[2:] - 2 * table[1:-1] + table[:-2]).max(axis=1)
    inner = np.nonzero(second > 1e-7)[0] + 1
    return np.concatenate(([0], inner, [len(table) - 1]))


def unit_distance(setup):
    """World length of one voxel of index distance along the central view direction."""
    cam, spacing = setup["camera"], setup["volume"]["spacing"]
    d = np.subtract(cam["center"], cam["eye"])
    d = d / np.linalg.norm(d)
    return 1.0 / np.linalg.norm(d / np.asarray(spacing))


class VtkScene:
    """One exported scene in a VTK offscreen render window (EGL)."""

    def __init__(self, setup, voxels, interpolation, threads):
        import vtk
        from vtk.util import numpy_support

        self.vtk = vtk
        self.numpy_support = numpy_support
        vol = setup["volume"]
        nx, ny, nz = vol["dims"]
        sx, sy, sz = vol["spacing"]
        # The edge values repeated one voxel outward (the project's rim, see the module's note),
        # then cropped to the project's extent [0, n s].
        if interpolation == "nearest":
            padded, shift = np.pad(voxels, [(0, 1)] * 3, mode="edge"), 0.0
        else:
            padded, shift = np.pad(voxels, [(1, 1)] * 3, mode="edge"), -0.5
        image = vtk.vtkImageData()
        image.SetDimensions(*padded.shape[::-1])
        image.SetSpacing(sx, sy, sz)
        image.SetOrigin(shift * sx, shift * sy, shift * sz)
        self.scalars = numpy_support.numpy_to_vtk(np.ascontiguousarray(padded).ravel(), deep=True)
        image.GetPointData().SetScalars(self.scalars)

        # The LUT as loaded (one entry per table index), as VTK functions of the file's values.
        lut = np.asarray(setup["lut"], dtype=np.float64)
        offset = vol["value_offset"]
        colour, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
        for i in knots(lut[:, :3]):
            colour.AddRGBPoint(float(i - offset), *lut[i, :3])
        for i in knots(lut[:, 3:4]):
            opacity.AddPoint(float(i - offset), lut[i, 3])
        prop = vtk.vtkVolumeProperty()
        prop.SetColor(colour)
        prop.SetScalarOpacity(opacity)
        prop.ShadeOff()
        if interpolation == "nearest":
            prop.SetInterpolationTypeToNearest()
        else:
            prop.SetInterpolationTypeToLinear()
        self.unit = unit_distance(setup)
        prop.SetScalarOpacityUnitDistance(self.unit)

        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetInputData(image)
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetLockSampleDistanceToInputSpacing(0)
        mapper.SetSampleDistance(self.unit)  # one sample per voxel along the view
        mapper.SetImageSampleDistance(1.0)  # one ray per pixel
        mapper.SetNumberOfThreads(threads)
        mapper.CroppingOn()
        mapper.SetCroppingRegionPlanes(0, nx * sx, 0, ny * sy, 0, nz * sz)
        mapper.SetCroppingRegionFlagsToSubVolume()
        volume = vtk.vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)

        cam = setup["camera"]
        self.width, self.height = cam["width"], cam["height"]
        renderer = vtk.vtkRenderer()
        self.background = np.asarray(setup["background"], dtype=np.float64)
        renderer.SetBackground(*setup["background"])
        renderer.SetBackgroundAlpha(0.0)
        renderer.AddVolume(volume)
        camera = renderer.GetActiveCamera()
        camera.SetPosition(*cam["eye"])
        camera.SetFocalPoint(*cam["center"])
        camera.SetViewUp(*cam["up"])
        if cam["projection"] == "parallel":
            camera.ParallelProjectionOn()
            camera.SetParallelScale(cam["view_height"] / 2)
        else:
            camera.SetViewAngle(cam["fov_deg"])
        renderer.ResetCameraClippingRange()
        window = vtk.vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetMultiSamples(0)
        window.SetAlphaBitPlanes(1)
        window.SetSize(self.width, self.height)
        window.AddRenderer(renderer)
        self.window, self.renderer, self.mapper, self.data = window, renderer, mapper, image

    def time_frames(self, warmup, frames):
        """Seconds of each timed frame (after `warmup` untimed ones)."""
        for _ in range(warmup):
            self.window.Render()
        times = []
        for _ in range(frames):
            t = time.perf_counter()
            self.window.Render()
            times.append(time.perf_counter() - t)
        return times

    def framebuffer(self):
        """The window's 8-bit RGBA, as float in [0, 1], shape (height, width, 4), row 0 at the top."""
        grab = self.vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGBA()
        grab.ReadFrontBufferOff()
        grab.Update()
        pixels = self.numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
        return pixels.reshape(self.height, self.width, 4)[::-1].astype(np.float32) / 255.0

    def image(self):
        """The last frame as the ray caster computed it: float RGBA, shape (height, width, 4), row 0
        at the top, RGB = premultiplied colour + (1 - A) background."""
        cast = self.mapper.GetRayCastImage()
        pointer = cast.GetImage()  # the wrapper's "_<hex address>_p_void"
        if not (isinstance(pointer, str) and pointer.startswith("_") and pointer.endswith("_p_void")):
            raise RuntimeError(f"unexpected ray-cast image pointer {pointer!r}")
        address = int(pointer[1:].split("_")[0], 16)
        mw, mh = cast.GetImageMemorySize()
        uw, uh = cast.GetImageInUseSize()
        ox, oy = cast.GetImageOrigin()
        words = (ctypes.c_uint16 * (mw * mh * 4)).from_address(address)
        fixed = np.ctypeslib.as_array(words).reshape(mh, mw, 4)
        rgba = np.zeros((self.height, self.width, 4), dtype=np.float64)
        rgba[oy:oy + uh, ox:ox + uw] = fixed[:uh, :uw] / 32767.0  # VTK's fixed-point one
        rgba[..., :3] += (1 - rgba[..., 3:4]) * self.background
        rgba = rgba[::-1].astype(np.float32)
        # The same frame as the window shows, within its 8-bit truncation and resampling.
        shown = self.framebuffer()
        if np.abs(rgba - shown).mean() > 3 / 255:
            raise RuntimeError("the ray-cast image read from memory is not the frame shown")
        return rgba

    def graphics(self):
        """The OpenGL renderer string (llvmpipe when Mesa renders on the CPU)."""
        for line in self.window.ReportCapabilities().splitlines():
            if line.startswith("OpenGL renderer string"):
                return line.split(":", 1)[1].strip()
        return "unknown"


def write_exr(path, rgba):
    """An uncompressed scanline OpenEXR file of float R, G, B, A (what `revolver compare` reads)."""
    h, w, _ = rgba.shape

    def attr(name, kind, value):
        return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value

    channels = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", 2, 0, 1, 1) for c in "ABGR") + b"\0"
    window = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = (struct.pack("<ii", 20000630, 2) + attr("channels", "chlist", channels)
              + attr("compression", "compression", b"\0") + attr("dataWindow", "box2i", window)
              + attr("displayWindow", "box2i", window) + attr("lineOrder", "lineOrder", b"\0")
              + attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
              + attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0))
              + attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\0")
    planes = [np.ascontiguousarray(rgba[:, :, c], dtype="<f4") for c in (3, 2, 1, 0)]  # A, B, G, R
    line_bytes = 4 * 4 * w
    first = len(header) + 8 * h
    offsets = struct.pack(f"<{h}Q", *(first + y * (8 + line_bytes) for y in range(h)))
    with open(path, "wb") as f:
        f.write(header + offsets)
        for y in range(h):
            f.write(struct.pack("<ii", y, line_bytes) + b"".join(p[y].tobytes() for p in planes))


def write_png(path, rgba):
    """An 8-bit sRGB PNG of the RGB channels, as `revolver render --png` writes its preview."""
    x = np.clip(rgba[:, :, :3], 0, 1)
    s = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)
    rgb = np.round(s * 255).astype(np.uint8)
    h, w, _ = rgb.shape
    raw = b"".join(b"\0" + rgb[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def psnr(rmse):
    return math.inf if rmse == 0 else -20 * math.log10(rmse)
