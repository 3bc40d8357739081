// SPDX-License-Identifier: MIT
// A volume as the host uploads it, read in place by the software renderers, and the voxel
// decoding the VMU nodes' banks share (no SystemC).
#ifndef RV_MODEL_COMMON_VOLUME_VIEW_H
#define RV_MODEL_COMMON_VOLUME_VIEW_H

#include <cstddef>
#include <cstdint>

namespace rv {

// index = x + nx (y + ny z), little-endian 16-bit voxels.
struct volume_view {
    uint32_t dims[3];
    unsigned voxel_bytes; // 1 or 2
    const uint8_t* data;
};

// A stored voxel: one byte, or two little-endian ones (RV_VOL_FORMAT_U16).
inline uint32_t decode_voxel(const uint8_t* p, unsigned voxel_bytes)
{
    return voxel_bytes == 2 ? static_cast<uint32_t>(p[0] | (p[1] << 8)) : p[0];
}

// Voxel (x, y, z) of the volume.
inline uint32_t voxel_at(const volume_view& v, uint32_t x, uint32_t y, uint32_t z)
{
    const size_t index =
        x + static_cast<size_t>(v.dims[0]) * (y + static_cast<size_t>(v.dims[1]) * z);
    return decode_voxel(v.data + index * v.voxel_bytes, v.voxel_bytes);
}

} // namespace rv

#endif
