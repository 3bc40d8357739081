// SPDX-License-Identifier: MIT
// The ray generation kernel (s.4.1, s.4.2.1): a row's rays, the next generation (raygen_kernel.h).
#include "kernels/raygen_kernel.h"

#include <algorithm>

#include "common/slice_ranges.h"

namespace rv::kernel {

namespace {

// A ray's samples, once its principal-axis slices are in r.slices (its place in the batch's
// value memory comes after, in order).
void clip_and_mark(const raygen_config& c, ray_record& r)
{
    eq::clip_samples(r.slices, r.geom, c.spacing, c.cuts, c.cut_count);
    r.spawns = c.raytrace && r.generation < c.max_bounces;
    r.candidates_from = rt::first_candidate(r.generation, c.skip);
}

void sample(const raygen_config& c, ray_record& r)
{
    r.slices =
        c.equal_step ? eq::equal_step_samples(r.geom, c.dims) : eq::sample_slices(r.geom, c.dims);
    clip_and_mark(c, r);
}

// The VCP tree's leaves for the ray: the slices of its principal axis (s.4.3).
void set_tree_span(const raygen_config& c, ray_record& r)
{
    r.tree_span = eq::tree_span(r.slices, static_cast<int>(c.dims[r.slices.axis]));
}

// Each ray's first value slot, in ray order; the batch's value memory sized for them all.
void place_all(ray_batch& batch)
{
    uint32_t samples = 0;
    for (ray_record& r : batch.rays) {
        r.first_value = samples;
        samples += static_cast<uint32_t>(r.slices.count);
    }
    batch.values.resize(samples);
}

} // namespace

void generate_row(const raygen_config& c, uint32_t row, ray_batch& batch, const executor& exec)
{
    const eq::camera& cam = c.camera;
    batch.children.clear();
    const unsigned k = c.raytrace && c.supersample > 1 ? c.supersample : 1;
    const size_t per_pixel = static_cast<size_t>(k) * k;
    // Each record starts from its defaults in the parallel loop below, where it is written
    // next (not in a serial pass over the row before it).
    batch.rays.resize(cam.width * per_pixel);
    const eq::camera_basis basis = eq::basis_of(cam);
    const ray_record defaults{}; // copied, not built per ray (a string store the size of it)
    exec.for_each(batch.rays.size(), 32, [&](size_t c0, size_t c1) {
        eq::ray_geometry block[eq::k_ray_block];
        eq::slice_range slices[eq::k_ray_block];
        size_t block_first = c0, block_end = c0; // rays [block_first, block_end) in `block`
        for (size_t i = c0; i < c1; ++i) {
            ray_record& r = batch.rays[i];
            r = defaults;
            const uint32_t col = static_cast<uint32_t>(i / per_pixel);
            r.pixel = col + cam.width * row;
            if (k == 1) {
                if (i == block_end) {
                    block_first = i;
                    block_end = std::min(c1, i + eq::k_ray_block);
                    const auto first = static_cast<uint32_t>(i);
                    const auto end = static_cast<uint32_t>(block_end);
                    eq::index_rays(cam, basis, c.spacing, first, end, row, block);
                    if (!c.equal_step) eq::sample_slices_block(block, end - first, c.dims, slices);
                }
                r.geom = block[i - block_first];
                if (c.equal_step) {
                    sample(c, r);
                } else {
                    r.slices = slices[i - block_first];
                    clip_and_mark(c, r);
                }
            } else {
                const unsigned sub = static_cast<unsigned>(i % per_pixel);
                const double x = col + (sub % k + 0.5) / k, y = row + (sub / k + 0.5) / k;
                r.geom = eq::index_ray(eq::camera_ray_at(cam, basis, x, y), c.spacing);
                r.weight = 1.0f / static_cast<float>(per_pixel);
                sample(c, r);
            }
            if (c.section_on) {
                r.section = eq::section_hit(r.geom, c.spacing, c.section, c.dims, r.section_t,
                                            r.section_point);
                if (!c.section_over)
                    r.slices.count = 0; // the section alone
                else
                    eq::clip_to_behind(r.slices, r.geom, c.spacing, c.section);
            }
            set_tree_span(c, r);
        }
    });
    place_all(batch);
    batch.last = row + 1 == cam.height;
}

bool next_generation(const raygen_config& c, ray_batch& batch)
{
    if (batch.children.empty()) return false;
    batch.rays.swap(batch.children);
    batch.children.clear();
    for (ray_record& r : batch.rays) {
        sample(c, r);
        set_tree_span(c, r);
    }
    place_all(batch);
    return true;
}

} // namespace rv::kernel
