/* SPDX-License-Identifier: MIT
 * The protocol's headers as bytes (revolver_vp_protocol.h): one encoding for the runner, the
 * socket HAL and the tests' raw clients. */
#ifndef REVOLVER_DRIVER_RV_VP_WIRE_H
#define REVOLVER_DRIVER_RV_VP_WIRE_H

#include <stdint.h>

#include "revolver/revolver_vp_protocol.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A header's four words: a request's op, address, value, length, or a reply's status, value,
 * length and 0. */
typedef struct rv_vp_words {
    uint32_t w[4];
} rv_vp_words;

static inline void rv_vp_encode(const rv_vp_words *words, unsigned char bytes[RV_VP_HEADER_BYTES])
{
    for (int i = 0; i < 4; ++i) {
        for (int b = 0; b < 4; ++b) {
            bytes[4 * i + b] = (unsigned char)(words->w[i] >> (8 * b));
        }
    }
}

static inline rv_vp_words rv_vp_decode(const unsigned char bytes[RV_VP_HEADER_BYTES])
{
    rv_vp_words words;
    for (int i = 0; i < 4; ++i) {
        const unsigned char *p = bytes + 4 * i;
        words.w[i] = (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
                     ((uint32_t)p[3] << 24);
    }
    return words;
}

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_DRIVER_RV_VP_WIRE_H */
