// SPDX-License-Identifier: MIT
// What the volume loaders share (volume_file_support.h): whole-file reads, gzip, header text,
// the dims check.
#include "volume_file_support.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include <zlib.h>

#include "memory_budget.h"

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
    const uint64_t count = static_cast<uint64_t>(dims[0]) * dims[1] * dims[2];
    // The least such a volume needs on the machine (8-bit, read from a file of 8-bit data: the
    // host's copy, the three banks, the data), before the loader allocates anything for it; the
    // scene's whole need is checked once it is loaded. Not for a volume read only to be halved
    // or described (resample, info: a larger max_side), which never reaches the banks.
    if (max_side != k_max_side) return count;
    try {
        check_memory("a volume of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                         " x " + std::to_string(dims[2]) + " voxels",
                     volume_memory(count, 1, 1));
    } catch (const budget_error& e) {
        throw volume_error(what + ": " + e.what());
    }
    return count;
}

// No volume file the machine takes is larger (512^3 voxels of 8-byte doubles, with a header).
constexpr uint64_t k_max_file_bytes = 2ull << 30;

// A file to read: a regular file under the size limit, named without control characters (a
// header's data file name is the header's text: a NUL would cut the name short).
static uint64_t readable_file_size(const std::string& path)
{
    for (const char c : path) {
        if (static_cast<unsigned char>(c) < 0x20) {
            // Quoted with the controls escaped (and bytes that are not UTF-8 replaced).
            throw volume_error(nlohmann::json(path).dump(-1, ' ', false,
                                                         nlohmann::json::error_handler_t::replace) +
                               ": not a file name (it holds control characters)");
        }
    }
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) {
        throw volume_error(path + ": cannot open (" +
                           (ec ? ec.message() : std::string(std::strerror(ENOENT))) + ")");
    }
    if (!std::filesystem::is_regular_file(st)) throw volume_error(path + ": not a regular file");
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw volume_error(path + ": cannot open (" + ec.message() + ")");
    if (size > k_max_file_bytes) throw volume_error(path + ": larger than 2 GiB");
    return size;
}

std::vector<uint8_t> read_all(const std::string& path)
{
    const uint64_t size = readable_file_size(path);
    FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) throw volume_error(path + ": cannot open (" + std::strerror(errno) + ")");
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    const size_t got = size > 0 ? std::fread(bytes.data(), 1, bytes.size(), f) : 0;
    const bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw volume_error(path + ": read error");
    bytes.resize(got); // a file that shrank while read is read as it is now
    return bytes;
}

std::vector<uint8_t> read_maybe_gzip(const std::string& path)
{
    readable_file_size(path);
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
    // One more than expected detects excess. But never more than the stream can give: deflate
    // expands at most 1032:1 (zlib's technical notes), so a short stream whose header claims
    // a large volume allocates no more than its data could fill.
    const uint64_t most = static_cast<uint64_t>(size) * 1032u + 4096u;
    std::vector<uint8_t> out(static_cast<size_t>(std::min<uint64_t>(expected + 1, most)));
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
