#!/usr/bin/env bash
# Refresh docs/images from a build: the same pictures scripts/run-main.sh makes in out/images.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/gallery.sh docs/images
bash scripts/get-real-data.sh docs/images
