// SPDX-License-Identifier: MIT
#include "pixel/vcp_tree.h"

#include "revolver/revolver_regs.h"

namespace rv {

eq::ka vcp_reduce(std::vector<eq::ka>& level)
{
    // eq. (4): K(m,l) = K(m+1,2l) + alpha(m+1,2l) K(m+1,2l+1), alpha(m,l) = product.
    for (size_t width = level.size(); width > 1; width /= 2) {
        for (size_t l = 0; l < width / 2; ++l) {
            level[l] = eq::combine(level[2 * l], level[2 * l + 1]);
        }
    }
    return level[0];
}

vcp_tree::vcp_tree(sc_core::sc_module_name name)
    : mmio_unit(name, "VCP", RV_VCP_SIZE), leaves_in("leaves_in"), pixels_out("pixels_out")
{
    leaves_in.register_b_transport(this, &vcp_tree::link_transport);
}

// Leaf j is the j-th slice of the principal axis in depth order, so the tree has as many leaves
// as the next power of two above the volume's side along that axis.
void vcp_tree::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch& batch = *batch_of(gp.get_data_ptr());
    batch.composited.resize(batch.rays.size());
    for (size_t r = 0; r < batch.rays.size(); ++r) {
        const ray_record& ray = batch.rays[r];
        const eq::slice_range& s = ray.slices;
        if (s.count == 0) {
            batch.composited[r] = eq::clear_leaf;
            continue;
        }
        const int n = static_cast<int>(batch.dims[s.axis]);
        size_t leaves = 1;
        while (leaves < static_cast<size_t>(n)) leaves *= 2;
        m_level.assign(leaves, eq::clear_leaf);
        // Depth position of the first sampled slice among all n slices in depth order.
        const int first_leaf = s.step > 0 ? s.first : n - 1 - s.first;
        for (int j = 0; j < s.count; ++j) {
            m_level[static_cast<size_t>(first_leaf + j)] = batch.leaves[ray.first_value + j];
        }
        batch.composited[r] = vcp_reduce(m_level);
    }
    pixels_out->b_transport(gp, delay);
}

} // namespace rv
