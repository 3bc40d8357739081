#!/usr/bin/env bash
# Fuzzing for as long as asked (docs/reliability.md): builds the libFuzzer harnesses (clang,
# ASan + UBSan, build-fuzz/), then runs each for SECONDS (default 60), two at a time, on a
# working corpus seeded from tests/fuzz/corpus/<harness> with its dictionary. Prints a table of
# executions per harness; a crash leaves its input in build-fuzz/artifacts/<harness>/ and makes
# the script exit 1 (fix it, then add the input to the corpus as crash-<what>).
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     e.g. scripts/fuzz.sh 600 fuzz_nrrd fuzz_scene
# FUZZ_RUNS=N also stops each harness after N executions (docs/reliability.md's figures:
# FUZZ_RUNS=1000000 scripts/fuzz.sh 3600).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
bash .ci/deps.sh fuzz
build=build-fuzz
if [[ ! -f $build/CMakeCache.txt ]]; then
    CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DREVOLVER_FUZZ=ON \
        -DCMAKE_BUILD_TYPE=Debug > /dev/null
fi
cmake --build "$build" --target fuzz_harnesses
harnesses=("$@")
if ((${#harnesses[@]} == 0)); then
    harnesses=(fuzz_nrrd fuzz_nifti fuzz_metaimage fuzz_raw fuzz_scene fuzz_exr fuzz_lut_import
        fuzz_dicom fuzz_driver fuzz_runner fuzz_viewer_api)
fi
run_one() {
    local h=$1 dict=tests/fuzz/dict/$1.dict
    local args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$build/artifacts/$h/")
    [[ -f $dict ]] && args+=(-dict="$dict")
    [[ -n ${FUZZ_RUNS:-} ]] && args+=(-runs="$FUZZ_RUNS")
    local asan=detect_leaks=1
    # The harnesses that run SystemC: no LeakSanitizer on its coroutine stacks.
    if [[ $h == fuzz_driver || $h == fuzz_runner || $h == fuzz_viewer_api ]]; then
        asan=detect_leaks=0:detect_stack_use_after_return=0
        args+=(-detect_leaks=0)
    fi
    mkdir -p "$build/corpus-work/$h" "$build/artifacts/$h"
    ASAN_OPTIONS=$asan "$build/tests/fuzz/$h" "${args[@]}" "$build/corpus-work/$h" \
        "tests/fuzz/corpus/$h" > "$build/$h.log" 2>&1 || true
}
for ((i = 0; i < ${#harnesses[@]}; i += 2)); do
    run_one "${harnesses[i]}" &
    if ((i + 1 < ${#harnesses[@]})); then run_one "${harnesses[i + 1]}" & fi
    wait
done
status=0
echo "| harness | seconds | executions | exec/s | coverage (edges) | crashes |"
echo "|---|---|---|---|---|---|"
for h in "${harnesses[@]}"; do
    log=$build/$h.log
    # (A harness that crashed before its first report has no coverage line: `|| true`.)
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 || true)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1 || true)
    cov=$( (grep -o 'cov: [0-9]*' "$log" || true) | tail -1 | cut -d' ' -f2)
    crashes=$(find "$build/artifacts/$h" -type f | wc -l)
    ((crashes == 0)) || status=1
    echo "| $h | $seconds | ${runs:-?} | ${rate:-?} | ${cov:-?} | $crashes |"
done
exit $status
