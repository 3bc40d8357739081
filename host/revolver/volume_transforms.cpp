// SPDX-License-Identifier: MIT
// What the CLI does to a loaded volume (volume_io.h): its value range, a window onto 8 bits, and
// halving (for volumes larger than the machine's 512 nodes).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "volume_io.h"

namespace rv::host {

void value_range(const volume& v, double& low, double& high)
{
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    uint32_t lo = UINT32_MAX, hi = 0;
    for (size_t i = 0; i < count; ++i) {
        const uint32_t s = v.voxel_bytes == 2
                               ? static_cast<uint32_t>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                               : v.voxels[i];
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    }
    const double a = v.slope * (static_cast<double>(lo) - v.value_offset) + v.intercept;
    const double b = v.slope * (static_cast<double>(hi) - v.value_offset) + v.intercept;
    low = std::min(a, b);
    high = std::max(a, b);
}

volume apply_window(const volume& v, double low, double high)
{
    if (!(high > low))
        throw volume_error("window [" + std::to_string(low) + ", " + std::to_string(high) +
                           "] is empty");
    volume out = v;
    const size_t count = static_cast<size_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    out.voxels.assign(count, 0);
    for (size_t i = 0; i < count; ++i) {
        const double s = v.voxel_bytes == 2
                             ? static_cast<double>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                             : v.voxels[i];
        const double value = v.slope * (s - v.value_offset) + v.intercept;
        out.voxels[i] = static_cast<uint8_t>(
            std::lround(std::clamp((value - low) / (high - low), 0.0, 1.0) * 255.0));
    }
    out.voxel_bytes = 1;
    out.file_type = voxel_type::u8;
    out.value_offset = 0;
    out.slope = (high - low) / 255.0;
    out.intercept = low;
    return out;
}

volume halve(const volume& v)
{
    volume out;
    out.format = v.format;
    out.file_type = v.file_type;
    out.voxel_bytes = v.voxel_bytes;
    out.value_offset = v.value_offset;
    out.slope = v.slope;
    out.intercept = v.intercept;
    for (int a = 0; a < 3; ++a) {
        out.dims[a] = (v.dims[a] + 1) / 2;
        out.spacing[a] = v.spacing[a] * (v.dims[a] > 1 ? 2.0 : 1.0);
    }
    const size_t nx = v.dims[0], ny = v.dims[1];
    auto at = [&](size_t x, size_t y, size_t z) -> uint32_t {
        const size_t i = x + nx * (y + ny * z);
        return v.voxel_bytes == 2
                   ? static_cast<uint32_t>(v.voxels[2 * i] | (v.voxels[2 * i + 1] << 8))
                   : v.voxels[i];
    };
    out.voxels.assign(static_cast<size_t>(out.dims[0]) * out.dims[1] * out.dims[2] * v.voxel_bytes,
                      0);
    for (uint32_t z = 0; z < out.dims[2]; ++z)
        for (uint32_t y = 0; y < out.dims[1]; ++y)
            for (uint32_t x = 0; x < out.dims[0]; ++x) {
                // The mean of the 2 x 2 x 2 block (fewer at an odd side's end), rounded.
                uint64_t sum = 0, n = 0;
                for (uint32_t dz = 0; dz < 2 && 2 * z + dz < v.dims[2]; ++dz)
                    for (uint32_t dy = 0; dy < 2 && 2 * y + dy < v.dims[1]; ++dy)
                        for (uint32_t dx = 0; dx < 2 && 2 * x + dx < v.dims[0]; ++dx) {
                            sum += at(2 * x + dx, 2 * y + dy, 2 * z + dz);
                            ++n;
                        }
                const uint32_t mean = static_cast<uint32_t>((sum + n / 2) / n);
                const size_t i = x + static_cast<size_t>(out.dims[0]) *
                                         (y + static_cast<size_t>(out.dims[1]) * z);
                if (v.voxel_bytes == 2) {
                    out.voxels[2 * i] = static_cast<uint8_t>(mean);
                    out.voxels[2 * i + 1] = static_cast<uint8_t>(mean >> 8);
                } else {
                    out.voxels[i] = static_cast<uint8_t>(mean);
                }
            }
    return out;
}

} // namespace rv::host
