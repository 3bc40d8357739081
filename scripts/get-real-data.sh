#!/usr/bin/env bash
# Real scans from Debian's packages, the ordinary way (apt-get), nothing from elsewhere:
#   mricron-data        the Colin27 T1 MRI head (ch2.nii.gz, 181 x 217 x 181, 1 mm), read in place;
#   invesalius-examples a head CT (Cranium.inv3: a gzip tar with a plist and the raw int16
#                       matrix, 256 x 256 x 108 at 0.957 x 0.957 x 1.5 mm): the matrix is
#                       extracted to out/data/cranium/ and described by a detached NRRD header,
#                       out/data/cranium.nhdr. Licences: docs/data.md.
# Then renders the real-data scenes (host/examples/scenes/{ct,mri}-*.json): EXR and reports into
# out/real/, PNGs into $1 (default out/real; scripts/make-doc-images.sh passes docs/images).
set -euo pipefail
cd "$(dirname "$0")/.."
need=()
for pkg in mricron-data invesalius-examples; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need+=("$pkg")
done
if [ "${#need[@]}" -gt 0 ]; then
    SUDO=""
    if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
    $SUDO apt-get update -q
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${need[@]}"
fi
inv=/usr/share/doc/invesalius-examples/examples/Cranium.inv3
mkdir -p out/data/cranium
tar xzf "$inv" -C out/data/cranium --strip-components=1 --wildcards '*/main.plist' '*/matrix.dat'
# The plist says the matrix's shape (z, y, x), type and spacing (x, y, z).
/usr/bin/python3 - <<'PY'
import plistlib
p = plistlib.load(open("out/data/cranium/main.plist", "rb"))
m = p["matrix"]
assert m["dtype"] == "int16", m["dtype"]
z, y, x = m["shape"]
sx, sy, sz = p["spacing"]
open("out/data/cranium.nhdr", "w").write(
    "NRRD0004\n"
    f"# {p.get('name', 'CT')} from Debian's invesalius-examples (Cranium.inv3)\n"
    "type: short\ndimension: 3\n"
    f"sizes: {x} {y} {z}\nspacings: {sx} {sy} {sz}\n"
    "encoding: raw\nendian: little\ndata file: cranium/matrix.dat\n")
PY
echo "out/data/cranium.nhdr: $(head -c 200 out/data/cranium.nhdr | grep sizes)"
images="${1:-out/real}"
if [ -x build/host/revolver ]; then
    mkdir -p out/real "$images"
    for scene in host/examples/scenes/ct-*.json host/examples/scenes/mri-*.json; do
        name=$(basename "$scene" .json)
        ./build/host/revolver render "$scene" -o "out/real/$name.exr" --png "$images/real-$name.png" \
            --report "out/real/$name.json" > /dev/null
        echo "$name: $(grep -E '"(simulated_ns|render_wall_seconds)"' "out/real/$name.json" | tr -d ' \n')"
    done
    # The bone preset in the other model and projection too.
    ./build/host/revolver render host/examples/scenes/ct-head-bone.json --model discrete \
        --projection parallel -o out/real/ct-head-bone-discrete-parallel.exr \
        --png "$images/real-ct-head-bone-discrete-parallel.png" > /dev/null
    ./build/host/revolver orbit host/examples/scenes/ct-head-skin.json --frames 24 --size 192 \
        -o out/real/orbit > /dev/null
    cp out/real/orbit/orbit.gif "$images/real-ct-head-skin-orbit.gif"
    echo "orbit: $images/real-ct-head-skin-orbit.gif"
fi
