// SPDX-License-Identifier: MIT
// Driver handles on the virtual platform (issue 14, defects 2 and 3): one handle per device,
// a second open refused without disturbing the first; rv_close and rv_vp_destroy safe in
// either order and twice; calls through a handle whose platform is gone fail, not crash.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using rv::test::vp_device;

const rv_volume_desc k_desc{8, 8, 8, RV_VOXEL_U8};

TEST(Handles, ASecondOpenIsBusyAndTheFirstHandleStillUploads)
{
    vp_device d;
    const std::vector<uint8_t> voxels(512, 7);
    rv_device* second = nullptr;
    EXPECT_EQ(rv_open(&second, rv_vp_hal(d.vp())), RV_ERR_BUSY);
    EXPECT_EQ(second, nullptr);
    rv_close(second); // NULL: nothing
    // Before the fix the second open reset the device, and closing either handle masked the
    // interrupt for both: this upload then timed out after 600 s of simulated time.
    const uint64_t t0 = rv_vp_time_ps(d.vp());
    EXPECT_EQ(rv_upload_volume(d.dev(), &k_desc, voxels.data(), voxels.size()), RV_OK);
    EXPECT_LT(rv_vp_time_ps(d.vp()) - t0, uint64_t{1000000000}) << "well under 1 ms";
}

TEST(Handles, DestroyBeforeCloseAndTwiceIsSafe)
{
    char error[256] = "";
    rv_vp* vp = rv_vp_create(nullptr, error, sizeof error);
    ASSERT_NE(vp, nullptr) << error;
    rv_device* dev = nullptr;
    ASSERT_EQ(rv_open(&dev, rv_vp_hal(vp)), RV_OK);
    rv_vp_destroy(vp);
    // The handle outlives its platform: its calls reach nothing.
    const std::vector<uint8_t> voxels(512, 7);
    EXPECT_EQ(rv_upload_volume(dev, &k_desc, voxels.data(), voxels.size()), RV_ERR_BUS);
    rv_close(dev); // crashed before the fix
    rv_close(dev);
    rv_vp_destroy(vp); // twice
    EXPECT_EQ(rv_vp_hal(vp), nullptr);
    EXPECT_EQ(rv_vp_time_ps(vp), 0u);
    rv_vp_stats stats;
    EXPECT_EQ(rv_vp_stats_get(vp, &stats), -1);
    EXPECT_EQ(rv_vp_transaction_counts(vp), nullptr);
    EXPECT_EQ(rv_vp_trace_write(vp, "/dev/null"), -1);
    rv_vp_trace_start(vp); // nothing
}

TEST(Handles, CloseThenDestroyAndUseAfterClose)
{
    vp_device d;
    rv_device* dev = d.dev();
    rv_close(dev);
    EXPECT_EQ(rv_render_start(dev), RV_ERR_BAD_HANDLE);
    // The device is free again: a new handle opens it and works.
    rv_device* again = nullptr;
    ASSERT_EQ(rv_open(&again, rv_vp_hal(d.vp())), RV_OK);
    const std::vector<uint8_t> voxels(512, 7);
    EXPECT_EQ(rv_upload_volume(again, &k_desc, voxels.data(), voxels.size()), RV_OK);
    rv_close(again);
    // vp_device's destructor closes `dev` a second time, then destroys: both safe.
}

// A SystemC process of the caller's own kernel that calls the platform's HAL would start the
// platform's scheduler inside the running one: refused with a bus error, and the platform
// works on afterwards.
SC_MODULE(hal_caller)
{
    const rv_hal* hal = nullptr;
    int result = 1;
    SC_CTOR(hal_caller)
    {
        SC_THREAD(run);
    }
    void run()
    {
        uint32_t id = 0;
        result = hal->read32(hal->ctx, RV_HOST_SCU_REGS_BASE + RV_SCU_ID, &id);
    }
};

TEST(Handles, ACallFromInsideASimulationIsRefused)
{
    vp_device d;
    sc_core::sc_simcontext* platform_kernel = sc_core::sc_curr_simcontext;
    // The caller's own kernel, with its own process (left allocated: SystemC 2.3 cannot tear
    // a simulated module tree down).
    auto* mine = new sc_core::sc_simcontext();
    sc_core::sc_curr_simcontext = mine;
    sc_core::sc_default_global_context = mine;
    auto* caller = new hal_caller("caller");
    caller->hal = rv_vp_hal(d.vp());
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    EXPECT_EQ(caller->result, RV_HAL_BUS_ERROR);
    sc_core::sc_curr_simcontext = platform_kernel;
    sc_core::sc_default_global_context = platform_kernel;
    const std::vector<uint8_t> voxels(512, 7);
    EXPECT_EQ(rv_upload_volume(d.dev(), &k_desc, voxels.data(), voxels.size()), RV_OK);
}

} // namespace
