// SPDX-License-Identifier: MIT
// What the volume loaders share (volume_file_support.h): whole-file reads, gzip, header text,
// the dims check.
#include "volume_file_support.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <zlib.h>

namespace rv::host::detail {

uint64_t voxel_count(const std::string& what, const std::array<uint32_t, 3>& dims,
                     const volume_load_options& options)
{
    const uint32_t max_side = options.max_side;
    for (int a = 0; a < 3; ++a) {
        if (dims[a] == 0 || dims[a] > max_side) {
            std::string why = what + ": size " + std::to_string(dims[a]) + " along " + "xyz"[a] +
                              " is outside 1.." + std::to_string(max_side);
            if (max_side == k_max_side) {
                why += " (the machine has " + std::to_string(k_max_side) +
                       " nodes; halve the volume with `revolver resample " + what +
                       " -o OUT.nrrd`)";
            }
            throw volume_error(why);
        }
    }
    return static_cast<uint64_t>(dims[0]) * dims[1] * dims[2];
}

std::vector<uint8_t> read_all(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw volume_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
    if (in.bad()) throw volume_error(path + ": read error");
    return bytes;
}

std::vector<uint8_t> read_maybe_gzip(const std::string& path)
{
    gzFile f = gzopen(path.c_str(), "rb");
    if (f == nullptr) throw volume_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::vector<uint8_t> out;
    uint8_t buf[1 << 16];
    int n = 0;
    while ((n = gzread(f, buf, sizeof buf)) > 0) {
        out.insert(out.end(), buf, buf + n);
        if (out.size() > (1ull << 31)) {
            gzclose(f);
            throw volume_error(path + ": larger than 2 GiB");
        }
    }
    int err = 0;
    const char* msg = gzerror(f, &err);
    const std::string message = msg ? msg : "";
    gzclose(f);
    if (n < 0 || (err != Z_OK && err != Z_STREAM_END)) {
        throw volume_error(path + ": gzip data is corrupt or truncated (" + message + ")");
    }
    return out;
}

std::vector<uint8_t> gunzip(const std::string& path, const uint8_t* data, size_t size,
                            uint64_t expected)
{
    std::vector<uint8_t> out(static_cast<size_t>(expected) + 1); // one more: detects excess
    z_stream z{};
    if (inflateInit2(&z, 15 + 32) != Z_OK) throw volume_error(path + ": zlib init failed");
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = static_cast<uInt>(size);
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    int rc = Z_OK;
    while (rc == Z_OK && z.avail_out > 0) rc = inflate(&z, Z_NO_FLUSH);
    const size_t produced = out.size() - z.avail_out;
    const std::string message = z.msg ? z.msg : "zlib error";
    const bool input_used_up = z.avail_in == 0;
    inflateEnd(&z);
    if (rc != Z_STREAM_END && rc != Z_OK && !(rc == Z_BUF_ERROR && input_used_up)) {
        throw volume_error(path + ": gzip data is corrupt (" + message + ")");
    }
    if (rc != Z_STREAM_END && produced <= expected) {
        throw volume_error(path + ": gzip data is truncated: " + std::to_string(produced) +
                           " bytes decompressed, the header needs " + std::to_string(expected));
    }
    out.resize(produced);
    return out;
}

std::string trim(const std::string& s)
{
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

// (The file name's own characters are compared as they are: "A.NRRD" does not end with ".nrrd".)
bool ends_with(const std::string& s, const std::string& suffix)
{
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == b;
    });
}

} // namespace rv::host::detail
