// SPDX-License-Identifier: MIT
// The ray generation kernel (s.4.1, s.4.2.1): a row's rays, the next generation (raygen_kernel.h).
#include "kernels/raygen_kernel.h"

#include <algorithm>

namespace rv::kernel {

namespace {

// A ray's samples (its place in the batch's value memory comes after, in order).
void sample(const raygen_config& c, ray_record& r)
{
    r.slices =
        c.equal_step ? eq::equal_step_samples(r.geom, c.dims) : eq::sample_slices(r.geom, c.dims);
    eq::clip_samples(r.slices, r.geom, c.spacing, c.cuts, c.cut_count);
    r.spawns = c.raytrace && r.generation < c.max_bounces;
    r.candidates_from = rt::first_candidate(r.generation, c.skip);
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
    batch.rays.assign(cam.width * per_pixel, ray_record{});
    const eq::camera_basis basis = eq::basis_of(cam);
    exec.for_each(batch.rays.size(), 32, [&](size_t c0, size_t c1) {
        eq::ray_geometry block[eq::k_ray_block];
        size_t block_first = c0, block_end = c0; // rays [block_first, block_end) in `block`
        for (size_t i = c0; i < c1; ++i) {
            ray_record& r = batch.rays[i];
            const uint32_t col = static_cast<uint32_t>(i / per_pixel);
            r.pixel = col + cam.width * row;
            if (k == 1) {
                if (i == block_end) {
                    block_first = i;
                    block_end = std::min(c1, i + eq::k_ray_block);
                    eq::index_rays(cam, basis, c.spacing, static_cast<uint32_t>(i),
                                   static_cast<uint32_t>(block_end), row, block);
                }
                r.geom = block[i - block_first];
            } else {
                const unsigned sub = static_cast<unsigned>(i % per_pixel);
                const double x = col + (sub % k + 0.5) / k, y = row + (sub / k + 0.5) / k;
                r.geom = eq::index_ray(eq::camera_ray_at(cam, basis, x, y), c.spacing);
                r.weight = 1.0f / static_cast<float>(per_pixel);
            }
            sample(c, r);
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
