// SPDX-License-Identifier: MIT
// What the DICOM reader process (volume_dicom_child.cpp) and its parent say to each other over
// their stream socket: a request is the folder, the largest side and the series; the child
// answers with records, a kind byte and its fields, the last of them a volume or an error.
// Texts are bounded, and a volume is checked as a file's header is before its voxels are
// allocated: the parent trusts nothing the child sends.
#ifndef RV_HOST_DICOM_CHILD_WIRE_H
#define RV_HOST_DICOM_CHILD_WIRE_H

#include <cstddef>
#include <cstdint>
#include <string>

#include "volume_io.h"

namespace rv::host::detail {

constexpr char k_record_reading = 'F'; // a file name: the child is about to read that file
constexpr char k_record_error = 'E';   // a volume_error's message: the request's answer
constexpr char k_record_volume = 'V';  // the volume: the request's answer
constexpr uint32_t k_max_wire_text = 1u << 20;

// Writes whole fields; `ok` false once the other end has gone (MSG_NOSIGNAL: a peer that died is
// an error to report, not this process's SIGPIPE).
struct wire_writer {
    int fd;
    bool ok = true;
    void bytes(const void* data, size_t size);
    template <class T>
    void value(const T& v)
    {
        bytes(&v, sizeof v);
    }
    void text(const std::string& s);
};

// Reads whole fields; `ok` false once the stream ended early or held what it may not.
struct wire_reader {
    int fd;
    bool ok = true;
    void bytes(void* data, size_t size);
    template <class T>
    T value()
    {
        T v{};
        bytes(&v, sizeof v);
        return v;
    }
    std::string text();
};

void send_volume(wire_writer& out, const volume& v);
// False (and `v` partly filled) if what came is not a volume of sides 1..max_side with as many
// voxel bytes as they say, at most 2^31 of them.
bool receive_volume(wire_reader& in, volume& v, uint32_t max_side);

} // namespace rv::host::detail

#endif
