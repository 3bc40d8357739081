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
/* Clears interrupt causes. A clear the bus refuses is remembered and made before the next
 * command, so that the handle never takes a stale cause for the next command's. */
static rv_status acknowledge(rv_device *dev, uint32_t causes)
{
    rv_status st = rv_reg_write(dev, RV_SCU_IRQ_STATUS, causes);
    dev->unacked = st == RV_OK ? 0u : (dev->unacked | causes);
    return st;
}

static rv_status take_device_error(rv_device *dev)
{
    uint32_t code = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_ERROR, &code);
    if (st != RV_OK) {
        return st;
    }
    dev->device_error = code;
    st = acknowledge(dev, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR);
    if (st != RV_OK) {
        return st;
    }
    return RV_ERR_DEVICE;
}

rv_status rv_command(rv_device *dev, uint32_t command)
{
    rv_status st;
    if (dev->unacked != 0 && (st = acknowledge(dev, dev->unacked)) != RV_OK) {
        return st;
    }
    uint32_t free_slots = 0;
    st = rv_reg_read(dev, RV_SCU_CMD_FREE, &free_slots);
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

/* No interrupt within the timeout: still running, or finished with its interrupt lost on the
 * way (the causes pending, the line never seen): the driver looks, as a polling driver would.
 * *late: the interrupt came after all, just after the timeout (the wait goes on as usual). */
static rv_status after_timeout(rv_device *dev, bool *late)
{
    *late = false;
    uint32_t irq = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_IRQ_STATUS, &irq);
    if (st != RV_OK) {
        return st;
    }
    irq &= RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR;
    if (irq == 0) {
        return RV_ERR_TIMEOUT;
    }
    if (dev->hal.wait_irq(dev->hal.ctx, 0) == RV_HAL_OK) {
        *late = true;
        return RV_OK;
    }
    if ((irq & RV_SCU_IRQ_ERROR) &&
        (st = rv_reg_read(dev, RV_SCU_ERROR, &dev->device_error)) != RV_OK) {
        return st;
    }
    st = acknowledge(dev, irq); /* the line falls: the next edge is seen */
    return st != RV_OK ? st : RV_ERR_LOST_IRQ;
}

rv_status rv_wait_done(rv_device *dev, uint32_t timeout_us)
{
    int r = dev->hal.wait_irq(dev->hal.ctx, timeout_us);
    if (r == RV_HAL_TIMEOUT) {
        bool late = false;
        rv_status st = after_timeout(dev, &late);
        if (!late) {
            return st;
        }
        r = RV_HAL_OK;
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
    return acknowledge(dev, RV_SCU_IRQ_DONE);
}

/* The device as after power-up and this handle's view of it as after open: reset, mask
 * interrupts, clear stale causes, enable (Zephyr-style init). The view is forgotten first, so
 * that a reset the bus cuts short leaves nothing the device may no longer hold. */
static rv_status reset_device(rv_device *dev)
{
    dev->volume_valid = false;
    memset(&dev->volume, 0, sizeof(dev->volume));
    dev->lut_valid = false;
    dev->lut_entries = 0;
    dev->view_valid = false;
    memset(&dev->view, 0, sizeof(dev->view));
    memset(&dev->mode, 0, sizeof(dev->mode));
    dev->mode.model = RV_DISCRETE;
    dev->mode.lut_index = RV_INDEX_VALUE;
    memset(&dev->section, 0, sizeof(dev->section));
    dev->raytrace_valid = false;
    dev->render_running = false;
    dev->frame_valid = false;
    dev->frame_width = dev->frame_height = 0;
    memset(&dev->frame_info, 0, sizeof(dev->frame_info));
    dev->device_error = RV_SCU_ERR_NONE;
    dev->verify = false;
    dev->unacked = 0; /* the reset clears every cause */
    rv_status st = rv_reg_write(dev, RV_SCU_CTRL, RV_SCU_CTRL_RESET);
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_CTRL, 0);
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_IRQ_STATUS, RV_SCU_IRQ_DONE | RV_SCU_IRQ_ERROR);
    }
    if (st == RV_OK) {
        st = rv_reg_write(dev, RV_SCU_CTRL, RV_SCU_CTRL_IRQ_EN);
    }
    return st;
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
     * is left as it was. */
    uint32_t id = 0;
    rv_status st = rv_reg_read(dev, RV_SCU_ID, &id);
    if (st == RV_OK && id != RV_ID_VALUE) {
        st = RV_ERR_NO_DEVICE;
    }
    if (st == RV_OK) {
        st = reset_device(dev);
    }
    if (st != RV_OK) {
        (void)rv_handle_forget(dev);
        return st;
    }
    *out = dev;
    return RV_OK;
}

rv_status rv_reset(rv_device *dev)
{
    RV_CHECK_HANDLE(dev);
    return reset_device(dev);
}

rv_status rv_set_upload_verify(rv_device *dev, int on)
{
    RV_CHECK_HANDLE(dev);
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (on != 0 && on != 1) {
        return RV_ERR_BAD_VALUE;
    }
    rv_status st =
        rv_reg_write(dev, RV_SCU_CTRL, RV_SCU_CTRL_IRQ_EN | (on ? RV_SCU_CTRL_VERIFY : 0u));
    if (st != RV_OK) {
        return st;
    }
    dev->verify = on != 0;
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
