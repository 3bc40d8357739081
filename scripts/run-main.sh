#!/usr/bin/env bash
# README command 1: install what is missing, build, run the main job on the virtual platform.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
mkdir -p out
./build/host/revolver upload --report out/report.json --trace out/trace.json
