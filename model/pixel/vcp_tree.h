// SPDX-License-Identifier: MIT
// VCP tree (s.4.3, Fig. 7): log2(n) levels of nodes, each evaluating eq. (4) once, pairwise.
#ifndef RV_MODEL_PIXEL_VCP_TREE_H
#define RV_MODEL_PIXEL_VCP_TREE_H

#include <vector>

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/ray_packet.h"

namespace rv {

class vcp_tree : public mmio_unit {
public:
    tlm_utils::simple_target_socket<vcp_tree> leaves_in;    // from the LUT
    tlm_utils::simple_initiator_socket<vcp_tree> pixels_out; // to the shading unit

    explicit vcp_tree(sc_core::sc_module_name name);

private:
    void link_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    void select_and_composite(ray_batch& batch);
    std::vector<eq::ka> m_level;       // the leaves of one ray
    std::vector<eq::kad> m_depth_level; // the same with the depth channel
    std::vector<eq::kad> m_depth_leaves;
    std::vector<eq::ka_fixed> m_fixed_level;
};

} // namespace rv

#endif
