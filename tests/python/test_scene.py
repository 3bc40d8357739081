# SPDX-License-Identifier: MIT
"""revolver.Scene, reference and compare against the revolver program: the same bits, the same
report, the same messages."""
import copy
import json

import numpy as np
import pytest

import revolver
from conftest import SMALL_SCENE, small_volume, write_scene

PHANTOM_SCENE = {**SMALL_SCENE, "volume": {"phantom": "shepp-logan", "dims": [40, 40, 40]},
                 "camera": {**SMALL_SCENE["camera"], "center": [20, 20, 20]}}


def test_scene_file_renders_the_cli_bits(cli, tmp_path):
    path = write_scene(tmp_path, PHANTOM_SCENE)
    expected, cli_report = cli.render(path)
    image, report = revolver.Scene(str(path)).render()
    assert image.dtype == np.float32 and image.shape == (40, 48, 4)
    assert np.array_equal(image, expected)
    for key in ("simulated_ns", "rays", "samples", "transactions", "volume", "machine_cycle_ns"):
        assert report[key] == cli_report[key], key
    assert set(report) == set(cli_report)


def test_dict_scene_with_threads_and_exhaustive_is_the_same_image(tmp_path):
    path = write_scene(tmp_path, PHANTOM_SCENE)
    a, _ = revolver.Scene(str(path)).render(threads=1)
    b, report = revolver.Scene(copy.deepcopy(PHANTOM_SCENE)).render(threads=2, exhaustive=True)
    assert np.array_equal(a, b)
    assert report["simulator"]["exhaustive"] is True


def test_numpy_volume_renders_as_the_cli_renders_its_raw_file(cli, tmp_path):
    volume = small_volume()
    (tmp_path / "v.raw").write_bytes(volume.tobytes(order="F"))  # x fastest, as the CLI reads it
    doc = {**SMALL_SCENE, "volume": {"file": "v.raw", "dims": list(volume.shape), "type": "uint8"}}
    expected, _ = cli.render(write_scene(tmp_path, doc))
    scene = revolver.Scene(SMALL_SCENE, volume=volume)
    image, _ = scene.render()
    assert np.array_equal(image, expected)
    # A C-ordered copy of the same [x, y, z] array: copied to the machine's order, the same bits.
    c_order, _ = revolver.Scene(SMALL_SCENE, volume=np.ascontiguousarray(volume)).render()
    assert np.array_equal(c_order, expected)
    # The driver level, call by call as the CLI's prepare makes them.
    with revolver.Device() as dev:
        dev.upload_volume(volume)
        dev.load_lut(scene.lut)
        dev.set_view(scene.view)
        dev.set_mode(scene.mode)
        dev.set_timing(scene.timing)
        dev.set_spacing(scene.spacing)
        frame = dev.render()
        assert dev.frame_info_get().rays == 48 * 40
    assert np.array_equal(frame, expected)


def test_volume_of_a_scene_round_trips_through_pickle():
    import pickle
    scene = revolver.Scene(PHANTOM_SCENE)
    v = pickle.loads(pickle.dumps(scene.volume))
    assert v.dims == [40, 40, 40] and v.voxels.dtype == np.uint8
    assert not v.voxels.flags.writeable and v.voxels.flags.f_contiguous
    assert np.array_equal(v.voxels, scene.volume.voxels)
    doc = {k: val for k, val in PHANTOM_SCENE.items() if k != "volume"}
    a, _ = revolver.Scene(doc, volume=v).render()
    b, _ = scene.render()
    assert np.array_equal(a, b)


@pytest.mark.parametrize("change", [
    {"camera": {"eye": [1, 2]}},
    {"model": "cubic"},
    {"colour": 1},
    {"volume": {"file": "missing.nrrd"}},
    {"lut": {"points": [[10, 0, 0, 0, 0], [5, 1, 1, 1, 1]]}},
    {"datapath": {"precision": "fixed7"}},
])
def test_bad_scene_raises_the_cli_message(cli, tmp_path, change):
    doc = {**PHANTOM_SCENE, **change}
    path = write_scene(tmp_path, doc)
    p = cli.run("render", path, "-o", tmp_path / "x.exr", check=False)
    assert p.returncode == 1
    message = p.stderr.strip().removeprefix("revolver: ")
    with pytest.raises(revolver.SceneError) as e:
        revolver.Scene(str(path))
    assert str(e.value) == message
    assert not (tmp_path / "x.exr").exists()


def test_overrides_are_the_clis(cli, tmp_path):
    path = write_scene(tmp_path, PHANTOM_SCENE)
    expected, _ = cli.render(path, "--model", "discrete", "--size", "32", "--projection", "parallel")
    image, report = revolver.Scene(str(path), model="discrete", size=32,
                                   projection="parallel").render()
    assert report["model"] == "discrete" and image.shape == (32, 32, 4)
    assert np.array_equal(image, expected)
    with pytest.raises(revolver.SceneError, match="projection"):
        revolver.Scene(str(path), projection="fisheye")
    # --size and --view as the CLI checks them (it refuses these too).
    for bad in (0, 100000):
        with pytest.raises(revolver.SceneError, match=f"size: {bad} is not in 1..8192"):
            revolver.Scene(str(path), size=bad)
        assert cli.run("render", path, "--size", bad, check=False).returncode != 0
    with pytest.raises(revolver.SceneError, match='view: "sideways" is not one of anterior'):
        revolver.Scene(str(path), view="sideways")
    assert cli.run("render", path, "--view", "sideways", check=False).returncode != 0


def test_numpy_values_in_a_scene_dict_are_numbers_and_nan_is_refused():
    doc = copy.deepcopy(PHANTOM_SCENE)
    plain = revolver.Scene(doc).render()[0]
    doc["camera"]["width"] = np.int64(doc["camera"]["width"])
    doc["camera"]["eye"] = np.array(doc["camera"]["eye"], np.float64)
    assert np.array_equal(revolver.Scene(doc).render()[0], plain)
    doc["camera"]["fov_deg"] = float("nan")
    with pytest.raises(revolver.SceneError, match="not a JSON document"):
        revolver.Scene(doc)
    doc["camera"]["fov_deg"] = object()
    with pytest.raises(revolver.SceneError, match="object is not a JSON value"):
        revolver.Scene(doc)


def test_a_scenes_volume_is_its_own_memory_not_a_copy():
    scene = revolver.Scene(PHANTOM_SCENE)
    a, b = scene.volume.voxels, scene.volume.voxels
    assert np.shares_memory(a, b)
    volume = scene.volume
    del scene  # the Volume keeps the scene's memory alive
    assert volume.voxels.sum() == a.sum() > 0


def test_reference_and_compare_are_the_clis(cli, tmp_path):
    path = write_scene(tmp_path, PHANTOM_SCENE)
    ref_path = tmp_path / "ref.exr"
    cli.run("reference", path, "-o", ref_path, "--step", "0.25")
    scene = revolver.Scene(str(path))
    ref = revolver.reference(scene, step=0.25)
    assert np.array_equal(ref, revolver.read_exr(str(ref_path)))
    image, _ = scene.render()
    mine = revolver.compare(ref, image)
    vp_path = tmp_path / "vp.exr"
    cli.run("render", path, "-o", vp_path)
    theirs = json.loads(cli.run("compare", ref_path, vp_path).stdout)
    assert mine["overall"] == theirs["overall"]
    assert revolver.compare(str(ref_path), str(vp_path))["overall"] == theirs["overall"]
    with pytest.raises(ValueError, match="sizes|size"):
        revolver.compare(ref, ref[:10])


def test_what_has_no_reference_says_so():
    doc = {**PHANTOM_SCENE, "cross_section": {"point": [20, 20, 20], "normal": [0, 0, 1]}}
    with pytest.raises(revolver.Error, match="cross-section has no reference"):
        revolver.reference(revolver.Scene(doc))


def test_bad_numpy_volumes_are_refused_by_name():
    with pytest.raises(ValueError, match="3-D"):
        revolver.Scene(SMALL_SCENE, volume=np.zeros((4, 4), np.uint8))
    with pytest.raises(ValueError, match="float64"):
        revolver.Scene(SMALL_SCENE, volume=np.zeros((4, 4, 4)))
    with pytest.raises(revolver.SceneError, match="513"):
        revolver.Scene(SMALL_SCENE, volume=np.zeros((513, 2, 2), np.uint8))
    # Refused before a byte is copied: a view of 2 bytes that claims 60000 x 60000 x 60000.
    huge = np.lib.stride_tricks.as_strided(np.zeros(2, np.uint16), (60000,) * 3, (0, 0, 0))
    with pytest.raises(revolver.SceneError, match="60000 along x is outside 1..512"):
        revolver.Scene(SMALL_SCENE, volume=huge)
    with pytest.raises(ValueError, match="spacing"):
        revolver.Scene(SMALL_SCENE, volume=np.zeros((4, 4, 4), np.uint8), spacing=(1, 0, 1))


def test_image_files_take_paths_and_say_what_is_wrong(tmp_path):
    image = revolver.Scene(PHANTOM_SCENE).render()[0]
    with pytest.raises(revolver.Error, match="cannot read"):
        revolver.read_exr(tmp_path / "missing.exr")
    with pytest.raises(revolver.Error, match="cannot read"):
        revolver.compare(image, str(tmp_path / "missing.exr"))
    revolver.write_png(tmp_path / "a.png", image)  # an os.PathLike
    assert (tmp_path / "a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(revolver.Error, match="cannot write"):
        revolver.write_png(tmp_path / "no-such-folder" / "a.png", image)


def test_default_scene_is_the_clis(cli):
    assert revolver.default_scene() == json.loads(cli.run("default-scene").stdout)
