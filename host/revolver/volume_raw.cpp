// SPDX-License-Identifier: MIT
// Raw volume files: voxels only, in file order and little-endian; the dims and type come from
// the scene (or the CLI's --dims and --type).
#include <algorithm>
#include <string>

#include "volume_file_support.h"
#include "volume_io.h"

namespace rv::host {

volume load_raw(const std::string& path, std::array<uint32_t, 3> dims, voxel_type type,
                const volume_load_options& options)
{
    // Too large for the machine: the hint's command line works as given (a raw file needs its
    // dims and type there too).
    if (options.max_side == k_max_side && std::max({dims[0], dims[1], dims[2]}) > k_max_side &&
        std::min({dims[0], dims[1], dims[2]}) > 0)
        throw volume_error(
            path + ": size " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
            std::to_string(dims[2]) + " has a side above the machine's " +
            std::to_string(k_max_side) + " nodes; halve it with `revolver resample " + path +
            " --dims " + std::to_string(dims[0]) + " " + std::to_string(dims[1]) + " " +
            std::to_string(dims[2]) + " --type " + voxel_type_name(type) + " -o OUT.nrrd`");
    detail::voxel_count(path, dims, options); // reject bad dims before reading anything
    volume v = from_file_bytes(path, dims, type, false, detail::read_all(path), options);
    v.format = "raw";
    return v;
}

} // namespace rv::host
