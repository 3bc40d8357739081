// SPDX-License-Identifier: MIT
// The VMU under ray tracing (s.5, docs/design.md "Ray tracing"): the 5-voxel reads of every ray,
// only what can change the result, and the gradient-normal what-if's reads at a hit
// ("Ray-tracing what-ifs"), with their cost in cycles. SystemC-free, templated on the banks.
#ifndef RV_MODEL_KERNELS_VMU_TRACED_READ_H
#define RV_MODEL_KERNELS_VMU_TRACED_READ_H

#include <bitset>
#include <cmath>

#include "kernels/vmu_reads.h"

namespace rv::kernel {

// Reads a node makes in one ray-tracing cycle: the crossed voxel and its 4 neighbours (s.5.3).
constexpr uint32_t k_traced_reads_per_cycle = 5;

// The gradient-normal what-if (docs/design.md, "Ray-tracing what-ifs"): at a hit that issues
// children, the gradient of the trilinear field at the hit point A (where rt::crossing puts it
// between samples hit - 1 and hit, from the main ray's `count` values read): along each axis the
// central difference one voxel either side of A, averaged over the 4 offsets of half a voxel in
// the two other axes (a Sobel-like smoothing across the difference). Why the smoothing: a scan's
// partial-volume edge is a ramp about one voxel wide, and a plain difference over two voxels
// crosses all of it whenever the normal's component along that axis is above one half, so the
// largest components come out too small (median error 3.8 degrees on the oblique ball of
// RaytraceNormals against 1.8 smoothed). The nodes of the slices around A read the voxels the
// 24 points need, each voxel once; every read is a bank load of the machine's memory, and the
// busiest node's reads, at the 5 a ray-tracing cycle reads, are the cycles the hit costs after
// the ray's own: its stall cycles.
constexpr double k_gradient_half_span = 1.0; // the difference: A - 1 .. A + 1 voxel
constexpr double k_gradient_smoothing = 0.5; // the offsets across it: +-0.5 voxel

template <class Banks>
uint32_t read_hit_gradient(const Banks& banks, bank_load& load, unsigned bank_count,
                           ray_record& ray, const float* main, int count, int hit)
{
    const eq::slice_range& s = ray.slices;
    const uint32_t dims[3] = {banks.dim(0), banks.dim(1), banks.dim(2)};
    const float at = rt::crossing(main, hit, count);
    const eq::vec3 a = rt::hit_point(ray.geom, s, hit, 0, 0, at);
    // The voxels read so far, as bits of the 5 x 5 x 5 block from floor(A) - 2 that holds every
    // voxel the points reach (each lies within 1.5 voxels of A along an axis, and its trilinear
    // read within one more; the volume's sides clamp into the block).
    std::bitset<125> seen;
    int base[3];
    for (int i = 0; i < 3; ++i) base[i] = static_cast<int>(std::floor(a[i])) - 2;
    auto log = [&](const uint32_t voxel[3]) {
        int at = 0;
        for (int i = 2; i >= 0; --i) {
            const int d = static_cast<int>(voxel[i]) - base[i];
            at = at * 5 + std::clamp(d, 0, 4); // (always in the block: the clamp is a guard)
        }
        if (seen.test(static_cast<size_t>(at))) return;
        seen.set(static_cast<size_t>(at));
        load.add(bank_of(RV_MODE_MEMORY_TRIPLE, s.axis, voxel, bank_count));
    };
    const auto fetch = detail::logged_fetch(banks, s, log);
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        double sum = 0;
        for (int t = 0; t < 4; ++t) {
            eq::vec3 hi = a;
            hi[j] += (t & 1) ? k_gradient_smoothing : -k_gradient_smoothing;
            hi[k] += (t & 2) ? k_gradient_smoothing : -k_gradient_smoothing;
            eq::vec3 lo = hi;
            hi[i] += k_gradient_half_span;
            lo[i] -= k_gradient_half_span;
            sum += static_cast<double>(eq::point_sample(fetch, hi, s, dims, true)) -
                   eq::point_sample(fetch, lo, s, dims, true);
        }
        ray.gradient.g[i] = static_cast<float>(sum / (8 * k_gradient_half_span));
    }
    ray.gradient.at_sample = hit;
    uint64_t conflicts = 0; // the reads of one node queue: they are counted as cycles
    return load.finish(k_traced_reads_per_cycle, conflicts);
}

// Ray tracing: the 5-voxel reads of every ray. The model reads only what can change the result
// (docs/design.md, "Ray tracing"): the main ray's samples up to its first surface candidate and
// one more (beyond them nothing is composited or located), and the parallel rays' samples up to
// k_neighbour_slices + 1 past that hit (beyond it their hits do not count). Without a hit the
// parallel rays are not needed. With read_everything all 5 rays are read in full. With the
// gradient-normal what-if, a hit that issues children also has its gradient read (the parallel
// rays are read all the same: the shading unit falls back to them should the gradient vanish).
template <class Banks>
void vmu_read_traced(const vmu_config& c, const Banks& banks, bank_load& load, unsigned bank_count,
                     ray_batch& batch)
{
    batch.parallel_values.clear();
    batch.section_values.clear(); // ray tracing has no cross-section
    for (ray_record& ray : batch.rays) {
        const eq::slice_range& s = ray.slices;
        float* main = batch.values.data() + ray.first_value;
        ray.first_parallel = static_cast<uint32_t>(batch.parallel_values.size());
        ray.gradient = rt::hit_gradient{};
        if (c.read_everything) {
            const size_t n = static_cast<size_t>(s.count);
            batch.parallel_values.resize(ray.first_parallel + 4 * n);
            for (int j = 0; j < s.count; ++j) {
                detail::cross_read(banks, ray, s.first + j * s.step, main[j],
                                   batch.parallel_values.data() + ray.first_parallel + 4 * j);
            }
            ray.read_main = static_cast<uint32_t>(s.count);
            ray.read_parallel = ray.spawns ? static_cast<uint32_t>(s.count) : 0;
            if (c.rt_gradient && ray.spawns) {
                for (int j = 0; j < s.count; ++j) {
                    if (!rt::is_candidate(main, j, ray.candidates_from, c.rt_delta)) continue;
                    batch.stall_cycles +=
                        read_hit_gradient(banks, load, bank_count, ray, main, s.count, j);
                    break;
                }
            }
            continue;
        }
        ray.read_parallel = 0;
        int hit = -1;
        int j = 0;
        for (; j < s.count && hit < 0; ++j) {
            main[j] = detail::slice_read(banks, ray, s.first + j * s.step, false);
            if (rt::is_candidate(main, j, ray.candidates_from, c.rt_delta)) hit = j;
        }
        // One sample past the hit locates the surface between its two samples (rt::crossing).
        if (hit >= 0 && j < s.count) {
            main[j] = detail::slice_read(banks, ray, s.first + j * s.step, false);
            ++j;
        }
        ray.read_main = static_cast<uint32_t>(j);
        if (hit < 0 || !ray.spawns) continue; // no normal needed
        if (c.rt_gradient)
            batch.stall_cycles += read_hit_gradient(banks, load, bank_count, ray, main, j, hit);
        const int limit = std::min(s.count, hit + rt::k_neighbour_slices + 2);
        batch.parallel_values.resize(ray.first_parallel + 4 * static_cast<size_t>(limit));
        for (int k = 0; k < limit; ++k) {
            float centre;
            detail::cross_read(banks, ray, s.first + k * s.step, centre,
                               batch.parallel_values.data() + ray.first_parallel + 4 * k);
        }
        ray.read_parallel = static_cast<uint32_t>(limit);
    }
}

} // namespace rv::kernel

#endif
