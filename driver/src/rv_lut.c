/* SPDX-License-Identifier: MIT
 * c/alpha-LUT load (s.4.2.3): the user gives opacity, the hardware stores transparency. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rv_internal.h"

static void put_f32(unsigned char *dst, float value)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof(bits));
    for (int i = 0; i < 4; ++i) {
        dst[i] = (unsigned char)(bits >> (8 * i)); /* little-endian on the bus */
    }
}

rv_status rv_load_lut(rv_device *dev, const rv_lut_entry *entries, size_t count)
{
    RV_CHECK_HANDLE(dev);
    if (dev == NULL || entries == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    if (count != RV_LUT_ENTRIES_8BIT && count != RV_LUT_ENTRIES_16BIT) {
        return RV_ERR_LUT_SIZE;
    }
    for (size_t i = 0; i < count; ++i) {
        const rv_lut_entry *e = &entries[i];
        if (!isfinite(e->r) || !isfinite(e->g) || !isfinite(e->b) || !isfinite(e->opacity) ||
            !isfinite(e->refractive_index) || e->r < 0.0f || e->g < 0.0f || e->b < 0.0f ||
            e->opacity < 0.0f || e->opacity > 1.0f || e->refractive_index <= 0.0f) {
            return RV_ERR_BAD_VALUE;
        }
    }
    unsigned char *words = malloc(count * RV_LUT_ENTRY_BYTES);
    if (words == NULL) {
        return RV_ERR_NO_MEMORY;
    }
    for (size_t i = 0; i < count; ++i) {
        unsigned char *w = words + i * RV_LUT_ENTRY_BYTES;
        put_f32(w + 0, entries[i].r);
        put_f32(w + 4, entries[i].g);
        put_f32(w + 8, entries[i].b);
        put_f32(w + 12, 1.0f - entries[i].opacity); /* alpha is transparency, eq. (1) */
        put_f32(w + 16, entries[i].refractive_index);
    }
    dev->lut_valid = false;
    rv_status st;
    if ((st = rv_reg_write(dev, RV_SCU_LUT_ENTRIES, (uint32_t)count)) == RV_OK &&
        (st = rv_command(dev, RV_SCU_CMD_LOAD_LUT)) == RV_OK &&
        (st = rv_stream(dev, words, count * RV_LUT_ENTRY_BYTES)) == RV_OK) {
        st = rv_wait_done(dev, RV_COMMAND_TIMEOUT_US);
    }
    free(words);
    if (st != RV_OK) {
        return st;
    }
    dev->lut_entries = (uint32_t)count;
    dev->lut_valid = true;
    return RV_OK;
}
