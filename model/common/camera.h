// SPDX-License-Identifier: MIT
// The camera and its rays (ray generation stage, s.4.1; docs/design.md, "Coordinates"): the ray
// through each pixel, in world and in voxel-index space. SystemC-free.
#ifndef RV_MODEL_COMMON_CAMERA_H
#define RV_MODEL_COMMON_CAMERA_H

#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "common/vec3.h"

namespace rv::eq {

// ---------------------------------------------------------------------------------------------
// Camera (docs/design.md, "Coordinates"): world = voxel index space, gluLookAt conventions.
// ---------------------------------------------------------------------------------------------
struct camera {
    bool perspective;
    vec3 eye, center, up;
    double fov_deg, view_height;
    uint32_t width, height;
};

struct ray_geometry {
    vec3 origin, direction; // direction has unit length in world space
};

// A world ray in voxel-index space, for voxels of `spacing` world units (docs/coordinates.md):
// origin and direction divided by the spacing. The direction is not renormalised, so the ray
// parameter t stays the world distance; principal axis and slices are the voxel grid's.
inline ray_geometry index_ray(const ray_geometry& world, const double spacing[3])
{
    return ray_geometry{
        {world.origin.x / spacing[0], world.origin.y / spacing[1], world.origin.z / spacing[2]},
        {world.direction.x / spacing[0], world.direction.y / spacing[1],
         world.direction.z / spacing[2]}};
}

// The ray through pixel (column c, row w); row 0 is the top.
// What every ray of a camera shares: its axes and the half-angle's tangent, computed once per
// row rather than per pixel (the rays' bits are the same). `b` must be basis_of(cam).
struct camera_basis {
    vec3 f, r, u;    // forward, right, up, unit length
    double tan_half; // perspective: tan(fov / 2)
    double aspect;   // width / height
};

inline camera_basis basis_of(const camera& cam)
{
    camera_basis b;
    b.f = normalize(cam.center - cam.eye);
    b.r = normalize(glm::cross(b.f, cam.up));
    b.u = glm::cross(b.r, b.f);
    b.tan_half = std::tan(cam.fov_deg * 0.5 * 3.14159265358979323846 / 180.0);
    b.aspect = static_cast<double>(cam.width) / cam.height;
    return b;
}

// The ray through image point (x, y) in pixel units: pixel (c, w) spans x in [c, c + 1) and y in
// [w, w + 1), its centre at (c + 0.5, w + 0.5).
inline ray_geometry camera_ray_at(const camera& cam, const camera_basis& b, double x, double y)
{
    const double sx = 2.0 * x / cam.width - 1.0;
    const double sy = 1.0 - 2.0 * y / cam.height;
    if (cam.perspective) {
        const double t = b.tan_half;
        return {cam.eye, normalize(b.f + (b.r * (sx * t * b.aspect) + b.u * (sy * t)))};
    }
    const double h = cam.view_height * 0.5;
    return {cam.eye + (b.r * (sx * h * b.aspect) + b.u * (sy * h)), b.f};
}

// index_ray(camera_ray(cam, b, c, w), spacing) for the pixels c = c0 .. c1 - 1 of row w, into
// out[c - c0]: the same operations in the same order (the same bits; CameraRays.* tests), laid
// out so that the compiler computes several rays per instruction and the rays' divisions and
// square roots overlap, where one ray at a time waits for each. At most k_ray_block pixels.
constexpr uint32_t k_ray_block = 64;
inline void index_rays(const camera& cam, const camera_basis& b, const double spacing[3],
                       uint32_t c0, uint32_t c1, uint32_t w, ray_geometry* out)
{
    const uint32_t n = c1 - c0;
    double x[k_ray_block], y[k_ray_block], z[k_ray_block];
    const double sy = 1.0 - 2.0 * (w + 0.5) / cam.height;
    const bool unit = spacing[0] == 1.0 && spacing[1] == 1.0 && spacing[2] == 1.0;
    if (cam.perspective) {
        const double t = b.tan_half;
        const double up = sy * t;
        uint32_t i = 0;
#if defined(__SSE2__)
        // Two rays per instruction, each lane the scalar loop's operations in its order (the
        // compiler does not vectorise that loop: std::sqrt may set errno).
        for (; i + 1 < n; i += 2) {
            const __m128d col = _mm_set_pd(c0 + i + 1.0, c0 + i + 0.0);
            const __m128d sx = _mm_sub_pd(
                _mm_div_pd(_mm_mul_pd(_mm_set1_pd(2.0), _mm_add_pd(col, _mm_set1_pd(0.5))),
                           _mm_set1_pd(cam.width)),
                _mm_set1_pd(1.0));
            const __m128d right = _mm_mul_pd(_mm_mul_pd(sx, _mm_set1_pd(t)), _mm_set1_pd(b.aspect));
            auto comp = [&](double f, double r, double u) {
                return _mm_add_pd(_mm_set1_pd(f), _mm_add_pd(_mm_mul_pd(_mm_set1_pd(r), right),
                                                             _mm_set1_pd(u * up)));
            };
            const __m128d vx = comp(b.f.x, b.r.x, b.u.x), vy = comp(b.f.y, b.r.y, b.u.y),
                          vz = comp(b.f.z, b.r.z, b.u.z);
            const __m128d len = _mm_sqrt_pd(
                _mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy)), _mm_mul_pd(vz, vz)));
            const __m128d inv = _mm_div_pd(_mm_set1_pd(1.0), len);
            const __m128d pos = _mm_cmpgt_pd(len, _mm_setzero_pd());
            auto unit_of = [&](__m128d v) {
                return _mm_or_pd(_mm_and_pd(pos, _mm_mul_pd(v, inv)), _mm_andnot_pd(pos, v));
            };
            _mm_storeu_pd(x + i, unit_of(vx));
            _mm_storeu_pd(y + i, unit_of(vy));
            _mm_storeu_pd(z + i, unit_of(vz));
        }
#endif
        for (; i < n; ++i) {
            const double sx = 2.0 * ((c0 + i) + 0.5) / cam.width - 1.0;
            const double right = sx * t * b.aspect;
            // b.f + (b.r right + b.u up), then normalize: a (1 / |a|) where |a| > 0.
            const double vx = b.f.x + (b.r.x * right + b.u.x * up);
            const double vy = b.f.y + (b.r.y * right + b.u.y * up);
            const double vz = b.f.z + (b.r.z * right + b.u.z * up);
            const double len = std::sqrt((vx * vx + vy * vy) + vz * vz);
            const double inv = 1.0 / len;
            x[i] = len > 0 ? vx * inv : vx;
            y[i] = len > 0 ? vy * inv : vy;
            z[i] = len > 0 ? vz * inv : vz;
        }
        const vec3 origin =
            unit ? cam.eye
                 : vec3{cam.eye.x / spacing[0], cam.eye.y / spacing[1], cam.eye.z / spacing[2]};
        if (!unit) {
            for (uint32_t i = 0; i < n; ++i) {
                x[i] /= spacing[0];
                y[i] /= spacing[1];
                z[i] /= spacing[2];
            }
        }
        for (uint32_t i = 0; i < n; ++i) out[i] = ray_geometry{origin, {x[i], y[i], z[i]}};
        return;
    }
    const double h = cam.view_height * 0.5;
    const double up = sy * h;
    for (uint32_t i = 0; i < n; ++i) {
        const double sx = 2.0 * ((c0 + i) + 0.5) / cam.width - 1.0;
        const double right = sx * h * b.aspect;
        // cam.eye + (b.r right + b.u up)
        x[i] = cam.eye.x + (b.r.x * right + b.u.x * up);
        y[i] = cam.eye.y + (b.r.y * right + b.u.y * up);
        z[i] = cam.eye.z + (b.r.z * right + b.u.z * up);
        if (!unit) {
            x[i] /= spacing[0];
            y[i] /= spacing[1];
            z[i] /= spacing[2];
        }
    }
    const vec3 direction =
        unit ? b.f : vec3{b.f.x / spacing[0], b.f.y / spacing[1], b.f.z / spacing[2]};
    for (uint32_t i = 0; i < n; ++i) out[i] = ray_geometry{{x[i], y[i], z[i]}, direction};
}

// The ray through the centre of pixel (c, w).
inline ray_geometry camera_ray(const camera& cam, const camera_basis& b, uint32_t c, uint32_t w)
{
    return camera_ray_at(cam, b, c + 0.5, w + 0.5);
}

inline ray_geometry camera_ray(const camera& cam, uint32_t c, uint32_t w)
{
    return camera_ray(cam, basis_of(cam), c, w);
}

} // namespace rv::eq

#endif
