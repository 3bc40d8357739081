// SPDX-License-Identifier: MIT
// Transfer functions from other tools (docs/scene-format.md "Importing a transfer function"):
// ParaView's JSON export of a colour map and its opacity (`"lut": {"paraview": "FILE"}`) and
// 3D Slicer's volume property files (`"lut": {"slicer": "FILE.vp"}`).
#ifndef RV_HOST_LUT_IMPORT_H
#define RV_HOST_LUT_IMPORT_H

#include <string>
#include <vector>

namespace rv::host {

struct lut_point;

// The points of the preset `name` (empty: the file's first) of a ParaView JSON export: an array
// of objects with "RGBPoints" ([x, r, g, b, ...]) and, if the opacity was exported, "Points"
// ([x, opacity, midpoint, sharpness, ...]). One point at every x of either list, colour and
// opacity interpolated linearly between theirs; without "Points" the opacity ramps from 0 to
// 0.2 over the colour map's range. Throws scene_error naming the file and what is wrong.
std::vector<lut_point> import_paraview(const std::string& path, const std::string& name);
// 3D Slicer's volume property file (.vp): six numbers (interpolation, shading, diffuse, ambient,
// specular, power), then the scalar opacity ("N x o ..."), the gradient opacity (read and
// checked: the machine has no gradient opacity) and the colours ("N x r g b ..."). The scalar
// opacities are taken as the machine's per-sample opacities. Throws scene_error.
std::vector<lut_point> import_slicer_vp(const std::string& path);

} // namespace rv::host

#endif
