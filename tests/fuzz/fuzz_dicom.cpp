// SPDX-License-Identifier: MIT
// libFuzzer harness of the DICOM series reader (volume_dicom.cpp, with Debian's GDCM): the input
// is the one file of a folder read as a series. Refused with a volume_error naming the folder,
// or a volume the machine takes (the checks of fuzz_volume.cpp).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

#include "fuzz_support.h"
#include "volume_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    static const std::string folder = [] {
        const std::string f = rv::fuzz::scratch() + "/series";
        if (mkdir(f.c_str(), 0700) != 0) std::abort();
        return f;
    }();
    rv::fuzz::write_file("series/slice.dcm", data, size);
    try {
        const rv::host::volume v = rv::host::load_dicom_series(folder);
        const uint64_t count = static_cast<uint64_t>(v.dims[0]) * v.dims[1] * v.dims[2];
        bool ok = count > 0 && v.voxels.size() == count * v.voxel_bytes;
        for (unsigned a = 0; a < 3; ++a) ok = ok && std::isfinite(v.spacing[a]) && v.spacing[a] > 0;
        if (!ok) {
            std::fprintf(stderr, "fuzz: a DICOM volume that is not what the machine takes\n");
            std::abort();
        }
    } catch (const rv::host::volume_error&) {
        // Refused, naming the folder.
    }
    return 0;
}
