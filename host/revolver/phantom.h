// SPDX-License-Identifier: MIT
// The 3D Shepp-Logan head phantom, generated in code.
#ifndef RV_HOST_PHANTOM_H
#define RV_HOST_PHANTOM_H

#include <cstdint>
#include <vector>

namespace rv::host {

// nx x ny x nz uint8 voxels, x fastest. The ten ellipsoids of the 3D Shepp-Logan table (Kak &
// Slaney's geometry) with the higher-contrast "modified" intensities of Toft, mapped 0..1 ->
// 0..255: skull 255, brain 51, ventricles 0, small features 76.
// The 3D Shepp-Logan head phantom (modified intensities), scaled to 0..255.
std::vector<uint8_t> shepp_logan(uint32_t nx, uint32_t ny, uint32_t nz);
// A ball of linearly falling value: 255 at the centre, 128 at 0.4 of the smallest side.
std::vector<uint8_t> radial_ball(uint32_t nx, uint32_t ny, uint32_t nz);

} // namespace rv::host

#endif
