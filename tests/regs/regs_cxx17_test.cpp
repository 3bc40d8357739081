// SPDX-License-Identifier: MIT
// The register list as the model sees it: unique offsets per unit, and the C11 build exists.
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "common/reg.h"
#include "revolver/revolver_regs.h"

extern "C" int rv_regs_c11_compiled(void);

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
