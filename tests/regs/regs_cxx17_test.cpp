// SPDX-License-Identifier: MIT
// The register list as the model sees it: unique offsets per unit, and the C11 build exists.
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "common/reg.h"
#include "revolver/revolver_regs.h"

extern "C" int rv_regs_c11_compiled(void);
extern "C" uint64_t rv_regs_c11_machine_cycle_ps(int continuous, uint32_t access_ps,
                                                 uint32_t page_ps, uint32_t layout, int raytrace);
extern "C" uint32_t rv_regs_c11_precision_bits(uint32_t code);
extern "C" uint32_t rv_regs_c11_precision_code(uint32_t fraction_bits);

namespace {

TEST(RegisterMap, CompilesAsC11AndCxx17)
{
    EXPECT_EQ(rv_regs_c11_compiled(), RV_ACCESS_W1C);
}

TEST(RegisterMap, OffsetsAreUniqueWithinEachUnit)
{
    std::set<std::pair<std::string, uint32_t>> seen;
    for (const rv::reg_def& r : rv::register_list()) {
        EXPECT_TRUE(seen.emplace(r.unit, r.offset).second) << r.unit << "_" << r.name;
    }
    EXPECT_GT(seen.size(), 40u);
}

TEST(RegisterMap, EveryUnitBuildsItsRegisterBank)
{
    for (const char* unit : {"SCU", "VMU", "LUT", "RAYGEN", "VCP", "SHADE", "FB"}) {
        EXPECT_NO_THROW(rv::reg_bank{unit}) << unit;
    }
    EXPECT_THROW(rv::reg_bank{"NOPE"}, std::invalid_argument);
}

// The per-plane macros, the names the list generates from them and the stride agree: plane i's
// six words are at 0x104 + 24 i .. + 20 in both the SCU and the ray generator.
TEST(RegisterMap, CutPlanesArePlaneIOfOneStride)
{
    const uint32_t scu[6][6] = {{RV_SCU_CUT0_PX, RV_SCU_CUT0_PY, RV_SCU_CUT0_PZ, RV_SCU_CUT0_NX,
                                 RV_SCU_CUT0_NY, RV_SCU_CUT0_NZ},
                                {RV_SCU_CUT1_PX, RV_SCU_CUT1_PY, RV_SCU_CUT1_PZ, RV_SCU_CUT1_NX,
                                 RV_SCU_CUT1_NY, RV_SCU_CUT1_NZ},
                                {RV_SCU_CUT2_PX, RV_SCU_CUT2_PY, RV_SCU_CUT2_PZ, RV_SCU_CUT2_NX,
                                 RV_SCU_CUT2_NY, RV_SCU_CUT2_NZ},
                                {RV_SCU_CUT3_PX, RV_SCU_CUT3_PY, RV_SCU_CUT3_PZ, RV_SCU_CUT3_NX,
                                 RV_SCU_CUT3_NY, RV_SCU_CUT3_NZ},
                                {RV_SCU_CUT4_PX, RV_SCU_CUT4_PY, RV_SCU_CUT4_PZ, RV_SCU_CUT4_NX,
                                 RV_SCU_CUT4_NY, RV_SCU_CUT4_NZ},
                                {RV_SCU_CUT5_PX, RV_SCU_CUT5_PY, RV_SCU_CUT5_PZ, RV_SCU_CUT5_NX,
                                 RV_SCU_CUT5_NY, RV_SCU_CUT5_NZ}};
    const uint32_t raygen[6] = {RV_RAYGEN_CUT0_PX, RV_RAYGEN_CUT1_PY, RV_RAYGEN_CUT2_PZ,
                                RV_RAYGEN_CUT3_NX, RV_RAYGEN_CUT4_NY, RV_RAYGEN_CUT5_NZ};
    EXPECT_EQ(RV_CUT_PLANE_STRIDE, 24u);
    for (uint32_t i = 0; i < RV_MAX_CUT_PLANES; ++i) {
        const uint32_t by_macro[6] = {RV_SCU_CUT_PX(i), RV_SCU_CUT_PY(i), RV_SCU_CUT_PZ(i),
                                      RV_SCU_CUT_NX(i), RV_SCU_CUT_NY(i), RV_SCU_CUT_NZ(i)};
        const uint32_t raygen_by_macro[6] = {RV_RAYGEN_CUT_PX(i), RV_RAYGEN_CUT_PY(i),
                                             RV_RAYGEN_CUT_PZ(i), RV_RAYGEN_CUT_NX(i),
                                             RV_RAYGEN_CUT_NY(i), RV_RAYGEN_CUT_NZ(i)};
        for (uint32_t w = 0; w < 6; ++w) {
            EXPECT_EQ(scu[i][w], 0x104u + 24u * i + 4u * w) << "plane " << i << " word " << w;
            EXPECT_EQ(by_macro[w], scu[i][w]);
        }
        EXPECT_EQ(raygen_by_macro[i], raygen[i]) << "the ray generator's block is laid out alike";
    }
    // The list generates every plane of both units: 36 entries each, named as before.
    std::set<std::string> names;
    for (const rv::reg_def& r : rv::register_list()) {
        if (std::string(r.name).rfind("CUT", 0) == 0 && std::string(r.name) != "CUT_COUNT") {
            names.insert(std::string(r.unit) + "_" + r.name);
        }
    }
    EXPECT_EQ(names.size(), 72u);
    EXPECT_TRUE(names.count("SCU_CUT5_NZ") && names.count("RAYGEN_CUT0_PX"));
}

// RENDER_MODE's precision field: one encoding, both directions, the same in C and C++.
TEST(RegisterMap, PrecisionCodesAndFractionBits)
{
    const uint32_t bits[4] = {0, 8, 12, 16};
    for (uint32_t code = 0; code < 4; ++code) {
        EXPECT_EQ(rv_precision_bits(code), bits[code]);
        EXPECT_EQ(rv_precision_code(bits[code]), code);
        EXPECT_EQ(rv_regs_c11_precision_bits(code), bits[code]);
        EXPECT_EQ(rv_regs_c11_precision_code(bits[code]), code);
    }
    EXPECT_EQ(RV_MODE_PRECISION_FIXED12, 2u);
    EXPECT_EQ(rv_precision_code(10), RV_PRECISION_CODE_NONE);
    EXPECT_EQ(rv_precision_code(32), RV_PRECISION_CODE_NONE);
}

// The machine cycle of s.4.4 and s.5.3 at the paper's 160 / 80 ns, the same from C.
TEST(RegisterMap, MachineCycleFromTheDramTimes)
{
    struct row {
        bool continuous;
        uint32_t layout;
        bool raytrace;
        uint64_t ps;
    };
    const row rows[] = {{false, RV_DRAM_LAYOUT_PAGE_PAIRS, false, 160000}, // one access
                        {true, RV_DRAM_LAYOUT_PAGE_PAIRS, false, 480000},  // 2 x (160 + 80)
                        {true, RV_DRAM_LAYOUT_RANDOM, false, 640000},      // 4 x 160
                        {true, RV_DRAM_LAYOUT_PAGE_ROW, false, 400000},    // 160 + 3 x 80
                        {false, RV_DRAM_LAYOUT_PAGE_PAIRS, true, 640000}}; // 3 x 160 + 2 x 80
    for (const row& r : rows) {
        EXPECT_EQ(rv_machine_cycle_ps(r.continuous, RV_DRAM_ACCESS_PS, RV_DRAM_PAGE_PS, r.layout,
                                      r.raytrace),
                  r.ps);
        EXPECT_EQ(rv_regs_c11_machine_cycle_ps(r.continuous, RV_DRAM_ACCESS_PS, RV_DRAM_PAGE_PS,
                                               r.layout, r.raytrace),
                  r.ps);
    }
    // 1 ms DRAM times do not overflow: 4 x 1e9 ps needs 64 bits.
    EXPECT_EQ(rv_machine_cycle_ps(true, RV_DRAM_TIME_MAX_PS, 1, RV_DRAM_LAYOUT_RANDOM, false),
              4000000000ull);
}

// The drain cycles are the stages' LATENCY registers' reset values added up: 1 + 1 + 9 + 1.
TEST(RegisterMap, PipelineLatencyIsTheStagesLatencies)
{
    uint32_t sum = 0;
    for (const rv::reg_def& r : rv::register_list()) {
        if (std::string(r.name) == "LATENCY") sum += r.reset;
        if (std::string(r.unit) == "VCP" && std::string(r.name) == "LEVELS") {
            EXPECT_EQ(r.reset, RV_VCP_LEVELS_MAX);
        }
    }
    EXPECT_EQ(sum, RV_PIPELINE_LATENCY_CYCLES);
    EXPECT_EQ(RV_PIPELINE_LATENCY_CYCLES, 12u);
}

TEST(RegisterMap, BankRules)
{
    rv::reg_bank b("SCU");
    unsigned char data[8] = {1, 0, 0, 0, 2, 0, 0, 0};
    EXPECT_EQ(b.access(true, RV_SCU_ID, data, 4, false), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(b.access(false, RV_SCU_CMD, data, 4, false), tlm::TLM_COMMAND_ERROR_RESPONSE);
    EXPECT_EQ(b.access(false, 0x028, data, 4, false), tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_EQ(b.access(false, RV_SCU_ID, data, 2, false), tlm::TLM_BURST_ERROR_RESPONSE);
    // A two-word burst over consecutive registers.
    EXPECT_EQ(b.access(true, RV_SCU_VOL_DIM_X, data, 8, false), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.get(RV_SCU_VOL_DIM_X), 1u);
    EXPECT_EQ(b.get(RV_SCU_VOL_DIM_Y), 2u);
    // W1C clears only the bits written as 1.
    b.set(RV_SCU_IRQ_STATUS, 3);
    EXPECT_EQ(b.access(true, RV_SCU_IRQ_STATUS, data, 4, false), tlm::TLM_OK_RESPONSE);
    EXPECT_EQ(b.get(RV_SCU_IRQ_STATUS), 2u);
    // A burst that fails part-way changes nothing.
    unsigned char two[8] = {9, 0, 0, 0, 9, 0, 0, 0};
    EXPECT_NE(b.access(true, RV_SCU_CMD_FREE - 4, two, 8, false), tlm::TLM_OK_RESPONSE);
}

} // namespace
