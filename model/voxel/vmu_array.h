// SPDX-License-Identifier: MIT
// The VMU as a whole (s.4.2.2): a ray batch reaches every node at once; node k reads the ray's
// sample on its slice k of the principal axis from its own bank. Then the batch goes to the LUT.
// Under a what-if architecture (another memory organisation, or equal-step sampling) it also
// counts which bank each read would hit, and a ray whose reads crowd one bank stalls the
// pipeline until that bank has served them (s.6.1). The per-ray work is kernel::vmu_read; this
// unit owns the beam's mode registers (RV_BEAM_*) and the timing.
#ifndef RV_MODEL_VOXEL_VMU_ARRAY_H
#define RV_MODEL_VOXEL_VMU_ARRAY_H

#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "common/mmio_unit.h"
#include "common/reg_field.h"
#include "common/simulation.h"
#include "kernels/vmu_kernel.h"
#include "voxel/bank_map.h"
#include "voxel/vmu_node.h"

namespace rv {

class vmu_array : public mmio_unit {
public:
    tlm_utils::simple_target_socket<vmu_array> rays_in;       // from the ray generator
    tlm_utils::simple_initiator_socket<vmu_array> values_out; // to the c/alpha-LUT

    vmu_array(sc_core::sc_module_name name, sc_core::sc_vector<vmu_node>& nodes);

    // The beam's modes as its registers hold them.
    kernel::vmu_config config() const;
    // The simulator state to use (the platform's; by default the unit's own).
    void attach(simulation& sim) { m_sim = &sim; }

private:
    // The nodes' banks as the kernel reads them: node k's bank of axis a.
    // (Plain pointers: the kernel reads a node for every voxel, and sc_vector's operator[] is a
    // checked lookup.)
    struct node_banks {
        const vmu_node* const* nodes;
        // Every node's slice of each axis (axis a, node k at a * node_count + k), in one array
        // so that a read costs one lookup (see refresh_slices).
        const kernel::detail::slice_ref* slices;
        size_t node_count;
        uint32_t dims[3]; // the volume's sides, as node 0 holds them
        // Forced inline: GCC keeps it out of line inside the large vmu_read, one call per voxel.
        [[gnu::always_inline]] uint32_t voxel(unsigned a, unsigned k, uint32_t u, uint32_t v) const
        {
            return nodes[k]->voxel(static_cast<axis>(a), u, v);
        }
        uint32_t dim(unsigned a) const { return dims[a]; }
        unsigned voxel_bytes() const { return nodes[0]->voxel_bytes(); }
        // Node k's slice of axis a for the kernel's reads (voxel (u, v) at u + n_u v).
        const kernel::detail::slice_ref& slice(unsigned a, unsigned k) const
        {
            return slices[a * node_count + k];
        }
    };
    // The slices' table for the banks as they are now (after a new volume's configuration).
    void refresh_slices(uint64_t volume);

    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

    sc_core::sc_vector<vmu_node>& m_nodes;
    std::vector<const vmu_node*> m_node_ptrs; // the same nodes, for the kernel's reads
    std::vector<kernel::detail::slice_ref> m_slices;
    uint64_t m_slices_volume = UINT64_MAX; // the node writes the table was made after
    const reg_field<bool> m_continuous, m_account, m_raytrace, m_gradient, m_rt_gradient;
    const reg_field<uint32_t> m_memory;
    const reg_value<float> m_rt_delta;
    const reg_value<uint32_t> m_cycle_ps;
    simulation m_own_sim{simulation_config{1}}; // alone (a unit test): serial
    simulation* m_sim = &m_own_sim;
    bank_load m_load;
    uint64_t m_frame_stalls = 0; // stall cycles so far in this frame: they delay every later row
};

} // namespace rv

#endif
