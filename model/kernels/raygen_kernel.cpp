// SPDX-License-Identifier: MIT
// The ray generation kernel (s.4.1, s.4.2.1): a row's rays, the next generation (raygen_kernel.h).
#include "kernels/raygen_kernel.h"

namespace rv::kernel {

namespace {

// A ray's samples and its place in the batch's value memory.
void place(const raygen_config& c, ray_record& r, uint32_t& samples)
{
    r.slices =
        c.equal_step ? eq::equal_step_samples(r.geom, c.dims) : eq::sample_slices(r.geom, c.dims);
    eq::clip_samples(r.slices, r.geom, c.spacing, c.cuts, c.cut_count);
    r.spawns = c.raytrace && r.generation < c.max_bounces;
    r.candidates_from = rt::first_candidate(r.generation, c.skip);
    r.first_value = samples;
    samples += static_cast<uint32_t>(r.slices.count);
}

// The VCP tree's leaves for the ray: the slices of its principal axis (s.4.3).
void set_tree_span(const raygen_config& c, ray_record& r)
{
    r.tree_span = eq::tree_span(r.slices, static_cast<int>(c.dims[r.slices.axis]));
}

} // namespace

void generate_row(const raygen_config& c, uint32_t row, ray_batch& batch)
{
    const eq::camera& cam = c.camera;
    batch.rays.clear();
    batch.children.clear();
    uint32_t samples = 0;
    for (uint32_t col = 0; col < cam.width; ++col) {
        ray_record r;
        r.pixel = col + cam.width * row;
        r.geom = eq::index_ray(eq::camera_ray(cam, col, row), c.spacing);
        place(c, r, samples);
        if (c.section_on) {
            r.section =
                eq::section_hit(r.geom, c.spacing, c.section, c.dims, r.section_t, r.section_point);
            if (!c.section_over)
                r.slices.count = 0; // the section alone
            else
                eq::clip_to_behind(r.slices, r.geom, c.spacing, c.section);
        }
        set_tree_span(c, r);
        batch.rays.push_back(r);
    }
    batch.values.assign(samples, 0.0f);
    batch.last = row + 1 == cam.height;
}

bool next_generation(const raygen_config& c, ray_batch& batch)
{
    if (batch.children.empty()) return false;
    batch.rays.swap(batch.children);
    batch.children.clear();
    uint32_t samples = 0;
    for (ray_record& r : batch.rays) {
        place(c, r, samples);
        set_tree_span(c, r);
    }
    batch.values.assign(samples, 0.0f);
    return true;
}

} // namespace rv::kernel
