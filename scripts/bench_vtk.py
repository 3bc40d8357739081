"""The virtual platform against VTK's CPU ray caster (docs/results.md, "Performance against VTK").

For each scene: `revolver export` writes the volume and the driver's settings; VTK renders them
(vtk_render.py) with nearest and with linear interpolation; `revolver bench frame` times the
machine's discrete and continuous models; `revolver render` and `revolver reference` give the
machine's image and the ground truth, and `revolver compare` the errors. Pairs: the discrete model
against VTK nearest, the continuous model against VTK linear (both with the scene's opacity
correction, which VTK always applies). Writes a CSV line per scene and pair and prints a table.
Run by scripts/bench-vs-vtk.sh, in the VTK virtual environment.
"""
import argparse
import csv
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_render  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENES = ROOT / "host" / "examples" / "scenes"
# name, scene file, whether it is real data (skipped with a message when absent)
CATALOGUE = [
    ("blobs-in-shell-256", "blobs-in-shell-256.json", False),
    ("blobs-in-shell-512", "blobs-in-shell-512.json", False),
    ("empty-256", "empty-256.json", False),
    ("ct-head-skin", "ct-head-skin.json", True),
    ("mri-head-translucent", "mri-head-translucent.json", True),
]
PAIRS = [("discrete", "nearest"), ("continuous", "linear")]
COLUMNS = ["scene", "dims", "image", "pair", "vtk_seconds", "vp_seconds", "plain_seconds",
           "vp_over_vtk", "vtk_threads", "vp_threads", "samples", "vp_computed_samples", "vtk_rmse", "vtk_psnr_db",
           "vp_rmse", "vp_psnr_db", "vp_vs_vtk_rmse", "reference_step", "early_termination",
           "vp_et_seconds", "vp_et_rmse"]


def log(text):
    print(text, file=sys.stderr, flush=True)


class Revolver:
    def __init__(self, exe):
        self.exe = str(exe)
        help_text = self.run("bench", "frame", "--help")
        self.bench_flags = [f for f in ("--json", "--threads", "--early-termination")
                            if f in help_text]

    def run(self, *args):
        done = subprocess.run([self.exe, *map(str, args)], capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"revolver {' '.join(map(str, args))}: {done.stderr.strip()}")
        return done.stdout

    def bench(self, scene, model, runs, threads, extra=()):
        args = ["bench", "frame", scene, "--model", model, "--runs", runs, *extra]
        if "--json" in self.bench_flags:
            args.append("--json")
        if "--threads" in self.bench_flags:
            args += ["--threads", threads]
        out = self.run(*args)
        d = json.loads(out[out.index("{"):])  # one JSON object, either version of the output
        vp = d.get("vp_seconds", d.get("vp_median_seconds"))
        plain = d.get("plain_seconds", d.get("plain_median_seconds"))
        return {"vp": vp, "plain": plain,
                "threads": d.get("threads", 1), "samples": d.get("samples"),
                # the samples the simulator computed, where it skips what cannot change the image
                "computed": d.get("computed_samples", ""),
                "same": d.get("same_image"),
                # every timed frame, to pool over rounds (older builds: the median alone)
                "vp_runs": d.get("vp_runs_seconds") or [vp],
                "plain_runs": d.get("plain_runs_seconds") or [plain]}

    def rmse(self, a, b):
        return json.loads(self.run("compare", a, b))["overall"]["rmse"]


def bench_scene_file(name, path, work):
    """The scene as benchmarked: depth-gradient shading (which neither VTK here nor the reference
    renderer has) turned off, and the volume's path made absolute, in a copy under `work`."""
    scene = json.loads(path.read_text())
    shading = scene.get("shading", {})
    volume = scene["volume"]
    if "file" in volume:
        volume["file"] = str((path.parent / volume["file"]).resolve())
        if not os.path.exists(volume["file"]):
            return None
    if shading.get("depth_gradient"):
        scene["shading"] = {"depth_gradient": False}
        scene["name"] = scene.get("name", name) + " (unshaded)"
    out = work / f"{name}.json"
    out.write_text(json.dumps(scene, indent=2))
    return out


def reference(rv, scene, model, step, setup_path, volume_path, cache):
    """The reference image, cached under the hash of what determines it: the driver's settings,
    the volume, the model, the step and the reference renderer's sources."""
    h = hashlib.sha256()
    for p in [setup_path, volume_path, *sorted((ROOT / "model" / "reference").glob("*"))]:
        h.update(pathlib.Path(p).read_bytes())
    h.update(f"{model} {step}".encode())
    path = cache / f"{h.hexdigest()[:24]}.exr"
    if not path.exists():
        t = time.perf_counter()
        rv.run("reference", scene, "--model", model, "--step", step, "-o", path,
               "--png", path.with_suffix(".png"))
        log(f"    reference ({model}, step {step}): {time.perf_counter() - t:.1f} s")
    return path


def measure(rv, name, scene, args, work):
    setup_path, volume_path = work / f"{name}.setup.json", work / f"{name}.nrrd"
    rv.run("export", scene, "--volume", volume_path, "--setup", setup_path)
    setup = json.loads(setup_path.read_text())
    voxels, _ = vtk_render.read_nrrd(volume_path)
    cam = setup["camera"]
    rows = []
    for model, interpolation in PAIRS:
        stem = work / f"{name}-{model}"
        log(f"  {name}: VP {model} against VTK {interpolation}")
        vtk_scene = vtk_render.VtkScene(setup, voxels, interpolation, args.threads)
        # Rounds of VTK's frames and the VP's, alternating, each median over every frame of its
        # rounds: a burst of load on the shared machine falls on both alike.
        vtk_times, vp_times, plain_times = [], [], []
        for r in range(args.rounds):
            vtk_times += vtk_scene.time_frames(args.warmup if r == 0 else 0, args.runs)
            vp = rv.bench(scene, model, args.runs, args.threads)
            vp_times += vp["vp_runs"]
            plain_times += vp["plain_runs"]
        vtk_s = vtk_render.median(vtk_times)
        vp["vp"], vp["plain"] = vtk_render.median(vp_times), vtk_render.median(plain_times)
        image = vtk_scene.image()
        vtk_render.write_exr(f"{stem}-vtk.exr", image)
        vtk_render.write_png(f"{stem}-vtk.png", image)
        del vtk_scene
        rv.run("render", scene, "--model", model, "-o", f"{stem}-vp.exr", "--png", f"{stem}-vp.png")
        ref = reference(rv, scene, model, args.step, setup_path, volume_path, work / "references")
        # Early termination (an opt-in approximation of the simulator, not the machine's):
        # its time and error beside the exact frame's.
        et = {"seconds": "", "rmse": ""}
        if "--early-termination" in rv.bench_flags:
            flag = ["--early-termination", str(args.early_termination)]
            et_times = []
            for _ in range(args.rounds):  # rounds too, as the exact frame beside it
                et_times += rv.bench(scene, model, args.runs, args.threads, flag)["vp_runs"]
            rv.run("render", scene, "--model", model, *flag, "-o", f"{stem}-vp-et.exr")
            et = {"seconds": f"{vtk_render.median(et_times):.4f}",
                  "rmse": f"{rv.rmse(ref, f'{stem}-vp-et.exr'):.5f}"}
        shutil.copyfile(ref.with_suffix(".png"), f"{stem}-ref.png")
        vtk_e, vp_e = rv.rmse(ref, f"{stem}-vtk.exr"), rv.rmse(ref, f"{stem}-vp.exr")
        rows.append({
            "scene": name, "dims": "x".join(map(str, setup["volume"]["dims"])),
            "image": f"{cam['width']}x{cam['height']}", "pair": f"{model}/{interpolation}",
            "vtk_seconds": f"{vtk_s:.4f}", "vp_seconds": f"{vp['vp']:.4f}",
            "plain_seconds": f"{vp['plain']:.4f}", "vp_over_vtk": f"{vp['vp'] / vtk_s:.2f}",
            "vtk_threads": args.threads, "vp_threads": vp["threads"], "samples": vp["samples"],
            "vp_computed_samples": vp["computed"],
            "vtk_rmse": f"{vtk_e:.5f}", "vtk_psnr_db": f"{vtk_render.psnr(vtk_e):.2f}",
            "vp_rmse": f"{vp_e:.5f}", "vp_psnr_db": f"{vtk_render.psnr(vp_e):.2f}",
            "vp_vs_vtk_rmse": f"{rv.rmse(f'{stem}-vp.exr', f'{stem}-vtk.exr'):.5f}",
            "reference_step": args.step,
            "early_termination": args.early_termination, "vp_et_seconds": et["seconds"],
            "vp_et_rmse": et["rmse"],
        })
        if vp["same"] is False:
            log(f"  warning: {name} {model}: the VP and the plain renderer disagree")
    return rows


def table(rows):
    head = ["scene", "pair", "VTK s/frame", "VP s/frame", "VP/VTK", "VTK RMSE (PSNR)",
            "VP RMSE (PSNR)", "VP vs VTK RMSE", "VP early-term. s (RMSE)"]
    lines = [[r["scene"], r["pair"], r["vtk_seconds"], r["vp_seconds"], r["vp_over_vtk"],
              f"{r['vtk_rmse']} ({r['vtk_psnr_db']} dB)", f"{r['vp_rmse']} ({r['vp_psnr_db']} dB)",
              r["vp_vs_vtk_rmse"], f"{r['vp_et_seconds']} ({r['vp_et_rmse']})"] for r in rows]
    widths = [max(len(str(x)) for x in col) for col in zip(head, *lines)]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    return "\n".join([fmt.format(*head), fmt.format(*("-" * w for w in widths))]
                     + [fmt.format(*map(str, line)) for line in lines])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--revolver", default=str(ROOT / "build" / "host" / "revolver"))
    p.add_argument("--work", default=str(ROOT / "build" / "bench-vtk"))
    p.add_argument("--csv", default=str(ROOT / "docs" / "perf-vs-vtk.csv"))
    p.add_argument("--scenes", nargs="*", help="a subset, by name: " +
                   ", ".join(n for n, _, _ in CATALOGUE))
    p.add_argument("--runs", type=int, default=5, help="timed frames per renderer (median)")
    p.add_argument("--warmup", type=int, default=2, help="VTK frames before timing")
    p.add_argument("--rounds", type=int, default=3,
                   help="alternating rounds of VTK's and the VP's timed frames (medians over all)")
    p.add_argument("--early-termination", type=float, default=0.01,
                   help="the VP's early-termination threshold for the figures beside the exact ones")
    p.add_argument("--threads", type=int, default=2, help="VTK's threads (and the VP's if it has them)")
    p.add_argument("--step", type=float, default=0.25, help="the reference's step in voxels")
    args = p.parse_args()
    for name in ("runs", "rounds"):
        if getattr(args, name) < 1:
            p.error(f"--{name} must be at least 1")
    work = pathlib.Path(args.work)
    (work / "references").mkdir(parents=True, exist_ok=True)
    rv = Revolver(args.revolver)
    known = {n for n, _, _ in CATALOGUE}
    for n in args.scenes or []:
        if n not in known:
            p.error(f"unknown scene {n}; one of {', '.join(sorted(known))}")
    start, rows, skipped = time.perf_counter(), [], []
    for name, file, real in CATALOGUE:
        if args.scenes and name not in args.scenes:
            continue
        scene = bench_scene_file(name, SCENES / file, work)
        if scene is None:
            skipped.append(name)
            log(f"{name}: skipped, its data is absent (scripts/get-real-data.sh installs it)")
            continue
        log(f"{name}:")
        rows += measure(rv, name, scene, args, work)
    # A run of some scenes replaces their lines and keeps the others'.
    measured = {r["scene"] for r in rows}
    kept = []
    if args.scenes and os.path.exists(args.csv):
        with open(args.csv, newline="") as f:
            kept = [r for r in csv.DictReader(f) if r["scene"] not in measured]
    order = [n for n, _, _ in CATALOGUE]
    pairs = [f"{m}/{i}" for m, i in PAIRS]
    every = sorted(kept + rows, key=lambda r: (order.index(r["scene"]), pairs.index(r["pair"])))
    with open(args.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(every)
    log(f"done in {time.perf_counter() - start:.0f} s; {args.csv}")
    print(table(rows))
    if skipped:
        print("skipped (no data): " + ", ".join(skipped))
    return 0 if rows or skipped else 1


if __name__ == "__main__":
    sys.exit(main())
