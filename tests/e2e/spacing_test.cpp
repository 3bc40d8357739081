// SPDX-License-Identifier: MIT
// Voxel spacing: world coordinates are index x spacing; rays travel in index space.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

std::vector<float> render_with_spacing(scene& s, const float spacing[3])
{
    vp_device d;
    check(rv_set_spacing(d.dev(), spacing), "spacing");
    return render_vp(d, s);
}

TEST(Spacing, ThickSlicesCoverTheSameWorldExtent)
{
    // 8 x 8 x 4 voxels of 1 x 1 x 2 and 8 x 8 x 8 voxels of 1 x 1 x 1: the same 8 x 8 x 8 box.
    auto make = [](uint32_t nz) {
        scene s;
        s.desc = rv_volume_desc{8, 8, nz, RV_VOXEL_U8};
        s.voxels.assign(64 * nz, 200);
        s.lut = ramp_lut(256, 0.2f);
        s.view.projection = RV_PARALLEL;
        s.view.eye[0] = -10;
        s.view.eye[1] = 4;
        s.view.eye[2] = 4;
        s.view.center[0] = 4;
        s.view.center[1] = 4;
        s.view.center[2] = 4;
        s.view.up[2] = 1;
        s.view.view_height = 12;
        s.view.width = s.view.height = 24;
        return s;
    };
    scene thick = make(4), thin = make(8);
    const float two[3] = {1, 1, 2}, one[3] = {1, 1, 1};
    const std::vector<float> a = render_with_spacing(thick, two);
    const std::vector<float> b = render_with_spacing(thin, one);
    size_t covered = 0;
    for (size_t p = 0; p < a.size() / 4; ++p) {
        EXPECT_EQ(a[4 * p + 3] > 0, b[4 * p + 3] > 0) << "pixel " << p;
        covered += a[4 * p + 3] > 0;
        // Along x both have 8 samples of the same voxel value: the same pixel.
        EXPECT_EQ(a[4 * p + 3], b[4 * p + 3]) << "pixel " << p;
    }
    EXPECT_EQ(covered, 16u * 16u) << "the 8 x 8 face is 16 x 16 pixels";
}

TEST(Spacing, AnisotropicVolumesMatchThePlainRendererInEveryMode)
{
    for (int shaded : {0, 1}) {
        for (rv_projection proj : {RV_PARALLEL, RV_PERSPECTIVE}) {
            scene s;
            s.desc = rv_volume_desc{30, 24, 12, RV_VOXEL_U8};
            s.voxels = smooth_volume(30, 24, 12, 1);
            s.lut = ramp_lut(256, 0.2f);
            s.view.projection = proj;
            const float spacing[3] = {0.75f, 0.9f, 2.5f}; // a CT: fine pixels, thick slices
            s.view.eye[0] = 60;
            s.view.eye[1] = -30;
            s.view.eye[2] = 40;
            s.view.center[0] = 11;
            s.view.center[1] = 11;
            s.view.center[2] = 15;
            s.view.up[2] = 1;
            s.view.fov_deg = 40;
            s.view.view_height = 40;
            s.view.width = 33;
            s.view.height = 29;
            s.mode.model = RV_CONTINUOUS;
            s.mode.depth_gradient_shading = shaded;
            s.mode.shading_ambient = 0.3f;
            s.mode.shading_diffuse = 0.7f;
            s.mode.opacity_correction = 1;
            const std::vector<float> vp = render_with_spacing(s, spacing);
            const rv::plain::volume_view v{{30, 24, 12}, 1, s.voxels.data()};
            const rv::plain::frame plain =
                rv::plain::render(v, rv::plain::hardware_table(s.lut.data(), s.lut.size()),
                                  rv::plain::settings_from(s.view, s.mode, spacing));
            EXPECT_EQ(vp, plain.rgba) << "shaded " << shaded << " projection " << proj;
        }
    }
}

TEST(DriverMisuse, SpacingMustBeFiniteAndPositive)
{
    vp_device d;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const auto& sp : {std::array<float, 3>{0, 1, 1}, std::array<float, 3>{1, -2, 1},
                           std::array<float, 3>{1, 1, nan}}) {
        EXPECT_EQ(rv_set_spacing(d.dev(), sp.data()), RV_ERR_BAD_VALUE);
    }
    EXPECT_EQ(rv_set_spacing(d.dev(), nullptr), RV_ERR_NULL);
    const float ok[3] = {0.5f, 0.5f, 3};
    EXPECT_EQ(rv_set_spacing(d.dev(), ok), RV_OK);
}

} // namespace
