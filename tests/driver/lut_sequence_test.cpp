// SPDX-License-Identifier: MIT
// rv_load_lut on the recording HAL: the register and stream sequence, the 20-byte entries as
// they go on the bus (alpha = 1 - opacity), and where a refusal stops it (docs/driver-api.md).
#include <cmath>
#include <cstring>
#include <string>

#include "driver/sequence.h"

namespace {

using namespace rv::test::seq;
using lut_load = on_fake;

std::vector<rv_lut_entry> table(size_t n)
{
    std::vector<rv_lut_entry> t(n);
    for (size_t i = 0; i < n; ++i) {
        const float x = static_cast<float>(i % 256) / 255.0f;
        t[i] = rv_lut_entry{x, 0.5f * x, 1.0f - x, 0.25f * x, 1.0f + x};
    }
    return t;
}

float le_float(const std::vector<unsigned char>& bytes, size_t at)
{
    const uint32_t b = bytes[at] | bytes[at + 1] << 8 | bytes[at + 2] << 16 |
                       static_cast<uint32_t>(bytes[at + 3]) << 24;
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}

TEST_F(lut_load, TableOf256EntriesIsOneBlockOf20BytesAnEntry)
{
    const auto t = table(256);
    ASSERT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_OK);
    const lines expected = cat({{W(RV_SCU_LUT_ENTRIES, 256)}, // what LOAD_LUT will take
                                command(RV_SCU_CMD_LOAD_LUT),
                                {stream_block(256 * RV_LUT_ENTRY_BYTES)},
                                done()});
    EXPECT_EQ(take(), expected);
    ASSERT_EQ(f.written.size(), 256 * RV_LUT_ENTRY_BYTES);
    for (size_t i = 0; i < t.size(); ++i) {
        const size_t at = i * RV_LUT_ENTRY_BYTES;
        EXPECT_EQ(le_float(f.written, at + 0), t[i].r) << i;
        EXPECT_EQ(le_float(f.written, at + 4), t[i].g) << i;
        EXPECT_EQ(le_float(f.written, at + 8), t[i].b) << i;
        EXPECT_EQ(le_float(f.written, at + 12), 1.0f - t[i].opacity) << "transparency, eq. (1)";
        EXPECT_EQ(le_float(f.written, at + 16), t[i].refractive_index) << i;
    }
}

// 65536 entries are 1310720 bytes: exactly 20 blocks of 64 KiB.
TEST_F(lut_load, TableOf65536EntriesIsTwentyBlocks)
{
    const auto t = table(65536);
    ASSERT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_OK);
    lines blocks(20, stream_block(65536));
    EXPECT_EQ(take(),
              cat({{W(RV_SCU_LUT_ENTRIES, 65536)}, command(RV_SCU_CMD_LOAD_LUT), blocks, done()}));
    EXPECT_EQ(f.written.size(), 65536 * RV_LUT_ENTRY_BYTES);
}

TEST_F(lut_load, BadTablesTouchNoRegister)
{
    auto t = table(256);
    EXPECT_EQ(rv_load_lut(dev, t.data(), 255), RV_ERR_LUT_SIZE);
    t[7].opacity = 1.5f;
    EXPECT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_ERR_BAD_VALUE);
    t[7].opacity = 0.5f;
    t[9].refractive_index = 0.0f;
    EXPECT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_ERR_BAD_VALUE);
    EXPECT_EQ(take(), lines{});
}

// rv_check_lut names the first bad entry, its member and why (issue 14, defect 6).
TEST(LutCheck, NamesTheEntryTheFieldAndTheReason)
{
    std::vector<rv_lut_entry> t(256, rv_lut_entry{0.5f, 0.5f, 0.5f, 0.5f, 1.0f});
    size_t entry = 99;
    const char *field = "x", *reason = "x";
    EXPECT_EQ(rv_check_lut(t.data(), t.size(), &entry, &field, &reason), RV_OK);
    EXPECT_EQ(field, nullptr);
    EXPECT_EQ(reason, nullptr);
    t[200].refractive_index = 0.0f;
    t[201].opacity = std::nanf("");
    EXPECT_EQ(rv_check_lut(t.data(), t.size(), &entry, &field, &reason), RV_ERR_BAD_VALUE);
    EXPECT_EQ(entry, 200u);
    EXPECT_STREQ(field, "refractive_index");
    EXPECT_NE(std::string(reason).find("ray tracing"), std::string::npos) << reason;
    t[200].refractive_index = 1.0f;
    EXPECT_EQ(rv_check_lut(t.data(), t.size(), &entry, &field, &reason), RV_ERR_BAD_VALUE);
    EXPECT_EQ(entry, 201u);
    EXPECT_STREQ(field, "opacity");
    EXPECT_STREQ(reason, "is not finite");
    t[201].opacity = 1.5f;
    EXPECT_EQ(rv_check_lut(t.data(), t.size(), nullptr, &field, &reason), RV_ERR_BAD_VALUE);
    EXPECT_STREQ(reason, "must be <= 1");
    t[201].opacity = 1.0f;
    t[3].g = -0.25f;
    EXPECT_EQ(rv_check_lut(t.data(), t.size(), &entry, &field, nullptr), RV_ERR_BAD_VALUE);
    EXPECT_EQ(entry, 3u);
    EXPECT_STREQ(field, "g");
    EXPECT_EQ(rv_check_lut(t.data(), 100, &entry, &field, &reason), RV_ERR_LUT_SIZE);
    EXPECT_STREQ(field, "count");
    EXPECT_EQ(rv_check_lut(nullptr, 256, &entry, &field, &reason), RV_ERR_NULL);
}

// The SCU refuses LOAD_LUT (its size check): nothing is streamed.
TEST_F(lut_load, ARefusedCommandStreamsNothing)
{
    f.regs[RV_SCU_STATUS] = RV_SCU_STATUS_ERROR;
    f.regs[RV_SCU_ERROR] = RV_SCU_ERR_BAD_LUT_SIZE;
    const auto t = table(256);
    // The device's refusal, not the driver's own RV_ERR_LUT_SIZE: the code says which.
    EXPECT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(dev), static_cast<uint32_t>(RV_SCU_ERR_BAD_LUT_SIZE));
    EXPECT_EQ(take(),
              cat({{W(RV_SCU_LUT_ENTRIES, 256)}, command(RV_SCU_CMD_LOAD_LUT), device_error()}));
    EXPECT_EQ(f.written.size(), 0u);
}

// A bus error on the stream: the table is not valid, so a render asks for one.
TEST_F(lut_load, ABusErrorOnTheStreamLeavesNoTable)
{
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    const unsigned char voxels[8] = {};
    ASSERT_EQ(rv_upload_volume(dev, &desc, voxels, sizeof voxels), RV_OK);
    const auto t = table(256);
    f.fail_access = f.accesses + 1 + 3; // LUT_ENTRIES, the command, then the block
    EXPECT_EQ(rv_load_lut(dev, t.data(), t.size()), RV_ERR_BUS);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_NO_LUT);
}

} // namespace
