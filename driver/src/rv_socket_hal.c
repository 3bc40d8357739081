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
#include <unistd.h>

#include "revolver/revolver_vp_protocol.h"
#include "rv_socket_address.h"

struct rv_socket_hal {
    rv_hal port;
    int fd;     /* -1 once closed or broken */
    int closed; /* rv_socket_hal_close'd: kept in closed_ports */
    rv_socket_hal *next_closed;
};

/* A closed port's memory is kept (a few bytes): a driver handle still holding it as its HAL
 * context then reaches a closed port and gets a bus error, not freed memory. */
static atomic_flag closed_lock = ATOMIC_FLAG_INIT;
static rv_socket_hal *closed_ports;

static void put32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

static uint32_t get32(const unsigned char *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static int send_all(int fd, const void *data, size_t len)
{
    const unsigned char *p = data;
    while (len > 0) {
        const ssize_t n = send(fd, p, len, MSG_NOSIGNAL);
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
    if (s->fd < 0) {
        return RV_HAL_BUS_ERROR;
    }
    unsigned char h[RV_VP_HEADER_BYTES];
    put32(h, op);
    put32(h + 4, address);
    put32(h + 8, value);
    put32(h + 12, out != NULL ? out_len : in_len);
    if (send_all(s->fd, h, sizeof h) != 0 || (out_len > 0 && send_all(s->fd, out, out_len) != 0) ||
        recv_all(s->fd, h, sizeof h) != 0) {
        drop(s);
        return RV_HAL_BUS_ERROR;
    }
    const int32_t status = (int32_t)get32(h);
    const uint32_t length = get32(h + 8);
    const uint32_t expected = status == RV_HAL_OK && op == RV_VP_OP_READ_BLOCK ? in_len : 0;
    if (length != expected || (length > 0 && recv_all(s->fd, in, length) != 0)) {
        drop(s); /* not the protocol's reply: nothing after it can be trusted */
        return RV_HAL_BUS_ERROR;
    }
    if (reply_value != NULL) {
        *reply_value = get32(h + 4);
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
    return hal_result(exchange(ctx, RV_VP_OP_READ32, addr, 0, NULL, 0, NULL, 0, value));
}

static int op_write32(void *ctx, uint32_t addr, uint32_t value)
{
    return hal_result(exchange(ctx, RV_VP_OP_WRITE32, addr, value, NULL, 0, NULL, 0, NULL));
}

/* Blocks in messages of at most RV_VP_MAX_PAYLOAD bytes at consecutive addresses; a block
 * past the 32-bit address space is a bus error before anything is sent. */
static int op_block(rv_socket_hal *s, uint32_t op, uint32_t addr, const void *out, void *in,
                    size_t len)
{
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
    return hal_result(exchange(ctx, RV_VP_OP_WAIT_IRQ, 0, timeout_us, NULL, 0, NULL, 0, NULL));
}

int rv_socket_hal_connect(const char *address, rv_socket_hal **out, char *error, size_t error_size)
{
    if (out == NULL) {
        if (error != NULL && error_size > 0) {
            snprintf(error, error_size, "rv_socket_hal_connect: out is NULL");
        }
        return -1;
    }
    *out = NULL;
    rv_socket_address where;
    if (rv_socket_address_parse(address, &where, error, error_size) != 0) {
        return -1;
    }
    rv_socket_hal *s = calloc(1, sizeof *s);
    if (s == NULL) {
        if (error != NULL && error_size > 0) {
            snprintf(error, error_size, "out of memory");
        }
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
        if (error != NULL && error_size > 0) {
            if (status == RV_VP_REFUSED_BUSY) {
                snprintf(error, error_size, "the runner at %s serves another client", address);
            } else if (status == RV_VP_REFUSED_HELLO || status == RV_HAL_OK) {
                snprintf(error, error_size,
                         "the runner at %s speaks protocol %u, this driver protocol %u", address,
                         (unsigned)version, RV_VP_PROTOCOL_VERSION);
            } else {
                snprintf(error, error_size, "%s did not answer as a revolver vp runner (status %d)",
                         address, status);
            }
        }
        drop(s);
        free(s);
        return -1;
    }
    s->port = (rv_hal){s, op_read32, op_write32, op_write_block, op_read_block, op_wait_irq};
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
    while (atomic_flag_test_and_set_explicit(&closed_lock, memory_order_acquire)) {
    }
    if (!hal->closed) {
        drop(hal);
        hal->closed = 1;
        hal->next_closed = closed_ports;
        closed_ports = hal;
    }
    atomic_flag_clear_explicit(&closed_lock, memory_order_release);
}
