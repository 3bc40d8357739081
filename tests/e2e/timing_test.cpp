// SPDX-License-Identifier: MIT
// The timing model (s.4.4): the machine cycle follows the DRAM times and layout, one ray enters
// per cycle, and the pipeline drains in VMU 1 + LUT 1 + tree 9 + shading 1 = 12 cycles.
#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

scene small_block(rv_model model)
{
    scene s;
    s.desc = rv_volume_desc{8, 8, 8, RV_VOXEL_U8};
    s.voxels.assign(512, 200);
    s.lut = ramp_lut(256, 0.2f);
    s.view.projection = RV_PARALLEL;
    s.view.eye[0] = 4;
    s.view.eye[1] = 4;
    s.view.eye[2] = -10;
    s.view.center[0] = 4;
    s.view.center[1] = 4;
    s.view.center[2] = 4;
    s.view.up[1] = 1;
    s.view.view_height = 8;
    s.view.width = 10;
    s.view.height = 7;
    s.mode.model = model;
    return s;
}

constexpr uint64_t k_drain_cycles = 12;

TEST(Timing, DramTimesAndLayoutSetTheMachineCycle)
{
    struct cfg {
        uint32_t access_ps, page_ps;
        rv_dram_layout layout;
        rv_model model;
        uint64_t cycle_ps; // by hand
    };
    const cfg cases[] = {
        {160000, 80000, RV_LAYOUT_PAGE_PAIRS, RV_DISCRETE, 160000},
        {160000, 80000, RV_LAYOUT_PAGE_PAIRS, RV_CONTINUOUS, 480000},
        {100000, 30000, RV_LAYOUT_PAGE_PAIRS, RV_DISCRETE, 100000},
        {100000, 30000, RV_LAYOUT_PAGE_PAIRS, RV_CONTINUOUS, 260000}, // 2 x (100 + 30)
        {100000, 30000, RV_LAYOUT_RANDOM, RV_CONTINUOUS, 400000},     // 4 x 100
        {100000, 30000, RV_LAYOUT_PAGE_ROW, RV_CONTINUOUS, 190000},   // 100 + 3 x 30
        {70000, 45000, RV_LAYOUT_RANDOM, RV_DISCRETE, 70000},         // layout: continuous only
    };
    for (const cfg& c : cases) {
        scene s = small_block(c.model);
        vp_device d;
        const rv_timing t{c.access_ps, c.page_ps, c.layout};
        ASSERT_EQ(rv_set_timing(d.dev(), &t), RV_OK);
        rv_frame_info info{};
        render_vp(d, s, &info);
        EXPECT_EQ(info.machine_cycle_ps, c.cycle_ps) << c.access_ps << "/" << c.page_ps;
        EXPECT_EQ(info.rays, 70u);
        EXPECT_EQ(info.simulated_ns, (70 + k_drain_cycles) * c.cycle_ps / 1000);
        EXPECT_EQ(info.pipeline_fill_ns, k_drain_cycles * c.cycle_ps / 1000);
    }
}

TEST(Timing, EveryRayTakesACycleWhetherOrNotItMeetsTheVolume)
{
    scene s = small_block(RV_DISCRETE);
    s.view.eye[0] = s.view.center[0] = 500; // all rays miss
    vp_device d;
    rv_frame_info info{};
    render_vp(d, s, &info);
    EXPECT_EQ(info.samples, 0u);
    EXPECT_EQ(info.simulated_ns, (70 + k_drain_cycles) * 160);
}

TEST(Timing, BadTimingIsRefusedByTheDriverAndByTheDevice)
{
    vp_device d;
    for (const rv_timing t :
         {rv_timing{0, 80000, RV_LAYOUT_PAGE_PAIRS}, rv_timing{160000, 0, RV_LAYOUT_PAGE_PAIRS},
          rv_timing{RV_DRAM_TIME_MAX_PS + 1, 80000, RV_LAYOUT_PAGE_PAIRS},
          rv_timing{160000, 80000, static_cast<rv_dram_layout>(3)}}) {
        EXPECT_EQ(rv_set_timing(d.dev(), &t), RV_ERR_BAD_VALUE);
    }
    EXPECT_EQ(rv_set_timing(d.dev(), nullptr), RV_ERR_NULL);
    // Past the driver, straight into the register: the SCU refuses to render with it.
    scene s = small_block(RV_DISCRETE);
    const rv_hal* hal = rv_vp_hal(d.vp());
    ASSERT_EQ(hal->write32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_DRAM_PAGE_PS, 0), RV_HAL_OK);
    check(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), "upload");
    check(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), "lut");
    check(rv_set_view(d.dev(), &s.view), "view");
    rv_status st = rv_render_start(d.dev());
    if (st == RV_OK) st = rv_wait(d.dev(), 1000000);
    EXPECT_EQ(st, RV_ERR_DEVICE) << "the device's refusal, not the driver's RV_ERR_BAD_VALUE";
    EXPECT_EQ(rv_device_error(d.dev()), RV_SCU_ERR_BAD_TIMING);
    // And the device renders again once the timing is valid.
    const rv_timing good{160000, 80000, RV_LAYOUT_PAGE_PAIRS};
    ASSERT_EQ(rv_set_timing(d.dev(), &good), RV_OK);
    rv_frame_info info{};
    render_vp(d, s, &info);
    EXPECT_EQ(info.machine_cycle_ps, 160000u);
}

// The paper's table (s.4.4): 512^3 on all 512 nodes, 512^2 rays. The volume's content is cheap
// (constant), the machine is not: every ray crosses up to 512 slices of 512 nodes.
TEST(PaperTable, FrameTimesWithinOnePercentOfThePaper)
{
    scene s;
    s.desc = rv_volume_desc{512, 512, 512, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(512) * 512 * 512, 0);
    s.lut = ramp_lut(256, 0.1f);
    s.view.projection = RV_PERSPECTIVE;
    s.view.eye[0] = 256 + 1.2f * 512;
    s.view.eye[1] = 256 - 1.4f * 512;
    s.view.eye[2] = 256 + 0.6f * 512;
    s.view.center[0] = s.view.center[1] = s.view.center[2] = 256;
    s.view.up[2] = 1;
    s.view.fov_deg = 30;
    s.view.width = s.view.height = 512;
    vp_device d;
    const double rays = 512.0 * 512.0;
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        s.mode.model = model;
        rv_frame_info info{};
        render_vp(d, s, &info);
        const double expected_ns = rays * (model == RV_DISCRETE ? 160.0 : 480.0);
        EXPECT_EQ(info.rays, 512u * 512u);
        EXPECT_GT(info.samples, 50'000'000u) << "rays cross hundreds of slices";
        EXPECT_NEAR(static_cast<double>(info.simulated_ns), expected_ns, 0.01 * expected_ns)
            << (model == RV_DISCRETE ? "discrete (paper: 42 ms)" : "continuous (paper: 125 ms)");
    }
}

} // namespace
