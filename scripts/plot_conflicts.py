#!/usr/bin/python3
"""Plot docs/bank-conflicts.csv (from `revolver bench conflicts`): simulated frame time against
view angle, one panel per volume size x sweep, one line per memory organisation x sampling.
Also prints a Markdown table of the frame times at a few angles."""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    sizes = sorted({int(r["size"]) for r in rows})
    sweeps = ["about-z", "oblique"]
    archs = [("triple", "principal-axis"), ("triple", "equal-step"), ("skewed", "principal-axis"),
             ("skewed", "equal-step"), ("slices", "principal-axis"), ("slices", "equal-step")]
    style = {"triple": "tab:green", "skewed": "tab:orange", "slices": "tab:purple"}
    series = defaultdict(list)
    for r in rows:
        key = (int(r["size"]), r["sweep"], r["memory"], r["sampling"])
        series[key].append((float(r["angle_deg"]), float(r["frame_ms"])))
    fig, axes = plt.subplots(len(sizes), 2, figsize=(11, 4.2 * len(sizes)), squeeze=False)
    for i, n in enumerate(sizes):
        for j, sweep in enumerate(sweeps):
            ax = axes[i][j]
            for memory, sampling in archs:
                pts = sorted(series.get((n, sweep, memory, sampling), []))
                if not pts:
                    continue
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=style[memory],
                        linestyle="-" if sampling == "principal-axis" else "--", marker="o",
                        markersize=3, label=f"{memory}, {sampling}",
                        linewidth=2.2 if memory == "triple" else 1.4,
                        zorder=3 if memory == "triple" else 2)
            values = [v for (nn, sw, _, _), pts in series.items() if nn == n and sw == sweep
                      for _, v in pts]
            # Log scale only where the times span more than a decade.
            if values and max(values) > 10 * min(values):
                ax.set_yscale("log")
            ax.set_xlabel("view angle (degrees)")
            ax.set_ylabel("simulated frame time (ms)")
            title = ("eye in the xy plane, from +x to -y" if sweep == "about-z"
                     else "eye 30 deg above the xy plane, from +x to +y")
            ax.set_title(f"{n}^3 volume: {title}", fontsize=10)
            ax.yaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
            ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
            ax.set_xticks(range(0, 91, 15))
            ax.grid(True, which="both", alpha=0.3)
            if i == 0 and j == 0:
                ax.legend(fontsize=8)
    fig.suptitle("ReVolver model: simulated frame time, 512 x 512 rays, discrete model, 160 ns DRAM")
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)
    # The table: frame time (ms) and conflicts per ray at a few angles.
    angles = [0.0, 15.0, 30.0, 45.0, 60.0, 90.0]
    by = {(int(r["size"]), r["sweep"], r["memory"], r["sampling"], float(r["angle_deg"])): r
          for r in rows}
    print("| size | sweep | memory | sampling | " +
          " | ".join(f"{a:.0f} deg" for a in angles) + " |")
    print("|---|---|---|---|" + "---|" * len(angles))
    for n in sizes:
        for sweep in sweeps:
            for memory, sampling in archs:
                cells = []
                for a in angles:
                    r = by.get((n, sweep, memory, sampling, a))
                    cells.append(f"{float(r['frame_ms']):.1f} ms ({float(r['conflicts_per_ray']):.1f})"
                                 if r else "")
                print(f"| {n}^3 | {sweep} | {memory} | {sampling} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
