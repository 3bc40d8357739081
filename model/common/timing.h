// SPDX-License-Identifier: MIT
// The machine cycle (s.4.4): the voxel read time of a VMU node. SystemC-free. The formula is
// rv_machine_cycle_ps in the shared register header; this wrapper keeps the model's spelling.
#ifndef RV_MODEL_COMMON_TIMING_H
#define RV_MODEL_COMMON_TIMING_H

#include <cstdint>

#include "revolver/revolver_regs.h"

namespace rv {

inline uint64_t machine_cycle_ps(bool continuous, uint32_t access_ps, uint32_t page_ps,
                                 uint32_t layout, bool raytrace = false)
{
    return rv_machine_cycle_ps(continuous, access_ps, page_ps, layout, raytrace);
}

} // namespace rv

#endif
