// SPDX-License-Identifier: MIT
// One client of the standalone runner (vp_connection.h): the protocol of
// revolver_vp_protocol.h, each message checked whole before the platform sees it.
#include "vp_connection.h"

#include <cerrno>
#include <chrono>
#include <cstdio>

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "revolver/revolver_regs.h"
#include "revolver/revolver_vp_protocol.h"
#include "rv_vp_wire.h"

namespace rv::cli {

namespace {

using clock_type = std::chrono::steady_clock;

// Waits until fd is ready for events or the deadline passes; false on the deadline.
bool ready_by(int fd, short events, clock_type::time_point deadline)
{
    for (;;) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock_type::now());
        if (left.count() <= 0) return false;
        pollfd p{fd, events, 0};
        const int n = poll(&p, 1, static_cast<int>(left.count()));
        if (n > 0) return true;
        if (n < 0 && errno != EINTR) return false;
    }
}

enum class io { ok, eof, failed };

// Reads len bytes before the deadline; *got says how many arrived.
io recv_by(int fd, void* data, size_t len, clock_type::time_point deadline, size_t* got)
{
    auto* p = static_cast<unsigned char*>(data);
    size_t done = 0;
    io result = io::ok;
    while (done < len) {
        if (!ready_by(fd, POLLIN, deadline)) {
            result = io::failed;
            break;
        }
        const ssize_t n = recv(fd, p + done, len - done, 0);
        if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
        if (n <= 0) {
            result = n == 0 ? io::eof : io::failed;
            break;
        }
        done += static_cast<size_t>(n);
    }
    if (got != nullptr) *got = done;
    return result;
}

bool send_by(int fd, const void* data, size_t len, clock_type::time_point deadline)
{
    const auto* p = static_cast<const unsigned char*>(data);
    while (len > 0) {
        if (!ready_by(fd, POLLOUT, deadline)) return false;
        const ssize_t n = send(fd, p, len, MSG_NOSIGNAL);
        if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) continue;
        if (n <= 0) return false;
        p += n;
        len -= static_cast<size_t>(n);
    }
    return true;
}

clock_type::time_point deadline_in(unsigned ms)
{
    return clock_type::now() + std::chrono::milliseconds(ms);
}

// The host bus's windows (revolver_regs.h): an access must lie inside one of them.
bool inside_a_window(uint32_t address, uint32_t length)
{
    struct window {
        uint32_t base, size;
    };
    for (const window w : {window{RV_HOST_SCU_REGS_BASE, RV_HOST_SCU_REGS_SIZE},
                           window{RV_HOST_STREAM_BASE, RV_HOST_STREAM_SIZE},
                           window{RV_HOST_FRAME_BASE, RV_HOST_FRAME_SIZE}}) {
        if (address >= w.base && address - w.base < w.size && length <= w.size - (address - w.base))
            return true;
    }
    return false;
}

bool takes_payload(uint32_t op)
{
    return op == RV_VP_OP_WRITE_BLOCK;
}

} // namespace

const char* op_name(unsigned op)
{
    static const char* const names[] = {"?",           "hello",      "read32",  "write32",
                                        "write_block", "read_block", "wait_irq"};
    return op < 7 ? names[op] : "?";
}

const char* refusal_name(unsigned kind)
{
    static const char* const names[] = {"unknown operation", "bad length", "address out of range",
                                        "no hello or another version", "busy"};
    return kind < 5 ? names[kind] : "?";
}

vp_connection::vp_connection(int fd, const rv_hal& hal, runner_counts& counts, unsigned timeout_ms)
    : m_fd(fd), m_timeout_ms(timeout_ms), m_hal(hal), m_counts(counts),
      m_hello_deadline(deadline_in(timeout_ms))
{
}

vp_connection::~vp_connection()
{
    if (m_fd >= 0) close(m_fd);
}

vp_connection::got vp_connection::read_message_header(header& h)
{
    unsigned char b[RV_VP_HEADER_BYTES];
    size_t n = 0;
    const io r = recv_by(m_fd, b, sizeof b, m_deadline, &n);
    if (r != io::ok) return n == 0 && r == io::eof ? got::eof_at_start : got::broken;
    const rv_vp_words w = rv_vp_decode(b);
    h = header{w.w[0], w.w[1], w.w[2], w.w[3]};
    return got::whole;
}

bool vp_connection::reply(int32_t status, uint32_t value, const void* data, uint32_t len)
{
    unsigned char b[RV_VP_HEADER_BYTES];
    const rv_vp_words w{{static_cast<uint32_t>(status), value, len, 0}};
    rv_vp_encode(&w, b);
    const auto deadline = deadline_in(m_timeout_ms); // the client must take its reply in time
    if (!send_by(m_fd, b, sizeof b, deadline) || (len > 0 && !send_by(m_fd, data, len, deadline))) {
        std::fprintf(stderr, "revolver vp: a client stopped reading its reply; dropped\n");
        ++m_counts.dropped;
        return false;
    }
    return true;
}

// Refuses h; true if the connection goes on (the refusals that keep the stream in step).
bool vp_connection::refuse(int32_t status, const header& h, const char* why)
{
    std::fprintf(stderr, "revolver vp: refused a message (op %u, address 0x%x, length %u): %s\n",
                 h.op, h.address, h.length, why);
    std::fflush(stderr);
    ++m_counts.refused[static_cast<size_t>(RV_VP_REFUSED_OP - status)];
    const bool keeps = status == RV_VP_REFUSED_OP || status == RV_VP_REFUSED_ADDRESS;
    return reply(status, RV_VP_PROTOCOL_VERSION) && keeps;
}

// The payload that follows a header, into m_payload; false (the client dropped) if it does not
// come whole in time.
bool vp_connection::read_payload(uint32_t len)
{
    m_payload.resize(len);
    size_t n = 0;
    if (recv_by(m_fd, m_payload.data(), len, m_deadline, &n) == io::ok) return true;
    std::fprintf(stderr, "revolver vp: a client left mid-message (%zu of %u payload bytes)\n", n,
                 len);
    ++m_counts.dropped;
    return false;
}

int32_t vp_connection::carry_out(const header& h, uint32_t& value)
{
    switch (h.op) {
    case RV_VP_OP_READ32: return m_hal.read32(m_hal.ctx, h.address, &value);
    case RV_VP_OP_WRITE32: return m_hal.write32(m_hal.ctx, h.address, h.value);
    case RV_VP_OP_WRITE_BLOCK:
        m_counts.bytes_in += h.length;
        return m_hal.write_block(m_hal.ctx, h.address, m_payload.data(), h.length);
    case RV_VP_OP_READ_BLOCK:
        m_payload.resize(h.length);
        return m_hal.read_block(m_hal.ctx, h.address, m_payload.data(), h.length);
    case RV_VP_OP_WAIT_IRQ: return m_hal.wait_irq(m_hal.ctx, h.value);
    default: return RV_VP_REFUSED_OP;
    }
}

bool vp_connection::serve_one()
{
    // The whole message (header and payload) must arrive within the timeout of its first byte.
    m_deadline = deadline_in(m_timeout_ms);
    header h{};
    const got g = read_message_header(h);
    if (g != got::whole) {
        if (g == got::broken) {
            std::fprintf(stderr, "revolver vp: a client left or stalled mid-message; dropped\n");
            ++m_counts.dropped;
        }
        return false;
    }
    if (!m_hello || h.op == RV_VP_OP_HELLO) {
        if (h.op != RV_VP_OP_HELLO)
            return refuse(RV_VP_REFUSED_HELLO, h, "the first message must be HELLO");
        if (h.length != 0) return refuse(RV_VP_REFUSED_LENGTH, h, "HELLO takes no payload");
        if (h.value != RV_VP_PROTOCOL_VERSION)
            return refuse(RV_VP_REFUSED_HELLO, h, "another protocol version");
        if (!m_hello) ++m_counts.clients;
        m_hello = true;
        ++m_counts.requests[RV_VP_OP_HELLO];
        return reply(RV_HAL_OK, RV_VP_PROTOCOL_VERSION);
    }
    if (h.length > RV_VP_MAX_PAYLOAD)
        return refuse(RV_VP_REFUSED_LENGTH, h, "a length above the protocol's limit");
    if (h.op < RV_VP_OP_READ32 || h.op > RV_VP_OP_WAIT_IRQ)
        return read_payload(h.length) && refuse(RV_VP_REFUSED_OP, h, "unknown operation");
    if (!takes_payload(h.op) && h.op != RV_VP_OP_READ_BLOCK && h.length != 0)
        return refuse(RV_VP_REFUSED_LENGTH, h, "a length on an operation that takes none");
    const bool word = h.op == RV_VP_OP_READ32 || h.op == RV_VP_OP_WRITE32;
    if (h.op != RV_VP_OP_WAIT_IRQ && !inside_a_window(h.address, word ? 4u : h.length)) {
        if (takes_payload(h.op) && !read_payload(h.length)) return false;
        return refuse(RV_VP_REFUSED_ADDRESS, h, "the access lies outside the host windows");
    }
    if (takes_payload(h.op) && !read_payload(h.length)) return false;
    uint32_t value = 0;
    const int32_t status = carry_out(h, value);
    ++m_counts.requests[h.op];
    if (h.op == RV_VP_OP_READ_BLOCK && status == RV_HAL_OK) {
        m_counts.bytes_out += h.length;
        return reply(status, 0, m_payload.data(), h.length);
    }
    return reply(status, value);
}

void vp_connection::refuse_busy(int fd, runner_counts& counts)
{
    // The refusal is the reply to the HELLO the client is about to send (or has sent); 16 bytes
    // always fit in a new socket's buffer, so this never waits.
    unsigned char r[RV_VP_HEADER_BYTES];
    const rv_vp_words w{{static_cast<uint32_t>(RV_VP_REFUSED_BUSY), RV_VP_PROTOCOL_VERSION, 0, 0}};
    rv_vp_encode(&w, r);
    (void)send(fd, r, sizeof r, MSG_NOSIGNAL | MSG_DONTWAIT);
    shutdown(fd, SHUT_WR);
    ++counts.busy_clients;
}

bool vp_connection::hello_overdue() const
{
    return !m_hello && clock_type::now() > m_hello_deadline;
}

} // namespace rv::cli
