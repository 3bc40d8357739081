// SPDX-License-Identifier: MIT
#include "pixel/vcp_tree.h"

#include "revolver/revolver_regs.h"

namespace rv {

vcp_tree::vcp_tree(sc_core::sc_module_name name)
    : mmio_unit(name, "VCP", RV_VCP_SIZE), leaves_in("leaves_in"), pixels_out("pixels_out")
{
    leaves_in.register_b_transport(this, &vcp_tree::link_transport);
}

// Leaf j is the j-th slice of the principal axis in depth order, so the tree has as many leaves
// as the next power of two above the volume's side along that axis; slices a ray does not
// sample are clear leaves (eq::tree_composite).
void vcp_tree::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch& batch = *batch_of(gp.get_data_ptr());
    const bool with_depth = (m_regs.get(RV_VCP_CTRL) & RV_VCP_CTRL_DEPTH) != 0;
    batch.composited.resize(batch.rays.size());
    batch.depth.assign(with_depth ? batch.rays.size() : 0, 0.0f);
    if (batch.raytrace) {
        select_and_composite(batch);
        delay += cycles(m_regs.get(RV_VCP_LATENCY), batch.cycle_ps);
        pixels_out->b_transport(gp, delay);
        return;
    }
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const eq::slice_range& s = ray.slices;
        const int n = eq::tree_span(s, static_cast<int>(batch.dims[s.axis]));
        const eq::ka* leaves = batch.leaves.data() + ray.first_value;
        if (batch.fixed_bits != 0) {
            batch.composited[r] =
                eq::tree_composite_fixed(leaves, s, n, batch.fixed_bits, m_fixed_level);
            if (!with_depth) continue;
        } else if (!with_depth) {
            batch.composited[r] = eq::tree_composite(leaves, s, n, eq::clear_leaf, m_level);
            continue;
        }
        m_depth_leaves.resize(static_cast<size_t>(s.count));
        for (int j = 0; j < s.count; ++j) {
            m_depth_leaves[j] = eq::depth_leaf(leaves[j], ray.geom, s, j);
        }
        const eq::kad out = eq::tree_composite(m_depth_leaves.data(), s, n, eq::clear_depth_leaf,
                                               m_depth_level);
        if (batch.fixed_bits == 0) batch.composited[r] = out.c; // the depth channel stays float
        batch.depth[r] = out.d;
    }
    // The tree is pipelined, one level a cycle: a ray leaves LATENCY (= LEVELS) cycles later.
    delay += cycles(m_regs.get(RV_VCP_LATENCY), batch.cycle_ps);
    // The section's leaf is in front of everything behind it: one more node after the tree.
    for (size_t r = 0; r < batch.section_leaves.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        if (!ray.section) continue;
        const eq::ka& front = batch.section_leaves[r];
        if (with_depth) {
            batch.depth[r] = static_cast<float>(ray.section_t) * (1.0f - front.alpha) +
                             front.alpha * batch.depth[r];
        }
        batch.composited[r] = eq::combine(front, batch.composited[r]);
    }
    pixels_out->b_transport(gp, delay);
}

// Ray tracing (s.5.1): alongside compositing the tree selects each ray's nearest surface
// candidate; the pixel value is eq. (1) up to the sample before the main ray's hit (the later
// leaves are clear). Without a hit the ray is composited to its end.
void vcp_tree::select_and_composite(ray_batch& batch)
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
        const int n = eq::tree_span(s, static_cast<int>(batch.dims[s.axis]));
        batch.composited[r] = eq::tree_composite(batch.leaves.data() + o, s, n, eq::clear_leaf, m_level);
    }
}

} // namespace rv
