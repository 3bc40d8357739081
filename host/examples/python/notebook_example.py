# SPDX-License-Identifier: MIT
"""The Python package as a notebook uses it (docs/python.md): a scan read with nibabel, rendered
through the virtual platform, compared with the reference, one parameter swept, the results
plotted with matplotlib. Writes docs/images/python-example.png (or the path given).

    build/venv-python/bin/python host/examples/python/notebook_example.py [OUT.png]

The scan is the Colin27 MRI head of Debian's mricron-data (scripts/get-real-data.sh installs
it); without it, a Shepp-Logan phantom the package makes."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt
import nibabel
import numpy as np

import revolver

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "scenes", "mri-head-translucent.json")
SCAN = "/usr/share/mricron/templates/ch2.nii.gz"


def main(out):
    if os.path.exists(SCAN):
        img = nibabel.load(SCAN)
        voxels = np.asanyarray(img.dataobj)  # uint8, indexed [x, y, z]: handed over as it is
        spacing = img.header.get_zooms()[:3]
        with open(SCENE, encoding="utf-8") as f:
            doc = json.load(f)  # the scene's transfer function and camera
        del doc["volume"]  # the array is the volume
        title = "Colin27 MRI head read with nibabel"
    else:
        voxels = spacing = None
        doc = revolver.default_scene()  # its Shepp-Logan phantom
        title = "Shepp-Logan phantom"
    rows, images = [], {}
    for precision in ("float", "fixed16", "fixed12", "fixed8"):  # the swept parameter
        doc.setdefault("datapath", {})["precision"] = precision
        scene = revolver.Scene(doc, volume=voxels, spacing=spacing, size=256)
        image, report = scene.render()
        if precision == "float":
            truth = revolver.reference(scene, step=0.25)  # the same for every precision
        error = revolver.compare(truth, image)["overall"]
        rows.append((precision, report["simulated_ns"] / 1e6, error["rmse"]))
        images[precision] = image

    fig, axes = plt.subplots(1, 4, figsize=(12, 3.4), gridspec_kw={"width_ratios": [1, 1, 1, 1.3]})

    def show(a):
        return np.clip(a[..., :3], 0, 1) ** (1 / 2.2)  # linear RGB to the screen's

    axes[0].imshow(show(truth))
    axes[0].set_title("reference (step 1/4)")
    axes[1].imshow(show(images["float"]))
    axes[1].set_title(f"machine, float: {rows[0][1]:.1f} ms")
    axes[2].imshow(show(images["fixed8"]))
    axes[2].set_title(f"machine, fixed8: RMSE {rows[3][2]:.3f}")
    for a in axes[:3]:
        a.set_axis_off()
    axes[3].bar([r[0] for r in rows], [r[2] for r in rows], color="#4a7ab0")
    axes[3].set_yscale("log")
    axes[3].set_ylabel("RMSE against the reference")
    axes[3].set_title("datapath precision swept")
    fig.suptitle(f"{title}: revolver.Scene(...).render() in Python", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    for precision, ms, rmse in rows:
        print(f"{precision:8s} simulated {ms:7.2f} ms  RMSE {rmse:.5f}")
    print(f"wrote {out}")


if __name__ == "__main__":
    default = os.path.join(HERE, "..", "..", "..", "docs", "images", "python-example.png")
    main(sys.argv[1] if len(sys.argv) > 1 else default)
