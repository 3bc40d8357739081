// SPDX-License-Identifier: MIT
// First frames through the whole pipeline: ray generator -> VMU nodes -> LUT -> VCP tree ->
// shading unit -> frame buffer, read back by the driver.
#include <cmath>

#include <gtest/gtest.h>

#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

// An n^3 block of value 200, LUT entry 200 = colour (1, 0.5, 0.25) at opacity 0.1.
void load_block(vp_device& d, uint32_t n)
{
    std::vector<uint8_t> v(static_cast<size_t>(n) * n * n, 200);
    const rv_volume_desc desc{n, n, n, RV_VOXEL_U8};
    ASSERT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    std::vector<rv_lut_entry> lut(256, rv_lut_entry{0, 0, 0, 0, 1});
    lut[200] = rv_lut_entry{1.0f, 0.5f, 0.25f, 0.1f, 1.0f};
    ASSERT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_OK);
}

rv_view axis_view(uint32_t n, uint32_t pixels)
{
    rv_view v{};
    v.projection = RV_PARALLEL;
    v.eye[0] = n / 2.0f;
    v.eye[1] = n / 2.0f;
    v.eye[2] = -10.0f;
    v.center[0] = n / 2.0f;
    v.center[1] = n / 2.0f;
    v.center[2] = n / 2.0f;
    v.up[1] = 1.0f;
    v.view_height = static_cast<float>(n);
    v.width = v.height = pixels;
    v.background[2] = 0.5f;
    return v;
}

TEST(Render, HomogeneousBlockAlongAnAxisGivesTheClosedForm)
{
    vp_device d;
    const uint32_t n = 8;
    load_block(d, n);
    rv_view view = axis_view(n, n);
    ASSERT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    ASSERT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    std::vector<float> frame(4 * n * n);
    ASSERT_EQ(rv_read_frame(d.dev(), frame.data(), frame.size()), RV_OK);
    // L = 8 samples of alpha 0.9: opacity 1 - 0.9^8; P = c (1 - 0.9^8).
    const double coverage = 1.0 - std::pow(0.9, 8);
    const double bound = 1e-6; // float compositing of 8 leaves
    for (uint32_t p = 0; p < n * n; ++p) {
        EXPECT_NEAR(frame[4 * p + 0], 1.0 * coverage, bound) << "pixel " << p;
        EXPECT_NEAR(frame[4 * p + 1], 0.5 * coverage, bound) << "pixel " << p;
        EXPECT_NEAR(frame[4 * p + 2], 0.25 * coverage + 0.5 * (1 - coverage), bound);
        EXPECT_NEAR(frame[4 * p + 3], coverage, bound) << "pixel " << p;
    }
    rv_frame_info info;
    ASSERT_EQ(rv_frame_info_get(d.dev(), &info), RV_OK);
    EXPECT_EQ(info.rays, n * n);
    EXPECT_EQ(info.width, n);
    EXPECT_EQ(info.height, n);
    EXPECT_EQ(info.samples, static_cast<uint64_t>(n) * n * n);
    // One ray per 160 ns machine cycle, then the pipeline drains: VMU read 1 + LUT 1 + tree 9
    // levels + shading 1 = 12 cycles after the last ray entered.
    EXPECT_EQ(info.machine_cycle_ps, 160000u);
    EXPECT_EQ(info.pipeline_fill_ns, 12u * 160u);
    EXPECT_EQ(info.simulated_ns, n * n * 160u + 12u * 160u);
    EXPECT_GT(info.parameter_load_ns, 0u) << "the SCU writes the units' registers first";
}

// The pipeline moves rays, not voxels: each stage hands on one transaction per image row, and
// the recorded sequence of a row is raygen -> vmu_beam -> lut -> vcp -> shading -> frame.
TEST(RenderTrace, OneLinkTransactionPerRowAndStage)
{
    vp_device d;
    const uint32_t n = 8, width = 6, height = 5;
    load_block(d, n);
    rv_view view = axis_view(n, width);
    view.height = height;
    ASSERT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    const auto before = d.machine().transaction_counts();
    rv_vp_trace_start(d.vp());
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    ASSERT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    auto after = d.machine().transaction_counts();
    const uint64_t beam_before = before.count("vmu_beam") ? before.at("vmu_beam") : 0;
    EXPECT_EQ(after["vmu_beam"] - beam_before, height + 1)
        << "one beam read per row, and the SCU's write of the beam's mode registers";
    std::vector<std::string> links;
    for (const rv::trace_event& e : d.recorder().events()) {
        if (e.initiator == "raygen" || e.initiator == "vmu_beam" || e.initiator == "lut" ||
            e.initiator == "vcp" || e.initiator == "shading") {
            links.push_back(e.initiator + "->" + e.target + " " + std::to_string(e.length));
        }
    }
    std::vector<std::string> expected;
    for (uint32_t row = 0; row < height; ++row) {
        for (const char* l : {"raygen->vmu_beam", "vmu_beam->lut", "lut->vcp", "vcp->shading"}) {
            expected.push_back(std::string(l) + " " + std::to_string(width)); // rays per batch
        }
        expected.push_back("shading->frame " + std::to_string(width * 16)); // RGBA float row
    }
    EXPECT_EQ(links, expected);
}

TEST(Render, RaysMissingTheVolumeGiveTheBackground)
{
    vp_device d;
    load_block(d, 4);
    rv_view view = axis_view(4, 4);
    view.eye[0] = view.center[0] = 100.0f; // looking past the volume
    ASSERT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    ASSERT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    std::vector<float> frame(4 * 16);
    ASSERT_EQ(rv_read_frame(d.dev(), frame.data(), frame.size()), RV_OK);
    for (int p = 0; p < 16; ++p) {
        EXPECT_EQ(frame[4 * p + 0], 0.0f);
        EXPECT_EQ(frame[4 * p + 2], 0.5f);
        EXPECT_EQ(frame[4 * p + 3], 0.0f);
    }
}

TEST(DriverMisuse, CommandsWhileARenderIsRunningAreBusy)
{
    vp_device d;
    load_block(d, 8);
    rv_view view = axis_view(8, 64);
    ASSERT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    std::vector<uint8_t> v(8, 1);
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    auto lut = rv::test::grey_lut(256);
    rv_mode mode{};
    std::vector<float> frame(4 * 64 * 64);
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_ERR_BUSY);
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_ERR_BUSY);
    EXPECT_EQ(rv_set_view(d.dev(), &view), RV_ERR_BUSY);
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BUSY);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_BUSY);
    EXPECT_EQ(rv_read_frame(d.dev(), frame.data(), frame.size()), RV_ERR_BUSY);
    // 4096 rays x 160 ns = 655 us: a 100 us wait times out and the render goes on.
    EXPECT_EQ(rv_wait(d.dev(), 100), RV_ERR_TIMEOUT);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    EXPECT_EQ(rv_read_frame(d.dev(), frame.data(), frame.size()), RV_OK);
    EXPECT_GT(frame[3], 0.5f);
    EXPECT_EQ(rv_read_frame(d.dev(), frame.data(), 16), RV_ERR_BAD_SIZE);
    // The frame's figures are the finished frame's; while the next frame runs they are busy,
    // as its pixels are, not the last frame's figures.
    rv_frame_info info{};
    EXPECT_EQ(rv_frame_info_get(d.dev(), &info), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_frame_info_get(d.dev(), &info), RV_ERR_BUSY);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    EXPECT_EQ(rv_frame_info_get(d.dev(), &info), RV_OK);
    // And the device takes the next volume.
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, v.data(), v.size()), RV_OK);
    EXPECT_EQ(d.debug_read(RV_VMU_NODE_BASE(1) + RV_VMU_BANK_X_OFFSET, 4),
              std::vector<uint8_t>(4, 1));
}

} // namespace
