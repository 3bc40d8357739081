// SPDX-License-Identifier: MIT
// Generated test volumes: the 3D Shepp-Logan head phantom, balls, shells, blobs, the empty volume.
#ifndef RV_HOST_PHANTOM_H
#define RV_HOST_PHANTOM_H

#include <cstdint>
#include <vector>

namespace rv::host {

// nx x ny x nz uint8 voxels, x fastest. The ten ellipsoids of the 3D Shepp-Logan table (Kak &
// Slaney's geometry) with the higher-contrast "modified" intensities of Toft, mapped 0..1 ->
// 0..255: skull 255, brain 51, ventricles 0, small features 76.
std::vector<uint8_t> shepp_logan(uint32_t nx, uint32_t ny, uint32_t nz);
// A ball of linearly falling value: 255 at the centre, 128 at 0.4 of the smallest side.
std::vector<uint8_t> radial_ball(uint32_t nx, uint32_t ny, uint32_t nz);
// Concentric spherical shells about the volume's centre, for ray tracing (s.5.3): with period
// p = max(8, n / 16) voxels (n the smallest side), a voxel whose centre lies at distance r holds 200 where
// r mod p >= p / 2, else 0. Seen from the centre, every ray meets a surface every p / 2.
std::vector<uint8_t> nested_shells(uint32_t nx, uint32_t ny, uint32_t nz);
// A glass ball in front of a translucent patterned cloud, for ray tracing: the ball (value 250,
// radius 0.17 n, its edge voxels holding their share inside) at (0.5, 0.28, 0.5) n; the cloud a ball of radius 0.3 n at (0.5, 0.64, 0.5) n of
// values 20..100 in a checker of soft lumps (period n / 8), fading in over n / 32 voxels. The
// cloud's values change by less than 50 per voxel for n >= 64, so a delta of 100 finds only the
// glass.
std::vector<uint8_t> glass_ball(uint32_t nx, uint32_t ny, uint32_t nz);
// Translucent blobs in a thin shell, for benchmarks against other renderers: a spherical shell
// about the volume's centre (mid radius 0.42 n, n the smallest side, thickness n / 40, value 140,
// its edge voxels holding their share) around six balls of values 60, 90, 120, 160, 180 and 200
// (radii 0.09 n .. 0.14 n, each falling linearly to 0 over its outer max(2, n / 16) voxels); 0
// everywhere else. About 10 % of the voxels are not 0.
std::vector<uint8_t> blobs_in_shell(uint32_t nx, uint32_t ny, uint32_t nz);
// Every voxel 0: the renderer's fixed cost, with nothing to composite.
std::vector<uint8_t> empty_volume(uint32_t nx, uint32_t ny, uint32_t nz);

} // namespace rv::host

#endif
