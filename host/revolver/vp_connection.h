// SPDX-License-Identifier: MIT
// One client of the standalone runner (`revolver vp --listen`): its messages read, checked and
// carried out on the platform's HAL port (docs/vp-protocol.md). A message that breaks the
// protocol is refused before it reaches the platform.
#ifndef RV_CLI_VP_CONNECTION_H
#define RV_CLI_VP_CONNECTION_H

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "revolver/revolver_hal.h"

namespace rv::cli {

// What the runner saw, for its report on exit.
struct runner_counts {
    uint64_t clients = 0;                 // connections served (HELLO accepted)
    uint64_t busy_clients = 0;            // connections refused: another client was being served
    uint64_t dropped = 0;                 // clients that left mid-message or stalled in one
    std::array<uint64_t, 7> requests{};   // carried out, by op (index RV_VP_OP_*)
    std::array<uint64_t, 5> refused{};    // refused, by kind (index -16 - RV_VP_REFUSED_*)
    uint64_t bytes_in = 0, bytes_out = 0; // block payloads
};

const char* op_name(unsigned op);        // "read32", ...; op in 1..6
const char* refusal_name(unsigned kind); // "unknown op", ...; kind in 0..4

class vp_connection {
public:
    vp_connection(int fd, const rv_hal& hal, runner_counts& counts, unsigned timeout_ms);
    ~vp_connection();
    vp_connection(const vp_connection&) = delete;
    vp_connection& operator=(const vp_connection&) = delete;

    // Serves the next message (call when the socket is readable); false once the connection
    // has ended (the client left, broke the protocol or stalled). Closes the socket then.
    bool serve_one();
    int fd() const { return m_fd; }
    // True once the client has had the message timeout since it connected and sent no HELLO:
    // the runner drops it, so that an idle connection does not hold the device.
    bool hello_overdue() const;
    // Answers a connection with the busy refusal and shuts its sending side (the runner serves
    // one client at once); the caller closes it once the client has gone or after a while.
    static void refuse_busy(int fd, runner_counts& counts);

private:
    struct header {
        uint32_t op, address, value, length;
    };
    enum class got { whole, eof_at_start, broken };
    got read_message_header(header& h);
    bool reply(int32_t status, uint32_t value = 0, const void* data = nullptr, uint32_t len = 0);
    bool refuse(int32_t status, const header& h, const char* why);
    bool read_payload(uint32_t len);
    int32_t carry_out(const header& h, uint32_t& value);

    int m_fd;
    unsigned m_timeout_ms; // a message's parts must each come within it
    const rv_hal& m_hal;
    runner_counts& m_counts;
    bool m_hello = false;
    std::chrono::steady_clock::time_point m_hello_deadline, m_deadline;
    std::vector<unsigned char> m_payload;
};

} // namespace rv::cli

#endif
