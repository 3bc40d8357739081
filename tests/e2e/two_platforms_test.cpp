// SPDX-License-Identifier: MIT
// Two virtual platforms in one process: each call runs in its own platform's SystemC context,
// so creating, using and destroying one leaves the other's uploads, frames and simulated clock
// as they would be alone.
#include <cstdint>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using rv::test::vp_device;

rv::test::scene small_scene()
{
    rv::test::scene s;
    s.desc = rv_volume_desc{16, 12, 10, RV_VOXEL_U8};
    s.voxels = rv::test::smooth_volume(16, 12, 10, 1);
    s.lut = rv::test::ramp_lut(RV_LUT_ENTRIES_8BIT, 0.3f);
    s.view.projection = RV_PARALLEL;
    const float eye[3] = {8, 6, -30}, center[3] = {8, 6, 5}, up[3] = {0, 1, 0};
    rv::test::aim(s.view, eye, center, up);
    s.view.view_height = 14.0f;
    s.view.width = 12;
    s.view.height = 10;
    s.mode.model = RV_CONTINUOUS;
    return s;
}

// One upload's simulated time on `d`.
uint64_t upload_ps(vp_device& d, const rv::test::scene& s)
{
    const uint64_t t0 = rv_vp_time_ps(d.vp());
    EXPECT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), RV_OK);
    return rv_vp_time_ps(d.vp()) - t0;
}

TEST(TwoPlatforms, ASecondPlatformLeavesTheFirstAsItWasAlone)
{
    const rv::test::scene s = small_scene();
    vp_device a;
    const uint64_t alone = upload_ps(a, s);
    ASSERT_GT(alone, 0u);
    const std::vector<float> want = rv::test::render_vp(a, s);
    {
        vp_device b;
        EXPECT_EQ(upload_ps(b, s), alone) << "the second platform as the first";
        EXPECT_EQ(rv::test::render_vp(b, s), want);
        // The first platform while the second lives, then the second again.
        EXPECT_EQ(upload_ps(a, s), alone);
        EXPECT_EQ(rv::test::render_vp(a, s), want);
        EXPECT_EQ(rv::test::render_vp(b, s), want);
    }
    // After the second is gone.
    const uint64_t before = rv_vp_time_ps(a.vp());
    EXPECT_EQ(upload_ps(a, s), alone) << "no timeout, no jump of the clock";
    EXPECT_LT(rv_vp_time_ps(a.vp()) - before, 1000 * alone);
    EXPECT_EQ(rv::test::render_vp(a, s), want);
}

TEST(TwoPlatforms, InterleavedCallsKeepEachPlatformsClock)
{
    const rv::test::scene s = small_scene();
    auto a = std::make_unique<vp_device>();
    auto b = std::make_unique<vp_device>();
    const uint64_t one = upload_ps(*a, s);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(upload_ps(*b, s), one) << "round " << i;
        EXPECT_EQ(upload_ps(*a, s), one) << "round " << i;
    }
    // Each clock counts only its own platform's work: 4 uploads and 3.
    EXPECT_EQ(rv_vp_time_ps(b->vp()), rv_vp_time_ps(a->vp()) - one);
    a.reset(); // the first destroyed before the second
    EXPECT_EQ(upload_ps(*b, s), one);
}

} // namespace
