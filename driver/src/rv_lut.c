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

/* The first value of entry e that is out of range: its field and why, or NULL. */
static const char *entry_problem(const rv_lut_entry *e, const char **reason)
{
    const struct {
        float value;
        const char *field;
        bool positive; /* > 0, else >= 0 */
        bool unit;     /* <= 1 as well */
    } values[] = {
        {e->r, "r", false, false},
        {e->g, "g", false, false},
        {e->b, "b", false, false},
        {e->opacity, "opacity", false, true},
        {e->refractive_index, "refractive_index", true, false},
    };
    for (size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i) {
        const float v = values[i].value;
        if (!isfinite(v)) {
            *reason = "is not finite";
        } else if (values[i].positive && !(v > 0.0f)) {
            *reason = "must be > 0 (kept for ray tracing, whatever the mode)";
        } else if (!values[i].positive && v < 0.0f) {
            *reason = "must be >= 0";
        } else if (values[i].unit && v > 1.0f) {
            *reason = "must be <= 1";
        } else {
            continue;
        }
        return values[i].field;
    }
    return NULL;
}

rv_status rv_check_lut(const rv_lut_entry *entries, size_t count, size_t *entry, const char **field,
                       const char **reason)
{
    size_t at = 0;
    const char *f = NULL, *why = NULL;
    rv_status st = RV_OK;
    if (entries == NULL) {
        f = "entries";
        why = "is NULL";
        st = RV_ERR_NULL;
    } else if (count != RV_LUT_ENTRIES_8BIT && count != RV_LUT_ENTRIES_16BIT) {
        f = "count";
        why = "must be 256 or 65536";
        st = RV_ERR_LUT_SIZE;
    } else {
        for (; at < count; ++at) {
            if ((f = entry_problem(&entries[at], &why)) != NULL) {
                st = RV_ERR_BAD_VALUE;
                break;
            }
        }
    }
    if (entry != NULL) {
        *entry = st == RV_ERR_BAD_VALUE ? at : 0;
    }
    if (field != NULL) {
        *field = f;
    }
    if (reason != NULL) {
        *reason = why;
    }
    return st;
}

rv_status rv_load_lut(rv_device *dev, const rv_lut_entry *entries, size_t count)
{
    RV_CHECK_HANDLE(dev);
    if (entries == NULL) {
        return RV_ERR_NULL;
    }
    if (dev->render_running) {
        return RV_ERR_BUSY;
    }
    const rv_status checked = rv_check_lut(entries, count, NULL, NULL, NULL);
    if (checked != RV_OK) {
        return checked;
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
