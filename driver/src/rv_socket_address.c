/* SPDX-License-Identifier: MIT
 * Parsing the platform's socket addresses (rv_socket_address.h). */
#define _POSIX_C_SOURCE 200809L

#include "rv_socket_address.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/un.h>
#include <unistd.h>

static void say(char *error, size_t size, const char *text, const char *why)
{
    if (error != NULL && size > 0) {
        snprintf(error, size, "bad address '%s': %s", text, why);
    }
}

static int parse_unix(const char *text, rv_socket_address *out, char *error, size_t size)
{
    const char *path = text + 5;
    struct sockaddr_un *un = (struct sockaddr_un *)&out->storage;
    if (*path == '\0') {
        say(error, size, text, "unix: needs a path");
        return -1;
    }
    if (strlen(path) >= sizeof un->sun_path || strlen(path) >= sizeof out->path) {
        say(error, size, text, "the path is longer than a unix socket's 107 bytes");
        return -1;
    }
    un->sun_family = AF_UNIX;
    strcpy(un->sun_path, path);
    strcpy(out->path, path);
    out->length = (socklen_t)sizeof *un;
    out->is_unix = 1;
    return 0;
}

static int parse_inet(const char *text, rv_socket_address *out, char *error, size_t size)
{
    const char *colon = strrchr(text, ':');
    char host[64];
    if (colon == NULL || colon == text || (size_t)(colon - text) >= sizeof host) {
        say(error, size, text, "expected unix:PATH or HOST:PORT");
        return -1;
    }
    memcpy(host, text, (size_t)(colon - text));
    host[colon - text] = '\0';
    char *end = NULL;
    errno = 0;
    const unsigned long port = strtoul(colon + 1, &end, 10);
    if (colon[1] == '\0' || *end != '\0' || errno != 0 || port > 65535 || colon[1] == '-' ||
        colon[1] == '+') {
        say(error, size, text, "the port must be a number in 0..65535");
        return -1;
    }
    struct sockaddr_in *in = (struct sockaddr_in *)&out->storage;
    in->sin_family = AF_INET;
    in->sin_port = htons((uint16_t)port);
    if (strcmp(host, "localhost") == 0) {
        in->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    } else if (inet_pton(AF_INET, host, &in->sin_addr) != 1) {
        say(error, size, text, "the host must be an IPv4 address such as 127.0.0.1, or localhost");
        return -1;
    }
    /* The protocol has no authentication: it is served to this machine only. */
    if ((ntohl(in->sin_addr.s_addr) >> 24) != 127) {
        say(error, size, text,
            "only loopback hosts (127.x.y.z, localhost): the protocol has no "
            "authentication");
        return -1;
    }
    out->length = (socklen_t)sizeof *in;
    return 0;
}

int rv_socket_address_parse(const char *text, rv_socket_address *out, char *error,
                            size_t error_size)
{
    if (text == NULL || out == NULL) {
        say(error, error_size, "(null)", "no address");
        return -1;
    }
    memset(out, 0, sizeof *out);
    if (strncmp(text, "unix:", 5) == 0) {
        return parse_unix(text, out, error, error_size);
    }
    return parse_inet(text, out, error, error_size);
}

int rv_socket_connect(const rv_socket_address *address, const char *text, char *error,
                      size_t error_size)
{
    const int fd = socket(address->storage.ss_family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
        if (error != NULL && error_size > 0) {
            snprintf(error, error_size, "cannot make a socket for %s: %s", text, strerror(errno));
        }
        return -1;
    }
    if (connect(fd, (const struct sockaddr *)&address->storage, address->length) != 0) {
        if (error != NULL && error_size > 0) {
            snprintf(error, error_size,
                     "cannot connect to %s: %s (is `revolver vp --listen %s` "
                     "running?)",
                     text, strerror(errno), text);
        }
        close(fd);
        return -1;
    }
    return fd;
}
