#!/usr/bin/env bash
# Error on real scans (docs/results.md, "Error on real scans"): the CT and MRI heads
# (scripts/real_scan_scenes.py: unshaded, the CT windowed onto 8 bits) rendered by the reference
# and through the platform three ways: the paper's datapath (each sample classified on its own,
# no opacity correction), the corrected one (opacity correction), and the pre-integrated one
# (with the correction); each error against the reference as a false-colour image on one scale
# per scene, into docs/images/error-<scene>-<datapath>.png beside the reference's picture, and
# the figures into docs/real-scan-errors.csv. Needs a build and scripts/get-real-data.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
rv=./build/host/revolver
[ -x "$rv" ] || { echo "real-scan-errors: build first (scripts/run-main.sh)" >&2; exit 1; }
[ -f out/data/cranium.nhdr ] || { echo "real-scan-errors: run scripts/get-real-data.sh first" >&2; exit 1; }
work=build/real-scans
/usr/bin/python3 scripts/real_scan_scenes.py "$work" > /dev/null
csv="$work/real-scan-errors.csv"
echo "scene,datapath,rmse,psnr_db,max_abs,simulated_ms,render_wall_s" > "$csv"
for scene in ct-head-skin mri-head; do
    "$rv" reference "$work/$scene.json" -o "$work/$scene-reference.exr" \
        --png "docs/images/error-$scene-reference.png" > /dev/null
    for datapath in paper corrected pre-integrated; do
        /usr/bin/python3 - "$work/$scene.json" "$datapath" "$work/$scene-$datapath.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
d = s.setdefault("datapath", {})
d["opacity_correction"] = sys.argv[2] != "paper"
if sys.argv[2] == "pre-integrated":
    d["classification"] = "pre-integrated"
json.dump(s, open(sys.argv[3], "w"), indent=1)
PY
        "$rv" render "$work/$scene-$datapath.json" -o "$work/$scene-$datapath.exr" \
            --report "$work/$scene-$datapath.report.json" > /dev/null
    done
    # One colour scale for the scene's three: the paper's largest error.
    top=$("$rv" compare "$work/$scene-reference.exr" "$work/$scene-paper.exr" |
        /usr/bin/python3 -c 'import json, sys; print(json.load(sys.stdin)["overall"]["max_abs"])')
    for datapath in paper corrected pre-integrated; do
        "$rv" compare "$work/$scene-reference.exr" "$work/$scene-$datapath.exr" \
            --diff "docs/images/error-$scene-$datapath.png" --full-scale "$top" > "$work/$scene-$datapath.cmp.json"
        /usr/bin/python3 - "$work/$scene-$datapath.cmp.json" "$work/$scene-$datapath.report.json" \
            "$scene" "$datapath" >> "$csv" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["overall"]
r = json.load(open(sys.argv[2]))
print(f'{sys.argv[3]},{sys.argv[4]},{c["rmse"]:.6g},{c["psnr_db"]:.2f},{c["max_abs"]:.4g},'
      f'{r["simulated_ns"] / 1e6:.2f},{r["render_wall_seconds"]:.2f}')
PY
        echo "$scene $datapath: $(tail -1 "$csv")"
    done
    echo "$scene: colour scale 0 .. $top"
done
cp "$csv" docs/real-scan-errors.csv
echo "docs/real-scan-errors.csv"
