// SPDX-License-Identifier: MIT
// Gradient (Phong) shading, the what-if unit (docs/design.md, "Gradient shading"): the virtual
// platform against the plain renderer bit for bit; the extra reads' cycles (every ray that
// samples takes 7 cycles); the Lambert factor on a known gradient; the error against the
// reference that shades the same way, on a non-cubic volume with a side light too; the driver's
// refusals.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "common/shading.h"
#include "reference/reference_renderer.h"
#include "support/render_support.h"

namespace {

using namespace rv::test;

// A soft ball (value falling from the centre) in a box of these sides, a LUT that makes its
// outer values translucent and its core nearly opaque, seen in perspective from off the axes.
scene ball(uint32_t nx, uint32_t ny, uint32_t nz)
{
    scene s;
    s.desc = rv_volume_desc{nx, ny, nz, RV_VOXEL_U8};
    s.voxels = volume_of(nx, ny, nz, 1, [&](uint32_t x, uint32_t y, uint32_t z) {
        const double dx = (x + 0.5) / nx - 0.5, dy = (y + 0.5) / ny - 0.5,
                     dz = (z + 0.5) / nz - 0.5;
        return std::clamp(1.0 - 2.2 * std::sqrt(dx * dx + dy * dy + dz * dz), 0.0, 1.0);
    });
    s.lut.assign(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 100; i < 256; ++i) {
        const float f = (i - 100) / 155.0f;
        s.lut[i] = rv_lut_entry{0.9f, 0.8f - 0.3f * f, 0.6f, 0.05f + 0.9f * f * f, 1};
    }
    const float eye[3] = {2.6f * nx, -1.4f * ny, 1.8f * nz};
    const float center[3] = {0.5f * nx, 0.5f * ny, 0.5f * nz};
    const float up[3] = {0, 0, 1};
    aim(s.view, eye, center, up);
    s.view.projection = RV_PERSPECTIVE;
    s.view.fov_deg = 30;
    s.view.width = s.view.height = 48;
    s.mode = RV_MODE_INIT;
    s.mode.model = RV_CONTINUOUS;
    s.mode.gradient_shading = 1;
    s.mode.shading_ambient = 0.2f;
    s.mode.shading_diffuse = 0.7f;
    s.mode.shading_specular = 0.3f;
    return s;
}

std::vector<float> vp_of(const scene& s, const float* spacing = nullptr,
                         rv_frame_info* info = nullptr)
{
    vp_device d;
    if (spacing != nullptr) check(rv_set_spacing(d.dev(), spacing), "spacing");
    return render_vp(d, s, info);
}

TEST(GradientShading, TheVirtualPlatformIsThePlainRendererBitForBit)
{
    const float spacing[3] = {0.8f, 1.0f, 1.5f};
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        for (bool side_light : {false, true}) {
            scene s = ball(28, 24, 20);
            s.mode.model = model;
            s.mode.opacity_correction = model == RV_CONTINUOUS;
            if (side_light) {
                s.mode.light[0] = 1.0f;
                s.mode.light[1] = -2.0f;
                s.mode.light[2] = 0.5f;
            }
            const rv::plain::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
            const rv::plain::frame p =
                rv::plain::render(v, rv::plain::hardware_table(s.lut.data(), s.lut.size()),
                                  rv::plain::settings_from(s.view, s.mode, spacing));
            EXPECT_EQ(vp_of(s, spacing), p.rgba)
                << "model " << model << ", side light " << side_light;
        }
    }
}

// Node k serves its own sample's reads, the four in-slice neighbours' (the gradient's u and v
// differences) and one read each for the samples of nodes k - 1 and k + 1 (their axis
// differences): 4 + 16 + 4 + 4 = 28 reads at 4 a cycle continuous, 1 + 4 + 1 + 1 = 7 at 1 a
// cycle discrete. So every ray that samples takes 7 cycles, one that misses 1.
TEST(GradientShading, EveryRayThatSamplesTakesSevenCycles)
{
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        scene s = ball(24, 24, 16);
        s.mode.model = model;
        s.view.projection = RV_PARALLEL;
        const float eye[3] = {12, 12, 60}, center[3] = {12, 12, 8}, up[3] = {0, 1, 0};
        aim(s.view, eye, center, up);
        s.view.view_height = 20; // inside the volume's 24 x 24 face: every ray crosses it
        s.view.width = s.view.height = 16;
        rv_frame_info on{};
        vp_of(s, nullptr, &on);
        EXPECT_EQ(on.stall_cycles, 6u * on.rays) << "model " << model;
        s.mode.gradient_shading = 0;
        rv_frame_info off{};
        vp_of(s, nullptr, &off);
        EXPECT_EQ(off.stall_cycles, 0u);
        EXPECT_EQ(on.simulated_ns - off.simulated_ns,
                  static_cast<uint64_t>(std::llround(6.0 * on.rays * on.machine_cycle_ps / 1e3)))
            << "the stalls are the frame's extra time";
    }
}

TEST(GradientShading, FullAmbientIsTheUnshadedImage)
{
    scene s = ball(24, 20, 22);
    s.mode.shading_ambient = 1.0f;
    s.mode.shading_diffuse = 0.0f;
    s.mode.shading_specular = 0.0f;
    const std::vector<float> shaded = vp_of(s);
    s.mode.gradient_shading = 0;
    EXPECT_EQ(shaded, vp_of(s)) << "K x 1 + 0 is K: the unshaded leaves, bit for bit";
}

// A slab whose value rises linearly with z: the gradient is exactly along z (constant in x and
// y, the edge values repeated), so with the light at theta from z every sample's colour is
// multiplied by ambient + diffuse cos(theta) and so is the pixel (black background).
TEST(GradientShading, AKnownGradientGetsTheLambertFactor)
{
    const uint32_t n = 32;
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels = volume_of(n, n, n, 1, [](uint32_t, uint32_t, uint32_t z) { return z / 31.0; });
    s.lut = ramp_lut(256, 0.2f);
    const float eye[3] = {16, 16, 90}, center[3] = {16, 16, 16}, up[3] = {0, 1, 0};
    aim(s.view, eye, center, up);
    s.view.projection = RV_PARALLEL;
    s.view.view_height = 24;
    s.view.width = s.view.height = 12;
    s.mode = RV_MODE_INIT;
    s.mode.model = RV_CONTINUOUS;
    const std::vector<float> plain_image = vp_of(s);
    s.mode.gradient_shading = 1;
    s.mode.shading_ambient = 0.15f;
    s.mode.shading_diffuse = 0.8f;
    s.mode.shading_specular = 0.0f;
    const double theta = 50 * M_PI / 180;
    s.mode.light[0] = static_cast<float>(std::sin(theta));
    s.mode.light[2] = static_cast<float>(std::cos(theta));
    const std::vector<float> lit = vp_of(s);
    const double factor = 0.15 + 0.8 * std::cos(theta);
    for (size_t p = 0; p < lit.size() / 4; ++p) {
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(lit[4 * p + c], factor * plain_image[4 * p + c], 2e-6) << p;
        ASSERT_EQ(lit[4 * p + 3], plain_image[4 * p + 3]) << "the opacity is unchanged";
    }
}

double rmse(const std::vector<float>& a, const std::vector<float>& b)
{
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(sum / static_cast<double>(a.size()));
}

// The machine's what-if against the reference that shades the same way (double, 1/8-voxel
// steps, trilinear, the gradient by central differences at each step): the difference is the
// machine's sampling (one sample per slice, bilinear), as without shading. Measured: RMSE
// 0.0023 for the ball and 0.0018 for the stretched box with a side light; the bound is 0.004
// (a gradient with its u and v differences swapped gives 0.04).
TEST(GradientShading, ShadesAsTheReferenceDoes)
{
    const float stretched[3] = {0.8f, 1.0f, 1.5f};
    for (bool hard : {false, true}) {
        scene s = hard ? ball(40, 36, 26) : ball(40, 40, 40);
        s.mode.opacity_correction = 1;
        if (hard) {
            s.mode.light[0] = -1.0f;
            s.mode.light[1] = -0.5f;
            s.mode.light[2] = 1.0f;
        }
        const float* spacing = hard ? stretched : nullptr;
        const std::vector<float> machine = vp_of(s, spacing);
        const rv::reference::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
        const rv::reference::frame ref = rv::reference::render(
            v, s.lut, rv::reference::settings_from(s.view, s.mode, 0.125, spacing));
        s.mode.gradient_shading = 0;
        const rv::reference::frame unshaded = rv::reference::render(
            v, s.lut, rv::reference::settings_from(s.view, s.mode, 0.125, spacing));
        const double error = rmse(machine, ref.rgba);
        EXPECT_LE(error, 0.004) << (hard ? "stretched, side light" : "ball");
        EXPECT_GT(rmse(ref.rgba, unshaded.rgba), 10 * error) << "the shading shows";
    }
}

TEST(GradientShading, ClearLeavesStayClearAndAFlatRegionIsLitAsFacing)
{
    rv::eq::gradient_light light;
    const float zero[3] = {0, 0, 0}, along_z[3] = {0, 0, 3};
    const rv::eq::vec3 dir{0, 0, -1};
    const rv::eq::ka clear = rv::eq::gradient_shade(light, along_z, dir, rv::eq::clear_leaf);
    EXPECT_EQ(std::memcmp(&clear, &rv::eq::clear_leaf, sizeof clear), 0);
    const rv::eq::ka flat =
        rv::eq::gradient_shade(light, zero, dir, rv::eq::ka{0.5f, 0.25f, 0.1f, 0.5f});
    EXPECT_FLOAT_EQ(flat.r, 0.5f * (light.ambient + light.diffuse));
    EXPECT_EQ(flat.alpha, 0.5f);
    // Facing the headlight: the full diffuse term and the full highlight, times the opacity.
    const rv::eq::ka lit =
        rv::eq::gradient_shade(light, along_z, dir, rv::eq::ka{0.5f, 0.25f, 0.1f, 0.5f});
    EXPECT_FLOAT_EQ(lit.r, 0.5f * (light.ambient + light.diffuse) + light.specular * 0.5f);
}

TEST(DriverMisuse, GradientShadingIsCheckedAndExcludesTheOtherShadingAndWhatIfSampling)
{
    vp_device d;
    rv_mode m = RV_MODE_INIT;
    m.gradient_shading = 1;
    EXPECT_EQ(rv_set_mode(d.dev(), &m), RV_OK);
    const char* field = nullptr;
    rv_mode bad = m;
    bad.depth_gradient_shading = 1;
    EXPECT_EQ(rv_check_mode(&bad, nullptr, &field, nullptr), RV_ERR_UNSUPPORTED);
    EXPECT_STREQ(field, "gradient_shading");
    bad = m;
    bad.sampling = RV_SAMPLING_EQUAL_STEP;
    EXPECT_EQ(rv_check_mode(&bad, nullptr, &field, nullptr), RV_ERR_UNSUPPORTED);
    bad = m;
    bad.raytrace = 1;
    EXPECT_EQ(rv_check_mode(&bad, nullptr, &field, nullptr), RV_ERR_UNSUPPORTED);
    EXPECT_STREQ(field, "gradient_shading");
    bad = m;
    bad.shading_shininess = 0.5f;
    EXPECT_EQ(rv_set_mode(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = m;
    bad.shading_specular = -0.1f;
    EXPECT_EQ(rv_set_mode(d.dev(), &bad), RV_ERR_BAD_VALUE);
    bad = m;
    bad.light[1] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(rv_check_mode(&bad, nullptr, &field, nullptr), RV_ERR_BAD_VALUE);
    EXPECT_STREQ(field, "light");
    bad = m;
    bad.gradient_shading = 2;
    EXPECT_EQ(rv_set_mode(d.dev(), &bad), RV_ERR_BAD_VALUE);
}

} // namespace
