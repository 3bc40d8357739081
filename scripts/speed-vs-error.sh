#!/usr/bin/env bash
# Speed against error (docs/results.md): every datapath configuration of the machine (classification
# x model x opacity correction x precision) on three phantom scenes at two sizes and the real scans'
# presets (after scripts/get-real-data.sh), against the reference renderer. Writes
# docs/speed-vs-error.csv, docs/images/speed-vs-error.png and the table docs/speed-vs-error.md.
# Needs a build (scripts/run-main.sh); a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-matplotlib.sh
# Two sizes: the volume and image size are a source of error too.
./build/host/revolver bench speed-vs-error --side 128 --image 256 --csv docs/speed-vs-error.csv "$@" > /dev/null
./build/host/revolver bench speed-vs-error --side 256 --image 512 --csv docs/speed-vs-error.csv --append "$@" > /dev/null
# The real scans' presets, when scripts/get-real-data.sh has fetched them (CI uses the phantoms).
if [ -f out/data/cranium.nhdr ]; then
    /usr/bin/python3 scripts/real_scan_scenes.py build/real-scans > /dev/null
    ./build/host/revolver bench speed-vs-error --only-scenes --scene build/real-scans/ct-head-skin.json \
        --scene build/real-scans/mri-head.json --csv docs/speed-vs-error.csv --append "$@" > /dev/null
else
    echo "speed-vs-error: no real scans (scripts/get-real-data.sh): the phantoms only" >&2
fi
{
    echo "# Speed against error: the full table"
    echo
    echo "Made by \`scripts/speed-vs-error.sh\` (see [results](results.md#speed-against-error)); data in"
    echo "[speed-vs-error.csv](speed-vs-error.csv). RMSE, PSNR and max abs over R, G, B, A against the"
    echo "reference of the continuous field (step 1/8 voxel); wall = the render call's wall time."
    echo
    /usr/bin/python3 scripts/plot_speed_error.py docs/speed-vs-error.csv docs/images/speed-vs-error.png
} > docs/speed-vs-error.md
