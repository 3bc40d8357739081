// SPDX-License-Identifier: MIT
// SCU register rules and command handling, driven from the host bridge (no driver).
#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

TEST(Scu, RegisterAccessRules)
{
    vp_device d;
    rv::host_bridge& host = d.machine().host;
    uint32_t v = 0;
    ASSERT_TRUE(host.read32(RV_SCU_ID, v));
    EXPECT_EQ(v, RV_ID_VALUE);
    ASSERT_TRUE(host.read32(RV_SCU_NODES, v));
    EXPECT_EQ(v, 512u);
    EXPECT_FALSE(host.write32(RV_SCU_ID, 1)) << "ID is read-only";
    EXPECT_FALSE(host.read32(RV_SCU_CMD, v)) << "CMD is write-only";
    EXPECT_FALSE(host.read32(0x028, v)) << "a hole in the register block";
    EXPECT_FALSE(host.read32(0x00200000, v)) << "a hole in the host map";
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_X, 77));
    ASSERT_TRUE(host.read32(RV_SCU_VOL_DIM_X, v));
    EXPECT_EQ(v, 77u);
    uint32_t dbg = 0;
    EXPECT_FALSE(host.read_block(RV_HOST_STREAM_BASE, &dbg, 4)) << "stream window is write-only";
}

TEST(Scu, StreamDataWithoutACommandIsRefusedAndReported)
{
    vp_device d;
    rv::host_bridge& host = d.machine().host;
    uint8_t data[16] = {};
    EXPECT_FALSE(host.write_block(RV_HOST_STREAM_BASE, data, sizeof data));
    uint32_t status = 0, error = 0;
    ASSERT_TRUE(host.read32(RV_SCU_STATUS, status));
    ASSERT_TRUE(host.read32(RV_SCU_ERROR, error));
    EXPECT_TRUE(status & RV_SCU_STATUS_ERROR);
    EXPECT_EQ(error, RV_SCU_ERR_STRAY_DATA);
    // Clearing the interrupt clears the error state.
    ASSERT_TRUE(host.write32(RV_SCU_IRQ_STATUS, RV_SCU_IRQ_ERROR));
    ASSERT_TRUE(host.read32(RV_SCU_STATUS, status));
    EXPECT_FALSE(status & RV_SCU_STATUS_ERROR);
}

TEST(Scu, BadDimensionsAndUnknownCommandsFail)
{
    vp_device d;
    rv::host_bridge& host = d.machine().host;
    uint32_t error = 0;
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_X, 513));
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_Y, 1));
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_Z, 1));
    ASSERT_TRUE(host.write32(RV_SCU_CMD, RV_SCU_CMD_UPLOAD_VOLUME));
    ASSERT_TRUE(host.read32(RV_SCU_ERROR, error));
    EXPECT_EQ(error, RV_SCU_ERR_BAD_DIMS);
    ASSERT_TRUE(host.write32(RV_SCU_CMD, 0x77));
    ASSERT_TRUE(host.read32(RV_SCU_ERROR, error));
    EXPECT_EQ(error, RV_SCU_ERR_BAD_COMMAND);
    ASSERT_TRUE(host.write32(RV_SCU_LUT_ENTRIES, 300));
    ASSERT_TRUE(host.write32(RV_SCU_CMD, RV_SCU_CMD_LOAD_LUT));
    ASSERT_TRUE(host.read32(RV_SCU_ERROR, error));
    EXPECT_EQ(error, RV_SCU_ERR_BAD_LUT_SIZE);
}

TEST(Scu, CommandsQueueBehindAStreamAndRunInOrder)
{
    vp_device d;
    rv::host_bridge& host = d.machine().host;
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_X, 2));
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_Y, 2));
    ASSERT_TRUE(host.write32(RV_SCU_VOL_DIM_Z, 2));
    ASSERT_TRUE(host.write32(RV_SCU_VOL_FORMAT, RV_VOL_FORMAT_U8));
    ASSERT_TRUE(host.write32(RV_SCU_LUT_ENTRIES, 256));
    ASSERT_TRUE(host.write32(RV_SCU_CMD, RV_SCU_CMD_UPLOAD_VOLUME));
    ASSERT_TRUE(host.write32(RV_SCU_CMD, RV_SCU_CMD_LOAD_LUT));
    uint32_t free_slots = 0, left = 0;
    ASSERT_TRUE(host.read32(RV_SCU_CMD_FREE, free_slots));
    EXPECT_EQ(free_slots, RV_SCU_CMD_FIFO_DEPTH - 1) << "LOAD_LUT waits behind the upload";
    ASSERT_TRUE(host.read32(RV_SCU_STREAM_LEFT, left));
    EXPECT_EQ(left, 8u);
    uint8_t voxels[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ASSERT_TRUE(host.write_block(RV_HOST_STREAM_BASE, voxels, 8));
    ASSERT_TRUE(host.wait_irq(sc_core::sc_time(1, sc_core::SC_MS)));
    ASSERT_TRUE(host.read32(RV_SCU_STREAM_LEFT, left));
    EXPECT_EQ(left, 256u * RV_LUT_ENTRY_BYTES) << "the LUT stream is now active";
    uint32_t status = 0;
    ASSERT_TRUE(host.read32(RV_SCU_STATUS, status));
    EXPECT_TRUE(status & RV_SCU_STATUS_VOLUME_VALID);
    EXPECT_TRUE(status & RV_SCU_STATUS_STREAM);
}

TEST(Scu, ResetReturnsToIdleAndForgetsTheVolume)
{
    vp_device d;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, v, 8), RV_OK);
    rv::host_bridge& host = d.machine().host;
    uint32_t status = 0;
    ASSERT_TRUE(host.read32(RV_SCU_STATUS, status));
    EXPECT_TRUE(status & RV_SCU_STATUS_VOLUME_VALID);
    ASSERT_TRUE(host.write32(RV_SCU_CTRL, RV_SCU_CTRL_RESET));
    ASSERT_TRUE(host.read32(RV_SCU_STATUS, status));
    EXPECT_EQ(status, 0u);
    ASSERT_TRUE(host.read32(RV_SCU_CTRL, status));
    EXPECT_EQ(status, 0u) << "RESET self-clears";
}

double upload_ps(double host_mhz, uint32_t internal_width, double internal_mhz)
{
    rv_vp_config c;
    rv_vp_config_default(&c);
    c.host_bus_mhz = host_mhz;
    c.internal_bus_width = internal_width;
    c.internal_bus_mhz = internal_mhz;
    vp_device d(&c);
    const rv_volume_desc desc{64, 64, 64, RV_VOXEL_U8};
    std::vector<uint8_t> v(64 * 64 * 64, 3);
    const uint64_t t0 = rv_vp_time_ps(d.vp());
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    return static_cast<double>(rv_vp_time_ps(d.vp()) - t0);
}

TEST(Scu, UploadTimeFollowsTheHostBusParameter)
{
    // Default: 32-bit, 33 MHz host bus. Stream: 262144 bytes / 4 a cycle plus one address
    // cycle per 4 KiB burst; the fan-out hides behind it but for the last plane.
    const double at33 = upload_ps(33.0, 8, 66.0);
    const double stream33 = (262144.0 / 4 + 64) * 30303.0;
    EXPECT_GT(at33, stream33);
    EXPECT_LT(at33, stream33 * 1.05);
    // Half the host clock: twice the time.
    EXPECT_NEAR(upload_ps(16.5, 8, 66.0) / at33, 2.0, 0.05);
}

TEST(Scu, ASlowInternalBusStallsTheHost)
{
    // An 8-bit, 10 MHz internal bus cannot keep up with three copies of the stream.
    const double fast = upload_ps(33.0, 8, 66.0);
    const double slow = upload_ps(33.0, 1, 10.0);
    // Three copies of 262144 bytes at one byte per 100 ns is at least 78.6 ms.
    EXPECT_GT(slow, 3 * 262144.0 * 100000.0);
    EXPECT_GT(slow / fast, 5.0);
}

} // namespace
