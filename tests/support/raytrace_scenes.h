// SPDX-License-Identifier: MIT
// The ray-tracing tests' scenes (s.5): balls, glass LUTs, views, Fresnel parameters, a glass
// half-space. No platform and no phantoms: the model tests use them as well as the e2e ones.
#ifndef RV_TESTS_SUPPORT_RAYTRACE_SCENES_H
#define RV_TESTS_SUPPORT_RAYTRACE_SCENES_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "revolver/revolver.h"
#include "support/scene.h"

namespace rv::test {

// A ball of radius `radius` about `centre`, value `inside` (0 outside). `antialiased`: each
// voxel holds the share of it inside the ball, estimated from the distance of its centre
// (partial-volume data, as a scanner measures it).
inline std::vector<uint8_t> ball(uint32_t n, double cx, double cy, double cz, double radius,
                                 uint8_t inside, bool antialiased)
{
    std::vector<uint8_t> v(static_cast<size_t>(n) * n * n);
    for (uint32_t z = 0; z < n; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const double d =
                    std::sqrt((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) +
                              (z + 0.5 - cz) * (z + 0.5 - cz));
                const double share = antialiased ? std::clamp(radius - d + 0.5, 0.0, 1.0)
                                                 : (d <= radius ? 1.0 : 0.0);
                v[x + static_cast<size_t>(n) * (y + static_cast<size_t>(n) * z)] =
                    static_cast<uint8_t>(std::lround(inside * share));
            }
    return v;
}

// Clear everywhere; refractive index 1 below `glass_from`, `index` from it on.
inline std::vector<rv_lut_entry> glass_lut(unsigned glass_from, float index,
                                           float glass_opacity = 0.0f)
{
    std::vector<rv_lut_entry> lut(256);
    for (unsigned i = 0; i < 256; ++i) {
        const bool glass = i >= glass_from;
        lut[i] = rv_lut_entry{0.2f + 0.6f * i / 255.0f, 0.5f, 1.0f - 0.6f * i / 255.0f,
                              glass ? glass_opacity : 0.0f, glass ? index : 1.0f};
    }
    return lut;
}

inline rv_view parallel_view(uint32_t n, const float eye[3], uint32_t pixels, float height)
{
    rv_view v{};
    v.projection = RV_PARALLEL;
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = eye[i];
        v.center[i] = n / 2.0f;
    }
    v.up[2] = 1;
    v.view_height = height;
    v.width = v.height = pixels;
    v.background[0] = 0.1f;
    v.background[1] = 0.2f;
    v.background[2] = 0.3f;
    return v;
}

inline rv_raytrace fresnel(float delta, uint32_t bounces = 3)
{
    return rv_raytrace{delta, bounces, 1, RV_WEIGHT_FRESNEL, 0.0f, 0.0f, RV_NORMALS_PARALLEL_RAYS,
                       1};
}

inline rv_view perspective_view(const float eye[3], const float centre[3], uint32_t pixels,
                                float fov)
{
    rv_view v{};
    v.projection = RV_PERSPECTIVE;
    for (int i = 0; i < 3; ++i) {
        v.eye[i] = eye[i];
        v.center[i] = centre[i];
    }
    v.up[2] = 1;
    v.fov_deg = fov;
    v.width = v.height = pixels;
    v.background[0] = 0.1f;
    v.background[1] = 0.2f;
    v.background[2] = 0.3f;
    return v;
}

// A LUT with a translucent cloud from 20 to 110 and glass of index 1.5 from 200 on.
inline std::vector<rv_lut_entry> cloud_and_glass_lut()
{
    std::vector<rv_lut_entry> lut(256);
    for (unsigned i = 0; i < 256; ++i) {
        const float f = i / 255.0f;
        if (i >= 200)
            lut[i] = rv_lut_entry{0.9f, 0.95f, 1.0f, 0.003f, 1.5f};
        else if (i >= 20 && i <= 110)
            lut[i] = rv_lut_entry{f * 3, 0.5f, 1 - f * 2, 0.05f, 1.0f};
        else
            lut[i] = rv_lut_entry{0, 0, 0, 0, 1.0f};
    }
    return lut;
}

// A half-space of value 200 (x >= 32 in a 64^3 volume, the rest 0) and the view from -x tilted
// by `tilt_deg` about z, parallel rays through the middle.
inline scene slab_scene(float tilt_deg, float glass_index)
{
    const uint32_t n = 64;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(n) * n * n, 0);
    for (uint32_t z = 0; z < n; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 32; x < n; ++x)
                s.voxels[x + n * (y + static_cast<size_t>(n) * z)] = 200;
    s.lut = glass_lut(100, glass_index);
    const double a = tilt_deg * 3.14159265358979323846 / 180;
    const float eye[3] = {static_cast<float>(32 - 200 * std::cos(a)),
                          static_cast<float>(32 - 200 * std::sin(a)), 32};
    s.view = parallel_view(n, eye, 16, 16);
    s.mode.raytrace = 1;
    return s;
}

} // namespace rv::test

#endif
