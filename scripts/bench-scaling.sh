#!/usr/bin/env bash
# Scaling of the simulator (docs/results.md, "Simulation speed: scaling"): the blobs-in-shell
# phantom (sparse) and the all-zero volume (empty) at 64^3 .. 512^3, a 512 x 512 perspective
# frame, on 1 and 2 threads: the frame's wall time (the median of `bench frame --runs 3`), the
# computed share of the samples, and the peak memory of a whole `render` (GNU time's maximum
# resident set). Prints a Markdown table; then the empty 256^3 frame against the sparse one, the
# two scenes alternating in 5 rounds of 5 frames (the issue's 5 % target), on 1 and 2 threads.
# Needs a build (scripts/run-main.sh); about 3 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
rv=./build/host/revolver
[ -x "$rv" ] || { echo "bench-scaling: build first (scripts/run-main.sh)" >&2; exit 1; }
work=build/bench-scaling
mkdir -p "$work"
echo "| volume | side | threads | frame (s) | computed / hardware samples | peak memory (MiB) |"
echo "|---|---|---|---|---|---|"
for phantom in blobs-in-shell empty; do
    for n in 64 128 256 512; do
        scene="$work/$phantom-$n.json"
        # The 256^3 scene scaled: its LUT, its camera at the same angle and distance per side.
        python3 - "$phantom" "$n" "$scene" <<'PY'
import json, sys
phantom, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
s = json.load(open("host/examples/scenes/blobs-in-shell-256.json"))
s["name"] = f"{phantom} {n}^3"
s["volume"] = {"phantom": phantom, "dims": [n, n, n]}
cam = s["camera"]
f = n / 256.0
cam["eye"] = [e * f for e in cam["eye"]]
cam["center"] = [c * f for c in cam["center"]]
json.dump(s, open(out, "w"))
PY
        for threads in 1 2; do
            bench=$("$rv" bench frame "$scene" --runs 3 --threads "$threads" --json)
            rss_kib=$( { /usr/bin/time -f "%M" "$rv" render "$scene" --threads "$threads" \
                -o "$work/out.exr" > /dev/null; } 2>&1 | tail -1)
            python3 - "$phantom" "$n" "$threads" "$rss_kib" "$bench" <<'PY'
import json, sys
phantom, n, threads, rss, bench = sys.argv[1:6]
d = json.loads(bench)
share = d["computed_samples"] / d["samples"] if d["samples"] else 0
print(f"| {phantom} | {n}^3 | {threads} | {d['vp_seconds']:.3f} | "
      f"{d['computed_samples'] / 1e6:.2f} M / {d['samples'] / 1e6:.2f} M ({100 * share:.0f} %) | "
      f"{int(rss) / 1024:.0f} |")
PY
        done
    done
done
# The empty frame against the sparse one, measured in one run: alternating, so that a change in
# the machine's load affects both alike; the ratio of the medians of the rounds' medians.
echo
echo "| threads | empty 256^3 (s) | sparse 256^3 (s) | empty / sparse | rounds |"
echo "|---|---|---|---|---|"
for threads in 1 2; do
    for _ in 1 2 3 4 5; do
        for phantom in empty blobs-in-shell; do
            json=$("$rv" bench frame "$work/$phantom-256.json" --runs 5 --threads "$threads" --json)
            printf '%s %s\n' "$phantom" "$(tr -d '\n' <<< "$json")"
        done
    done | python3 -c '
import json, statistics, sys
times = {"empty": [], "blobs-in-shell": []}
for line in sys.stdin:
    name, _, text = line.strip().partition(" ")
    times[name].append(json.loads(text)["vp_seconds"])
e, s = times["empty"], times["blobs-in-shell"]
rounds = " ".join(f"{100 * a / b:.1f} %" for a, b in zip(e, s))
print(f"| {sys.argv[1]} | {statistics.median(e):.4f} | {statistics.median(s):.3f} | "
      f"{100 * statistics.median(e) / statistics.median(s):.1f} % | {rounds} |")
' "$threads"
done
