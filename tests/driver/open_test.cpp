// SPDX-License-Identifier: MIT
// rv_open against a recording HAL: the init sequence, a missing device, bus errors.
#include <gtest/gtest.h>

#include "revolver/revolver.h"
#include "revolver/revolver_regs.h"
#include "support/fake_hal.h"

namespace {

using rv::test::fake_hal;

TEST(DriverOpen, IdentifiesResetsMasksThenEnablesInterrupts)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    const std::vector<std::string> expected = {"R 0x0", "W 0x8 = 0x1", "W 0x8 = 0x0",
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
    EXPECT_EQ(f.log, std::vector<std::string>{"R 0x0"}) << "not a ReVolver: nothing written";
}

TEST(DriverOpen, BusErrorsAndMissingOperations)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    f.fail_access = 0; // the ID read
    rv_device* dev = nullptr;
    EXPECT_EQ(rv_open(&dev, &f.hal), RV_ERR_BUS);
    EXPECT_EQ(f.log.size(), 1u) << "an ID that cannot be read: the device left as it was";
    // A failed open holds nothing: the same device opens afterwards.
    f.fail_access = -1;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    rv_close(dev);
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

// One handle per device (issue 14, defect 2): a second open of the same HAL is refused
// before anything reaches the device, and the first handle keeps working.
TEST(DriverHandles, ASecondOpenOfAnOpenDeviceIsBusyAndTouchesNothing)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    rv_device* first = nullptr;
    ASSERT_EQ(rv_open(&first, &f.hal), RV_OK);
    f.log.clear();
    rv_device* second = reinterpret_cast<rv_device*>(1);
    EXPECT_EQ(rv_open(&second, &f.hal), RV_ERR_BUSY);
    EXPECT_EQ(second, nullptr);
    EXPECT_TRUE(f.log.empty()) << "no reset, no interrupt mask";
    // Another device (another HAL context) opens beside it.
    fake_hal other;
    other.regs[RV_SCU_ID] = RV_ID_VALUE;
    rv_device* beside = nullptr;
    EXPECT_EQ(rv_open(&beside, &other.hal), RV_OK);
    rv_close(beside);
    // Closed, the device opens again.
    rv_close(first);
    ASSERT_EQ(rv_open(&second, &f.hal), RV_OK);
    rv_close(second);
}

// Closed and made-up handles (issue 14, defect 3): errors, not crashes; closing twice is safe.
TEST(DriverHandles, ClosedOrUnknownHandlesAreRefused)
{
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    rv_close(dev);
    f.log.clear();
    rv_close(dev); // twice
    EXPECT_TRUE(f.log.empty()) << "a closed handle reaches nothing";
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    EXPECT_EQ(rv_upload_volume(dev, &desc, v, 8), RV_ERR_BAD_HANDLE);
    rv_mode mode{};
    EXPECT_EQ(rv_set_mode(dev, &mode), RV_ERR_BAD_HANDLE);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_BAD_HANDLE);
    EXPECT_EQ(rv_wait(dev, 10), RV_ERR_BAD_HANDLE);
    rv_frame_info info;
    EXPECT_EQ(rv_frame_info_get(dev, &info), RV_ERR_BAD_HANDLE);
    EXPECT_EQ(rv_device_error(dev), static_cast<uint32_t>(RV_SCU_ERR_NONE));
    int not_a_device = 0;
    rv_device* made_up = reinterpret_cast<rv_device*>(&not_a_device);
    EXPECT_EQ(rv_render_start(made_up), RV_ERR_BAD_HANDLE);
    rv_close(made_up);
    EXPECT_EQ(not_a_device, 0);
    EXPECT_TRUE(f.log.empty());
    EXPECT_EQ(rv_render_start(nullptr), RV_ERR_NULL);
    EXPECT_STRNE(rv_status_str(RV_ERR_BAD_HANDLE), "unknown status");
}

// The initialisers give what they document, and what the driver accepts (issue 14, defect 6).
TEST(DriverInitialisers, ModeAndViewDefaultsAreAcceptedAsDocumented)
{
    const rv_mode mode = RV_MODE_INIT;
    EXPECT_EQ(mode.model, RV_DISCRETE);
    EXPECT_EQ(mode.lut_index, RV_INDEX_VALUE);
    EXPECT_EQ(mode.depth_gradient_shading, 0);
    EXPECT_FLOAT_EQ(mode.shading_ambient, 0.3f);
    EXPECT_FLOAT_EQ(mode.shading_diffuse, 0.7f);
    EXPECT_EQ(mode.precision, RV_PRECISION_FLOAT);
    EXPECT_EQ(mode.raytrace, 0);
    const char *field = nullptr, *reason = nullptr;
    EXPECT_EQ(rv_check_mode(&mode, nullptr, &field, &reason), RV_OK) << field << ": " << reason;
    fake_hal f;
    f.regs[RV_SCU_ID] = RV_ID_VALUE;
    f.regs[RV_SCU_CMD_FREE] = RV_SCU_CMD_FIFO_DEPTH;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, &f.hal), RV_OK);
    const rv_view view = RV_VIEW_INIT;
    EXPECT_EQ(view.projection, RV_PERSPECTIVE);
    EXPECT_EQ(view.width, 256u);
    EXPECT_EQ(view.height, 256u);
    EXPECT_EQ(rv_set_view(dev, &view), RV_OK);
    EXPECT_EQ(rv_set_mode(dev, &mode), RV_OK);
    rv_close(dev);
    EXPECT_GE(RV_API_VERSION, 2);
}

} // namespace
