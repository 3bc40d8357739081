// SPDX-License-Identifier: MIT
// Prints docs/register-map.md from the shared header (`cmake --build build -t update-docs`).
#include <cstdio>
#include <string>

#include "common/reg.h"
#include "revolver/revolver_regs.h"

int main()
{
    std::printf("# Register map\n\n"
                "Generated from `driver/include/revolver/revolver_regs.h` by `tests/regs/"
                "regmap_doc.cpp`\n(`cmake --build build -t update-docs`); a test fails when "
                "this page and the header differ.\nAll registers are 32 bits, little-endian, "
                "word-aligned; bursts over consecutive registers are allowed.\n\n");
    std::printf("## Host bus (the host sees only the SCU)\n\n| range | what |\n|---|---|\n");
    std::printf("| 0x%08X-0x%08X | SCU registers |\n", RV_HOST_SCU_REGS_BASE,
                RV_HOST_SCU_REGS_BASE + RV_HOST_SCU_REGS_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | stream window (write-only): volume and LUT data |\n",
                RV_HOST_STREAM_BASE, RV_HOST_STREAM_BASE + RV_HOST_STREAM_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | frame window (read-only): RGBA float32 pixels |\n\n",
                RV_HOST_FRAME_BASE, RV_HOST_FRAME_BASE + RV_HOST_FRAME_SIZE - 1);
    std::printf("## Internal bus (the SCU is the initiator)\n\n| range | unit |\n|---|---|\n");
    std::printf("| 0x%08X-0x%08X | ray generator registers |\n", RV_RAYGEN_BASE,
                RV_RAYGEN_BASE + RV_RAYGEN_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | c/alpha-LUT registers |\n", RV_LUT_BASE,
                RV_LUT_BASE + RV_LUT_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | c/alpha-LUT table, %u bytes per entry |\n", RV_LUT_TABLE_BASE,
                RV_LUT_TABLE_BASE + RV_LUT_TABLE_SIZE - 1, RV_LUT_ENTRY_BYTES);
    std::printf("| 0x%08X-0x%08X | VCP tree registers |\n", RV_VCP_BASE,
                RV_VCP_BASE + RV_VCP_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | shading unit registers |\n", RV_SHADE_BASE,
                RV_SHADE_BASE + RV_SHADE_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | frame buffer registers |\n", RV_FB_BASE,
                RV_FB_BASE + RV_FB_SIZE - 1);
    std::printf("| 0x%08X-0x%08X | frame buffer pixels |\n", RV_FB_MEM_BASE,
                RV_FB_MEM_BASE + (RV_FB_MEM_SIZE - 1));
    std::printf("| 0x%08X + i x 0x%08X | VMU node i (0..%u): registers +0x%X, X bank +0x%X, "
                "Y bank +0x%X, Z bank +0x%X |\n\n",
                RV_VMU_BASE, RV_VMU_NODE_STRIDE, RV_MAX_NODES - 1, RV_VMU_REGS_OFFSET,
                RV_VMU_BANK_X_OFFSET, RV_VMU_BANK_Y_OFFSET, RV_VMU_BANK_Z_OFFSET);
    std::string unit;
    for (const rv::reg_def& r : rv::register_list()) {
        if (unit != r.unit) {
            unit = r.unit;
            std::printf("%s## %s registers\n\n| offset | name | access | reset | description "
                        "|\n|---|---|---|---|---|\n",
                        unit == "SCU" ? "" : "\n", r.unit);
        }
        std::printf("| 0x%03X | RV_%s_%s | %s | 0x%X | %s |\n", r.offset, r.unit, r.name,
                    rv::reg_access_name(r.access), r.reset, r.description);
    }
    return 0;
}
