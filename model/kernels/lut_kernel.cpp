// SPDX-License-Identifier: MIT
// The c/alpha-LUT kernel (s.4.2.3, s.5.1): leaves, opacity correction, candidates (lut_kernel.h).
#include "kernels/lut_kernel.h"

namespace rv::kernel {

namespace {

// Ray tracing: the leaves and refractive indices of the main ray's samples, and the surface
// candidates of all 5 rays (s.5.1): |v_j - v_(j-1)| >= delta. The refractive index is the entry
// of the sample's value.
void mark_candidates(const lut_config& c, const lut_table& table, ray_batch& batch)
{
    batch.refraction.resize(batch.values.size());
    batch.candidates.assign(batch.values.size(), 0);
    for (const ray_record& ray : batch.rays) {
        const float* v = batch.values.data() + ray.first_value;
        eq::ka* leaf = batch.leaves.data() + ray.first_value;
        float* index = batch.refraction.data() + ray.first_value;
        uint8_t* flag = batch.candidates.data() + ray.first_value;
        const double step = c.opacity_correct ? eq::sample_step(ray.geom, ray.slices) : 1.0;
        for (uint32_t j = 0; j < ray.read_main; ++j) {
            const eq::lut_entry e =
                table.lookup(eq::lut_index(c.by_difference, v, static_cast<int>(j)));
            leaf[j] = c.opacity_correct ? eq::leaf_of(e, step) : eq::leaf_of(e);
            index[j] = c.by_difference ? table.lookup(v[j]).refractive_index : e.refractive_index;
            if (rt::is_candidate(v, static_cast<int>(j), ray.candidates_from, c.rt_delta)) {
                flag[j] |= 1u;
            }
        }
        const float* par = batch.parallel_values.data() + ray.first_parallel;
        for (uint32_t j = 0; j < ray.read_parallel; ++j) {
            for (unsigned p = 0; p < 4; ++p) {
                if (rt::is_candidate(par + p, static_cast<int>(j), ray.candidates_from, c.rt_delta,
                                     4)) {
                    flag[j] |= static_cast<uint8_t>(2u << p);
                }
            }
        }
    }
}

} // namespace

void lut_classify(const lut_config& c, const lut_table& table, ray_batch& batch)
{
    batch.leaves.resize(batch.values.size());
    batch.section_leaves.resize(batch.section_values.size());
    for (size_t r = 0; r < batch.section_values.size(); ++r) {
        if (!batch.rays[r].section) continue;
        batch.section_leaves[r] =
            eq::section_leaf(table.lookup(batch.section_values[r]), c.section_over);
    }
    if (c.raytrace) {
        mark_candidates(c, table, batch);
        return;
    }
    for (const ray_record& ray : batch.rays) {
        const float* v = batch.values.data() + ray.first_value;
        eq::ka* leaf = batch.leaves.data() + ray.first_value;
        if (c.opacity_correct) {
            // One exponent per ray: the step its samples stand for (s.4.2.1 sampling).
            const double step = eq::sample_step(ray.geom, ray.slices);
            for (int j = 0; j < ray.slices.count; ++j) {
                leaf[j] = eq::leaf_of(table.lookup(eq::lut_index(c.by_difference, v, j)), step);
            }
            continue;
        }
        for (int j = 0; j < ray.slices.count; ++j) {
            leaf[j] = eq::leaf_of(table.lookup(eq::lut_index(c.by_difference, v, j)));
        }
    }
}

} // namespace rv::kernel
