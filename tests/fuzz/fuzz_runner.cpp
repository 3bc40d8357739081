// SPDX-License-Identifier: MIT
// libFuzzer harness of the standalone runner's protocol (issue 18, item 1; docs/vp-protocol.md):
// the input is the byte stream one client sends on one connection (HELLO, register and block
// accesses, waits, anything), served by the runner's own connection code (vp_connection.cpp)
// on a socket pair against one platform of 16 nodes the whole run shares, while the harness
// drains the replies. The invariants: no crash (ASan, UBSan), no hang (every message bounded by
// the message timeout; libFuzzer's -timeout), every reply well formed (a 16-byte header, a
// known status, a payload only on a READ_BLOCK that succeeded and as long as it says), the
// TLM-2.0 base protocol on every socket, and, every 16th input and on the corpus's first, the
// device renders the known scene after a reset (rv_open) to the known image.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include <sys/socket.h>
#include <unistd.h>

#include "fuzz_platform.h"
#include "revolver/revolver_vp_protocol.h"
#include "vp_connection.h"

namespace {

constexpr unsigned k_check_every = 16;
constexpr unsigned k_message_timeout_ms = 200; // a truncated message ends the input this soon

uint32_t le32(const uint8_t* p)
{
    return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
           (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}

[[noreturn]] void fail(const char* what)
{
    std::fprintf(stderr, "fuzz: %s\n", what);
    std::abort();
}

// Reads the replies until the runner closes, checking each one's form.
void drain_replies(int fd)
{
    std::vector<uint8_t> in;
    uint8_t buf[65536];
    for (;;) {
        const ssize_t n = recv(fd, buf, sizeof buf, 0);
        if (n <= 0) break;
        in.insert(in.end(), buf, buf + n);
    }
    size_t at = 0;
    while (at < in.size()) {
        if (in.size() - at < RV_VP_HEADER_BYTES) fail("a reply shorter than its header");
        const int32_t status = static_cast<int32_t>(le32(&in[at]));
        const uint32_t length = le32(&in[at + 8]);
        const bool hal_result =
            status == RV_HAL_OK || status == RV_HAL_BUS_ERROR || status == RV_HAL_TIMEOUT;
        if (!hal_result && !(status <= RV_VP_REFUSED_OP && status >= RV_VP_REFUSED_BUSY))
            fail("a reply with an unknown status");
        if (le32(&in[at + 12]) != 0) fail("a reply whose last header word is not 0");
        if (length > 0 && status != RV_HAL_OK) fail("a payload on a reply that failed");
        if (length > RV_VP_MAX_PAYLOAD || in.size() - at - RV_VP_HEADER_BYTES < length)
            fail("a reply's payload longer than what came");
        at += RV_VP_HEADER_BYTES + length;
    }
}

struct harness : rv::fuzz::known_platform {
    rv::cli::runner_counts counts;
    uint64_t inputs = 0;
};

harness& the_harness()
{
    static harness h;
    return h;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    harness& h = the_harness();
    rv::fuzz::record_input(data, size);
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) fail("socketpair");
    // The client: sends the input and closes its sending side, while another thread takes the
    // replies (a reply the client never read would hold the runner until its deadline).
    std::thread client_writes([&] {
        size_t done = 0;
        while (done < size) {
            const ssize_t n = send(sv[1], data + done, size - done, MSG_NOSIGNAL);
            if (n <= 0) break; // the runner closed: it broke off the connection
            done += static_cast<size_t>(n);
        }
        shutdown(sv[1], SHUT_WR);
    });
    std::thread client_reads([&] { drain_replies(sv[1]); });
    {
        rv::cli::vp_connection connection(sv[0], *h.hal, h.counts, k_message_timeout_ms);
        while (connection.serve_one()) {
        }
    } // the runner's side is closed: the reading thread sees the end
    client_writes.join();
    client_reads.join();
    close(sv[1]);
    if (h.inputs++ % k_check_every == 0) h.expect_golden(h.known_frame(), "after the client");
    return 0;
}
