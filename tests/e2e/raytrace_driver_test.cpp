// SPDX-License-Identifier: MIT
// Ray tracing's misuse (s.5): the driver refuses bad parameters and combinations, the device a
// cross-section with ray tracing, each with a clear status, and both stay usable. It needs the
// platform: the device's refusal and the render that follows.
#include <gtest/gtest.h>

#include <cmath>

#include "support/raytrace_scenes.h"
#include "support/vp_device.h"

namespace {

using namespace rv::test;

// Driver and device refuse what ray tracing cannot do, with a clear status, and stay usable.
TEST(RaytraceDriver, BadParametersAndCombinations)
{
    rv::test::vp_device d;
    const rv_raytrace good = fresnel(50);
    rv_raytrace bad = good;
    bad.delta = 0;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad.delta = NAN;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.max_bounces = 8;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.skip = 9;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.weighting = static_cast<rv_weighting>(2);
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = rv_raytrace{50, 3, 1, RV_WEIGHT_FIXED, 0.6f, 0.6f, RV_NORMALS_PARALLEL_RAYS, 1};
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE) << "shares sum above 1";
    EXPECT_EQ(rv_set_raytrace(d.dev(), nullptr), RV_ERR_NULL);
    bad = good;
    bad.normals = static_cast<rv_normals>(2);
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = good;
    bad.supersample = RV_RT_MAX_SUPERSAMPLE + 1;
    EXPECT_EQ(rv_set_raytrace(d.dev(), &bad), RV_ERR_BAD_VALUE) << "at most 4 x 4 rays a pixel";
    rv_mode m{};
    m.raytrace = 2;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_BAD_VALUE);
    m.raytrace = 1;
    m.model = RV_CONTINUOUS;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_UNSUPPORTED);
    m.model = RV_DISCRETE;
    m.depth_gradient_shading = 1;
    m.shading_ambient = 0.3f;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_ERR_UNSUPPORTED);
    // Ray tracing on but never parameterised: refused before the device is asked.
    // (Statuses, not render_vp's exception: a C++ throw after the SystemC kernel has switched
    // coroutines leaves ASan's stack bookkeeping stale, and it then reports false positives.)
    scene s = slab_scene(0, 1.5f);
    ASSERT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), RV_OK);
    ASSERT_EQ(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), RV_OK);
    ASSERT_EQ(rv_set_view(d.dev(), &s.view), RV_OK);
    ASSERT_EQ(rv_set_mode(d.dev(), &s.mode), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_RAYTRACE);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_NO_RAYTRACE) << "and again: nothing changed";
    // With a cross-section the device refuses the mode.
    ASSERT_EQ(rv_set_raytrace(d.dev(), &good), RV_OK);
    rv_section section{1, 0, {{32, 32, 32}, {1, 0, 0}}};
    ASSERT_EQ(rv_set_section(d.dev(), &section), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_UNSUPPORTED);
    // Everything else intact: without the section it renders.
    section.enabled = 0;
    ASSERT_EQ(rv_set_section(d.dev(), &section), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 0xFFFFFFFFu), RV_OK) << rv_device_error(d.dev());
}

// The SCU checks RT_OPTIONS itself (a driver of its own could write anything): an unknown bit
// or more than 4 rays a pixel side is RV_SCU_ERR_BAD_RAYTRACE at RENDER, and the device renders
// once the register holds a good value.
TEST(RaytraceDriver, TheDeviceRefusesBadOptions)
{
    rv::test::vp_device d;
    const rv_raytrace good = fresnel(50);
    scene s = slab_scene(0, 1.5f);
    ASSERT_EQ(rv_upload_volume(d.dev(), &s.desc, s.voxels.data(), s.voxels.size()), RV_OK);
    ASSERT_EQ(rv_load_lut(d.dev(), s.lut.data(), s.lut.size()), RV_OK);
    ASSERT_EQ(rv_set_view(d.dev(), &s.view), RV_OK);
    ASSERT_EQ(rv_set_mode(d.dev(), &s.mode), RV_OK);
    ASSERT_EQ(rv_set_raytrace(d.dev(), &good), RV_OK);
    const rv_hal* hal = rv_vp_hal(d.vp());
    auto write_options = [&](uint32_t v) {
        return hal->write32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_RT_OPTIONS, v);
    };
    for (uint32_t options : {1u << 3, 5u << RV_RT_SUPERSAMPLE_SHIFT, 1u << 31}) {
        SCOPED_TRACE(options);
        ASSERT_EQ(write_options(options), RV_HAL_OK);
        rv_status st = rv_render_start(d.dev());
        if (st == RV_OK) st = rv_wait(d.dev(), 0xFFFFFFFFu);
        EXPECT_EQ(st, RV_ERR_DEVICE);
        EXPECT_EQ(rv_device_error(d.dev()), RV_SCU_ERR_BAD_RAYTRACE);
    }
    ASSERT_EQ(write_options(RV_RT_OPTION_GRADIENT_NORMALS | (4u << RV_RT_SUPERSAMPLE_SHIFT)),
              RV_HAL_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 0xFFFFFFFFu), RV_OK) << rv_device_error(d.dev());
    rv_frame_info info{};
    ASSERT_EQ(rv_frame_info_get(d.dev(), &info), RV_OK);
    EXPECT_GE(info.rays, 16u * s.view.width * s.view.height) << "4 x 4 rays a pixel";
    // A row of more primary rays than the ray generator's row holds (width x k^2 > 8192): the
    // driver refuses before the device is asked, and the device refuses it too.
    rv_view wide = s.view;
    wide.width = 4096;
    wide.height = 1;
    ASSERT_EQ(rv_set_view(d.dev(), &wide), RV_OK);
    rv_raytrace two = good;
    two.supersample = 2;
    ASSERT_EQ(rv_set_raytrace(d.dev(), &two), RV_OK);
    EXPECT_EQ(rv_render_start(d.dev()), RV_ERR_BAD_VALUE) << "4096 x 4 primary rays a row";
    ASSERT_EQ(rv_set_raytrace(d.dev(), &good), RV_OK);
    ASSERT_EQ(write_options(2u << RV_RT_SUPERSAMPLE_SHIFT), RV_HAL_OK); // past the driver
    rv_status st = rv_render_start(d.dev());
    if (st == RV_OK) st = rv_wait(d.dev(), 0xFFFFFFFFu);
    EXPECT_EQ(st, RV_ERR_DEVICE);
    EXPECT_EQ(rv_device_error(d.dev()), RV_SCU_ERR_BAD_RAYTRACE);
    wide.width = 2048; // 2048 x 4 = 8192: the widest row
    ASSERT_EQ(rv_set_view(d.dev(), &wide), RV_OK);
    ASSERT_EQ(rv_set_raytrace(d.dev(), &two), RV_OK);
    ASSERT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 0xFFFFFFFFu), RV_OK) << rv_device_error(d.dev());
}

} // namespace
