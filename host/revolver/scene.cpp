// SPDX-License-Identifier: MIT
// Scene files (scene.h): the top level of a scene parsed and checked (the sections are read in
// scene_volume.cpp and scene_camera.cpp, with the key reader of scene_reader.h), a scene file
// loaded, and the built-in default scene.
#include "scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "mode_names.h"
#include "revolver/revolver_regs.h"
#include "scene_reader.h"

namespace rv::host {

using scene_detail::check_mode;
using scene_detail::read_camera;
using scene_detail::read_lut;
using scene_detail::read_raytrace;
using scene_detail::read_volume;
using scene_detail::reader;

scene parse_scene(const nlohmann::json& doc, const std::string& base_dir, const std::string& origin)
{
    const reader top(doc, "", origin);
    top.allow({"name", "volume", "model", "mode", "lut", "camera", "shading", "background",
               "timing", "vmu", "datapath", "cut_planes", "cross_section", "raytrace"});
    scene s;
    s.name = top.has("name") ? top.text("name") : origin;
    read_volume(top.child("volume"), base_dir, s);
    const std::string model = top.has("model") ? top.name("model", k_model_names) : "discrete";
    const std::string mode = top.has("mode") ? top.text("mode", {"volume", "raytrace"}) : "volume";
    if (top.has("raytrace") && mode != "raytrace")
        top.fail("needs \"mode\": \"raytrace\"", "raytrace");
    if (top.has("lut") && top.at("lut").is_string())
        s.lut_preset = scene_detail::preset_name(top, "lut");
    else
        read_lut(top.child("lut"), s, base_dir);
    read_camera(top.child("camera"), s);
    if (model == "discrete" && s.index_name == "interpolated") {
        top.fail("\"interpolated\" needs the continuous model (the discrete model has no "
                 "interpolated value)",
                 "lut.index");
    }
    set_model(s, model);
    set_projection(s, s.projection);
    s.mode.lut_index = *value_of(k_lut_index_names, s.index_name);
    if (top.has("shading")) {
        const reader sh = top.child("shading");
        sh.allow(
            {"depth_gradient", "gradient", "ambient", "diffuse", "specular", "shininess", "light"});
        s.mode.depth_gradient_shading = sh.boolean("depth_gradient", false) ? 1 : 0;
        s.mode.gradient_shading = sh.boolean("gradient", false) ? 1 : 0;
        if (!s.mode.gradient_shading) {
            for (const char* key : {"specular", "shininess", "light"})
                if (sh.has(key)) sh.fail("is a term of gradient shading (\"gradient\": true)", key);
        }
        const double specular = sh.number("specular", 0.2), shininess = sh.number("shininess", 20);
        if (specular < 0) sh.fail("must be >= 0", "specular");
        if (!(shininess >= 1)) sh.fail("must be >= 1", "shininess");
        s.mode.shading_specular = static_cast<float>(specular);
        s.mode.shading_shininess = static_cast<float>(shininess);
        if (sh.has("light") && !(sh.at("light").is_string() && sh.text("light") == "headlight")) {
            const auto l = sh.vec3("light");
            for (int i = 0; i < 3; ++i) s.mode.light[i] = static_cast<float>(l[i]);
            if (l[0] == 0 && l[1] == 0 && l[2] == 0)
                sh.fail("a direction towards the light, not (0, 0, 0) (or \"headlight\")", "light");
        }
        const double ambient = sh.number("ambient", 0.3), diffuse = sh.number("diffuse", 0.7);
        if (ambient < 0) sh.fail("must be >= 0", "ambient");
        if (diffuse < 0) sh.fail("must be >= 0", "diffuse");
        s.mode.shading_ambient = static_cast<float>(ambient);
        s.mode.shading_diffuse = static_cast<float>(diffuse);
    } else {
        s.mode.shading_ambient = 0.3f;
        s.mode.shading_diffuse = 0.7f;
    }
    if (top.has("timing")) {
        const reader t = top.child("timing");
        t.allow({"dram_access_ns", "dram_page_ns", "layout"});
        auto ps = [&](const char* key, uint32_t fallback) {
            if (!t.has(key)) return fallback;
            const double ns = t.number(key);
            const double v = std::round(ns * 1e3);
            if (!(v >= 1.0 && v <= RV_DRAM_TIME_MAX_PS))
                t.fail("must be in 0.001 .. 1000000 ns", key);
            return static_cast<uint32_t>(v);
        };
        s.timing.dram_access_ps = ps("dram_access_ns", RV_DRAM_ACCESS_PS);
        s.timing.dram_page_ps = ps("dram_page_ns", RV_DRAM_PAGE_PS);
        if (t.has("layout")) s.timing.layout = t.choice("layout", k_layout_names);
    }
    if (top.has("cut_planes")) {
        const nlohmann::json& planes = top.at("cut_planes");
        if (!planes.is_array() || planes.size() > RV_MAX_CUT_PLANES) {
            top.fail("must be an array of at most 6 planes", "cut_planes");
        }
        for (size_t i = 0; i < planes.size(); ++i) {
            const reader pl(planes[i], "cut_planes[" + std::to_string(i) + "]", top.origin());
            pl.allow({"point", "normal"});
            const auto q = pl.vec3("point"), n = pl.vec3("normal");
            if (n[0] == 0 && n[1] == 0 && n[2] == 0)
                pl.fail("must not be the zero vector", "normal");
            rv_plane p{};
            for (int k = 0; k < 3; ++k) {
                p.point[k] = static_cast<float>(q[k]);
                p.normal[k] = static_cast<float>(n[k]);
            }
            s.cut_planes.push_back(p);
        }
    }
    if (top.has("cross_section")) {
        const reader cs = top.child("cross_section");
        cs.allow({"point", "normal", "over_volume"});
        const auto q = cs.vec3("point"), n = cs.vec3("normal");
        if (n[0] == 0 && n[1] == 0 && n[2] == 0) cs.fail("must not be the zero vector", "normal");
        s.section.enabled = 1;
        s.section.over_volume = cs.boolean("over_volume", false) ? 1 : 0;
        for (int k = 0; k < 3; ++k) {
            s.section.plane.point[k] = static_cast<float>(q[k]);
            s.section.plane.normal[k] = static_cast<float>(n[k]);
        }
    }
    if (top.has("datapath")) {
        const reader dp = top.child("datapath");
        dp.allow({"precision", "opacity_correction", "classification"});
        if (dp.has("precision")) s.mode.precision = dp.choice("precision", k_precision_names);
        s.mode.opacity_correction = dp.boolean("opacity_correction", false) ? 1 : 0;
        const std::string classification =
            dp.has("classification") ? dp.text("classification", {"per-sample", "pre-integrated"})
                                     : "per-sample";
        if (classification == "pre-integrated") {
            if (s.mode.lut_index != RV_INDEX_VALUE)
                dp.fail("\"pre-integrated\" indexes the table by the pair of values at a segment's "
                        "ends: it needs \"lut\": {\"index\": \"value\"}",
                        "classification");
            if (mode == "raytrace")
                dp.fail("\"pre-integrated\" is for volume rendering: ray tracing classifies each "
                        "sample on its own (s.5.1)",
                        "classification");
            s.mode.lut_index = RV_INDEX_PREINTEGRATED;
        }
    }
    if (top.has("vmu")) {
        const reader v = top.child("vmu");
        v.allow({"memory", "sampling", "count_bank_loads"});
        if (v.has("memory")) s.mode.memory = v.choice("memory", k_memory_names);
        if (v.has("sampling")) s.mode.sampling = v.choice("sampling", k_sampling_names);
        s.mode.count_bank_loads = v.boolean("count_bank_loads", false) ? 1 : 0;
    }
    if (mode == "raytrace") {
        read_raytrace(top, s);
        check_raytrace_rows(s, "");
    }
    check_mode(top, s);
    if (top.has("background")) {
        const auto bg = top.vec3("background");
        for (int i = 0; i < 3; ++i) {
            if (bg[i] < 0) top.fail("components must be >= 0", "background");
            s.view.background[i] = static_cast<float>(bg[i]);
        }
    }
    return s;
}

scene load_scene(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw scene_error(path + ": cannot open");
    std::error_code ec; // a folder opens as a stream and fails on its first read
    if (!std::filesystem::is_regular_file(path, ec))
        throw scene_error(path + ": cannot open (not a file)");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        // Not JSON, or a number beyond a double ("1e3000"). The hint only where it can be the cause: a NaN or an Infinity in the file.
        const bool non_finite =
            text.find("NaN") != std::string::npos || text.find("Infinity") != std::string::npos;
        throw scene_error(path + ": not valid JSON" +
                          (non_finite ? " (NaN and Infinity are not JSON numbers)" : "") + ": " +
                          e.what());
    }
    const std::filesystem::path p(path);
    scene s = parse_scene(doc, p.parent_path().string(), path);
    if (!doc.contains("name")) s.name = p.stem().string();
    return s;
}

nlohmann::json default_scene_json()
{
    // A 256^3 phantom seen from 1.2 n, -1.4 n, 0.6 n off its centre (n = 256).
    return {
        {"name", "default (shepp-logan)"},
        {"volume", {{"phantom", "shepp-logan"}, {"dims", {256, 256, 256}}}},
        {"model", "continuous"},
        {"mode", "volume"},
        // The phantom's ventricles (0) clear, brain (51) a faint blue-grey, the small features
        // (76) orange, the skull (255) ivory.
        {"lut",
         {{"index", "value"},
          {"points",
           {{0, 0, 0, 0, 0, 1},
            {40, 0.2, 0.3, 0.5, 0.0, 1},
            {51, 0.35, 0.5, 0.9, 0.004, 1},
            {64, 0.5, 0.5, 0.7, 0.004, 1},
            {76, 1.0, 0.45, 0.1, 0.06, 1},
            {120, 1.0, 0.6, 0.2, 0.06, 1},
            {200, 0.9, 0.85, 0.75, 0.02, 1},
            {255, 1.0, 0.95, 0.85, 0.03, 1}}}}},
        {"camera",
         {{"projection", "perspective"},
          {"eye", {435.2, -230.4, 281.6}},
          {"center", {128, 128, 128}},
          {"up", {0, 0, 1}},
          {"fov_deg", 30},
          {"view_height", 281.6},
          {"width", 512},
          {"height", 512}}},
        {"shading", {{"depth_gradient", false}}},
        {"background", {0.02, 0.02, 0.02}},
    };
}

} // namespace rv::host
