// SPDX-License-Identifier: MIT
// ParaView transfer-function import (lut_import.h). ParaView interpolates colours in its colour
// space (RGB, HSV, Lab, Diverging) and shapes opacity with a midpoint and a sharpness per point;
// here both are linear between the given points, which is exact for RGB maps with the default
// midpoint 0.5 and sharpness 0, and an approximation otherwise (docs/scene-format.md).
#include "lut_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "scene.h"

namespace rv::host {

namespace {

// A folder opens as a stream on Linux and fails on its first read (an exception, not a
// message): only regular files are read.
bool regular_file(const std::string& path)
{
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}

} // namespace

namespace {

// Linear interpolation of column `c` of rows (x first) of `width` numbers, clamped at the ends.
double at(const std::vector<double>& rows, size_t width, size_t c, double x)
{
    const size_t n = rows.size() / width;
    if (x <= rows[0]) return rows[c];
    for (size_t i = 1; i < n; ++i) {
        const double x0 = rows[(i - 1) * width], x1 = rows[i * width];
        if (x <= x1) {
            const double f = x1 > x0 ? (x - x0) / (x1 - x0) : 1.0;
            return rows[(i - 1) * width + c] +
                   f * (rows[i * width + c] - rows[(i - 1) * width + c]);
        }
    }
    return rows[(n - 1) * width + c];
}

std::vector<double> numbers(const nlohmann::json& list, size_t width, const std::string& what)
{
    if (!list.is_array() || list.empty() || list.size() % width != 0)
        throw scene_error(what + " must be a list of " + std::to_string(width) +
                          " numbers per point");
    std::vector<double> out;
    for (const nlohmann::json& v : list) {
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            throw scene_error(what + " holds something that is not a finite number");
        out.push_back(v.get<double>());
    }
    for (size_t i = width; i < out.size(); i += width)
        if (out[i] < out[i - width]) throw scene_error(what + ": the x values must not decrease");
    return out;
}

// A point at every x of either list: colour rows [x, r, g, b], opacity rows of `width` numbers
// starting [x, opacity]; each interpolated linearly at the other's x.
std::vector<lut_point> merge(const std::vector<double>& rgb, const std::vector<double>& opacity,
                             size_t width, const std::string& what)
{
    std::set<double> xs;
    for (size_t i = 0; i < rgb.size(); i += 4) xs.insert(rgb[i]);
    for (size_t i = 0; i < opacity.size(); i += width) xs.insert(opacity[i]);
    std::vector<lut_point> points;
    for (const double x : xs) {
        auto colour = [&](size_t c) { return std::clamp(at(rgb, 4, c, x), 0.0, 1.0); };
        const double o = at(opacity, width, 1, x);
        if (o < 0 || o > 1) throw scene_error(what + ": an opacity outside [0, 1]");
        points.push_back(lut_point{x, colour(1), colour(2), colour(3), o, 1.0});
    }
    return points;
}

// A .vp line's list: its count, then that many numbers (`width` per point).
std::vector<double> vp_list(const std::string& line, size_t width, const std::string& what)
{
    std::istringstream in(line);
    long long count = -1;
    if (!(in >> count) || count <= 0 || count % static_cast<long long>(width) != 0 ||
        count > 4 * 65536)
        throw scene_error(what + " must start with its count of numbers, a positive multiple of " +
                          std::to_string(width));
    nlohmann::json list = nlohmann::json::array();
    double v = 0;
    for (long long i = 0; i < count; ++i) {
        if (!(in >> v)) throw scene_error(what + " has fewer numbers than its count");
        list.push_back(v);
    }
    std::string rest;
    if (in >> rest) throw scene_error(what + " has more numbers than its count");
    return numbers(list, width, what);
}

} // namespace

std::vector<lut_point> import_slicer_vp(const std::string& path)
{
    std::ifstream in(path);
    if (!in || !regular_file(path))
        throw scene_error(path + ": cannot open the Slicer volume property");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
    // Interpolation, shading, diffuse, ambient, specular, specular power, then the scalar
    // opacity, the gradient opacity and the colour transfer function (Slicer's developer guide).
    if (lines.size() != 9)
        throw scene_error(path +
                          ": a Slicer .vp file has 9 lines (6 numbers, then the scalar "
                          "opacity, gradient opacity and colour lists); this has " +
                          std::to_string(lines.size()));
    const std::vector<double> opacity = vp_list(lines[6], 2, path + ": the scalar opacity");
    vp_list(lines[7], 2, path + ": the gradient opacity"); // checked; the machine has none
    const std::vector<double> rgb = vp_list(lines[8], 4, path + ": the colour transfer function");
    return merge(rgb, opacity, 2, path);
}

std::vector<lut_point> import_paraview(const std::string& path, const std::string& name)
{
    std::ifstream in(path);
    if (!in || !regular_file(path))
        throw scene_error(path + ": cannot open the ParaView transfer function");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        // Not JSON, or a number beyond a double (out_of_range 406: "1e3000").
        throw scene_error(path + ": not valid JSON: " + e.what());
    }
    if (doc.is_object()) doc = nlohmann::json::array({doc}); // one preset, not in a list
    if (!doc.is_array() || doc.empty())
        throw scene_error(path + ": a ParaView export is a list of presets; this is not one");
    const nlohmann::json* preset = nullptr;
    auto name_of = [](const nlohmann::json& p) {
        const auto it = p.find("Name");
        return it != p.end() && it->is_string() ? it->get<std::string>() : std::string();
    };
    for (const nlohmann::json& p : doc) {
        if (!p.is_object()) continue;
        const std::string n = name_of(p);
        if (name.empty() || n == name) {
            preset = &p;
            break;
        }
    }
    if (preset == nullptr)
        throw scene_error(
            path + ": " +
            (name.empty() ? "no preset in the file" : "no preset named \"" + name + "\""));
    const std::string what =
        path + ": " + (name_of(*preset).empty() ? "the preset" : name_of(*preset));
    if (!preset->contains("RGBPoints")) throw scene_error(what + " has no RGBPoints");
    const std::vector<double> rgb = numbers((*preset)["RGBPoints"], 4, what + "'s RGBPoints");
    std::vector<double> opacity;
    if (preset->contains("Points"))
        opacity = numbers((*preset)["Points"], 4, what + "'s Points");
    else // no opacity exported: a ramp over the colour map's range
        opacity = {rgb.front(), 0.0, 0.5, 0.0, rgb[rgb.size() - 4], 0.2, 0.5, 0.0};
    return merge(rgb, opacity, 4, what);
}

} // namespace rv::host
