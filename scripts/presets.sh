#!/usr/bin/env bash
# The LUT presets' pictures (docs/scene-format.md, "LUT presets"): the CT presets on the CT head,
# the MR ones on the MRI head, the grey ramp on both (scripts/get-real-data.sh first), 256 x 256, into docs/images/preset-*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
rv=./build/host/revolver
[ -x "$rv" ] || { echo "presets: build first (scripts/run-main.sh)" >&2; exit 1; }
[ -f out/data/cranium.nhdr ] || { echo "presets: run scripts/get-real-data.sh first" >&2; exit 1; }
work=build/presets
mkdir -p "$work" docs/images
presets=$(python3 -c 'import re; print(" ".join(re.findall(r"\{\"([a-z-]+)\", (?:true|false),", open("host/revolver/lut_presets.cpp").read())))')
for head in ct-head-skin mri-head; do
    for preset in $presets; do
        # The CT presets are in HU: on the CT head; the MR ones on the MRI head; grey on both.
        case "$head:$preset" in ct-*:mr-* | mri-*:ct-*) continue ;; esac
        python3 - "$head" "$preset" "$work/$head-$preset.json" <<'PY'
import json, sys
head, preset, out = sys.argv[1:4]
s = json.load(open(f"host/examples/scenes/{head}.json"))
s["name"] = f"{head} {preset}"
s["lut"] = preset
# The scene file lives elsewhere now: its volume path made absolute.
import os
f = s["volume"]["file"]
if not os.path.isabs(f):
    s["volume"]["file"] = os.path.abspath(os.path.join("host/examples/scenes", f))
json.dump(s, open(out, "w"))
PY
        "$rv" render "$work/$head-$preset.json" --size 256 -o "$work/$head-$preset.exr" \
            --png "docs/images/preset-${head%%-head*}-$preset.png" --quiet
        echo "preset-${head%%-head*}-$preset.png"
    done
done
