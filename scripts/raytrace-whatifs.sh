#!/usr/bin/env bash
# Ray tracing's what-ifs side by side (docs/results.md, "Ray-tracing what-ifs"): the glass shell
# in front of blobs and (after scripts/get-real-data.sh) the glass-skin CT head, each with the
# paper's normals (4 parallel rays), the gradient normals, and the gradient normals with 2 x 2
# rays a pixel, into docs/images/rt-<scene>-<variant>.png; the rays, the stall cycles of the
# gradient's reads, the simulated frame time and the simulator's wall time into
# docs/raytrace-whatifs.csv. Needs a build (scripts/run-main.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
rv=./build/host/revolver
[ -x "$rv" ] || { echo "raytrace-whatifs: build first (scripts/run-main.sh)" >&2; exit 1; }
work=build/raytrace-whatifs
mkdir -p "$work" docs/images
csv="$work/raytrace-whatifs.csv"
echo "scene,normals,supersample,rays,rays_per_pixel,stall_cycles,simulated_ms,render_wall_s" > "$csv"
scenes=(glass-shell-raytrace)
if [ -f out/data/cranium.nhdr ]; then
    scenes+=(ct-head-glass)
else
    echo "raytrace-whatifs: no CT head (scripts/get-real-data.sh): the glass shell only" >&2
fi
for scene in "${scenes[@]}"; do
    for variant in paper gradient gradient-2x2; do
        case "$variant" in
        paper) args=(--normals parallel-rays) ;;
        gradient) args=(--normals gradient) ;;
        gradient-2x2) args=(--normals gradient --supersample 2) ;;
        esac
        name="rt-$scene-$variant"
        "$rv" render "host/examples/scenes/$scene.json" "${args[@]}" -o "$work/$name.exr" \
            --png "docs/images/$name.png" --report "$work/$name.json" > /dev/null
        python3 - "$work/$name.json" "$scene" >> "$csv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["raytrace"]
print(f'{sys.argv[2]},{t["normals"]},{t["supersample"]},{r["rays"]},{t["rays_per_pixel"]:.3f},'
      f'{r["vmu"]["stall_cycles"]},{r["simulated_ns"] / 1e6:.2f},{r["render_wall_seconds"]:.2f}')
PY
        echo "$name: $(tail -1 "$csv")"
    done
done
cp "$csv" docs/raytrace-whatifs.csv
echo "docs/raytrace-whatifs.csv"
