// SPDX-License-Identifier: MIT
// Transfer-function presets by name (`"lut": "ct-bone"`, docs/scene-format.md "LUT presets"):
// CT presets in Hounsfield units, so that they work with or without a window; MR presets (MR
// has no absolute units) and the grey ramp in fractions of the data's value range.
#ifndef RV_HOST_LUT_PRESETS_H
#define RV_HOST_LUT_PRESETS_H

#include <string>
#include <vector>

namespace rv::host {

struct lut_point;

struct lut_preset {
    std::string name;
    bool relative; // points in fractions of the data's range (0: its lowest value, 1: highest)
    std::string what;
    // [value, r, g, b, opacity] per point, values increasing.
    std::vector<std::vector<double>> points;
};

const std::vector<lut_preset>& lut_presets();
// The preset of that name, or nullptr.
const lut_preset* find_lut_preset(const std::string& name);
// Its points in the data's units, for data whose values span [low, high].
std::vector<lut_point> preset_points(const lut_preset& p, double low, double high);

} // namespace rv::host

#endif
