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
_Static_assert((uint64_t)RV_VMU_BASE + (uint64_t)RV_MAX_NODES * RV_VMU_NODE_STRIDE <=
                   0x100000000ull,
               "512 nodes fit the 32-bit internal map");
_Static_assert(RV_FB_MEM_SIZE >=
                   (uint64_t)RV_MAX_IMAGE_SIDE * RV_MAX_IMAGE_SIDE * RV_FB_PIXEL_BYTES,
               "the frame buffer holds an 8192 x 8192 frame");

/* Every register of the list has an offset inside its unit's block. */
#define RV_CHECK_REG(unit, name, offset, access, reset, desc)                                      \
    _Static_assert(RV_##unit##_##name < 0x1000u && RV_##unit##_##name % 4u == 0u,                  \
                   #unit "_" #name " is a word inside its block");
RV_REGISTER_LIST(RV_CHECK_REG)

/* The cut-plane macros give the offsets the old per-plane names had, and the names remain. */
_Static_assert(RV_SCU_CUT_PX(0) == 0x104u && RV_SCU_CUT_NZ(5) == 0x190u, "SCU cut planes");
_Static_assert(RV_RAYGEN_CUT_PY(2) == 0x138u && RV_RAYGEN_CUT2_PY == RV_RAYGEN_CUT_PY(2),
               "ray generator cut planes");

int rv_regs_c11_compiled(void)
{
    return RV_ACCESS_W1C;
}

/* The header's functions as a C caller gets them (compared with C++ in regs_cxx17_test.cpp). */
uint64_t rv_regs_c11_machine_cycle_ps(int continuous, uint32_t access_ps, uint32_t page_ps,
                                      uint32_t layout, int raytrace)
{
    return rv_machine_cycle_ps(continuous != 0, access_ps, page_ps, layout, raytrace != 0);
}

uint32_t rv_regs_c11_precision_bits(uint32_t code)
{
    return rv_precision_bits(code);
}

uint32_t rv_regs_c11_precision_code(uint32_t fraction_bits)
{
    return rv_precision_code(fraction_bits);
}
