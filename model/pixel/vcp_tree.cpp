// SPDX-License-Identifier: MIT
// The VCP tree unit (s.4.3): its registers, its kernel, its latency (vcp_tree.h).
#include "pixel/vcp_tree.h"

#include "common/ray_link.h"
#include "revolver/revolver_regs.h"

namespace rv {

vcp_tree::vcp_tree(sc_core::sc_module_name name)
    : mmio_unit(name, "VCP", RV_VCP_SIZE), leaves_in("leaves_in"), pixels_out("pixels_out"),
      m_ctrl(m_regs, RV_VCP_CTRL), m_cycle_ps(m_regs, RV_VCP_CYCLE_PS),
      m_latency(m_regs, RV_VCP_LATENCY),
      m_precision(RV_REG_FIELD(uint32_t, m_regs, RV_VCP_CTRL, MODE_PRECISION)),
      m_raytrace(RV_REG_FIELD(bool, m_regs, RV_VCP_CTRL, MODE_RAYTRACE))
{
    leaves_in.register_b_transport(this, &vcp_tree::link_transport);
}

kernel::vcp_config vcp_tree::config() const
{
    kernel::vcp_config c;
    c.depth = (m_ctrl & RV_VCP_CTRL_DEPTH) != 0;
    c.fixed_bits = rv_precision_bits(m_precision);
    c.raytrace = m_raytrace;
    return c;
}

void vcp_tree::link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay)
{
    ray_batch* batch = batch_of(gp);
    if (batch == nullptr) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    kernel::vcp_composite(config(), *batch, m_sim->executor());
    // The tree is pipelined, one level a cycle: a ray leaves LATENCY (= LEVELS) cycles later.
    delay += cycles(m_latency, m_cycle_ps);
    gp.set_response_status(send_batch(pixels_out, *batch, delay));
}

} // namespace rv
