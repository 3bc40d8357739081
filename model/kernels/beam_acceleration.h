// SPDX-License-Identifier: MIT
// The simulator's acceleration of the VMU beam (docs/design.md, "Simulation speed"): what the
// LUT's table and the banks allow the beam's kernel to leave out, set up the same way by the
// VMU unit (vmu_array) and by the plain renderer. Nothing here changes the machine's timing.
#ifndef RV_MODEL_KERNELS_BEAM_ACCELERATION_H
#define RV_MODEL_KERNELS_BEAM_ACCELERATION_H

#include <cstdint>

#include "common/simulation.h"
#include "kernels/vmu_kernel.h"

namespace rv::kernel {

// Sets c's acceleration for `banks` (whose contents have version `volume`) under the
// simulation's options; the occupancy's table must be set (occupancy::set_table) first.
template <class Banks>
void accelerate_beam(vmu_config& c, simulation& sim, const Banks& banks, uint64_t volume)
{
    if (sim.config().exhaustive) {
        // Ray tracing, too, reads every sample of all 5 rays (the plain renderer's oracle
        // reading), not only what can change the result.
        c.read_everything = true;
        return;
    }
    occupancy& occ = sim.occupancy();
    c.fast = true;
    c.skip = occ.prepare(banks, volume, sim.executor());
    c.pair = occ.indexing() == eq::lut_indexing::pair;
    c.early_termination = sim.config().early_termination;
    // Only with a clean table: then the LUT classifies only the samples read (compact).
    if (c.early_termination > 0.0f && occ.table().clean()) {
        c.table = &occ.table();
        c.indexing = occ.indexing();
    }
}

} // namespace rv::kernel

#endif
