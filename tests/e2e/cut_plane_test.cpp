// SPDX-License-Identifier: MIT
// Cut planes: the ray generator clips each ray's samples to what every plane keeps.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/render_support.h"

namespace {

using namespace rv::test;

scene block_along_z(uint32_t n)
{
    scene s;
    s.desc = rv_volume_desc{n, n, n, RV_VOXEL_U8};
    s.voxels.assign(static_cast<size_t>(n) * n * n, 200);
    s.lut.assign(256, rv_lut_entry{0, 0, 0, 0, 1});
    for (int i = 190; i <= 210; ++i) s.lut[i] = rv_lut_entry{1, 1, 1, 0.1f, 1};
    s.view.projection = RV_PARALLEL;
    s.view.eye[0] = n / 2.0f;
    s.view.eye[1] = n / 2.0f;
    s.view.eye[2] = -5;
    s.view.center[0] = n / 2.0f;
    s.view.center[1] = n / 2.0f;
    s.view.center[2] = n / 2.0f;
    s.view.up[1] = 1;
    s.view.view_height = static_cast<float>(n);
    s.view.width = s.view.height = n;
    return s;
}

std::vector<float> render_cut(scene& s, const std::vector<rv_plane>& planes,
                              rv_frame_info* info = nullptr)
{
    vp_device d;
    check(rv_set_cut_planes(d.dev(), planes.data(), static_cast<uint32_t>(planes.size())), "cut");
    const std::vector<float> vp = render_vp(d, s, info);
    // The same cut through the plain renderer.
    const rv::plain::volume_view v{{s.desc.nx, s.desc.ny, s.desc.nz}, 1, s.voxels.data()};
    auto settings = rv::plain::settings_from(s.view, s.mode);
    settings.cut_planes = rv::plain::planes_from(planes.data(), planes.size());
    EXPECT_EQ(
        vp,
        rv::plain::render(v, rv::plain::hardware_table(s.lut.data(), s.lut.size()), settings).rgba);
    return vp;
}

TEST(CutPlanes, APlaneThroughTheCentreRemovesExactlyItsHalf)
{
    const uint32_t n = 16;
    scene s = block_along_z(n);
    // x > 8 removed. Looking along +z with y up, the image's right is -x (gluLookAt), so
    // column c sees x = n - (c + 0.5): columns 8.. (x < 8) keep all n samples, 0..7 none.
    const std::vector<float> f = render_cut(s, {rv_plane{{8, 8, 8}, {1, 0, 0}}});
    for (uint32_t w = 0; w < n; ++w) {
        for (uint32_t c = 0; c < n; ++c) {
            const float a = f[4 * (c + n * w) + 3];
            if (c >= 8)
                EXPECT_NEAR(a, 1 - std::pow(0.9, n), 1e-6) << c;
            else
                EXPECT_EQ(a, 0.0f) << c;
        }
    }
}

TEST(CutPlanes, APlaneOnASliceClipsOnTheSliceBoundary)
{
    const uint32_t n = 16;
    for (rv_model model : {RV_DISCRETE, RV_CONTINUOUS}) {
        scene s = block_along_z(n);
        s.mode.model = model;
        // z > 5.5 removed: slice 5 (at z = 5.5, on the plane) stays, slices 0..5: 6 samples.
        rv_frame_info info{};
        const std::vector<float> f = render_cut(s, {rv_plane{{0, 0, 5.5f}, {0, 0, 1}}}, &info);
        EXPECT_EQ(info.samples, static_cast<uint64_t>(n) * n * 6);
        EXPECT_NEAR(f[3], 1 - std::pow(0.9, 6), 1e-6);
        // The opposite side: z < 5.5 removed, slices 5..15: 11 samples.
        render_cut(s, {rv_plane{{0, 0, 5.5f}, {0, 0, -1}}}, &info);
        EXPECT_EQ(info.samples, static_cast<uint64_t>(n) * n * 11);
    }
}

TEST(CutPlanes, SeveralObliquePlanesMatchThePlainRenderer)
{
    scene s;
    s.desc = rv_volume_desc{30, 24, 20, RV_VOXEL_U8};
    s.voxels = smooth_volume(30, 24, 20, 1);
    s.lut = ramp_lut(256, 0.3f);
    s.view.projection = RV_PERSPECTIVE;
    s.view.eye[0] = 70;
    s.view.eye[1] = -40;
    s.view.eye[2] = 35;
    s.view.center[0] = 15;
    s.view.center[1] = 12;
    s.view.center[2] = 10;
    s.view.up[2] = 1;
    s.view.fov_deg = 40;
    s.view.width = 40;
    s.view.height = 30;
    s.mode.model = RV_CONTINUOUS;
    s.mode.depth_gradient_shading = 1;
    s.mode.shading_ambient = 0.3f;
    s.mode.shading_diffuse = 0.7f;
    rv_frame_info cut{}, whole{};
    render_cut(s, {rv_plane{{15, 12, 10}, {1, -1, 0.5f}}, rv_plane{{0, 0, 14}, {0, 0, 1}}}, &cut);
    render_cut(s, {}, &whole);
    EXPECT_LT(cut.samples, whole.samples);
    EXPECT_GT(cut.samples, whole.samples / 10);
}

TEST(DriverMisuse, CutPlanesAreChecked)
{
    vp_device d;
    rv_plane p[7] = {};
    for (auto& q : p) q.normal[0] = 1;
    EXPECT_EQ(rv_set_cut_planes(d.dev(), p, 7), RV_ERR_BAD_VALUE);
    p[1].normal[0] = 0;
    EXPECT_EQ(rv_set_cut_planes(d.dev(), p, 2), RV_ERR_BAD_VALUE) << "zero normal";
    p[1].normal[0] = 1;
    p[0].point[2] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(rv_set_cut_planes(d.dev(), p, 1), RV_ERR_BAD_VALUE);
    EXPECT_EQ(rv_set_cut_planes(d.dev(), nullptr, 1), RV_ERR_NULL);
    EXPECT_EQ(rv_set_cut_planes(d.dev(), nullptr, 0), RV_OK);
}

} // namespace
