#!/usr/bin/python3
"""Plots docs/perf-vs-vtk.csv (scripts/bench_vtk.py): time per frame and error against the
reference for VTK and the virtual platform, per scene and pair; the three images of the 256^3
blobs scene side by side (reference, VP, VTK) for each pair; and the Markdown table, written into
docs/results.md between its perf-vs-vtk markers.
Usage: plot_vs_vtk.py CSV WORK_DIR IMAGE_DIR RESULTS_MD"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BEGIN, END = "<!-- perf-vs-vtk:begin -->", "<!-- perf-vs-vtk:end -->"


def bars(rows, png):
    labels = [f'{r["scene"]}\n{r["pair"]}' for r in rows]
    x = range(len(rows))
    fig, axes = plt.subplots(1, 2, figsize=(14, 5.2))
    for ax, (key_vtk, key_vp, title, log) in zip(axes, [
            ("vtk_seconds", "vp_seconds", "wall time per frame (s), median", True),
            ("vtk_rmse", "vp_rmse", "RMSE against the reference (RGBA)", False)]):
        ax.bar([i - 0.2 for i in x], [float(r[key_vtk]) for r in rows], 0.4, label="VTK fixed-point ray cast")
        ax.bar([i + 0.2 for i in x], [float(r[key_vp]) for r in rows], 0.4, label="ReVolver VP")
        ax.set_xticks(list(x))
        ax.set_xticklabels(labels, rotation=60, ha="right", fontsize=8)
        ax.set_title(title)
        if log:
            ax.set_yscale("log")
        ax.grid(axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=90)


def views(work, png, scene="blobs-in-shell-256"):
    pairs = [("discrete", "nearest"), ("continuous", "linear")]
    paths = [[os.path.join(work, f"{scene}-{m}-{k}.png") for k in ("ref", "vp", "vtk")] for m, _ in pairs]
    if not all(os.path.exists(p) for row in paths for p in row):
        return False
    fig, axes = plt.subplots(2, 3, figsize=(12, 8.4))
    for i, (model, interpolation) in enumerate(pairs):
        titles = [f"reference ({model})", f"VP, {model}", f"VTK, {interpolation}"]
        for j in range(3):
            axes[i][j].imshow(plt.imread(paths[i][j]))
            axes[i][j].set_title(titles[j], fontsize=10)
            axes[i][j].axis("off")
    fig.tight_layout()
    fig.savefig(png, dpi=72)
    return True


def error(rmse, psnr):
    return "0 (identical)" if float(rmse) == 0 else f"{float(rmse):.4f} ({float(psnr):.1f} dB)"


def early(r):
    """The VP's frame with early termination (an approximation), where the run measured it."""
    if not r.get("vp_et_seconds"):
        return "-"
    return f'{float(r["vp_et_seconds"]):.3f} ({float(r["vp_et_rmse"]):.4f}) at {r["early_termination"]}'


def markdown(rows):
    out = ["| scene | volume | pair (VP model / VTK interpolation) | VTK s/frame | VP s/frame | VP / VTK | "
           "VTK RMSE (PSNR) | VP RMSE (PSNR) | VP vs VTK RMSE | VP threads | "
           "VP, early termination: s/frame (RMSE) |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f'| {r["scene"]} | {r["dims"]} | {r["pair"]} | {float(r["vtk_seconds"]):.3f} | '
                   f'{float(r["vp_seconds"]):.3f} | {float(r["vp_over_vtk"]):.2f} | '
                   f'{error(r["vtk_rmse"], r["vtk_psnr_db"])} | {error(r["vp_rmse"], r["vp_psnr_db"])} | '
                   f'{float(r["vp_vs_vtk_rmse"]):.4f} | {r["vp_threads"]} | {early(r)} |')
    return "\n".join(out)


def main(csv_path, work, image_dir, results_md):
    rows = list(csv.DictReader(open(csv_path)))
    if not rows:
        print("plot_vs_vtk: no rows", file=sys.stderr)
        return 1
    bars(rows, os.path.join(image_dir, "perf-vs-vtk.png"))
    views(work, os.path.join(image_dir, "perf-vs-vtk-views.png"))
    text = open(results_md).read()
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1]
        open(results_md, "w").write(f"{head}{BEGIN}\n{markdown(rows)}\n{END}{tail}")
    else:
        print(f"plot_vs_vtk: no {BEGIN} in {results_md}; the table:\n{markdown(rows)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
