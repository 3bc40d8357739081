#!/usr/bin/env bash
# Speed against error (docs/results.md): every datapath configuration of the machine (model x
# opacity correction x precision) on two scenes, against the reference renderer. Writes
# docs/speed-vs-error.csv and docs/images/speed-vs-error.png and prints the Markdown table.
# Needs a build (scripts/run-main.sh); a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    SUDO=""
    if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
    $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q python3-matplotlib
fi
# Two sizes: the volume and image size are a source of error too.
./build/host/revolver bench speed-vs-error --side 128 --image 256 --csv docs/speed-vs-error.csv "$@" > /dev/null
./build/host/revolver bench speed-vs-error --side 256 --image 512 --csv docs/speed-vs-error.csv --append "$@" > /dev/null
/usr/bin/python3 scripts/plot_speed_error.py docs/speed-vs-error.csv docs/images/speed-vs-error.png
