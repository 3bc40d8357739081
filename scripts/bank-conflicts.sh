#!/usr/bin/env bash
# The bank-conflict study (docs/results.md, "Why triple storage"): renders the sweep through the
# virtual platform, writes docs/bank-conflicts.csv and docs/images/bank-conflicts.png, and
# prints the Markdown table. Needs a build (scripts/run-main.sh); about 10 minutes (6 on this machine).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-matplotlib.sh
./build/host/revolver bench conflicts --sizes 256 512 --step 7.5 --csv docs/bank-conflicts.csv "$@" > /dev/null
/usr/bin/python3 scripts/plot_conflicts.py docs/bank-conflicts.csv docs/images/bank-conflicts.png
