// SPDX-License-Identifier: MIT
// The transactions of a 2 x 2 render of a 2 x 2 x 2 volume with depth-gradient shading, from
// RENDER to the host's frame read-back, against the sequence documented in docs/tracing.md
// ("The 2 x 2 render, transaction by transaction"): the SCU's parameter bursts to each unit, the
// rows on every pipeline link, the frame writes and the read-back.
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/golden_block.h"
#include "support/vp_device.h"

namespace {

using rv::test::vp_device;

// The scene of the docs: voxels 0, 40, ..., 255; the grey LUT (opacity = value / 255); a
// parallel view along +z from (1, 1, -4), 2 world units high, onto 2 x 2 pixels; discrete model,
// shading on (ambient 0.3, diffuse 0.7). Upload, LUT and view are loaded before recording.
std::vector<std::string> record_render_2x2(vp_device& d, std::vector<float>* frame = nullptr)
{
    const rv_volume_desc desc{2, 2, 2, RV_VOXEL_U8};
    const uint8_t voxels[8] = {0, 40, 80, 120, 160, 200, 240, 255};
    EXPECT_EQ(rv_upload_volume(d.dev(), &desc, voxels, sizeof voxels), RV_OK);
    const std::vector<rv_lut_entry> lut = rv::test::grey_lut(256);
    EXPECT_EQ(rv_load_lut(d.dev(), lut.data(), lut.size()), RV_OK);
    rv_view view{};
    view.projection = RV_PARALLEL;
    const float eye[3] = {1, 1, -4}, center[3] = {1, 1, 1}, up[3] = {0, 1, 0};
    for (int i = 0; i < 3; ++i) {
        view.eye[i] = eye[i];
        view.center[i] = center[i];
        view.up[i] = up[i];
    }
    view.view_height = 2.0f;
    view.width = view.height = 2;
    EXPECT_EQ(rv_set_view(d.dev(), &view), RV_OK);
    rv_mode mode{};
    mode.depth_gradient_shading = 1;
    mode.shading_ambient = 0.3f;
    mode.shading_diffuse = 0.7f;
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_OK);
    rv_vp_trace_start(d.vp());
    EXPECT_EQ(rv_render_start(d.dev()), RV_OK);
    EXPECT_EQ(rv_wait(d.dev(), 1000000), RV_OK);
    std::vector<float> pixels(16);
    EXPECT_EQ(rv_read_frame(d.dev(), pixels.data(), pixels.size()), RV_OK);
    if (frame != nullptr) *frame = pixels;
    return rv::test::trace_lines(d.recorder().events());
}

TEST(RenderTrace, MatchesTheSequenceInTheDocs)
{
    vp_device d;
    rv::test::expect_golden(record_render_2x2(d), "render-2x2");
}

TEST(RenderTrace, IsTheSameOnEveryRun)
{
    vp_device a;
    const auto first = record_render_2x2(a);
    vp_device b;
    EXPECT_EQ(record_render_2x2(b), first);
}

TEST(RenderTrace, EveryUnitTakesPart)
{
    vp_device d;
    record_render_2x2(d);
    std::set<std::string> targets;
    for (const rv::trace_event& e : d.recorder().events()) targets.insert(e.target);
    EXPECT_EQ(targets, (std::set<std::string>{"scu", "raygen", "vmu_beam", "lut", "vcp", "shading",
                                              "frame"}));
}

TEST(RenderTrace, TheFrameIsThePictureOfTheScene)
{
    // Pixel (c, w)'s ray crosses voxel (1 - c, 1 - w) of both z-slices (the view's right is -x,
    // eq::camera_ray): values a (z = 0) then b (z = 1), transparencies 1 - a / 255, 1 - b / 255,
    // grey colour c = value / 255, black background. eq. (1): K = c_a o_a + (1 - o_a) c_b o_b
    // with o = 1 - alpha; 1 - A = 1 - (1 - o_a)(1 - o_b). Shading scales K by a factor of at
    // most ambient + diffuse = 1 and leaves the opacity alone: the test checks the opacity, and
    // that the grey K stays within [0, 1 - A].
    vp_device d;
    std::vector<float> frame;
    record_render_2x2(d, &frame);
    const int at[2][2] = {{3, 2}, {1, 0}}; // [w][c]: voxel (1 - c, 1 - w), index x + 2y
    const uint8_t voxels[8] = {0, 40, 80, 120, 160, 200, 240, 255};
    for (int w = 0; w < 2; ++w) {
        for (int c = 0; c < 2; ++c) {
            const int i = at[w][c];
            const double oa = voxels[i] / 255.0, ob = voxels[i + 4] / 255.0;
            const float* p = &frame[4 * (c + 2 * w)];
            EXPECT_NEAR(p[3], 1.0 - (1.0 - oa) * (1.0 - ob), 1e-6) << "pixel " << c << "," << w;
            EXPECT_GE(p[0], 0.0f);
            EXPECT_LE(p[0], p[3] + 1e-6f);
        }
    }
}

} // namespace
