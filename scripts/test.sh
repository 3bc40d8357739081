#!/usr/bin/env bash
# README command 2: build and run every test (benchmarks excluded: they print figures).
# BUILD_DIR and CMAKE_ARGS select another build (the sanitizer pass of .ci/run uses them).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/deps.sh
build_dir=${BUILD_DIR:-build}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja ${CMAKE_ARGS:--DCMAKE_BUILD_TYPE=Release}
cmake --build "$build_dir"
ctest --test-dir "$build_dir" --output-on-failure -LE bench -j 2
