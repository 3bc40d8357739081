// SPDX-License-Identifier: MIT
// VMU read kernel (s.4.2.2): every ray's samples, node k reading the ray's point on its slice k of
// the principal axis from its own bank (1 voxel discrete, the 4 around the point continuous);
// under a what-if architecture also which bank each read would hit (s.6.1); with ray tracing the
// crossed voxel and its 4 neighbours (s.4.2.2 (3); vmu_traced_read.h). SystemC-free and
// templated on the banks (the node reads: vmu_reads.h):
// `Banks` has `uint32_t voxel(unsigned axis, unsigned node, uint32_t u, uint32_t v) const` (the
// VMU nodes' banks in the model, the host-order volume in the plain renderer) and
// `uint32_t dim(unsigned axis) const`.
#ifndef RV_MODEL_KERNELS_VMU_KERNEL_H
#define RV_MODEL_KERNELS_VMU_KERNEL_H

#include <algorithm>
#include <cstdint>
#include <vector>

#include "kernels/executor.h"
#include "kernels/vmu_reads.h"
#include "kernels/vmu_traced_read.h"

namespace rv::kernel {

namespace detail {

// Samples j0 .. j1 - 1 of `ray` into out[j]: through the beam's loop where the banks give
// their slices, else one read at a time.
template <class Banks>
void read_run(const Banks& banks, bool continuous, const ray_record& ray, int j0, int j1,
              float* out)
{
    if constexpr (has_slice<Banks>::value) {
        walk_slices(banks, continuous, ray, j0, j1, out);
    } else {
        const eq::slice_range& s = ray.slices;
        for (int j = j0; j < j1; ++j)
            out[j] = slice_read(banks, ray, s.first + j * s.step, continuous);
    }
}

// The fast path (vmu_config::fast): each ray's samples as spans; with `skip`, the runs of a
// ray in one slab of k_brick_side slices whose bricks cannot hold a visible value are left out
// (their leaves would be exactly clear); with early termination the reads stop once the ray's
// transparency (the uncorrected product, never below the corrected one: it stops no earlier)
// is below the threshold.
template <class Banks>
void read_spans(const vmu_config& c, const Banks& banks, ray_batch& batch, ray_record& ray)
{
    const eq::slice_range& s = ray.slices;
    if (s.count == 0 || (c.skip != nullptr && c.skip->none(s.axis))) { // before any division
        ray.span_count = ray.computed = 0;
        return;
    }
    float* out = batch.values.data() + ray.first_value;
    sample_span* spans = batch.spans.data() + ray.first_value;
    uint32_t span_count = 0, computed = 0;
    const bool stop_early = c.early_termination > 0.0f && c.table != nullptr;
    float transparency = 1.0f;
    bool open = false; // the last span ends at the last sample read
    const int count = s.count;
    // The ray's crossing of slice k, linear in k (slice_point up to rounding). A read reaches
    // half a voxel from the crossing in u and v (bilinear: floor(p - 0.5) and the next); the
    // margin is a little wider, for that rounding.
    const double du = ray.geom.direction[s.u] / ray.geom.direction[s.axis];
    const double dv = ray.geom.direction[s.v] / ray.geom.direction[s.axis];
    const double cu = ray.geom.origin[s.u] + (0.5 - ray.geom.origin[s.axis]) * du;
    const double cv = ray.geom.origin[s.v] + (0.5 - ray.geom.origin[s.axis]) * dv;
    // Whether the bricks of `layer` (slabs of `side` slices) crossed by samples j .. end - 1
    // can hold a visible value.
    auto visible = [&](bool group, int layer, int j, int end) {
        const double k0 = s.first + j * s.step, k1 = s.first + (end - 1) * s.step;
        const double u0 = cu + k0 * du, u1 = cu + k1 * du, v0 = cv + k0 * dv, v1 = cv + k1 * dv;
        constexpr double margin = 0.51;
        const double ulo = std::min(u0, u1) - margin, uhi = std::max(u0, u1) + margin;
        const double vlo = std::min(v0, v1) - margin, vhi = std::max(v0, v1) + margin;
        const uint32_t l = static_cast<uint32_t>(layer);
        return group ? c.skip->any_in_group(s.axis, l, ulo, uhi, vlo, vhi)
                     : c.skip->any(s.axis, l, ulo, uhi, vlo, vhi);
    };
    // The samples from j in the layer of `side` slices that holds sample j's slice.
    auto layer_end = [&](int j, int side, int& layer) {
        const int k = s.first + j * s.step;
        layer = k / side;
        const int in_layer = s.step > 0 ? (layer + 1) * side - k : k - layer * side + 1;
        return std::min(count, j + in_layer);
    };
    constexpr int slab_side = static_cast<int>(k_brick_side);
    constexpr int group_side = slab_side * static_cast<int>(k_slab_group);
    int group_end = 0; // samples before it lie in a group found visible
    for (int j = 0; j < count;) {
        int end = count;
        if (c.skip != nullptr) {
            int layer;
            if (j >= group_end) {
                const int e = layer_end(j, group_side, layer);
                if (!visible(true, layer, j, e)) {
                    open = false;
                    j = e;
                    continue;
                }
                group_end = e;
            }
            end = layer_end(j, slab_side, layer);
            if (!visible(false, layer, j, end)) {
                open = false;
                j = end;
                continue;
            }
        }
        if (!open) {
            spans[span_count++] = sample_span{static_cast<uint32_t>(j), 0};
            if (c.pair && j > 0) { // the front of sample j's segment, its leaf not needed
                read_run(banks, c.continuous, ray, j - 1, j, out);
                ++computed;
            }
        }
        open = true;
        // With early termination in chunks, each then checked sample by sample: the span ends
        // at the sample that stops the ray (the LUT never sees the reads past it; they count
        // as computed).
        constexpr int k_chunk = 16;
        while (j < end) {
            const int e = stop_early ? std::min(end, j + k_chunk) : end;
            read_run(banks, c.continuous, ray, j, e, out);
            computed += static_cast<uint32_t>(e - j);
            if (!stop_early) {
                spans[span_count - 1].count += static_cast<uint32_t>(e - j);
                j = e;
                continue;
            }
            for (; j < e; ++j) {
                ++spans[span_count - 1].count;
                // A pair table's first leaf is half a step (pair_leaf): leaving its factor out
                // keeps the product above the ray's transparency.
                if (!c.pair || j > 0) transparency *= c.table->alpha(c.indexing, out, j);
                if (transparency < c.early_termination) {
                    ray.span_count = span_count;
                    ray.computed = computed;
                    return;
                }
            }
        }
    }
    ray.span_count = span_count;
    ray.computed = computed;
}

} // namespace detail

// The samples the simulator computed for the batch (the section's one per ray that has it
// included): what the acceleration left to compute, against the machine's count_batch.
inline uint64_t computed_samples(const ray_batch& batch)
{
    uint64_t n = 0;
    for (const ray_record& ray : batch.rays) n += ray.computed + (ray.section ? 1 : 0);
    return n;
}

// Every ray's samples into batch.values, the section's sample into batch.section_values, and
// the bank accounting of the what-ifs into batch.conflicts and batch.stall_cycles. `load` has
// one counter per bank (node). The rays spread over `exec`.
template <class Banks>
void vmu_read(const vmu_config& c, const Banks& banks, bank_load& load, unsigned bank_count,
              ray_batch& batch, const executor& exec = serial_executor())
{
    batch.conflicts = batch.stall_cycles = 0;
    batch.spans_valid = false;
    if (c.raytrace) {
        vmu_read_traced(c, banks, load, bank_count, batch);
        for (ray_record& ray : batch.rays) ray.computed = ray.read_main;
        return;
    }
    // Reads a triple-storage node makes in one machine cycle: the bank capacity per cycle.
    const uint32_t capacity = c.continuous ? 4 : 1;
    // One pass over the rays for what the batch holds: equal-step rays (the what-if sampling),
    // a cross-section's samples (section_values stays empty without one: the LUT and the tree
    // then have nothing of it to look at).
    bool any_equal_step = false, any_section = false;
    for (const ray_record& ray : batch.rays) {
        any_equal_step |= ray.slices.equal_step;
        any_section |= ray.section;
    }
    batch.section_values.assign(any_section ? batch.rays.size() : 0, 0.0f);
    for (size_t r = 0; any_section && r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        if (!ray.section) continue;
        // The section's point lies between slices: it reads the one or two slices around it.
        batch.section_values[r] =
            detail::point_read(banks, ray, ray.section_point, c.continuous, detail::no_log);
    }
    // The machine itself (triple banks, principal-axis sampling) cannot conflict: every sample
    // is on another slice, so in another node. Only the what-ifs are accounted, unless ACCOUNT
    // asks to count (and so show) it.
    const bool accounted = c.memory != RV_MODE_MEMORY_TRIPLE || c.account || c.gradient;
    if (c.gradient)
        batch.gradients.resize(batch.values.size());
    else
        batch.gradients.clear();
    if (!accounted && !any_equal_step) {
        batch.spans_valid = c.fast;
        if (c.fast) batch.spans.resize(batch.values.size());
        // Nothing to read where no brick of any axis is visible (an empty volume or table).
        uint64_t work = batch.values.size();
        if (c.fast && c.skip != nullptr && c.skip->none(0) && c.skip->none(1) && c.skip->none(2))
            work = 0;
        exec.for_each(batch.rays.size(), 8, work, [&](size_t r0, size_t r1) {
            for (size_t r = r0; r < r1; ++r) {
                ray_record& ray = batch.rays[r];
                if (c.fast) {
                    detail::read_spans(c, banks, batch, ray);
                    continue;
                }
                const eq::slice_range& s = ray.slices;
                float* out = batch.values.data() + ray.first_value;
                for (int j = 0; j < s.count; ++j) {
                    // depth order: reversed for a negative direction
                    out[j] = detail::slice_read(banks, ray, s.first + j * s.step, c.continuous);
                }
                ray.computed = static_cast<uint32_t>(s.count);
            }
        });
        return;
    }
    // Each ray's reads counted on its own (a bank load per task): the rays spread over `exec`,
    // and the integer sums below do not depend on the split. `load` is the serial case's.
    std::vector<uint32_t> cycles(batch.rays.size());
    std::vector<uint64_t> conflicts(batch.rays.size(), 0);
    const uint64_t work = batch.values.size() * (c.gradient ? 7 : 1);
    exec.for_each(batch.rays.size(), 8, work, [&](size_t r0, size_t r1) {
        bank_load own(r0 == 0 && r1 == batch.rays.size() ? 0 : bank_count);
        bank_load& counts = r0 == 0 && r1 == batch.rays.size() ? load : own;
        for (size_t r = r0; r < r1; ++r) {
            ray_record& ray = batch.rays[r];
            const eq::slice_range& s = ray.slices;
            float* out = batch.values.data() + ray.first_value;
            ray.computed = static_cast<uint32_t>(s.count);
            auto log = [&](const uint32_t voxel[3]) {
                counts.add(bank_of(c.memory, s.axis, voxel, bank_count));
            };
            const uint32_t dims[3] = {banks.dim(0), banks.dim(1), banks.dim(2)};
            for (int j = 0; j < s.count; ++j) {
                out[j] =
                    s.equal_step
                        ? detail::point_read(banks, ray, eq::sample_point(ray.geom, s, j),
                                             c.continuous, log)
                        : detail::slice_read(banks, ray, s.first + j * s.step, c.continuous, log);
                if (c.gradient) // principal-axis sampling only (rv_check_mode)
                    batch.gradients[ray.first_value + j] =
                        gradient_at(detail::logged_fetch(banks, s, log), ray, s.first + j * s.step,
                                    dims, c.continuous);
            }
            cycles[r] = counts.finish(capacity, conflicts[r]);
        }
    });
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        batch.stall_cycles += cycles[r] - 1;
        batch.conflicts += conflicts[r];
    }
}

} // namespace rv::kernel

#endif
