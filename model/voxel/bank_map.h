// SPDX-License-Identifier: MIT
// Which memory bank serves a voxel read, under ReVolver's triple storage and the alternatives the
// paper argues against (s.6.1, Fig. 3), and the per-ray bank load that decides conflicts.
// SystemC-free.
#ifndef RV_MODEL_VOXEL_BANK_MAP_H
#define RV_MODEL_VOXEL_BANK_MAP_H

#include <cstdint>
#include <vector>

#include "revolver/revolver_regs.h"

namespace rv {

// Bank of voxel (x, y, z) for a ray whose principal axis is `axis`, with `banks` banks.
// Triple storage: node i holds slice i of each axis, and a ray reads the banks of its principal
// axis, so the bank is the voxel's coordinate along that axis. CUBE's skewed single copy: bank
// (x + y + z) mod n. A single copy with one z-slice per bank: bank z.
inline unsigned bank_of(uint32_t memory, unsigned axis, const uint32_t voxel[3], unsigned banks)
{
    switch (memory) {
    case RV_MODE_MEMORY_SKEWED: return (voxel[0] + voxel[1] + voxel[2]) % banks;
    case RV_MODE_MEMORY_SLICES: return voxel[2] % banks;
    default: return voxel[axis] % banks;
    }
}

// The reads one ray makes, per bank. Each bank serves `capacity` reads per machine cycle (what
// a triple-storage node reads in a cycle: 1 discrete, 4 continuous); a ray takes as many cycles
// as its busiest bank needs, and every read beyond a bank's capacity is a conflict.
class bank_load {
public:
    explicit bank_load(unsigned banks) : m_load(banks, 0) {}

    void add(unsigned bank)
    {
        if (m_load[bank]++ == 0) m_touched.push_back(bank);
    }

    // Ends the ray: returns its cycles (>= 1) and adds its conflicting reads to `conflicts`.
    uint32_t finish(uint32_t capacity, uint64_t& conflicts)
    {
        uint32_t busiest = 0;
        for (unsigned b : m_touched) {
            if (m_load[b] > capacity) conflicts += m_load[b] - capacity;
            if (m_load[b] > busiest) busiest = m_load[b];
            m_load[b] = 0;
        }
        m_touched.clear();
        const uint32_t cycles = (busiest + capacity - 1) / capacity;
        return cycles > 1 ? cycles : 1;
    }

private:
    std::vector<uint32_t> m_load;
    std::vector<unsigned> m_touched;
};

} // namespace rv

#endif
