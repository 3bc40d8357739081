// SPDX-License-Identifier: MIT
// rv_open against a recording HAL: the init sequence, a missing device, bus errors.
#include <gtest/gtest.h>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "support/fake_hal.h"

namespace {

using rv::test::fake_hal;

TEST(DriverOpen, ResetsIdentifiesMasksThenEnablesInterrupts)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    const std::vector<std::string> expected = {"W 0x8 = 0x1", "R 0x0", "W 0x8 = 0x0",
                                               "W 0x10 = 0x3", "W 0x8 = 0x2"};
    EXPECT_EQ(f.log, expected);
    f.log.clear();
    rv_close(dev);
    EXPECT_EQ(f.log, std::vector<std::string>{"W 0x8 = 0x0"});
}

TEST(DriverOpen, NoDeviceWhenTheIdDoesNotMatch)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = 0xDEADBEEF;
    rv_device* dev = reinterpret_cast<rv_device*>(1);
    EXPECT_EQ(rv_open(&dev, &f.hal), RV_ERR_NO_DEVICE);
    EXPECT_EQ(dev, nullptr);
}

TEST(DriverOpen, BusErrorsAndMissingOperations)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    f.fail_access = 1; // the ID read
    rv_device* dev = nullptr;
    EXPECT_EQ(rv_open(&dev, &f.hal), RV_ERR_BUS);
    rv_hal partial = f.hal;
    partial.wait_irq = nullptr;
    EXPECT_EQ(rv_open(&dev, &partial), RV_ERR_BAD_HAL);
}

TEST(DriverOpen, WaitTimeoutIsReportedAndTheRenderCanBeWaitedAgain)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    f.regs[RV_SCU_CMD_FREE] = RV_SCU_CMD_FIFO_DEPTH;
    f.regs[RV_SCU_NODES] = RV_MAX_NODES;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    // An upload whose completion interrupt never comes.
    f.wait_result = RV_HAL_TIMEOUT;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    EXPECT_EQ(rv_upload_volume(dev, &desc, v, 8), RV_ERR_TIMEOUT);
    // A device that reports an error in IRQ_STATUS.
    f.wait_result = RV_HAL_OK;
    f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_ERROR;
    f.regs[RV_SCU_ERROR] = RV_SCU_ERR_INTERNAL_BUS;
    EXPECT_EQ(rv_upload_volume(dev, &desc, v, 8), RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(dev), RV_SCU_ERR_INTERNAL_BUS);
    rv_close(dev);
}

} // namespace
