// SPDX-License-Identifier: MIT
// Ray generation kernel (s.4.1, s.4.2.1): the rays of one image row (or the placement of a row's
// higher-order rays), with each ray's principal axis, sampled slices, cut-plane clipping and
// cross-section point. SystemC-free: the ray generator unit and the plain renderer call it.
#ifndef RV_MODEL_KERNELS_RAYGEN_KERNEL_H
#define RV_MODEL_KERNELS_RAYGEN_KERNEL_H

#include <cstdint>

#include "kernels/executor.h"
#include "kernels/ray_batch.h"
#include "revolver/revolver_regs.h"

namespace rv::kernel {

// What the ray generator's registers hold for a frame.
struct raygen_config {
    eq::camera camera;
    uint32_t dims[3] = {0, 0, 0};
    double spacing[3] = {1.0, 1.0, 1.0}; // world units per voxel
    bool equal_step = false;             // the what-if sampling (s.6.1)
    bool raytrace = false;
    unsigned max_bounces = 0, skip = 1; // ray tracing (s.5)
    unsigned supersample = 1;           // ray tracing's what-if: k x k primary rays a pixel
    eq::plane cuts[RV_MAX_CUT_PLANES];
    unsigned cut_count = 0;
    bool section_on = false, section_over = false;
    eq::plane section{{0, 0, 0}, {0, 0, 1}};
};

// The rays of image row `row` into `batch.rays` (replacing what was there), with their value
// slots (not cleared: every stage writes what it reads); `batch.last` marks the frame's last
// row. With supersampling (k > 1) each pixel's k x k rays follow one another, through the
// centres of its k x k sub-pixels, each of weight 1 / k^2. The rays spread over `exec`.
void generate_row(const raygen_config& c, uint32_t row, ray_batch& batch,
                  const executor& exec = serial_executor());

// The higher-order rays the shading stage returned in `batch.children` become the batch's rays
// (s.4.1): sampled, clipped and given their value slots. False when there were none.
bool next_generation(const raygen_config& c, ray_batch& batch);

} // namespace rv::kernel

#endif
