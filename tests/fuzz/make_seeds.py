#!/usr/bin/env python3
"""Writes the fuzz harnesses' seed corpora (tests/fuzz/corpus/<harness>/): small valid files of
every format and form the readers take, each prefixed with the harness's form byte where it has
one (fuzz_volume.cpp, fuzz_lut_import.cpp). EXR seeds come from the built `revolver`, DICOM ones
from GDCM's gdcmimg. Run from the repository root after a build; the corpora are committed, so
this is how they were made, not a build step. Inputs that once crashed are added by hand
(crash-*), never by this script."""
import gzip
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.abspath(__file__))
corpus = os.path.join(root, "corpus")


def put(harness, name, data):
    d = os.path.join(corpus, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def voxels(n, wide=False):
    if wide:
        return b"".join(struct.pack("<H", (i * 257) & 0xFFFF) for i in range(n))
    return bytes((i * 37) & 0xFF for i in range(n))


# NRRD: attached raw and gzip, three types, spacings and space directions, a detached header.
def nrrd(kind, enc, extra="", data=None, dims=(4, 3, 2)):
    n = dims[0] * dims[1] * dims[2]
    wide = kind in ("ushort", "short")
    raw = data if data is not None else voxels(n, wide)
    body = gzip.compress(raw) if enc == "gzip" else raw
    head = (f"NRRD0004\ntype: {kind}\ndimension: 3\nsizes: {dims[0]} {dims[1]} {dims[2]}\n"
            f"encoding: {enc}\nendian: little\n{extra}\n")
    return head.encode() + body


put("fuzz_nrrd", "raw-uchar", b"\0" + nrrd("uchar", "raw", "spacings: 1 1 1.5\n"))
put("fuzz_nrrd", "gzip-ushort", b"\0" + nrrd("ushort", "gzip"))
put("fuzz_nrrd", "raw-short-directions", b"\0" + nrrd(
    "short", "raw", "space: left-posterior-superior\n"
    "space directions: (0.9,0,0) (0,0.9,0) (0,0,2)\nspace origin: (0,0,0)\n"))
put("fuzz_nrrd", "raw-float", b"\0" + nrrd("float", "raw", data=struct.pack("<24f", *range(24))))
put("fuzz_nrrd", "detached", b"\1" + b"NRRD0004\ntype: uchar\ndimension: 3\nsizes: 16 16 16\n"
    b"encoding: raw\ndata file: data.raw\n\n")

# NIfTI-1: a 348-byte header, 4 bytes of extension flag, the data (vox_offset 352).
def nifti(datatype, bitpix, data, dims=(4, 3, 2), pixdim=(1.0, 1.0, 1.5), slope=0.0, inter=0.0,
          magic=b"n+1\0"):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, 1.0, *pixdim, 0, 0, 0, 0)
    struct.pack_into("<f", h, 108, 352.0)
    struct.pack_into("<ff", h, 112, slope, inter)
    h[344:348] = magic
    return bytes(h) + b"\0\0\0\0" + data


n = 24
put("fuzz_nifti", "nii-uint8", b"\0" + nifti(2, 8, voxels(n)))
put("fuzz_nifti", "nii-int16-scaled", b"\0" + nifti(4, 16, voxels(n, True), slope=2.0, inter=-1024))
put("fuzz_nifti", "nii-gz-uint16", b"\1" + nifti(512, 16, voxels(n, True)))
put("fuzz_nifti", "nii-gz-as-is", b"\2" + gzip.compress(nifti(2, 8, voxels(n))))
put("fuzz_nifti", "nii-float", b"\0" + nifti(16, 32, struct.pack("<24f", *range(24))))
hdr = nifti(2, 8, b"", magic=b"ni1\0")[:348]
put("fuzz_nifti", "hdr-img", b"\3" + hdr + voxels(n))

# MetaImage: .mha with the data inside (raw, zlib), .mhd with data.raw.
def mha(etype, data, extra=""):
    return (f"ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 1.5\n"
            f"ElementType = {etype}\n{extra}ElementDataFile = LOCAL\n").encode() + data


import zlib
put("fuzz_metaimage", "mha-uchar", b"\0" + mha("MET_UCHAR", voxels(n)))
put("fuzz_metaimage", "mha-short", b"\0" + mha("MET_SHORT", voxels(n, True),
                                               "BinaryDataByteOrderMSB = False\n"))
put("fuzz_metaimage", "mha-zlib", b"\0" + mha("MET_USHORT", zlib.compress(voxels(n, True)),
                                              "CompressedData = True\n"))
put("fuzz_metaimage", "mhd-detached", b"\1" + b"ObjectType = Image\nNDims = 3\n"
    b"DimSize = 16 16 16\nElementType = MET_UCHAR\nElementDataFile = data.raw\n")

# raw: dims (each byte % 70), the type (byte % 3: uint8, uint16, int16), the voxels.
put("fuzz_raw", "uint8-4x3x2", b"\0" + bytes([4, 3, 2, 0]) + voxels(24))
put("fuzz_raw", "uint16-4x3x2", b"\0" + bytes([4, 3, 2, 1]) + voxels(24, True))
put("fuzz_raw", "int16-2x2x2", b"\0" + bytes([2, 2, 2, 2]) + voxels(8, True))

# Scenes: the examples, the docs' keys (every section), and small ones of each mode.
scenes = os.path.join(root, "..", "..", "host", "examples", "scenes")
for name in sorted(os.listdir(scenes)):
    with open(os.path.join(scenes, name), "rb") as f:
        put("fuzz_scene", name, f.read())
extra = {
    "raytrace": {"volume": {"phantom": "ball", "dims": [32, 32, 32]}, "mode": "raytrace",
                 "raytrace": {"max_bounces": 2}},
    "sections": {"cross_section": {"point": [16, 16, 16], "normal": [0, 0, 1], "over_volume": True},
                 "cut_planes": [{"point": [16, 16, 16], "normal": [1, 0, 0]}]},
    "parallel-view": {"camera": {"projection": "parallel", "view": "anterior", "fit": True}},
    "window": {"volume": {"file": "ct.nrrd", "window": [-100, 300]}},
}
for name, doc in extra.items():
    put("fuzz_scene", name + ".json", json.dumps(doc).encode())

# Driver programs (fuzz_driver.cpp's opcodes): a frame end to end in each mode, raw register
# and window accesses, a reset in the middle.
frame = bytes([9, 10, 255, 11, 0, 12])  # start, wait, read the frame, its figures
upload8 = bytes([0, 15, 15, 15, 0, 200])  # 16^3, 8-bit, the right size
driver = {
    "frame": upload8 + bytes([1, 0, 0, 2, 0, 3, 0]) + frame,
    "frame-16bit": bytes([0, 7, 7, 7, 1, 200, 1, 1, 0, 2, 0, 3, 0]) + frame,
    "raytrace": upload8 + bytes([1, 0, 0, 2, 0, 3, 1, 10, 0, 1, 7, 0]) + frame,
    "cut-section-spacing": upload8 + bytes([1, 0, 0, 2, 0, 5, 2, 0, 0, 6, 1, 0, 4, 1, 1, 1]) + frame,
    "timing": upload8 + bytes([1, 0, 0, 8, 1, 0, 0, 5]) + frame,
    "raw": bytes([13, 0, 0, 0, 0, 1, 0, 0, 0, 14, 4, 0, 0, 0, 15, 10]) + bytes(range(1, 12))
    + bytes([0, 16, 0, 17, 5]),
    "reset-midway": upload8 + bytes([18, 0]) + frame,
    "nulls": bytes([0x80, 0, 0x81, 0, 0x82, 0, 0x83, 0, 0x8B, 0, 0x8C, 0]),
    # Opcodes 240..243: rv_reset, upload verification, a fault armed (kind, n), disarm; each
    # opcode has bit 0x80, so a selector byte follows (16 and above: not NULL).
    "fault-bank-flip-verified": bytes([241, 16, 1, 242, 16, 4, 1]) + upload8
    + bytes([240, 16, 241, 16, 1]) + upload8 + bytes([1, 0, 0, 2, 0, 3, 0]) + frame,
    "fault-bad-burst-verified": bytes([241, 16, 1, 242, 16, 5, 1]) + upload8 + bytes([243, 16])
    + upload8 + bytes([1, 0, 0, 2, 0, 3, 0]) + frame,
    "fault-lost-irq-frame": upload8 + bytes([1, 0, 0, 2, 0, 3, 0, 242, 16, 3, 1]) + frame
    + bytes([240, 16]),
    "fault-no-answer": upload8 + bytes([1, 0, 0, 2, 0, 3, 0, 242, 16, 2, 1]) + frame + frame
    + bytes([240, 16]),
    "fault-bus-error": bytes([242, 16, 1, 7]) + upload8 + bytes([1, 0, 0, 240, 16]) + upload8,
    "fault-bus-error-on-reopen": bytes([242, 16, 1, 2, 18, 64]) + upload8,
}
for name, program in driver.items():
    put("fuzz_driver", name, program)

# Runner sessions (fuzz_runner.cpp): the bytes one client sends, messages of
# revolver_vp_protocol.h (op, address, value, length; little-endian) and their payloads.
def msg(op, address=0, value=0, length=0, payload=b""):
    return struct.pack("<4I", op, address, value, length) + payload


HELLO, READ32, WRITE32, WRITE_BLOCK, READ_BLOCK, WAIT_IRQ = 1, 2, 3, 4, 5, 6
STREAM, FRAME = 0x00100000, 0x10000000
hello = msg(HELLO, value=1)
upload4 = b"".join(msg(WRITE32, a, v) for a, v in ((0x30, 4), (0x34, 4), (0x38, 4), (0x3C, 0)))
upload4 += msg(WRITE32, 0x18, 1) + msg(WRITE_BLOCK, STREAM, length=64, payload=voxels(64))
upload4 += msg(WAIT_IRQ, value=100000) + msg(READ32, 0x10) + msg(WRITE32, 0x10, 3)
lut = b"".join(struct.pack("<5f", i / 255, 0.5, 1 - i / 255, i / 255 * 0.3, 1.0) for i in range(256))
load_lut = msg(WRITE32, 0x40, 256) + msg(WRITE32, 0x18, 2)
load_lut += msg(WRITE_BLOCK, STREAM, length=len(lut), payload=lut) + msg(WAIT_IRQ, value=100000)
runner = {
    "hello-id": hello + msg(READ32, 0x0) + msg(READ32, 0x4),
    "hello-other-version": msg(HELLO, value=2) + msg(READ32, 0x0),
    "no-hello": msg(READ32, 0x0),
    "registers": hello + msg(WRITE32, 0x8, 1) + msg(WRITE32, 0x8, 2) + msg(READ32, 0xC)
    + msg(READ32, 0x20) + msg(READ32, 0x1C),
    "upload-and-lut": hello + upload4 + load_lut + msg(READ32, 0xC),
    "frame-window-read": hello + msg(READ_BLOCK, FRAME, length=64),
    "length-on-read32": hello + msg(READ32, 0x0, length=4),
    "unknown-op-with-payload": hello + msg(9, 0, 0, 8, b"\1" * 8) + msg(READ32, 0x0),
    "address-outside-windows": hello + msg(READ_BLOCK, 0x08000000, length=16) + msg(READ32, 0x0),
    "stray-stream-data": hello + msg(WRITE_BLOCK, STREAM, length=8, payload=b"\7" * 8),
    "truncated-header": hello + msg(READ32, 0x0)[:9],
    "truncated-payload": hello + msg(WRITE_BLOCK, STREAM, length=64, payload=b"\0" * 10),
}
for name, session in runner.items():
    put("fuzz_runner", name, session)

# Viewer API requests (fuzz_viewer_api.cpp): byte 0 picks the endpoint (0 render, 1 reference,
# 2 scene, 3 volume, 4 report), the rest is the body; the scene is the harness's own.
viewer_scene = {
    "volume": {"phantom": "shepp-logan", "dims": [16, 12, 10]},
    "model": "continuous",
    "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 0.9, 0.8, 0.3]]},
    "camera": {"eye": [40, -20, 30], "center": [8, 6, 5], "up": [0, 0, 1],
               "fov_deg": 30, "width": 16, "height": 16},
}


def api(endpoint, body=None):
    return bytes([endpoint]) + (b"" if body is None else
                                body if isinstance(body, bytes) else json.dumps(body).encode())


big = json.loads(json.dumps(viewer_scene))
big["camera"]["width"] = big["camera"]["height"] = 8192
other = json.loads(json.dumps(viewer_scene))
other["volume"]["dims"] = [8, 8, 8]
viewer = {
    "render": api(0, {"scene": viewer_scene, "scale": 0.5, "client": "a", "seq": 1}),
    "render-jpeg-exr": api(0, {"scene": viewer_scene, "scale": 0.25, "format": "jpeg",
                               "exr": True}),
    "render-bad-scale": api(0, {"scene": viewer_scene, "scale": 2}),
    "render-bad-format": api(0, {"scene": viewer_scene, "format": "gif"}),
    "render-not-json": api(0, b"{not json"),
    "render-other-volume": api(0, {"scene": other}),
    "render-image-over-budget": api(0, {"scene": big}),
    "render-superseded": api(0, {"scene": viewer_scene, "client": "a", "seq": 0}),
    "reference": api(1, {"scene": viewer_scene, "scale": 0.25}),
    "scene": api(2),
    "volume": api(3),
    "report": api(4),
}
for name, request in viewer.items():
    put("fuzz_viewer_api", name, request)

# Transfer functions: byte 0 even ParaView JSON, odd 3D Slicer .vp.
tfs = os.path.join(root, "..", "data", "transfer_functions")
for name in sorted(os.listdir(tfs)):
    with open(os.path.join(tfs, name), "rb") as f:
        put("fuzz_lut_import", name, (b"\0" if name.endswith(".json") else b"\1") + f.read())

# EXR: the renderer's own outputs (float RGBA), two sizes.
rv = os.path.join(root, "..", "..", "build", "host", "revolver")
with tempfile.TemporaryDirectory() as tmp:
    if os.access(rv, os.X_OK):
        for size in (4, 16):
            out = os.path.join(tmp, f"frame-{size}.exr")
            subprocess.run([rv, "render", "--size", str(size), "-o", out], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            with open(out, "rb") as f:
                put("fuzz_exr", f"frame-{size}.exr", f.read())
    else:
        print("make_seeds: no build/host/revolver: EXR seeds not made", file=sys.stderr)
    # DICOM: one CT slice each of int16 and uint16 (gdcmimg from libgdcm-tools).
    if shutil.which("gdcmimg"):
        for depth, sign, name in ((16, 1, "int16"), (16, 0, "uint16"), (8, 0, "uint8")):
            raw = os.path.join(tmp, "slice.raw")
            with open(raw, "wb") as f:
                f.write(voxels(16, depth == 16) if depth == 16 else voxels(16))
            out = os.path.join(tmp, name + ".dcm")
            subprocess.run(["gdcmimg", "--size", "4,4", "--depth", str(depth), "--sign", str(sign),
                            raw, out], check=True)
            with open(out, "rb") as f:
                put("fuzz_dicom", name + ".dcm", f.read())
    else:
        print("make_seeds: no gdcmimg: DICOM seeds not made", file=sys.stderr)
print("make_seeds: corpora in", corpus)
