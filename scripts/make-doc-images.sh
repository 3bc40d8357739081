#!/usr/bin/env bash
# The pictures in docs/images: the default scene in both models and both projections.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/images out
for model in continuous discrete; do
    for projection in perspective parallel; do
        ./build/host/revolver render --model "$model" --projection "$projection" \
            -o "out/default-$model-$projection.exr" \
            --png "docs/images/default-$model-$projection.png" \
            --report "out/default-$model-$projection.json" > /dev/null
        echo "$model $projection: $(grep -E '"(simulated_ns|render_wall_seconds)"' \
            "out/default-$model-$projection.json" | tr -d ' \n')"
    done
done
