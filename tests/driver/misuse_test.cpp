// SPDX-License-Identifier: MIT
// Every misuse gets its own error code, prints nothing, and leaves the device usable.
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

rv_view good_view()
{
    rv_view v{};
    v.projection = RV_PERSPECTIVE;
    v.eye[0] = 2;
    v.eye[1] = 2;
    v.eye[2] = -10;
    v.center[0] = 2;
    v.center[1] = 2;
    v.center[2] = 2;
    v.up[1] = 1;
    v.fov_deg = 30;
    v.view_height = 4;
    v.width = 8;
    v.height = 8;
    return v;
}

// After the misuses, the device must still take a volume and hold it correctly.
void expect_usable(vp_device& d)
{
    const rv_volume_desc desc{4, 3, 2, RV_VOXEL_U16};
    auto volume = rv::test::random_voxels(24, 2, 99);
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, volume.data(), volume.size()), RV_OK);
    auto z1 = d.debug_read(RV_VMU_NODE_BASE(1) + RV_VMU_BANK_Z_OFFSET, 4 * 3 * 2);
    EXPECT_EQ(z1, std::vector<uint8_t>(volume.begin() + 24, volume.end()));
    auto lut = rv::test::grey_lut(256);
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_OK);
}

TEST(DriverMisuse, NullPointers)
{
    vp_device d;
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    rv_view view = good_view();
    rv_mode mode{};
    float frame[4];
    rv_device* out = nullptr;
    EXPECT_EQ(rv_open(nullptr, rv_vp_hal(d.vp())), RV_ERR_NULL);
    EXPECT_EQ(rv_open(&out, nullptr), RV_ERR_NULL);
    EXPECT_EQ(rv_upload_volume(nullptr, &desc, v, 8), RV_ERR_NULL);
    EXPECT_EQ(rv_upload_volume(d.dev(), nullptr, v, 8), RV_ERR_NULL);
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, nullptr, 8), RV_ERR_NULL);
    EXPECT_EQ(rv_load_lut(d.dev(), nullptr, 256), RV_ERR_NULL);
    EXPECT_EQ(rv_set_view(d.dev(), nullptr), RV_ERR_NULL);
    EXPECT_EQ(rv_set_view(nullptr, &view), RV_ERR_NULL);
    EXPECT_EQ(rv_set_mode(d.dev(), nullptr), RV_ERR_NULL);
    EXPECT_EQ(rv_set_mode(nullptr, &mode), RV_ERR_NULL);
    EXPECT_EQ(rv_render_start(nullptr), RV_ERR_NULL);
    EXPECT_EQ(rv_wait(nullptr, 10), RV_ERR_NULL);
    EXPECT_EQ(rv_read_frame(d.dev(), nullptr, 4), RV_ERR_NULL);
    EXPECT_EQ(rv_read_frame(nullptr, frame, 4), RV_ERR_NULL);
    rv_close(nullptr); // accepted
    expect_usable(d);
}

TEST(DriverMisuse, BadVolumeSidesAndSizes)
{
    vp_device d;
    std::vector<uint8_t> v(2 * 513 * 2, 0);
    const rv_volume_desc zero{0, 4, 4, RV_VOXEL_U8};
    const rv_volume_desc too_big{513, 2, 1, RV_VOXEL_U8};
    const rv_volume_desc bad_format{2, 2, 2, static_cast<rv_voxel_format>(7)};
    const rv_volume_desc ok{2, 2, 2, RV_VOXEL_U16};
    EXPECT_EQ(rv_upload_volume(d.dev(), &zero, v.data(), 0), RV_ERR_BAD_DIMS);
    EXPECT_EQ(rv_upload_volume(d.dev(), &too_big, v.data(), 1026), RV_ERR_BAD_DIMS);
    EXPECT_EQ(rv_upload_volume(d.dev(), &bad_format, v.data(), 8), RV_ERR_BAD_FORMAT);
    EXPECT_EQ(rv_upload_volume(d.dev(), &ok, v.data(), 8), RV_ERR_BAD_SIZE) << "16-bit needs 16";
    expect_usable(d);
}

TEST(DriverMisuse, RenderBeforeUploadAndWithoutLutOrView)
{
    vp_device d;
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_VOLUME);
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, v, 8), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_LUT);
    auto lut = rv::test::grey_lut(256);
    ASSERT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_VIEW);
    EXPECT_EQ(rv_wait(d.dev(), 10), RV_ERR_NOT_STARTED);
    expect_usable(d);
}

TEST(DriverMisuse, LutOfTheWrongSizeOrValues)
{
    vp_device d;
    auto lut = rv::test::grey_lut(65536);
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), 100), RV_ERR_LUT_SIZE);
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), 257), RV_ERR_LUT_SIZE);
    lut[3].opacity = 1.5f;
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), 256), RV_ERR_BAD_VALUE);
    lut[3].opacity = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), 256), RV_ERR_BAD_VALUE);
    lut[3].opacity = 0.5f;
    // A 65536-entry table is valid, but not for an 8-bit volume.
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    uint8_t v[8] = {};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, v, 8), RV_OK);
    ASSERT_EQ(rv_load_lut(d.dev(), lut.data(), 65536), RV_OK);
    rv_view view = good_view();
    ASSERT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_LUT_MISMATCH);
    expect_usable(d);
}

TEST(DriverMisuse, BadViews)
{
    vp_device d;
    rv_view v = good_view();
    v.width = 0;
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    v = good_view();
    v.height = 8193;
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    v = good_view();
    v.fov_deg = 0;
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    v.fov_deg = 180;
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    v = good_view();
    v.up[0] = 0;
    v.up[1] = 0;
    v.up[2] = 1; // parallel to the view direction
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    v = good_view();
    v.eye[1] = std::nanf("");
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VALUE);
    v = good_view();
    v.projection = RV_PARALLEL;
    v.view_height = -1;
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_ERR_BAD_VIEW);
    rv_mode m{};
    m.model = static_cast<rv_model>(5);
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_BAD_VALUE);
    v = good_view();
    EXPECT_EQ(rv_set_view(d.dev(), &v), RV_OK);
    expect_usable(d);
}

TEST(DriverMisuse, ReadingAFrameThatWasNeverRendered)
{
    vp_device d;
    std::vector<float> frame(4 * 8 * 8);
    EXPECT_EQ(rv_read_frame(d.dev(), frame.data(), frame.size()), RV_ERR_NO_FRAME);
    rv_frame_info info;
    EXPECT_EQ(rv_frame_info_get(d.dev(), &info), RV_ERR_NO_FRAME);
    expect_usable(d);
}

TEST(DriverMisuse, EveryStatusHasItsOwnText)
{
    std::set<std::string> texts;
    for (int s = RV_OK; s <= RV_ERR_NO_MEMORY; ++s) {
        texts.insert(rv_status_str(static_cast<rv_status>(s)));
    }
    EXPECT_EQ(texts.size(), static_cast<size_t>(RV_ERR_NO_MEMORY) + 1);
    EXPECT_STREQ(rv_status_str(static_cast<rv_status>(999)), "unknown status");
}

} // namespace
