// SPDX-License-Identifier: MIT
// The shading kernel (s.4.1, s.5.2): rows, shading, ray-traced sums (shading_kernel.h).
#include "kernels/shading_kernel.h"

namespace rv::kernel {

shaded_row line_buffer::row_of(const shading_config& c, const ray_batch& batch)
{
    shaded_row r;
    r.first_pixel = batch.rays.front().pixel;
    r.composited = batch.composited;
    if (c.depth_gradient) {
        r.points.resize(batch.rays.size());
        for (size_t i = 0; i < batch.rays.size(); ++i) {
            r.points[i] = eq::surface_of(batch.rays[i].geom,
                                         eq::kad{batch.composited[i], batch.depth[i]}, c.spacing);
        }
    }
    return r;
}

void shade_row(const shading_config& c, const shaded_row* up, const shaded_row& cur,
               const shaded_row* down, std::vector<float>& rgba)
{
    const size_t width = cur.composited.size();
    const shaded_row* rows[3] = {up, &cur, down};
    rgba.resize(width * 4);
    for (size_t col = 0; col < width; ++col) {
        float factor = 1.0f;
        if (!cur.points.empty()) {
            const eq::surface_point* window[3][3];
            for (int r = 0; r < 3; ++r) {
                for (int k = 0; k < 3; ++k) {
                    const size_t at = col + k - 1; // wraps past the left edge: rejected below
                    window[r][k] =
                        rows[r] != nullptr && at < width ? &rows[r]->points[at] : nullptr;
                }
            }
            factor = eq::shade_factor(window, c.ambient, c.diffuse);
        }
        eq::pixel_of(cur.composited[col], factor, c.background, rgba.data() + 4 * col);
    }
}

bool trace_generation(const shading_config& c, trace_sums& sums, ray_batch& batch, shaded_row& row,
                      std::vector<primary_hit>* primary)
{
    if (!batch.rays.empty() && batch.rays.front().generation == 0) {
        sums.first_pixel = batch.rays.front().pixel;
        // One sum a pixel: a supersampled row's rays come k x k a pixel.
        sums.sums.assign(batch.rays.back().pixel - sums.first_pixel + 1, rt::pixel_sum{});
    }
    batch.children.clear();
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const rt::hit_record& h = batch.hits[r];
        // At the bounce limit a hit ends the ray: what lies beyond counts as background.
        const bool hit = ray.spawns && h.main >= 0;
        rt::add_ray(sums.sums[ray.pixel - sums.first_pixel], ray.weight, batch.composited[r], !hit);
        if (!hit) continue;
        rt::child_ray kids[2];
        rt::surface surf;
        const unsigned n =
            rt::children_of(ray.geom, ray.slices, c.dims, c.spacing, h, ray.weight,
                            batch.composited[r].alpha, c.rt, kids, &surf, &ray.gradient);
        if (primary != nullptr && ray.generation == 0)
            primary->push_back(primary_hit{ray.pixel, surf});
        for (unsigned k = 0; k < n; ++k) {
            ray_record child;
            child.pixel = ray.pixel;
            child.geom = rt::child_geometry(kids[k], c.spacing);
            child.generation = static_cast<uint8_t>(ray.generation + 1);
            child.weight = kids[k].weight;
            batch.children.push_back(child);
        }
    }
    if (!batch.children.empty()) return false;
    row.first_pixel = sums.first_pixel;
    row.points.clear();
    row.composited.resize(sums.sums.size());
    for (size_t i = 0; i < sums.sums.size(); ++i) row.composited[i] = rt::as_leaf(sums.sums[i]);
    return true;
}

} // namespace rv::kernel
