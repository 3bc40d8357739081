// SPDX-License-Identifier: MIT
// The high-accuracy reference: the ground truth every error figure is measured against. It is
// independent of the machine's sampling: double precision throughout, equal steps along the ray
// (at most `step` voxels, 1/8 by default), trilinear interpolation in the continuous model (the
// voxel's cell in the discrete one), opacity corrected for the step length. The LUT means what
// it means to the machine viewed along an axis: an entry's opacity is per voxel of distance.
// Same camera, same volume extent, same pixel formula. No SystemC.
#ifndef RV_MODEL_REFERENCE_REFERENCE_RENDERER_H
#define RV_MODEL_REFERENCE_REFERENCE_RENDERER_H

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "common/equations.h"
#include "common/shading.h"
#include "common/volume_view.h"
#include "revolver/revolver.h"

namespace rv::reference {

using rv::volume_view; // the host-order volume (common/volume_view.h)

struct settings {
    eq::camera camera;
    bool continuous = true;
    double step = 0.125; // largest step along the ray, in voxels
    double background[3] = {0, 0, 0};
    double spacing[3] = {1, 1, 1};     // world units per voxel
    std::vector<eq::plane> cut_planes; // each removes the side its normal points to
    // Gradient shading (rv_mode.gradient_shading): each segment's colour shaded as the machine's
    // what-if shades a sample (eq::gradient_shade), the gradient from central differences of
    // the sampled field one voxel either side along each axis, in double.
    bool gradient = false;
    eq::gradient_light light;
};

struct frame {
    uint32_t width = 0, height = 0;
    std::vector<float> rgba; // row 0 at the top; computed in double, stored as float
    uint64_t rays = 0, samples = 0;
};

// The settings for a view and mode as the driver would get them. Throws std::invalid_argument
// for what has no reference: depth-gradient shading (gradient shading has one), the difference
// index mode. Pre-integrated classification's reference is the transfer function its table was
// made from (render it with those 256 entries): the table approximates it.
settings settings_from(const rv_view& view, const rv_mode& mode, double step,
                       const float spacing[3] = nullptr);

// Renders `volume` with the LUT given as the user gives it (opacity, not transparency).
frame render(const volume_view& volume, const std::vector<rv_lut_entry>& lut, const settings& s);

} // namespace rv::reference

#endif
