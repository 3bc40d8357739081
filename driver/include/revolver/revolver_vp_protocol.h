/* SPDX-License-Identifier: MIT
 * The standalone runner's wire protocol (`revolver vp --listen`, docs/vp-protocol.md): the HAL's
 * five operations (revolver_hal.h) as messages on a stream socket. One definition for the
 * runner and for the driver's socket HAL (revolver_socket_hal.h); a client in another language
 * implements this header's layout. */
#ifndef REVOLVER_REVOLVER_VP_PROTOCOL_H
#define REVOLVER_REVOLVER_VP_PROTOCOL_H

#include <stdint.h>

/** Raised whenever a message's layout or meaning changes; a HELLO of another version is refused. */
#define RV_VP_PROTOCOL_VERSION 1u
/** Every request and every reply starts with this many bytes of header. */
#define RV_VP_HEADER_BYTES 16u
/** The most payload one message carries (a request's or a reply's). The socket HAL splits
 *  longer blocks into messages of at most this many bytes at consecutive addresses. */
#define RV_VP_MAX_PAYLOAD (16u * 1024u * 1024u)
/** A message must arrive whole within this many milliseconds of its first byte, a reply be
 *  taken within as long, and a HELLO come within as long of connecting, or the runner drops the
 *  client (a stalled or truncated message does not hold the platform). */
#define RV_VP_MESSAGE_TIMEOUT_MS 10000u

/** Operations (a request header's op). HELLO must come first on a connection. */
#define RV_VP_OP_HELLO 1u       /**< value: the client's RV_VP_PROTOCOL_VERSION */
#define RV_VP_OP_READ32 2u      /**< address; the reply's value is the register */
#define RV_VP_OP_WRITE32 3u     /**< address, value */
#define RV_VP_OP_WRITE_BLOCK 4u /**< address, length; length payload bytes follow */
#define RV_VP_OP_READ_BLOCK 5u  /**< address, length; the reply carries length bytes */
#define RV_VP_OP_WAIT_IRQ 6u    /**< value: timeout in microseconds of device time */

/** A reply's status: the HAL's results (RV_HAL_OK, RV_HAL_BUS_ERROR, RV_HAL_TIMEOUT) as the
 *  platform gave them, or the runner's refusal of a message, which never reached the platform.
 *  After a refusal marked "closes" the runner drops the connection (the stream cannot be
 *  trusted past it); after the others it reads the next message. */
/* unknown operation (its payload, if any, is read and dropped) */
#define RV_VP_REFUSED_OP (-16)
/* a length above RV_VP_MAX_PAYLOAD, or a length on an op that takes none (closes) */
#define RV_VP_REFUSED_LENGTH (-17)
/* the access does not lie inside one host window */
#define RV_VP_REFUSED_ADDRESS (-18)
/* no HELLO first, or another protocol version (closes) */
#define RV_VP_REFUSED_HELLO (-19)
/* the runner serves another client (closes) */
#define RV_VP_REFUSED_BUSY (-20)

/* Request header, little-endian, RV_VP_HEADER_BYTES bytes:
 *   bytes 0-3   op
 *   bytes 4-7   address (a host-bus address, RV_HOST_*)
 *   bytes 8-11  value (WRITE32's word, WAIT_IRQ's timeout, HELLO's version; else 0)
 *   bytes 12-15 length of the payload that follows (WRITE_BLOCK), or asked for (READ_BLOCK)
 * Reply header, little-endian, RV_VP_HEADER_BYTES bytes:
 *   bytes 0-3   status (int32: above)
 *   bytes 4-7   value (READ32's word, HELLO's version; else 0)
 *   bytes 8-11  length of the payload that follows (READ_BLOCK with status 0; else 0)
 *   bytes 12-15 0 */

#endif /* REVOLVER_REVOLVER_VP_PROTOCOL_H */
