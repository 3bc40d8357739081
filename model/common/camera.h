// SPDX-License-Identifier: MIT
// The camera and its rays (ray generation stage, s.4.1; docs/design.md, "Coordinates"): the ray
// through each pixel, in world and in voxel-index space. SystemC-free.
#ifndef RV_MODEL_COMMON_CAMERA_H
#define RV_MODEL_COMMON_CAMERA_H

#include <cmath>
#include <cstdint>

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
