// SPDX-License-Identifier: MIT
// A frame that ends early (issue 18; found by fuzz_driver): while the pipeline renders, the SCU
// may be reset (rv_open does) or a command may fail (stray data in the stream window). The ray
// generator then issues no further row, so a volume uploaded next, of other sides, is never read
// through the old frame's rays (they read banks the new volume freed: a null read in the model,
// a crash). Each case: the next frame is the one a fresh device renders.
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

rv_vp_config machine()
{
    return machine_of(32);
}

// Starts the big scene's frame and lets a few of its rows through the pipeline.
void start_long_frame(vp_device& d)
{
    load_scene(d.dev(), off_axis_scene(32, 32, 32, 96));
    check(rv_render_start(d.dev()), "start");
    ASSERT_EQ(rv_wait(d.dev(), 20), RV_ERR_TIMEOUT) << "20 us: the frame is still running";
}

void write_stray_data(vp_device& d)
{
    const rv_hal* hal = rv_vp_hal(d.vp());
    const uint8_t junk[16] = {1, 2, 3};
    // The window takes nothing while no upload runs: the SCU flags the error (a failed command).
    (void)hal->write_block(hal->ctx, RV_HOST_STREAM_BASE, junk, sizeof junk);
}

std::vector<float> on_a_fresh_device(const scene& s)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    return render_vp(d, s);
}

void expect_same_bits(const std::vector<float>& want, const std::vector<float>& got)
{
    ASSERT_EQ(want.size(), got.size());
    EXPECT_EQ(0, std::memcmp(want.data(), got.data(), want.size() * sizeof(float)))
        << "the frame differs from a fresh device's";
}

TEST(FrameAbort, AFailedCommandEndsTheFrameAndTheNextVolumeRendersRight)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    start_long_frame(d);
    write_stray_data(d);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_ERR_DEVICE) << "the frame ended with the error";
    const scene small = off_axis_scene(5, 21, 9, 24); // sides other than the running frame's
    expect_same_bits(on_a_fresh_device(small), render_vp(d, small));
}

TEST(FrameAbort, AResetEndsTheFrameAndTheNextVolumeRendersRight)
{
    const rv_vp_config c = machine();
    vp_device d(&c);
    start_long_frame(d);
    rv_close(d.dev()); // the handle goes; the frame would run on
    rv_device* again = nullptr;
    ASSERT_EQ(rv_open(&again, rv_vp_hal(d.vp())), RV_OK) << "rv_open resets the device";
    const scene small = off_axis_scene(7, 3, 30, 24);
    vp_device fresh_for_reference(&c);
    const std::vector<float> want = render_vp(fresh_for_reference, small);
    const std::vector<float> got = render_on(again, small);
    rv_close(again);
    expect_same_bits(want, got);
}

TEST(FrameAbort, AFrameStartedRightAfterAnAbortedOneRunsWhole)
{
    // The ray generator may not have wound the aborted frame down when the next START comes:
    // that START is taken, not dropped (the driver would wait for a frame that never starts).
    const rv_vp_config c = machine();
    vp_device d(&c);
    start_long_frame(d);
    write_stray_data(d);
    ASSERT_EQ(rv_wait(d.dev(), 0), RV_ERR_DEVICE) << "the error, at once";
    check(rv_render_start(d.dev()), "start again");
    check(rv_wait(d.dev(), 1000000), "wait");
    std::vector<float> got(4 * 96 * 96);
    check(rv_read_frame(d.dev(), got.data(), got.size()), "read");
    expect_same_bits(on_a_fresh_device(off_axis_scene(32, 32, 32, 96)), got);
}

} // namespace
