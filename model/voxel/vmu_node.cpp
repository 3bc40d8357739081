// SPDX-License-Identifier: MIT
// One VMU node (s.4.2.2): its X, Y, Z banks, allocated for the uploaded volume (vmu_node.h).
#include "voxel/vmu_node.h"

#include <cstring>

#include "revolver/revolver_regs.h"

namespace rv {

vmu_node::vmu_node(sc_core::sc_module_name name, unsigned index)
    : mmio_unit(name, "VMU", RV_VMU_REGS_SIZE), m_index(index)
{
    m_regs.set(RV_VMU_INDEX, index);
    m_regs.on_write(RV_VMU_BANK_CTRL, [this](uint32_t v) {
        if (v & RV_VMU_BANK_CTRL_CONFIGURE) {
            configure();
        }
    });
    m_regs.on_read(RV_VMU_BANK_STATUS, [this] {
        return (m_banks[axis_x].empty() ? 0u : RV_VMU_BANK_X_PRESENT) |
               (m_banks[axis_y].empty() ? 0u : RV_VMU_BANK_Y_PRESENT) |
               (m_banks[axis_z].empty() ? 0u : RV_VMU_BANK_Z_PRESENT);
    });
    // Upload verification: reading a sum's low word reads the bank back and latches the sum.
    static constexpr uint32_t lo[3] = {RV_VMU_SUM_X_LO, RV_VMU_SUM_Y_LO, RV_VMU_SUM_Z_LO};
    static constexpr uint32_t hi[3] = {RV_VMU_SUM_X_HI, RV_VMU_SUM_Y_HI, RV_VMU_SUM_Z_HI};
    for (unsigned a = 0; a < 3; ++a) {
        m_regs.on_read(lo[a], [this, a] {
            m_sum_latched[a] = bank_sum(static_cast<axis>(a));
            return static_cast<uint32_t>(m_sum_latched[a]);
        });
        m_regs.on_read(hi[a], [this, a] { return static_cast<uint32_t>(m_sum_latched[a] >> 32); });
    }
}

uint64_t vmu_node::bank_sum(axis a) const
{
    const std::vector<uint8_t>& bank = m_banks[a];
    if (bank.empty()) return 0;
    // The bank holds slice i = m_index of axis a, voxel (u, v) at u + n_u v, u the lower of the
    // other two axes; its index in the host's order is x + nx (y + ny z).
    const uint64_t nx = m_dims[0], ny = m_dims[1];
    const uint64_t stride[3] = {1, nx, nx * ny};
    const unsigned ua = eq::slice_u(a), va = 3 - a - ua;
    const uint32_t nu = m_dims[ua], nv = m_dims[va];
    uint64_t sum = 0;
    size_t at = 0;
    for (uint32_t v = 0; v < nv; ++v) {
        const uint64_t base = m_index * stride[a] + v * stride[va];
        for (uint32_t u = 0; u < nu; ++u, at += m_voxel_bytes) {
            sum += rv_voxel_sum_term(base + u * stride[ua], decode_voxel(&bank[at], m_voxel_bytes));
        }
    }
    return sum;
}

// Node i holds slice i of every axis that is longer than i: the triple storage of s.4.2.2.
void vmu_node::configure()
{
    m_dims = {m_regs.get(RV_VMU_DIM_X), m_regs.get(RV_VMU_DIM_Y), m_regs.get(RV_VMU_DIM_Z)};
    m_voxel_bytes = m_regs.get(RV_VMU_FORMAT) == RV_VOL_FORMAT_U16 ? 2u : 1u;
    ++m_writes;
    if (m_faults != nullptr) m_faults->on_configure(m_index, m_dims, m_voxel_bytes);
    for (unsigned a = 0; a < 3; ++a) {
        size_t slice_voxels = static_cast<size_t>(m_dims[(a + 1) % 3]) * m_dims[(a + 2) % 3];
        std::vector<uint8_t> bank;
        if (m_index < m_dims[a]) {
            bank.assign(slice_voxels * m_voxel_bytes, 0);
        }
        m_banks[a].swap(bank); // frees what the previous volume needed
    }
}

tlm::tlm_response_status vmu_node::serve_memory(bool is_write, uint64_t addr, unsigned char* data,
                                                unsigned len, bool)
{
    static const uint64_t bank_base[3] = {RV_VMU_BANK_X_OFFSET, RV_VMU_BANK_Y_OFFSET,
                                          RV_VMU_BANK_Z_OFFSET};
    // Bank writes take no time of their own: the bus's transfer time covers the page-mode
    // DRAM writes, which keep up with the bus.
    for (unsigned a = 0; a < 3; ++a) {
        if (addr >= bank_base[a] && addr < bank_base[a] + RV_VMU_BANK_SIZE) {
            std::vector<uint8_t>& bank = m_banks[a];
            const uint64_t off = addr - bank_base[a];
            if (off + len > bank.size()) {
                return tlm::TLM_ADDRESS_ERROR_RESPONSE; // beyond what this volume allocated
            }
            if (is_write) {
                ++m_writes;
                std::memcpy(bank.data() + off, data, len);
                uint64_t flip = 0;
                if (a == axis_x && m_faults != nullptr &&
                    m_faults->flip_due(m_index, off, len, flip)) {
                    bank[flip] ^= fault_plan::k_flip_mask; // a soft error after the write
                }
            } else {
                std::memcpy(data, bank.data() + off, len);
            }
            return tlm::TLM_OK_RESPONSE;
        }
    }
    return tlm::TLM_ADDRESS_ERROR_RESPONSE;
}

} // namespace rv
