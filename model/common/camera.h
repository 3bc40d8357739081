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
inline ray_geometry camera_ray(const camera& cam, uint32_t c, uint32_t w)
{
    const vec3 f = normalize(cam.center - cam.eye);
    const vec3 r = normalize(glm::cross(f, cam.up));
    const vec3 u = glm::cross(r, f);
    const double sx = 2.0 * (c + 0.5) / cam.width - 1.0;
    const double sy = 1.0 - 2.0 * (w + 0.5) / cam.height;
    const double aspect = static_cast<double>(cam.width) / cam.height;
    if (cam.perspective) {
        const double t = std::tan(cam.fov_deg * 0.5 * 3.14159265358979323846 / 180.0);
        return {cam.eye, normalize(f + (r * (sx * t * aspect) + u * (sy * t)))};
    }
    const double h = cam.view_height * 0.5;
    return {cam.eye + (r * (sx * h * aspect) + u * (sy * h)), f};
}

} // namespace rv::eq

#endif
