// SPDX-License-Identifier: MIT
// The VCP tree kernel (s.4.3, eq. (4); s.5.1 hit selection) (vcp_kernel.h).
#include "kernels/vcp_kernel.h"

namespace rv::kernel {

namespace {

// Ray tracing (s.5.1): alongside compositing the tree selects each ray's nearest surface
// candidate; the pixel value is eq. (1) up to the sample before the main ray's hit (the later
// leaves are clear). Without a hit the ray is composited to its end.
void select_and_composite(vcp_scratch& scratch, ray_batch& batch)
{
    batch.hits.resize(batch.rays.size());
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const uint32_t o = ray.first_value;
        rt::hit_record& h = batch.hits[r];
        h = rt::select_hits(batch.candidates.data() + o, static_cast<int>(ray.read_main),
                            static_cast<int>(ray.read_parallel), batch.values.data() + o,
                            batch.refraction.data() + o,
                            batch.parallel_values.data() + ray.first_parallel);
        eq::slice_range s = ray.slices;
        s.count = h.main >= 0 ? h.main : static_cast<int>(ray.read_main);
        batch.composited[r] = eq::tree_composite(batch.leaves.data() + o, s, ray.tree_span,
                                                 eq::clear_leaf, scratch.level);
    }
}

} // namespace

// Leaf j is the j-th slice of the principal axis in depth order, so the tree has as many leaves
// as the next power of two above the volume's side along that axis; slices a ray does not
// sample are clear leaves (eq::tree_composite).
void vcp_composite(const vcp_config& c, vcp_scratch& scratch, ray_batch& batch)
{
    batch.composited.resize(batch.rays.size());
    batch.depth.assign(c.depth ? batch.rays.size() : 0, 0.0f);
    if (c.raytrace) {
        select_and_composite(scratch, batch);
        return;
    }
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const eq::slice_range& s = ray.slices;
        const int n = ray.tree_span;
        const eq::ka* leaves = batch.leaves.data() + ray.first_value;
        if (c.fixed_bits != 0) {
            batch.composited[r] =
                eq::tree_composite_fixed(leaves, s, n, c.fixed_bits, scratch.fixed_level);
            if (!c.depth) continue;
        } else if (!c.depth) {
            batch.composited[r] = eq::tree_composite(leaves, s, n, eq::clear_leaf, scratch.level);
            continue;
        }
        scratch.depth_leaves.resize(static_cast<size_t>(s.count));
        for (int j = 0; j < s.count; ++j) {
            scratch.depth_leaves[j] = eq::depth_leaf(leaves[j], ray.geom, s, j);
        }
        const eq::kad out = eq::tree_composite(scratch.depth_leaves.data(), s, n,
                                               eq::clear_depth_leaf, scratch.depth_level);
        if (c.fixed_bits == 0) batch.composited[r] = out.c; // the depth channel stays float
        batch.depth[r] = out.d;
    }
    // The section's leaf is in front of everything behind it: one more node after the tree.
    for (size_t r = 0; r < batch.section_leaves.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        if (!ray.section) continue;
        const eq::ka& front = batch.section_leaves[r];
        if (c.depth) {
            batch.depth[r] = static_cast<float>(ray.section_t) * (1.0f - front.alpha) +
                             front.alpha * batch.depth[r];
        }
        batch.composited[r] = eq::combine(front, batch.composited[r]);
    }
}

} // namespace rv::kernel
