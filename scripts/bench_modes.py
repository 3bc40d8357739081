#!/usr/bin/env python3
"""The virtual platform against the plain renderer in every datapath, in one run
(docs/results.md, "Speed: the virtual platform against the plain renderer").

The default scene (revolver default-scene) with its datapath changed, and the ray-traced glass
ball; `bench frame --runs N` on each thread count, in rounds over every mode, each mode's medians
over all its frames (VP and plain interleaved within a call, the modes within a round), so that
a change in the machine's load affects all alike. Prints a Markdown table: VP and plain medians
(wall time), their ratio, the frame against the float frame of the same model (the cost of the
correction and of fixed point) and the computed share of the samples. Every frame must give the
same image through both renderers (bench frame fails otherwise).

Usage: scripts/bench_modes.py [--runs N] [--rounds R] [--threads 1,2] [--revolver PATH]
"""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def modes(default):
    """(name, scene, baseline name) for every datapath the table shows."""
    def variant(**datapath):
        s = json.loads(json.dumps(default))
        model = datapath.pop("model", None)
        if model:
            s["model"] = model
        extra = datapath.pop("extra", {})
        s.setdefault("datapath", {}).update(datapath)
        s.update(extra)
        return s

    cut = {"cut_planes": [{"point": [128, 128, 128], "normal": [1, 0.3, 0]}]}
    section = {"cross_section": {"point": [128, 128, 128], "normal": [0.2, 1, 0.1],
                                 "over_volume": True}}
    shading = {"shading": {"depth_gradient": True}}
    out = [
        ("discrete", variant(model="discrete"), None),
        ("continuous", variant(model="continuous"), None),
        ("continuous, corrected", variant(model="continuous", opacity_correction=True),
         "continuous"),
        ("discrete, corrected", variant(model="discrete", opacity_correction=True), "discrete"),
    ]
    for bits in (16, 12, 8):
        out.append((f"corrected, fixed{bits}",
                    variant(model="continuous", opacity_correction=True, precision=f"fixed{bits}"),
                    "continuous, corrected"))
    out += [
        ("continuous, shading", variant(model="continuous", extra=shading), "continuous"),
        ("continuous, cut plane", variant(model="continuous", extra=cut), None),
        ("continuous, section over", variant(model="continuous", extra=section), None),
    ]
    glass = json.loads((ROOT / "host/examples/scenes/glass-ball-raytrace.json").read_text())
    out.append(("ray tracing (glass ball)", glass, None))
    return out


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def bench(revolver, scene_path, runs, threads):
    cmd = [revolver, "bench", "frame", str(scene_path), "--runs", str(runs), "--threads",
           str(threads), "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"bench_modes: {' '.join(cmd)} failed:\n{r.stderr}")
    return json.loads(r.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=3, help="frames per bench frame call")
    ap.add_argument("--rounds", type=int, default=3, help="rounds over every mode")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--revolver", default=str(ROOT / "build/host/revolver"))
    a = ap.parse_args()
    if a.runs < 1 or a.rounds < 1:
        sys.exit("bench_modes: --runs and --rounds must be at least 1")
    threads = [int(t) for t in a.threads.split(",")]
    work = ROOT / "build/bench-modes"
    work.mkdir(parents=True, exist_ok=True)
    default = json.loads(subprocess.run([a.revolver, "default-scene"], capture_output=True,
                                        text=True, check=True).stdout)
    print("| datapath | threads | VP (s) | plain (s) | VP / plain | against its float frame "
          "| computed / hardware samples |")
    print("|---|---|---|---|---|---|---|")
    scenes = []
    for name, scene, base in modes(default):
        path = work / (name.replace(" ", "-").replace(",", "").replace("(", "")
                       .replace(")", "") + ".json")
        path.write_text(json.dumps(scene))
        scenes.append((name, path, base))
    for t in threads:
        # Rounds over every mode, each mode's frames pooled over the rounds: a burst of load on
        # the shared machine spreads over the modes instead of falling on one.
        runs = {name: {"vp": [], "plain": []} for name, _, _ in scenes}
        last = {}
        for _ in range(a.rounds):
            for name, path, _ in scenes:
                r = bench(a.revolver, path, a.runs, t)
                runs[name]["vp"] += r["vp_runs_seconds"]
                runs[name]["plain"] += r["plain_runs_seconds"]
                last[name] = r
        vp = {name: median(runs[name]["vp"]) for name in runs}
        for name, _, base in scenes:
            r = last[name]
            plain = median(runs[name]["plain"])
            against = f"{vp[name] / vp[base]:.2f}" if base else ""
            share = r["computed_samples"] / max(1, r["samples"])
            print(f"| {name} | {r['threads']} | {vp[name]:.3f} | {plain:.3f} "
                  f"| {vp[name] / plain:.2f} | {against} | {r['computed_samples'] / 1e6:.1f} M / "
                  f"{r['samples'] / 1e6:.1f} M ({100 * share:.0f} %) |", flush=True)

if __name__ == "__main__":
    main()
