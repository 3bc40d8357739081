/* SPDX-License-Identifier: MIT
 * A HAL port (revolver_hal.h) that reaches a platform running as its own process
 * (`revolver vp --listen ADDRESS`) over the protocol of revolver_vp_protocol.h, so that firmware
 * runs as a separate process (under a debugger, or from another language) against it
 * (docs/vp-protocol.md). POSIX; part of the driver library. */
#ifndef REVOLVER_REVOLVER_SOCKET_HAL_H
#define REVOLVER_REVOLVER_SOCKET_HAL_H

#include <stddef.h>

#include "revolver/revolver_hal.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rv_socket_hal rv_socket_hal;

/** Connect to the runner at address ("unix:PATH", or "127.0.0.1:PORT" / "localhost:PORT") and
 *  agree on the protocol's version. 0 with *out set, or -1 with *out NULL and the reason in
 *  error (if not NULL): no runner there, another version, or the runner serving another client. */
int rv_socket_hal_connect(const char *address, rv_socket_hal **out, char *error, size_t error_size);
/** The port to pass to rv_open (NULL for NULL). Once the connection breaks (the runner gone, a
 *  reply that is not the protocol's), every operation returns RV_HAL_BUS_ERROR. */
const rv_hal *rv_socket_hal_port(rv_socket_hal *hal);
/** Close the connection (the runner then takes its next client). NULL and a closed port are
 *  accepted; a driver handle opened on the port may be closed before or after: its calls fail
 *  with RV_ERR_BUS once the port is closed. */
void rv_socket_hal_close(rv_socket_hal *hal);

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_REVOLVER_SOCKET_HAL_H */
