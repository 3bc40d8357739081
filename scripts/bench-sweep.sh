#!/usr/bin/env bash
# The speed-vs-error sweep serial against Dask on this machine (docs/python.md, "Sweeps"): for
# both sizes of scripts/speed-vs-error.sh, the wall time of `revolver bench speed-vs-error` (one
# frame after another in one process, every core for each frame) and of `python -m
# revolver.sweep --preset speed-vs-error` on a LocalCluster of 2 workers x 1 thread (its startup
# included), measured in one run; then checks the two tables agree. Needs scripts/run-main.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
python=build/venv-python/bin/python
[ -x build/host/revolver ] && "$python" -c "import revolver" 2> /dev/null ||
    { echo "bench-sweep: build and install first (scripts/run-main.sh)" >&2; exit 1; }
out=build/bench-sweep
mkdir -p "$out"
echo "size,serial_cli_seconds,dask_2x1_seconds,dask_1x2_seconds"
for size in "128 256" "256 512"; do
    set -- $size
    t0=$EPOCHREALTIME
    ./build/host/revolver bench speed-vs-error --side "$1" --image "$2" > "$out/cli-$1.csv"
    t1=$EPOCHREALTIME
    "$python" -m revolver.sweep --preset speed-vs-error --side "$1" --image "$2" --workers 2 \
        --threads 1 --no-cache -o "$out/dask-$1.csv" 2> /dev/null
    t2=$EPOCHREALTIME
    "$python" -m revolver.sweep --preset speed-vs-error --side "$1" --image "$2" --workers 1 \
        --threads 2 --no-cache -o "$out/dask1-$1.csv" 2> /dev/null
    t3=$EPOCHREALTIME
    awk -v s="$1^3/$2" -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" \
        'BEGIN { printf "%s,%.1f,%.1f,%.1f\n", s, b - a, c - b, d - c }'
    # The same rows (the CLI's digits) in every column but the wall times.
    "$python" - "$out/cli-$1.csv" "$out/dask-$1.csv" "$out/dask1-$1.csv" <<'PY'
import sys
import pandas as pd
cli = pd.read_csv(sys.argv[1], dtype=str)
fmt = {"simulated_ms": "%.4f", "rmse": "%.6g", "psnr_db": "%.3f", "max_abs": "%.6g"}
for path in sys.argv[2:]:
    t = pd.read_csv(path)
    if len(t) != len(cli):
        sys.exit(f"bench-sweep: {path} has {len(t)} rows, the CLI {len(cli)}")
    for (_, a), (_, b) in zip(t.iterrows(), cli.iterrows()):
        mine = [a["scene"], a["model"], str(int(a["opacity_correction"])), a["precision"]]
        mine += [fmt[k] % a[k] for k in fmt]
        if mine != [b[k] for k in ("scene", "model", "opacity_correction", "precision", *fmt)]:
            sys.exit(f"bench-sweep: {path} differs from the CLI: {mine}")
PY
done
