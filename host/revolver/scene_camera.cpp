// SPDX-License-Identifier: MIT
// A scene's camera and rendering mode: the "camera" section read (its vector checks in GLM),
// the model and projection set by name (also the CLI's overrides), the "raytrace" parameters,
// and the driver's mode check reported under the scene's keys (scene.h).
#include <algorithm>
#include <cmath>
#include <map>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "mode_names.h"
#include "revolver/revolver_regs.h"
#include "scene.h"
#include "scene_reader.h"

namespace rv::host {

namespace scene_detail {

// "view", "azimuth"/"elevation"/"distance", "fit" (scene_placement.cpp does the placing).
void read_placement(const reader& r, scene& s)
{
    camera_placement& p = s.placement;
    if (r.has("view")) {
        p.view = r.text("view");
        const auto& names = view_names();
        if (std::find(names.begin(), names.end(), p.view) == names.end()) {
            std::string list;
            for (const std::string& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
            r.fail("\"" + p.view + "\" is not one of " + list, "view");
        }
    }
    p.orbit = r.has("azimuth") || r.has("elevation");
    if (p.orbit && !p.view.empty()) r.fail("give \"view\" or \"azimuth\"/\"elevation\", not both");
    if (p.orbit) {
        p.azimuth_deg = r.has("azimuth") ? r.number("azimuth") : 0.0;
        p.elevation_deg = r.has("elevation") ? r.number("elevation") : 0.0;
        if (!(std::fabs(p.elevation_deg) < 90.0))
            r.fail("must be in (-90, 90) degrees (straight up or down: use view superior or "
                   "inferior)",
                   "elevation");
    }
    if (r.has("distance")) {
        if (p.view.empty() && !p.orbit) r.fail("needs \"view\" or \"azimuth\"", "distance");
        p.distance = r.number("distance");
        if (!(p.distance > 0.0)) r.fail("must be > 0", "distance");
    }
    if (r.has("fit")) {
        if (!r.at("fit").is_boolean()) r.fail("must be true or false", "fit");
        p.fit = r.at("fit").get<bool>();
    }
    // "fit" alone, with no eye to keep the direction of: the anterior view.
    if (p.fit && p.view.empty() && !p.orbit && !r.has("eye")) p.view = "anterior";
    p.center_given = r.has("center");
}

void read_camera(const reader& r, scene& s)
{
    r.allow({"projection", "eye", "center", "up", "fov_deg", "view_height", "width", "height",
             "view", "azimuth", "elevation", "distance", "fit"});
    s.projection = r.has("projection") ? r.name("projection", k_projection_names) : "perspective";
    rv_view& v = s.view;
    read_placement(r, s);
    const camera_placement& p = s.placement;
    if (!p.view.empty() || p.orbit) {
        // The placement gives the eye and up; a centre of its own may stay.
        for (const char* key : {"eye", "up"})
            if (r.has(key))
                r.fail("remove it: \"" + std::string(p.orbit ? "azimuth" : "view") +
                           "\" places the camera",
                       key);
        if (r.has("center")) {
            const auto center = r.vec3("center");
            for (int i = 0; i < 3; ++i) v.center[i] = static_cast<float>(center[i]);
        }
    } else {
        const auto eye = r.vec3("eye"), center = r.vec3("center"), up = r.vec3("up");
        for (int i = 0; i < 3; ++i) {
            v.eye[i] = static_cast<float>(eye[i]);
            v.center[i] = static_cast<float>(center[i]);
            v.up[i] = static_cast<float>(up[i]);
        }
        // In double, as read. glm::dot sums x, y, z in that order and glm::cross's products are
        // the hand-written ones (operands swapped, which is exact), so the checks are
        // bit-identical.
        const glm::dvec3 u(glm::make_vec3(up.data()));
        const glm::dvec3 f = glm::make_vec3(center.data()) - glm::make_vec3(eye.data());
        const double f2 = glm::dot(f, f);
        const double u2 = glm::dot(u, u);
        if (f2 == 0.0) r.fail("eye and center are the same point", "center");
        if (u2 == 0.0) r.fail("must not be the zero vector", "up");
        const glm::dvec3 c = glm::cross(f, u);
        if (glm::dot(c, c) <= 1e-8 * f2 * u2) {
            r.fail("is (nearly) parallel to the view direction center - eye", "up");
        }
    }
    if (s.projection == "perspective") {
        const double fov = r.number("fov_deg");
        if (!(fov > 0.0 && fov < 180.0))
            r.fail("must be in (0, 180) degrees, got " + json(fov).dump(), "fov_deg");
        v.fov_deg = static_cast<float>(fov);
        s.view_height_given = r.has("view_height");
        v.view_height = s.view_height_given ? static_cast<float>(r.number("view_height")) : 1.0f;
    } else if (!r.has("view_height") && s.placement.pending()) {
        v.view_height = 1.0f; // the placement frames the volume (place_camera)
        v.fov_deg = 30.0f;
    } else {
        const double h = r.number("view_height");
        if (!(h > 0.0)) r.fail("must be > 0", "view_height");
        v.view_height = static_cast<float>(h);
        s.view_height_given = true;
        v.fov_deg = r.has("fov_deg") ? static_cast<float>(r.number("fov_deg")) : 30.0f;
        if (!(v.fov_deg > 0.0f && v.fov_deg < 180.0f))
            r.fail("must be in (0, 180) degrees", "fov_deg");
    }
    v.width = r.integer("width", 1, RV_MAX_IMAGE_SIDE);
    v.height = r.integer("height", 1, RV_MAX_IMAGE_SIDE);
}

void read_raytrace(const reader& top, scene& s)
{
    s.mode.raytrace = 1;
    if (!top.has("raytrace"))
        top.fail("is missing: ray tracing needs at least \"delta\"", "raytrace");
    const reader rt = top.child("raytrace");
    rt.allow({"delta", "max_bounces", "skip", "weighting", "reflect", "transmit", "normals",
              "supersample"});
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
    // The what-ifs beside the paper's ray tracing (docs/design.md, "Ray-tracing what-ifs").
    s.raytrace.normals = *value_of(
        k_normals_names, rt.has("normals") ? rt.name("normals", k_normals_names) : "parallel-rays");
    s.raytrace.supersample =
        rt.has("supersample") ? rt.integer("supersample", 1, RV_RT_MAX_SUPERSAMPLE) : 1;
}

// The scene key of what rv_check_mode names: an rv_mode member, or "section".
std::string scene_key(const std::string& field)
{
    static const std::map<std::string, std::string> keys = {
        {"model", "model"},
        {"lut_index", "lut.index"},
        {"depth_gradient_shading", "shading.depth_gradient"},
        {"shading_ambient", "shading.ambient"},
        {"shading_diffuse", "shading.diffuse"},
        {"gradient_shading", "shading.gradient"},
        {"shading_specular", "shading.specular"},
        {"shading_shininess", "shading.shininess"},
        {"light", "shading.light"},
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

void check_mode(const reader& top, const scene& s)
{
    const char* field = nullptr;
    const char* reason = nullptr;
    if (rv_check_mode(&s.mode, &s.section, &field, &reason) != RV_OK) {
        top.fail(reason, scene_key(field));
    }
}

} // namespace scene_detail

void set_model(scene& s, const std::string& model)
{
    const std::optional<rv_model> value = value_of(k_model_names, model);
    if (!value)
        throw scene_error("model \"" + model + "\" is not one of " + name_list(k_model_names));
    if (model == "discrete" && s.index_name == "interpolated") {
        throw scene_error("lut.index \"interpolated\" needs the continuous model (the discrete "
                          "model has no interpolated value)");
    }
    s.model_name = model;
    s.mode.model = *value;
}

void check_overridden_mode(const scene& s, const std::string& what)
{
    const char* field = nullptr;
    const char* reason = nullptr;
    if (rv_check_mode(&s.mode, &s.section, &field, &reason) != RV_OK)
        throw scene_error(s.name + " with " + what + ": " + scene_detail::scene_key(field) + ": " +
                          reason);
}

void set_raytrace_normals(scene& s, const std::string& normals)
{
    const std::optional<rv_normals> value = value_of(k_normals_names, normals);
    if (!value) {
        throw scene_error("normals \"" + normals + "\" is not one of " +
                          name_list(k_normals_names));
    }
    if (!s.mode.raytrace)
        throw scene_error(s.name +
                          " with --normals: needs a ray-traced scene (\"mode\": \"raytrace\")");
    s.raytrace.normals = *value;
}

void set_raytrace_supersample(scene& s, uint32_t k)
{
    if (k < 1 || k > RV_RT_MAX_SUPERSAMPLE)
        throw scene_error("supersample " + std::to_string(k) + " is not in 1.." +
                          std::to_string(RV_RT_MAX_SUPERSAMPLE));
    if (!s.mode.raytrace) {
        throw scene_error(s.name +
                          " with --supersample: needs a ray-traced scene (\"mode\": \"raytrace\")");
    }
    s.raytrace.supersample = k;
}

void check_raytrace_rows(const scene& s, const std::string& what)
{
    const uint64_t k = s.raytrace.supersample > 1 ? s.raytrace.supersample : 1;
    if (!s.mode.raytrace || uint64_t{s.view.width} * k * k <= RV_RT_MAX_ROW_RAYS) return;
    throw scene_error(s.name + what + ": raytrace.supersample " + std::to_string(k) + " (" +
                      std::to_string(k * k) + " rays a pixel) on an image " +
                      std::to_string(s.view.width) + " pixels wide is " +
                      std::to_string(s.view.width * k * k) + " primary rays a row, more than the " +
                      std::to_string(RV_RT_MAX_ROW_RAYS) +
                      " a row holds: a narrower image or fewer rays a pixel");
}

void set_projection(scene& s, const std::string& projection)
{
    const std::optional<rv_projection> value = value_of(k_projection_names, projection);
    if (!value) {
        throw scene_error("projection \"" + projection + "\" is not one of " +
                          name_list(k_projection_names));
    }
    // A perspective camera made parallel (--projection) without a view height of its own frames
    // at the centre what the perspective camera framed there: 2 |center - eye| tan(fov / 2).
    if (*value == RV_PARALLEL && !s.view_height_given && !s.placement.pending()) {
        const glm::dvec3 f =
            glm::dvec3(glm::make_vec3(s.view.center)) - glm::dvec3(glm::make_vec3(s.view.eye));
        const double half =
            static_cast<double>(s.view.fov_deg) * 0.5 * 3.14159265358979323846 / 180.0;
        s.view.view_height = static_cast<float>(2.0 * glm::length(f) * std::tan(half));
        s.view_height_given = true;
    }
    s.projection = projection;
    s.view.projection = *value;
}

} // namespace rv::host
