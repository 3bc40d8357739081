# SPDX-License-Identifier: MIT
"""revolver.sweep on a LocalCluster of 2 workers: `revolver bench speed-vs-error` row for row,
the result cache, a failed task among good ones, an existing scheduler, the spec's errors."""
import io
import json

import pandas as pd
import pytest

from revolver import sweep

# The CLI's formats (host/revolver/bench_commands.cpp, run_speed_vs_error).
CLI_FORMATS = {"simulated_ms": "%.4f", "rmse": "%.6g", "psnr_db": "%.3f", "max_abs": "%.6g"}


def cli_row_of(row):
    out = [row["scene"], str(row["side"]), str(row["image"]), row["model"],
           str(int(row["opacity_correction"])), row["precision"], row["classification"]]
    return out + [CLI_FORMATS[k] % row[k] for k in CLI_FORMATS]


def test_sweep_reproduces_bench_speed_vs_error_row_for_row(cli, tmp_path, monkeypatch):
    args = ["--side", "64", "--image", "128"]
    cli_csv = cli.run("bench", "speed-vs-error", *args).stdout
    theirs = pd.read_csv(io.StringIO(cli_csv), dtype=str)
    out = tmp_path / "sweep.csv"
    assert sweep.main(["--preset", "speed-vs-error", *args, "--workers", "2", "-o", str(out)]) == 0
    mine = pd.read_csv(out)
    assert (mine["error"].isna()).all()
    assert len(mine) == len(theirs) == 96  # 3 scenes x 32 configurations
    columns = ["scene", "side", "image", "model", "opacity_correction", "precision",
               "classification", *CLI_FORMATS]
    for (_, a), (_, b) in zip(mine.iterrows(), theirs.iterrows()):
        assert cli_row_of(a) == [b[c] for c in columns]
    parquet = pd.read_parquet(tmp_path / "sweep.parquet")
    assert parquet.drop(columns="error").equals(mine.drop(columns="error"))
    # A rerun finds every task in the cache: nothing is computed (a task would fail here).
    spec = sweep.speed_vs_error_spec(64, 128)

    def no_task(*args, **kwargs):
        raise AssertionError("a cached task was computed again")
    monkeypatch.setattr(sweep, "frame_task", no_task)
    monkeypatch.setattr(sweep, "reference_task", no_task)
    again = sweep.run_sweep(spec, output=str(out), serial=True, threads=1)
    assert again.drop(columns=["error"]).equals(mine.drop(columns=["error"]))


def test_sweep_reproduces_bench_conflicts_row_for_row(cli):
    # Two sizes, both sweeps, 0/45/90 degrees, the six organisations: 72 frames with bank loads.
    cli_csv = cli.run("bench", "conflicts", "--sizes", "24", "33", "--step", "45",
                      "--image", "40").stdout
    theirs = pd.read_csv(io.StringIO(cli_csv), dtype=str)
    mine = sweep.run_sweep(sweep.conflicts_spec([24, 33], 45, 40), workers=2, use_cache=False)
    assert (mine["error"] == "").all()
    assert len(mine) == len(theirs) == 72
    assert mine["bank_conflicts"].sum() > 0  # the comparison is of something
    for (_, a), (_, b) in zip(mine.iterrows(), theirs.iterrows()):
        row = [str(a["size"]), a["sweep"], "%.1f" % a["angle_deg"], a["memory"], a["sampling"],
               a["model"], str(a["rays"]), str(a["samples"]), str(a["bank_conflicts"]),
               "%.4f" % a["conflicts_per_ray"], str(a["stall_cycles"]), "%.4f" % a["simulated_ms"]]
        assert row == list(b), f"sweep {row} against the CLI's {list(b)}"


def test_linked_axes_set_keys_together_and_scene_axes_sweep_that_scene():
    spec = sweep.load_spec(small_spec(scenes=[
        {**small_spec()["scenes"][0],
         "axes": {"view": [{"set": {"camera.eye": [90, -60, 50]}, "labels": {"v": "a"}},
                           {"set": {"camera.eye": [16, 16, 90], "camera.up": [0, 1, 0]},
                            "labels": {"v": "top"}}]}}]))
    tasks = spec.tasks()
    assert [t.columns for t in tasks] == [{"v": v, "precision": p} for v in ("a", "top")
                                          for p in ("float", "fixed7", "fixed8")]
    assert tasks[3].doc["camera"]["eye"] == [16, 16, 90]
    assert tasks[3].doc["camera"]["up"] == [0, 1, 0]


def small_spec(**extra):
    return {"scenes": [{"name": "ball", "scene": "default",
                        "set": {"volume": {"phantom": "radial-ball", "dims": [32, 32, 32]},
                                "camera.center": [16, 16, 16], "camera.eye": [90, -60, 50],
                                "size": 32}}],
            "axes": {"datapath.precision": ["float", "fixed7", "fixed8"]},
            "measures": ["simulated_ms", "rays", "samples"], **extra}


def test_a_failed_task_is_its_row_and_the_others_finish(tmp_path):
    table = sweep.run_sweep(small_spec(), workers=2, output=str(tmp_path / "s.csv"))
    assert list(table["precision"]) == ["float", "fixed7", "fixed8"]
    assert table["error"][0] == "" and table["error"][2] == ""
    assert "fixed7" in table["error"][1] and "SceneError" in table["error"][1]
    assert table["rays"][0] == table["rays"][2] == 32 * 32
    # Its result is not cached: a rerun runs it again (and fails again); the others come back.
    again = sweep.run_sweep(small_spec(), serial=True, output=str(tmp_path / "s.csv"))
    assert again["error"][1] == table["error"][1]


def test_an_existing_scheduler_is_used(tmp_path):
    from distributed import LocalCluster
    spec = small_spec(axes={"size": [16, 24]})
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        table = sweep.run_sweep(spec, scheduler=cluster.scheduler_address, use_cache=False)
    assert list(table["rays"]) == [256, 576]
    serial = sweep.run_sweep(spec, serial=True, use_cache=False)
    assert table.drop(columns=["wall_seconds"], errors="ignore").equals(
        serial.drop(columns=["wall_seconds"], errors="ignore"))


@pytest.mark.parametrize("change, message", [
    ({"scenes": []}, "scenes: a non-empty list"),
    ({"axes": {"model": []}}, "axes.model: a non-empty list"),
    ({"measures": ["speed"]}, "unknown 'speed'"),
    ({"measures": ["rmse"]}, "rmse needs a \"reference\""),
    ({"colour": 1}, "unknown key 'colour'"),
    ({"reference": {"step": 5}}, "reference.step"),
    ({"axes": {"volume.dims": [[8, 8, 8]]}}, "a volume is swept as scenes"),
    ({"axes": {"v": [{"set": {"model": "discrete"}}]}}, "both non-empty"),
    ({"axes": {"v": [{"set": {"model": "discrete"}, "labels": {"m": 1}}, "continuous"]}},
     "either every value"),
    ({"axes": {"v": [{"set": {"model": "discrete"}, "labels": {"m": 1}},
                     {"set": {"model": "continuous"}, "labels": {"n": 1}}]}}, "the same columns"),
    ({"axes": {"datapath.precision": ["float"], "other.precision": ["float"]}}, "same column"),
    ({"scenes": [{"scene": "default", "axes": {"datapath.precision": ["float"]}}]},
     "also an axis of the spec"),
])
def test_bad_specs_are_refused_by_key(change, message):
    with pytest.raises(sweep.SpecError, match=message.replace("(", r"\(")):
        sweep.load_spec({**small_spec(), **change})


def test_spec_file_and_command_line(tmp_path, capsys):
    path = tmp_path / "spec.json"
    path.write_text(json.dumps(small_spec(axes={"model": ["discrete", "continuous"]},
                                          output="results/out.csv")))
    assert sweep.main([str(path), "--serial"]) == 0
    table = pd.read_csv(tmp_path / "results" / "out.csv")
    assert list(table["model"]) == ["discrete", "continuous"]
    assert sweep.main([str(tmp_path / "missing.json")]) == 1
    assert "cannot read" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        sweep.main(["--workers", "0", str(path)])


def test_workers_times_threads_is_at_most_the_cores():
    assert sweep.cluster_shape(2, 32, None, None) == (2, 1)
    assert sweep.cluster_shape(2, 32, None, 2) == (1, 2)
    assert sweep.cluster_shape(8, 32, None, 3) == (2, 3)
    assert sweep.cluster_shape(8, 3, None, None) == (3, 2)
    assert sweep.cluster_shape(2, 32, 1, None) == (1, 2)
    assert sweep.cluster_shape(2, 32, 2, 2) == (2, 2)  # both given: as asked


def raw_scene(folder, value):
    """A scene in `folder` whose volume is its own v.raw (the same relative name everywhere)."""
    folder.mkdir()
    (folder / "v.raw").write_bytes(bytes([value]) * 16 ** 3)
    doc = {"name": "raw", "volume": {"file": "v.raw", "dims": [16, 16, 16], "type": "uint8"},
           "lut": {"points": [[0, 0, 0, 0, 0], [255, 1, 0.8, 0.6, 0.5]]},
           "camera": {"eye": [60, -40, 30], "center": [8, 8, 8], "up": [0, 0, 1], "fov_deg": 30,
                      "width": 16, "height": 16}}
    path = folder / "s.json"
    path.write_text(json.dumps(doc))
    return str(path)


def error_spec(*scenes, **extra):
    return {"scenes": [{"scene": s} for s in scenes], "axes": {"model": ["discrete"]},
            "measures": ["rmse", "computed_samples"], "reference": {"step": 0.25}, **extra}


def test_scenes_of_the_same_names_in_two_folders_have_their_own_reference(tmp_path):
    a, b = raw_scene(tmp_path / "a", 40), raw_scene(tmp_path / "b", 200)
    both = sweep.run_sweep(error_spec(a, b), serial=True, use_cache=False)
    alone = [sweep.run_sweep(error_spec(s), serial=True, use_cache=False)["rmse"][0] for s in (a, b)]
    assert list(both["rmse"]) == alone and alone[0] != alone[1]


def test_a_changed_volume_file_is_not_taken_from_the_cache(tmp_path):
    a = raw_scene(tmp_path / "a", 200)
    out = str(tmp_path / "s.csv")
    first = sweep.run_sweep(error_spec(a), serial=True, output=out)
    assert first["computed_samples"][0] > 0
    (tmp_path / "a" / "v.raw").write_bytes(bytes(16 ** 3))  # now all zero: nothing to compute
    again = sweep.run_sweep(error_spec(a), serial=True, output=out)
    assert again["computed_samples"][0] == 0


def test_a_failed_reference_is_its_frames_error_and_the_others_finish(tmp_path):
    a = raw_scene(tmp_path / "a", 200)
    cut = {"scene": a, "name": "cut",
           "set": {"cross_section": {"point": [8, 8, 8], "normal": [0, 0, 1]}}}
    for serial in (True, False):
        spec = error_spec(a)
        spec["scenes"].append(cut)
        table = sweep.run_sweep(spec, serial=serial, workers=1, use_cache=False)
        assert table["error"][0] == "" and table["rmse"][0] > 0
        assert "cross-section has no reference" in table["error"][1]


def test_an_axis_of_numbers_and_names_is_written_to_both_files(tmp_path):
    spec = small_spec(axes={"camera.fov_deg": [30, "wide"]})
    table = sweep.run_sweep(spec, serial=True, output=str(tmp_path / "m.csv"))
    assert table["error"][0] == "" and "fov_deg" in table["error"][1]
    parquet = pd.read_parquet(tmp_path / "m.parquet")
    assert list(parquet["fov_deg"]) == ["30", "wide"]
    assert not list(tmp_path.glob("*.partial"))

