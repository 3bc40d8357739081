// SPDX-License-Identifier: MIT
// One VMU node (s.4.2.2, Figs. 4-5): banks X, Y, Z holding slice i of each axis. The beam read
// (vmu_array, kernel::vmu_read) reads them through voxel().
#ifndef RV_MODEL_VOXEL_VMU_NODE_H
#define RV_MODEL_VOXEL_VMU_NODE_H

#include <array>
#include <cstdint>
#include <vector>

#include "common/fault_plan.h"
#include "common/mmio_unit.h"
#include "common/sampling.h"
#include "common/volume_view.h"

namespace rv {

enum axis : unsigned { axis_x = 0, axis_y = 1, axis_z = 2 };

class vmu_node : public mmio_unit {
public:
    vmu_node(sc_core::sc_module_name name, unsigned index);

    unsigned index() const { return m_index; }
    // Bytes held in the bank of `a` (0 when this node holds no slice of that axis).
    size_t bank_bytes(axis a) const { return m_banks[a].size(); }
    // Voxel (u, v) of this node's slice of axis a; u is the lower-numbered other axis.
    // Layout (the shared header's RV_VMU_BANK_*_OFFSET): offset = u + n_u * v. Inline: the beam's
    // kernel reads every voxel through it.
    uint32_t voxel(axis a, uint32_t u, uint32_t v) const
    {
        const size_t offset = (u + static_cast<size_t>(m_dims[eq::slice_u(a)]) * v) * m_voxel_bytes;
        return decode_voxel(m_banks[a].data() + offset, m_voxel_bytes);
    }
    uint32_t dim(axis a) const { return m_dims[a]; }
    // The bank of axis a as stored (voxel (u, v) at u + n_u v), empty if this node holds none.
    const uint8_t* bank_data(axis a) const { return m_banks[a].data(); }
    unsigned voxel_bytes() const { return m_voxel_bytes; }
    // Writes to the banks (and reconfigurations) so far: the simulator's acceleration rebuilds
    // what it knows of the volume when they change (docs/design.md, "Simulation speed").
    uint64_t writes() const { return m_writes; }
    // Fault injection: a bank_flip fault flips a bit of a voxel this node has stored.
    void set_faults(fault_plan& plan) { m_faults = &plan; }
    // The positional sum of the bank of `a` as stored (revolver_regs.h, "Upload verification"):
    // each voxel weighted by its index in the host's order; 0 for a bank this node does not hold.
    uint64_t bank_sum(axis a) const;

private:
    tlm::tlm_response_status serve_memory(bool is_write, uint64_t offset, unsigned char* data,
                                          unsigned len, bool debug) override;
    void configure();

    const unsigned m_index;
    std::array<uint32_t, 3> m_dims{};
    unsigned m_voxel_bytes = 1;
    uint64_t m_writes = 0;
    std::array<std::vector<uint8_t>, 3> m_banks; // allocated only for the slices this node holds
    std::array<uint64_t, 3> m_sum_latched{};     // SUM_*_HI reads the high word of the last LO
    fault_plan* m_faults = nullptr;
};

} // namespace rv

#endif
