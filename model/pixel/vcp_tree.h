// SPDX-License-Identifier: MIT
// VCP tree (s.4.3, Fig. 7): log2(n) levels of nodes, each evaluating eq. (4) once, pairwise. The
// per-ray work is kernel::vcp_composite; this unit owns its control registers and the timing.
#ifndef RV_MODEL_PIXEL_VCP_TREE_H
#define RV_MODEL_PIXEL_VCP_TREE_H

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "common/simulation.h"
#include "kernels/vcp_kernel.h"

namespace rv {

class vcp_tree : public mmio_unit {
public:
    tlm_utils::simple_target_socket<vcp_tree> leaves_in;     // from the LUT
    tlm_utils::simple_initiator_socket<vcp_tree> pixels_out; // to the shading unit

    explicit vcp_tree(sc_core::sc_module_name name);

    // The modes as the registers hold them.
    kernel::vcp_config config() const;
    // The simulator state to use (the platform's; by default the unit's own).
    void attach(simulation& sim) { m_sim = &sim; }

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

    const reg_value<uint32_t> m_ctrl, m_cycle_ps, m_latency;
    const reg_field<uint32_t> m_precision;
    const reg_field<bool> m_raytrace;
    simulation m_own_sim{simulation_config{1}}; // alone (a unit test): serial
    simulation* m_sim = &m_own_sim;
};

} // namespace rv

#endif
