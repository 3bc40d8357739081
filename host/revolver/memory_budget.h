// SPDX-License-Identifier: MIT
// The memory a run may use (issue 18, item 4): what a volume, an image and a trace would need is
// checked against it before anything is allocated for them, so an absurd header or size gives a
// message that says what would be needed instead of an allocation failure. The budget is
// process-wide: `--max-memory`, else three quarters of the memory the process can have: the
// machine's, a container's (cgroup v2 memory.max) or an address-space limit's (RLIMIT_AS),
// whichever is least.
#ifndef RV_HOST_MEMORY_BUDGET_H
#define RV_HOST_MEMORY_BUDGET_H

#include <cstdint>
#include <stdexcept>
#include <string>

namespace rv::host {

class budget_error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The budget in bytes (the default until set).
uint64_t memory_budget();
// Sets it; 0 restores the default.
void set_memory_budget(uint64_t bytes);
// The default: 3/4 of the least of the physical memory, memory.max and RLIMIT_AS.
uint64_t default_memory_budget();

// "512M", "4G", "1.5GiB", "8gb", "2000000" (bytes; K, M, G, T are powers of 1024); throws
// std::invalid_argument naming the text.
uint64_t parse_memory_size(const std::string& text);
// "1.5 GiB", "300 MiB", "12 KiB".
std::string memory_size_text(uint64_t bytes);

// Throws budget_error if `bytes` is over the budget: "WHAT needs about X, more than the memory
// budget of Y (--max-memory)".
void check_memory(const std::string& what, uint64_t bytes);

// What a volume of `voxels` voxels of `bytes_per_voxel` stored bytes needs: the host's copy, the
// VMU's three banks (s.4.2.2) and the file's data as read.
constexpr uint64_t volume_memory(uint64_t voxels, unsigned bytes_per_voxel, unsigned file_bytes)
{
    return voxels * (4u * bytes_per_voxel + file_bytes);
}
// What an image of width x height needs: the frame buffer's and the host's RGBA floats, the
// PNG preview's bytes.
constexpr uint64_t image_memory(uint64_t width, uint64_t height)
{
    return width * height * (16u + 16u + 4u);
}

// What one recorded trace event may cost: the event itself (two unit names of at most 15
// characters, kept in place; times, address, length: 112 bytes) three times over while the
// recording grows (its vector doubles: the old and the new buffer at once). Writing the trace
// takes one event at a time.
constexpr uint64_t k_trace_event_bytes = 384;
// The events a trace may record in what the budget leaves beside `in_use` bytes (at least 1).
uint64_t trace_event_limit(uint64_t in_use);

} // namespace rv::host

#endif
