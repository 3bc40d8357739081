// SPDX-License-Identifier: MIT
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "mode_names.h"
#include "phantom.h"
#include "revolver/revolver_regs.h"

namespace rv::host {

namespace {

using nlohmann::json;

// Reads one JSON object, remembering the key path for messages and refusing unknown keys.
class reader {
public:
    reader(const json& node, std::string path, std::string origin)
        : m_node(node), m_path(std::move(path)), m_origin(std::move(origin))
    {
        if (!m_node.is_object()) fail("must be an object");
    }

    [[noreturn]] void fail(const std::string& what, const std::string& key = "") const
    {
        std::string where = m_path;
        if (!key.empty()) where += (where.empty() ? "" : ".") + key;
        throw scene_error(m_origin + ": " + (where.empty() ? "" : where + ": ") + what);
    }

    void allow(std::initializer_list<const char*> keys) const
    {
        const std::set<std::string> known(keys.begin(), keys.end());
        for (const auto& [key, value] : m_node.items()) {
            if (!known.count(key)) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                fail("unknown key (known here: " + list + ")", key);
            }
        }
    }

    bool has(const char* key) const { return m_node.contains(key); }
    const json& at(const char* key) const
    {
        if (!has(key)) fail("missing (required)", key);
        return m_node.at(key);
    }
    reader child(const char* key) const { return reader(at(key), sub(key), m_origin); }
    std::string sub(const std::string& key) const { return m_path.empty() ? key : m_path + "." + key; }

    double number(const char* key) const { return number_of(at(key), key); }
    double number(const char* key, double fallback) const
    {
        return has(key) ? number(key) : fallback;
    }
    double number_of(const json& v, const std::string& key) const
    {
        if (!v.is_number()) fail("must be a number", key);
        const double d = v.get<double>();
        if (!std::isfinite(d)) fail("must be a finite number", key);
        return d;
    }
    uint32_t integer(const char* key, uint32_t lo, uint32_t hi) const
    {
        const json& v = at(key);
        if (!v.is_number_integer()) fail("must be an integer", key);
        const long long n = v.get<long long>();
        if (n < lo || n > hi) {
            fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                     std::to_string(n), key);
        }
        return static_cast<uint32_t>(n);
    }
    std::string text(const char* key, std::initializer_list<const char*> choices) const
    {
        const json& v = at(key);
        if (!v.is_string()) fail("must be a string", key);
        const std::string s = v.get<std::string>();
        std::string list;
        for (const char* c : choices) {
            if (s == c) return s;
            list += (list.empty() ? "" : ", ") + std::string(c);
        }
        fail("\"" + s + "\" is not one of " + list, key);
    }
    // One of the table's names (as text(key, choices) checks one of the choices): the name
    // itself (name) or the value it stands for (choice).
    template <typename E, std::size_t N>
    std::string name(const char* key, const mode_name_table<E, N>& table) const
    {
        const std::string s = text(key);
        if (!value_of(table, s)) fail("\"" + s + "\" is not one of " + name_list(table), key);
        return s;
    }
    template <typename E, std::size_t N>
    E choice(const char* key, const mode_name_table<E, N>& table) const
    {
        return *value_of(table, name(key, table));
    }
    std::string text(const char* key) const
    {
        const json& v = at(key);
        if (!v.is_string()) fail("must be a string", key);
        return v.get<std::string>();
    }
    bool boolean(const char* key, bool fallback) const
    {
        if (!has(key)) return fallback;
        if (!m_node.at(key).is_boolean()) fail("must be true or false", key);
        return m_node.at(key).get<bool>();
    }
    std::array<double, 3> vec3(const char* key) const
    {
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3) fail("must be an array of 3 numbers", key);
        std::array<double, 3> out{};
        for (int i = 0; i < 3; ++i) out[i] = number_of(v[i], std::string(key) + "[" + std::to_string(i) + "]");
        return out;
    }
    std::array<uint32_t, 3> dims(const char* key) const
    {
        const json& v = at(key);
        if (!v.is_array() || v.size() != 3) fail("must be an array of 3 integers", key);
        std::array<uint32_t, 3> out{};
        for (int i = 0; i < 3; ++i) {
            if (!v[i].is_number_integer() || v[i].get<long long>() < 1 ||
                v[i].get<long long>() > k_max_side) {
                fail("sides must be integers in 1.." + std::to_string(k_max_side) +
                         " (the machine has 512 nodes)", key);
            }
            out[i] = v[i].get<uint32_t>();
        }
        return out;
    }
    const json& node() const { return m_node; }
    const std::string& origin() const { return m_origin; }

private:
    const json& m_node;
    std::string m_path, m_origin;
};

void read_volume(const reader& r, const std::string& base_dir, scene& s)
{
    r.allow({"file", "dims", "type", "phantom", "spacing", "window"});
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
            if (!(sp[i] > 0)) r.fail("components must be > 0", "spacing");
            s.spacing[i] = static_cast<float>(sp[i]);
        }
        s.spacing_given = true;
    }
    if (r.has("phantom") == r.has("file")) r.fail("give either \"file\" or \"phantom\"");
    if (r.has("phantom")) {
        s.volume_source = scene::source::phantom;
        s.phantom = r.text("phantom", {"shepp-logan", "radial-ball", "nested-shells", "glass-ball"});
        s.dims = r.dims("dims");
        if (r.has("type") && r.text("type") != "uint8") r.fail("a phantom is uint8", "type");
        return;
    }
    std::filesystem::path p(r.text("file"));
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    s.volume_path = p.lexically_normal().string();
    std::string name = p.filename().string();
    std::transform(name.begin(), name.end(), name.begin(), ::tolower);
    if (loader_for(name) != nullptr) {
        s.volume_source = scene::source::nrrd; // a file whose header gives dims and type
        if (r.has("dims") || r.has("type")) r.fail("this file's header gives dims and type; remove them here");
        return;
    }
    s.volume_source = scene::source::raw;
    s.dims = r.dims("dims");
    try {
        s.type = parse_voxel_type(r.text("type", {"uint8", "uint16", "int16"}));
    } catch (const volume_error& e) {
        r.fail(e.what(), "type");
    }
}

void read_lut(const reader& r, scene& s)
{
    r.allow({"index", "points"});
    s.index_name = r.has("index") ? r.name("index", k_lut_index_names) : "value";
    const json& points = r.at("points");
    if (!points.is_array() || points.empty()) r.fail("must be a non-empty array of points", "points");
    for (size_t i = 0; i < points.size(); ++i) {
        const std::string key = "points[" + std::to_string(i) + "]";
        const json& p = points[i];
        if (!p.is_array() || (p.size() != 5 && p.size() != 6)) {
            r.fail("must be [value, r, g, b, opacity] or [value, r, g, b, opacity, refractive_index]", key);
        }
        double v[6] = {0, 0, 0, 0, 0, 1.0};
        for (size_t j = 0; j < p.size(); ++j) v[j] = r.number_of(p[j], key + "[" + std::to_string(j) + "]");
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

void read_camera(const reader& r, scene& s)
{
    r.allow({"projection", "eye", "center", "up", "fov_deg", "view_height", "width", "height"});
    s.projection = r.has("projection") ? r.name("projection", k_projection_names) : "perspective";
    rv_view& v = s.view;
    const auto eye = r.vec3("eye"), center = r.vec3("center"), up = r.vec3("up");
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = static_cast<float>(eye[i]);
        v.center[i] = static_cast<float>(center[i]);
        v.up[i] = static_cast<float>(up[i]);
    }
    const double f[3] = {center[0] - eye[0], center[1] - eye[1], center[2] - eye[2]};
    const double f2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
    const double u2 = up[0] * up[0] + up[1] * up[1] + up[2] * up[2];
    if (f2 == 0.0) r.fail("eye and center are the same point", "center");
    if (u2 == 0.0) r.fail("must not be the zero vector", "up");
    const double c[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2],
                         f[0] * up[1] - f[1] * up[0]};
    if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] <= 1e-8 * f2 * u2) {
        r.fail("is (nearly) parallel to the view direction center - eye", "up");
    }
    if (s.projection == "perspective") {
        const double fov = r.number("fov_deg");
        if (!(fov > 0.0 && fov < 180.0)) r.fail("must be in (0, 180) degrees, got " + json(fov).dump(), "fov_deg");
        v.fov_deg = static_cast<float>(fov);
        v.view_height = r.has("view_height") ? static_cast<float>(r.number("view_height")) : 1.0f;
    } else {
        const double h = r.number("view_height");
        if (!(h > 0.0)) r.fail("must be > 0", "view_height");
        v.view_height = static_cast<float>(h);
        v.fov_deg = r.has("fov_deg") ? static_cast<float>(r.number("fov_deg")) : 30.0f;
        if (!(v.fov_deg > 0.0f && v.fov_deg < 180.0f)) r.fail("must be in (0, 180) degrees", "fov_deg");
    }
    v.width = r.integer("width", 1, RV_MAX_IMAGE_SIDE);
    v.height = r.integer("height", 1, RV_MAX_IMAGE_SIDE);
}

} // namespace

void set_model(scene& s, const std::string& model)
{
    const std::optional<rv_model> value = value_of(k_model_names, model);
    if (!value) throw scene_error("model \"" + model + "\" is not one of " + name_list(k_model_names));
    if (model == "discrete" && s.index_name == "interpolated") {
        throw scene_error("lut.index \"interpolated\" needs the continuous model (the discrete "
                          "model has no interpolated value)");
    }
    s.model_name = model;
    s.mode.model = *value;
}

void set_projection(scene& s, const std::string& projection)
{
    const std::optional<rv_projection> value = value_of(k_projection_names, projection);
    if (!value) {
        throw scene_error("projection \"" + projection + "\" is not one of " +
                          name_list(k_projection_names));
    }
    s.projection = projection;
    s.view.projection = *value;
}

// "raytrace": the parameters of s.5 (what ray tracing cannot be combined with: check_mode).
static void read_raytrace(const reader& top, scene& s)
{
    s.mode.raytrace = 1;
    if (!top.has("raytrace")) top.fail("is missing: ray tracing needs at least \"delta\"", "raytrace");
    const reader rt = top.child("raytrace");
    rt.allow({"delta", "max_bounces", "skip", "weighting", "reflect", "transmit"});
    const double delta = rt.number("delta");
    if (!(delta > 0)) rt.fail("must be > 0 (in the volume's value units)", "delta");
    s.raytrace.delta = static_cast<float>(delta);
    s.raytrace.max_bounces = rt.has("max_bounces") ? rt.integer("max_bounces", 0, RV_RT_MAX_BOUNCES)
                                                   : RV_RT_DEFAULT_BOUNCES;
    s.raytrace.skip = rt.has("skip") ? rt.integer("skip", 0, RV_RT_MAX_SKIP) : 1;
    const std::string w = rt.has("weighting") ? rt.name("weighting", k_weighting_names) : "fresnel";
    s.raytrace.weighting = *value_of(k_weighting_names, w);
    if (w != "fixed" && (rt.has("reflect") || rt.has("transmit"))) {
        rt.fail("only with \"weighting\": \"fixed\"", rt.has("reflect") ? "reflect" : "transmit");
    }
    if (w == "fixed") {
        const double r = rt.number("reflect"), t = rt.number("transmit");
        if (r < 0 || r > 1) rt.fail("must be in [0, 1]", "reflect");
        if (t < 0 || t > 1) rt.fail("must be in [0, 1]", "transmit");
        if (r + t > 1) rt.fail("reflect + transmit must be <= 1", "transmit");
        s.raytrace.reflect = static_cast<float>(r);
        s.raytrace.transmit = static_cast<float>(t);
    }
}

// The scene key of what rv_check_mode names: an rv_mode member, or "section".
static std::string scene_key(const std::string& field)
{
    static const std::map<std::string, std::string> keys = {
        {"model", "model"},
        {"lut_index", "lut.index"},
        {"depth_gradient_shading", "shading.depth_gradient"},
        {"shading_ambient", "shading.ambient"},
        {"shading_diffuse", "shading.diffuse"},
        {"sampling", "vmu.sampling"},
        {"memory", "vmu.memory"},
        {"count_bank_loads", "vmu.count_bank_loads"},
        {"opacity_correction", "datapath.opacity_correction"},
        {"precision", "datapath.precision"},
        {"raytrace", "mode"},
        {"section", "cross_section"}};
    const auto it = keys.find(field);
    return it == keys.end() ? field : it->second;
}

// What the driver would refuse (what ray tracing cannot be combined with), refused here with the
// driver's reason under the scene's key.
static void check_mode(const reader& top, const scene& s)
{
    const char* field = nullptr;
    const char* reason = nullptr;
    if (rv_check_mode(&s.mode, &s.section, &field, &reason) != RV_OK) {
        top.fail(reason, scene_key(field));
    }
}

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
    if (top.has("raytrace") && mode != "raytrace") top.fail("needs \"mode\": \"raytrace\"", "raytrace");
    read_lut(top.child("lut"), s);
    read_camera(top.child("camera"), s);
    if (model == "discrete" && s.index_name == "interpolated") {
        top.fail("\"interpolated\" needs the continuous model (the discrete model has no "
                 "interpolated value)", "lut.index");
    }
    set_model(s, model);
    set_projection(s, s.projection);
    s.mode.lut_index = *value_of(k_lut_index_names, s.index_name);
    if (top.has("shading")) {
        const reader sh = top.child("shading");
        sh.allow({"depth_gradient", "ambient", "diffuse"});
        s.mode.depth_gradient_shading = sh.boolean("depth_gradient", false) ? 1 : 0;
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
            if (!(v >= 1.0 && v <= RV_DRAM_TIME_MAX_PS)) t.fail("must be in 0.001 .. 1000000 ns", key);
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
            if (n[0] == 0 && n[1] == 0 && n[2] == 0) pl.fail("must not be the zero vector", "normal");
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
        dp.allow({"precision", "opacity_correction"});
        if (dp.has("precision")) s.mode.precision = dp.choice("precision", k_precision_names);
        s.mode.opacity_correction = dp.boolean("opacity_correction", false) ? 1 : 0;
    }
    if (top.has("vmu")) {
        const reader v = top.child("vmu");
        v.allow({"memory", "sampling", "count_bank_loads"});
        if (v.has("memory")) s.mode.memory = v.choice("memory", k_memory_names);
        if (v.has("sampling")) s.mode.sampling = v.choice("sampling", k_sampling_names);
        s.mode.count_bank_loads = v.boolean("count_bank_loads", false) ? 1 : 0;
    }
    if (mode == "raytrace") read_raytrace(top, s);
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
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw scene_error(path + ": not valid JSON (NaN and Infinity are not JSON numbers): " + e.what());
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
        {"lut", {{"index", "value"},
                 {"points", {{0, 0, 0, 0, 0, 1},
                             {40, 0.2, 0.3, 0.5, 0.0, 1},
                             {51, 0.35, 0.5, 0.9, 0.004, 1},
                             {64, 0.5, 0.5, 0.7, 0.004, 1},
                             {76, 1.0, 0.45, 0.1, 0.06, 1},
                             {120, 1.0, 0.6, 0.2, 0.06, 1},
                             {200, 0.9, 0.85, 0.75, 0.02, 1},
                             {255, 1.0, 0.95, 0.85, 0.03, 1}}}}},
        {"camera", {{"projection", "perspective"},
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

static volume load_unwindowed(const scene& s)
{
    switch (s.volume_source) {
    case scene::source::raw: return load_raw(s.volume_path, s.dims, s.type);
    case scene::source::nrrd: return load_volume_file(s.volume_path);
    case scene::source::phantom: break;
    }
    volume v;
    v.dims = s.dims;
    v.voxels = s.phantom == "radial-ball"     ? radial_ball(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "nested-shells" ? nested_shells(s.dims[0], s.dims[1], s.dims[2])
               : s.phantom == "glass-ball"    ? glass_ball(s.dims[0], s.dims[1], s.dims[2])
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
    const std::vector<lut_point>& pts = s.lut_points;
    for (size_t i = 0; i < entries; ++i) {
        // The table index in the data's own units (file value, then NIfTI's scaling).
        const double value = v.slope * (static_cast<double>(i) - v.value_offset) + v.intercept;
        // The first point above the value; clamped to the first and last point.
        const auto above = std::upper_bound(pts.begin(), pts.end(), value,
                                            [](double x, const lut_point& p) { return x < p.value; });
        const lut_point& a = above == pts.begin() ? pts.front() : *(above - 1);
        const lut_point& b = above == pts.end() ? pts.back() : *above;
        const double f = b.value > a.value ? std::clamp((value - a.value) / (b.value - a.value), 0.0, 1.0) : 0.0;
        auto mix = [f](double p, double q) { return static_cast<float>(p + f * (q - p)); };
        lut[i] = rv_lut_entry{mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.opacity, b.opacity),
                              mix(a.refractive_index, b.refractive_index)};
    }
    return lut;
}

} // namespace rv::host
