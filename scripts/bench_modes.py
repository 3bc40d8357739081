#!/usr/bin/env python3
"""The virtual platform against the plain renderer in every datapath, in one run
(docs/results.md, "Speed: the virtual platform against the plain renderer").

The default scene (revolver default-scene) with its datapath changed, and the ray-traced glass
ball; `bench frame --runs N` on each thread count, interleaved per mode so that a change in the
machine's load affects the modes of one row alike. Prints a Markdown table: VP and plain medians
(wall time), their ratio, the frame against the float frame of the same model (the cost of the
correction and of fixed point) and the computed share of the samples. Every frame must give the
same image through both renderers (bench frame fails otherwise).

Usage: scripts/bench_modes.py [--runs N] [--threads 1,2] [--revolver PATH]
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


def bench(revolver, scene_path, runs, threads):
    cmd = [revolver, "bench", "frame", str(scene_path), "--runs", str(runs), "--threads",
           str(threads), "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"bench_modes: {' '.join(cmd)} failed:\n{r.stderr}")
    return json.loads(r.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--revolver", default=str(ROOT / "build/host/revolver"))
    a = ap.parse_args()
    if a.runs < 1:
        sys.exit("bench_modes: --runs must be at least 1")
    threads = [int(t) for t in a.threads.split(",")]
    work = ROOT / "build/bench-modes"
    work.mkdir(parents=True, exist_ok=True)
    default = json.loads(subprocess.run([a.revolver, "default-scene"], capture_output=True,
                                        text=True, check=True).stdout)
    print("| datapath | threads | VP (s) | plain (s) | VP / plain | against its float frame "
          "| computed / hardware samples |")
    print("|---|---|---|---|---|---|---|")
    for t in threads:
        results = {}
        for name, scene, base in modes(default):
            path = work / (name.replace(" ", "-").replace(",", "").replace("(", "")
                           .replace(")", "") + ".json")
            path.write_text(json.dumps(scene))
            r = bench(a.revolver, path, a.runs, t)
            results[name] = r
            ratio = r["vp_seconds"] / r["plain_seconds"]
            against = ""
            if base:
                against = f"{r['vp_seconds'] / results[base]['vp_seconds']:.2f}"
            share = r["computed_samples"] / max(1, r["samples"])
            print(f"| {name} | {r['threads']} | {r['vp_seconds']:.3f} | {r['plain_seconds']:.3f} "
                  f"| {ratio:.2f} | {against} | {r['computed_samples'] / 1e6:.1f} M / "
                  f"{r['samples'] / 1e6:.1f} M ({100 * share:.0f} %) |", flush=True)


if __name__ == "__main__":
    main()
