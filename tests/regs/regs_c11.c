/* SPDX-License-Identifier: MIT
 * The shared headers compile as C11 (this file is built by the C compiler) and the map is
 * consistent: static checks only, evaluated at compile time. */
#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"

_Static_assert(RV_HOST_STREAM_BASE >= RV_HOST_SCU_REGS_BASE + RV_HOST_SCU_REGS_SIZE,
               "stream window after the registers");
_Static_assert(RV_HOST_FRAME_BASE >= RV_HOST_STREAM_BASE + RV_HOST_STREAM_SIZE,
               "frame window after the stream window");
_Static_assert(RV_LUT_TABLE_SIZE >= RV_LUT_ENTRIES_16BIT * RV_LUT_ENTRY_BYTES,
               "the LUT table holds 65536 entries");
_Static_assert(RV_VMU_BANK_SIZE >= RV_MAX_SIDE * RV_MAX_SIDE * 2, "a bank holds a 16-bit slice");
_Static_assert(RV_VMU_BANK_Z_OFFSET + RV_VMU_BANK_SIZE <= RV_VMU_NODE_STRIDE, "banks fit a node");
_Static_assert((uint64_t)RV_VMU_BASE + (uint64_t)RV_MAX_NODES * RV_VMU_NODE_STRIDE <= 0x100000000ull,
               "512 nodes fit the 32-bit internal map");
_Static_assert(RV_FB_MEM_SIZE >= (uint64_t)RV_MAX_IMAGE_SIDE * RV_MAX_IMAGE_SIDE * RV_FB_PIXEL_BYTES,
               "the frame buffer holds an 8192 x 8192 frame");

/* Every register of the list has an offset inside its unit's block. */
#define RV_CHECK_REG(unit, name, access, reset, desc)                                          \
    _Static_assert(RV_##unit##_##name < 0x1000u && RV_##unit##_##name % 4u == 0u,          \
                   #unit "_" #name " is a word inside its block");
RV_REGISTER_LIST(RV_CHECK_REG)

int rv_regs_c11_compiled(void)
{
    return RV_ACCESS_W1C;
}
