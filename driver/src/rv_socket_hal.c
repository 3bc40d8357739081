/* SPDX-License-Identifier: MIT
 * The socket HAL (revolver_socket_hal.h): each HAL operation is one request and one reply of
 * the runner's protocol (revolver_vp_protocol.h, docs/vp-protocol.md); blocks longer than a
 * message's payload go as several messages at consecutive addresses. */
#define _POSIX_C_SOURCE 200809L

#include "revolver/revolver_socket_hal.h"

#include <errno.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include "revolver/revolver_vp_protocol.h"
#include "rv_socket_address.h"
#include "rv_spinlock.h"
#include "rv_vp_wire.h"

struct rv_socket_hal {
    rv_hal port; /* its context is `id`, not this struct's address */
    uintptr_t id;
    int fd; /* -1 once broken */
    rv_socket_hal *next_open;
};

/* The open ports, by id (ids are never reused): a driver handle that outlives its port holds
 * an id that names nothing, and its operations get a bus error instead of freed memory. */
static atomic_flag ports_lock = ATOMIC_FLAG_INIT;
static rv_socket_hal *open_ports;
static uintptr_t last_id;
/* A closed port's memory is kept for the next RV_RETIRED_PORTS closes, so that a new port does
 * not take its address at once (closing a port twice then does nothing). */
#define RV_RETIRED_PORTS 64
static rv_socket_hal *retired[RV_RETIRED_PORTS];
static unsigned retired_next;

static void lock(void)
{
    rv_spin_lock(&ports_lock);
}

static void unlock(void)
{
    rv_spin_unlock(&ports_lock);
}

/* The open port of a HAL context, or NULL. (A port is used by one thread at a time: nothing
 * closes it while one of its operations runs.) */
static rv_socket_hal *port_of(void *ctx)
{
    lock();
    rv_socket_hal *p = open_ports;
    while (p != NULL && p->id != (uintptr_t)ctx) {
        p = p->next_open;
    }
    unlock();
    return p;
}

/* Sends the header and the payload in one call (as one message when the socket takes it). */
static int send_message(int fd, const unsigned char *header, const void *payload, size_t len)
{
    struct iovec parts[2] = {{(void *)header, RV_VP_HEADER_BYTES}, {(void *)payload, len}};
    struct msghdr m = {0};
    m.msg_iov = parts;
    m.msg_iovlen = len > 0 ? 2 : 1;
    while (m.msg_iovlen > 0) {
        const ssize_t n = sendmsg(fd, &m, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return -1;
        }
        size_t sent = (size_t)n;
        while (m.msg_iovlen > 0 && sent >= m.msg_iov[0].iov_len) {
            sent -= m.msg_iov[0].iov_len;
            ++m.msg_iov;
            --m.msg_iovlen;
        }
        if (m.msg_iovlen > 0) {
            m.msg_iov[0].iov_base = (unsigned char *)m.msg_iov[0].iov_base + sent;
            m.msg_iov[0].iov_len -= sent;
        }
    }
    return 0;
}

static int recv_all(int fd, void *data, size_t len)
{
    unsigned char *p = data;
    while (len > 0) {
        const ssize_t n = recv(fd, p, len, 0);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return -1;
        }
        p += n;
        len -= (size_t)n;
    }
    return 0;
}

static void drop(rv_socket_hal *s)
{
    if (s->fd >= 0) {
        close(s->fd);
        s->fd = -1;
    }
}

/* One request and its reply. The reply's payload (READ_BLOCK) goes to in; its value to *value.
 * Returns the reply's status, or RV_HAL_BUS_ERROR if the connection broke (it is then closed). */
static int exchange(rv_socket_hal *s, uint32_t op, uint32_t address, uint32_t value,
                    const void *out, uint32_t out_len, void *in, uint32_t in_len,
                    uint32_t *reply_value)
{
    if (s == NULL || s->fd < 0) {
        return RV_HAL_BUS_ERROR;
    }
    unsigned char h[RV_VP_HEADER_BYTES];
    const rv_vp_words request = {{op, address, value, out != NULL ? out_len : in_len}};
    rv_vp_encode(&request, h);
    if (send_message(s->fd, h, out, out != NULL ? out_len : 0) != 0 ||
        recv_all(s->fd, h, sizeof h) != 0) {
        drop(s);
        return RV_HAL_BUS_ERROR;
    }
    const rv_vp_words reply = rv_vp_decode(h);
    const int32_t status = (int32_t)reply.w[0];
    const uint32_t expected = status == RV_HAL_OK && op == RV_VP_OP_READ_BLOCK ? in_len : 0;
    if (reply.w[2] != expected || (expected > 0 && recv_all(s->fd, in, expected) != 0)) {
        drop(s); /* not the protocol's reply: nothing after it can be trusted */
        return RV_HAL_BUS_ERROR;
    }
    if (reply_value != NULL) {
        *reply_value = reply.w[1];
    }
    if (status == RV_VP_REFUSED_LENGTH || status == RV_VP_REFUSED_HELLO ||
        status == RV_VP_REFUSED_BUSY) {
        drop(s); /* the runner closes after these */
    }
    return status;
}

/* A refusal reaches the driver as the bus error it would be on the board. */
static int hal_result(int status)
{
    return status == RV_HAL_OK || status == RV_HAL_TIMEOUT ? status : RV_HAL_BUS_ERROR;
}

static int op_read32(void *ctx, uint32_t addr, uint32_t *value)
{
    return hal_result(exchange(port_of(ctx), RV_VP_OP_READ32, addr, 0, NULL, 0, NULL, 0, value));
}

static int op_write32(void *ctx, uint32_t addr, uint32_t value)
{
    return hal_result(
        exchange(port_of(ctx), RV_VP_OP_WRITE32, addr, value, NULL, 0, NULL, 0, NULL));
}

/* Blocks in messages of at most RV_VP_MAX_PAYLOAD bytes at consecutive addresses; a block
 * past the 32-bit address space is a bus error before anything is sent. */
static int op_block(void *ctx, uint32_t op, uint32_t addr, const void *out, void *in, size_t len)
{
    rv_socket_hal *s = port_of(ctx);
    if (len > (size_t)UINT32_MAX - addr) {
        return RV_HAL_BUS_ERROR;
    }
    size_t done = 0;
    do {
        const size_t left = len - done;
        const uint32_t n = left < RV_VP_MAX_PAYLOAD ? (uint32_t)left : RV_VP_MAX_PAYLOAD;
        const int status = out != NULL
                               ? exchange(s, op, addr + (uint32_t)done, 0,
                                          (const unsigned char *)out + done, n, NULL, 0, NULL)
                               : exchange(s, op, addr + (uint32_t)done, 0, NULL, 0,
                                          (unsigned char *)in + done, n, NULL);
        if (status != RV_HAL_OK) {
            return hal_result(status);
        }
        done += n;
    } while (done < len);
    return RV_HAL_OK;
}

static int op_write_block(void *ctx, uint32_t addr, const void *data, size_t len)
{
    return op_block(ctx, RV_VP_OP_WRITE_BLOCK, addr, data, NULL, len);
}

static int op_read_block(void *ctx, uint32_t addr, void *data, size_t len)
{
    return op_block(ctx, RV_VP_OP_READ_BLOCK, addr, NULL, data, len);
}

static int op_wait_irq(void *ctx, uint32_t timeout_us)
{
    return hal_result(
        exchange(port_of(ctx), RV_VP_OP_WAIT_IRQ, 0, timeout_us, NULL, 0, NULL, 0, NULL));
}

#define SAY(...)                                                                                   \
    do {                                                                                           \
        if (error != NULL && error_size > 0) {                                                     \
            snprintf(error, error_size, __VA_ARGS__);                                              \
        }                                                                                          \
    } while (0)

int rv_socket_hal_connect(const char *address, rv_socket_hal **out, char *error, size_t error_size)
{
    if (out == NULL) {
        SAY("rv_socket_hal_connect: out is NULL");
        return -1;
    }
    *out = NULL;
    rv_socket_address where;
    if (rv_socket_address_parse(address, &where, error, error_size) != 0) {
        return -1;
    }
    rv_socket_hal *s = calloc(1, sizeof *s);
    if (s == NULL) {
        SAY("out of memory");
        return -1;
    }
    s->fd = rv_socket_connect(&where, address, error, error_size);
    if (s->fd < 0) {
        free(s);
        return -1;
    }
    uint32_t version = 0;
    const int status =
        exchange(s, RV_VP_OP_HELLO, 0, RV_VP_PROTOCOL_VERSION, NULL, 0, NULL, 0, &version);
    if (status != RV_HAL_OK || version != RV_VP_PROTOCOL_VERSION) {
        if (status == RV_VP_REFUSED_BUSY) {
            SAY("the runner at %s serves another client", address);
        } else if (status == RV_VP_REFUSED_HELLO || status == RV_HAL_OK) {
            SAY("the runner at %s speaks protocol %u, this driver protocol %u", address,
                (unsigned)version, RV_VP_PROTOCOL_VERSION);
        } else {
            SAY("%s did not answer as a revolver vp runner (status %d)", address, status);
        }
        drop(s);
        free(s);
        return -1;
    }
    lock();
    s->id = ++last_id;
    s->next_open = open_ports;
    open_ports = s;
    unlock();
    s->port =
        (rv_hal){(void *)s->id, op_read32, op_write32, op_write_block, op_read_block, op_wait_irq};
    *out = s;
    return 0;
}

const rv_hal *rv_socket_hal_port(rv_socket_hal *hal)
{
    return hal != NULL ? &hal->port : NULL;
}

void rv_socket_hal_close(rv_socket_hal *hal)
{
    if (hal == NULL) {
        return;
    }
    lock();
    rv_socket_hal **link = &open_ports;
    while (*link != NULL && *link != hal) {
        link = &(*link)->next_open;
    }
    rv_socket_hal *expired = NULL;
    if (*link != NULL) {
        *link = hal->next_open;
        drop(hal);
        expired = retired[retired_next];
        retired[retired_next] = hal;
        retired_next = (retired_next + 1) % RV_RETIRED_PORTS;
    }
    unlock();
    free(expired);
}
