#!/usr/bin/python3
"""Plot docs/speed-vs-error.csv (from `revolver bench speed-vs-error`): error against the
reference (RMSE) against the simulated frame time and against the simulator's wall time, one
point per configuration, the Pareto front (no other point both faster and more accurate) marked.
Prints a Markdown table."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def pareto(points):
    """Indices of the points no other point beats in both time and error."""
    front = []
    for i, (t, e) in enumerate(points):
        if not any((t2 <= t and e2 <= e) and (t2 < t or e2 < e) for j, (t2, e2) in enumerate(points) if j != i):
            front.append(i)
    return front


def classification(r):
    return r.get("classification", "per-sample")  # CSVs before the column: per sample


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    scenes = sorted({(r["scene"], int(r["side"]), int(r["image"])) for r in rows})
    fig, axes = plt.subplots(len(scenes), 2, figsize=(12, 4.6 * len(scenes)), squeeze=False)
    markers = {"float": "o", "fixed16": "s", "fixed12": "^", "fixed8": "v"}
    colours = {("discrete", "0", "per-sample"): "tab:blue", ("discrete", "1", "per-sample"): "tab:cyan",
               ("continuous", "0", "per-sample"): "tab:red", ("continuous", "1", "per-sample"): "tab:orange",
               ("discrete", "0", "pre-integrated"): "tab:olive", ("discrete", "1", "pre-integrated"): "tab:green",
               ("continuous", "0", "pre-integrated"): "tab:purple",
               ("continuous", "1", "pre-integrated"): "tab:pink"}
    kinds = [k for k in ("per-sample", "pre-integrated") if any(classification(r) == k for r in rows)]
    for i, (scene, side, image) in enumerate(scenes):
        rs = [r for r in rows if (r["scene"], int(r["side"]), int(r["image"])) == (scene, side, image)]
        for j, (key, name) in enumerate([("simulated_ms", "simulated frame time (ms): the hardware's speed"),
                                         ("wall_seconds", "wall time (s): the simulator's speed")]):
            ax = axes[i][j]
            pts = [(float(r[key]), float(r["rmse"])) for r in rs]
            front = set(pareto(pts))
            for k, r in enumerate(rs):
                ax.scatter(pts[k][0], pts[k][1], marker=markers[r["precision"]],
                           color=colours[(r["model"], r["opacity_correction"], classification(r))], s=46,
                           edgecolors="black" if k in front else "none", linewidths=1.4, zorder=3)
            fp = sorted(pts[k] for k in front)
            ax.plot([p[0] for p in fp], [p[1] for p in fp], color="black", linewidth=0.8,
                    linestyle=":", zorder=2)
            ax.set_yscale("log")
            ax.set_xlabel(name)
            ax.set_ylabel("RMSE against the reference")
            ax.set_title(f"{scene}, {side}^3, {image} x {image} (black edge: Pareto front)", fontsize=10)
            ax.grid(True, which="both", alpha=0.3)
    # One legend for all panels, with plain markers (the black edge marks the Pareto front).
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], linestyle="none", marker=markers[p], color=colours[(m, c, k)],
                      label=f'{k}, {m}, {"corrected" if c == "1" else "uncorrected"}, {p}')
               for k in kinds for m in ("discrete", "continuous") for c in ("0", "1") for p in markers]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=7)
    fig.tight_layout(rect=(0, 0.045 * len(handles) / 4 / len(scenes) + 0.02, 1, 1))
    fig.savefig(png_path, dpi=90)
    print("| scene | volume, image | classification | model | opacity correction | precision | simulated frame | wall | RMSE | PSNR | max abs |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f'| {r["scene"]} | {r["side"]}^3, {r["image"]}^2 | {classification(r)} | {r["model"]} | '
              f'{"on" if r["opacity_correction"] == "1" else "off"} | '
              f'{r["precision"]} | {float(r["simulated_ms"]):.2f} ms | {float(r["wall_seconds"]):.2f} s | '
              f'{float(r["rmse"]):.5f} | {float(r["psnr_db"]):.1f} dB | {float(r["max_abs"]):.4f} |')


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
