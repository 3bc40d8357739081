// SPDX-License-Identifier: MIT
// The VMU as a whole (s.4.2.2): a ray batch reaches every node at once; node k reads the ray's
// sample on its slice k of the principal axis from its own bank. Then the batch goes to the LUT.
// Under a what-if architecture (another memory organisation, or equal-step sampling) it also
// counts which bank each read would hit, and a ray whose reads crowd one bank stalls the
// pipeline until that bank has served them (s.6.1).
#ifndef RV_MODEL_VOXEL_VMU_ARRAY_H
#define RV_MODEL_VOXEL_VMU_ARRAY_H

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "voxel/bank_map.h"
#include "voxel/vmu_node.h"

namespace rv {

class vmu_array : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<vmu_array> rays_in;      // from the ray generator
    tlm_utils::simple_initiator_socket<vmu_array> values_out; // to the c/alpha-LUT

    vmu_array(sc_core::sc_module_name name, sc_core::sc_vector<vmu_node>& nodes);

private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    // Ray tracing: the 5-voxel reads of every ray (s.4.2.2 (3)).
    void read_traced(ray_batch& batch);
    sc_core::sc_vector<vmu_node>& m_nodes;
    bank_load m_load;
    uint64_t m_frame_stalls = 0; // stall cycles so far in this frame: they delay every later row
};

} // namespace rv

#endif
