// SPDX-License-Identifier: MIT
// The VMU beam's inner loop (s.4.2.2): a run of one ray's samples, node k = first + j step
// reading the ray's point on its slice k. The same arithmetic as eq::slice_point and
// eq::slice_sample, in the same order (the bits of every sample are theirs: tests), with what is
// the ray's hoisted out of the loop and the voxel width a template argument, so that a sample
// costs no call and no branch on the format. SystemC-free.
#ifndef RV_MODEL_KERNELS_SLICE_WALK_H
#define RV_MODEL_KERNELS_SLICE_WALK_H

#include <cstddef>
#include <cstdint>

#include "common/vmu_read.h"
#include "common/volume_view.h"
#include "kernels/ray_batch.h"

namespace rv::kernel::detail {

// One slice of the banks as stored: voxel (u, v) at base + u su + v sv bytes. Banks that can
// give it (Banks::slice(axis, k)) let the unlogged reads skip the per-voxel lookups.
struct slice_ref {
    const uint8_t* base;
    size_t su, sv;
    unsigned bytes;
    uint32_t operator()(int u, int v) const
    {
        return decode_voxel(base + static_cast<size_t>(u) * su + static_cast<size_t>(v) * sv,
                            bytes);
    }
};

// floor(x) for the slice coordinates (|x| far below 2^31): what std::floor gives, without the
// library call the baseline x86-64 target makes of it, except at -0.0 (+0.0 here): harmless,
// since the discrete read only converts it to int and the continuous read's p - 0.5 is never
// -0.0.
inline double floor_small(double x)
{
    const double t = static_cast<double>(static_cast<int64_t>(x));
    return t > x ? t - 1.0 : t;
}

template <unsigned Bytes>
inline float voxel_value(const slice_ref& s, int u, int v)
{
    const uint8_t* p = s.base + static_cast<size_t>(u) * s.su + static_cast<size_t>(v) * s.sv;
    if constexpr (Bytes == 2) {
        return static_cast<float>(static_cast<uint32_t>(p[0] | (p[1] << 8)));
    } else {
        return static_cast<float>(p[0]);
    }
}

// Samples j0 .. j1 - 1 of `ray` into out[j]: eq::slice_point's crossing of slice k, then
// eq::slice_sample's read (discrete: the voxel holding it; continuous: bilinear in the 4 around
// it, the edge values repeated).
template <unsigned Bytes, bool Continuous, class Banks>
void walk_slices(const Banks& banks, const ray_record& ray, int j0, int j1, float* out)
{
    const eq::slice_range& s = ray.slices;
    const double oa = ray.geom.origin[s.axis], da = ray.geom.direction[s.axis];
    const double ou = ray.geom.origin[s.u], du = ray.geom.direction[s.u];
    const double ov = ray.geom.origin[s.v], dv = ray.geom.direction[s.v];
    const int nu = static_cast<int>(banks.dim(s.u)), nv = static_cast<int>(banks.dim(s.v));
    const int last_u = nu - 1, last_v = nv - 1;
    const auto clamp = [](int i, int last) { return i < 0 ? 0 : (i > last ? last : i); };
    for (int j = j0; j < j1; ++j) {
        const int k = s.first + j * s.step;
        const double t = (k + 0.5 - oa) / da; // eq::slice_t
        const double pu = ou + t * du, pv = ov + t * dv;
        const slice_ref& slice = banks.slice(s.axis, static_cast<unsigned>(k));
        if constexpr (!Continuous) {
            const int iu = clamp(static_cast<int>(floor_small(pu)), last_u);
            const int iv = clamp(static_cast<int>(floor_small(pv)), last_v);
            out[j] = voxel_value<Bytes>(slice, iu, iv);
        } else {
            const double gu = pu - 0.5, gv = pv - 0.5;
            const double fu_floor = floor_small(gu), fv_floor = floor_small(gv);
            const float fu = static_cast<float>(gu - fu_floor);
            const float fv = static_cast<float>(gv - fv_floor);
            const int iu = static_cast<int>(fu_floor), iv = static_cast<int>(fv_floor);
            const int u0 = clamp(iu, last_u), u1 = clamp(iu + 1, last_u);
            const int v0 = clamp(iv, last_v), v1 = clamp(iv + 1, last_v);
            out[j] = eq::bilinear(
                voxel_value<Bytes>(slice, u0, v0), voxel_value<Bytes>(slice, u1, v0),
                voxel_value<Bytes>(slice, u0, v1), voxel_value<Bytes>(slice, u1, v1), fu, fv);
        }
    }
}

// walk_slices for the banks' voxel width and the read's model.
template <class Banks>
void walk_slices(const Banks& banks, bool continuous, const ray_record& ray, int j0, int j1,
                 float* out)
{
    if (j1 <= j0) return;
    const int k0 = ray.slices.first + j0 * ray.slices.step;
    const bool wide = banks.slice(ray.slices.axis, static_cast<unsigned>(k0)).bytes == 2;
    if (continuous) {
        wide ? walk_slices<2, true>(banks, ray, j0, j1, out)
             : walk_slices<1, true>(banks, ray, j0, j1, out);
    } else {
        wide ? walk_slices<2, false>(banks, ray, j0, j1, out)
             : walk_slices<1, false>(banks, ray, j0, j1, out);
    }
}

} // namespace rv::kernel::detail

#endif
