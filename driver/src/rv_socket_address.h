/* SPDX-License-Identifier: MIT
 * The address form of the platform's sockets, parsed in one place for the runner
 * (`revolver vp --listen`) and the driver's socket HAL (docs/vp-protocol.md, "Addresses"):
 * unix:PATH, or HOST:PORT with HOST a loopback address (127.x.y.z or localhost). */
#ifndef REVOLVER_DRIVER_RV_SOCKET_ADDRESS_H
#define REVOLVER_DRIVER_RV_SOCKET_ADDRESS_H

#include <stddef.h>

#include <sys/socket.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rv_socket_address {
    struct sockaddr_storage storage;
    socklen_t length;
    int is_unix;
    char path[108]; /* is_unix: the socket file's path */
} rv_socket_address;

/* 0 on success; -1 with the reason in error (naming the address) otherwise. */
int rv_socket_address_parse(const char *text, rv_socket_address *out, char *error,
                            size_t error_size);
/* A stream socket connected to address (close-on-exec): its descriptor, or -1 with the reason. */
int rv_socket_connect(const rv_socket_address *address, const char *text, char *error,
                      size_t error_size);

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_DRIVER_RV_SOCKET_ADDRESS_H */
