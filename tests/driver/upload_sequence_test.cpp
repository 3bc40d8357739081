// SPDX-License-Identifier: MIT
// rv_upload_volume on the recording HAL: the exact register and stream sequence, how the stream
// is cut into blocks, and where each refusal stops it (docs/driver-api.md).
#include <algorithm>

#include "driver/sequence.h"

namespace {

using namespace rv::test::seq;
using upload = on_fake;

std::vector<unsigned char> ramp(size_t n)
{
    std::vector<unsigned char> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = static_cast<unsigned char>(i * 7 + i / 256);
    return v;
}

// The geometry the SCU needs for UPLOAD_VOLUME, then the command, the voxels, the wait.
lines geometry(uint32_t nx, uint32_t ny, uint32_t nz, uint32_t format)
{
    return {W(RV_SCU_VOL_DIM_X, nx), W(RV_SCU_VOL_DIM_Y, ny), W(RV_SCU_VOL_DIM_Z, nz),
            W(RV_SCU_VOL_FORMAT, format)};
}

TEST_F(upload, SmallVolumeIsOneBlock)
{
    const rv_volume_desc desc{4, 3, 2, RV_VOXEL_U8};
    const auto voxels = ramp(24);
    ASSERT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_OK);
    const lines expected = cat({{R(RV_SCU_NODES)}, // the machine's size bounds the sides
                                geometry(4, 3, 2, RV_VOL_FORMAT_U8),
                                command(RV_SCU_CMD_UPLOAD_VOLUME),
                                {stream_block(24)},
                                done()});
    EXPECT_EQ(take(), expected);
    EXPECT_EQ(f.written, voxels) << "the voxels go once, as given, x fastest";
}

// 100 x 100 x 7 16-bit voxels are 140000 bytes: two full 64 KiB blocks and 8928 bytes.
TEST_F(upload, SixteenBitVolumeStreamsInBlocksOf64KiB)
{
    const rv_volume_desc desc{100, 100, 7, RV_VOXEL_U16};
    const auto voxels = ramp(140000);
    ASSERT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_OK);
    const lines expected = cat({{R(RV_SCU_NODES)},
                                geometry(100, 100, 7, RV_VOL_FORMAT_U16),
                                command(RV_SCU_CMD_UPLOAD_VOLUME),
                                {stream_block(65536), stream_block(65536), stream_block(8928)},
                                done()});
    EXPECT_EQ(take(), expected);
    EXPECT_EQ(f.written, voxels) << "the blocks follow each other with nothing left out";
}

// 256 x 256 x 2 bytes are exactly two blocks: no empty third one.
TEST_F(upload, AnExactMultipleOfTheBlockHasNoEmptyBlock)
{
    const rv_volume_desc desc{256, 256, 2, RV_VOXEL_U8};
    const auto voxels = ramp(131072);
    ASSERT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_OK);
    const lines log = take();
    EXPECT_EQ(std::count(log.begin(), log.end(), stream_block(65536)), 2);
    EXPECT_EQ(log.size(), 1 + 4 + 3 + 2 + 3u);
}

TEST_F(upload, BadArgumentsTouchNoRegister)
{
    const auto voxels = ramp(16);
    const rv_volume_desc zero{0, 2, 2, RV_VOXEL_U8};
    const rv_volume_desc format{2, 2, 2, static_cast<rv_voxel_format>(2)};
    const rv_volume_desc u16{2, 2, 2, RV_VOXEL_U16};
    EXPECT_EQ(rv_upload_volume(dev, &zero, voxels.data(), 0), RV_ERR_BAD_DIMS);
    EXPECT_EQ(rv_upload_volume(dev, &format, voxels.data(), 8), RV_ERR_BAD_FORMAT);
    EXPECT_EQ(rv_upload_volume(dev, &u16, voxels.data(), 8), RV_ERR_BAD_SIZE) << "16 bytes";
    EXPECT_EQ(take(), lines{});
}

// A machine of 4 nodes holds sides up to 4: the driver learns it from NODES and stops there.
TEST_F(upload, ASmallerMachineIsRefusedAfterReadingItsSize)
{
    f.regs[RV_SCU_NODES] = 4;
    const rv_volume_desc desc{8, 2, 2, RV_VOXEL_U8};
    const auto voxels = ramp(32);
    EXPECT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_ERR_BAD_DIMS);
    EXPECT_EQ(take(), lines{R(RV_SCU_NODES)});
}

// The SCU refuses the command when it takes it (STATUS.ERROR): the driver reads the code,
// clears both causes and streams nothing; the volume is not valid afterwards.
TEST_F(upload, ARefusedCommandStreamsNothing)
{
    f.regs[RV_SCU_STATUS] = RV_SCU_STATUS_ERROR;
    f.regs[RV_SCU_ERROR] = RV_SCU_ERR_BAD_FORMAT;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    const auto voxels = ramp(8);
    // The device's refusal, not the driver's own RV_ERR_BAD_FORMAT: the code says which.
    EXPECT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(dev), static_cast<uint32_t>(RV_SCU_ERR_BAD_FORMAT));
    EXPECT_EQ(take(), cat({{R(RV_SCU_NODES)},
                           geometry(2, 2, 2, RV_VOL_FORMAT_U8),
                           command(RV_SCU_CMD_UPLOAD_VOLUME),
                           device_error()}));
    EXPECT_EQ(f.written.size(), 0u);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_NO_VOLUME);
}

// A full FIFO: the driver does not write the command at all.
TEST_F(upload, AFullCommandFifoIsBusy)
{
    f.regs[RV_SCU_CMD_FREE] = 0;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    const auto voxels = ramp(8);
    EXPECT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_ERR_BUSY);
    EXPECT_EQ(take(),
              cat({{R(RV_SCU_NODES)}, geometry(2, 2, 2, RV_VOL_FORMAT_U8), {R(RV_SCU_CMD_FREE)}}));
}

// The upload fails at its end (IRQ_STATUS.ERROR): the code is read and both causes cleared.
TEST_F(upload, AnErrorAtTheEndIsReadAndCleared)
{
    f.regs[RV_SCU_IRQ_STATUS] = RV_SCU_IRQ_ERROR;
    f.regs[RV_SCU_ERROR] = RV_SCU_ERR_INTERNAL_BUS;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    const auto voxels = ramp(8);
    EXPECT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(dev), RV_SCU_ERR_INTERNAL_BUS);
    EXPECT_EQ(take(), cat({{R(RV_SCU_NODES)},
                           geometry(2, 2, 2, RV_VOL_FORMAT_U8),
                           command(RV_SCU_CMD_UPLOAD_VOLUME),
                           {stream_block(8)},
                           {wait_irq, R(RV_SCU_IRQ_STATUS)},
                           device_error()}));
}

// A bus error in the second block stops the stream there.
TEST_F(upload, ABusErrorStopsTheStream)
{
    const rv_volume_desc desc{256, 256, 3, RV_VOXEL_U8};
    const auto voxels = ramp(196608);
    f.fail_access = f.accesses + 1 + 4 + 3 + 1; // NODES, geometry, command, then block 2
    EXPECT_EQ(rv_upload_volume(dev, &desc, voxels.data(), voxels.size()), RV_ERR_BUS);
    EXPECT_EQ(take(), cat({{R(RV_SCU_NODES)},
                           geometry(256, 256, 3, RV_VOL_FORMAT_U8),
                           command(RV_SCU_CMD_UPLOAD_VOLUME),
                           {stream_block(65536), stream_block(65536)}}));
    EXPECT_EQ(rv_render_start(dev), RV_ERR_NO_VOLUME);
}

} // namespace
