// SPDX-License-Identifier: MIT
// A scene's volume and transfer function: the "volume" and "lut" sections read, the volume
// loaded or generated (and windowed), the LUT sampled from the points (scene.h).
#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lut_import.h"
#include "lut_presets.h"
#include "memory_budget.h"
#include "phantom.h"
#include "scene.h"
#include "scene_reader.h"

namespace rv::host {

namespace scene_detail {

void read_volume(const reader& r, const std::string& base_dir, scene& s)
{
    r.allow({"file", "dims", "type", "phantom", "spacing", "window", "series"});
    if (r.has("window")) {
        const nlohmann::json& w = r.at("window");
        if (w.is_string() && w.get<std::string>() == "auto") {
            s.window = scene::window_mode::automatic;
        } else {
            if (!w.is_array() || w.size() != 2) r.fail("must be [low, high] or \"auto\"", "window");
            s.window_low = r.number_of(w[0], "window[0]");
            s.window_high = r.number_of(w[1], "window[1]");
            if (!(s.window_high > s.window_low)) r.fail("high must be above low", "window");
            s.window = scene::window_mode::given;
        }
    }
    if (r.has("spacing")) {
        const auto sp = r.vec3("spacing");
        for (int i = 0; i < 3; ++i) {
            // > 0 also as the float32 the driver takes (1e-50 would be 0).
            if (!(sp[i] > 0) || !(static_cast<float>(sp[i]) > 0.0f))
                r.fail("components must be > 0 (as float32)", "spacing");
            s.spacing[i] = static_cast<float>(sp[i]);
        }
        s.spacing_given = true;
    }
    if (r.has("phantom") == r.has("file")) r.fail("give either \"file\" or \"phantom\"");
    if (r.has("phantom")) {
        s.volume_source = scene::source::phantom;
        s.phantom = r.text("phantom", {"shepp-logan", "radial-ball", "nested-shells", "glass-ball",
                                       "blobs-in-shell", "empty"});
        s.dims = r.dims("dims");
        if (r.has("type") && r.text("type") != "uint8") r.fail("a phantom is uint8", "type");
        return;
    }
    std::filesystem::path p(r.text("file"));
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    s.volume_path = p.lexically_normal().string();
    std::string name = p.filename().string();
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    const bool folder = is_volume_folder(s.volume_path);
    if (r.has("series")) {
        if (!folder)
            r.fail("chooses a DICOM series in a folder; \"file\" is not a folder", "series");
        s.series = r.text("series");
    }
    if (folder) {
        s.volume_source = scene::source::nrrd; // a DICOM series: its files give dims and type
        if (r.has("dims") || r.has("type"))
            r.fail("a DICOM series' files give dims and type; remove them here");
        return;
    }
    if (loader_for(name) != nullptr) {
        s.volume_source = scene::source::nrrd; // a file whose header gives dims and type
        if (r.has("dims") || r.has("type"))
            r.fail("this file's header gives dims and type; remove them here");
        return;
    }
    s.volume_source = scene::source::raw;
    s.dims = r.dims("dims", 8192); // larger than the machine: refused below, with the way out
    try {
        s.type = parse_voxel_type(r.text("type", {"uint8", "uint16", "int16"}));
    } catch (const volume_error& e) {
        r.fail(e.what(), "type");
    }
    if (std::max({s.dims[0], s.dims[1], s.dims[2]}) > k_max_side) {
        const auto& d = s.dims;
        r.fail("a side is above the machine's " + std::to_string(k_max_side) +
                   " nodes; halve the file with `revolver resample " + s.volume_path + " --dims " +
                   std::to_string(d[0]) + " " + std::to_string(d[1]) + " " + std::to_string(d[2]) +
                   " --type " + voxel_type_name(s.type) +
                   " -o OUT.nrrd` and give OUT.nrrd as the file",
               "dims");
    }
}

std::string preset_name(const reader& r, const char* key)
{
    const std::string name = r.text(key);
    if (find_lut_preset(name) != nullptr) return name;
    std::string list;
    for (const lut_preset& p : lut_presets())
        list += (list.empty() ? "\"" : ", \"") + p.name + "\"";
    r.fail("\"" + name + "\" is not a preset: one of " + list, key);
}

void read_lut(const reader& r, scene& s, const std::string& base_dir)
{
    r.allow({"index", "points", "preset", "paraview", "slicer", "name", "rescale"});
    s.index_name = r.has("index") ? r.name("index", k_lut_index_names) : "value";
    if (s.index_name == "pre-integrated")
        r.fail("\"pre-integrated\" is a classification: set \"datapath\": {\"classification\": "
               "\"pre-integrated\"}",
               "index");
    if (r.has("rescale")) {
        if (!r.at("rescale").is_boolean()) r.fail("must be true or false", "rescale");
        s.lut_rescale = r.at("rescale").get<bool>();
    }
    if (int(r.has("points")) + int(r.has("preset")) + int(r.has("paraview")) +
            int(r.has("slicer")) >
        1)
        r.fail("give one of \"points\", \"preset\", \"paraview\" and \"slicer\"");
    if (r.has("name") && !r.has("paraview")) r.fail("is for a \"paraview\" file", "name");
    if (r.has("preset")) {
        if (s.lut_rescale) r.fail("a preset has its own units", "rescale");
        s.lut_preset = preset_name(r, "preset");
        return;
    }
    for (const char* tool : {"paraview", "slicer"}) {
        if (!r.has(tool)) continue;
        std::filesystem::path p(r.text(tool));
        if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
        const std::string file = p.lexically_normal().string();
        try {
            s.lut_points = std::string(tool) == "slicer"
                               ? import_slicer_vp(file)
                               : import_paraview(file, r.has("name") ? r.text("name") : "");
        } catch (const scene_error& e) {
            r.fail(e.what(), tool);
        }
        return;
    }
    const json& points = r.at("points");
    if (!points.is_array() || points.empty())
        r.fail("must be a non-empty array of points", "points");
    for (size_t i = 0; i < points.size(); ++i) {
        const std::string key = "points[" + std::to_string(i) + "]";
        const json& p = points[i];
        if (!p.is_array() || (p.size() != 5 && p.size() != 6)) {
            r.fail(
                "must be [value, r, g, b, opacity] or [value, r, g, b, opacity, refractive_index]",
                key);
        }
        double v[6] = {0, 0, 0, 0, 0, 1.0};
        for (size_t j = 0; j < p.size(); ++j)
            v[j] = r.number_of(p[j], key + "[" + std::to_string(j) + "]");
        const lut_point pt{v[0], v[1], v[2], v[3], v[4], v[5]};
        if (pt.r < 0 || pt.g < 0 || pt.b < 0) r.fail("colours must be >= 0", key);
        if (pt.opacity < 0 || pt.opacity > 1) r.fail("opacity must be in [0, 1]", key);
        if (!(pt.refractive_index > 0)) r.fail("refractive index must be > 0", key);
        if (!s.lut_points.empty() && pt.value <= s.lut_points.back().value) {
            r.fail("values must increase from point to point", key);
        }
        s.lut_points.push_back(pt);
    }
}

} // namespace scene_detail

static volume load_unwindowed(const scene& s)
{
    switch (s.volume_source) {
    case scene::source::raw: return load_raw(s.volume_path, s.dims, s.type);
    case scene::source::nrrd: {
        volume_load_options options;
        options.series = s.series;
        return load_volume_file(s.volume_path, options);
    }
    case scene::source::phantom: break;
    }
    check_memory("a phantom of " + std::to_string(s.dims[0]) + " x " + std::to_string(s.dims[1]) +
                     " x " + std::to_string(s.dims[2]) + " voxels",
                 volume_memory(static_cast<uint64_t>(s.dims[0]) * s.dims[1] * s.dims[2], 1, 0));
    volume v;
    v.dims = s.dims;
    v.voxels = s.phantom == "radial-ball"      ? radial_ball(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "nested-shells"  ? nested_shells(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "glass-ball"     ? glass_ball(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "blobs-in-shell" ? blobs_in_shell(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "empty"          ? empty_volume(s.dims[0], s.dims[1], s.dims[2])
                                               : shepp_logan(s.dims[0], s.dims[1], s.dims[2]);
    v.format = "phantom";
    return v;
}

volume load_volume(const scene& s)
{
    volume v = load_unwindowed(s);
    if (s.window == scene::window_mode::none) return v;
    double low = s.window_low, high = s.window_high;
    if (s.window == scene::window_mode::automatic) {
        value_range(v, low, high);
        if (!(high > low)) high = low + 1; // a constant volume
    }
    return apply_window(v, low, high);
}

std::vector<rv_lut_entry> build_lut(const scene& s, const volume& v)
{
    const size_t entries = v.voxel_bytes == 2 ? RV_LUT_ENTRIES_16BIT : RV_LUT_ENTRIES_8BIT;
    std::vector<rv_lut_entry> lut(entries);
    std::vector<lut_point> spread; // a preset's or rescaled points, in the data's units
    if (!s.lut_preset.empty() || s.lut_rescale) {
        // The data's range in its own units, which relative points spread over.
        uint32_t lo = UINT32_MAX, hi = 0;
        const size_t count = v.voxels.size() / v.voxel_bytes;
        for (size_t i = 0; i < count; ++i) {
            lo = std::min(lo, stored_value(v, i));
            hi = std::max(hi, stored_value(v, i));
        }
        if (count == 0) lo = hi = 0;
        const double a = data_value(v, lo), b = data_value(v, hi);
        const double low = std::min(a, b), high = std::max(a, b);
        if (!s.lut_preset.empty()) {
            spread = preset_points(*find_lut_preset(s.lut_preset), low, high);
        } else {
            spread = s.lut_points;
            const double x0 = spread.front().value, x1 = spread.back().value;
            for (lut_point& q : spread)
                q.value = x1 > x0 ? low + (q.value - x0) / (x1 - x0) * (high - low) : low;
        }
    }
    const std::vector<lut_point>& pts = spread.empty() ? s.lut_points : spread;
    for (size_t i = 0; i < entries; ++i) {
        // The table index in the data's own units (file value, then NIfTI's scaling).
        const double value = data_value(v, static_cast<double>(i));
        // The first point above the value; clamped to the first and last point.
        const auto above =
            std::upper_bound(pts.begin(), pts.end(), value,
                             [](double x, const lut_point& p) { return x < p.value; });
        const lut_point& a = above == pts.begin() ? pts.front() : *(above - 1);
        const lut_point& b = above == pts.end() ? pts.back() : *above;
        const double f =
            b.value > a.value ? std::clamp((value - a.value) / (b.value - a.value), 0.0, 1.0) : 0.0;
        auto mix = [f](double p, double q) { return static_cast<float>(p + f * (q - p)); };
        lut[i] =
            rv_lut_entry{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.opacity, b.opacity),
                         mix(a.refractive_index, b.refractive_index)};
    }
    return lut;
}

const char* classification_name(const scene& s)
{
    return s.mode.lut_index == RV_INDEX_PREINTEGRATED ? "pre-integrated" : "per-sample";
}

std::vector<rv_lut_entry> device_lut(const scene& s, const std::vector<rv_lut_entry>& tf)
{
    if (s.mode.lut_index != RV_INDEX_PREINTEGRATED) return tf;
    if (tf.size() != RV_LUT_ENTRIES_8BIT) {
        throw scene_error("datapath.classification: \"pre-integrated\" needs 8-bit values (a "
                          "table of 65536 value pairs); map this 16-bit volume onto 8 bits with "
                          "\"volume\": {\"window\": \"auto\"} or [low, high]");
    }
    std::vector<rv_lut_entry> table(RV_LUT_ENTRIES_16BIT);
    const rv_status st = rv_preintegrate_lut(tf.data(), tf.size(), table.data());
    if (st != RV_OK) {
        throw scene_error(std::string("datapath.classification: the pre-integrated table: ") +
                          rv_status_str(st));
    }
    return table;
}

} // namespace rv::host
