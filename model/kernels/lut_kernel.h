// SPDX-License-Identifier: MIT
// c/alpha-LUT kernel (s.4.2.3, Fig. 6): each sample's table entry, indexed by its value or by
// |v_i - v_(i-1)| along the ray, becomes the leaf of eq. (1): K_i = c_i (1 - alpha_i), alpha_i;
// with ray tracing also each sample's refractive index and the surface candidates of all 5 rays
// (s.5.1). SystemC-free: the LUT unit and the plain renderer call it.
#ifndef RV_MODEL_KERNELS_LUT_KERNEL_H
#define RV_MODEL_KERNELS_LUT_KERNEL_H

#include <cstddef>

#include "common/shading.h"
#include "kernels/executor.h"
#include "kernels/ray_batch.h"

namespace rv::kernel {

// What the LUT's registers hold for a frame.
struct lut_config {
    // By the value, by |v_i - v_(i-1)| (s.4.2.3), or by the pair (v_(i-1), v_i) of a
    // pre-integrated table.
    eq::lut_indexing indexing = eq::lut_indexing::value;
    bool opacity_correct = false; // raise each transparency to the sample's step
    bool section_over = false;    // the section's leaf keeps the table's opacity
    bool raytrace = false;
    float rt_delta = 0.0f; // ray tracing: the surface-candidate threshold
    // The gradient-shading what-if: each leaf shaded by its sample's gradient (ray_batch::
    // gradients) with these terms (eq::gradient_shade); every leaf is kept (no compact).
    bool gradient = false;
    eq::gradient_light light;
    // The simulator's acceleration (docs/design.md, "Simulation speed"): keep only the leaves
    // that are not exactly clear (ray_batch::compact). Exact only for a clean table
    // (kernel::table_summary::clean); never with ray tracing, whose tree reads leaves by sample.
    bool compact = false;
};

// The table as the LUT's memory holds it.
struct lut_table {
    const eq::lut_entry* entries;
    size_t count;
    eq::lut_entry lookup(float index) const { return eq::lut_lookup(entries, count, index); }
    // Sample j's entry (eq::sample_entry).
    eq::lut_entry sample(eq::lut_indexing indexing, const float* values, int j) const
    {
        return eq::sample_entry(entries, count, indexing, values, j);
    }
    // A single value's entry: a pair table's segment of that constant value.
    eq::lut_entry single(eq::lut_indexing indexing, float value) const
    {
        if (indexing == eq::lut_indexing::pair) return eq::pair_lookup(entries, {value, value});
        return lookup(value);
    }
};

// Leaves (and, with ray tracing, refractive indices and candidate flags) of every sample of the
// batch, and the section's leaf of every ray that has one; the rays spread over `exec`.
void lut_classify(const lut_config& c, const lut_table& table, ray_batch& batch,
                  const executor& exec = serial_executor());

} // namespace rv::kernel

#endif
