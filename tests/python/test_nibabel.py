# SPDX-License-Identifier: MIT
"""A scan as a notebook has it: a NIfTI file read with nibabel, its array handed to revolver,
the same image as `revolver render` of a scene that names the file."""
import nibabel
import numpy as np

import revolver
from conftest import SMALL_SCENE, small_volume, write_scene


def test_nifti_through_nibabel_renders_as_the_cli_renders_the_file(cli, tmp_path):
    # int16 data with negative values, as CT in Hounsfield units: the LUT's points are in them.
    data = (small_volume().astype(np.int16) - 60) * 8
    nibabel.save(nibabel.Nifti1Image(data, np.diag([0.8, 0.9, 1.2, 1.0])), tmp_path / "scan.nii.gz")
    doc = {**SMALL_SCENE, "volume": {"file": "scan.nii.gz"},
           "lut": {"points": [[-480, 0, 0, 0, 0], [0, 0.2, 0.4, 0.9, 0.02],
                              [800, 1, 0.8, 0.5, 0.3], [1600, 1, 1, 1, 0.6]]}}
    expected, cli_report = cli.render(write_scene(tmp_path, doc))
    img = nibabel.load(tmp_path / "scan.nii.gz")
    array = np.asanyarray(img.dataobj)  # the stored int16 values, [x, y, z]
    assert array.dtype == np.int16
    scene_doc = {k: v for k, v in doc.items() if k != "volume"}
    scene = revolver.Scene(scene_doc, volume=array, spacing=img.header.get_zooms())
    image, report = scene.render()
    assert np.array_equal(image, expected)
    assert report["volume"]["spacing"] == cli_report["volume"]["spacing"]
    assert scene.volume.value_offset == 32768
