// SPDX-License-Identifier: MIT
// The VCP tree kernel (s.4.3, eq. (4); s.5.1 hit selection) (vcp_kernel.h).
#include "kernels/vcp_kernel.h"

namespace rv::kernel {

namespace {

constexpr size_t k_rays_per_task = 8;

// Ray tracing (s.5.1): alongside compositing the tree selects each ray's nearest surface
// candidate; the pixel value is eq. (1) up to the sample before the main ray's hit (the later
// leaves are clear). Without a hit the ray is composited to its end.
void select_and_composite(vcp_scratch& scratch, ray_batch& batch, size_t r)
{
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

// Every leaf of the ray in its place of the tree (the hardware's view).
void composite_dense(const vcp_config& c, vcp_scratch& scratch, ray_batch& batch, size_t r)
{
    const ray_record& ray = batch.rays[r];
    const eq::slice_range& s = ray.slices;
    const int n = ray.tree_span;
    const eq::ka* leaves = batch.leaves.data() + ray.first_value;
    if (c.fixed_bits != 0) {
        batch.composited[r] =
            eq::tree_composite_fixed(leaves, s, n, c.fixed_bits, scratch.fixed_level);
        if (!c.depth) return;
    } else if (!c.depth) {
        batch.composited[r] = eq::tree_composite(leaves, s, n, eq::clear_leaf, scratch.level);
        return;
    }
    scratch.depth_leaves.resize(static_cast<size_t>(s.count));
    for (int j = 0; j < s.count; ++j) {
        scratch.depth_leaves[j] = eq::depth_leaf(leaves[j], ray.geom, s, j);
    }
    const eq::kad out = eq::tree_composite(scratch.depth_leaves.data(), s, n, eq::clear_depth_leaf,
                                           scratch.depth_level);
    if (c.fixed_bits == 0) batch.composited[r] = out.c; // the depth channel stays float
    batch.depth[r] = out.d;
}

// The fixed-point tree over a compact ray's leaves, `One` the datapath's 1.0.
template <uint32_t One>
eq::ka sparse_fixed(vcp_scratch& scratch, const eq::ka* leaves, size_t count)
{
    scratch.fixed_level.resize(count);
    for (size_t i = 0; i < count; ++i) scratch.fixed_level[i] = eq::fixed_leaf(leaves[i], One);
    const eq::ka_fixed root = eq::tree_reduce_sparse(
        scratch.positions.data(), scratch.fixed_level.data(), count, eq::ka_fixed{0, 0, 0, One},
        [](const eq::ka_fixed& f, const eq::ka_fixed& b) { return eq::combine_fixed<One>(f, b); });
    return eq::from_fixed(root, One);
}

// The present leaves of a compact ray: the same tree without its exactly clear leaves.
void composite_compact(const vcp_config& c, vcp_scratch& scratch, ray_batch& batch, size_t r)
{
    const ray_record& ray = batch.rays[r];
    const eq::slice_range& s = ray.slices;
    const size_t count = ray.leaf_count;
    if (count == 0 && c.fixed_bits == 0) { // the tree's sparse reduction of no leaf: its clear
        if (!c.depth) {
            batch.composited[r] = eq::clear_leaf;
        } else {
            batch.composited[r] = eq::clear_depth_leaf.c;
            batch.depth[r] = eq::clear_depth_leaf.d;
        }
        return;
    }
    const eq::ka* leaves = batch.leaves.data() + ray.first_value;
    const uint32_t* at = batch.leaf_at.data() + ray.first_value;
    const uint32_t first = static_cast<uint32_t>(eq::first_leaf(s, ray.tree_span));
    auto place = [&] {
        scratch.positions.resize(count);
        for (size_t i = 0; i < count; ++i) scratch.positions[i] = first + at[i];
    };
    if (c.fixed_bits != 0) {
        place();
        switch (c.fixed_bits) {
        case 8: batch.composited[r] = sparse_fixed<255u>(scratch, leaves, count); break;
        case 12: batch.composited[r] = sparse_fixed<4095u>(scratch, leaves, count); break;
        default: batch.composited[r] = sparse_fixed<65535u>(scratch, leaves, count); break;
        }
        if (s.count == 0) batch.composited[r] = eq::clear_leaf; // as tree_composite_fixed
        if (!c.depth) return;
    }
    place();
    if (!c.depth) {
        scratch.level.assign(leaves, leaves + count);
        batch.composited[r] = eq::tree_reduce_sparse(
            scratch.positions.data(), scratch.level.data(), count, eq::clear_leaf,
            [](const eq::ka& f, const eq::ka& b) { return eq::combine(f, b); });
        return;
    }
    scratch.depth_leaves.resize(count);
    for (size_t i = 0; i < count; ++i) {
        scratch.depth_leaves[i] = eq::depth_leaf(leaves[i], ray.geom, s, static_cast<int>(at[i]));
    }
    const eq::kad out = eq::tree_reduce_sparse(
        scratch.positions.data(), scratch.depth_leaves.data(), count, eq::clear_depth_leaf,
        [](const eq::kad& f, const eq::kad& b) { return eq::combine(f, b); });
    if (c.fixed_bits == 0) batch.composited[r] = out.c; // the depth channel stays float
    batch.depth[r] = out.d;
}

// Every ray of the batch through the tree (spread over `exec`; `work`: the leaves to join).
void composite_rays(const vcp_config& c, ray_batch& batch, const executor& exec, uint64_t work)
{
    exec.for_each(batch.rays.size(), k_rays_per_task, work, [&](size_t r0, size_t r1) {
        vcp_scratch scratch;
        for (size_t r = r0; r < r1; ++r) {
            if (c.raytrace)
                select_and_composite(scratch, batch, r);
            else if (batch.compact)
                composite_compact(c, scratch, batch, r);
            else
                composite_dense(c, scratch, batch, r);
        }
    });
}

} // namespace

// Leaf j is the j-th slice of the principal axis in depth order, so the tree has as many leaves
// as the next power of two above the volume's side along that axis; slices a ray does not
// sample are clear leaves (eq::tree_composite).
void vcp_composite(const vcp_config& c, ray_batch& batch, const executor& exec)
{
    batch.composited.resize(batch.rays.size());
    batch.depth.assign(c.depth ? batch.rays.size() : 0, 0.0f);
    if (c.raytrace) batch.hits.resize(batch.rays.size());
    // The leaves to join: the kept ones of a compact batch, else every sample's.
    const uint64_t work = batch.compact && !c.raytrace ? batch_total(batch, &ray_record::leaf_count)
                                                       : batch.values.size();
    if (batch.compact && !c.raytrace && work == 0 && c.fixed_bits == 0 && !c.depth) {
        // No ray kept a leaf (a row of empty space): each is composite_compact's clear, set
        // without a pass over the rays.
        std::fill(batch.composited.begin(), batch.composited.end(), eq::clear_leaf);
    } else {
        composite_rays(c, batch, exec, work);
    }
    if (c.raytrace) return;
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
