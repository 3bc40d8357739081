// SPDX-License-Identifier: MIT
// The VMU's reads (s.4.2.2, Figs. 4-5): a ray's sample on one slice, discrete (the voxel it
// crosses) or continuous (bilinear in the 4 voxels around it, s.4.2.3), and an equal-step
// sample between slices. SystemC-free.
#ifndef RV_MODEL_COMMON_VMU_READ_H
#define RV_MODEL_COMMON_VMU_READ_H

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/sampling.h"
#include "common/vec3.h"

namespace rv::eq {

// Bilinear weights of the 4 slice values around (fx, fy) in [0, 1)^2 (corrected form of s.4.2.3,
// whose first weight the paper misprints): v0 = (0,0), v1 = (1,0), v2 = (0,1), v3 = (1,1).
inline float bilinear(float v0, float v1, float v2, float v3, float fx, float fy)
{
    return (1 - fx) * (1 - fy) * v0 + fx * (1 - fy) * v1 + (1 - fx) * fy * v2 + fx * fy * v3;
}

// ---------------------------------------------------------------------------------------------
// VMU node read (s.4.2.2): the sample of a ray on one slice, from that slice's voxels.
// `voxel(iu, iv)` returns the slice's value at (iu, iv); nu, nv are the slice's sides.
// ---------------------------------------------------------------------------------------------
template <class Fetch>
// Forced inline: the beam's inner loop calls it for every sample.
[[gnu::always_inline]] inline float slice_sample(const Fetch& voxel, double pu, double pv, int nu,
                                                 int nv, bool continuous)
{
    if (!continuous) {
        // The voxel whose cell [i, i+1) holds the point; the far face belongs to the last cell.
        const int iu = std::clamp(static_cast<int>(std::floor(pu)), 0, nu - 1);
        const int iv = std::clamp(static_cast<int>(std::floor(pv)), 0, nv - 1);
        return static_cast<float>(voxel(iu, iv));
    }
    // Grid value (i, j) sits at (i + 0.5, j + 0.5); at the edge the nearest grid values repeat.
    const double gu = pu - 0.5, gv = pv - 0.5;
    const double fu_floor = std::floor(gu), fv_floor = std::floor(gv);
    const float fu = static_cast<float>(gu - fu_floor), fv = static_cast<float>(gv - fv_floor);
    const int u0 = std::clamp(static_cast<int>(fu_floor), 0, nu - 1);
    const int u1 = std::clamp(static_cast<int>(fu_floor) + 1, 0, nu - 1);
    const int v0 = std::clamp(static_cast<int>(fv_floor), 0, nv - 1);
    const int v1 = std::clamp(static_cast<int>(fv_floor) + 1, 0, nv - 1);
    return bilinear(static_cast<float>(voxel(u0, v0)), static_cast<float>(voxel(u1, v0)),
                    static_cast<float>(voxel(u0, v1)), static_cast<float>(voxel(u1, v1)), fu, fv);
}

// An equal-step sample at point p (not on a slice plane): discrete, the voxel whose cell holds p;
// continuous, trilinear between the two slices of the principal axis around p, each bilinear as
// in slice_sample. `voxel(k, iu, iv)` reads slice k of the principal axis.
template <class Fetch3>
inline float point_sample(const Fetch3& voxel, const vec3& p, const slice_range& s,
                          const uint32_t dims[3], bool continuous)
{
    const int n = static_cast<int>(dims[s.axis]);
    const double pa = p[s.axis], pu = p[s.u], pv = p[s.v];
    const int nu = static_cast<int>(dims[s.u]), nv = static_cast<int>(dims[s.v]);
    if (!continuous) {
        const int k = std::clamp(static_cast<int>(std::floor(pa)), 0, n - 1);
        return slice_sample([&](int iu, int iv) { return voxel(k, iu, iv); }, pu, pv, nu, nv,
                            false);
    }
    const double ga = pa - 0.5, ga_floor = std::floor(ga);
    const float fa = static_cast<float>(ga - ga_floor);
    const int k0 = std::clamp(static_cast<int>(ga_floor), 0, n - 1);
    const int k1 = std::clamp(static_cast<int>(ga_floor) + 1, 0, n - 1);
    const float v0 =
        slice_sample([&](int iu, int iv) { return voxel(k0, iu, iv); }, pu, pv, nu, nv, true);
    const float v1 =
        slice_sample([&](int iu, int iv) { return voxel(k1, iu, iv); }, pu, pv, nu, nv, true);
    return (1 - fa) * v0 + fa * v1;
}

} // namespace rv::eq

#endif
