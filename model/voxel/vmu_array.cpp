// SPDX-License-Identifier: MIT
// The VMU beam read (s.4.2.2, s.6.1): mode registers, node reads, stalls (vmu_array.h).
#include "voxel/vmu_array.h"

#include "common/ray_link.h"
#include "kernels/beam_acceleration.h"
#include "revolver/revolver_regs.h"

namespace rv {

vmu_array::vmu_array(sc_core::sc_module_name name, sc_core::sc_vector<vmu_node>& nodes)
    : mmio_unit(name, "BEAM", RV_BEAM_SIZE), rays_in("rays_in"), values_out("values_out"),
      m_nodes(nodes), m_continuous(RV_REG_FIELD(bool, m_regs, RV_BEAM_MODE, MODE_MODEL)),
      m_account(RV_REG_FIELD(bool, m_regs, RV_BEAM_MODE, MODE_ACCOUNT)),
      m_raytrace(RV_REG_FIELD(bool, m_regs, RV_BEAM_MODE, MODE_RAYTRACE)),
      m_gradient(RV_REG_FIELD(bool, m_regs, RV_BEAM_MODE, MODE_GRADIENT)),
      m_rt_gradient(RV_REG_FIELD(bool, m_regs, RV_BEAM_MODE, BEAM_MODE_RT_GRADIENT)),
      m_memory(RV_REG_FIELD(uint32_t, m_regs, RV_BEAM_MODE, MODE_MEMORY)),
      m_rt_delta(m_regs, RV_BEAM_RT_DELTA), m_cycle_ps(m_regs, RV_BEAM_CYCLE_PS),
      m_load(static_cast<unsigned>(nodes.size()))
{
    rays_in.register_b_transport(this, &vmu_array::b_transport);
    for (const vmu_node& n : nodes) m_node_ptrs.push_back(&n);
    // The SCU writes MODE when a frame starts: no stall of an earlier (perhaps aborted) frame
    // carries over.
    m_regs.on_write(RV_BEAM_MODE, [this](uint32_t) {
        m_frame_stalls = 0;
        m_sim->computed_samples = 0;
    });
}

kernel::vmu_config vmu_array::config() const
{
    kernel::vmu_config c;
    c.continuous = m_continuous; // RV_MODE_MODEL_CONTINUOUS is 1
    c.memory = m_memory;
    c.account = m_account;
    c.raytrace = m_raytrace;
    c.gradient = m_gradient;
    c.rt_gradient = m_raytrace && m_rt_gradient;
    c.rt_delta = m_rt_delta;
    return c;
}

void vmu_array::refresh_slices(uint64_t volume)
{
    if (volume == m_slices_volume) return;
    const size_t n = m_node_ptrs.size();
    m_slices.resize(3 * n);
    for (unsigned a = 0; a < 3; ++a) {
        for (size_t k = 0; k < n; ++k) {
            const vmu_node& node = *m_node_ptrs[k];
            const unsigned bytes = node.voxel_bytes();
            m_slices[a * n + k] = kernel::detail::slice_ref{
                node.bank_data(static_cast<axis>(a)), bytes,
                static_cast<size_t>(node.dim(static_cast<axis>(eq::slice_u(a)))) * bytes, bytes};
        }
    }
    m_slices_volume = volume;
}

void vmu_array::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch* batch = batch_of(gp);
    if (batch == nullptr) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    kernel::vmu_config c = config();
    uint64_t volume = 0;
    for (const vmu_node* n : m_node_ptrs) volume += n->writes();
    refresh_slices(volume);
    const vmu_node& first = *m_node_ptrs[0];
    const node_banks banks{m_node_ptrs.data(),
                           m_slices.data(),
                           m_node_ptrs.size(),
                           {first.dim(axis_x), first.dim(axis_y), first.dim(axis_z)}};
    kernel::accelerate_beam(c, *m_sim, banks, volume);
    kernel::vmu_read(c, banks, m_load, static_cast<unsigned>(m_nodes.size()), *batch,
                     m_sim->executor());
    m_sim->computed_samples += kernel::computed_samples(*batch);
    // The row's last ray leaves the nodes LATENCY cycles after it entered, later by every stall
    // of this frame so far (the pipeline waited for the busy banks).
    m_frame_stalls += batch->stall_cycles;
    delay += cycles(m_nodes[0].regs().get(RV_VMU_LATENCY) + m_frame_stalls, m_cycle_ps);
    // The next frame starts without stalls; ray tracing's last row has later generations (its
    // gradient normals' stalls), so there the SCU's MODE write at the next frame clears them.
    if (batch->last && !c.raytrace) m_frame_stalls = 0;
    gp.set_response_status(send_batch(values_out, *batch, delay));
}

} // namespace rv
