// SPDX-License-Identifier: MIT
// The gradient unit of the gradient-shading what-if (docs/design.md, "Gradient shading"): beside
// its sample, node k reads the ray's point one voxel either side in u and v on its own slice, and
// nodes k - 1 and k + 1 read the point itself on theirs and pass the values over the neighbour
// links; central differences of these give the gradient. Every voxel read is logged, so the
// extra reads are bank loads (voxel/bank_map.h) and cost the cycles the bank study counts.
// SystemC-free, templated on the banks as vmu_kernel.h is.
#ifndef RV_MODEL_KERNELS_GRADIENT_KERNEL_H
#define RV_MODEL_KERNELS_GRADIENT_KERNEL_H

#include <algorithm>
#include <array>

#include "common/equations.h"
#include "kernels/ray_batch.h"

namespace rv::kernel {

// The gradient (x, y, z, per voxel index) at node k's sample of `ray`: central differences of
// the sampled field (bilinear or nearest, as the model samples) one voxel either side, the edge
// values repeated beyond the volume as the reads do (so a difference at the edge spans less).
// `fetch(k, u, v)` reads voxel (u, v) of slice k of the ray's principal axis.
template <class Fetch>
std::array<float, 3> gradient_at(const Fetch& fetch, const ray_record& ray, int k,
                                 const uint32_t dims[3], bool continuous)
{
    const eq::slice_range& s = ray.slices;
    double pu, pv;
    eq::slice_point(ray.geom, s, k, pu, pv);
    const int nu = static_cast<int>(dims[s.u]), nv = static_cast<int>(dims[s.v]);
    const int nk = static_cast<int>(dims[s.axis]);
    auto at = [&](int slice, double u, double v) {
        return eq::slice_sample([&](int iu, int iv) { return fetch(slice, iu, iv); }, u, v, nu, nv,
                                continuous);
    };
    std::array<float, 3> g{};
    g[s.u] = 0.5f * (at(k, pu + 1.0, pv) - at(k, pu - 1.0, pv));
    g[s.v] = 0.5f * (at(k, pu, pv + 1.0) - at(k, pu, pv - 1.0));
    g[s.axis] = 0.5f * (at(std::min(k + 1, nk - 1), pu, pv) - at(std::max(k - 1, 0), pu, pv));
    return g;
}

} // namespace rv::kernel

#endif
