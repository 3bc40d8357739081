// SPDX-License-Identifier: MIT
// The shading stage (s.4.1): depth-gradient shading from the VCP tree's depth channel
// (docs/design.md, "Depth-gradient shading") and the pixel of (K, A) over the background.
// SystemC-free.
#ifndef RV_MODEL_COMMON_SHADING_H
#define RV_MODEL_COMMON_SHADING_H

#include <cmath>

#include "common/camera.h"
#include "common/compositing.h"
#include "common/vec3.h"

namespace rv::eq {

// ---------------------------------------------------------------------------------------------
// Shading stage (s.4.1): depth-gradient shading (docs/design.md, "Depth-gradient shading").
// A pixel's depth is its opacity-weighted mean ray parameter t = D / (1 - A); its surface point
// is origin + t direction. The normal is the cross product of the surface's tangents along the
// image row and column, taken from the neighbouring pixels' points, and the diffuse term uses a
// light at the eye: factor = ambient + diffuse |n . d|.
// ---------------------------------------------------------------------------------------------
constexpr float k_depth_min_opacity = 1.0f / 256.0f; // below this a pixel has no depth

struct surface_point {
    bool valid;
    vec3 p, dir;
};

// `ray` in voxel-index space (index_ray); the point and direction come back in world space.
inline surface_point surface_of(const ray_geometry& ray, const kad& composited,
                                const double spacing[3])
{
    const vec3 dir{ray.direction.x * spacing[0], ray.direction.y * spacing[1],
                   ray.direction.z * spacing[2]};
    const float opacity = 1.0f - composited.c.alpha;
    if (!(opacity >= k_depth_min_opacity)) return surface_point{false, ray.origin, dir};
    const double t = static_cast<double>(composited.d) / opacity;
    const vec3 p = ray.origin + ray.direction * t;
    return surface_point{true, {p.x * spacing[0], p.y * spacing[1], p.z * spacing[2]}, dir};
}

// The difference across a row or column of three pixels, per pixel of distance: central where
// both ends have a depth, one-sided where only one end and the centre have.
inline bool tangent(const surface_point* before, const surface_point* centre,
                    const surface_point* after, vec3& out)
{
    auto ok = [](const surface_point* p) { return p != nullptr && p->valid; };
    if (ok(before) && ok(after))
        out = (after->p - before->p) * 0.5;
    else if (ok(centre) && ok(after))
        out = after->p - centre->p;
    else if (ok(before) && ok(centre))
        out = centre->p - before->p;
    else
        return false;
    return true;
}

// The factor the pixel's colour K is multiplied by. window[r][c] is the pixel at row w - 1 + r,
// column c - 1 + c around the shaded pixel window[1][1] (null outside the image). The tangents
// are Sobel-weighted (1, 2, 1) over the three rows and the three columns, which averages out the
// slice-to-slice noise of the depth image.
inline float shade_factor(const surface_point* const window[3][3], float ambient, float diffuse)
{
    const surface_point* centre = window[1][1];
    if (!centre->valid) return 1.0f; // nothing opaque: the pixel is background, left untouched
    vec3 du{0, 0, 0}, dv{0, 0, 0};
    bool have_u = false, have_v = false;
    for (int k = 0; k < 3; ++k) {
        const double weight = k == 1 ? 2.0 : 1.0;
        vec3 t;
        if (tangent(window[k][0], window[k][1], window[k][2], t)) {
            du += t * weight;
            have_u = true;
        }
        if (tangent(window[0][k], window[1][k], window[2][k], t)) {
            dv += t * weight;
            have_v = true;
        }
    }
    if (!have_u || !have_v) return ambient + diffuse; // an isolated pixel: facing the viewer
    const vec3 n = glm::cross(du, dv);
    const double len = glm::length(n);
    if (!(len > 0.0)) return ambient + diffuse;
    const double cos_angle = std::fabs(glm::dot(n, centre->dir)) / len;
    return ambient + diffuse * static_cast<float>(cos_angle);
}

// ---------------------------------------------------------------------------------------------
// Gradient (Phong) shading, a what-if unit (docs/design.md, "Gradient shading"): each sample's
// leaf is shaded by the volume's gradient there, g = central differences of the sampled field
// one voxel either side along each axis (per voxel index), before the tree composites it.
// Two-sided, with a halfway vector (Blinn-Phong): with n = g / |g| in world space, l the
// direction to the light and v the direction to the eye,
//   K' = K (ambient + diffuse |n . l|) + specular |n . h|^shininess (1 - alpha),
// h = (l + v) / |l + v|; alpha (the transparency) is unchanged. The highlight is weighted by the
// sample's opacity so that a clear sample stays clear. A zero gradient (a flat region) has no
// surface: K' = K (ambient + diffuse), no highlight.
// ---------------------------------------------------------------------------------------------
struct gradient_light {
    float ambient = 0.3f, diffuse = 0.7f, specular = 0.2f, shininess = 20.0f;
    float light[3] = {0.0f, 0.0f, 0.0f}; // towards the light, world space; 0: a headlight
    double spacing[3] = {1.0, 1.0, 1.0}; // world units per voxel
};

// `g` the gradient per voxel index (x, y, z), `direction` the ray's in voxel-index space.
inline ka gradient_shade(const gradient_light& p, const float g[3], const vec3& direction,
                         const ka& leaf)
{
    // d/dworld = d/dindex / spacing; a direction's world components are index ones x spacing.
    const vec3 n{g[0] / p.spacing[0], g[1] / p.spacing[1], g[2] / p.spacing[2]};
    const double n_len = glm::length(n);
    if (!(n_len > 0.0) || !std::isfinite(n_len)) {
        const float f = p.ambient + p.diffuse;
        return ka{leaf.r * f, leaf.g * f, leaf.b * f, leaf.alpha};
    }
    const vec3 to_eye = -glm::normalize(
        vec3{direction.x * p.spacing[0], direction.y * p.spacing[1], direction.z * p.spacing[2]});
    const vec3 light{p.light[0], p.light[1], p.light[2]};
    const bool headlight = light.x == 0.0 && light.y == 0.0 && light.z == 0.0;
    const vec3 to_light = headlight ? to_eye : glm::normalize(light);
    const vec3 unit_n = n / n_len;
    const double diffuse = std::fabs(glm::dot(unit_n, to_light));
    const vec3 half = to_light + to_eye;
    const double half_len = glm::length(half);
    const double facing = half_len > 0.0 ? std::fabs(glm::dot(unit_n, half)) / half_len : 0.0;
    const float f = p.ambient + p.diffuse * static_cast<float>(diffuse);
    const float highlight = p.specular *
                            static_cast<float>(std::pow(facing, static_cast<double>(p.shininess))) *
                            (1.0f - leaf.alpha);
    return ka{leaf.r * f + highlight, leaf.g * f + highlight, leaf.b * f + highlight, leaf.alpha};
}

// The pixel (s.4.1, docs/design.md): RGB = factor K + A background, alpha = 1 - A.
inline void pixel_of(const ka& p, float factor, const float background[3], float out[4])
{
    out[0] = factor * p.r + p.alpha * background[0];
    out[1] = factor * p.g + p.alpha * background[1];
    out[2] = factor * p.b + p.alpha * background[2];
    out[3] = 1.0f - p.alpha;
}

} // namespace rv::eq

#endif
