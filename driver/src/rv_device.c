/* SPDX-License-Identifier: MIT
 * Open/close, register access and command handshake with the SCU (s.4.1). */
#include <stdlib.h>
#include <string.h>

#include "rv_internal.h"

rv_status rv_reg_read(rv_device *dev, uint32_t offset, uint32_t *value)
{
    if (dev->hal.read32(dev->hal.ctx, RV_HOST_SCU_REGS_BASE + offset, value) != RV_HAL_OK) {
        return RV_ERR_BUS;
    }
    return RV_OK;
}

rv_status rv_reg_write(rv_device *dev, uint32_t offset, uint32_t value)
{
    if (dev->hal.write32(dev->hal.ctx, RV_HOST_SCU_REGS_BASE + offset, value) != RV_HAL_OK) {
        return RV_ERR_BUS;
    }
    return RV_OK;
}

/* Reads the device's error code and acknowledges both interrupt causes. A refusal or failure
 * of the device is RV_ERR_DEVICE, whatever its code (rv_device_error gives it): the driver's
 * own codes (RV_ERR_NO_VOLUME, RV_ERR_LUT_SIZE, ...) mean that the driver refused the call
 * before the device was asked, so the two never read alike (issue 14, defect 4). */
static rv_status take_device_error(rv_device *dev)
{
    uint32_t code = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_ERROR, &code);
    if (st != RV_OK) {
        return st;
    }
    dev->device_error = code;
    st = rv_reg_write(dev, RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR);
    if (st != RV_OK) {
        return st;
    }
    return RV_ERR_DEVICE;
}

rv_status rv_command(rv_device *dev, uint32_t command)
{
    uint32_t free_slots = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_CMD_FREE, &free_slots);
    if (st != RV_OK) {
        return st;
    }
    if (free_slots == 0) {
        return RV_ERR_BUSY;
    }
    st = rv_reg_write(dev, RV_SCU_CMD, command);
    if (st != RV_OK) {
        return st;
    }
    /* The SCU checks a command's parameters when it takes it; a refusal shows at once. */
    uint32_t status = 0;
    st = rv_reg_read(dev, RV_SCU_STATUS, &status);
    if (st != RV_OK) {
        return st;
    }
    if (status & RV_SCU_STATUS_ERROR) {
        return take_device_error(dev);
    }
    return RV_OK;
}

rv_status rv_stream(rv_device *dev, const void *data, size_t bytes)
{
    const unsigned char *p = data;
    while (bytes > 0) {
        size_t chunk = bytes < RV_STREAM_CHUNK_BYTES ? bytes : RV_STREAM_CHUNK_BYTES;
        if (dev->hal.write_block(dev->hal.ctx, RV_HOST_STREAM_BASE, p, chunk) != RV_HAL_OK) {
            return RV_ERR_BUS;
        }
        p += chunk;
        bytes -= chunk;
    }
    return RV_OK;
}

rv_status rv_wait_done(rv_device *dev, uint32_t timeout_us)
{
    int r = dev->hal.wait_irq(dev->hal.ctx, timeout_us);
    if (r == RV_HAL_TIMEOUT) {
        return RV_ERR_TIMEOUT;
    }
    if (r != RV_HAL_OK) {
        return RV_ERR_BUS;
    }
    uint32_t irq = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_IRQ_STATUS, &irq);
    if (st != RV_OK) {
        return st;
    }
    if (irq & RV_SCU_IRQ_ERROR) {
        return take_device_error(dev);
    }
    if (!(irq & RV_SCU_IRQ_DONE)) {
        return RV_ERR_DEVICE; /* an interrupt with no cause: the device is not behaving */
    }
    return rv_reg_write(dev, RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE);
}

rv_status rv_open(rv_device **out, const rv_hal *hal)
{
    if (out == NULL || hal == NULL) {
        return RV_ERR_NULL;
    }
    *out = NULL;
    if (hal->read32 == NULL || hal->write32 == NULL || hal->write_block == NULL ||
        hal->read_block == NULL || hal->wait_irq == NULL) {
        return RV_ERR_BAD_HAL;
    }
    rv_device *dev = calloc(1, sizeof(*dev));
    if (dev == NULL) {
        return RV_ERR_NO_MEMORY;
    }
    dev->hal = *hal;
    /* One handle per device: a second open would reset it under the first. */
    if (!rv_handle_claim(dev)) {
        free(dev);
        return RV_ERR_BUSY;
    }

    /* Identify before touching anything: a device that does not answer, or is not a ReVolver,
     * is left as it was. Then reset, mask interrupts, clear stale causes, enable (Zephyr-style
     * init). */
    uint32_t id = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_ID, &id);
    if (st == RV_OK && id != RV_ID_VALUE) {
        st = RV_ERR_NO_DEVICE;
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_CTRL, RV_SCU_CTRL_RESET);
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_CTRL, 0);
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR);
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_CTRL, RV_SCU_CTRL_IRQ_EN);
    }
    if (st != RV_OK) {
        (void)rv_handle_forget(dev);
        return st;
    }
    dev->mode.model = RV_DISCRETE;
    dev->mode.lut_index = RV_INDEX_VALUE;
    *out = dev;
    return RV_OK;
}

void rv_close(rv_device *dev)
{
    /* NULL, closed or never opened: nothing to do (and nothing touched). */
    if (dev == NULL || !rv_handle_live(dev)) {
        return;
    }
    /* Leave the device idle with its interrupt masked (a write that fails, because the
     * platform behind the HAL is gone, changes nothing here). */
    (void)rv_reg_write(dev, RV_SCU_CTRL, 0);
    (void)rv_handle_release(dev);
}

uint32_t rv_device_error(const rv_device *dev)
{
    return dev == NULL || !rv_handle_live(dev) ? RV_SCU_ERR_NONE : dev->device_error;
}
