#!/usr/bin/python3
"""The real scans' preset scenes for the accuracy study (docs/results.md, "Speed against error"
and "Error on real scans"): the CT head's skin and the MRI head, each as the datapath alone sees
it: no shading of either kind (the reference has none), the CT windowed onto 8 bits (its whole
range, -1024 .. 3071 HU) so that every classification, the pre-integrated one included, renders
the same data. Writes DIR/{ct-head-skin,mri-head}.json, the volume paths made absolute. Needs
scripts/get-real-data.sh (the CT)."""
import json
import os
import sys

WINDOWS = {"ct-head-skin": [-1024, 3071], "mri-head": None}


def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for name, window in WINDOWS.items():
        path = f"host/examples/scenes/{name}.json"
        s = json.load(open(path))
        s.pop("shading", None)
        s.get("datapath", {}).pop("classification", None)
        f = s["volume"].get("file")
        if f and not os.path.isabs(f):
            s["volume"]["file"] = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), f))
        if window is not None:
            s["volume"]["window"] = window
        s["name"] = f"{s['name']}, unshaded" + (f", window {window[0]} .. {window[1]}" if window else "")
        json.dump(s, open(os.path.join(out_dir, f"{name}.json"), "w"), indent=1)
        print(os.path.join(out_dir, f"{name}.json"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/real-scans")
