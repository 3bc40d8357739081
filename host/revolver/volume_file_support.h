// SPDX-License-Identifier: MIT
// What the volume loaders (volume_<format>.cpp) share and the rest of the host does not use:
// reading a file whole (plain or gzip), inflating a gzip or zlib stream, header text helpers,
// and the dims check every loader makes against its options.
#ifndef RV_HOST_VOLUME_FILE_SUPPORT_H
#define RV_HOST_VOLUME_FILE_SUPPORT_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "volume_io.h"

namespace rv::host::detail {

inline unsigned file_bytes_of(voxel_type t)
{
    return t == voxel_type::u8 ? 1u : 2u;
}

// The voxel count of dims; a volume_error naming `what` if a side is outside 1..max_side (with
// the way out, `revolver resample`, when the limit is the machine's).
uint64_t voxel_count(const std::string& what, const std::array<uint32_t, 3>& dims,
                     const volume_load_options& options);

// The whole file.
std::vector<uint8_t> read_all(const std::string& path);
// The whole file, gunzipped if it is gzip (zlib's gzread reads plain files as they are).
std::vector<uint8_t> read_maybe_gzip(const std::string& path);
// A gzip or zlib stream that must inflate to `expected` bytes; errors name `path`.
std::vector<uint8_t> gunzip(const std::string& path, const uint8_t* data, size_t size,
                            uint64_t expected);

// Voxel types wider than 16 bits, or int8 (volume_wide.cpp): read as numbers and mapped from
// their range onto 16 bits; slope and intercept keep the data's units, stored_from names it.
enum class wide_type { i8, i32, u32, f32, f64 };
unsigned wide_bytes_of(wide_type t);
const char* wide_name(wide_type t);
volume from_wide_bytes(const std::string& what, const std::array<uint32_t, 3>& dims, wide_type t,
                       bool swap, const std::vector<uint8_t>& data,
                       const volume_load_options& options);
// Values in the data's units (finite, dims already checked) mapped from their range onto 16 bits;
// stored_from names what they were. `what` names the source in errors.
volume from_values(const std::string& what, const std::array<uint32_t, 3>& dims,
                   const std::vector<double>& x, const char* stored_from);

// Axis i steps by directions[i] in the file's space: the spacing becomes each one's length, and
// the volume keeps them for info, with a note when an axis is not along the space's axes or two
// are not orthogonal (the machine renders in index space: the picture is the scan's, unrotated).
// NRRD's space directions and DICOM's orientation and positions.
void set_directions(volume& v, const std::array<std::array<double, 3>, 3>& directions);

// Without leading and trailing white space.
std::string trim(const std::string& s);
// Whether `s` ends with `suffix` (suffix lowered, `s` as it is).
bool ends_with(const std::string& s, const std::string& suffix);

} // namespace rv::host::detail

#endif
