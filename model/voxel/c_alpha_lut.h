// SPDX-License-Identifier: MIT
// c/alpha-LUT (s.4.2.3, Fig. 6): colour, transparency and refractive index per voxel value. The
// per-sample work is kernel::lut_classify; this unit owns the table memory, its mode registers
// and the timing.
#ifndef RV_MODEL_VOXEL_C_ALPHA_LUT_H
#define RV_MODEL_VOXEL_C_ALPHA_LUT_H

#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "common/simulation.h"
#include "kernels/lut_kernel.h"

namespace rv {

using eq::lut_entry;

class c_alpha_lut : public mmio_unit {
public:
    tlm_utils::simple_target_socket<c_alpha_lut> values_in;     // from the VMU
    tlm_utils::simple_initiator_socket<c_alpha_lut> leaves_out; // to the VCP tree

    explicit c_alpha_lut(sc_core::sc_module_name name);

    // The entry at a fractional index: linear between the two neighbours, clamped to the table.
    lut_entry lookup(float index) const;
    // The index mode as LUT_MODE holds it.
    eq::lut_indexing indexing() const;
    // The modes as the registers hold them.
    kernel::lut_config config() const;
    // The simulator state to use (the platform's; by default the unit's own).
    void attach(simulation& sim)
    {
        m_sim = &sim;
        publish();
    }

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

    tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset, unsigned char* data,
                                          unsigned len, bool debug) override;
    const reg_field<uint32_t> m_index;
    const reg_field<bool> m_opacity_correct, m_raytrace, m_gradient;
    const reg_value<uint32_t> m_mode, m_cycle_ps, m_latency;
    const reg_value<float> m_rt_delta;
    // Tells the simulator's acceleration the table and its index mode (it is no part of the
    // machine: docs/design.md, "Simulation speed").
    void publish();

    std::vector<lut_entry> m_table; // ENTRIES entries, allocated when ENTRIES is written
    uint64_t m_table_version = 0;   // changes with every write to the table
    simulation m_own_sim{simulation_config{1}}; // alone (a unit test): serial
    simulation* m_sim = &m_own_sim;
};

} // namespace rv

#endif
