// SPDX-License-Identifier: MIT
// libFuzzer harness of the transfer-function importers (lut_import.h): the first byte picks
// ParaView's JSON export or 3D Slicer's .vp, the rest is the file. Refused with a scene_error,
// or points the LUT builder takes: finite, at increasing values, colours and opacities in range.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_support.h"
#include "lut_import.h"
#include "scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size == 0) return 0;
    const bool paraview = data[0] % 2 == 0;
    try {
        const std::string path =
            rv::fuzz::write_file(paraview ? "tf.json" : "tf.vp", data + 1, size - 1);
        const std::vector<rv::host::lut_point> points =
            paraview ? rv::host::import_paraview(path, "") : rv::host::import_slicer_vp(path);
        for (size_t i = 0; i < points.size(); ++i) {
            const rv::host::lut_point& p = points[i];
            bool ok = std::isfinite(p.value) && (i == 0 || p.value >= points[i - 1].value);
            for (double c : {p.r, p.g, p.b}) ok = ok && std::isfinite(c) && c >= 0;
            ok = ok && std::isfinite(p.opacity) && p.opacity >= 0 && p.opacity <= 1;
            if (!ok) {
                std::fprintf(stderr, "fuzz: imported point %zu is out of range\n", i);
                std::abort();
            }
        }
    } catch (const rv::host::scene_error&) {
        // Refused, naming the file.
    }
    return 0;
}
