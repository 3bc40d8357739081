// SPDX-License-Identifier: MIT
#include "voxel/vmu_array.h"

#include "revolver/revolver_regs.h"

namespace rv {

vmu_array::vmu_array(sc_core::sc_module_name name, sc_core::sc_vector<vmu_node>& nodes)
    : sc_module(name), rays_in("rays_in"), values_out("values_out"), m_nodes(nodes)
{
    rays_in.register_b_transport(this, &vmu_array::b_transport);
}

void vmu_array::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch& batch = *batch_of(gp.get_data_ptr());
    for (const ray_record& ray : batch.rays) {
        const eq::slice_range& s = ray.slices;
        for (int j = 0; j < s.count; ++j) {
            const int k = s.first + j * s.step; // depth order: reversed for a negative direction
            batch.values[ray.first_value + j] = m_nodes[k].sample(ray, batch.continuous);
        }
    }
    // The row's last ray leaves the nodes LATENCY cycles after it entered.
    delay += mmio_unit::cycles(m_nodes[0].regs().get(RV_VMU_LATENCY), batch.cycle_ps);
    values_out->b_transport(gp, delay);
}

} // namespace rv
