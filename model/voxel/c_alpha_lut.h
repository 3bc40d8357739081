// SPDX-License-Identifier: MIT
// c/alpha-LUT (s.4.2.3, Fig. 6): colour, transparency and refractive index per voxel value.
#ifndef RV_MODEL_VOXEL_C_ALPHA_LUT_H
#define RV_MODEL_VOXEL_C_ALPHA_LUT_H

#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/ray_packet.h"

namespace rv {

using eq::lut_entry;

class c_alpha_lut : public mmio_unit {
public:
    tlm_utils::simple_target_socket<c_alpha_lut> values_in;     // from the VMU
    tlm_utils::simple_initiator_socket<c_alpha_lut> leaves_out; // to the VCP tree

    explicit c_alpha_lut(sc_core::sc_module_name name);

    // The entry at a fractional index: linear between the two neighbours, clamped to the table.
    lut_entry lookup(float index) const;

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    void mark_candidates(ray_batch& batch, bool by_difference);

    tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset, unsigned char* data,
                                          unsigned len, bool debug) override;
    std::vector<lut_entry> m_table; // ENTRIES entries, allocated when ENTRIES is written
};

} // namespace rv

#endif
