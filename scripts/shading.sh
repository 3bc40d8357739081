#!/usr/bin/env bash
# The two shadings side by side (docs/results.md, "Gradient shading"): the shaded ball, the MRI
# head and the CT head, each with the paper's depth-gradient shading and with the gradient
# (Phong) what-if, 256 x 256, into docs/images/shading-<scene>-<shading>.png; the simulated
# frame time, the cycles per ray, the simulator's wall time and (gradient shading) the error
# against the reference that shades the same way into docs/shading.csv.
# Needs a build (scripts/run-main.sh) and the real volumes (scripts/get-real-data.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
rv=./build/host/revolver
[ -x "$rv" ] || { echo "shading: build first (scripts/run-main.sh)" >&2; exit 1; }
[ -f out/data/cranium.nhdr ] || { echo "shading: run scripts/get-real-data.sh first" >&2; exit 1; }
work=build/shading
mkdir -p "$work" docs/images
csv="$work/shading.csv"
echo "scene,shading,simulated_ms,cycles_per_ray,render_wall_s,rmse_vs_reference" > "$csv"
for scene in ball-shaded mri-head ct-head-skin; do
    for shading in depth gradient; do
        name="${scene%-shaded}"
        json="$work/$name-$shading.json"
        python3 - "$scene" "$shading" "$json" <<'PY'
import json, os, sys
scene, shading, out = sys.argv[1:4]
s = json.load(open(f"host/examples/scenes/{scene}.json"))
terms = {"ambient": 0.25, "diffuse": 0.75}
s["shading"] = {"depth_gradient": True, **terms} if shading == "depth" else \
    {"gradient": True, **terms, "specular": 0.25, "shininess": 24}
s["name"] = f"{scene}, {shading} shading"
f = s["volume"].get("file")
if f and not os.path.isabs(f):
    s["volume"]["file"] = os.path.abspath(os.path.join("host/examples/scenes", f))
json.dump(s, open(out, "w"))
PY
        "$rv" render "$json" --size 256 -o "$work/$name-$shading.exr" \
            --png "docs/images/shading-$name-$shading.png" --report "$work/$name-$shading.report.json" --quiet
        rmse=-
        if [ "$shading" = gradient ]; then
            "$rv" reference "$json" --size 256 -o "$work/$name-reference.exr" > /dev/null
            rmse=$("$rv" compare "$work/$name-$shading.exr" "$work/$name-reference.exr" |
                python3 -c 'import json,sys; print("%.5f" % json.load(sys.stdin)["overall"]["rmse"])')
        fi
        python3 - "$work/$name-$shading.report.json" "$name" "$shading" "$rmse" >> "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
g = r["gradient_shading"]
cycles = g["cycles_per_ray"] if g else (r["rays"] + r["vmu"]["stall_cycles"]) / r["rays"]
print(f"{sys.argv[2]},{sys.argv[3]},{r['simulated_ns'] / 1e6:.2f},{cycles:.2f},"
      f"{r['render_wall_seconds']:.2f},{sys.argv[4]}")
PY
        echo "shading-$name-$shading.png"
    done
done
cp "$csv" docs/shading.csv
cat docs/shading.csv
