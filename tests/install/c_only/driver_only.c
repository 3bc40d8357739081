/* SPDX-License-Identifier: MIT
 * The installed driver from plain C11 with a HAL of the program's own: a register file that
 * answers the ID (no device behind it). Checks what C code sees of the API: the version, the
 * initialisers, the LUT check, one handle per device, closed handles. Prints "driver_only: ok". */
#include <stdio.h>
#include <string.h>

#include <revolver/revolver.h>
#include <revolver/revolver_regs.h>

#if RV_API_VERSION < 2
#error "the installed header is older than this program"
#endif

static uint32_t regs[1024];

static int read32(void *ctx, uint32_t addr, uint32_t *value)
{
    (void)ctx;
    const uint32_t off = addr - RV_HOST_SCU_REGS_BASE;
    *value = off / 4 < 1024 ? regs[off / 4] : 0;
    return RV_HAL_OK;
}
static int write32(void *ctx, uint32_t addr, uint32_t value)
{
    (void)ctx;
    const uint32_t off = addr - RV_HOST_SCU_REGS_BASE;
    if (off / 4 < 1024 && off != RV_SCU_ID) {
        regs[off / 4] = value;
    }
    return RV_HAL_OK;
}
static int write_block(void *ctx, uint32_t addr, const void *data, size_t len)
{
    (void)ctx, (void)addr, (void)data, (void)len;
    return RV_HAL_OK;
}
static int read_block(void *ctx, uint32_t addr, void *data, size_t len)
{
    (void)ctx, (void)addr;
    memset(data, 0, len);
    return RV_HAL_OK;
}
static int wait_irq(void *ctx, uint32_t timeout_us)
{
    (void)ctx, (void)timeout_us;
    return RV_HAL_TIMEOUT;
}

#define CHECK(cond)                                                                                \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            printf("driver_only: failed: %s\n", #cond);                                            \
            return 1;                                                                              \
        }                                                                                          \
    } while (0)

int main(void)
{
    regs[RV_SCU_ID / 4] = RV_ID_VALUE;
    regs[RV_SCU_CMD_FREE / 4] = RV_SCU_CMD_FIFO_DEPTH;
    const rv_hal hal = {NULL, read32, write32, write_block, read_block, wait_irq};
    rv_device *dev = NULL, *second = NULL;
    CHECK(rv_open(&dev, &hal) == RV_OK);
    CHECK(rv_open(&second, &hal) == RV_ERR_BUSY && second == NULL);
    const rv_mode mode = RV_MODE_INIT;
    const rv_view view = RV_VIEW_INIT;
    CHECK(rv_set_mode(dev, &mode) == RV_OK);
    CHECK(rv_set_view(dev, &view) == RV_OK);
    static rv_lut_entry lut[256];
    for (int i = 0; i < 256; ++i) {
        lut[i] = (rv_lut_entry){0.5f, 0.5f, 0.5f, 0.25f, 1.0f};
    }
    lut[17].refractive_index = 0.0f;
    size_t entry = 0;
    const char *field = NULL, *reason = NULL;
    CHECK(rv_check_lut(lut, 256, &entry, &field, &reason) == RV_ERR_BAD_VALUE);
    CHECK(entry == 17 && strcmp(field, "refractive_index") == 0 && reason != NULL);
    rv_close(dev);
    CHECK(rv_render_start(dev) == RV_ERR_BAD_HANDLE);
    rv_close(dev);
    printf("driver_only: ok (API %d)\n", RV_API_VERSION);
    return 0;
}
