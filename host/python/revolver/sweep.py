# SPDX-License-Identifier: MIT
"""Design-space sweeps on Dask (docs/python.md, "Sweeps"): each frame a task.

    python -m revolver.sweep SPEC.json [--scheduler tcp://HOST:8786] [-o out/sweep.csv]
    python -m revolver.sweep --preset speed-vs-error --side 128 --image 256
    python -m revolver.sweep --preset conflicts --sizes 256 512 --step 10 --image 512

A LocalCluster on this machine by default (workers x threads per task at most the cores), an
existing cluster with --scheduler, or --serial without Dask. Each scene's volume is loaded once
and scattered to the workers; each reference is a task the frames that need it wait for. The
results are a pandas table (CSV and Parquet); finished tasks are cached beside the output and
skipped by a rerun; a failed task is a row with its error, and the others finish.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import Any, Callable

from ._errors import Error
from .sweep_spec import (MEASURES, Spec, SpecError, Task, conflicts_spec, load_spec,
                         speed_vs_error_spec)

__all__ = ["run_sweep", "load_spec", "speed_vs_error_spec", "conflicts_spec", "SpecError",
           "MEASURES", "main"]


def _task_scene(doc: dict, base_dir: str, volume: Any, spacing: Any):
    """The task's scene with the scattered volume (the scene's own volume section left out, so
    that a worker reads no volume file)."""
    from . import Scene
    doc = dict(doc)
    doc.pop("volume", None)
    return Scene(doc, volume=volume, spacing=spacing, base_dir=base_dir)


def reference_task(doc: dict, base_dir: str, volume: Any, spacing: Any, step: float) -> dict:
    from . import reference
    t = time.perf_counter()
    image = reference(_task_scene(doc, base_dir, volume, spacing), step)
    return {"image": image, "wall_seconds": time.perf_counter() - t}


def _reference_key(t: Task) -> str:
    """A reference is shared by the tasks of one scene (its volume) that render the same."""
    return json.dumps([t.scene, t.reference_doc], sort_keys=True)


def frame_task(doc: dict, base_dir: str, volume: Any, spacing: Any, threads: int,
               measures: list[str], truth: dict | None) -> dict:
    """One frame's measures; an error is returned as {"error": ...}, never raised."""
    try:
        from . import compare
        scene = _task_scene(doc, base_dir, volume, spacing)
        image, report = scene.render(threads=threads)
        wall = report["render_wall_seconds"]  # the frame's, as the CLI's benches time it
        vmu = report["vmu"]
        figures = {
            "simulated_ms": report["simulated_ns"] / 1e6, "wall_seconds": wall,
            "rays": report["rays"], "samples": report["samples"],
            "computed_samples": report["simulator"]["computed_samples"],
            "bank_conflicts": vmu["bank_conflicts"], "conflicts_per_ray": vmu["conflicts_per_ray"],
            "stall_cycles": vmu["stall_cycles"], "machine_cycle_ns": report["machine_cycle_ns"],
        }
        if truth is not None:
            e = compare(truth["image"], image)["overall"]
            figures.update(rmse=e["rmse"], psnr_db=999.0 if e["psnr_db"] is None else e["psnr_db"],
                           max_abs=e["max_abs"], reference_wall_seconds=truth["wall_seconds"])
        return {m: figures[m] for m in measures}
    except Exception as e:  # noqa: BLE001 - any failure is this task's row, the others go on
        return {"error": f"{type(e).__name__}: {e}"}


def _cache_dir(output: str | None) -> str | None:
    return None if output is None else os.path.splitext(output)[0] + ".cache"


def _cached(cache: str | None, task: Task) -> dict | None:
    if cache is None:
        return None
    try:
        with open(os.path.join(cache, task.key + ".json"), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return None


def _store(cache: str | None, task: Task, result: dict) -> None:
    if cache is None or "error" in result:
        return  # a failed task runs again next time
    os.makedirs(cache, exist_ok=True)
    path = os.path.join(cache, task.key + ".json")
    with open(path + ".partial", "w", encoding="utf-8") as f:
        json.dump(result, f)
    os.replace(path + ".partial", path)


def _table(spec: Spec, tasks: list[Task], results: dict[int, dict]):
    import pandas as pd
    rows = []
    for t in tasks:
        entry = spec.scenes[t.scene]
        row = {"scene": entry.name, **entry.labels}
        row.update(t.columns)
        r = results[t.index]
        row.update({m: r.get(m) for m in spec.measures})
        row["error"] = r.get("error", "")
        rows.append(row)
    return pd.DataFrame(rows)


def _volumes(spec: Spec) -> list[tuple[Any, Any]]:
    """Each scene's volume, loaded once in the client (a file or a phantom), and its spacing."""
    from . import Scene
    out = []
    for entry in spec.scenes:
        s = Scene(entry.doc, base_dir=entry.base_dir)
        out.append((s.volume, s.spacing))
    return out


def _run_serial(spec: Spec, todo: list[Task], threads: int, done: Callable) -> None:
    volumes = _volumes(spec)
    truths: dict[str, dict] = {}
    for t in todo:
        entry = spec.scenes[t.scene]
        volume, spacing = volumes[t.scene]
        truth = None
        if t.reference_doc is not None:
            rkey = _reference_key(t)
            if rkey not in truths:
                try:
                    truths[rkey] = reference_task(t.reference_doc, entry.base_dir, volume,
                                                  spacing, spec.reference["step"])
                except Exception as e:  # noqa: BLE001 - its frames' error, the others go on
                    truths[rkey] = {"error": f"{type(e).__name__}: {e}"}
            truth = truths[rkey]
            if "error" in truth:
                done(t, {"error": truth["error"]})
                continue
        done(t, frame_task(t.doc, entry.base_dir, volume, spacing, threads, spec.measures, truth))


def _run_dask(spec: Spec, todo: list[Task], client, threads: int, done: Callable) -> None:
    from distributed import as_completed
    volumes = _volumes(spec)
    scattered = {}
    for i in sorted({t.scene for t in todo}):  # each volume to every worker once
        scattered[i] = client.scatter(volumes[i][0], broadcast=True)
    truths: dict[str, Any] = {}
    futures = {}
    for t in todo:
        entry = spec.scenes[t.scene]
        truth = None
        if t.reference_doc is not None:
            rkey = _reference_key(t)
            if rkey not in truths:
                truths[rkey] = client.submit(reference_task, t.reference_doc, entry.base_dir,
                                             scattered[t.scene], volumes[t.scene][1],
                                             spec.reference["step"], pure=False)
            truth = truths[rkey]
        f = client.submit(frame_task, t.doc, entry.base_dir, scattered[t.scene],
                          volumes[t.scene][1], threads, spec.measures, truth, pure=False)
        futures[f] = t
    for f in as_completed(list(futures)):
        t = futures[f]
        try:
            result = f.result()
        except Exception as e:  # a reference that failed, a worker lost: this task's error
            result = {"error": f"{type(e).__name__}: {e}"}
        done(t, result)


def cluster_shape(cores: int, tasks: int, workers: int | None,
                  threads: int | None) -> tuple[int, int]:
    """A LocalCluster's workers and each task's simulator threads: workers x threads at most the
    cores unless both are given (the workers no more than the tasks)."""
    n = workers or (max(1, cores // threads) if threads else cores)
    n = max(1, min(n, tasks))
    return n, threads or max(1, cores // n)


def run_sweep(spec: str | os.PathLike | dict | Spec, *, scheduler: str | None = None,
              workers: int | None = None, threads: int | None = None, output: str | None = None,
              serial: bool = False, use_cache: bool = True, progress: bool = False):
    """Runs the sweep; returns its pandas table (one row per task, in the spec's order) and
    writes it to `output` (or the spec's) as CSV and Parquet.

    scheduler: a Dask scheduler's address (tcp://HOST:8786); else a LocalCluster of `workers`
    processes (default: the cores), one task at a time each, with `threads` simulator threads a
    task (default: cores // workers, so that workers x threads is at most the cores; 1 on a
    cluster). serial: no Dask, one task after another in this process."""
    spec = spec if isinstance(spec, Spec) else load_spec(spec)
    output = output or spec.output
    tasks = spec.tasks()
    cache = _cache_dir(output) if use_cache else None
    results: dict[int, dict] = {}
    todo = []
    for t in tasks:
        r = _cached(cache, t)
        if r is not None:
            results[t.index] = r
        else:
            todo.append(t)
    cores = os.cpu_count() or 1

    def done(t: Task, r: dict) -> None:
        results[t.index] = r
        _store(cache, t, r)
        if progress:
            print(f"sweep: {len(results)}/{len(tasks)} {spec.scenes[t.scene].name} {t.columns}"
                  + (f" ERROR {r['error']}" if "error" in r else ""), file=sys.stderr)

    if todo and serial:
        _run_serial(spec, todo, threads or spec.threads or 0, done)
    elif todo:
        from distributed import Client, LocalCluster
        if scheduler:
            with Client(scheduler) as client:
                _run_dask(spec, todo, client, threads or spec.threads or 1, done)
        else:
            n, per_task = cluster_shape(cores, len(todo), workers, threads or spec.threads)
            with LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, Client(cluster) as client:
                _run_dask(spec, todo, client, per_task, done)
    table = _table(spec, tasks, results)
    if output:
        _write(table, output)
    return table


def _parquet_ready(table):
    """The table with each column of mixed kinds (an axis of numbers and names) as text: Parquet
    needs one type a column. The CSV is written from the table as it is."""
    out = table.copy()
    for c in out.columns:
        if out[c].dtype == object:
            kinds = {type(v) for v in out[c] if v is not None}
            if len(kinds) > 1 or kinds & {list, dict}:
                out[c] = [v if isinstance(v, str) else json.dumps(v) for v in out[c]]
    return out


def _write(table, output: str) -> None:
    """CSV at `output` and Parquet beside it, both written whole before either replaces a file
    (a failure leaves the old ones and no partial file)."""
    folder = os.path.dirname(os.path.abspath(output))
    os.makedirs(folder, exist_ok=True)
    stem = os.path.splitext(output)[0]
    partial = [output + ".partial", stem + ".parquet.partial"]
    try:
        table.to_csv(partial[0], index=False)
        _parquet_ready(table).to_parquet(partial[1], index=False)
    except Exception as e:
        for p in partial:
            if os.path.exists(p):
                os.remove(p)
        raise Error(f"cannot write {output}: {type(e).__name__}: {e}") from None
    os.replace(partial[0], output)
    os.replace(partial[1], stem + ".parquet")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m revolver.sweep", description=__doc__.split("\n")[0])
    p.add_argument("spec", nargs="?", help="the sweep's JSON file (docs/python.md)")
    p.add_argument("--preset", choices=["speed-vs-error", "conflicts"],
                   help="a built-in spec instead: that of `revolver bench PRESET`")
    p.add_argument("--side", type=int, default=128, help="speed-vs-error: volume side")
    p.add_argument("--sizes", type=int, nargs="+", default=[256, 512],
                   help="conflicts: volume sides")
    p.add_argument("--model", default="discrete", help="conflicts: volume model")
    p.add_argument("--image", type=int, help="preset: image side (256; conflicts: 512)")
    p.add_argument("--step", type=float, help="speed-vs-error: reference step in voxels "
                   "(0.125); conflicts: angle step in degrees (10)")
    p.add_argument("--write-spec", metavar="FILE", help="write the preset's spec and stop")
    p.add_argument("-o", "--output", help="the results' CSV (Parquet beside it)")
    p.add_argument("--scheduler", help="a Dask scheduler's address, e.g. tcp://HOST:8786")
    p.add_argument("--workers", type=int, help="LocalCluster workers (default: the cores)")
    p.add_argument("--threads", type=int, help="simulator threads per task")
    p.add_argument("--serial", action="store_true", help="no Dask: one task after another")
    p.add_argument("--no-cache", action="store_true", help="run every task, cached or not")
    a = p.parse_args(argv)
    if (a.spec is None) == (a.preset is None):
        p.error("give a SPEC file or --preset")
    for name in ("workers", "threads"):
        if getattr(a, name) is not None and getattr(a, name) < 1:
            p.error(f"--{name} must be at least 1")
    spec: Any = a.spec
    if a.preset == "speed-vs-error":
        spec = speed_vs_error_spec(a.side, a.image or 256, 0.125 if a.step is None else a.step)
    elif a.preset == "conflicts":
        try:
            spec = conflicts_spec(a.sizes, 10.0 if a.step is None else a.step, a.image or 512,
                                  a.model)
        except SpecError as e:
            p.error(str(e))
    if a.preset:
        if a.write_spec:
            with open(a.write_spec, "w", encoding="utf-8") as f:
                json.dump(spec, f, indent=2)
            return 0
    try:
        table = run_sweep(spec, scheduler=a.scheduler, workers=a.workers, threads=a.threads,
                          output=a.output, serial=a.serial, use_cache=not a.no_cache,
                          progress=True)
    except Error as e:
        print(f"revolver.sweep: {e}", file=sys.stderr)
        return 1
    failed = int((table["error"] != "").sum())
    if not a.output and not (isinstance(spec, str) and load_spec(spec).output):
        table.to_csv(sys.stdout, index=False)
    print(f"revolver.sweep: {len(table)} tasks, {failed} failed", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
