/* SPDX-License-Identifier: MIT
 * What the driver needs from a port: the only way it reaches the device.
 * A port for real hardware maps these onto MMIO and an interrupt line; the virtual platform's
 * port (rv_vp_hal in revolver_vp.h) maps them onto TLM-2.0 transactions. */
#ifndef REVOLVER_REVOLVER_HAL_H
#define REVOLVER_REVOLVER_HAL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** HAL results: 0 on success, negative on failure. */
#define RV_HAL_OK 0
#define RV_HAL_BUS_ERROR (-1) /**< the bus answered the access with an error */
#define RV_HAL_TIMEOUT (-2)   /**< wait_irq: no interrupt within the timeout */

/** The port's operations. Addresses are host-bus addresses (RV_HOST_*). */
typedef struct rv_hal {
    void *ctx; /**< passed back to every operation */
    /** 32-bit register read. */
    int (*read32)(void *ctx, uint32_t addr, uint32_t *value);
    /** 32-bit register write. */
    int (*write32)(void *ctx, uint32_t addr, uint32_t value);
    /** Block write into a window (the stream window): bytes go in order. */
    int (*write_block)(void *ctx, uint32_t addr, const void *data, size_t len);
    /** Block read from a window (the frame window). */
    int (*read_block)(void *ctx, uint32_t addr, void *data, size_t len);
    /** Wait until the device raises its interrupt or timeout_us passes (device time). */
    int (*wait_irq)(void *ctx, uint32_t timeout_us);
} rv_hal;

#ifdef __cplusplus
}
#endif

#endif /* REVOLVER_REVOLVER_HAL_H */
