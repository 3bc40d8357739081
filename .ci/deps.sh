#!/usr/bin/env bash
# Installs the Debian packages the build needs; idempotent (does nothing when all are present).
# `deps.sh fuzz` adds the clang toolchain of the sanitizer and fuzzing build.
set -euo pipefail
packages=(
    build-essential cmake ninja-build pkg-config
    libsystemc-dev libglm-dev libopenexr-dev libimath-dev
    libgtest-dev nlohmann-json3-dev libpng-dev zlib1g-dev libcli11-dev libgif-dev libtbb-dev clang-format
    libgdcm-dev libgdcm-tools # GDCM; its CMake package names the tools' binaries too
    libcpp-httplib-dev libturbojpeg0-dev chromium # the viewer: server, previews, tested browser
    python3-dev python3-venv # the Python package: Debian's Python headers, its environment
)
# `deps.sh fuzz`: also clang and its sanitizer runtimes (libFuzzer), for the sanitizer pass of
# .ci/run and scripts/fuzz.sh.
if [[ ${1:-} == fuzz ]]; then
    packages+=(clang libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
    exit 0
fi
echo "deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
