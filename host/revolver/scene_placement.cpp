// SPDX-License-Identifier: MIT
// Camera placement (scene.h, docs/scene-format.md "Camera helpers"): named views, azimuth and
// elevation about the volume's centre, and framing the volume's bounding sphere. Done once the
// volume is loaded, since a file's size and spacing are known only then.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

#include "scene.h"

namespace rv::host {

namespace {

constexpr double k_pi = 3.14159265358979323846;
// The bounding sphere fills the narrower side of the view but for this margin.
constexpr double k_fit_margin = 1.05;

struct direction {
    glm::dvec3 from_center; // where the eye is, seen from the centre (unit)
    glm::dvec3 up;
};

// LPS: +x the patient's left, +y posterior, +z superior. An anterior view looks from the front
// (-y) with the head up; superior and inferior views have the face (-y) up.
direction named(const std::string& view)
{
    if (view == "anterior") return {{0, -1, 0}, {0, 0, 1}};
    if (view == "posterior") return {{0, 1, 0}, {0, 0, 1}};
    if (view == "left") return {{1, 0, 0}, {0, 0, 1}};
    if (view == "right") return {{-1, 0, 0}, {0, 0, 1}};
    if (view == "superior") return {{0, 0, 1}, {0, -1, 0}};
    return {{0, 0, -1}, {0, -1, 0}}; // inferior
}

// Azimuth from the anterior view towards the patient's left, elevation towards superior.
direction orbit(double azimuth_deg, double elevation_deg)
{
    const double az = azimuth_deg * k_pi / 180, el = elevation_deg * k_pi / 180;
    const glm::dvec3 d(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
    // Up: superior tilted with the elevation (the screen's vertical stays in the vertical plane).
    const glm::dvec3 up(-std::sin(el) * std::sin(az), std::sin(el) * std::cos(az), std::cos(el));
    return {d, up};
}

void set3(float out[3], const glm::dvec3& v)
{
    for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

// What the placement computed must be a camera the driver takes (float32, finite): a huge
// spacing (a file's, within float's range) or a tiny field of view can put the eye beyond it.
// Refused here, naming the volume's extent, not after the upload as the driver's "view" error.
void check_placed(const scene& s, const std::array<uint32_t, 3>& dims, const glm::dvec3& center,
                  const glm::dvec3& eye)
{
    const auto in_float = [](double x) {
        return std::isfinite(x) && std::fabs(x) <= static_cast<double>(FLT_MAX);
    };
    bool ok = in_float(s.view.view_height);
    for (int i = 0; i < 3; ++i) ok = ok && in_float(center[i]) && in_float(eye[i]);
    if (ok) return;
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s: camera: placed about the volume (%u x %u x %u voxels of spacing %g, %g, "
                  "%g) the eye would be at (%g, %g, %g), beyond float's range (|x| <= 3.4e38); "
                  "give the volume a smaller \"spacing\" or the camera a \"distance\"",
                  s.name.c_str(), dims[0], dims[1], dims[2], static_cast<double>(s.spacing[0]),
                  static_cast<double>(s.spacing[1]), static_cast<double>(s.spacing[2]), eye[0],
                  eye[1], eye[2]);
    throw scene_error(text);
}

} // namespace

const std::vector<std::string>& view_names()
{
    static const std::vector<std::string> names = {"anterior", "posterior", "left",
                                                   "right",    "superior",  "inferior"};
    return names;
}

void place_camera(scene& s, const std::array<uint32_t, 3>& dims)
{
    const camera_placement& p = s.placement;
    if (!p.pending()) return;
    rv_view& v = s.view;
    const glm::dvec3 extent(dims[0] * static_cast<double>(s.spacing[0]),
                            dims[1] * static_cast<double>(s.spacing[1]),
                            dims[2] * static_cast<double>(s.spacing[2]));
    const double radius = 0.5 * glm::length(extent);
    // Framing centres the volume; a view or an orbit alone turns about the given centre, or the
    // volume's without one.
    const glm::dvec3 given(v.center[0], v.center[1], v.center[2]);
    const glm::dvec3 center = p.fit || !p.center_given ? 0.5 * extent : given;
    direction d;
    if (!p.view.empty()) {
        d = named(p.view);
    } else if (p.orbit) {
        d = orbit(p.azimuth_deg, p.elevation_deg);
    } else { // fit alone: the scene's own direction (centre to eye) and up
        const glm::dvec3 eye(v.eye[0], v.eye[1], v.eye[2]);
        if (glm::length(eye - given) == 0.0) // in float, as the driver gets them
            throw scene_error(s.name + ": camera: eye and center are the same point");
        d = {glm::normalize(eye - given), glm::dvec3(v.up[0], v.up[1], v.up[2])};
    }
    double distance = p.distance;
    if (distance == 0) {
        // The sphere inside the view cone: its narrower half-angle, vertical or horizontal.
        const double half_v = static_cast<double>(v.fov_deg) * k_pi / 360;
        const double aspect = static_cast<double>(v.width) / v.height;
        const double half = std::min(half_v, std::atan(std::tan(half_v) * aspect));
        // A parallel eye outside the volume, also about a centre of the user's own.
        distance = v.projection == RV_PERSPECTIVE
                       ? k_fit_margin * radius / std::sin(half)
                       : glm::length(center - 0.5 * extent) + radius + 1.0;
    }
    if (v.projection == RV_PARALLEL && (p.fit || !s.view_height_given)) {
        // The sphere's diameter on the narrower side.
        const double aspect = static_cast<double>(v.width) / v.height;
        v.view_height = static_cast<float>(k_fit_margin * 2.0 * radius / std::min(1.0, aspect));
        s.view_height_given = true;
    }
    check_placed(s, dims, center, center + distance * d.from_center);
    set3(v.center, center);
    set3(v.eye, center + distance * d.from_center);
    set3(v.up, d.up);
    s.placement = camera_placement{}; // placed: a second call does nothing
}

} // namespace rv::host
