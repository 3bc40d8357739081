// SPDX-License-Identifier: MIT
// NIfTI-1 files: a 348-byte header (sizeof_hdr = 348 says the byte order), then the data at
// vox_offset (single file, magic "n+1") or in the .img beside a .hdr (magic "ni1"); either may
// be gzipped. Types wider than 16 bits (and int8) are mapped onto uint16 over their range.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "volume_file_support.h"
#include "volume_io.h"

namespace rv::host {

using detail::file_bytes_of;
using detail::read_maybe_gzip;
using detail::voxel_count;

volume load_nifti(const std::string& path, const volume_load_options& options)
{
    const std::vector<uint8_t> file = read_maybe_gzip(path);
    if (file.size() < 348) {
        throw volume_error(path + ": not a NIfTI-1 file (" + std::to_string(file.size()) +
                           " bytes, the header alone is 348)");
    }
    auto u32 = [&](size_t o, bool swap) {
        uint32_t v = file[o] | (file[o + 1] << 8) | (file[o + 2] << 16) |
                     (static_cast<uint32_t>(file[o + 3]) << 24);
        return swap ? __builtin_bswap32(v) : v;
    };
    bool swap = false;
    if (u32(0, false) != 348) {
        if (u32(0, true) != 348)
            throw volume_error(path + ": not a NIfTI-1 file (sizeof_hdr is not 348)");
        swap = true;
    }
    auto i16 = [&](size_t o) {
        uint16_t v = static_cast<uint16_t>(file[o] | (file[o + 1] << 8));
        if (swap) v = static_cast<uint16_t>((v >> 8) | (v << 8));
        return static_cast<int16_t>(v);
    };
    auto f32 = [&](size_t o) {
        const uint32_t bits = u32(o, swap);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
    };
    const std::string magic(reinterpret_cast<const char*>(file.data()) + 344, 3);
    if (magic != "n+1" && magic != "ni1") {
        throw volume_error(
            path + ": NIfTI magic is not n+1 or ni1 (NIfTI-2 and Analyze are not supported)");
    }
    const int ndim = i16(40);
    if (ndim < 3 || ndim > 7)
        throw volume_error(path + ": NIfTI dim[0] is " + std::to_string(ndim) + ", need 3");
    for (int d = 4; d <= ndim; ++d) {
        if (i16(40 + 2 * d) > 1) {
            throw volume_error(path + ": NIfTI dim[" + std::to_string(d) + "] is " +
                               std::to_string(i16(40 + 2 * d)) +
                               ": only one 3D volume is supported");
        }
    }
    std::array<uint32_t, 3> dims{};
    for (int a = 0; a < 3; ++a) {
        const int n = i16(42 + 2 * a);
        if (n <= 0)
            throw volume_error(path + ": NIfTI dim[" + std::to_string(a + 1) + "] is " +
                               std::to_string(n));
        dims[a] = static_cast<uint32_t>(n);
    }
    const int datatype = i16(70);
    voxel_type type = voxel_type::u16;
    // Types wider than the machine's 16 bits (or signed 8-bit) are read as numbers and mapped
    // linearly from their range onto 16 bits; the scaling keeps the data's own units.
    unsigned wide_bytes = 0;
    detail::wide_type wide = detail::wide_type::i8;
    switch (datatype) {
    case 2: type = voxel_type::u8; break;
    case 4: type = voxel_type::i16; break;
    case 512: type = voxel_type::u16; break;
    case 256: wide = detail::wide_type::i8; break;
    case 8: wide = detail::wide_type::i32; break;
    case 768: wide = detail::wide_type::u32; break;
    case 16: wide = detail::wide_type::f32; break;
    case 64: wide = detail::wide_type::f64; break;
    default:
        throw volume_error(path + ": NIfTI datatype " + std::to_string(datatype) +
                           " is not supported (2 uint8, 4 int16, 8 int32, 16 float32, 64 float64, "
                           "256 int8, 512 uint16, 768 uint32)");
    }
    const bool is_wide = datatype != 2 && datatype != 4 && datatype != 512;
    if (is_wide) wide_bytes = detail::wide_bytes_of(wide);
    voxel_count(path, dims, options);
    std::vector<uint8_t> data;
    std::string what = path;
    if (magic == "n+1") {
        const float vox_offset = f32(108);
        if (!(vox_offset >= 348.0f) || vox_offset > static_cast<float>(file.size())) {
            throw volume_error(path + ": NIfTI vox_offset " + std::to_string(vox_offset) +
                               " is outside the file");
        }
        data.assign(file.begin() + static_cast<ptrdiff_t>(vox_offset), file.end());
        // A single file may carry padding or extensions after the voxels: take what is needed.
        const uint64_t need =
            voxel_count(path, dims, options) * (wide_bytes ? wide_bytes : file_bytes_of(type));
        if (data.size() > need) data.resize(need);
    } else {
        std::string img = path;
        const size_t dot = img.rfind(".hdr");
        if (dot == std::string::npos)
            throw volume_error(path + ": a ni1 header must be a .hdr with its .img");
        img.replace(dot, 4, ".img");
        what = img;
        data = read_maybe_gzip(img);
    }
    volume v;
    if (wide_bytes == 0) {
        v = from_file_bytes(what, dims, type, swap, data, options);
    } else {
        v = detail::from_wide_bytes(what, dims, wide, swap, data, options);
    }
    for (int a = 0; a < 3; ++a) {
        const float p = std::fabs(f32(80 + 4 * a));
        if (std::isfinite(p) && p > 0) v.spacing[a] = p;
    }
    const float slope = f32(112), inter = f32(116);
    if (std::isfinite(slope) && slope != 0.0f) {
        // physical = scl_slope x + scl_inter, on top of any range mapping of x.
        v.intercept = slope * v.intercept + (std::isfinite(inter) ? inter : 0.0);
        v.slope = slope * v.slope;
    }
    v.format = "nifti";
    v.orientation =
        "qform_code " + std::to_string(i16(252)) + ", sform_code " + std::to_string(i16(254));
    return v;
}

} // namespace rv::host
