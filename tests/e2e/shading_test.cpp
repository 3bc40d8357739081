// SPDX-License-Identifier: MIT
// Depth-gradient shading (docs/design.md): the normal from the depth image, the diffuse factor,
// background pixels untouched, and the switch.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

// A slab whose value rises smoothly with z (iso-surfaces z = const), seen in parallel projection
// along a direction tilted by theta from +z about y. With theta < 45 degrees z is the principal
// axis, every ray samples the same z positions, so the depth image is an exact plane z = const
// and the factor must be ambient + diffuse cos(theta) up to float rounding.
scene tilted_view_of_slab(double theta_deg)
{
    const uint32_t nx = 64, ny = 64, nz = 32;
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, RV_VOXEL_U8};
    s.voxels.resize(nx * ny * nz);
    for (uint32_t z = 0; z < nz; ++z) {
        const double v = std::clamp(128 + 12.0 * (z + 0.5 - 16), 0.0, 255.0);
        for (uint32_t i = 0; i < nx * ny; ++i)
            s.voxels[i + nx * ny * z] = static_cast<uint8_t>(std::lround(v));
    }
    s.lut.resize(256);
    for (int i = 0; i < 256; ++i) {
        const float f = i / 255.0f;
        s.lut[i] = rv_lut_entry{1.0f, 1.0f, 1.0f, 0.5f * f * f, 1.0f};
    }
    const double t = theta_deg * 3.14159265358979323846 / 180.0;
    s.view.projection = RV_PARALLEL;
    s.view.center[0] = 32;
    s.view.center[1] = 32;
    s.view.center[2] = 16;
    s.view.eye[0] = static_cast<float>(32 - 40 * std::sin(t));
    s.view.eye[1] = 32;
    s.view.eye[2] = static_cast<float>(16 - 40 * std::cos(t));
    s.view.up[1] = 1;
    s.view.view_height = 16; // every ray enters and leaves through the z faces
    s.view.width = s.view.height = 16;
    s.mode.model = RV_CONTINUOUS;
    s.mode.shading_ambient = 0.3f;
    s.mode.shading_diffuse = 0.7f;
    return s;
}

TEST(DepthGradientShading, TiltedPlaneGetsTheLambertFactor)
{
    for (double theta : {0.0, 20.0, 40.0}) {
        scene s = tilted_view_of_slab(theta);
        vp_device d1;
        const std::vector<float> plain = render_vp(d1, s);
        s.mode.depth_gradient_shading = 1;
        vp_device d2;
        const std::vector<float> shaded = render_vp(d2, s);
        // The background is black, so the ratio of the two images is the shading factor.
        const double expected = 0.3 + 0.7 * std::cos(theta * 3.14159265358979323846 / 180.0);
        double worst = 0;
        for (size_t p = 0; p < plain.size() / 4; ++p) {
            ASSERT_GT(plain[4 * p + 3], 0.9f);
            worst = std::max(worst, std::fabs(shaded[4 * p] / plain[4 * p] - expected));
        }
        // Worst case: the float depth channel (<= 32 leaves, relative error <= 42 u = 2.5e-6 of
        // t ~ 60) is off by <= 1.5e-4 voxel; over the two-pixel baseline that tilts the normal by
        // <= 7.5e-5 rad and moves the factor by <= 0.7 x 7.5e-5. Observed: ~1e-6.
        EXPECT_LE(worst, 1e-4) << "theta " << theta;
    }
}

TEST(DepthGradientShading, FullAmbientIsTheUnshadedImageAndTheBackgroundIsUntouched)
{
    scene s;
    s.desc = rv_volume_desc{24, 20, 28, RV_VOXEL_U8};
    s.voxels = smooth_volume(24, 20, 28, 1);
    s.lut = ramp_lut(256, 0.3f);
    for (int i = 0; i < 120; ++i) s.lut[i].opacity = 0; // clear regions: background pixels
    s.view.projection = RV_PERSPECTIVE;
    s.view.eye[0] = 70;
    s.view.eye[1] = -30;
    s.view.eye[2] = 40;
    s.view.center[0] = 12;
    s.view.center[1] = 10;
    s.view.center[2] = 14;
    s.view.up[2] = 1;
    s.view.fov_deg = 40;
    s.view.width = 40;
    s.view.height = 36;
    s.view.background[0] = 0.2f;
    s.view.background[1] = 0.3f;
    s.view.background[2] = 0.4f;
    s.mode.model = RV_CONTINUOUS;
    vp_device d1;
    const std::vector<float> off = render_vp(d1, s);
    s.mode.depth_gradient_shading = 1;
    s.mode.shading_ambient = 1.0f;
    s.mode.shading_diffuse = 0.0f;
    vp_device d2;
    EXPECT_EQ(render_vp(d2, s), off) << "factor 1 everywhere";
    s.mode.shading_ambient = 0.1f;
    s.mode.shading_diffuse = 0.5f;
    vp_device d3;
    const std::vector<float> on = render_vp(d3, s);
    size_t background = 0, shaded = 0;
    for (size_t p = 0; p < on.size() / 4; ++p) {
        if (off[4 * p + 3] < 1.0f / 256) {
            ++background;
            for (int c = 0; c < 4; ++c) EXPECT_EQ(on[4 * p + c], off[4 * p + c]) << p;
        } else {
            shaded += on[4 * p] != off[4 * p];
            EXPECT_EQ(on[4 * p + 3], off[4 * p + 3]) << "shading keeps the opacity";
        }
    }
    EXPECT_GT(background, 0u);
    EXPECT_GT(shaded, 0u);
}

TEST(DriverMisuse, ShadingTermsMustBeFiniteAndNonNegative)
{
    vp_device d;
    rv_mode mode{};
    mode.depth_gradient_shading = 1;
    mode.shading_ambient = -0.1f;
    mode.shading_diffuse = 0.5f;
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BAD_VALUE);
    mode.shading_ambient = 0.1f;
    mode.shading_diffuse = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_ERR_BAD_VALUE);
    mode.shading_diffuse = 0.5f;
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_OK);
    mode.depth_gradient_shading = 0; // the terms are not used and not checked
    mode.shading_ambient = -1.0f;
    EXPECT_EQ(rv_set_mode(d.dev(), &mode), RV_OK);
}

} // namespace
