#!/usr/bin/env bash
# The plotting scripts need Debian's matplotlib: installs it only if it is missing (idempotent).
set -euo pipefail
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    SUDO=""
    if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
    $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q python3-matplotlib
fi
