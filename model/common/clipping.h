// SPDX-License-Identifier: MIT
// Cut planes and the cross-section (docs/design.md, "Cut planes" and "Cross-sections"): the ray
// generator's clipping of a ray's principal-axis samples (s.4.2.1) to the kept side of planes,
// and where a ray meets the section plane. SystemC-free.
#ifndef RV_MODEL_COMMON_CLIPPING_H
#define RV_MODEL_COMMON_CLIPPING_H

#include <algorithm>
#include <cmath>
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

namespace detail {

// Sample j's ray parameter, as the clipping computes it.
inline double clip_t(const slice_range& s, const ray_geometry& ray, int j)
{
    if (s.equal_step) return s.t0 + j;
    return (s.first + j * s.step + 0.5 - ray.origin[s.axis]) / ray.direction[s.axis];
}

// Whether every plane keeps the point at t: a + b t <= 0 along the ray for each (world point =
// index point x spacing), computed as the generator's comparators do.
inline bool clip_kept(double t, const ray_geometry& ray, const double spacing[3],
                      const plane* planes, unsigned count)
{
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
}

// The first run of kept samples among j in [j0, j1) into first and last (-1 if none yet),
// testing each; false once the run has ended.
inline bool clip_scan(const slice_range& s, const ray_geometry& ray, const double spacing[3],
                      const plane* planes, unsigned count, int j0, int j1, int& first, int& last)
{
    for (int j = j0; j < j1; ++j) {
        if (clip_kept(clip_t(s, ray, j), ray, spacing, planes, count)) {
            if (first < 0) first = j;
            last = j;
        } else if (first >= 0) {
            return false;
        }
    }
    return true;
}

inline void clip_to_run(slice_range& s, int first, int last)
{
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

} // namespace detail

// Clips `s` by testing every sample in order (the definition; clip_samples gives its result).
inline void clip_samples_by_scan(slice_range& s, const ray_geometry& ray, const double spacing[3],
                                 const plane* planes, unsigned count)
{
    if (count == 0 || s.count == 0) return;
    int first = -1, last = -1;
    detail::clip_scan(s, ray, spacing, planes, count, 0, s.count, first, last);
    detail::clip_to_run(s, first, last);
}

// Clips `s` (of the index-space ray `ray`, voxels of `spacing`) to the planes: the first run of
// samples that every plane keeps, as testing each sample in order gives it (the kept set of t is
// an interval, an intersection of half-lines, so it is the only run but where rounding decides).
// Without testing each: along the ray plane i's value is the linear a_i + b_i t, which decides
// a sample surely (kept below -E_i, removed above E_i, E_i a bound on both computations' rounding
// errors); those states change at most twice along the ray, found by bisection, and only the
// samples no plane surely removes and some plane leaves undecided (next to a plane's crossing)
// are tested. ClipSamples.* compares it with the scan on hard cases.
inline void clip_samples(slice_range& s, const ray_geometry& ray, const double spacing[3],
                         const plane* planes, unsigned count)
{
    if (count == 0 || s.count == 0) return;
    constexpr unsigned k_max_planes = 8;
    const int n = s.count;
    if (count > k_max_planes || n < 16) {
        clip_samples_by_scan(s, ray, spacing, planes, count);
        return;
    }
    // |t| over the samples: t is monotonic in j, so at one of the ends.
    const double t_max =
        std::max(std::fabs(detail::clip_t(s, ray, 0)), std::fabs(detail::clip_t(s, ray, n - 1)));
    double a[k_max_planes], b[k_max_planes], e[k_max_planes];
    for (unsigned i = 0; i < count; ++i) {
        const plane& pl = planes[i];
        double ai = 0, bi = 0, m = 0;
        for (unsigned ax = 0; ax < 3; ++ax) {
            ai += (ray.origin[ax] * spacing[ax] - pl.point[ax]) * pl.normal[ax];
            bi += ray.direction[ax] * spacing[ax] * pl.normal[ax];
            m += ((std::fabs(ray.origin[ax]) + t_max * std::fabs(ray.direction[ax])) *
                      std::fabs(spacing[ax]) +
                  std::fabs(pl.point[ax])) *
                 std::fabs(pl.normal[ax]);
        }
        // Both the comparators' sum and a + b t are within a few roundings (2^-53 each) of
        // the exact value, each by at most 8 2^-53 m; 32 2^-53 m bounds them with room.
        e[i] = 32.0 * 0x1p-53 * m + 0x1p-1000;
        a[i] = ai;
        b[i] = bi;
        if (!std::isfinite(e[i]) || !std::isfinite(ai) || !std::isfinite(bi)) {
            clip_samples_by_scan(s, ray, spacing, planes, count);
            return;
        }
    }
    // Plane i's state at sample j: -1 surely kept, +1 surely removed, 0 undecided. The state is
    // monotonic in j (t is, and so is a + b t as computed).
    auto state = [&](unsigned i, int j) {
        const double w = a[i] + b[i] * detail::clip_t(s, ray, j);
        return w < -e[i] ? -1 : (w > e[i] ? 1 : 0);
    };
    // The first j in [lo, hi) with pred(j), for a pred false then true; hi if none.
    auto first_true = [](int lo, int hi, const auto& pred) {
        while (lo < hi) {
            const int mid = lo + (hi - lo) / 2;
            if (pred(mid))
                hi = mid;
            else
                lo = mid + 1;
        }
        return lo;
    };
    // Where any plane's state changes: the samples between two of these share every state.
    int cuts[2 * k_max_planes + 2];
    unsigned cut_count = 0;
    cuts[cut_count++] = 0;
    cuts[cut_count++] = n;
    for (unsigned i = 0; i < count; ++i) {
        const int s0 = state(i, 0), s1 = state(i, n - 1);
        if (s0 == s1) continue;
        const int leave = first_true(1, n, [&](int j) { return state(i, j) != s0; });
        const int reach = first_true(leave, n, [&](int j) { return state(i, j) == s1; });
        cuts[cut_count++] = leave;
        cuts[cut_count++] = reach;
    }
    std::sort(cuts, cuts + cut_count);
    int first = -1, last = -1;
    for (unsigned c = 0; c + 1 < cut_count; ++c) {
        const int j0 = cuts[c], j1 = cuts[c + 1];
        if (j0 == j1) continue;
        bool removed = false, decided = true;
        for (unsigned i = 0; i < count && !removed; ++i) {
            const int st = state(i, j0);
            removed = st > 0;
            decided = decided && st < 0;
        }
        if (removed) { // no sample of [j0, j1) is kept
            if (first >= 0) break;
            continue;
        }
        if (decided) { // every sample of [j0, j1) is kept
            if (first < 0) first = j0;
            last = j1 - 1;
            continue;
        }
        if (!detail::clip_scan(s, ray, spacing, planes, count, j0, j1, first, last)) break;
    }
    detail::clip_to_run(s, first, last);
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
