// SPDX-License-Identifier: MIT
// Raw volume files: voxels only, in file order and little-endian; the dims and type come from
// the scene (or the CLI's --dims and --type).
#include "volume_file_support.h"
#include "volume_io.h"

namespace rv::host {

volume load_raw(const std::string& path, std::array<uint32_t, 3> dims, voxel_type type,
                const volume_load_options& options)
{
    detail::voxel_count(path, dims, options); // reject bad dims before reading anything
    volume v = from_file_bytes(path, dims, type, false, detail::read_all(path), options);
    v.format = "raw";
    return v;
}

} // namespace rv::host
