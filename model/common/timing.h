// SPDX-License-Identifier: MIT
// The machine cycle (s.4.4): the voxel read time of a VMU node. SystemC-free.
#ifndef RV_MODEL_COMMON_TIMING_H
#define RV_MODEL_COMMON_TIMING_H

#include <cstdint>

#include "revolver/revolver_regs.h"

namespace rv {

// Discrete model: one random access. Continuous model: 4 reads, which the DRAM layout makes two
// page-mode pairs (the paper's 2 x (160 + 80) = 480 ns), 4 random accesses, or one access and
// 3 page-mode cycles. Ray tracing (s.5.3): 5 reads, the crossed voxel and its neighbours above
// and below in page mode, the left and right ones random: 3 x 160 + 2 x 80 = 640 ns.
inline uint64_t machine_cycle_ps(bool continuous, uint32_t access_ps, uint32_t page_ps,
                                 uint32_t layout, bool raytrace = false)
{
    if (raytrace) return 3ull * access_ps + 2ull * page_ps;
    if (!continuous) return access_ps;
    switch (layout) {
    case RV_DRAM_LAYOUT_RANDOM: return 4ull * access_ps;
    case RV_DRAM_LAYOUT_PAGE_ROW: return static_cast<uint64_t>(access_ps) + 3ull * page_ps;
    default: return 2ull * (static_cast<uint64_t>(access_ps) + page_ps);
    }
}

} // namespace rv

#endif
