// SPDX-License-Identifier: MIT
// Cut planes and the cross-section (docs/design.md, "Cut planes" and "Cross-sections"): the ray
// generator's clipping of a ray's principal-axis samples (s.4.2.1) to the kept side of planes,
// and where a ray meets the section plane. SystemC-free.
#ifndef RV_MODEL_COMMON_CLIPPING_H
#define RV_MODEL_COMMON_CLIPPING_H

#include <cstdint>

#include "common/camera.h"
#include "common/sampling.h"
#include "common/vec3.h"

namespace rv::eq {

// ---------------------------------------------------------------------------------------------
// Cut planes (docs/design.md, "Cut planes"): a plane (point q, normal n, world coordinates)
// removes the side its normal points to, keeping (p - q) . n <= 0. The ray generator clips each
// ray's samples to the t interval all planes keep; the samples stay contiguous along the ray.
// ---------------------------------------------------------------------------------------------
struct plane {
    vec3 point, normal;
};

// Clips `s` (of the index-space ray `ray`, voxels of `spacing`) to the planes.
inline void clip_samples(slice_range& s, const ray_geometry& ray, const double spacing[3],
                         const plane* planes, unsigned count)
{
    if (count == 0 || s.count == 0) return;
    // Each plane keeps a + b t <= 0 along the ray (world point = index point x spacing).
    auto kept = [&](double t) {
        for (unsigned i = 0; i < count; ++i) {
            const plane& pl = planes[i];
            double v = 0;
            for (unsigned ax = 0; ax < 3; ++ax) {
                v += ((ray.origin[ax] + t * ray.direction[ax]) * spacing[ax] - pl.point[ax]) *
                     pl.normal[ax];
            }
            if (v > 0) return false;
        }
        return true;
    };
    // The kept set of t is an interval (an intersection of half-lines), so the kept samples are
    // a contiguous run: find it by testing each sample in order, as the generator's comparators
    // would, and keep the first run.
    int first = -1, last = -1;
    for (int j = 0; j < s.count; ++j) {
        double t;
        if (s.equal_step)
            t = s.t0 + j;
        else
            t = (s.first + j * s.step + 0.5 - ray.origin[s.axis]) / ray.direction[s.axis];
        if (kept(t)) {
            if (first < 0) first = j;
            last = j;
        } else if (first >= 0) {
            break;
        }
    }
    if (first < 0) {
        s.count = 0;
        return;
    }
    if (s.equal_step)
        s.t0 += first;
    else
        s.first += first * s.step;
    s.count = last - first + 1;
}

// ---------------------------------------------------------------------------------------------
// Cross-section (docs/design.md, "Cross-sections"): the plane's sample on a ray is where the ray
// meets it, at t >= 0, inside the volume's extent.
// ---------------------------------------------------------------------------------------------
inline bool section_hit(const ray_geometry& ray, const double spacing[3], const plane& pl,
                        const uint32_t dims[3], double& t, vec3& point)
{
    double a = 0, b = 0;
    for (unsigned ax = 0; ax < 3; ++ax) {
        a += (ray.origin[ax] * spacing[ax] - pl.point[ax]) * pl.normal[ax];
        b += ray.direction[ax] * spacing[ax] * pl.normal[ax];
    }
    if (b == 0.0) return false;
    t = -a / b;
    if (!(t >= 0.0)) return false;
    point = ray.origin + ray.direction * t;
    for (unsigned ax = 0; ax < 3; ++ax) {
        if (!(point[ax] >= 0.0 && point[ax] <= dims[ax])) return false;
    }
    return true;
}

// Over the volume: the samples on the ray's own side of the section are removed.
inline void clip_to_behind(slice_range& s, const ray_geometry& ray, const double spacing[3],
                           const plane& pl)
{
    double a = 0;
    for (unsigned ax = 0; ax < 3; ++ax)
        a += (ray.origin[ax] * spacing[ax] - pl.point[ax]) * pl.normal[ax];
    const plane facing{pl.point, a > 0 ? pl.normal : pl.normal * -1.0};
    clip_samples(s, ray, spacing, &facing, 1);
}

} // namespace rv::eq

#endif
