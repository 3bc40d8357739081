// SPDX-License-Identifier: MIT
// The VMU's node reads (s.4.2.2): what its registers hold for a frame and how node k reads the
// ray's point on its slice k (1 voxel discrete, the 4 around the point continuous), the point
// between slices of the what-if sampling, and ray tracing's 5-voxel read (s.4.2.2 (3)); a read
// can tell a log which voxel it took (the bank accounting, voxel/bank_map.h). SystemC-free and
// templated on the banks as vmu_kernel.h is.
#ifndef RV_MODEL_KERNELS_VMU_READS_H
#define RV_MODEL_KERNELS_VMU_READS_H

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "kernels/executor.h"
#include "kernels/gradient_kernel.h"
#include "kernels/occupancy.h"
#include "kernels/ray_batch.h"
#include "kernels/slice_walk.h"
#include "revolver/revolver_regs.h"
#include "voxel/bank_map.h"

namespace rv::kernel {

// What the VMU's registers hold for a frame.
struct vmu_config {
    bool continuous = false;
    uint32_t memory = RV_MODE_MEMORY_TRIPLE; // the what-if memory organisation (s.6.1)
    bool account = false; // count bank loads even for the machine's own organisation
    bool raytrace = false;
    bool gradient =
        false; // the gradient-shading what-if: each sample's gradient, its reads counted
    float rt_delta = 0.0f; // ray tracing: the surface threshold (s.5.1)
    // Ray tracing's gradient-normal what-if: the gradient at each hit that issues children.
    bool rt_gradient = false;
    // Ray tracing: read every sample of all 5 rays (the plain renderer's oracle reading) instead
    // of only what can change the result.
    bool read_everything = false;
    // The simulator's acceleration (docs/design.md, "Simulation speed"), none of it the
    // machine's: `fast` reads each ray's samples as spans (ray_batch::spans), skipping, with
    // `skip`, the slabs whose bricks cannot give a leaf that is not clear; with
    // `early_termination` > 0 (and `table`, the LUT's transparencies, indexed as `indexing`
    // says) a ray's reads stop once its transparency is below it. With a pair table (`pair`)
    // a span's first sample needs the one before it: that one is read too.
    bool fast = false;
    const visibility* skip = nullptr;
    const table_summary* table = nullptr;
    eq::lut_indexing indexing = eq::lut_indexing::value;
    bool pair = false;
    float early_termination = 0.0f;
};

namespace detail {

// Reads voxel (u, v) of slice k of the ray's principal axis, telling `log` its (x, y, z).
template <class Banks, class Log>
auto logged_fetch(const Banks& banks, const eq::slice_range& s, const Log& log)
{
    return [&banks, &s, &log](int k, int u, int v) {
        uint32_t at[3];
        at[s.axis] = static_cast<uint32_t>(k);
        at[s.u] = static_cast<uint32_t>(u);
        at[s.v] = static_cast<uint32_t>(v);
        log(at);
        return banks.voxel(s.axis, static_cast<unsigned>(k), static_cast<uint32_t>(u),
                           static_cast<uint32_t>(v));
    };
}

template <class B, class = void>
struct has_slice : std::false_type {
};
template <class B>
struct has_slice<B, std::void_t<decltype(std::declval<const B&>().slice(0u, 0u))>>
    : std::true_type {
};

// Node k's sample of `ray` on its slice k, nothing logged: the beam's inner loop.
template <class Banks>
float slice_read(const Banks& banks, const ray_record& ray, int k, bool continuous)
{
    const eq::slice_range& s = ray.slices;
    double pu, pv;
    eq::slice_point(ray.geom, s, k, pu, pv);
    const int nu = static_cast<int>(banks.dim(s.u)), nv = static_cast<int>(banks.dim(s.v));
    if constexpr (has_slice<Banks>::value) {
        return eq::slice_sample(banks.slice(s.axis, static_cast<unsigned>(k)), pu, pv, nu, nv,
                                continuous);
    } else {
        const auto fetch = [&](int u, int v) {
            return banks.voxel(s.axis, static_cast<unsigned>(k), static_cast<uint32_t>(u),
                               static_cast<uint32_t>(v));
        };
        return eq::slice_sample(fetch, pu, pv, nu, nv, continuous);
    }
}

// Node k's sample of `ray` (on its slice k), telling `log` the (x, y, z) of every voxel it reads.
template <class Banks, class Log>
float slice_read(const Banks& banks, const ray_record& ray, int k, bool continuous, const Log& log)
{
    const eq::slice_range& s = ray.slices;
    double pu, pv;
    eq::slice_point(ray.geom, s, k, pu, pv);
    const auto fetch = logged_fetch(banks, s, log);
    return eq::slice_sample([&](int u, int v) { return fetch(k, u, v); }, pu, pv,
                            static_cast<int>(banks.dim(s.u)), static_cast<int>(banks.dim(s.v)),
                            continuous);
}

// A sample between slices (equal steps, the section's point): the principal-axis banks of the
// one or two slices around point p.
template <class Banks, class Log>
float point_read(const Banks& banks, const ray_record& ray, const eq::vec3& p, bool continuous,
                 const Log& log)
{
    const eq::slice_range& s = ray.slices;
    const uint32_t dims[3] = {banks.dim(0), banks.dim(1), banks.dim(2)};
    return eq::point_sample(logged_fetch(banks, s, log), p, s, dims, continuous);
}

// Node k's crossed voxel and its 4 in-slice neighbours: the main ray's and the parallel rays'
// samples (rt::parallel order).
template <class Banks>
void cross_read(const Banks& banks, const ray_record& ray, int k, float& main, float parallel[4])
{
    const eq::slice_range& s = ray.slices;
    double pu, pv;
    eq::slice_point(ray.geom, s, k, pu, pv);
    rt::cross_read(
        [&](int u, int v) {
            return banks.voxel(s.axis, static_cast<unsigned>(k), static_cast<uint32_t>(u),
                               static_cast<uint32_t>(v));
        },
        pu, pv, static_cast<int>(banks.dim(s.u)), static_cast<int>(banks.dim(s.v)), main, parallel);
}

constexpr auto no_log = [](const uint32_t*) {};

} // namespace detail

} // namespace rv::kernel

#endif
