#!/usr/bin/env bash
# README command 2: build and run every test (benchmarks excluded: they print figures).
# BUILD_DIR and CMAKE_ARGS select another build (the sanitizer pass of .ci/run uses them).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
bash scripts/ensure-browser-venv.sh # the viewer's browser tests (tests/browser)
bash scripts/ensure-python-venv.sh  # the Python package: pybind11 for the build, its tests' modules
build_dir=${BUILD_DIR:-build}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja ${CMAKE_ARGS:--DCMAKE_BUILD_TYPE=Release}
cmake --build "$build_dir"
# CTEST_EXCLUDE: the labels left out (the sanitizer pass also leaves out the browser tests).
ctest --test-dir "$build_dir" --output-on-failure -LE "${CTEST_EXCLUDE:-bench}" -j 2
