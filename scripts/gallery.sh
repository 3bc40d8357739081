#!/usr/bin/env bash
# The pictures: the default scene in both models and both projections, the shaded example
# scene and the two ray-traced ones. PNGs go to $1 (default out/images), EXRs and reports to out/gallery.
set -euo pipefail
cd "$(dirname "$0")/.."
images="${1:-out/images}"
mkdir -p "$images" out/gallery
for model in continuous discrete; do
    for projection in perspective parallel; do
        name="default-$model-$projection"
        ./build/host/revolver render --model "$model" --projection "$projection" \
            -o "out/gallery/$name.exr" --png "$images/$name.png" \
            --report "out/gallery/$name.json" > /dev/null
        echo "$name: $(grep -E '"(simulated_ns|render_wall_seconds)"' "out/gallery/$name.json" | tr -d ' \n')"
    done
done
./build/host/revolver render host/examples/scenes/ball-shaded.json -o out/gallery/ball-shaded.exr \
    --png "$images/ball-shaded.png" --report out/gallery/ball-shaded.json > /dev/null
echo "ball-shaded: $(grep -E '"(simulated_ns|render_wall_seconds)"' out/gallery/ball-shaded.json | tr -d ' \n')"
for name in glass-ball-raytrace shepp-logan-glass-skull; do
    ./build/host/revolver render "host/examples/scenes/$name.json" -o "out/gallery/$name.exr" \
        --png "$images/$name.png" --report "out/gallery/$name.json" > /dev/null
    echo "$name: $(grep -E '"(simulated_ns|rays|rays_per_pixel|render_wall_seconds)"' "out/gallery/$name.json" | tr -d ' \n')"
done
