// SPDX-License-Identifier: MIT
// Voxel types wider than the machine's 16 bits, or int8 (volume_file_support.h): read as numbers,
// mapped linearly from their range onto 16 bits, with the slope and intercept keeping the data's
// own units. NIfTI, NRRD, MetaImage and DICOM use the same reading. Also the axes' directions
// (NRRD's space directions, DICOM's orientation) as spacing and a note.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "volume_file_support.h"

namespace rv::host::detail {

unsigned wide_bytes_of(wide_type t)
{
    switch (t) {
    case wide_type::i8: return 1;
    case wide_type::i32:
    case wide_type::u32:
    case wide_type::f32: return 4;
    default: return 8;
    }
}

const char* wide_name(wide_type t)
{
    switch (t) {
    case wide_type::i8: return "int8";
    case wide_type::i32: return "int32";
    case wide_type::u32: return "uint32";
    case wide_type::f32: return "float32";
    default: return "float64";
    }
}

volume from_wide_bytes(const std::string& what, const std::array<uint32_t, 3>& dims, wide_type t,
                       bool swap, const std::vector<uint8_t>& data,
                       const volume_load_options& options)
{
    const uint64_t count = voxel_count(what, dims, options);
    const unsigned bytes = wide_bytes_of(t);
    if (data.size() < count * bytes) {
        throw volume_error(what + ": truncated: " + std::to_string(data.size()) +
                           " bytes of voxel data, " + wide_name(t) + " " + std::to_string(dims[0]) +
                           "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                           " needs " + std::to_string(count * bytes));
    }
    if (data.size() > count * bytes) {
        throw volume_error(what + ": " + std::to_string(data.size()) + " bytes of voxel data, " +
                           std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                           std::to_string(dims[2]) + " " + wide_name(t) + " is " +
                           std::to_string(count * bytes) + ": the size does not match");
    }
    std::vector<double> x(count);
    for (uint64_t i = 0; i < count; ++i) {
        uint8_t b[8];
        std::memcpy(b, data.data() + i * bytes, bytes);
        if (swap) std::reverse(b, b + bytes);
        switch (t) {
        case wide_type::i8: x[i] = static_cast<int8_t>(b[0]); break;
        case wide_type::i32: {
            int32_t v;
            std::memcpy(&v, b, 4);
            x[i] = v;
            break;
        }
        case wide_type::u32: {
            uint32_t v;
            std::memcpy(&v, b, 4);
            x[i] = v;
            break;
        }
        case wide_type::f32: {
            float v;
            std::memcpy(&v, b, 4);
            x[i] = v;
            break;
        }
        default: {
            double v;
            std::memcpy(&v, b, 8);
            x[i] = v;
            break;
        }
        }
        if (!std::isfinite(x[i]))
            throw volume_error(what + ": voxel " + std::to_string(i) + " is not a finite number");
    }
    return from_values(what, dims, x, wide_name(t));
}

volume from_values(const std::string& what, const std::array<uint32_t, 3>& dims,
                   const std::vector<double>& x, const char* stored_from)
{
    const size_t count = x.size();
    const double lo = *std::min_element(x.begin(), x.end()),
                 hi = *std::max_element(x.begin(), x.end());
    if (!std::isfinite(hi - lo))
        throw volume_error(what + ": the values span more than a double holds (" +
                           std::to_string(lo) + " .. " + std::to_string(hi) + ")");
    const double step = hi > lo ? (hi - lo) / 65535.0 : 1.0;
    volume v;
    v.dims = dims;
    v.file_type = voxel_type::u16;
    v.voxel_bytes = 2;
    v.voxels.resize(2 * count);
    for (uint64_t i = 0; i < count; ++i) {
        const auto q = static_cast<uint16_t>(std::lround((x[i] - lo) / step));
        v.voxels[2 * i] = static_cast<uint8_t>(q);
        v.voxels[2 * i + 1] = static_cast<uint8_t>(q >> 8);
    }
    v.slope = step;
    v.intercept = lo;
    v.stored_from = stored_from;
    return v;
}

void set_directions(volume& v, const std::array<std::array<double, 3>, 3>& directions)
{
    v.directions = directions;
    bool aligned = true, orthogonal = true;
    for (int i = 0; i < 3; ++i) {
        const auto& d = v.directions[i];
        v.spacing[i] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int j = 0; j < 3; ++j) {
            if (j != i && std::fabs(d[j]) > 1e-6 * v.spacing[i]) aligned = false;
            if (j <= i) continue;
            const auto& e = v.directions[j];
            const double dot = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
            if (std::fabs(dot) >
                1e-6 * v.spacing[i] * (std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])))
                orthogonal = false;
        }
    }
    v.has_directions = true;
    v.directions_note.clear();
    if (!orthogonal)
        v.directions_note = "the axes are not orthogonal (a sheared grid): rendered as if they "
                            "were, each with its length as the spacing";
    else if (!aligned)
        v.directions_note = "the axes are not along the space's (a rotated or oblique scan): "
                            "rendered in the file's index order, each with its length as the "
                            "spacing, not rotated into the space";
}

} // namespace rv::host::detail
