// SPDX-License-Identifier: MIT
// The DICOM reader process's messages (dicom_child_wire.h).
#include "dicom_child_wire.h"

#include <algorithm>
#include <cerrno>
#include <sys/socket.h>

namespace rv::host::detail {

namespace {
// What a volume the machine or a resample takes may hold: the readers' own bound (2^30 voxels
// of at most 2 bytes).
constexpr uint64_t k_max_wire_voxel_bytes = uint64_t{1} << 31;
} // namespace

void wire_writer::bytes(const void* data, size_t size)
{
    const char* p = static_cast<const char*>(data);
    while (ok && size > 0) {
        const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ok = false;
            break;
        }
        p += n;
        size -= static_cast<size_t>(n);
    }
}

void wire_writer::text(const std::string& s)
{
    const auto n = static_cast<uint32_t>(std::min<size_t>(s.size(), k_max_wire_text));
    value(n);
    bytes(s.data(), n);
}

void wire_reader::bytes(void* data, size_t size)
{
    char* p = static_cast<char*>(data);
    while (ok && size > 0) {
        const ssize_t n = ::recv(fd, p, size, 0);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ok = false;
            break;
        }
        p += n;
        size -= static_cast<size_t>(n);
    }
}

std::string wire_reader::text()
{
    const auto n = value<uint32_t>();
    if (!ok || n > k_max_wire_text) {
        ok = false;
        return {};
    }
    std::string s(n, '\0');
    bytes(s.data(), n);
    return s;
}

void send_volume(wire_writer& out, const volume& v)
{
    out.value(k_record_volume);
    for (uint32_t d : v.dims) out.value(d);
    out.value(static_cast<uint8_t>(v.file_type));
    out.value(v.voxel_bytes);
    out.value(v.value_offset);
    for (double s : v.spacing) out.value(s);
    out.value(v.slope);
    out.value(v.intercept);
    out.text(v.format);
    out.text(v.orientation);
    out.value(static_cast<uint8_t>(v.has_directions));
    for (const auto& d : v.directions)
        for (double c : d) out.value(c);
    out.text(v.directions_note);
    out.text(v.stored_from);
    out.text(v.series);
    out.value(static_cast<uint64_t>(v.voxels.size()));
    out.bytes(v.voxels.data(), v.voxels.size());
}

bool receive_volume(wire_reader& in, volume& v, uint32_t max_side)
{
    for (uint32_t& d : v.dims) d = in.value<uint32_t>();
    const auto type = in.value<uint8_t>();
    v.voxel_bytes = in.value<decltype(v.voxel_bytes)>();
    v.value_offset = in.value<decltype(v.value_offset)>();
    for (double& s : v.spacing) s = in.value<double>();
    v.slope = in.value<double>();
    v.intercept = in.value<double>();
    v.format = in.text();
    v.orientation = in.text();
    v.has_directions = in.value<uint8_t>() != 0;
    for (auto& d : v.directions)
        for (double& c : d) c = in.value<double>();
    v.directions_note = in.text();
    v.stored_from = in.text();
    v.series = in.text();
    const auto size = in.value<uint64_t>();
    if (!in.ok || type > static_cast<uint8_t>(voxel_type::i16) ||
        (v.voxel_bytes != 1 && v.voxel_bytes != 2))
        return false;
    v.file_type = static_cast<voxel_type>(type);
    uint64_t count = v.voxel_bytes;
    for (uint32_t d : v.dims) {
        if (d == 0 || d > max_side) return false;
        count *= d;
        if (count > k_max_wire_voxel_bytes) return false;
    }
    if (size != count) return false;
    v.voxels.resize(size);
    in.bytes(v.voxels.data(), size);
    return in.ok;
}

} // namespace rv::host::detail
