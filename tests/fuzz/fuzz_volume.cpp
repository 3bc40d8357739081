// SPDX-License-Identifier: MIT
// libFuzzer harness of one volume reader (RV_FUZZ_FORMAT: nrrd, nifti, metaimage or raw; CMake
// builds one executable each). The input's first byte picks the file form (attached or
// detached header, gzip, .hdr + .img); the rest is the file. A reader must either refuse the
// file with a volume_error or return a volume that is what the machine can take: dims within
// the nodes, as many voxel bytes as dims say, a finite spacing > 0 (else the harness aborts,
// and libFuzzer keeps the input).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <zlib.h>

#include "fuzz_support.h"
#include "volume_io.h"

namespace {

using rv::host::volume;

// A detached header's data file (NRRD "data file: data.raw", MetaImage "ElementDataFile =
// data.raw"): 4096 bytes, written once.
void write_data_file()
{
    static bool written = false;
    if (written) return;
    std::vector<uint8_t> bytes(4096);
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 7 + (i >> 8));
    rv::fuzz::write_file("data.raw", bytes.data(), bytes.size());
    written = true;
}

// The gzip form of `data` (what a .nii.gz holds), so the fuzzer's header reaches the parser.
std::vector<uint8_t> gzip(const uint8_t* data, size_t size)
{
    z_stream z{};
    if (deflateInit2(&z, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) std::abort();
    std::vector<uint8_t> out(deflateBound(&z, static_cast<uLong>(size)) + 32);
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(size);
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END) std::abort();
    out.resize(out.size() - z.avail_out);
    deflateEnd(&z);
    return out;
}

void check(const volume& v)
{
    const uint64_t count = static_cast<uint64_t>(v.dims[0]) * v.dims[1] * v.dims[2];
    bool ok = count > 0 && (v.voxel_bytes == 1 || v.voxel_bytes == 2) &&
              v.voxels.size() == count * v.voxel_bytes && std::isfinite(v.slope) &&
              std::isfinite(v.intercept);
    for (unsigned a = 0; a < 3; ++a) {
        ok = ok && v.dims[a] <= rv::host::k_max_side && std::isfinite(v.spacing[a]) &&
             v.spacing[a] > 0;
    }
    if (!ok) {
        std::fprintf(stderr, "fuzz: a %s volume that is not what the machine takes\n",
                     v.format.c_str());
        std::abort();
    }
    double lo = 0, hi = 0;
    rv::host::value_range(v, lo, hi); // what `revolver info` and the window read
}

volume load(const uint8_t* data, size_t size)
{
    const uint8_t form = size > 0 ? data[0] : 0;
    const uint8_t* file = size > 0 ? data + 1 : data;
    const size_t n = size > 0 ? size - 1 : 0;
    const std::string fmt = RV_FUZZ_FORMAT;
    if (fmt == "raw") {
        // Dims and type as `--dims` and `--type` give them, from the next 4 bytes.
        if (n < 4)
            return rv::host::load_raw(rv::fuzz::write_file("v.raw", file, n), {1, 1, 1},
                                      rv::host::voxel_type::u8);
        const rv::host::voxel_type types[] = {rv::host::voxel_type::u8, rv::host::voxel_type::u16,
                                              rv::host::voxel_type::i16};
        const std::array<uint32_t, 3> dims = {file[0] % 70u, file[1] % 70u, file[2] % 70u};
        return rv::host::load_raw(rv::fuzz::write_file("v.raw", file + 4, n - 4), dims,
                                  types[file[3] % 3]);
    }
    if (fmt == "nrrd") {
        write_data_file();
        return rv::host::load_nrrd(rv::fuzz::write_file(form % 2 ? "v.nhdr" : "v.nrrd", file, n));
    }
    if (fmt == "metaimage") {
        write_data_file();
        return rv::host::load_metaimage(
            rv::fuzz::write_file(form % 2 ? "v.mhd" : "v.mha", file, n));
    }
    // NIfTI-1: .nii, the same gzipped, a .nii.gz as the fuzzer wrote it, or .hdr + .img.
    switch (form % 4) {
    case 0: return rv::host::load_nifti(rv::fuzz::write_file("v.nii", file, n));
    case 1: {
        const std::vector<uint8_t> z = gzip(file, n);
        return rv::host::load_nifti(rv::fuzz::write_file("v.nii.gz", z.data(), z.size()));
    }
    case 2: return rv::host::load_nifti(rv::fuzz::write_file("v.nii.gz", file, n));
    default: {
        const size_t header = std::min<size_t>(n, 348);
        rv::fuzz::write_file("v.img", file + header, n - header);
        return rv::host::load_nifti(rv::fuzz::write_file("v.hdr", file, header));
    }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    try {
        check(load(data, size));
    } catch (const rv::host::volume_error&) {
        // Refused, with its message: what a bad file must give.
    }
    return 0;
}
