#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the main job: the built-in default
# scene through the virtual platform (out/default.exr, out/default.png, out/report.json). Then
# the pictures docs/ shows (out/images: both models x both projections, and a shaded scene).
# The Python package goes into build/venv-python (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash scripts/ensure-python-venv.sh # before the build: it finds pybind11 there
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
bash scripts/install-python-package.sh
mkdir -p out
./build/host/revolver render -o out/default.exr --png out/default.png --report out/report.json
bash scripts/gallery.sh out/images
