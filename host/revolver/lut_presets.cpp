// SPDX-License-Identifier: MIT
// The transfer-function presets (lut_presets.h). The CT ones follow the usual windows of the
// tissues (air -1000 HU, lung -900..-500, fat -100, soft tissue 20..80, bone 300 and up); ct-skin
// and ct-bone are the head CT scenes' own tables (docs/data.md).
#include "lut_presets.h"

#include <algorithm>

#include "scene.h"

namespace rv::host {

const std::vector<lut_preset>& lut_presets()
{
    static const std::vector<lut_preset> presets = {
        {"ct-skin",
         false,
         "CT: the skin surface, translucent, bone brighter behind it",
         {{-1024, 0, 0, 0, 0},
          {-600, 0.8, 0.55, 0.45, 0},
          {-300, 0.9, 0.65, 0.55, 0.12},
          {0, 0.95, 0.75, 0.65, 0.3},
          {150, 0.95, 0.78, 0.68, 0.3},
          {300, 1, 0.95, 0.85, 0.6},
          {3000, 1, 1, 1, 0.9}}},
        {"ct-bone",
         false,
         "CT: bone only (from 150 HU), ivory",
         {{-1024, 0, 0, 0, 0},
          {150, 0.9, 0.8, 0.7, 0},
          {300, 0.95, 0.88, 0.78, 0.35},
          {1200, 1.0, 0.97, 0.9, 0.8},
          {3000, 1.0, 1.0, 1.0, 0.9}}},
        {"ct-soft-tissue",
         false,
         "CT: muscle and organs (0..150 HU) reddish, faint bone",
         {{-1024, 0, 0, 0, 0},
          {-200, 0, 0, 0, 0},
          {-80, 0.85, 0.75, 0.45, 0.01},
          {20, 0.8, 0.35, 0.3, 0.06},
          {80, 0.9, 0.45, 0.4, 0.12},
          {200, 0.95, 0.85, 0.75, 0.04},
          {1000, 1, 1, 0.95, 0.15},
          {3000, 1, 1, 1, 0.2}}},
        {"ct-lung",
         false,
         "CT: lung parenchyma and airways (-950..-400 HU) blue, the rest clear",
         {{-1024, 0, 0, 0, 0},
          {-950, 0.3, 0.5, 0.9, 0},
          {-800, 0.5, 0.7, 1.0, 0.08},
          {-500, 0.8, 0.85, 1.0, 0.04},
          {-350, 0, 0, 0, 0},
          {3000, 0, 0, 0, 0}}},
        {"mr-brain",
         true,
         "MR (T1): tissue from a tenth of the range, brighter tissue more opaque",
         {{0, 0, 0, 0, 0},
          {0.1, 0.7, 0.5, 0.45, 0},
          {0.24, 0.85, 0.65, 0.55, 0.05},
          {0.43, 0.95, 0.85, 0.75, 0.12},
          {1.0, 1, 0.97, 0.92, 0.3}}},
        {"mr-angio",
         true,
         "MR angiography: only the brightest fifth (vessels), red to white",
         {{0, 0, 0, 0, 0}, {0.6, 0, 0, 0, 0}, {0.75, 1, 0.3, 0.2, 0.1}, {1.0, 1, 0.9, 0.8, 0.5}}},
        {"grey",
         true,
         "a grey ramp over the data's range, opacity 0 to 0.2",
         {{0, 0, 0, 0, 0}, {1, 1, 1, 1, 0.2}}},
    };
    return presets;
}

const lut_preset* find_lut_preset(const std::string& name)
{
    for (const lut_preset& p : lut_presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::vector<lut_point> preset_points(const lut_preset& p, double low, double high)
{
    std::vector<lut_point> out;
    // A constant volume has no range to spread a relative preset over: one unit.
    const double span = high > low ? high - low : 1.0;
    for (const std::vector<double>& q : p.points) {
        const double value = p.relative ? low + q[0] * span : q[0];
        out.push_back(lut_point{value, q[1], q[2], q[3], q[4], 1.0});
    }
    return out;
}

} // namespace rv::host
