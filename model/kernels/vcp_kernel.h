// SPDX-License-Identifier: MIT
// VCP tree kernel (s.4.3, Fig. 7): each ray's leaves joined by eq. (4) pairwise, level by level,
// in float or in the fixed-point datapath, with the opacity-weighted depth channel when the
// shading stage needs it, the cross-section's leaf in front; with ray tracing the nearest surface
// candidate of each of the 5 rays (s.5.1). SystemC-free: the VCP unit and the plain renderer call
// it.
#ifndef RV_MODEL_KERNELS_VCP_KERNEL_H
#define RV_MODEL_KERNELS_VCP_KERNEL_H

#include <vector>

#include "kernels/executor.h"
#include "kernels/ray_batch.h"

namespace rv::kernel {

// What the VCP tree's registers hold for a frame.
struct vcp_config {
    bool depth = false;      // also composite the opacity-weighted depth (s.4.1 shading)
    unsigned fixed_bits = 0; // 0: float; else the fixed-point fraction bits
    bool raytrace = false;
};

// The tree's working storage (one ray's leaves at a time).
struct vcp_scratch {
    std::vector<eq::ka> level;
    std::vector<eq::kad> depth_level, depth_leaves;
    std::vector<eq::ka_fixed> fixed_level;
    std::vector<uint32_t> positions; // the present leaves of a compact batch
};

// batch.composited (and batch.depth, batch.hits) for every ray of the batch; the rays spread
// over `exec`. A compact batch (ray_batch::compact) goes through eq::tree_reduce_sparse, which
// gives the full tree's bits.
void vcp_composite(const vcp_config& c, ray_batch& batch, const executor& exec = serial_executor());

} // namespace rv::kernel

#endif
