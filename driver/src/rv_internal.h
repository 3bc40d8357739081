/* SPDX-License-Identifier: MIT
 * Driver-private state and helpers shared by the rv_*.c files. */
#ifndef REVOLVER_DRIVER_RV_INTERNAL_H
#define REVOLVER_DRIVER_RV_INTERNAL_H

#include <stdbool.h>
#include <string.h>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"

/* Device time allowed for a command the driver waits for itself (upload, LUT load):
 * a 512^3 16-bit upload takes about 2 s at the default 132 MB/s host bus. */
#define RV_COMMAND_TIMEOUT_US 600000000u
/* The driver streams in chunks no larger than the window. */
#define RV_STREAM_CHUNK_BYTES 65536u

struct rv_device {
    rv_hal hal; /* fixed after open */
    /* state: what the device holds, as far as the driver has seen it complete */
    bool volume_valid;
    rv_volume_desc volume;
    bool lut_valid;
    uint32_t lut_entries;
    bool view_valid;
    rv_view view;
    rv_mode mode;
    rv_section section;      /* as last set: rv_render_start checks it against the mode */
    bool raytrace_valid;     /* rv_set_raytrace succeeded */
    uint32_t rt_supersample; /* its rays per pixel side (0 and 1: one ray) */
    bool render_running;
    bool frame_valid;
    uint32_t frame_width, frame_height;
    rv_frame_info frame_info;
    uint32_t device_error; /* RV_SCU_ERR_* of the last failed command */
    bool verify;           /* rv_set_upload_verify: uploads are checked */
    uint32_t unacked;      /* interrupt causes whose clear the bus refused (rv_command clears) */
    rv_device *next_live;  /* rv_handles.c's list of open handles */
};

/* The handle table (rv_handles.c). */
bool rv_handle_live(const rv_device *dev);
/* Enter an opened device; false (and nothing entered) if its HAL is open under another handle. */
bool rv_handle_claim(rv_device *dev);
/* Take out a handle the caller never saw (a failed open) and free it at once. */
bool rv_handle_forget(rv_device *dev);
/* Take a handle out (its memory is freed some closes later); false if it was not open. */
bool rv_handle_release(rv_device *dev);
/* The first check of every call on a handle: NULL, then not open. */
#define RV_CHECK_HANDLE(dev)                                                                       \
    do {                                                                                           \
        if ((dev) == NULL) {                                                                       \
            return RV_ERR_NULL;                                                                    \
        }                                                                                          \
        if (!rv_handle_live(dev)) {                                                                \
            return RV_ERR_BAD_HANDLE;                                                              \
        }                                                                                          \
    } while (0)

rv_status rv_reg_read(rv_device *dev, uint32_t offset, uint32_t *value);
rv_status rv_reg_write(rv_device *dev, uint32_t offset, uint32_t value);
/* Push one command into the SCU's FIFO; fails with the device's error if it refuses it. */
rv_status rv_command(rv_device *dev, uint32_t command);
/* Stream bytes through the SCU's stream window. */
rv_status rv_stream(rv_device *dev, const void *data, size_t bytes);
/* Wait for the command in flight to finish; acknowledges the interrupt. A timeout with the
 * command's DONE or ERROR pending is a lost interrupt (RV_ERR_LOST_IRQ; acknowledged). */
rv_status rv_wait_done(rv_device *dev, uint32_t timeout_us);
/* The RENDER_MODE word of a mode (its values checked) and a projection. */
uint32_t rv_render_mode_word(const rv_mode *mode, rv_projection projection);
/* Write RENDER_MODE from the view's projection and the mode. */
rv_status rv_write_render_mode(rv_device *dev);

/* A float's bits, as the device's float32 registers take them. */
static inline uint32_t rv_f32_bits(float value)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof(bits));
    return bits;
}

#endif /* REVOLVER_DRIVER_RV_INTERNAL_H */
