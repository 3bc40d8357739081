// SPDX-License-Identifier: MIT
// A volume as the host uploads it, read in place by the software renderers (no SystemC).
#ifndef RV_MODEL_COMMON_VOLUME_VIEW_H
#define RV_MODEL_COMMON_VOLUME_VIEW_H

#include <cstdint>

namespace rv {

// index = x + nx (y + ny z), little-endian 16-bit voxels.
struct volume_view {
    uint32_t dims[3];
    unsigned voxel_bytes; // 1 or 2
    const uint8_t* data;
};

} // namespace rv

#endif
